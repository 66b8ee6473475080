//! The pip wheels of the `particle-drag-fmu` command, one per host platform, each carrying every
//! platform's FMU library (`cargo xtask wheels`, which scripts/wheel runs).
//!
//! | host       | wheel tag                           | built with                               |
//! |------------|-------------------------------------|------------------------------------------|
//! | `linux64`  | manylinux2014_x86_64                | maturin --zig (glibc 2.17)               |
//! | `aarch64`  | manylinux2014_aarch64               | maturin --zig (glibc 2.17)               |
//! | `win64`    | win_amd64                           | maturin + MinGW-w64 gcc, as the FMU's DLL|
//! | `darwin64` | macosx_10_12_universal2 (11.0 arm64)| maturin --zig, universal2 (its own lipo) |
//!
//! The command is a program, not a library, so zig's Mach-O linker serves here (its exports do
//! not matter), and it signs the arm64 half ad hoc, as macOS requires of arm64 programs.

use std::path::Path;
use std::process::Command;

use particle_drag_packaging::Platform;

use crate::platform::{self, Toolchain};
use crate::{root, target_dir, with_venv};

/// maturin's arguments and environment for one wheel.
type MaturinTarget = (Vec<&'static str>, Vec<(&'static str, String)>);

/// maturin's arguments and environment for the wheel of `host`.
fn maturin_target(host: Platform, tools: &Toolchain) -> Result<MaturinTarget, String> {
    let manylinux = |target| vec!["--zig", "--compatibility", "manylinux2014", "--target", target];
    Ok(match (host, tools) {
        (Platform::Linux64, _) => (manylinux("x86_64-unknown-linux-gnu"), vec![]),
        (Platform::Aarch64, _) => (manylinux("aarch64-unknown-linux-gnu"), vec![]),
        (Platform::Win64, Toolchain::MinGw { gcc, include }) => {
            (vec!["--target", "x86_64-pc-windows-gnu"], platform::mingw_env(gcc, include))
        }
        // maturin's own minimum versions, 10.12 for x86_64 and 11.0 for arm64, are the FMU's.
        // The SDK (zig's libSystem) spares rustc its search for Xcode and the warning after it.
        (Platform::Darwin64, Toolchain::Apple { zig_lib, .. }) => (
            vec!["--zig", "--target", "universal2-apple-darwin"],
            vec![("SDKROOT", platform::macos_sdk(zig_lib)?.display().to_string())],
        ),
        _ => unreachable!("each platform comes with its own toolchain"),
    })
}

/// Builds the wheel of `host` into `out`, embedding the libraries of the folder `libraries`
/// (as `cargo xtask libraries` writes them).
pub fn build(host: Platform, tools: &Toolchain, libraries: &Path, out: &Path) -> Result<(), String> {
    let (args, env) = maturin_target(host, tools)?;
    let mut cmd = Command::new("maturin");
    // From the target directory, for the reason platform::cargo gives (zig's relative paths).
    let target = target_dir();
    cmd.current_dir(&target)
        // The wheel profile (Cargo.toml says why).
        .args(["build", "--quiet", "--profile", "wheel", "--manifest-path"])
        .arg(root().join("cli/Cargo.toml"))
        .arg("--out")
        .arg(out)
        .args(&args)
        .env("CARGO_TARGET_DIR", &target)
        .env("PARTICLE_DRAG_FMU_LIBRARIES", libraries);
    if let Some(path) = with_venv(std::env::var_os("PATH")) {
        cmd.env("PATH", path);
    }
    cmd.envs(env.iter().map(|(k, v)| (*k, v.as_str())));
    let status = cmd.status().map_err(|e| format!("cannot run maturin (scripts/setup installs it): {e}"))?;
    if status.success() { Ok(()) } else { Err(format!("maturin failed for the {} wheel", host.name())) }
}

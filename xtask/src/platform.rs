//! The platforms an FMU carries: how each one's library is built, from this Linux host.
//!
//! | platform  | Rust target                          | built with                         | FMU folder          |
//! |-----------|--------------------------------------|------------------------------------|---------------------|
//! | `linux64` | x86_64-unknown-linux-gnu (glibc 2.17)| cargo-zigbuild                     | `binaries/linux64`  |
//! | `win64`   | x86_64-pc-windows-gnu                | cargo + Debian's MinGW-w64 gcc     | `binaries/win64`    |
//! | `darwin64`| x86_64- and aarch64-apple-darwin     | cargo-zigbuild + ld64.lld, lipo    | `binaries/darwin64` |
//! | `aarch64` | aarch64-unknown-linux-gnu (glibc 2.17)| cargo-zigbuild                    | `binaries/linux64` of `<Name>-aarch64.fmu` |
//!
//! Why these tools (each measured here): a DLL linked by zig exports no fmi2 function
//! (cargo-zigbuild issue 251), so Windows links with MinGW's gcc. zig's Mach-O linker ignores
//! `-exported_symbols_list` and exports every symbol of the library (thousands), so macOS links
//! with LLVM's ld64.lld against zig's `libSystem.tbd` (rewritten for lld, see
//! [`macos_sdk`]); zig still compiles fmi-sys's C logger and gives bindgen its headers. Both
//! linkers go through `xtask/link/fmi2-only`, which drops every non-fmi2 name from rustc's list
//! of exports (fmi-sys's `callback_log`), as `exports.map` does for the ELF builds.
//! FMI 2.0 names no folder for ARM Linux and fmpy maps aarch64 to `linux64`, so that library
//! travels in an FMU of its own.

use std::path::{Path, PathBuf};
use std::process::Command;

use particle_drag_packaging::Platform;

use crate::{root, target_dir, with_venv};

/// The oldest macOS each architecture's library loads on (arm64 Macs start at 11.0).
pub const MACOS_MIN: [(&str, &str); 2] = [("x86_64", "10.12"), ("aarch64", "11.0")];

/// The Rust targets built for `platform` (two for the universal macOS library).
fn rust_targets(platform: Platform) -> &'static [&'static str] {
    match platform {
        Platform::Linux64 => &["x86_64-unknown-linux-gnu"],
        Platform::Win64 => &["x86_64-pc-windows-gnu"],
        Platform::Darwin64 => &["x86_64-apple-darwin", "aarch64-apple-darwin"],
        Platform::Aarch64 => &["aarch64-unknown-linux-gnu"],
    }
}

/// The tools `platform`'s build needs, found, or what is missing and how to get it.
pub fn toolchain(platform: Platform) -> Result<Toolchain, String> {
    let sysroot = output("rustc", &["--print", "sysroot"]).map_err(|e| format!("rustc: {e}"))?;
    for target in rust_targets(platform) {
        if !Path::new(sysroot.trim()).join("lib/rustlib").join(target).is_dir() {
            return Err(format!("Rust's standard library for {target} (rustup target add {target})"));
        }
    }
    Ok(match platform {
        Platform::Linux64 | Platform::Aarch64 => {
            zig_lib()?;
            Toolchain::Zig
        }
        Platform::Win64 => {
            let gcc = "x86_64-w64-mingw32-gcc";
            let include = output(gcc, &["-print-file-name=include"])
                .map_err(|_| format!("{gcc} (Debian's gcc-mingw-w64-x86-64)"))?;
            Toolchain::MinGw { gcc: gcc.into(), include: include.trim().into() }
        }
        Platform::Darwin64 => Toolchain::Apple {
            zig_lib: zig_lib()?,
            ld64: first_found(&llvm_names("ld64.lld")).ok_or("ld64.lld (Debian's lld)")?,
            lipo: first_found(&llvm_names("llvm-lipo")).ok_or("llvm-lipo (Debian's llvm)")?,
        },
    })
}

/// Builds `platform`'s library with `tools` and returns its path.
pub fn build(platform: Platform, tools: &Toolchain) -> Result<PathBuf, String> {
    let library = |target: &str, file: &str| target_dir().join(target).join("release").join(file);
    match (platform, tools) {
        (Platform::Linux64 | Platform::Aarch64, Toolchain::Zig) => {
            let target = rust_targets(platform)[0];
            cargo(&["zigbuild", "--target", &format!("{target}.2.17")], &[])?;
            Ok(library(target, "libparticle_drag_fmu.so"))
        }
        (Platform::Win64, Toolchain::MinGw { gcc, include }) => {
            let target = rust_targets(platform)[0];
            cargo(&["build", "--target", target], &mingw_env(gcc, include))?;
            Ok(library(target, "particle_drag_fmu.dll"))
        }
        (Platform::Darwin64, Toolchain::Apple { zig_lib, ld64, lipo }) => {
            let sdk = macos_sdk(zig_lib)?;
            let mut thin = Vec::new();
            for (target, (_, min)) in rust_targets(platform).iter().zip(MACOS_MIN) {
                let flags = format!(
                    "-C linker={} -C linker-flavor=ld64.lld \
                         -C link-arg=-install_name -C link-arg=@rpath/particle_drag_fmu.dylib",
                    fmi2_only_linker()
                );
                let flags_var = format!("CARGO_TARGET_{}_RUSTFLAGS", target.to_uppercase().replace('-', "_"));
                let env = [
                    (flags_var.as_str(), flags),
                    ("FMI2_ONLY_LINKER", ld64.clone()),
                    ("MACOSX_DEPLOYMENT_TARGET", min.into()),
                    // The SDK rustc gives the linker (-syslibroot); without it rustc runs xcrun.
                    ("SDKROOT", sdk.display().to_string()),
                ];
                cargo(&["zigbuild", "--target", target], &env)?;
                thin.push(library(target, "libparticle_drag_fmu.dylib"));
            }
            let universal = target_dir().join("darwin64/libparticle_drag_fmu.dylib");
            std::fs::create_dir_all(universal.parent().expect("has a folder")).map_err(|e| e.to_string())?;
            let status = Command::new(lipo)
                .arg("-create")
                .args(&thin)
                .arg("-output")
                .arg(&universal)
                .status()
                .map_err(|e| format!("{lipo}: {e}"))?;
            if !status.success() {
                return Err(format!("{lipo} -create failed"));
            }
            Ok(universal)
        }
        _ => unreachable!("a platform is built with its own toolchain"),
    }
}

/// The environment of a cargo build for x86_64-pc-windows-gnu linked by MinGW's `gcc`, whose
/// own include folder is `include` (the FMU's DLL, and the command of the Windows wheel).
pub fn mingw_env(gcc: &str, include: &str) -> Vec<(&'static str, String)> {
    // The archive must be reproducible, and three things in a DLL are not unless told: the
    // link time in the PE header, the COFF symbol table (it names the random temporary folders
    // of rustc's import libraries), and the path of fmi-sys's generated bindings in a panic
    // message (under the target directory).
    let flags = format!(
        "-C link-arg=-Wl,--no-insert-timestamp -C strip=symbols --remap-path-prefix={}=target",
        target_dir().display()
    );
    vec![
        ("CARGO_TARGET_X86_64_PC_WINDOWS_GNU_LINKER", fmi2_only_linker()),
        ("FMI2_ONLY_LINKER", gcc.to_string()),
        ("CARGO_TARGET_X86_64_PC_WINDOWS_GNU_RUSTFLAGS", flags),
        // bindgen (in fmi-sys) parses the fmi2 headers for this target: it needs MinGW's stddef.h.
        ("BINDGEN_EXTRA_CLANG_ARGS_x86_64_pc_windows_gnu", format!("-I{include}")),
    ]
}

/// The tools of one platform's build.
pub enum Toolchain {
    /// cargo-zigbuild (Linux targets).
    Zig,
    /// cargo with MinGW-w64's gcc as the linker.
    MinGw {
        /// The gcc driver.
        gcc: String,
        /// gcc's own include folder, for bindgen.
        include: String,
    },
    /// cargo-zigbuild compiling, ld64.lld linking, lipo joining the two architectures.
    Apple {
        /// zig's `lib` folder (its `libc/darwin/libSystem.tbd`).
        zig_lib: PathBuf,
        /// LLVM's Mach-O linker.
        ld64: String,
        /// LLVM's lipo.
        lipo: String,
    },
}

/// Runs `cargo ARGS --release --package particle-drag-fmu --lib` for the FMU library, from the
/// target directory, with the project's venv on PATH and `env` set.
fn cargo(args: &[&str], env: &[(&str, String)]) -> Result<(), String> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let mut cmd = Command::new(cargo);
    // Run from the target directory, not the workspace: `zig env` reports its library
    // directory relative to the working directory when that is an ancestor of it (a `.venv`
    // inside the checkout), and cargo-zigbuild hands that relative path to bindgen, which runs
    // elsewhere and then cannot find `stddef.h`.
    let target = target_dir();
    std::fs::create_dir_all(&target).map_err(|e| format!("{}: {e}", target.display()))?;
    cmd.current_dir(&target).args(args).args(["--release", "--package", "particle-drag-fmu", "--lib"]);
    cmd.arg("--manifest-path").arg(root().join("Cargo.toml")).env("CARGO_TARGET_DIR", &target);
    // cargo-zigbuild and ziglang live in the project's venv (scripts/setup): found there without
    // an activated venv, as a fresh shell after the set-up commands has none.
    if let Some(path) = with_venv(std::env::var_os("PATH")) {
        cmd.env("PATH", path);
    }
    cmd.envs(env.iter().map(|(k, v)| (*k, v.as_str())));
    let status = cmd.status().map_err(|e| format!("cannot run cargo: {e}"))?;
    if status.success() { Ok(()) } else { Err(format!("cargo {} failed", args.join(" "))) }
}

/// The linker wrapper that keeps the fmi2 exports only (see the module's comment).
fn fmi2_only_linker() -> String {
    root().join("xtask/link/fmi2-only").display().to_string()
}

/// What `program args` prints, if it runs and succeeds (with the project's venv on PATH).
pub fn output(program: &str, args: &[&str]) -> Result<String, String> {
    let mut cmd = Command::new(program);
    if let Some(path) = with_venv(std::env::var_os("PATH")) {
        cmd.env("PATH", path);
    }
    let out = cmd.args(args).output().map_err(|e| e.to_string())?;
    if !out.status.success() {
        return Err(String::from_utf8_lossy(&out.stderr).into_owned());
    }
    Ok(String::from_utf8_lossy(&out.stdout).into_owned())
}

/// `name`, then Debian's versioned names of it (`ld64.lld-19` … `ld64.lld-14`), then LLVM's
/// own folders.
fn llvm_names(name: &str) -> Vec<String> {
    let mut names = vec![name.to_string()];
    for version in (14..=19).rev() {
        names.push(format!("{name}-{version}"));
        names.push(format!("/usr/lib/llvm-{version}/bin/{name}"));
    }
    names
}

/// The first of `programs` that runs (`--version`).
fn first_found(programs: &[String]) -> Option<String> {
    programs.iter().find(|p| Command::new(p).arg("--version").output().is_ok_and(|o| o.status.success())).cloned()
}

/// zig's `lib` folder, from `python -m ziglang env` in the project's venv (where scripts/setup
/// installs it).
fn zig_lib() -> Result<PathBuf, String> {
    let python = root().join(".venv/bin/python");
    let missing = || "zig (the ziglang package of the project's .venv: scripts/setup)".to_string();
    let env = output(&python.display().to_string(), &["-m", "ziglang", "env"]).map_err(|_| missing())?;
    let exe =
        env.lines().find_map(|l| l.trim().strip_prefix(".zig_exe = \"")?.strip_suffix("\",")).ok_or_else(missing)?;
    Ok(Path::new(exe).parent().ok_or_else(missing)?.join("lib"))
}

/// A macOS "SDK" for ld64.lld, `target/macos-sdk/usr/lib/lib{System,c,m}.tbd`, from zig's
/// `libSystem.tbd`: zig lists arm64 as `arm64e` and `arm64e.x1`, which LLVM 14's lld does not
/// know, so they are written as `arm64` (libc and libm are libSystem on macOS, as in Apple's SDK).
pub fn macos_sdk(zig_lib: &Path) -> Result<PathBuf, String> {
    let source = zig_lib.join("libc/darwin/libSystem.tbd");
    let text = std::fs::read_to_string(&source).map_err(|e| format!("{}: {e}", source.display()))?;
    let text = text
        .replace("arm64e.x1-macos", "arm64-macos")
        .replace("arm64e.x1-maccatalyst", "arm64-maccatalyst")
        .replace("arm64e-", "arm64-");
    let sdk = target_dir().join("macos-sdk");
    let lib = sdk.join("usr/lib");
    std::fs::create_dir_all(&lib).map_err(|e| format!("{}: {e}", lib.display()))?;
    for name in ["libSystem.tbd", "libc.tbd", "libm.tbd"] {
        std::fs::write(lib.join(name), &text).map_err(|e| format!("{}: {e}", lib.display()))?;
    }
    Ok(sdk)
}

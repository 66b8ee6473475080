//! Embeds the prebuilt FMU libraries of every platform into the command.
//!
//! `PARTICLE_DRAG_FMU_LIBRARIES` names a folder with `linux64.so`, `win64.dll`,
//! `darwin64.dylib` and `aarch64.so`, as `cargo xtask libraries` writes them (scripts/wheel
//! sets it). Without it the command is built with no library (as `cargo build --workspace`
//! does): it then says so instead of writing an FMU without binaries.

use std::fmt::Write;
use std::path::Path;

const FILES: [(&str, &str); 4] =
    [("linux64", "linux64.so"), ("win64", "win64.dll"), ("darwin64", "darwin64.dylib"), ("aarch64", "aarch64.so")];

fn main() {
    println!("cargo:rerun-if-env-changed=PARTICLE_DRAG_FMU_LIBRARIES");
    let mut code = String::from(
        "/// The embedded libraries: (platform name, bytes).\npub const LIBRARIES: &[(&str, &[u8])] = &[\n",
    );
    if let Some(dir) = std::env::var_os("PARTICLE_DRAG_FMU_LIBRARIES") {
        let dir = Path::new(&dir).canonicalize().expect("PARTICLE_DRAG_FMU_LIBRARIES names a folder");
        for (platform, file) in FILES {
            let path = dir.join(file);
            println!("cargo:rerun-if-changed={}", path.display());
            if path.exists() {
                writeln!(code, "    ({platform:?}, include_bytes!({:?})),", path.display().to_string()).unwrap();
            }
        }
    }
    code.push_str("];\n");
    let out = Path::new(&std::env::var("OUT_DIR").unwrap()).join("libraries.rs");
    std::fs::write(out, code).unwrap();
}

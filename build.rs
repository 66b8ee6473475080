//! Limits the shared library's exports to the fmi2 API.
//!
//! rustc exports every `#[no_mangle]` function of every dependency from a cdylib, and fmi-sys
//! has one (`callback_log`, for its own importer-side logger). The FMU must export exactly the
//! 34 functions of the FMI 2.0 Co-Simulation API, so a version script hides everything else.
//!
//! rustc passes its own version script too, which lists `callback_log` as global. zig's linker
//! lets ours win; GNU ld (the host toolchain of `cargo xtask package --plain`) merges the two and
//! keeps a symbol that one lists by name, so `exports.map` names `callback_log` as local as well
//! (a wildcard alone does not hide it there). The packager checks every library's exports, so a
//! new `#[no_mangle]` symbol in a dependency stops the packaging instead of shipping.

fn main() {
    let map = std::path::Path::new(&std::env::var("CARGO_MANIFEST_DIR").unwrap()).join("exports.map");
    println!("cargo:rerun-if-changed=exports.map");
    // A version script is an ELF linker's: Windows and macOS linkers refuse the flag.
    if std::env::var("CARGO_CFG_TARGET_OS").as_deref() == Ok("linux") {
        println!("cargo:rustc-cdylib-link-arg=-Wl,--version-script={}", map.display());
    }
}

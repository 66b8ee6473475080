//! Limits the shared library's exports to the fmi2 API.
//!
//! rustc exports every `#[no_mangle]` function of every dependency from a cdylib, and fmi-sys
//! has one (`callback_log`, for its own importer-side logger). The FMU must export exactly the
//! 34 functions of the FMI 2.0 Co-Simulation API, so a version script hides everything else.

fn main() {
    let map = std::path::Path::new(&std::env::var("CARGO_MANIFEST_DIR").unwrap()).join("exports.map");
    println!("cargo:rerun-if-changed=exports.map");
    println!("cargo:rustc-cdylib-link-arg=-Wl,--version-script={}", map.display());
}

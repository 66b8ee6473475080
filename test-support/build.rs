//! Compiles the C logger into a static library linked into the test binaries only.

fn main() {
    println!("cargo::rerun-if-changed=src/logger.c");
    cc::Build::new().file("src/logger.c").warnings(true).extra_warnings(true).compile("particle_drag_test_logger");
}

//! Builds and packages the FMU.
//!
//! ```text
//! cargo xtask package [--plain]   build the library and write target/fmu/ParticleDrag.fmu
//! cargo xtask description         rewrite the checked-in modelDescription/modelDescription.xml
//! cargo xtask variables           print the README's variable table (Markdown)
//! ```
//!
//! By default the library is built with cargo-zigbuild for `x86_64-unknown-linux-gnu.2.17`,
//! so that it needs nothing newer than glibc 2.17 and loads on every Linux a master still runs
//! on; `--plain` builds with the host toolchain instead (faster, but needs this host's glibc).
//! The archive is reproducible: fixed entry order, timestamps and permissions.

use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};

use particle_drag_fmu::{MODEL_IDENTIFIER, description, docs};
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, DateTime, ZipWriter};

/// The glibc-portable target (manylinux2014 baseline).
const PORTABLE_TARGET: &str = "x86_64-unknown-linux-gnu.2.17";

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).parent().expect("xtask lives in the workspace").to_path_buf()
}

fn target_dir() -> PathBuf {
    std::env::var_os("CARGO_TARGET_DIR").map(PathBuf::from).unwrap_or_else(|| root().join("target"))
}

fn build_library(plain: bool) -> Result<PathBuf, String> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let mut cmd = Command::new(cargo);
    // Run from the target directory, not the workspace: `zig env` reports its library
    // directory relative to the working directory when that is an ancestor of it (a `.venv`
    // inside the checkout), and cargo-zigbuild hands that relative path to bindgen, which runs
    // elsewhere and then cannot find `stddef.h`.
    let target = target_dir();
    fs::create_dir_all(&target).map_err(|e| format!("{}: {e}", target.display()))?;
    cmd.current_dir(&target);
    let manifest = root().join("Cargo.toml");
    let so = if plain {
        cmd.args(["build", "--release", "--package", "particle-drag-fmu", "--lib"]);
        target_dir().join("release/libparticle_drag_fmu.so")
    } else {
        cmd.args(["zigbuild", "--release", "--package", "particle-drag-fmu", "--lib", "--target", PORTABLE_TARGET]);
        target_dir().join("x86_64-unknown-linux-gnu/release/libparticle_drag_fmu.so")
    };
    cmd.arg("--manifest-path").arg(&manifest).env("CARGO_TARGET_DIR", &target);
    let status = cmd.status().map_err(|e| format!("cannot run cargo: {e}"))?;
    if !status.success() {
        return Err(if plain {
            "cargo build failed".into()
        } else {
            "cargo zigbuild failed (is the venv with cargo-zigbuild and ziglang on PATH? see scripts/setup)".into()
        });
    }
    Ok(so)
}

/// Writes `entries` (archive path, bytes) as a reproducible zip.
fn write_zip(path: &Path, entries: &[(String, Vec<u8>)]) -> Result<(), String> {
    let file = fs::File::create(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut zip = ZipWriter::new(file);
    let options = SimpleFileOptions::default()
        .compression_method(CompressionMethod::Deflated)
        .last_modified_time(DateTime::default())
        .unix_permissions(0o644);
    let mut sorted: Vec<_> = entries.iter().collect();
    sorted.sort_by(|a, b| a.0.cmp(&b.0));
    for (name, bytes) in sorted {
        zip.start_file(name.as_str(), options).map_err(|e| e.to_string())?;
        zip.write_all(bytes).map_err(|e| e.to_string())?;
    }
    zip.finish().map_err(|e| e.to_string())?;
    Ok(())
}

fn package(plain: bool) -> Result<PathBuf, String> {
    let so = build_library(plain)?;
    let library = fs::read(&so).map_err(|e| format!("{}: {e}", so.display()))?;
    let entries = vec![
        ("modelDescription.xml".to_string(), description::model_description().as_bytes().to_vec()),
        (format!("binaries/linux64/{MODEL_IDENTIFIER}.so"), library),
        ("documentation/index.html".to_string(), docs::index_html().into_bytes()),
    ];
    let dir = target_dir().join("fmu");
    fs::create_dir_all(&dir).map_err(|e| e.to_string())?;
    let fmu = dir.join(format!("{MODEL_IDENTIFIER}.fmu"));
    write_zip(&fmu, &entries)?;
    Ok(fmu)
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match args.first().map(String::as_str) {
        Some("package") => package(args.iter().any(|a| a == "--plain")).map(|p| println!("wrote {}", p.display())),
        Some("description") => {
            let path = root().join("modelDescription/modelDescription.xml");
            fs::write(&path, description::model_description())
                .map(|_| println!("wrote {}", path.display()))
                .map_err(|e| e.to_string())
        }
        Some("variables") => {
            print!("{}", docs::variable_table_markdown());
            Ok(())
        }
        _ => Err("usage: cargo xtask package [--plain] | description | variables".into()),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("xtask: {e}");
            ExitCode::FAILURE
        }
    }
}

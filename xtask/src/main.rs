//! Builds and packages the FMU.
//!
//! ```text
//! cargo xtask package [--plain]           build the library and write target/fmu/ParticleDrag.fmu
//! cargo xtask scene FILE... [--plain]     build each scene file into target/fmu/<model name>.fmu
//!                                         (FILE relative to the current directory)
//! cargo xtask description                 rewrite the checked-in descriptions under modelDescription/
//! cargo xtask variables [FILE]            print a scene's variable table (Markdown; default scene)
//! cargo xtask effects                     print the effects' scene keys (Markdown, from their specs)
//! ```
//!
//! Every FMU holds the same shared library, named after the scene's model name (as FMI requires:
//! binaries/linux64/<modelIdentifier>.so), and the scene file itself as `resources/scene.toml`,
//! which the library reads at fmi2Instantiate. The default `ParticleDrag.fmu` is the scene
//! `examples/scenes/particle-drag.toml`.
//!
//! By default the library is built with cargo-zigbuild for `x86_64-unknown-linux-gnu.2.17`,
//! so that it needs nothing newer than glibc 2.17 and loads on every Linux a master still runs
//! on; `--plain` builds with the host toolchain instead (faster, but needs this host's glibc) and
//! writes into `target/fmu-plain/`, so that it never replaces a portable FMU. cargo-zigbuild is
//! taken from the project's `.venv` (scripts/setup installs it there) when that is not on PATH.
//! The archive is reproducible: fixed entry order, timestamps and permissions.

use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};

use particle_drag_fmu::description::Description;
use particle_drag_fmu::docs;
use particle_drag_fmu::fmi2::EXPORTED;
use particle_drag_fmu::model::layout::Layout;
use particle_drag_fmu::scene::{DEFAULT_SCENE_FILE, Scene};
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

/// `path` with the project's `.venv/bin` in front, if the venv is there and not on it already.
fn with_venv(path: Option<std::ffi::OsString>) -> Option<std::ffi::OsString> {
    let bin = root().join(".venv/bin");
    let dirs: Vec<PathBuf> = path.as_ref().map(|p| std::env::split_paths(p).collect()).unwrap_or_default();
    if !bin.is_dir() || dirs.contains(&bin) {
        return None;
    }
    std::env::join_paths(std::iter::once(bin).chain(dirs)).ok()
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
    // cargo-zigbuild and ziglang live in the project's venv (scripts/setup): found there without
    // an activated venv, as a fresh shell after the set-up commands has none.
    if let Some(path) = with_venv(std::env::var_os("PATH")) {
        cmd.env("PATH", path);
    }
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

/// Refuses a library whose dynamic symbol table exports anything but the 34 fmi2 functions, or
/// lacks one of them (a linker that ignored the version script, a dependency's `#[no_mangle]`).
fn check_exports(so: &Path) -> Result<(), String> {
    let out = Command::new("objdump")
        .arg("-T")
        .arg(so)
        .output()
        .map_err(|e| format!("cannot run objdump (binutils; see scripts/setup) on {}: {e}", so.display()))?;
    if !out.status.success() {
        return Err(format!("objdump -T {} failed: {}", so.display(), String::from_utf8_lossy(&out.stderr)));
    }
    let table = String::from_utf8_lossy(&out.stdout);
    exports_verdict(&table).map_err(|why| format!("{}: {why}", so.display()))
}

/// Whether the `objdump -T` table `table` exports exactly [`EXPORTED`]: its defined symbols of
/// any kind (functions, objects) in a section other than `*UND*`.
fn exports_verdict(table: &str) -> Result<(), String> {
    let mut exported: Vec<&str> = table
        .lines()
        .filter(|l| (l.contains(" DF ") || l.contains(" DO ")) && !l.contains("*UND*"))
        .filter_map(|l| l.split_whitespace().last())
        .collect();
    exported.sort_unstable();
    let extra: Vec<&str> = exported.iter().copied().filter(|s| !EXPORTED.contains(s)).collect();
    let missing: Vec<&str> = EXPORTED.iter().copied().filter(|s| !exported.contains(s)).collect();
    if extra.is_empty() && missing.is_empty() {
        return Ok(());
    }
    Err(format!(
        "must export exactly the {} fmi2 functions, but also exports [{}] and lacks [{}]",
        EXPORTED.len(),
        extra.join(", "),
        missing.join(", ")
    ))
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

/// The scene in `path` (relative to the workspace or absolute), with its layout and description.
fn load(path: &Path) -> Result<(Scene, Layout, Description), String> {
    let text = fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let scene = Scene::parse(&path.display().to_string(), &text).map_err(|e| e.to_string())?;
    let layout = Layout::build(&scene).map_err(|e| e.to_string())?;
    let description = Description::of(&layout);
    Ok((scene, layout, description))
}

/// A scene loaded from its file, with its layout and description.
struct Loaded {
    scene: Scene,
    layout: Layout,
    description: Description,
}

/// Loads every scene in `paths`, refusing two with one model name: their FMUs and descriptions
/// would overwrite each other.
fn load_all(paths: &[PathBuf]) -> Result<Vec<Loaded>, String> {
    let mut seen = std::collections::BTreeMap::new();
    let mut loaded = Vec::with_capacity(paths.len());
    for path in paths {
        let (scene, layout, description) = load(path)?;
        if let Some(first) = seen.insert(layout.name.clone(), path.clone()) {
            return Err(format!(
                "{} and {} both name the model {}: one would overwrite the other's FMU",
                first.display(),
                path.display(),
                layout.name
            ));
        }
        loaded.push(Loaded { scene, layout, description });
    }
    Ok(loaded)
}

/// Writes the FMU of a loaded scene around the shared library `library`.
fn package_scene(loaded: Loaded, library: &[u8], plain: bool) -> Result<PathBuf, String> {
    let Loaded { scene, layout, description } = loaded;
    let entries = vec![
        ("modelDescription.xml".to_string(), description.xml.as_bytes().to_vec()),
        (format!("binaries/linux64/{}.so", layout.name), library.to_vec()),
        ("documentation/index.html".to_string(), docs::index_html(&layout, &description).into_bytes()),
        ("resources/scene.toml".to_string(), scene.text.into_bytes()),
    ];
    let dir = target_dir().join(if plain { "fmu-plain" } else { "fmu" });
    fs::create_dir_all(&dir).map_err(|e| e.to_string())?;
    let fmu = dir.join(format!("{}.fmu", layout.name));
    write_zip(&fmu, &entries)?;
    Ok(fmu)
}

/// Builds the library once and packages every scene in `paths` (all checked before the build).
fn package(paths: &[PathBuf], plain: bool) -> Result<(), String> {
    let scenes = load_all(paths)?;
    let so = build_library(plain)?;
    check_exports(&so)?;
    let library = fs::read(&so).map_err(|e| format!("{}: {e}", so.display()))?;
    for loaded in scenes {
        println!("wrote {}", package_scene(loaded, &library, plain)?.display());
    }
    Ok(())
}

/// Every example scene, in name order.
fn example_scenes() -> Result<Vec<PathBuf>, String> {
    let dir = root().join("examples/scenes");
    let mut scenes: Vec<PathBuf> = fs::read_dir(&dir)
        .map_err(|e| format!("{}: {e}", dir.display()))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .collect();
    scenes.sort();
    Ok(scenes)
}

/// The checked-in description of a scene: `modelDescription/modelDescription.xml` for the
/// default scene (the path it always had), `modelDescription/<model name>.xml` for the others.
fn checked_in_description(layout: &Layout) -> PathBuf {
    let file =
        if layout.name == "ParticleDrag" { "modelDescription.xml".to_string() } else { format!("{}.xml", layout.name) };
    root().join("modelDescription").join(file)
}

/// Clouds of more parcels than this have no checked-in description: theirs lists every parcel's
/// drawn radius and density (megabytes), and lives in the `.fmu` only.
const CHECKED_IN_UP_TO_PARCELS: usize = 100;

fn write_descriptions() -> Result<(), String> {
    for Loaded { layout, description, .. } in load_all(&example_scenes()?)? {
        if layout.parcels() > CHECKED_IN_UP_TO_PARCELS {
            println!("skipped {} ({} parcels: its description lives in its .fmu)", layout.name, layout.parcels());
            continue;
        }
        let out = checked_in_description(&layout);
        fs::write(&out, &description.xml).map_err(|e| format!("{}: {e}", out.display()))?;
        println!("wrote {}", out.display());
    }
    Ok(())
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let plain = args.iter().any(|a| a == "--plain");
    let files: Vec<PathBuf> = args.iter().skip(1).filter(|a| !a.starts_with("--")).map(PathBuf::from).collect();
    let result = match args.first().map(String::as_str) {
        Some("package") => package(&[root().join(DEFAULT_SCENE_FILE)], plain),
        Some("scene") if !files.is_empty() => package(&files, plain),
        Some("description") => write_descriptions(),
        Some("effects") => {
            print!("{}", docs::effect_table_markdown());
            Ok(())
        }
        Some("variables") => {
            let path = files.first().cloned().unwrap_or_else(|| root().join(DEFAULT_SCENE_FILE));
            load(&path).map(|(_, layout, _)| print!("{}", docs::variable_table_markdown(&layout)))
        }
        _ => Err(
            "usage: cargo xtask package [--plain] | scene FILE... [--plain] | description | variables [FILE] | effects"
                .into(),
        ),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("xtask: {e}");
            ExitCode::FAILURE
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// An `objdump -T` table of a library exporting `names` (and importing two libc symbols).
    fn table(names: &[&str]) -> String {
        let mut t = String::from("\nlibx.so:     file format elf64-x86-64\n\nDYNAMIC SYMBOL TABLE:\n");
        t += "0000000000000000      DF *UND*\t0000000000000000 (GLIBC_2.2.5) free\n";
        t += "0000000000000000  w   D  *UND*\t0000000000000000  Base        __gmon_start__\n";
        for (i, n) in names.iter().enumerate() {
            t += &format!("{:016x} g    DF .text\t0000000000000006  Base        {n}\n", 0x11000 + 16 * i);
        }
        t
    }

    #[test]
    fn the_34_functions_pass_and_anything_more_or_less_is_refused_by_name() {
        assert_eq!(exports_verdict(&table(&EXPORTED)), Ok(()));
        let mut more = EXPORTED.to_vec();
        more.push("callback_log");
        let e = exports_verdict(&table(&more)).unwrap_err();
        assert!(e.contains("also exports [callback_log] and lacks []"), "{e}");
        let e = exports_verdict(&table(&EXPORTED[1..])).unwrap_err();
        assert!(e.contains("lacks [fmi2GetTypesPlatform]"), "{e}");
        // An exported data object counts too.
        let object = table(&EXPORTED) + "0000000000020000 g    DO .data\t0000000000000008  Base        some_table\n";
        assert!(exports_verdict(&object).unwrap_err().contains("[some_table]"));
    }
}

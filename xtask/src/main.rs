//! Builds and packages the FMU.
//!
//! ```text
//! cargo xtask package [--plain] [--platforms=P,...]        build the library and write target/fmu/ParticleDrag.fmu
//! cargo xtask scene FILE... [--plain] [--platforms=P,...]  build each scene file into target/fmu/<model name>.fmu
//!                                                          (FILE relative to the current directory)
//! cargo xtask platforms                   say which platforms this machine can build, and what the others need
//! cargo xtask libraries [--out=DIR]       build and check every platform's library into DIR (target/libraries),
//!                                         for the particle-drag-fmu command
//! cargo xtask wheels [--out=DIR]          those libraries, then the command's pip wheel for each of the
//!                                         platforms as a host, into DIR (target/wheels; scripts/wheel)
//! cargo xtask description                 rewrite the checked-in descriptions under modelDescription/
//! cargo xtask variables [FILE]            print a scene's variable table (Markdown; default scene)
//! cargo xtask effects                     print the effects' scene keys (Markdown, from their specs)
//! ```
//!
//! Every FMU holds the same shared library, named after the scene's model name (as FMI requires:
//! binaries/<platform>/<modelIdentifier>.<so|dll|dylib>), and the scene file itself as
//! `resources/scene.toml`, which the library reads at fmi2Instantiate, and its reference results
//! (fmi-ls-ref: the default experiment run at packaging time, `packaging/src/reference.rs`; the
//! alias runs xtask in release for that). The default `ParticleDrag.fmu` is the scene
//! `examples/scenes/particle-drag.toml`.
//!
//! By default `target/fmu/<Name>.fmu` carries `binaries/linux64` (x86-64, glibc 2.17),
//! `binaries/win64` and `binaries/darwin64` (universal x86-64 + arm64), and
//! `target/fmu-aarch64/<Name>-aarch64.fmu` carries the ARM Linux library in `binaries/linux64`
//! (see [`platform`] for how each is built and why). `--platforms=linux64,win64` builds only
//! those, `--platforms=available` every one this machine has the tools for; `--plain` builds the linux64 library with the host toolchain instead (faster, but
//! needs this host's glibc) and writes into `target/fmu-plain/`, so that it never replaces a
//! portable FMU. cargo-zigbuild and zig are taken from the project's `.venv` (scripts/setup
//! installs them there) when they are not on PATH. Every library's exports are checked
//! ([`exports`]) before it is packaged. The archive is reproducible: fixed entry order,
//! timestamps and permissions.

mod exports;
mod platform;
mod wheel;

use std::fs;
use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};

use particle_drag_fmu::docs;
use particle_drag_fmu::model::layout::Layout;
use particle_drag_fmu::scene::DEFAULT_SCENE_FILE;
use particle_drag_packaging::{Library, Loaded, Platform};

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

/// Builds the linux64 library with the host toolchain (`--plain`).
fn build_plain() -> Result<PathBuf, String> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let status = Command::new(cargo)
        .args(["build", "--release", "--package", "particle-drag-fmu", "--lib", "--manifest-path"])
        .arg(root().join("Cargo.toml"))
        .env("CARGO_TARGET_DIR", target_dir())
        .status()
        .map_err(|e| format!("cannot run cargo: {e}"))?;
    if !status.success() {
        return Err("cargo build failed".into());
    }
    Ok(target_dir().join("release/libparticle_drag_fmu.so"))
}

/// Builds and checks the library of every platform in `platforms` (all toolchains found first,
/// so that a missing one stops the packaging before any build).
fn build_libraries(platforms: &[Platform], plain: bool) -> Result<Vec<Library>, String> {
    let built = if plain {
        vec![(Platform::Linux64, build_plain()?)]
    } else {
        let mut tools = Vec::with_capacity(platforms.len());
        for &platform in platforms {
            let toolchain = platform::toolchain(platform).map_err(|missing| {
                format!(
                    "{} cannot be built here: it needs {missing}. scripts/setup installs what it can; \
                     `cargo xtask platforms` says what each platform needs, and --platforms= leaves one out",
                    platform.name()
                )
            })?;
            tools.push((platform, toolchain));
        }
        let mut built = Vec::with_capacity(tools.len());
        for (platform, toolchain) in tools {
            built.push((platform, platform::build(platform, &toolchain)?));
        }
        built
    };
    built
        .into_iter()
        .map(|(platform, path)| {
            exports::check(platform, &path)?;
            let bytes = fs::read(&path).map_err(|e| format!("{}: {e}", path.display()))?;
            Ok(Library { platform, bytes })
        })
        .collect()
}

/// Prints which platforms this machine can build, and what each other one needs.
fn report_platforms() -> Result<(), String> {
    for platform in Platform::ALL {
        match platform::toolchain(platform) {
            Ok(_) => println!("{:<9} ok", platform.name()),
            Err(missing) => println!("{:<9} missing {missing}", platform.name()),
        }
    }
    Ok(())
}

/// Loads every scene in `paths`, refusing two with one model name: their FMUs and descriptions
/// would overwrite each other.
fn load_all(paths: &[PathBuf]) -> Result<Vec<Loaded>, String> {
    let mut seen = std::collections::BTreeMap::new();
    let mut loaded = Vec::with_capacity(paths.len());
    for path in paths {
        let scene = Loaded::read(path)?;
        if let Some(first) = seen.insert(scene.name().to_string(), path.clone()) {
            return Err(format!(
                "{} and {} both name the model {}: one would overwrite the other's FMU",
                first.display(),
                path.display(),
                scene.name()
            ));
        }
        loaded.push(scene);
    }
    Ok(loaded)
}

/// Builds the libraries once and packages every scene in `paths` (all checked before the build).
fn package(paths: &[PathBuf], platforms: &[Platform], plain: bool) -> Result<(), String> {
    let scenes = load_all(paths)?;
    let libraries = build_libraries(platforms, plain)?;
    for scene in scenes {
        for fmu in scene.fmus(&libraries)? {
            let folder = match (plain, fmu.aarch64) {
                (true, _) => "fmu-plain",
                (false, false) => "fmu",
                (false, true) => "fmu-aarch64",
            };
            println!("wrote {}", fmu.write(&target_dir().join(folder))?.display());
        }
    }
    Ok(())
}

/// Builds and checks the library of every platform in `platforms` and writes each into `out`
/// as `<platform>.<extension>`: what the `particle-drag-fmu` command embeds (scripts/wheel).
fn write_libraries(platforms: &[Platform], out: &Path) -> Result<(), String> {
    fs::create_dir_all(out).map_err(|e| format!("{}: {e}", out.display()))?;
    for library in build_libraries(platforms, false)? {
        let p = library.platform;
        let file = out.join(format!("{}.{}", p.name(), p.extension()));
        fs::write(&file, &library.bytes).map_err(|e| format!("{}: {e}", file.display()))?;
        println!("wrote {}", file.display());
    }
    Ok(())
}

/// Writes every platform's library into `target/libraries`, then one wheel of the command for
/// each of `platforms` as its host into `out` (emptied of wheels first), each wheel carrying
/// every library.
fn write_wheels(platforms: &[Platform], out: &Path) -> Result<(), String> {
    let libraries = target_dir().join("libraries");
    if libraries.exists() {
        fs::remove_dir_all(&libraries).map_err(|e| format!("{}: {e}", libraries.display()))?;
    }
    write_libraries(platforms, &libraries)?;
    fs::create_dir_all(out).map_err(|e| format!("{}: {e}", out.display()))?;
    let out = out.canonicalize().map_err(|e| format!("{}: {e}", out.display()))?;
    for entry in fs::read_dir(&out).map_err(|e| format!("{}: {e}", out.display()))?.flatten() {
        if entry.path().extension().is_some_and(|x| x == "whl") {
            fs::remove_file(entry.path()).map_err(|e| format!("{}: {e}", entry.path().display()))?;
        }
    }
    for &host in platforms {
        wheel::build(host, &platform::toolchain(host)?, &libraries, &out)?;
    }
    let mut wheels: Vec<PathBuf> = fs::read_dir(&out)
        .map_err(|e| format!("{}: {e}", out.display()))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "whl"))
        .collect();
    wheels.sort();
    for wheel in wheels {
        println!("wrote {}", wheel.display());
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

/// The platforms of `--platforms=a,b` (every platform without it; with `available`, every one
/// this machine can build, and a line for each other).
fn platforms_arg(args: &[String]) -> Result<Vec<Platform>, String> {
    match args.iter().find_map(|a| a.strip_prefix("--platforms=")) {
        None => Ok(Platform::ALL.to_vec()),
        Some("available") => Ok(Platform::ALL
            .into_iter()
            .filter(|&p| match platform::toolchain(p) {
                Ok(_) => true,
                Err(missing) => {
                    eprintln!("xtask: {} not built: it needs {missing}", p.name());
                    false
                }
            })
            .collect()),
        Some(list) => list.split(',').map(Platform::named).collect(),
    }
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let plain = args.iter().any(|a| a == "--plain");
    let files: Vec<PathBuf> = args.iter().skip(1).filter(|a| !a.starts_with("--")).map(PathBuf::from).collect();
    let result = platforms_arg(&args).and_then(|platforms| match args.first().map(String::as_str) {
        Some("package") => package(&[root().join(DEFAULT_SCENE_FILE)], &platforms, plain),
        Some("scene") if !files.is_empty() => package(&files, &platforms, plain),
        Some("platforms") => report_platforms(),
        Some("libraries") => {
            let out = args.iter().find_map(|a| a.strip_prefix("--out=")).unwrap_or("target/libraries");
            write_libraries(&platforms, Path::new(out))
        }
        Some("wheels") => {
            let out = args.iter().find_map(|a| a.strip_prefix("--out=")).map(PathBuf::from);
            write_wheels(&platforms, &out.unwrap_or_else(|| target_dir().join("wheels")))
        }
        Some("description") => write_descriptions(),
        Some("effects") => {
            print!("{}", docs::effect_table_markdown());
            Ok(())
        }
        Some("variables") => {
            let path = files.first().cloned().unwrap_or_else(|| root().join(DEFAULT_SCENE_FILE));
            Loaded::read(&path).map(|scene| print!("{}", docs::variable_table_markdown(&scene.layout)))
        }
        _ => Err("usage: cargo xtask package [--plain] [--platforms=P,...] | scene FILE... [--plain] \
                  [--platforms=P,...] | platforms | libraries [--platforms=P,...] [--out=DIR] | \
                  wheels [--platforms=P,...] [--out=DIR] | description | variables [FILE] | effects"
            .into()),
    });
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("xtask: {e}");
            ExitCode::FAILURE
        }
    }
}

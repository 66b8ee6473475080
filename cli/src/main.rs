//! `particle-drag-fmu`: builds and checks scene FMUs with the libraries it carries, no Rust needed.
//!
//! ```text
//! particle-drag-fmu build SCENE.toml [-o DIR]   write DIR/<Name>.fmu and DIR/<Name>-aarch64.fmu (DIR: .)
//! particle-drag-fmu check SCENE.toml            check a scene: what its FMU will have, or FILE:LINE: key: what
//! particle-drag-fmu schema                      the scene file's keys and the effects' (Markdown)
//! particle-drag-fmu --version                   the version and the platforms it carries
//! ```
//!
//! The FMUs are byte for byte what `cargo xtask scene` writes from the same libraries: both go
//! through `particle-drag-packaging`. The libraries are embedded when the command is built
//! (scripts/wheel; see build.rs).

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use particle_drag_fmu::docs;
use particle_drag_packaging::{Library, Loaded, Platform};

include!(concat!(env!("OUT_DIR"), "/libraries.rs"));

/// The scene file's key tables, from the book's pages (the same text the docs show).
const SCENES_PAGE: &str = include_str!("../../docs/scenes.md");
const CLOUDS_PAGE: &str = include_str!("../../docs/clouds.md");

const USAGE: &str = "usage: particle-drag-fmu build SCENE.toml [-o DIR] | check SCENE.toml | schema | --version";

/// The libraries this command carries.
fn libraries() -> Result<Vec<Library>, String> {
    if LIBRARIES.is_empty() {
        return Err("this particle-drag-fmu carries no FMU library: build it with scripts/wheel".into());
    }
    LIBRARIES
        .iter()
        .map(|(name, bytes)| Ok(Library { platform: Platform::named(name)?, bytes: bytes.to_vec() }))
        .collect()
}

fn build(scene: &Path, out: &Path) -> Result<(), String> {
    let loaded = Loaded::read(scene)?;
    let libraries = libraries()?;
    for fmu in loaded.fmus(&libraries)? {
        println!("wrote {}", fmu.write(out)?.display());
    }
    Ok(())
}

fn check(scene: &Path) -> Result<(), String> {
    let loaded = Loaded::read(scene)?;
    let variables = loaded.layout.variables.len();
    println!("{}: ok: {} ({variables} variables, GUID {})", scene.display(), loaded.name(), loaded.description.guid);
    Ok(())
}

/// The part of a Markdown `page` under the heading line `heading`, up to the next heading.
fn section<'a>(page: &'a str, heading: &str) -> &'a str {
    let Some(start) = page.find(heading) else { return "" };
    let body = &page[start..];
    let end = body[heading.len()..].find("\n#").map_or(body.len(), |i| i + heading.len() + 1);
    body[..end].trim_end()
}

fn schema() -> Result<(), String> {
    println!("{}\n", section(SCENES_PAGE, "### The scene file"));
    println!("{}\n", section(CLOUDS_PAGE, "### The `[cloud]` table"));
    println!("### The effects\n\n{}", docs::effect_table_markdown());
    Ok(())
}

fn version() -> Result<(), String> {
    let platforms: Vec<&str> = LIBRARIES.iter().map(|(name, _)| *name).collect();
    let carried = if platforms.is_empty() { "none".to_string() } else { platforms.join(", ") };
    println!("particle-drag-fmu {} (FMI 2.0 Co-Simulation; libraries: {carried})", env!("CARGO_PKG_VERSION"));
    Ok(())
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let words: Vec<&str> = args.iter().map(String::as_str).collect();
    let result = match words.as_slice() {
        ["build", scene] => build(Path::new(scene), Path::new(".")),
        ["build", scene, "-o", out] | ["build", "-o", out, scene] => build(Path::new(scene), &PathBuf::from(out)),
        ["check", scene] => check(Path::new(scene)),
        ["schema"] => schema(),
        ["--version"] | ["-V"] => version(),
        ["--help"] | ["-h"] | [] => {
            println!("{USAGE}");
            Ok(())
        }
        _ => Err(USAGE.into()),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("particle-drag-fmu: {e}");
            ExitCode::FAILURE
        }
    }
}

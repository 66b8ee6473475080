//! A scene's FMUs, written around prebuilt libraries: what `cargo xtask scene` and the
//! `particle-drag-fmu` command (the pip wheel) share, so that both write the same bytes.
//!
//! `<Name>.fmu` holds `modelDescription.xml`, `documentation/index.html`, the scene itself as
//! `resources/scene.toml`, and one library per platform FMI 2.0 names (`binaries/linux64`,
//! `binaries/win64`, `binaries/darwin64`), each named after the model as FMI requires;
//! `<Name>-aarch64.fmu` holds the same with the ARM Linux library in `binaries/linux64` (FMI 2.0
//! has no folder for it, and fmpy maps aarch64 to linux64). Both carry the FMU's reference results
//! as the Modelica Reference-FMUs do (fmi-ls-ref, draft 1.0.0-alpha.1, see [`reference`]). The
//! archives are reproducible: sorted entries, fixed timestamps and permissions.

#![deny(missing_docs)]

pub mod reference;

use std::io::Write;
use std::path::{Path, PathBuf};

use particle_drag_fmu::description::Description;
use particle_drag_fmu::docs;
use particle_drag_fmu::model::layout::Layout;
use particle_drag_fmu::scene::Scene;
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, DateTime, System, ZipWriter};

/// A platform of the FMU's binaries.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Platform {
    /// x86-64 Linux, glibc 2.17 or newer.
    Linux64,
    /// x86-64 Windows.
    Win64,
    /// macOS on x86-64 (10.12 or newer) and arm64 (11.0 or newer), one universal library.
    Darwin64,
    /// 64-bit ARM Linux, glibc 2.17 or newer: an FMU of its own.
    Aarch64,
}

impl Platform {
    /// Every platform, in build order.
    pub const ALL: [Platform; 4] = [Platform::Linux64, Platform::Win64, Platform::Darwin64, Platform::Aarch64];

    /// The name `--platforms` takes and messages use.
    pub fn name(self) -> &'static str {
        match self {
            Platform::Linux64 => "linux64",
            Platform::Win64 => "win64",
            Platform::Darwin64 => "darwin64",
            Platform::Aarch64 => "aarch64",
        }
    }

    /// The platform named `name`.
    pub fn named(name: &str) -> Result<Platform, String> {
        Platform::ALL.into_iter().find(|p| p.name() == name).ok_or_else(|| {
            let names: Vec<&str> = Platform::ALL.iter().map(|p| p.name()).collect();
            format!("no platform {name:?} (platforms: {})", names.join(", "))
        })
    }

    /// The folder under `binaries/` that holds this platform's library.
    pub fn fmi_folder(self) -> &'static str {
        match self {
            Platform::Linux64 | Platform::Aarch64 => "linux64",
            Platform::Win64 => "win64",
            Platform::Darwin64 => "darwin64",
        }
    }

    /// The library's file extension.
    pub fn extension(self) -> &'static str {
        match self {
            Platform::Linux64 | Platform::Aarch64 => "so",
            Platform::Win64 => "dll",
            Platform::Darwin64 => "dylib",
        }
    }

    /// What the FMU's file name adds to the model name: the ARM Linux FMU is `<Name>-aarch64.fmu`.
    pub fn fmu_suffix(self) -> &'static str {
        if self == Platform::Aarch64 { "-aarch64" } else { "" }
    }
}

/// One platform's library, built and checked.
pub struct Library {
    /// Its platform.
    pub platform: Platform,
    /// The shared library's bytes.
    pub bytes: Vec<u8>,
}

/// A scene with its layout and description.
pub struct Loaded {
    /// The scene, with its text.
    pub scene: Scene,
    /// Its variables.
    pub layout: Layout,
    /// Its model description.
    pub description: Description,
}

impl Loaded {
    /// The scene of `text`, whose errors name `file`.
    pub fn parse(file: &str, text: &str) -> Result<Loaded, String> {
        let scene = Scene::parse(file, text).map_err(|e| e.to_string())?;
        let layout = Layout::build(&scene).map_err(|e| e.to_string())?;
        let description = Description::of(&layout);
        Ok(Loaded { scene, layout, description })
    }

    /// The scene in the file at `path`; its errors name `path` as given.
    pub fn read(path: &Path) -> Result<Loaded, String> {
        let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
        Loaded::parse(&path.display().to_string(), &text)
    }

    /// The model name, which names the FMU and its libraries.
    pub fn name(&self) -> &str {
        &self.layout.name
    }

    /// The FMUs of this scene around `libraries`: `<Name>.fmu` with every platform but ARM
    /// Linux, and `<Name>-aarch64.fmu` with that one; an FMU none of whose libraries is given
    /// is left out.
    ///
    /// Runs the scene's default experiment first, for its reference results; an error there
    /// (a scene that cannot run from its start values) is an error here.
    pub fn fmus(&self, libraries: &[Library]) -> Result<Vec<Fmu>, String> {
        let name = self.name();
        let mut common = vec![
            ("modelDescription.xml".to_string(), self.description.xml.as_bytes().to_vec()),
            ("documentation/index.html".to_string(), docs::index_html(&self.layout, &self.description).into_bytes()),
            ("resources/scene.toml".to_string(), self.scene.text.as_bytes().to_vec()),
        ];
        common.extend(reference::entries(self)?);
        let mut fmus = Vec::new();
        for suffix in ["", Platform::Aarch64.fmu_suffix()] {
            let mut entries = common.clone();
            for library in libraries.iter().filter(|l| l.platform.fmu_suffix() == suffix) {
                let p = library.platform;
                entries.push((format!("binaries/{}/{name}.{}", p.fmi_folder(), p.extension()), library.bytes.clone()));
            }
            if entries.len() > common.len() {
                fmus.push(Fmu { file_name: format!("{name}{suffix}.fmu"), aarch64: !suffix.is_empty(), entries });
            }
        }
        Ok(fmus)
    }
}

/// One FMU archive, before it is written.
pub struct Fmu {
    /// `<Name>.fmu` or `<Name>-aarch64.fmu`.
    pub file_name: String,
    /// Whether this is the ARM Linux FMU.
    pub aarch64: bool,
    /// Archive path and bytes of every entry.
    pub entries: Vec<(String, Vec<u8>)>,
}

impl Fmu {
    /// Writes the archive into `dir` (created if missing) and returns its path.
    pub fn write(&self, dir: &Path) -> Result<PathBuf, String> {
        std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
        let path = dir.join(&self.file_name);
        write_zip(&path, &self.entries)?;
        Ok(path)
    }
}

/// Writes `entries` (archive path, bytes) as a reproducible zip.
fn write_zip(path: &Path, entries: &[(String, Vec<u8>)]) -> Result<(), String> {
    let file = std::fs::File::create(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut zip = ZipWriter::new(file);
    let options = SimpleFileOptions::default()
        .compression_method(CompressionMethod::Deflated)
        .last_modified_time(DateTime::default())
        .unix_permissions(0o644)
        // "Made by Unix" on every host: the zip crate writes the host's system by default, and
        // the wheel's command on Windows must write the same bytes as on Linux.
        .system(System::Unix);
    let mut sorted: Vec<_> = entries.iter().collect();
    sorted.sort_by(|a, b| a.0.cmp(&b.0));
    for (name, bytes) in sorted {
        zip.start_file(name.as_str(), options).map_err(|e| e.to_string())?;
        zip.write_all(bytes).map_err(|e| e.to_string())?;
    }
    zip.finish().map_err(|e| e.to_string())?;
    Ok(())
}

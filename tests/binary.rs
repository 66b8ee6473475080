//! Checks of the packaged `.fmu` as a file: its layout, the shared library's exports, the glibc
//! symbol versions it needs and the libraries it links.
//!
//! The library must load on every Linux an FMI master still runs on (RHEL 8 has glibc 2.28,
//! older cluster nodes less), so nothing newer than GLIBC_2.17, the manylinux2014 baseline.

use std::io::Read;
use std::path::PathBuf;
use std::process::Command;

// The 34 functions of the FMI 2.0 Co-Simulation API (fmi2Functions.h, common and CS parts), as
// the library lists them for its packager; `src/fmi2/mod.rs` checks each one's signature against
// the standard header's typedef at compile time.
use particle_drag_fmu::fmi2::EXPORTED;

/// The only libraries the FMU may need at run time.
const ALLOWED_NEEDED: [&str; 6] =
    ["libc.so.6", "libm.so.6", "libgcc_s.so.1", "libpthread.so.0", "libdl.so.2", "ld-linux-x86-64.so.2"];

/// The platforms in `<Name>.fmu` besides linux64, as (folder, library extension): every one the
/// packager builds, less those `PARTICLE_DRAG_MISSING_PLATFORMS` names (scripts/test sets it to
/// what `cargo xtask platforms` could not build here, and says so).
fn other_platforms() -> Vec<(&'static str, &'static str)> {
    let missing = std::env::var("PARTICLE_DRAG_MISSING_PLATFORMS").unwrap_or_default();
    [("win64", "dll"), ("darwin64", "dylib")]
        .into_iter()
        .filter(|(folder, _)| !missing.split([' ', ',']).any(|m| m == *folder))
        .collect()
}

/// The archive entries of scene `name`'s main FMU.
fn entries_of(name: &str) -> Vec<String> {
    let mut want: Vec<String> = std::iter::once(format!("binaries/linux64/{name}.so"))
        .chain(other_platforms().into_iter().map(|(folder, ext)| format!("binaries/{folder}/{name}.{ext}")))
        .chain(["documentation/index.html", "modelDescription.xml", "resources/scene.toml"].map(String::from))
        .chain([
            "extra/org.fmi-standard.fmi-ls-ref/fmi-ls-manifest.xml".to_string(),
            format!("extra/org.fmi-standard.fmi-ls-ref/{name}_out.csv"),
        ])
        .collect();
    want.sort();
    want
}

fn fmu_path() -> PathBuf {
    std::env::var_os("PARTICLE_DRAG_FMU")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("target/fmu/ParticleDrag.fmu"))
}

fn archive() -> zip::ZipArchive<std::fs::File> {
    let path = fmu_path();
    let file = std::fs::File::open(&path)
        .unwrap_or_else(|e| panic!("{}: {e} (run `cargo xtask package` first)", path.display()));
    zip::ZipArchive::new(file).expect("the .fmu is a zip archive")
}

/// The packaged shared library, extracted to a temporary file of its own for test `tag`.
fn extracted_library(tag: &str) -> PathBuf {
    let mut zip = archive();
    let mut entry = zip.by_name("binaries/linux64/ParticleDrag.so").expect("binaries/linux64/ParticleDrag.so");
    let mut bytes = Vec::new();
    entry.read_to_end(&mut bytes).unwrap();
    let path = std::env::temp_dir().join(format!("ParticleDrag-{tag}-{}.so", std::process::id()));
    std::fs::write(&path, bytes).unwrap();
    path
}

fn objdump(args: &[&str], library: &PathBuf) -> String {
    let out = Command::new("objdump").args(args).arg(library).output().expect("objdump (binutils) is installed");
    assert!(out.status.success(), "objdump {args:?} failed");
    String::from_utf8_lossy(&out.stdout).into_owned()
}

#[test]
fn archive_has_the_standard_layout() {
    let zip = archive();
    let mut names: Vec<&str> = zip.file_names().collect();
    names.sort();
    assert_eq!(names, entries_of("ParticleDrag"));
}

#[test]
fn packaged_description_is_the_generated_one() {
    let mut zip = archive();
    let mut text = String::new();
    zip.by_name("modelDescription.xml").unwrap().read_to_string(&mut text).unwrap();
    assert_eq!(text, particle_drag_fmu::description::model_description());
}

#[test]
fn exports_exactly_the_34_fmi2_functions() {
    let lib = extracted_library("exports");
    let table = objdump(&["-T"], &lib);
    let mut exported: Vec<String> = table
        .lines()
        .filter(|l| l.contains(" DF ") && !l.contains("*UND*"))
        .filter_map(|l| l.split_whitespace().last().map(str::to_string))
        .collect();
    exported.sort();
    let mut want: Vec<String> = EXPORTED.iter().map(|s| s.to_string()).collect();
    want.sort();
    assert_eq!(exported, want);
    // No exported data objects either.
    let objects: Vec<&str> = table.lines().filter(|l| l.contains(" DO ") && !l.contains("*UND*")).collect();
    assert!(objects.is_empty(), "unexpected exported objects: {objects:?}");
    std::fs::remove_file(lib).ok();
}

#[test]
fn needs_nothing_newer_than_glibc_2_17() {
    let lib = extracted_library("glibc");
    let table = objdump(&["-T"], &lib);
    let mut newest = (0u32, 0u32);
    for word in table.split_whitespace() {
        let word = word.trim_matches(|c| c == '(' || c == ')');
        if let Some(version) = word.strip_prefix("GLIBC_") {
            let mut parts = version.split('.').map(|p| p.parse::<u32>().unwrap_or(0));
            let v = (parts.next().unwrap_or(0), parts.next().unwrap_or(0));
            assert!(v <= (2, 17), "needs GLIBC_{version}: {}", table.lines().find(|l| l.contains(word)).unwrap_or(""));
            newest = newest.max(v);
        }
    }
    assert!(newest >= (2, 2), "no GLIBC versions found at all: is this the right file?");
    std::fs::remove_file(lib).ok();
}

#[test]
fn links_only_the_c_runtime() {
    let lib = extracted_library("needed");
    let headers = objdump(&["-p"], &lib);
    let needed: Vec<&str> = headers.lines().filter_map(|l| l.trim().strip_prefix("NEEDED")).map(str::trim).collect();
    assert!(!needed.is_empty());
    for n in &needed {
        assert!(ALLOWED_NEEDED.contains(n), "unexpected NEEDED library {n}");
    }
    std::fs::remove_file(lib).ok();
}

#[test]
fn packaged_documentation_describes_every_variable_and_method() {
    let mut zip = archive();
    let mut html = String::new();
    zip.by_name("documentation/index.html").unwrap().read_to_string(&mut html).unwrap();
    for v in &particle_drag_fmu::description::default_layout().variables {
        assert!(html.contains(&format!("<code>{}</code>", v.name)), "{} missing", v.name);
    }
    for m in particle_drag_fmu::solver::MethodKind::ALL {
        assert!(html.contains(&format!("<code>{}</code>", m.name())), "{} missing", m.name());
    }
    assert!(html.contains(particle_drag_fmu::description::guid()));
}

#[test]
fn every_example_scene_fmu_holds_the_same_library_under_its_own_name_and_its_scene() {
    // One binary serves every scene, so the checks above on ParticleDrag.so hold for each.
    let library = |zip: &mut zip::ZipArchive<std::fs::File>, name: &str| {
        let mut bytes = Vec::new();
        zip.by_name(name).unwrap_or_else(|e| panic!("{name}: {e}")).read_to_end(&mut bytes).unwrap();
        bytes
    };
    let reference = library(&mut archive(), "binaries/linux64/ParticleDrag.so");
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let mut scenes: Vec<PathBuf> = std::fs::read_dir(root.join("examples/scenes"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .collect();
    scenes.sort();
    for scene in scenes {
        let text = std::fs::read_to_string(&scene).unwrap();
        let parsed = particle_drag_fmu::scene::Scene::parse(&scene.display().to_string(), &text).unwrap();
        let fmu = root.join("target/fmu").join(format!("{}.fmu", parsed.name));
        let file = std::fs::File::open(&fmu)
            .unwrap_or_else(|e| panic!("{}: {e} (run `cargo xtask scene examples/scenes/*.toml`)", fmu.display()));
        let mut zip = zip::ZipArchive::new(file).unwrap();
        let mut names: Vec<String> = zip.file_names().map(str::to_string).collect();
        names.sort();
        assert_eq!(names, entries_of(&parsed.name), "{}", fmu.display());
        let so = format!("binaries/linux64/{}.so", parsed.name);
        assert!(library(&mut zip, &so) == reference, "{}: the library differs from ParticleDrag.so", fmu.display());
        for (folder, ext) in other_platforms() {
            let theirs = library(&mut zip, &format!("binaries/{folder}/{}.{ext}", parsed.name));
            let default = library(&mut archive(), &format!("binaries/{folder}/ParticleDrag.{ext}"));
            assert!(theirs == default, "{}: the {folder} library differs from ParticleDrag's", fmu.display());
        }
        if !std::env::var("PARTICLE_DRAG_MISSING_PLATFORMS").unwrap_or_default().contains("aarch64") {
            // The ARM Linux FMU: the same description, documentation and scene, and an aarch64
            // library where fmpy looks for it on such a machine.
            let arm = root.join("target/fmu-aarch64").join(format!("{}-aarch64.fmu", parsed.name));
            let file = std::fs::File::open(&arm).unwrap_or_else(|e| panic!("{}: {e}", arm.display()));
            let mut arm_zip = zip::ZipArchive::new(file).unwrap();
            let mut arm_names: Vec<String> = arm_zip.file_names().map(str::to_string).collect();
            arm_names.sort();
            let mut want = vec![so.clone(), "documentation/index.html".into()];
            want.push(format!("extra/org.fmi-standard.fmi-ls-ref/{}_out.csv", parsed.name));
            want.push("extra/org.fmi-standard.fmi-ls-ref/fmi-ls-manifest.xml".into());
            want.extend(["modelDescription.xml".into(), "resources/scene.toml".into()]);
            assert_eq!(arm_names, want, "{}", arm.display());
            for name in &want[1..] {
                assert!(library(&mut arm_zip, name) == library(&mut zip, name), "{}: {name} differs", arm.display());
            }
            // e_machine 183: AArch64.
            assert_eq!(library(&mut arm_zip, &so)[18..20], [183, 0], "{}: not an aarch64 library", arm.display());
        }
        let mut packed = String::new();
        zip.by_name("resources/scene.toml").unwrap().read_to_string(&mut packed).unwrap();
        assert_eq!(packed, text, "{}: resources/scene.toml is not the scene file", fmu.display());
    }
}

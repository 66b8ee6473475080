//! The generated model descriptions of the default scene and of every example scene: typed round
//! trip through fmi-schema, the checked-in copies, the docs' variable table and the GUID.

use std::path::{Path, PathBuf};

use fmi_schema::fmi2::{self as schema, Fmi2ModelDescription, ScalarVariableElement};
use particle_drag_fmu::description::{CO_SIMULATION_FLAGS, Description, default_layout, guid, model_description};
use particle_drag_fmu::docs::{effect_table_markdown, variable_table_markdown};
use particle_drag_fmu::model::LogCategory;
use particle_drag_fmu::model::layout::Layout;
use particle_drag_fmu::model::variables::{BaseType, Causality, Initial, Variability};
use particle_drag_fmu::scene::Scene;

fn root_file(name: &str) -> String {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join(name);
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// Every example scene with its layout and description.
fn scenes() -> Vec<(PathBuf, Layout, Description)> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/scenes");
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .collect();
    files.sort();
    assert!(files.len() >= 5, "{files:?}");
    files
        .into_iter()
        .map(|path| {
            let text = std::fs::read_to_string(&path).unwrap();
            let scene = Scene::parse(&path.display().to_string(), &text).unwrap_or_else(|e| panic!("{e}"));
            let layout = Layout::build(&scene).unwrap_or_else(|e| panic!("{e}"));
            let description = Description::of(&layout);
            (path, layout, description)
        })
        .collect()
}

fn parsed(description: &Description) -> Fmi2ModelDescription {
    fmi_schema::deserialize(&description.xml).expect("fmi-schema parses the generated description")
}

#[test]
fn every_scene_parses_back_to_its_variable_layout() {
    for (path, layout, description) in scenes() {
        round_trip(&path, &layout, &description);
    }
}

fn round_trip(path: &Path, layout: &Layout, description: &Description) {
    let md = parsed(description);
    assert_eq!(md.fmi_version, "2.0");
    assert_eq!(md.guid, description.guid);
    assert_eq!(md.model_name, layout.name, "{}", path.display());
    let cs = md.co_simulation.as_ref().expect("a CoSimulation element");
    assert_eq!(cs.model_identifier, layout.name);
    assert_eq!(cs.can_handle_variable_communication_step_size, Some(true));
    assert_eq!(cs.can_get_and_set_fmu_state, Some(true));
    assert_eq!(cs.can_serialize_fmu_state, Some(true));
    let all: Vec<_> = layout.all().map(|v| v.into_owned()).collect();
    assert_eq!(md.model_variables.variables.len(), all.len());
    for (vr, (sv, v)) in md.model_variables.variables.iter().zip(&all).enumerate() {
        assert_eq!(sv.name, v.name);
        assert_eq!(sv.value_reference as usize, vr, "{}", v.name);
        assert_eq!(sv.description.as_deref(), Some(v.description.as_str()));
        let causality = match v.causality {
            Causality::Parameter => schema::Causality::Parameter,
            Causality::Input => schema::Causality::Input,
            Causality::Output => schema::Causality::Output,
            Causality::CalculatedParameter => schema::Causality::CalculatedParameter,
        };
        assert_eq!(sv.causality, causality, "{}", v.name);
        let variability = match v.variability {
            Variability::Fixed => schema::Variability::Fixed,
            Variability::Discrete => schema::Variability::Discrete,
            Variability::Continuous => schema::Variability::Continuous,
        };
        assert_eq!(sv.variability, Some(variability), "{}", v.name);
        let initial = v.initial.map(|i| match i {
            Initial::Exact => schema::Initial::Exact,
            Initial::Calculated => schema::Initial::Calculated,
        });
        assert_eq!(sv.initial, initial, "{}", v.name);
        match (&sv.elem, v.base) {
            (ScalarVariableElement::Real(r), BaseType::Real) => assert_eq!(r.start, v.start, "{}", v.name),
            (ScalarVariableElement::Integer(i), BaseType::Integer) => {
                assert_eq!(i.start.map(f64::from), v.start, "{}", v.name)
            }
            (ScalarVariableElement::Boolean(b), BaseType::Boolean) => {
                assert_eq!(b.start, v.start.map(|s| s != 0.0), "{}", v.name)
            }
            // fmi-schema 0.8 keeps no attributes of <Enumeration>; the pytest suite checks them.
            (ScalarVariableElement::Enumeration, BaseType::Enumeration) => {}
            (other, base) => panic!("{}: element {other:?} for a {base:?}", v.name),
        }
    }
}

#[test]
fn every_scene_lists_every_output_with_its_dependencies() {
    for (_, layout, description) in scenes() {
        model_structure(&layout, &description);
    }
}

fn model_structure(layout: &Layout, description: &Description) {
    let variables: Vec<_> = layout.all().map(|v| v.into_owned()).collect();
    let md = parsed(description);
    let outputs: Vec<usize> =
        variables.iter().enumerate().filter(|(_, v)| v.causality == Causality::Output).map(|(i, _)| i + 1).collect();
    let listed: Vec<usize> = md.model_structure.outputs.unknowns.iter().map(|u| u.index as usize).collect();
    assert_eq!(listed, outputs);
    // InitialUnknowns: the outputs and the calculated parameters (FMI 2.0, 2.2.8).
    let unknowns: Vec<usize> = variables
        .iter()
        .enumerate()
        .filter(|(_, v)| matches!(v.causality, Causality::Output | Causality::CalculatedParameter))
        .map(|(i, _)| i + 1)
        .collect();
    let initial: Vec<usize> = md.model_structure.initial_unknowns.unknowns.iter().map(|u| u.index as usize).collect();
    assert_eq!(initial, unknowns);
    for u in &md.model_structure.outputs.unknowns {
        let v = &variables[u.index as usize - 1];
        for d in &u.dependencies {
            assert_eq!(variables[*d as usize - 1].causality, Causality::Input, "{} depends on a non-input", v.name);
        }
    }
    for u in &md.model_structure.initial_unknowns.unknowns {
        let v = &variables[u.index as usize - 1];
        let want: std::collections::BTreeSet<u32> = v.depends_on.iter().map(|d| *d + 1).collect();
        let got: std::collections::BTreeSet<u32> = u.dependencies.iter().copied().collect();
        assert_eq!(got, want, "{}", v.name);
    }
}

#[test]
fn units_and_log_categories_are_declared() {
    for (path, layout, description) in scenes() {
        let md = parsed(&description);
        let units = &md.unit_definitions.as_ref().expect("UnitDefinitions").units;
        let names: Vec<_> = units.iter().map(|u| u.name.as_str()).collect();
        let want: Vec<_> = layout.units().iter().map(|u| u.symbol()).collect();
        assert_eq!(names, want, "{}", path.display());
        // Every unit a variable uses is defined, and no other.
        for v in layout.all() {
            assert!(v.unit.is_none_or(|u| names.contains(&u.symbol())), "{}", v.name);
        }
    }
    let md = parsed(&Description::of(default_layout()));
    let units = &md.unit_definitions.as_ref().expect("UnitDefinitions").units;
    let newton = units.iter().find(|u| u.name == "N").and_then(|u| u.base_unit.as_ref()).expect("N has a BaseUnit");
    assert_eq!((newton.kg, newton.m, newton.s), (Some(1), Some(1), Some(-2)));
    let categories: Vec<_> =
        md.log_categories.as_ref().expect("LogCategories").categories.iter().map(|c| c.name.clone()).collect();
    let want: Vec<_> = LogCategory::ALL.iter().map(|c| c.name().to_string()).collect();
    assert_eq!(categories, want);
}

#[test]
fn elements_are_in_the_order_of_the_fmi2_xsd() {
    for (_, _, description) in scenes() {
        xsd_order(&description.xml);
    }
}

fn xsd_order(xml: &str) {
    let order = [
        "<CoSimulation",
        "<UnitDefinitions>",
        "<LogCategories>",
        "<DefaultExperiment",
        "<ModelVariables>",
        "<ModelStructure>",
        "<Outputs>",
        "<InitialUnknowns>",
    ];
    let positions: Vec<usize> =
        order.iter().map(|tag| xml.find(tag).unwrap_or_else(|| panic!("{tag} missing"))).collect();
    assert!(positions.windows(2).all(|w| w[0] < w[1]), "{positions:?}");
    for (flag, value) in CO_SIMULATION_FLAGS {
        assert!(xml.contains(&format!("{flag}=\"{value}\"")), "{flag}");
    }
}

#[test]
fn checked_in_copies_equal_the_generated_descriptions() {
    assert_eq!(
        root_file("modelDescription/modelDescription.xml"),
        model_description(),
        "modelDescription/modelDescription.xml is stale: run `cargo xtask description`"
    );
    for (path, layout, description) in scenes() {
        // As `cargo xtask description`: a cloud of more than 100 parcels has no checked-in copy.
        if layout.parcels() > 100 {
            assert!(
                !Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("modelDescription/{}.xml", layout.name)).exists()
            );
            continue;
        }
        let file = if layout.name == "ParticleDrag" {
            "modelDescription/modelDescription.xml".to_string()
        } else {
            format!("modelDescription/{}.xml", layout.name)
        };
        assert_eq!(
            root_file(&file),
            description.xml,
            "{file} is stale for {}: run `cargo xtask description`",
            path.display()
        );
    }
}

#[test]
fn the_default_scene_gives_the_description_the_fmu_had_before_scenes() {
    // tests/fixtures/ParticleDrag-before-scenes.xml is modelDescription.xml as the last build
    // before scenes wrote it. Existing users' scripts and system files depend on its names, value
    // references, types, units, start values and structure; only the GUID (a hash of the text)
    // and the crate version in generationTool may change.
    let normalise = |xml: &str| {
        xml.lines()
            .map(|line| {
                let line = strip_attribute(line, "guid");
                strip_attribute(&line, "generationTool")
            })
            .collect::<Vec<_>>()
            .join("\n")
    };
    assert_eq!(normalise(model_description()), normalise(&root_file("tests/fixtures/ParticleDrag-before-scenes.xml")));
}

/// `line` without the attribute `name="…"`.
fn strip_attribute(line: &str, name: &str) -> String {
    let key = format!(" {name}=\"");
    match line.find(&key) {
        None => line.to_string(),
        Some(start) => {
            let end = line[start + key.len()..].find('"').expect("a closing quote") + start + key.len() + 1;
            format!("{}{}", &line[..start], &line[end..])
        }
    }
}

#[test]
fn the_docs_variable_table_equals_the_generated_one() {
    assert!(
        root_file("docs/fmi.md").contains(&variable_table_markdown(default_layout())),
        "docs/fmi.md's variable table is stale: paste the output of `cargo xtask variables`"
    );
}

#[test]
fn the_docs_effect_table_equals_the_one_the_effects_declare() {
    assert!(
        root_file("docs/physics.md").contains(&effect_table_markdown()),
        "docs/physics.md's effect table is stale: paste the output of `cargo xtask effects`"
    );
}

/// `tests/fixtures/guids.txt`: each example scene's GUID under the current canonical form.
const GUID_FIXTURE: &str = "tests/fixtures/guids.txt";

#[test]
fn guid_regression_pin_the_example_scenes_keep_their_guids() {
    // A regression pin: the fixture is this recipe's own earlier output. It fails when the bytes
    // hashed for a scene change without CANONICAL_FORM (or the crate version) changing with them,
    // which would let an FMU state or a resources/scene.toml of one build pass for another's.
    let mut now = format!(
        "# canonical form {} crate {}\n",
        particle_drag_fmu::description::guid::CANONICAL_FORM,
        env!("CARGO_PKG_VERSION")
    );
    let mut seen = std::collections::BTreeSet::new();
    for (path, _, description) in scenes() {
        let name = path.file_name().unwrap().to_string_lossy().into_owned();
        let g = &description.guid;
        assert!(g.len() == 38 && g.starts_with('{') && g.ends_with('}'), "{g}");
        assert!(seen.insert(g.clone()), "{name} shares its GUID with another scene");
        now += &format!("{name} {g}\n");
    }
    let fixture = std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join(GUID_FIXTURE)).unwrap_or_default();
    let known: Vec<&str> = fixture.lines().filter(|l| !l.starts_with("//") && !l.trim().is_empty()).collect();
    let want: Vec<&str> = now.lines().collect();
    assert_eq!(
        known, want,
        "{GUID_FIXTURE} differs from the GUIDs now. If the canonical form changed on purpose (and \
         CANONICAL_FORM or the crate version with it), write this below its header:\n{now}"
    );
}

#[test]
fn the_guid_is_the_one_the_description_carries_and_ignores_where_the_scene_writes_its_values() {
    assert_eq!(guid(), Description::guid_of(default_layout()));
    for (path, layout, description) in scenes() {
        assert_eq!(Description::guid_of(&layout), description.guid, "{}", path.display());
        assert_eq!(description.xml.matches(description.guid.as_str()).count(), 1, "{}", path.display());
    }
    // The same scene written in another order, with comments: the same values, so the same GUID
    // (a hash of a Debug string with the values' places in the file would differ).
    let a = "[model]\nname = \"Spans\"\n[cloud]\ncount = 20\nseed = 4\nparcel_size = 3.0\n\
             radius = { lognormal = { median = 3e-5, geometric_std = 1.5, min = 1e-5 } }\n[effects.gravity]\n";
    let b = "# the same cloud\n[effects.gravity]\n\n[model]\nname = \"Spans\"\n[cloud]\n\
             radius = { lognormal = { min = 1e-5, geometric_std = 1.5, median = 3e-5 } }\n\
             parcel_size = 3.0   # real particles per parcel\nseed = 4\ncount = 20\n";
    let guid_of =
        |text: &str| Description::guid_of(&Layout::build(&Scene::parse("spans.toml", text).unwrap()).unwrap());
    assert_eq!(guid_of(a), guid_of(b));
    // ...and any value that differs gives another.
    for changed in [a.replace("seed = 4", "seed = 5"), a.replace("min = 1e-5", "min = 2e-5"), a.replace("20", "21")] {
        assert_ne!(guid_of(a), guid_of(&changed), "{changed}");
    }
}

#[test]
fn scenes_that_differ_only_in_physics_no_variable_shows_get_different_guids() {
    // With a description of its own, a scene's XML does not show its drag law, a buoyancy
    // without a switch, or a pressure gradient beside added mass (both declare the same
    // fluid.acceleration inputs); an edited resources/scene.toml must still be refused.
    let base = "[model]\nname = \"Edited\"\ndescription = \"fixed text\"\n[effects.gravity]\n[effects.added_mass]\n";
    let variants = [
        base.to_string(),
        format!("{base}[effects.drag]\nlaw = \"stokes\"\n"),
        format!("{base}[effects.buoyancy]\n"),
        format!("{base}[effects.pressure_gradient]\n"),
    ];
    let described: Vec<Description> = variants
        .iter()
        .map(|text| Description::of(&Layout::build(&Scene::parse("edited.toml", text).unwrap()).unwrap()))
        .collect();
    // The XML is the same but for the GUID...
    let strip = |d: &Description| d.xml.replacen(d.guid.as_str(), "", 1);
    assert!(described.iter().all(|d| strip(d) == strip(&described[0])), "the variants differ in their XML");
    // ...and the GUIDs all differ.
    let guids: std::collections::BTreeSet<&str> = described.iter().map(|d| d.guid.as_str()).collect();
    assert_eq!(guids.len(), variants.len(), "{guids:?}");
    // A deposit wall whose output the scene does not list shows in no variable either.
    let cloud = "[model]\nname = \"Walls\"\ndescription = \"fixed text\"\n[cloud]\ncount = 2\n[cloud.domain]\n\
                 min = [-1.0, -1.0, -1.0]\nmax = [1.0, 1.0, 1.0]\nfaces = [\"top\"]\n";
    let outputs = "[outputs]\ncloud = [\"mass\"]\n";
    let guid_of =
        |text: &str| Description::guid_of(&Layout::build(&Scene::parse("walls.toml", text).unwrap()).unwrap());
    let without = guid_of(&format!("{cloud}{outputs}"));
    let deposit = guid_of(&format!("{cloud}walls = {{ bottom = \"deposit\" }}\n{outputs}"));
    let pass = guid_of(&format!("{cloud}walls = {{ bottom = \"pass\" }}\n{outputs}"));
    assert_ne!(without, deposit);
    assert_eq!(without, pass, "`pass` is what a face the scene says nothing of does");
}

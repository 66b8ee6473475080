//! Scene files: defaults, names, the rules between effects, and errors that say where.

use super::*;
use crate::physics::DragLaw;
use crate::physics::EffectKind::{AddedMass, Buoyancy, Gravity, PressureGradient, SlipCorrection};
use crate::physics::effects::added_mass::DEFAULT_ADDED_MASS_COEFFICIENT;
use crate::physics::effects::gravity::STANDARD_GRAVITY;

fn parse(text: &str) -> Result<Scene, SceneError> {
    Scene::parse("test.toml", text)
}

#[test]
fn the_default_scene_is_valid_and_declares_the_switchable_gravity_and_buoyancy_of_today() {
    let scene = Scene::default_scene();
    assert_eq!(scene.name, "ParticleDrag");
    assert_eq!(scene.effects.drag, DragLaw::SchillerNaumann);
    let g = scene.effects.get(Gravity).expect("gravity is declared");
    assert_eq!(g.parameters[0].value, [0.0, 0.0, -STANDARD_GRAVITY]);
    assert_eq!(g.switch, Some(false));
    assert_eq!(scene.effects.get(Buoyancy).map(|b| b.switch), Some(Some(false)));
    assert!(!scene.effects.has(PressureGradient) && !scene.effects.has(AddedMass));
    assert_eq!(scene.effects.declared.len(), 2);
    assert_eq!(scene.outputs, Outputs::ALL);
}

#[test]
fn a_minimal_scene_takes_the_documented_defaults() {
    let scene = parse("[model]\nname = \"Minimal\"\n").unwrap();
    assert_eq!(scene.fluid.density.value, 1.2);
    assert_eq!(scene.fluid.viscosity.value, 1.8e-5);
    assert_eq!(scene.particle.radius.value, 50e-6);
    assert_eq!(scene.particle.density.value, 2650.0);
    assert_eq!(scene.solver.method, MethodKind::ExponentialRosenbrock);
    assert_eq!(scene.solver.tolerance.value, 1e-9);
    assert!(scene.effects.declared.is_empty());
    assert_eq!(scene.fluid.density.span, None);
}

#[test]
fn effects_take_their_parameters_and_defaults() {
    let scene = parse(
        "[model]\nname = \"Bubble\"\n[effects.gravity]\n[effects.buoyancy]\n[effects.pressure_gradient]\n\
         [effects.added_mass]\n[effects.slip_correction]\nmean_free_path = 1e-7\n[effects.drag]\nlaw = \"stokes\"\n",
    )
    .unwrap();
    let e = &scene.effects;
    assert_eq!(e.drag, DragLaw::Stokes);
    assert_eq!(e.get(Gravity).unwrap().switch, None);
    assert_eq!(e.get(Buoyancy).map(|b| b.switch), Some(None));
    assert!(e.has(PressureGradient) && e.needs_fluid_acceleration());
    assert_eq!(e.get(AddedMass).unwrap().parameters[0].value, [DEFAULT_ADDED_MASS_COEFFICIENT]);
    assert_eq!(e.get(SlipCorrection).unwrap().parameters[0].value, [1e-7]);
    // In the list's order, whatever the file's.
    let kinds: Vec<_> = e.declared.iter().map(|d| d.kind).collect();
    assert_eq!(kinds, [Gravity, Buoyancy, PressureGradient, AddedMass, SlipCorrection]);
}

#[test]
fn outputs_are_exactly_the_ones_listed() {
    let scene = parse("[model]\nname = \"A\"\n[outputs]\nparticle = [\"position\", \"reynolds\"]\n").unwrap();
    assert_eq!(
        scene.outputs,
        Outputs {
            position: true,
            velocity: false,
            drag_force: false,
            reynolds: true,
            solver_steps: false,
            cloud: CloudOutputs::default()
        }
    );
}

/// The error of `text`, which must name `line` and `key` and say `what`.
fn refused(text: &str, line: usize, key: &str, what: &str) {
    let e = parse(text).expect_err("the scene must be refused");
    assert_eq!((e.file.as_str(), e.line, e.key.as_str()), ("test.toml", Some(line), key), "{e}");
    assert!(e.message.contains(what), "{e}");
    assert!(e.to_string().starts_with(&format!("test.toml:{line}: {key}: ")), "{e}");
}

#[test]
fn bad_scenes_are_refused_with_the_file_the_line_and_the_key() {
    refused(
        "[model]\nname = \"A\"\n[particle]\nradius = 1e-5\ncolour = \"red\"\n",
        5,
        "particle.colour",
        "unknown field",
    );
    refused("[model]\nname = \"A\"\n[fluid]\ndensity = \"heavy\"\n", 4, "fluid.density", "invalid type");
    refused("[model]\nname = \"A\"\n[fluid]\nvelocity = [1.0, 2.0]\n", 4, "fluid.velocity", "");
    refused("[model]\nname = \"A\"\n[effects.buoyancy]\n", 3, "effects.buoyancy", "needs gravity");
    refused("[model]\nname = \"A\"\n[effects.drag]\nlaw = \"newton\"\n", 4, "effects.drag.law", "stokes");
    refused("[model]\nname = \"A\"\n[solver]\nmethod = \"rk45\"\n", 4, "solver.method", "dopri5");
    refused("[model]\nname = \"A\"\n[outputs]\nparticle = [\"spin\"]\n", 4, "outputs.particle", "drag_force");
    refused("[model]\nname = \"9lives\"\n", 2, "model.name", "C identifier");
    refused("[model]\nname = \"A\"\n[outputs]\nparticle = []\n", 3, "outputs", "no output");
    refused("[model]\nname = \"A\"\n[effects.lift]\n", 3, "effects.lift", "unknown field");
    refused(
        "[model]\nname = \"A\"\n[effects.added_mass]\ncoefficent = 0.5\n",
        4,
        "effects.added_mass.coefficent",
        "unknown field",
    );
    // What an effect's spec does not offer, it refuses: a switch, a key, a type.
    let effect = |body: &str| format!("[model]\nname = \"A\"\n[effects.gravity]\n{body}");
    refused(&effect("[effects.added_mass]\nenabled = true\n"), 5, "effects.added_mass.enabled", "`coefficient`");
    refused(&effect("[effects.pressure_gradient]\nc = 1.0\n"), 5, "effects.pressure_gradient.c", "has no keys");
    refused(&effect("acceleration = [0.0, -9.8]\n"), 4, "effects.gravity.acceleration", "");
    refused(&effect("enabled = \"yes\"\n"), 4, "effects.gravity.enabled", "invalid type");
    refused(
        &effect("[effects.added_mass]\ncoefficient = \"half\"\n"),
        5,
        "effects.added_mass.coefficient",
        "invalid type",
    );
    refused(&effect("[effects.drag]\nlow = \"stokes\"\n"), 5, "effects.drag.low", "`law`");
}

#[test]
fn a_scene_without_a_model_or_its_name_is_refused_naming_the_missing_key() {
    let e = parse("[fluid]\ndensity = 1.0\n").unwrap_err();
    assert_eq!(e.key, "model.name", "{e}");
    assert!(e.message.contains("needs [model] with name ="), "{e}");
    // A header that does not close is named as itself, not as a key of the table above it.
    let e = parse("[model]\nname = \"X\"\n[particle\nradius = 1e-5\n").unwrap_err();
    assert_eq!((e.line, e.key.as_str()), (Some(3), "particle"), "{e}");
    let e = parse("[fluid]\ndensity = 1.0\n[model]\ndescription = \"no name\"\n").unwrap_err();
    assert_eq!(e.key, "model.name", "{e}");
}

#[test]
fn bad_clouds_are_refused_with_the_line_and_the_key() {
    let cloud = |body: &str| format!("[model]\nname = \"A\"\n[cloud]\ncount = 3\n{body}");
    let boxed = "[cloud.domain]\nmin = [-1.0, -1.0, -1.0]\nmax = [1.0, 1.0, 1.0]\n";
    refused(&cloud(&format!("{boxed}faces = [\"top\", \"top\"]\n")), 8, "cloud.domain.faces", "twice");
    refused(
        &cloud(&format!("{boxed}[outputs]\ncloud = [\"outlets\"]\n")),
        9,
        "outputs.cloud",
        "needs cloud.domain.faces",
    );
    refused(&cloud("[outputs]\ncloud = [\"outlets\"]\n"), 6, "outputs.cloud", "needs cloud.domain.faces");
    let walled = |walls: &str| cloud(&format!("{boxed}faces = [\"top\"]\nwalls = {{ {walls} }}\n"));
    refused(&walled("top = \"deposit\""), 9, "cloud.domain.walls.top", "is an outlet");
    refused(&walled("bottom = \"bounce\""), 9, "cloud.domain.walls.bottom", "one of: pass, deposit, reflect");
    refused(&cloud(&format!("{boxed}restitution = 0.5\n")), 8, "cloud.domain", "add a \"reflect\" wall");
    refused(&walled("floor = \"deposit\""), 9, "cloud.domain.walls.floor", "unknown face");
    refused(
        &format!("{}[outputs]\ncloud = [\"walls\"]\n", walled("bottom = \"pass\"")),
        11,
        "outputs.cloud",
        "that deposits",
    );
    refused(&cloud("radius = [1e-5, 2e-5]\n"), 5, "cloud.radius", "lists 2 values for cloud.count = 3");
    refused(&cloud("radius = { gamma = { k = 2.0 } }\n"), 5, "cloud.radius", "unknown form \"gamma\"");
    refused(&cloud("radius = { lognormal = { median = 1e-5 } }\n"), 5, "cloud.radius", "needs \"geometric_std\"");
    refused(
        &cloud("radius = { lognormal = { median = 1e-5, geometric_std = 2.0, min = 3e-5, max = 2e-5 } }\n"),
        5,
        "cloud.radius",
        "min < max",
    );
    refused(&cloud("density = { uniform = { min = 3.0, max = 2.0 } }\n"), 5, "cloud.density", "min <= max");
    refused(&cloud("radius = [1e-5, -2e-5, 1e-5]\n"), 5, "cloud.radius", "cloud.radius[1]");
    refused(&cloud("initial_position = [[0.0, 0.0, 0.0]]\n"), 5, "cloud.initial_position", "lists 1 values");
    refused(&cloud("initial_velocity = { box = { min = [1.0, 0.0, 0.0] } }\n"), 5, "cloud.initial_velocity", "\"max\"");
    refused(&cloud("spin = 1.0\n"), 5, "cloud.spin", "unknown field");
    refused("[model]\nname = \"A\"\n[cloud]\ncount = 0\n", 4, "cloud.count", "between 1 and");
    refused(
        "[model]\nname = \"A\"\n[particle]\nradius = 1e-5\n[cloud]\ncount = 2\n",
        3,
        "particle",
        "remove the [particle] table",
    );
    // The error points at the start positions (a point or a box), not at the domain.
    refused(
        &cloud("initial_position = [0.0, 0.0, 5.0]\n[cloud.domain]\nmin = [0.0, 0.0, 0.0]\nmax = [1.0, 1.0, 1.0]\n"),
        5,
        "cloud.initial_position",
        "outside cloud.domain",
    );
    refused(
        &cloud(
            "initial_position = { box = { min = [0.0, 0.0, 0.5], max = [1.0, 1.0, 2.0] } }\n\
             [cloud.domain]\nmin = [0.0, 0.0, 0.0]\nmax = [1.0, 1.0, 1.0]\n",
        ),
        5,
        "cloud.initial_position",
        "outside cloud.domain",
    );
    refused(
        &cloud("[cloud.domain]\nmin = [0.0, 0.0, 0.0]\nmax = [1.0, 1.0, 1.0]\nfaces = [\"up\"]\n"),
        8,
        "cloud.domain.faces",
        "unknown face \"up\"",
    );
    refused(&cloud("[outputs]\ncloud = [\"escaped\"]\n"), 6, "outputs.cloud", "needs a [cloud.domain]");
    refused("[model]\nname = \"A\"\n[outputs]\ncloud = [\"mass\"]\n", 4, "outputs.cloud", "need a [cloud] table");
}

#[test]
fn a_cloud_takes_every_form_and_its_outputs_default_by_size() {
    let scene = parse(
        "[model]\nname = \"A\"\n[cloud]\ncount = 2\nseed = 5\nradius = [1e-5, 2e-5]\n\
         density = { lognormal = { median = 2000.0, geometric_std = 1.2 } }\n\
         initial_position = { box = { min = [0.0, 0.0, 0.0], max = [1.0, 1.0, 1.0] } }\n\
         initial_velocity = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]\n",
    )
    .unwrap();
    let cloud = scene.cloud.as_ref().unwrap();
    assert_eq!((cloud.count, cloud.seed, cloud.parcel_size.value), (2, 5, 1.0));
    assert!(matches!(&cloud.radius, ScalarSpec::List(r, _) if r == &vec![1e-5, 2e-5]));
    assert!(matches!(cloud.density, ScalarSpec::Lognormal { min: None, max: None, .. }));
    assert!(matches!(cloud.initial_position, VectorSpec::Box { .. }));
    assert!(matches!(&cloud.initial_velocity, VectorSpec::List(v) if v.len() == 2));
    // 2 parcels: every per-parcel output; no domain: nothing escapes.
    assert!(scene.outputs.position && scene.outputs.reynolds && scene.outputs.cloud.force_coefficient);
    assert!(!scene.outputs.cloud.escaped);
    let big = parse("[model]\nname = \"B\"\n[cloud]\ncount = 101\n").unwrap();
    assert!(!big.outputs.position && !big.outputs.drag_force && big.outputs.cloud.mass && big.outputs.solver_steps);
}

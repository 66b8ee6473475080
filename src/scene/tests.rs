//! Scene files: defaults, names, the rules between effects, and errors that say where.

use super::*;

fn parse(text: &str) -> Result<Scene, SceneError> {
    Scene::parse("test.toml", text)
}

#[test]
fn the_default_scene_is_valid_and_declares_the_switchable_gravity_and_buoyancy_of_today() {
    let scene = Scene::default_scene();
    assert_eq!(scene.name, "ParticleDrag");
    assert_eq!(scene.effects.drag, DragLaw::SchillerNaumann);
    let g = scene.effects.gravity.as_ref().expect("gravity is declared");
    assert_eq!(g.acceleration.value, [0.0, 0.0, -STANDARD_GRAVITY]);
    assert_eq!(g.switch, Some(false));
    assert_eq!(scene.effects.buoyancy, Some(Some(false)));
    assert!(!scene.effects.pressure_gradient && scene.effects.added_mass.is_none());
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
    assert!(scene.effects.gravity.is_none() && scene.effects.buoyancy.is_none());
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
    assert_eq!(e.gravity.as_ref().unwrap().switch, None);
    assert_eq!(e.buoyancy, Some(None));
    assert!(e.pressure_gradient && e.needs_fluid_acceleration());
    assert_eq!(e.added_mass.as_ref().unwrap().value, DEFAULT_ADDED_MASS_COEFFICIENT);
    assert_eq!(e.slip_correction.as_ref().unwrap().value, 1e-7);
}

#[test]
fn outputs_are_exactly_the_ones_listed() {
    let scene = parse("[model]\nname = \"A\"\n[outputs]\nparticle = [\"position\", \"reynolds\"]\n").unwrap();
    assert_eq!(
        scene.outputs,
        Outputs { position: true, velocity: false, drag_force: false, reynolds: true, solver_steps: false }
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
}

#[test]
fn a_scene_without_a_model_or_its_name_is_refused_naming_the_missing_key() {
    let e = parse("[fluid]\ndensity = 1.0\n").unwrap_err();
    assert_eq!(e.key, "model", "{e}");
    assert!(e.message.contains("missing field"), "{e}");
    let e = parse("[fluid]\ndensity = 1.0\n[model]\ndescription = \"no name\"\n").unwrap_err();
    assert_eq!(e.key, "model.name", "{e}");
}

//! The layout's own checks: value references, names, start values and what a scene lists.

use super::*;
use crate::scene::Scene;

#[test]
fn every_quantity_is_at_its_index_in_all() {
    for (i, q) in Quantity::ALL.iter().enumerate() {
        assert_eq!(q.index(), i, "{q:?}");
    }
}

#[test]
fn a_start_value_outside_its_domain_names_the_line_and_the_key() {
    let text = "[model]\nname = \"A\"\n[particle]\nradius = -1e-5\n";
    let e = Layout::build(&Scene::parse("bad.toml", text).unwrap()).unwrap_err();
    assert_eq!(e.to_string(), "bad.toml:4: particle.radius: particle.radius = -1e-5 must be > 0");
    let text = "[model]\nname = \"A\"\n[effects.added_mass]\ncoefficient = -0.5\n";
    let e = Layout::build(&Scene::parse("bad.toml", text).unwrap()).unwrap_err();
    assert_eq!((e.line, e.key.as_str()), (Some(4), "effects.added_mass.coefficient"), "{e}");
    let text = "[model]\nname = \"A\"\n[fluid]\nvelocity = [0.0, nan, 1.0]\n";
    let e = Layout::build(&Scene::parse("bad.toml", text).unwrap()).unwrap_err();
    assert_eq!(e.to_string(), "bad.toml:4: fluid.velocity: fluid.velocity[1] = NaN must be a finite number");
    let text = "[model]\nname = \"A\"\n[cloud]\ncount = 1\n[cloud.domain]\nmin = [-1.0, -1.0, -1.0]\n\
                max = [1.0, 1.0, 1.0]\nwalls = { top = \"reflect\" }\nrestitution = 1.5\n";
    let e = Layout::build(&Scene::parse("bad.toml", text).unwrap()).unwrap_err();
    assert_eq!((e.line, e.key.as_str()), (Some(9), "cloud.domain.restitution"), "{e}");
    let text = "[model]\nname = \"A\"\n[solver]\ntolerance = 0.5\n";
    let e = Layout::build(&Scene::parse("bad.toml", text).unwrap()).unwrap_err();
    assert_eq!(e.to_string(), "bad.toml:4: solver.tolerance: solver.tolerance = 0.5 is out of range [1e-14, 0.1]");
    // A distribution's parameter is named by its whole key, with its range.
    let text = "[model]\nname = \"A\"\n[cloud]\ncount = 3\nradius = { lognormal = { median = 3e-5, geometric_std = 0.5 } }\n\
                density = { uniform = { min = -1.0, max = 3000.0 } }\n";
    let e = Layout::build(&Scene::parse("bad.toml", text).unwrap()).unwrap_err();
    assert_eq!(
        e.to_string(),
        "bad.toml:5: cloud.radius.lognormal.geometric_std: cloud.radius.lognormal.geometric_std = 0.5 is out of range [1, 1000]"
    );
    let text = text.replace("geometric_std = 0.5", "geometric_std = 1.5");
    let e = Layout::build(&Scene::parse("bad.toml", &text).unwrap()).unwrap_err();
    assert_eq!(e.to_string(), "bad.toml:6: cloud.density.uniform.min: cloud.density.uniform.min = -1 must be > 0");
}

#[test]
fn a_scene_lists_only_what_it_calls_for() {
    let text = "[model]\nname = \"Bubble\"\n[effects.gravity]\n[effects.buoyancy]\n[effects.added_mass]\n\
                [effects.pressure_gradient]\n[outputs]\nparticle = [\"velocity\"]\n";
    let layout = Layout::build(&Scene::parse("b.toml", text).unwrap()).unwrap();
    let names: Vec<&str> = layout.variables.iter().map(|v| v.name.as_str()).collect();
    for present in ["fluid.acceleration.z", "gravity.x", "added_mass.coefficient", "particle.velocity.y"] {
        assert!(names.contains(&present), "{present} in {names:?}");
    }
    for absent in ["gravity.enabled", "buoyancy.enabled", "particle.position.x", "particle.reynolds", "solver.steps"] {
        assert!(!names.contains(&absent), "{absent} in {names:?}");
    }
    let first = layout.vr(Quantity::FluidAcceleration).unwrap();
    assert_eq!(layout.find("fluid.acceleration.y"), Some(first + 1));
    assert!(layout.description.contains("added mass"), "{}", layout.description);
}

#[test]
fn every_effect_declares_its_switch_then_its_parameters_with_their_units() {
    use crate::physics::EffectKind;
    let text = "[model]\nname = \"All\"\n[effects.slip_correction]\n[effects.added_mass]\n\
                [effects.pressure_gradient]\n[effects.buoyancy]\nenabled = true\n[effects.gravity]\nenabled = false\n";
    let layout = Layout::build(&Scene::parse("all.toml", text).unwrap()).unwrap();
    assert_eq!(layout.effects.iter().map(|e| e.kind).collect::<Vec<_>>(), EffectKind::ALL);
    for e in &layout.effects {
        let spec = e.kind.spec();
        if let Some(vr) = e.switch {
            assert_eq!(layout.variables[vr as usize].name, format!("{}.enabled", spec.key));
        }
        let mut vr = e.parameters.start as usize;
        for p in spec.parameters {
            for c in 0..p.components {
                let v = &layout.variables[vr];
                assert!(v.name.starts_with(p.variable), "{} for {}", v.name, p.variable);
                assert_eq!((v.component, v.start), (c, Some(p.default[c])), "{}", v.name);
                assert_eq!(v.unit.map(|u| u.symbol()), Some(p.unit), "{}", v.name);
                vr += 1;
            }
        }
        assert_eq!(vr, e.parameters.end as usize, "{}", spec.key);
    }
    // The shared quantities are found through the effects, never through vr().
    assert_eq!(layout.vr(Quantity::EffectScalar), None);
    // Switched off at the start: gravity does not act, and buoyancy with it adds nothing.
    assert!(layout.variables.iter().any(|v| v.name == "gravity.enabled" && v.start == Some(0.0)));
}

#[test]
fn a_cloud_puts_its_per_parcel_variables_last_at_offset_plus_stride_times_parcel() {
    let text = "[model]\nname = \"C\"\n[cloud]\ncount = 4\n\
                radius = { lognormal = { median = 3e-5, geometric_std = 1.5 } }\n[cloud.domain]\n\
                min = [-1.0, -1.0, -1.0]\nmax = [1.0, 1.0, 1.0]\nfaces = [\"top\"]\n";
    let layout = Layout::build(&Scene::parse("c.toml", text).unwrap()).unwrap();
    let scalars = layout.variables.len() as u32;
    // Radius and density (1 each), position, velocity, drag force (3 each), Reynolds (1).
    assert_eq!(layout.len(), scalars as usize + 4 * 12);
    let position = layout.vr(Quantity::ParcelPosition).unwrap();
    assert!(position >= scalars);
    assert_eq!(layout.find("particle[3].position.y"), Some(position + 2 * 3 + 1));
    assert_eq!(layout.parcel_vr(Quantity::ParcelPosition, 2, 1), Some(position + 7));
    let entry = layout.entry(position + 7).unwrap();
    assert_eq!(
        (entry.variable.quantity, entry.variable.component, entry.parcel),
        (Quantity::ParcelPosition, 1, Some(2))
    );
    assert_eq!(layout.name_of(position + 7).as_deref(), Some("particle[3].position.y"));
    assert_eq!(layout.variable(position + 7).unwrap().name, "particle[3].position.y");
    let names: Vec<String> = layout.all().map(|v| v.name.clone()).collect();
    assert_eq!(names.len(), layout.len());
    for (vr, name) in names.iter().enumerate() {
        assert_eq!(layout.find(name), Some(vr as u32), "{name}");
    }
    for absent in ["particle[0].radius", "particle[5].radius", "particle[03].radius", "particle.radius"] {
        assert_eq!(layout.find(absent), None, "{absent}");
    }
    assert!(layout.entry(layout.len() as u32).is_none());
    for present in ["cloud.radius.median", "cloud.radius.geometric_std", "cloud.escaped_mass.top", "cloud.count"] {
        assert!(names.iter().any(|n| n == present), "{present}");
    }
    assert!(!names.iter().any(|n| n == "cloud.escaped_mass.bottom" || n.starts_with("particle.")));
    assert_eq!(
        layout.variable(layout.find("particle[1].radius").unwrap()).unwrap().causality,
        Causality::CalculatedParameter
    );
}

#[test]
fn cloud_threads_is_an_integer_parameter_whose_range_the_scene_is_held_to() {
    let text = "[model]\nname = \"T\"\n[cloud]\ncount = 3\nthreads = 2\n";
    let layout = Layout::build(&Scene::parse("t.toml", text).unwrap()).unwrap();
    let threads = layout.variable(layout.find("cloud.threads").unwrap()).unwrap();
    assert_eq!((threads.base, threads.causality, threads.start), (BaseType::Integer, Causality::Parameter, Some(2.0)));
    let text = "[model]\nname = \"T\"\n[cloud]\ncount = 3\nthreads = 2000\n";
    let e = Layout::build(&Scene::parse("t.toml", text).unwrap()).unwrap_err();
    assert_eq!((e.line, e.key.as_str()), (Some(5), "cloud.threads"), "{e}");
    // A one-particle scene has no pool to size.
    let layout = Layout::build(&Scene::parse("p.toml", "[model]\nname = \"P\"\n").unwrap()).unwrap();
    assert_eq!(layout.find("cloud.threads"), None);
}

#[test]
fn a_scene_without_a_description_is_described_by_what_moves_and_what_acts() {
    let describe = |text: &str| Layout::build(&Scene::parse("d.toml", text).unwrap()).unwrap().description;
    let sphere = describe("[model]\nname = \"A\"\n[effects.gravity]\n");
    assert_eq!(sphere, "A solid sphere in a uniform fluid (schiller naumann drag, gravity); scene A");
    let cloud = describe("[model]\nname = \"B\"\n[cloud]\ncount = 12\n");
    assert_eq!(cloud, "A cloud of 12 solid-sphere parcels in a uniform fluid (schiller naumann drag); scene B");
    let fed = describe(
        "[model]\nname = \"C\"\n[cloud]\ncount = 40\ninitial = 0\n[cloud.domain]\nmin = [0.0, 0.0, 0.0]\n\
         max = [1.0, 1.0, 1.0]\nfaces = [\"top\"]\n[cloud.injection]\nmass_flow = 0.0\nparcel_mass = 1e-6\n\
         position = [0.5, 0.5, 0.1]\nvelocity = [0.0, 0.0, 0.0]\n",
    );
    assert!(fed.starts_with("A fed cloud of up to 40 solid-sphere parcels in a uniform fluid"), "{fed}");
    let given = describe("[model]\nname = \"D\"\ndescription = \"mine\"\n[cloud]\ncount = 3\n");
    assert_eq!(given, "mine");
}

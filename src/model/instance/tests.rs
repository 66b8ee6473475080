//! The instance's own checks of refused steps and tolerances.

use super::*;
use crate::description::Description;
use crate::scene::Scene;

struct Quiet;
impl LogSink for Quiet {
    fn log(&self, _: Status, _: LogCategory, _: &str) {}
}

/// An initialized instance of the scene in `text`, and a lookup of its value references.
fn initialized(text: &str) -> (Instance, impl Fn(&str) -> u32) {
    let layout = Arc::new(Layout::build(&Scene::parse("test.toml", text).unwrap()).unwrap());
    let guid = Description::of(&layout).guid;
    let find = {
        let layout = Arc::clone(&layout);
        move |name: &str| layout.find(name).unwrap()
    };
    let mut i = Instance::new(layout, guid, false, Box::new(Quiet));
    i.setup_experiment(None, 0.0, None).unwrap();
    i.enter_initialization_mode().unwrap();
    i.exit_initialization_mode().unwrap();
    (i, find)
}

#[test]
fn a_step_whose_fluid_velocity_would_overflow_is_refused_and_changes_nothing() {
    // Whichever check trips first (the particle's integration, or the fluid velocity
    // extrapolated to the end of the step), nothing non-finite is stored.
    let (mut i, vr) = initialized("[model]\nname = \"A\"\n[effects.pressure_gradient]\n");
    for (u0, a) in [(0.0, 1e307), (1.7e308, 1e307)] {
        i.set_real(&[vr("fluid.velocity.x"), vr("fluid.acceleration.x")], &[u0, a]).unwrap();
        let before = i.snapshot();
        let err = i.do_step(i.last_successful_time(), 100.0).unwrap_err();
        assert!(err.message.contains("fail") || err.message.contains("overflows"), "{}", err.message);
        assert_eq!(i.snapshot(), before, "a refused step changed the instance");
    }
}

#[test]
fn a_master_tolerance_below_1e_14_counts_as_1e_14() {
    let (mut i, _) = initialized("[model]\nname = \"A\"\n");
    i.master_tolerance = Some(1e-300);
    assert_eq!(i.effective_tolerance(), MIN_TOLERANCE);
    i.master_tolerance = Some(1e-12);
    assert_eq!(i.effective_tolerance(), 1e-12);
    i.master_tolerance = Some(1e-3);
    assert_eq!(i.effective_tolerance(), 1e-9, "a master may tighten the tolerance, never loosen it");
}

#[test]
fn the_forces_follow_the_effect_parameters_through_set_reset_and_fmu_states() {
    use crate::physics::effects::{Buoyancy, Gravity};
    let layout = Arc::new(Layout::build(&Scene::default_scene()).unwrap());
    let guid = Description::of(&layout).guid;
    let vr = |name: &str| layout.find(name).unwrap();
    let (gravity_on, buoyancy_on, gz) = (vr("gravity.enabled"), vr("buoyancy.enabled"), vr("gravity.z"));
    let mut i = Instance::new(Arc::clone(&layout), guid, false, Box::new(Quiet));
    // The default scene starts with both switches off: drag alone.
    assert_eq!(i.forces(), i.forces_from_values());
    assert_eq!(i.forces(), Forces::DRAG_ONLY);
    i.set_boolean(&[gravity_on, buoyancy_on], &[true, true]).unwrap();
    i.set_real(&[gz], &[-1.5]).unwrap();
    let on = i.forces();
    assert_eq!(on.gravity, Some(Gravity(Vec3::new(0.0, 0.0, -1.5))));
    assert_eq!(on.buoyancy, Some(Buoyancy));
    let held = i.snapshot();
    i.set_boolean(&[gravity_on], &[false]).unwrap();
    assert_eq!(i.forces().gravity, None);
    i.restore(&held).unwrap();
    assert_eq!(i.forces(), on, "an FMU state brings its parameters' forces back");
    i.reset().unwrap();
    assert_eq!(i.forces(), Forces::DRAG_ONLY, "fmi2Reset: the start values' forces");
    assert_eq!(i.forces(), i.forces_from_values());
}

//! The effects' sums held against the SI force balance written out by hand, and the specs
//! against what the rest of the crate relies on.

use super::*;
use crate::physics::drag::cunningham_factor;

/// The module's table summed in SI units: the explicit forces \[N\] and the added mass \[kg\].
fn si_sums(forces: &Forces, particle: &Particle, fluid: &Fluid, a_f: Vec3) -> (Vec3, f64) {
    use std::f64::consts::PI;
    let volume = 4.0 / 3.0 * PI * particle.radius.powi(3);
    let m = particle.density * volume;
    let mut su = Vec3::zeros();
    if let Some(Gravity(g)) = forces.gravity {
        su += m * g;
        if forces.buoyancy.is_some() {
            su -= fluid.density * volume * g;
        }
    }
    if forces.pressure_gradient.is_some() {
        su += fluid.density * volume * a_f;
    }
    let mut added = 0.0;
    if let Some(AddedMass(c)) = forces.added_mass {
        su += c * fluid.density * volume * a_f;
        added = c * fluid.density * volume;
    }
    (su, added)
}

fn bubble() -> (Particle, Fluid) {
    (
        Particle { radius: 1e-3, density: 1.2 },
        Fluid { velocity: Vec3::new(0.1, 0.0, 0.3), density: 998.0, viscosity: 1e-3 },
    )
}

const G: Vec3 = Vec3::new(0.0, 0.0, -9.80665);

const ALL_ON: Forces = Forces {
    drag: DragLaw::SchillerNaumann,
    slip_correction: None,
    gravity: Some(Gravity(G)),
    buoyancy: Some(Buoyancy),
    pressure_gradient: Some(PressureGradient),
    added_mass: Some(AddedMass(0.5)),
};

#[test]
fn the_linearisation_is_the_si_force_balance_divided_by_the_effective_mass() {
    let (p, f) = bubble();
    let a_f = Vec3::new(0.5, -2.0, 1.5);
    for forces in [
        ALL_ON,
        Forces { buoyancy: None, ..ALL_ON },
        Forces { pressure_gradient: None, ..ALL_ON },
        Forces { added_mass: None, ..ALL_ON },
        Forces { added_mass: Some(AddedMass(0.0)), ..ALL_ON },
        Forces::DRAG_ONLY,
    ] {
        let lin = forces.linearise(&p, &f, a_f);
        let (su, added) = si_sums(&forces, &p, &f, a_f);
        let m_e = p.mass() + added;
        let want = su / m_e - a_f;
        assert!((lin.forcing - want).norm() <= 1e-14 * want.norm().max(1.0), "{forces:?}");
        assert!((lin.drag.inverse_mass * m_e - 1.0).abs() < 1e-15, "{forces:?}");
    }
}

#[test]
fn a_neutrally_buoyant_particle_feels_no_forcing_in_an_accelerating_fluid() {
    // (m − ρf·V)/m_e·(g − a_f) = 0: with no slip it follows the fluid.
    let p = Particle { radius: 1e-4, density: 998.0 };
    let f = Fluid { velocity: Vec3::zeros(), density: 998.0, viscosity: 1e-3 };
    let lin = ALL_ON.linearise(&p, &f, Vec3::new(3.0, -1.0, 2.0));
    assert!(lin.forcing.norm() <= 1e-15 * 3.0, "{:?}", lin.forcing);
}

#[test]
fn without_added_mass_and_pressure_gradient_the_arithmetic_is_that_of_body_forces_alone() {
    // Bit for bit: g·(1 − ρf/ρp) − a_f, as the model computed before effects existed.
    let p = Particle { radius: 50e-6, density: 2650.0 };
    let f = Fluid { velocity: Vec3::zeros(), density: 1.2, viscosity: 1.8e-5 };
    let a_f = Vec3::new(0.25, 0.0, 0.0);
    let forces = Forces { gravity: Some(Gravity(G)), buoyancy: Some(Buoyancy), ..Forces::DRAG_ONLY };
    let lin = forces.linearise(&p, &f, a_f);
    assert_eq!(lin.forcing, G * (1.0 - f.density / p.density) - a_f);
    assert_eq!(lin.drag, DragModel::new(&p, &f));
    let weight = Forces { gravity: Some(Gravity(G)), ..Forces::DRAG_ONLY };
    assert_eq!(weight.linearise(&p, &f, a_f).forcing, G - a_f);
}

#[test]
fn buoyancy_without_gravity_adds_nothing() {
    // gravity.enabled = false with buoyancy still on: the weight in the fluid is 0, not −ρf·V·g.
    let (p, f) = bubble();
    let a_f = Vec3::new(0.5, -2.0, 1.5);
    let lin = Forces { buoyancy: Some(Buoyancy), ..Forces::DRAG_ONLY }.linearise(&p, &f, a_f);
    assert_eq!(lin, Forces::DRAG_ONLY.linearise(&p, &f, a_f));
}

#[test]
fn slip_correction_divides_the_drag_by_the_cunningham_factor() {
    let p = Particle { radius: 1e-7, density: 2650.0 };
    let f = Fluid { velocity: Vec3::zeros(), density: 1.2, viscosity: 1.8e-5 };
    let lambda = 6.65e-8;
    let forces = Forces { slip_correction: Some(SlipCorrection(lambda)), ..Forces::DRAG_ONLY };
    let kn = lambda / p.radius;
    let cc = 1.0 + kn * (1.257 + 0.4 * (-1.1 / kn).exp());
    assert!((cc - 1.886).abs() < 1e-3, "Cc = {cc}");
    assert_eq!(cc, cunningham_factor(lambda, p.radius));
    let w = Vec3::new(1e-3, 0.0, 0.0);
    let with = forces.linearise(&p, &f, Vec3::zeros()).drag.force(&w);
    let without = DragModel::new(&p, &f).force(&w);
    assert!((with * cc - without).norm() <= 1e-15 * without.norm());
    // λ = 0: the continuum limit, exactly.
    let zero = Forces { slip_correction: Some(SlipCorrection(0.0)), ..Forces::DRAG_ONLY };
    assert_eq!(zero.linearise(&p, &f, Vec3::zeros()).drag, DragModel::new(&p, &f));
}

#[test]
fn the_fluid_feels_the_drag_back_and_the_pressure_gradient_and_added_mass_forces() {
    use std::f64::consts::PI;
    let (p, f) = bubble();
    let a_f = Vec3::new(0.5, -2.0, 1.5);
    let dvdt = Vec3::new(-3.0, 1.0, 20.0);
    let drag = Vec3::new(1e-4, -2e-5, 3e-4);
    let displaced = f.density * 4.0 / 3.0 * PI * p.radius.powi(3);
    let want = drag + displaced * a_f + 0.5 * displaced * (a_f - dvdt);
    let got = ALL_ON.coupled(&p, &f, a_f, drag, dvdt);
    assert!((got - want).norm() <= 1e-14 * want.norm(), "{got:?} against {want:?}");
    // Gravity, buoyancy and slip correction put nothing on the fluid but through the drag: the
    // drag is handed back to the bit.
    let body = Forces {
        gravity: Some(Gravity(G)),
        buoyancy: Some(Buoyancy),
        slip_correction: Some(SlipCorrection(1e-7)),
        ..Forces::DRAG_ONLY
    };
    let signed_zero = Vec3::new(-0.0, 1e-5, 0.0);
    let back = body.coupled(&p, &f, a_f, signed_zero, dvdt);
    assert_eq!(back.map(f64::to_bits), signed_zero.map(f64::to_bits));
}

#[test]
fn every_spec_is_one_the_scene_and_the_layout_can_offer() {
    let mut keys = std::collections::BTreeSet::new();
    for kind in EffectKind::ALL {
        let spec = kind.spec();
        assert!(keys.insert(spec.key), "{} twice", spec.key);
        assert_eq!(EffectKind::from_key(spec.key), Some(kind));
        assert!(spec.key != "drag", "drag is the law's table");
        assert!(kind.components() <= MAX_COMPONENTS, "{}", spec.key);
        if let Some(needed) = spec.needs {
            let needed = EffectKind::from_key(needed).expect("an effect needs an effect that exists");
            assert!(needed < kind, "{} is declared before {} that needs it", needed.spec().key, spec.key);
        }
        for p in spec.parameters {
            assert!(p.components == 1 || p.components == 3, "{}.{}", spec.key, p.key);
            assert!(p.variable.starts_with(spec.key), "{} is not under {}", p.variable, spec.key);
            assert!(p.key != "enabled", "`enabled` is the switch");
            assert_eq!(p.description.contains("{c}"), p.components == 3, "{}", p.variable);
            let default = &p.default[..p.components];
            assert!(default.iter().all(|x| x.is_finite()), "{}", p.variable);
            if p.accepts == Accepts::NonNegative {
                assert!(default.iter().all(|x| *x >= 0.0), "{}", p.variable);
            }
        }
        // Every effect can be built from its defaults, and then acts.
        let defaults: Vec<f64> = spec.parameters.iter().flat_map(|p| p.default[..p.components].to_vec()).collect();
        let mut forces = Forces::DRAG_ONLY;
        forces.add(kind, &defaults);
        assert!(forces.has(kind) && EffectKind::ALL.iter().filter(|k| forces.has(**k)).count() == 1);
    }
}

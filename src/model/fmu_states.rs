//! FMU states of an instance: taking, checking, restoring, holding and serializing them.
//!
//! The master's `fmi2FMUstate` is a handle into the instance's own map, so a foreign or freed
//! pointer is an unknown handle, never a memory access. A state is checked whole before any of it
//! is used: a refused state changes nothing.

use crate::decimal::Decimals;
use crate::physics::Vec3;
use crate::solver::{MethodKind, State};

use super::body::Body;
use super::cloud::Cloud;
use super::instance::{CallResult, Failure, Instance, MAX_FMU_STATES};
use super::layout::Quantity;
use super::lifecycle::States;
use super::logging::Status;
use super::snapshot::{self, HeldState, Snapshot};
use super::variables::{BaseType, Causality};

impl Instance {
    /// The instance's future as plain values.
    pub fn snapshot(&self) -> Snapshot {
        // A cloud scene's snapshot keeps the (unused) particle motion at zero, as the format has it;
        // so does a snapshot from before the body is loaded, which has no cloud either.
        let (particle, cloud) = match &self.body {
            Body::Unloaded => (State { position: Vec3::zeros(), velocity: Vec3::zeros() }, None),
            Body::Particle(motion) => (*motion, None),
            Body::Cloud(cloud) => {
                (State { position: Vec3::zeros(), velocity: Vec3::zeros() }, Some(Cloud::clone(cloud)))
            }
        };
        Snapshot {
            state: self.state.bits(),
            loaded: !matches!(self.body, Body::Unloaded),
            values: self.values.clone(),
            position: particle.position.into(),
            velocity: particle.velocity.into(),
            steps: self.steps,
            input_derivatives: self.input_derivatives.clone(),
            start_time: self.start_time,
            time: self.time,
            stop_time: self.stop_time,
            master_tolerance: self.master_tolerance,
            solver_next_step: self.solver.next_step(),
            solver_carried_acceleration: self.solver.carried_acceleration().map(Into::into),
            cloud,
        }
    }

    /// Checks everything in `s` before any of it is used.
    fn check_snapshot(&self, s: &Snapshot) -> CallResult<States> {
        let bad = |why: String| Err(Failure::error(format!("invalid FMU state: {why}")));
        let Some(state) = States::from_bits(s.state).filter(|st| {
            [
                States::INSTANTIATED,
                States::INITIALIZATION_MODE,
                States::STEP_COMPLETE,
                States::STEP_FAILED,
                States::TERMINATED,
                States::ERROR,
            ]
            .contains(st)
        }) else {
            return bad(format!("life-cycle state bits {:#x}", s.state));
        };
        let variables = &self.layout.variables;
        if s.values.len() != variables.len() {
            return bad(format!("{} values for {} variables", s.values.len(), variables.len()));
        }
        for (var, &value) in variables.iter().zip(&s.values) {
            let wrong = var.causality != Causality::Output
                && (var.domain.violation(value).is_some()
                    || (var.base == BaseType::Boolean && value != 0.0 && value != 1.0));
            if wrong {
                return bad(format!("{} = {value}", var.name));
            }
        }
        let finite = |v: &[f64]| v.iter().all(|c| c.is_finite());
        if !(finite(&s.position) && finite(&s.velocity)) {
            return bad(format!(
                "non-finite motion: position {} m, velocity {} m/s",
                Decimals(&s.position),
                Decimals(&s.velocity)
            ));
        }
        let times_ok = s.start_time.is_finite()
            && s.time.is_finite()
            && s.stop_time.is_none_or(f64::is_finite)
            && s.master_tolerance.is_none_or(|t| t.is_finite() && t > 0.0)
            && s.solver_next_step.is_none_or(|h| h.is_finite() && h > 0.0)
            && s.input_derivatives.iter().flatten().all(|d| d.is_finite());
        if !times_ok {
            return bad("non-finite or non-positive time, tolerance, step or derivative".into());
        }
        if s.input_derivatives.len() != 3 * self.layout.cells() {
            return bad(format!(
                "{} fluid velocity derivatives for {} of this model's",
                s.input_derivatives.len(),
                3 * self.layout.cells()
            ));
        }
        // Initialization loads the body, so a state from after it has one; one from before has no
        // cloud.
        let initialized = [States::STEP_COMPLETE, States::STEP_FAILED, States::TERMINATED].contains(&state);
        if !s.loaded && initialized {
            return bad(format!("nothing loaded, but the state is {}", state.name()));
        }
        if !s.loaded && s.cloud.is_some() {
            return bad("a cloud, but nothing loaded".into());
        }
        match (&s.cloud, &self.layout.cloud) {
            (None, None) => {}
            (Some(cloud), Some(scene)) => {
                if let Some(why) = cloud.inconsistency(scene.count) {
                    return bad(format!("cloud: {why}"));
                }
            }
            (Some(_), None) => return bad("a cloud, but the scene has none".into()),
            (None, Some(_)) if !s.loaded => {}
            (None, Some(_)) => return bad("no cloud, but the scene has one".into()),
        }
        if let Some(a) = s.solver_carried_acceleration {
            if !finite(&a) {
                return bad(format!("non-finite carried velocity-Verlet acceleration {} m/s2", Decimals(&a)));
            }
            let vr = self.layout.vr(Quantity::SolverMethod).expect("every scene has solver.method") as usize;
            let method = MethodKind::from_value(s.values[vr] as i64);
            if method != Some(MethodKind::VelocityVerlet) {
                return bad(format!(
                    "a carried acceleration, but solver.method = {} carries none",
                    method.map_or("?", MethodKind::name)
                ));
            }
        }
        Ok(state)
    }

    /// Makes `s` the instance's state (fmi2SetFMUstate, and the second half of
    /// fmi2DeSerializeFMUstate + fmi2SetFMUstate). Nothing changes when `s` is invalid.
    pub fn restore(&mut self, s: &Snapshot) -> CallResult {
        self.state = self.check_snapshot(s)?;
        self.values.clone_from(&s.values);
        self.refresh_forces();
        self.body = match &s.cloud {
            _ if !s.loaded => Body::Unloaded,
            None => Body::Particle(State { position: Vec3::from(s.position), velocity: Vec3::from(s.velocity) }),
            Some(cloud) => Body::Cloud(Box::new(cloud.clone())),
        };
        self.steps = s.steps;
        self.input_derivatives.clone_from(&s.input_derivatives);
        self.start_time = s.start_time;
        self.time = s.time;
        self.stop_time = s.stop_time;
        self.master_tolerance = s.master_tolerance;
        self.solver = self.configured_integrator();
        self.solver.set_next_step(s.solver_next_step);
        self.solver.set_carried_acceleration(s.solver_carried_acceleration.map(Vec3::from));
        // The restored motion is the state's, whatever start values it was loaded from.
        self.loaded_from = None;
        Ok(Status::Ok)
    }

    fn store_state(&mut self, existing: Option<u64>, s: Snapshot) -> CallResult<u64> {
        if let Some(handle) = existing {
            let slot = self.fmu_states.get_mut(&handle).ok_or_else(|| unknown(handle))?;
            *slot = HeldState::new(s);
            return Ok(handle);
        }
        if self.fmu_states.len() >= MAX_FMU_STATES {
            return Err(Failure::error(format!("{MAX_FMU_STATES} FMU states are held already: free some first")));
        }
        self.last_handle += 1;
        self.fmu_states.insert(self.last_handle, HeldState::new(s));
        Ok(self.last_handle)
    }

    /// fmi2GetFMUstate: stores the current state under a new handle, or over `existing`.
    pub fn get_fmu_state(&mut self, existing: Option<u64>) -> CallResult<u64> {
        let s = self.snapshot();
        self.store_state(existing, s)
    }

    /// fmi2SetFMUstate.
    pub fn set_fmu_state(&mut self, handle: u64) -> CallResult {
        // Out of the map while it is restored (restore needs the whole instance), then back
        // under its handle: no copy of the state.
        let held = self.fmu_states.remove(&handle).ok_or_else(|| unknown(handle))?;
        let restored = self.restore(&held.snapshot);
        self.fmu_states.insert(handle, held);
        restored
    }

    /// fmi2FreeFMUstate.
    pub fn free_fmu_state(&mut self, handle: u64) -> CallResult {
        self.fmu_states.remove(&handle).map(|_| Status::Ok).ok_or_else(|| {
            Failure::error(format!("FMUstate {handle:#x} is not a state of this instance (freed already?)"))
        })
    }

    /// fmi2SerializeFMUstate / fmi2SerializedFMUstateSize: the bytes of a held state, encoded
    /// the first time they are asked for and kept with the state.
    pub fn serialize_fmu_state(&self, handle: u64) -> CallResult<&[u8]> {
        let held = self.fmu_states.get(&handle).ok_or_else(|| unknown(handle))?;
        Ok(held.bytes.get_or_init(|| snapshot::encode(&held.snapshot, &self.guid)))
    }

    /// fmi2DeSerializeFMUstate: a held state from bytes, checked whole before it is kept.
    pub fn deserialize_fmu_state(&mut self, bytes: &[u8], existing: Option<u64>) -> CallResult<u64> {
        let s = snapshot::decode(bytes, &self.guid).map_err(Failure::error)?;
        self.check_snapshot(&s)?;
        self.store_state(existing, s)
    }
}

/// The failure for a handle the instance does not hold.
fn unknown(handle: u64) -> Failure {
    Failure::error(format!("FMUstate {handle:#x} is not a state of this instance (freed, or from elsewhere)"))
}

#[cfg(test)]
mod tests {
    //! The carried velocity-Verlet force through the instance's get/set/serialize path.
    use std::sync::Arc;

    use super::*;
    use crate::description::{default_layout, guid};
    use crate::model::logging::{LogCategory, LogSink};
    use crate::model::snapshot::{decode, encode};

    struct Quiet;
    impl LogSink for Quiet {
        fn log(&self, _: Status, _: LogCategory, _: &str) {}
    }

    /// A power of two, so that a communication step is exactly K internal steps.
    const H: f64 = 1.0 / 4096.0;
    const STEP: f64 = 16.0 * H;

    fn vr(name: &str) -> u32 {
        default_layout().find(name).unwrap_or_else(|| panic!("{name} is a variable of the default FMU"))
    }

    fn fresh() -> Instance {
        Instance::new(Arc::clone(default_layout()), guid(), false, Box::new(Quiet))
    }

    /// An initialized instance: velocity Verlet with step H, a grain thrown into a slanted
    /// updraft with gravity.
    fn thrown_grain() -> Instance {
        let mut i = fresh();
        i.setup_experiment(None, 0.0, None).unwrap();
        i.enter_initialization_mode().unwrap();
        i.set_integer(&[vr("solver.method")], &[MethodKind::VelocityVerlet as i32]).unwrap();
        i.set_boolean(&[vr("gravity.enabled")], &[true]).unwrap();
        let reals = [
            ("solver.step", H),
            ("fluid.velocity.x", 0.3),
            ("fluid.velocity.z", 0.4),
            ("particle.initial_velocity.x", 1.0),
            ("particle.initial_velocity.y", 0.5),
            ("particle.initial_velocity.z", -0.5),
        ];
        for (name, value) in reals {
            i.set_real(&[vr(name)], &[value]).unwrap();
        }
        i.exit_initialization_mode().unwrap();
        i
    }

    /// Position and velocity bits after `n` more communication steps.
    fn future(i: &mut Instance, n: usize) -> Vec<u64> {
        let mut out = Vec::new();
        for _ in 0..n {
            let t = i.last_successful_time();
            assert_eq!(i.do_step(t, STEP).unwrap(), Status::Ok);
            let s = i.snapshot();
            out.extend(s.position.iter().chain(&s.velocity).map(|v| v.to_bits()));
        }
        out
    }

    #[test]
    fn a_state_holds_the_carried_force_and_replays_a_bit_identical_future() {
        let mut i = thrown_grain();
        assert_eq!(i.snapshot().solver_carried_acceleration, None, "initialization starts fresh");
        future(&mut i, 2);
        let state = i.snapshot();
        assert!(state.solver_carried_acceleration.is_some_and(|a| a.iter().all(|c| c.is_finite())));
        let expected = future(&mut i, 3);
        // The same instance, restored.
        i.restore(&state).unwrap();
        assert_eq!(future(&mut i, 3), expected);
        // A fresh instance, from the bytes.
        let bytes = encode(&state, guid());
        let mut fresh = fresh();
        fresh.restore(&decode(&bytes, guid()).unwrap()).unwrap();
        assert_eq!(future(&mut fresh, 3), expected);
        // Without the carried force the future differs: the field is what makes it identical.
        let mut forgotten = thrown_grain();
        forgotten.restore(&Snapshot { solver_carried_acceleration: None, ..state.clone() }).unwrap();
        assert_ne!(future(&mut forgotten, 3), expected);
        // Reset starts fresh again.
        i.reset().unwrap();
        assert_eq!(i.snapshot().solver_carried_acceleration, None);
    }

    #[test]
    fn a_non_finite_or_misplaced_carried_force_or_motion_is_refused_and_changes_nothing() {
        let mut i = thrown_grain();
        future(&mut i, 1);
        let good = i.snapshot();
        let carried = good.solver_carried_acceleration.unwrap();
        for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            let mut a = carried;
            a[1] = bad;
            let s = Snapshot { solver_carried_acceleration: Some(a), ..good.clone() };
            let err = i.restore(&s).unwrap_err();
            assert!(err.message.contains("carried"), "{}", err.message);
            assert_eq!(i.snapshot(), good, "a refused state changed the instance");
            let s = Snapshot { velocity: [0.0, bad, 0.0], ..good.clone() };
            let err = i.restore(&s).unwrap_err();
            assert!(err.message.contains("motion"), "{}", err.message);
            assert_eq!(i.snapshot(), good, "a refused state changed the instance");
        }
        // A carried force for a method that carries none.
        let mut values = good.values.clone();
        values[vr("solver.method") as usize] = MethodKind::Rk4 as i64 as f64;
        let s = Snapshot { values, ..good.clone() };
        let err = i.restore(&s).unwrap_err();
        assert!(err.message.contains("rk4"), "{}", err.message);
        assert_eq!(i.snapshot(), good);
    }
}

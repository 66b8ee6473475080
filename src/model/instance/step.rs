//! fmi2DoStep: a communication step of the particle, or of every parcel of the cloud.

use crate::decimal::{Decimal, Decimals};
use crate::solver::{Method, SolveError};

use super::super::body::Body;
use super::super::cloud::{Boundary, Failing, Feed, FluidField, Step};
use super::super::layout::{Layout, Quantity};
use super::super::lifecycle::States;
use super::super::logging::LogCategory;
#[cfg(feature = "fault-injection")]
use super::INJECTED_FAULT_STEP;
use super::{CallResult, Failure, Gas, Instance, Status, TIME_TOLERANCE};

impl Instance {
    /// fmi2DoStep: advances from `t` (which must be the FMU's time) by `h`.
    pub fn do_step(&mut self, t: f64, h: f64) -> CallResult {
        #[cfg(feature = "fault-injection")]
        if h == INJECTED_FAULT_STEP {
            panic!("injected fault at t = {t}");
        }
        if !(h.is_finite() && h > 0.0) {
            return Err(Failure::error(format!(
                "communicationStepSize = {} s must be a finite number > 0",
                Decimal(h)
            )));
        }
        let slack = TIME_TOLERANCE * self.time.abs().max(h);
        // Written so that a NaN communication point fails the test too.
        #[allow(clippy::neg_cmp_op_on_partial_ord)]
        if !((t - self.time).abs() <= slack) {
            return Err(Failure::error(format!(
                "currentCommunicationPoint = {} s is not the FMU's current time {} s",
                Decimal(t),
                Decimal(self.time)
            )));
        }
        if let Some(stop) = self.stop_time
            && t + h > stop + TIME_TOLERANCE * stop.abs().max(h)
        {
            return Err(Failure::error(format!(
                "the step from {} s by {} s ends after stopTime = {} s",
                Decimal(t),
                Decimal(h),
                Decimal(stop)
            )));
        }
        for &vr in self.layout.inputs() {
            self.check_value(&self.layout.variables[vr as usize], self.values[vr as usize])?;
        }
        let motion = match &self.body {
            Body::Particle(motion) => *motion,
            Body::Cloud(_) => return self.step_cloud(t, h),
            Body::Unloaded => unreachable!("fmi2DoStep comes after fmi2ExitInitializationMode, which loads the body"),
        };
        let problem = self.problem();
        let mut solver = self.solver;
        let (next, stats) = match solver.advance(&problem, &motion, h) {
            Ok(done) => done,
            Err(e @ SolveError::Unstable { .. }) => {
                // The step cannot be made as asked; the state stays at t, where the master can
                // read fmi2LastSuccessfulTime and decide.
                self.state = States::STEP_FAILED;
                self.log(Status::Discard, LogCategory::StatusDiscard, || {
                    format!("fmi2DoStep: step from t = {} s discarded: {e}", Decimal(t))
                });
                return Ok(Status::Discard);
            }
            Err(e) => return Err(Failure::error(format!("integration from t = {} s failed: {e}", Decimal(t)))),
        };
        // The fluid velocity input as the FMU extrapolated it to the end of the step: checked
        // before anything is kept, so that an overflow is this call's error, not the next one's.
        let fluid_end = problem.fluid_velocity_at(h);
        if !fluid_end.iter().all(|c| c.is_finite()) {
            return Err(Failure::error(format!(
                "the fluid velocity extrapolated to t = {} s overflows f64 (velocity {} m/s, acceleration {} m/s2)",
                Decimal(t + h),
                Decimals(problem.fluid_velocity.as_slice()),
                Decimals(problem.fluid_acceleration.as_slice())
            )));
        }
        self.solver = solver;
        self.body = Body::Particle(next);
        self.steps = stats.accepted;
        let first = self.layout.vr(Quantity::FluidVelocity).expect("every scene has the fluid velocity") as usize;
        self.values[first..first + 3].copy_from_slice(fluid_end.as_slice());
        self.time = t + h;
        self.log(Status::Ok, LogCategory::Solver, || {
            format!(
                "t = {} s, {}: {} steps accepted, {} rejected, {} drag evaluations, next step {}",
                Decimal(self.time),
                self.method().name(),
                stats.accepted,
                stats.rejected,
                stats.drag_evaluations,
                self.solver.next_step().map_or_else(|| "fixed".to_string(), |h| format!("{} s", Decimal(h)))
            )
        });
        Ok(Status::Ok)
    }

    /// The feed as the values set it now, in a scene with an injection.
    fn feed<'a>(&self, layout: &'a Layout) -> Option<Feed<'a>> {
        let scene = layout.cloud.as_ref()?.injection.as_ref()?;
        let mass_flow = self.required(Quantity::InletMassFlow);
        let parcel_mass = match self.quantity(Quantity::InletParcelMass, 0) {
            Some(m) => m,
            None => mass_flow / self.required(Quantity::InletParcelRate),
        };
        let vector = |q: Quantity| self.vector(q).map(Into::into);
        Some(Feed {
            scene,
            mass_flow,
            parcel_mass,
            radius: self.scalar_parameters(Quantity::INLET_RADIUS).unwrap_or_default(),
            density: self.scalar_parameters(Quantity::INLET_DENSITY).unwrap_or_default(),
            position: vector(Quantity::InletPosition),
            velocity: vector(Quantity::InletVelocity),
            slip: vector(Quantity::InletSlip),
        })
    }

    /// fmi2DoStep of a cloud scene, the step's arguments checked: every parcel by its own
    /// integrator (see [`super::cloud`]).
    fn step_cloud(&mut self, t: f64, h: f64) -> CallResult {
        // The inputs of each cell, in buffers the instance keeps (a step allocates nothing).
        let mut gas = std::mem::take(&mut self.gas);
        gas.fluids.clear();
        gas.accelerations.clear();
        for k in 0..self.layout.cells() {
            gas.fluids.push(self.fluid_in(k));
            gas.accelerations.push(self.fluid_acceleration_in(k));
        }
        let result = self.step_cloud_in(t, h, &mut gas);
        self.gas = gas;
        result
    }

    /// [`Instance::step_cloud`] with each cell's fluid and acceleration in `gas`.
    fn step_cloud_in(&mut self, t: f64, h: f64, gas: &mut Gas) -> CallResult {
        let Gas { fluids, accelerations, ends: fluid_end } = gas;
        let cells = fluids.len();
        fluid_end.clear();
        for (fluid, a_f) in fluids.iter().zip(accelerations.iter()) {
            let end = fluid.velocity + a_f * h;
            if !end.iter().all(|c| c.is_finite()) {
                return Err(Failure::error(format!(
                    "the fluid velocity extrapolated to t = {} s overflows f64 (velocity {} m/s, acceleration {} m/s2)",
                    Decimal(t + h),
                    Decimals(fluid.velocity.as_slice()),
                    Decimals(a_f.as_slice())
                )));
            }
            fluid_end.extend(end.iter());
        }
        let forces = self.forces();
        // Borrowed, not an Arc clone: no atomic increment and decrement at every doStep.
        let layout = &*self.layout;
        let boundary = layout.cloud.as_ref().and_then(|c| c.domain.as_ref()).map(|domain| Boundary {
            domain,
            restitution: self.quantity(Quantity::WallRestitution, 0).unwrap_or(1.0),
            friction: self.quantity(Quantity::WallFriction, 0).unwrap_or(0.0),
        });
        let feed = self.feed(layout);
        let field = match &layout.profile {
            None => FluidField::Uniform { fluid: &fluids[0], a_f: accelerations[0] },
            Some(profile) => FluidField::Cells { profile, fluids, a_f: accelerations },
        };
        let step =
            Step { field, forces: &forces, template: self.solver, h, boundary, feed, times: (t, self.start_time) };
        let threads = self.threads();
        let Body::Cloud(cloud) = &mut self.body else { unreachable!("do_step steps a cloud scene's cloud here") };
        let parallel = cloud.is_parallel();
        let advanced = self.workers.run(threads, parallel, |pool| cloud.advance(&step, pool));
        let refused = cloud.fed.refused_last;
        let which = |failing: Failing| match failing {
            Failing::Parcel(i) => format!("parcel {}", i + 1),
            Failing::Injected(n) => format!("parcel {} of the feed (injected in this step)", n + 1),
        };
        match advanced {
            Ok(()) => {}
            Err((failing, e @ SolveError::Unstable { .. })) => {
                self.state = States::STEP_FAILED;
                self.log(Status::Discard, LogCategory::StatusDiscard, || {
                    format!("fmi2DoStep: step from t = {} s discarded: {}: {e}", Decimal(t), which(failing))
                });
                return Ok(Status::Discard);
            }
            Err((failing, e)) => {
                return Err(Failure::error(format!(
                    "integration from t = {} s failed for {}: {e}",
                    Decimal(t),
                    which(failing)
                )));
            }
        }
        if advanced.is_ok() && refused > 0 {
            // Once per step, however many were refused; the run goes on.
            self.log(Status::Warning, LogCategory::StatusWarning, || {
                format!(
                    "fmi2DoStep from t = {} s: every slot of the cloud was taken, {refused} fed parcels refused \
                     (counted in inlet.mass_refused); a larger cloud.count makes room",
                    Decimal(t)
                )
            });
        }
        let first = self.layout.vr(Quantity::FluidVelocity).expect("every scene has the fluid velocity") as usize;
        self.values[first..first + 3 * cells].copy_from_slice(fluid_end);
        self.time = t + h;
        self.log(Status::Ok, LogCategory::Solver, || {
            let Body::Cloud(cloud) = &self.body else { unreachable!("a cloud scene's body is its cloud") };
            format!(
                "t = {} s, {}: {} steps over {} parcels ({} escaped)",
                Decimal(self.time),
                self.method().name(),
                cloud.steps,
                cloud.active,
                cloud.escaped.count
            )
        });
        Ok(Status::Ok)
    }
}

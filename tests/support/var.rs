//! The variables of the default `ParticleDrag.fmu`, by name.
//!
//! A test names a variable as a master does, by its name in the model description; `vr()` looks
//! the name up in the default scene's layout, so a test never assumes a value reference.

use particle_drag_fmu::description::default_layout;

macro_rules! variables {
    ($($id:ident = $name:literal,)*) => {
        /// A variable of the default FMU.
        #[derive(Clone, Copy, Debug, PartialEq, Eq)]
        pub enum Var { $($id,)* }

        impl Var {
            /// Every variable named here.
            pub const ALL: &[Var] = &[$(Var::$id,)*];

            /// The name in the model description.
            pub const fn name(self) -> &'static str {
                match self { $(Var::$id => $name,)* }
            }
        }
    };
}

variables! {
    FluidVelocityX = "fluid.velocity.x",
    FluidVelocityY = "fluid.velocity.y",
    FluidVelocityZ = "fluid.velocity.z",
    FluidDensity = "fluid.density",
    FluidViscosity = "fluid.viscosity",
    ParticleRadius = "particle.radius",
    ParticleDensity = "particle.density",
    InitialPositionX = "particle.initial_position.x",
    InitialPositionY = "particle.initial_position.y",
    InitialPositionZ = "particle.initial_position.z",
    InitialVelocityX = "particle.initial_velocity.x",
    InitialVelocityY = "particle.initial_velocity.y",
    InitialVelocityZ = "particle.initial_velocity.z",
    GravityEnabled = "gravity.enabled",
    GravityX = "gravity.x",
    GravityY = "gravity.y",
    GravityZ = "gravity.z",
    BuoyancyEnabled = "buoyancy.enabled",
    SolverMethod = "solver.method",
    SolverTolerance = "solver.tolerance",
    SolverStep = "solver.step",
    PositionX = "particle.position.x",
    PositionY = "particle.position.y",
    PositionZ = "particle.position.z",
    VelocityX = "particle.velocity.x",
    VelocityY = "particle.velocity.y",
    VelocityZ = "particle.velocity.z",
    DragForceX = "particle.drag_force.x",
    DragForceY = "particle.drag_force.y",
    DragForceZ = "particle.drag_force.z",
    Reynolds = "particle.reynolds",
    SolverSteps = "solver.steps",
}

impl Var {
    /// The value reference in the default FMU.
    pub fn vr(self) -> u32 {
        default_layout()
            .find(self.name())
            .unwrap_or_else(|| panic!("{} is not a variable of the default FMU", self.name()))
    }
}

//! The one table that declares every model variable.
//!
//! The value references, the getters and setters, the checks on set values, the
//! `modelDescription.xml`, the ModelStructure and the documented variable table all derive
//! from [`VARIABLES`]. A variable's value reference is its position in the table, which is
//! also its index into the instance's value store.

/// Base type of a variable, as in `<ScalarVariable>`'s child element.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BaseType {
    /// `<Real>`: `f64`.
    Real,
    /// `<Integer>`: `i32`.
    Integer,
    /// `<Boolean>`.
    Boolean,
    /// `<Enumeration declaredType="SolverMethod">`, read and written as Integer. The model has
    /// one enumeration type, [`ENUMERATION_TYPE`], whose items are [`MethodKind::ALL`].
    Enumeration,
}

/// The name of the model's one enumeration type.
pub const ENUMERATION_TYPE: &str = "SolverMethod";

impl BaseType {
    /// The element name in the model description.
    pub const fn element(self) -> &'static str {
        match self {
            BaseType::Real => "Real",
            BaseType::Integer => "Integer",
            BaseType::Boolean => "Boolean",
            BaseType::Enumeration => "Enumeration",
        }
    }

    /// The base type of the fmi2Get/Set functions that access it.
    pub const fn access(self) -> BaseType {
        match self {
            BaseType::Enumeration => BaseType::Integer,
            other => other,
        }
    }
}

/// FMI 2.0 causality.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    /// Set by the user before initialization.
    Parameter,
    /// Set by the master, also between steps.
    Input,
    /// Computed by the FMU.
    Output,
}

/// FMI 2.0 variability.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variability {
    /// Constant after initialization.
    Fixed,
    /// Changes only at communication points (Integer and Boolean outputs).
    Discrete,
    /// May change continuously.
    Continuous,
}

/// FMI 2.0 `initial` attribute.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Initial {
    /// The start value is the value.
    Exact,
    /// Computed by the FMU during initialization.
    Calculated,
}

/// Units of the model, with their SI base-unit exponents.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Unit {
    /// m
    Metre,
    /// m/s
    MetrePerSecond,
    /// m/s2
    MetrePerSecondSquared,
    /// kg/m3
    KilogramPerCubicMetre,
    /// Pa.s
    PascalSecond,
    /// N
    Newton,
    /// s
    Second,
    /// 1 (dimensionless)
    One,
}

impl Unit {
    /// Every unit, in the order of `<UnitDefinitions>`.
    pub const ALL: [Unit; 8] = [
        Unit::Second,
        Unit::Metre,
        Unit::MetrePerSecond,
        Unit::MetrePerSecondSquared,
        Unit::KilogramPerCubicMetre,
        Unit::PascalSecond,
        Unit::Newton,
        Unit::One,
    ];

    /// The unit's name in the model description.
    pub const fn symbol(self) -> &'static str {
        match self {
            Unit::Metre => "m",
            Unit::MetrePerSecond => "m/s",
            Unit::MetrePerSecondSquared => "m/s2",
            Unit::KilogramPerCubicMetre => "kg/m3",
            Unit::PascalSecond => "Pa.s",
            Unit::Newton => "N",
            Unit::Second => "s",
            Unit::One => "1",
        }
    }

    /// Exponents of the SI base units, as `<BaseUnit>` attributes (zeros left out).
    pub const fn base_exponents(self) -> &'static [(&'static str, i32)] {
        match self {
            Unit::Metre => &[("m", 1)],
            Unit::MetrePerSecond => &[("m", 1), ("s", -1)],
            Unit::MetrePerSecondSquared => &[("m", 1), ("s", -2)],
            Unit::KilogramPerCubicMetre => &[("kg", 1), ("m", -3)],
            Unit::PascalSecond => &[("kg", 1), ("m", -1), ("s", -1)],
            Unit::Newton => &[("kg", 1), ("m", 1), ("s", -2)],
            Unit::Second => &[("s", 1)],
            Unit::One => &[],
        }
    }
}

/// The values a variable accepts. Checked on every set, at initialization and at each step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Domain {
    /// Any finite number.
    Finite,
    /// A finite number > 0.
    Positive,
    /// A finite number ≥ 0.
    NonNegative,
    /// An enumeration item value, 1 to the number of items.
    Item {
        /// Number of items.
        count: u32,
    },
    /// A finite number in `[min, max]`.
    Range {
        /// Smallest accepted value.
        min: f64,
        /// Largest accepted value.
        max: f64,
    },
    /// A Boolean (any fmi2Boolean; non-zero is true).
    Flag,
    /// A count ≥ 0 (outputs only).
    Count,
}

impl Domain {
    /// Why `value` is outside the domain, or `None` when it is inside.
    pub fn violation(self, value: f64) -> Option<&'static str> {
        if !value.is_finite() {
            return Some("must be a finite number");
        }
        match self {
            Domain::Positive if value <= 0.0 => Some("must be > 0"),
            Domain::NonNegative if value < 0.0 => Some("must be >= 0"),
            Domain::Item { count } if value.fract() != 0.0 || !(1.0..=count as f64).contains(&value) => {
                Some("is not an item of the enumeration")
            }
            Domain::Range { min, max } if !(min..=max).contains(&value) => Some("is out of range"),
            Domain::Count if value < 0.0 => Some("must be >= 0"),
            _ => None,
        }
    }

    /// The inclusive `(min, max)` written to the model description.
    pub fn bounds(self) -> (Option<f64>, Option<f64>) {
        match self {
            Domain::Positive | Domain::NonNegative | Domain::Count => (Some(0.0), None),
            Domain::Item { count } => (Some(1.0), Some(count as f64)),
            Domain::Range { min, max } => (Some(min), Some(max)),
            Domain::Finite | Domain::Flag => (None, None),
        }
    }
}

/// One model variable.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Variable {
    /// Structured name, e.g. `fluid.velocity.x`.
    pub name: &'static str,
    /// What it means, for the model description and the docs.
    pub description: &'static str,
    /// Base type.
    pub base: BaseType,
    /// Causality.
    pub causality: Causality,
    /// Variability.
    pub variability: Variability,
    /// `initial` attribute (`None` for inputs, which must not have one).
    pub initial: Option<Initial>,
    /// Start value (`None` for calculated outputs).
    pub start: Option<f64>,
    /// Unit (Real variables only).
    pub unit: Option<Unit>,
    /// Accepted values.
    pub domain: Domain,
    /// For outputs: the inputs and parameters the value is computed from. The `Outputs`
    /// dependencies (direct feedthrough) are the inputs among them; `InitialUnknowns` lists all.
    pub depends_on: &'static [Var],
}

impl Variable {
    const fn new(name: &'static str, base: BaseType, causality: Causality, description: &'static str) -> Self {
        Variable {
            name,
            description,
            base,
            causality,
            variability: Variability::Fixed,
            initial: None,
            start: None,
            unit: None,
            domain: Domain::Finite,
            depends_on: &[],
        }
    }

    /// A continuous Real input with a start value.
    const fn input(name: &'static str, unit: Unit, start: f64, domain: Domain, description: &'static str) -> Self {
        let mut v = Self::new(name, BaseType::Real, Causality::Input, description);
        v.variability = Variability::Continuous;
        v.start = Some(start);
        v.unit = Some(unit);
        v.domain = domain;
        v
    }

    /// A fixed Real parameter.
    const fn parameter(name: &'static str, unit: Unit, start: f64, domain: Domain, description: &'static str) -> Self {
        let mut v = Self::new(name, BaseType::Real, Causality::Parameter, description);
        v.initial = Some(Initial::Exact);
        v.start = Some(start);
        v.unit = Some(unit);
        v.domain = domain;
        v
    }

    /// A fixed Boolean parameter.
    const fn flag(name: &'static str, start: bool, description: &'static str) -> Self {
        let mut v = Self::new(name, BaseType::Boolean, Causality::Parameter, description);
        v.initial = Some(Initial::Exact);
        v.start = Some(if start { 1.0 } else { 0.0 });
        v.domain = Domain::Flag;
        v
    }

    /// A continuous Real output.
    const fn output(
        name: &'static str,
        unit: Unit,
        domain: Domain,
        description: &'static str,
        depends_on: &'static [Var],
    ) -> Self {
        let mut v = Self::new(name, BaseType::Real, Causality::Output, description);
        v.variability = Variability::Continuous;
        v.initial = Some(Initial::Calculated);
        v.unit = Some(unit);
        v.domain = domain;
        v.depends_on = depends_on;
        v
    }

    /// A fixed enumeration parameter of type [`ENUMERATION_TYPE`], with item value `start`.
    const fn enumeration(name: &'static str, start: u32, count: u32, description: &'static str) -> Self {
        let mut v = Self::new(name, BaseType::Enumeration, Causality::Parameter, description);
        v.initial = Some(Initial::Exact);
        v.start = Some(start as f64);
        v.domain = Domain::Item { count };
        v
    }

    /// A discrete Integer output that counts something.
    const fn count(name: &'static str, description: &'static str) -> Self {
        let mut v = Self::new(name, BaseType::Integer, Causality::Output, description);
        v.variability = Variability::Discrete;
        v.initial = Some(Initial::Calculated);
        v.domain = Domain::Count;
        v
    }
}

macro_rules! variables {
    ($( $(#[$doc:meta])* $id:ident = $def:expr; )*) => {
        /// Names every model variable; `Var::X as u32` is its value reference.
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
        #[repr(u32)]
        pub enum Var { $( $(#[$doc])* $id, )* }

        /// Every model variable, indexed by value reference.
        pub const VARIABLES: &[Variable] = &[ $( $def, )* ];

        impl Var {
            /// Every variable, in value-reference order.
            pub const ALL: &[Var] = &[ $( Var::$id, )* ];
        }
    };
}

use crate::solver::MethodKind;
use Domain::{Finite, Positive};
use Unit::*;

/// Slip-velocity dependencies of the drag force and Reynolds number.
const DRAG_DEPENDS: &[Var] = &[
    Var::FluidVelocityX,
    Var::FluidVelocityY,
    Var::FluidVelocityZ,
    Var::FluidDensity,
    Var::FluidViscosity,
    Var::ParticleRadius,
    Var::InitialVelocityX,
    Var::InitialVelocityY,
    Var::InitialVelocityZ,
];

variables! {
    /// fluid.velocity.x
    FluidVelocityX = Variable::input("fluid.velocity.x", MetrePerSecond, 0.0, Finite,
        "Fluid velocity, x component (uniform around the particle; at rest by default)");
    /// fluid.velocity.y
    FluidVelocityY = Variable::input("fluid.velocity.y", MetrePerSecond, 0.0, Finite,
        "Fluid velocity, y component (uniform around the particle; at rest by default)");
    /// fluid.velocity.z
    FluidVelocityZ = Variable::input("fluid.velocity.z", MetrePerSecond, 0.0, Finite,
        "Fluid velocity, z component (uniform around the particle; at rest by default)");
    /// fluid.density
    FluidDensity = Variable::input("fluid.density", KilogramPerCubicMetre, 1.2, Positive,
        "Fluid density rho_f (> 0)");
    /// fluid.viscosity
    FluidViscosity = Variable::input("fluid.viscosity", PascalSecond, 1.8e-5, Positive,
        "Fluid dynamic viscosity mu_f (> 0)");
    /// particle.radius
    ParticleRadius = Variable::parameter("particle.radius", Metre, 50e-6, Positive,
        "Particle radius r (> 0)");
    /// particle.density
    ParticleDensity = Variable::parameter("particle.density", KilogramPerCubicMetre, 2650.0, Positive,
        "Particle material density rho_p (> 0)");
    /// particle.initial_position.x
    InitialPositionX = Variable::parameter("particle.initial_position.x", Metre, 0.0, Finite,
        "Particle position at the start time, x component");
    /// particle.initial_position.y
    InitialPositionY = Variable::parameter("particle.initial_position.y", Metre, 0.0, Finite,
        "Particle position at the start time, y component");
    /// particle.initial_position.z
    InitialPositionZ = Variable::parameter("particle.initial_position.z", Metre, 0.0, Finite,
        "Particle position at the start time, z component");
    /// particle.initial_velocity.x
    InitialVelocityX = Variable::parameter("particle.initial_velocity.x", MetrePerSecond, 0.0, Finite,
        "Particle velocity at the start time, x component");
    /// particle.initial_velocity.y
    InitialVelocityY = Variable::parameter("particle.initial_velocity.y", MetrePerSecond, 0.0, Finite,
        "Particle velocity at the start time, y component");
    /// particle.initial_velocity.z
    InitialVelocityZ = Variable::parameter("particle.initial_velocity.z", MetrePerSecond, 0.0, Finite,
        "Particle velocity at the start time, z component");
    /// gravity.enabled
    GravityEnabled = Variable::flag("gravity.enabled", false,
        "Apply gravity m*g (off by default: drag only, as the LAMMPS fix)");
    /// gravity.x
    GravityX = Variable::parameter("gravity.x", MetrePerSecondSquared, 0.0, Finite,
        "Gravitational acceleration, x component (used when gravity.enabled)");
    /// gravity.y
    GravityY = Variable::parameter("gravity.y", MetrePerSecondSquared, 0.0, Finite,
        "Gravitational acceleration, y component (used when gravity.enabled)");
    /// gravity.z
    GravityZ = Variable::parameter("gravity.z", MetrePerSecondSquared, -9.80665, Finite,
        "Gravitational acceleration, z component (used when gravity.enabled)");
    /// buoyancy.enabled
    BuoyancyEnabled = Variable::flag("buoyancy.enabled", false,
        "Apply Archimedes buoyancy -rho_f*V*g (acts only together with gravity)");
    /// solver.method
    SolverMethod = Variable::enumeration("solver.method", MethodKind::ExponentialRosenbrock as u32,
        MethodKind::ALL.len() as u32,
        "Integration method (enumeration SolverMethod; default exponential_rosenbrock)");
    /// solver.tolerance
    SolverTolerance = Variable::parameter("solver.tolerance", One, 1e-9,
        Domain::Range { min: 1e-14, max: 0.1 },
        "Relative tolerance of the error-controlled methods (a master's tighter fmi2SetupExperiment tolerance wins)");
    /// solver.step
    SolverStep = Variable::parameter("solver.step", Second, 0.0, Domain::NonNegative,
        "Internal step of the fixed-step methods; 0 = one step per communication step, sub-stepped to stay stable (ignored by the error-controlled methods)");
    /// particle.position.x
    PositionX = Variable::output("particle.position.x", Metre, Finite,
        "Particle position, x component", &[Var::InitialPositionX]);
    /// particle.position.y
    PositionY = Variable::output("particle.position.y", Metre, Finite,
        "Particle position, y component", &[Var::InitialPositionY]);
    /// particle.position.z
    PositionZ = Variable::output("particle.position.z", Metre, Finite,
        "Particle position, z component", &[Var::InitialPositionZ]);
    /// particle.velocity.x
    VelocityX = Variable::output("particle.velocity.x", MetrePerSecond, Finite,
        "Particle velocity, x component", &[Var::InitialVelocityX]);
    /// particle.velocity.y
    VelocityY = Variable::output("particle.velocity.y", MetrePerSecond, Finite,
        "Particle velocity, y component", &[Var::InitialVelocityY]);
    /// particle.velocity.z
    VelocityZ = Variable::output("particle.velocity.z", MetrePerSecond, Finite,
        "Particle velocity, z component", &[Var::InitialVelocityZ]);
    /// particle.drag_force.x
    DragForceX = Variable::output("particle.drag_force.x", Newton, Finite,
        "Drag force of the fluid on the particle at the current time, x component", DRAG_DEPENDS);
    /// particle.drag_force.y
    DragForceY = Variable::output("particle.drag_force.y", Newton, Finite,
        "Drag force of the fluid on the particle at the current time, y component", DRAG_DEPENDS);
    /// particle.drag_force.z
    DragForceZ = Variable::output("particle.drag_force.z", Newton, Finite,
        "Drag force of the fluid on the particle at the current time, z component", DRAG_DEPENDS);
    /// particle.reynolds
    Reynolds = Variable::output("particle.reynolds", One, Domain::NonNegative,
        "Particle Reynolds number rho_f*|v - u_f|*2r/mu_f at the current time", DRAG_DEPENDS);
    /// solver.steps
    SolverSteps = Variable::count("solver.steps",
        "Internal integrator steps accepted in the last fmi2DoStep");
}

/// Number of model variables.
pub const COUNT: usize = VARIABLES.len();

impl Var {
    /// The variable's declaration.
    pub fn def(self) -> &'static Variable {
        &VARIABLES[self as usize]
    }

    /// The variable with value reference `vr`, if any.
    pub fn from_vr(vr: u32) -> Option<Var> {
        Var::ALL.get(vr as usize).copied()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_are_unique_and_the_enum_matches_the_table() {
        assert_eq!(Var::ALL.len(), VARIABLES.len());
        for (i, v) in Var::ALL.iter().enumerate() {
            assert_eq!(*v as usize, i);
        }
        let mut names: Vec<_> = VARIABLES.iter().map(|v| v.name).collect();
        names.sort();
        names.dedup();
        assert_eq!(names.len(), VARIABLES.len());
    }

    #[test]
    fn every_start_value_is_inside_its_domain() {
        for v in VARIABLES {
            if let Some(start) = v.start {
                assert_eq!(v.domain.violation(start), None, "{}", v.name);
            }
            assert!(!v.description.is_empty(), "{}", v.name);
            assert_eq!(v.unit.is_some(), v.base == BaseType::Real, "{}", v.name);
        }
    }
}

//! The variable layout built from a scene: which variables the FMU has, in which order, with
//! which value references, and what each one stands for.
//!
//! A [`Layout`] is built once per scene ([`Layout::build`]). Every variable names the
//! [`Quantity`] it holds and its component, so the getters, the setters, the checks, the model
//! description and the docs all dispatch on the quantity: there is no fallback arm that would
//! silently answer 0 for a variable nobody wired up. A quantity of three components occupies three
//! consecutive value references, `offset + component`; [`Layout::vr`] gives the offset.
//!
//! The order is fixed: fluid inputs, particle parameters, effect parameters, solver parameters,
//! outputs. For the default scene it is the order the FMU has always had, so its value references
//! and its model description do not change.

use std::ops::Range;

use crate::decimal::Decimal;
use crate::physics::DragLaw;
use crate::scene::{Domain, Located, Scene, SceneError};
use crate::solver::MethodKind;

use super::variables::{BaseType, Causality, Initial, Unit, Variability};

/// What a variable holds. Vector quantities have three components (x, y, z).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Quantity {
    /// Input: fluid velocity u_f \[m/s\].
    FluidVelocity,
    /// Input: fluid density ρf \[kg/m³\].
    FluidDensity,
    /// Input: fluid viscosity μf \[Pa·s\].
    FluidViscosity,
    /// Input: fluid acceleration Du_f/Dt \[m/s²\] (scenes with pressure gradient or added mass).
    FluidAcceleration,
    /// Parameter: particle radius r \[m\].
    ParticleRadius,
    /// Parameter: particle density ρp \[kg/m³\].
    ParticleDensity,
    /// Parameter: position at the start time \[m\].
    InitialPosition,
    /// Parameter: velocity at the start time \[m/s\].
    InitialVelocity,
    /// Parameter: whether gravity acts (a switchable gravity).
    GravityEnabled,
    /// Parameter: gravitational acceleration g \[m/s²\].
    Gravity,
    /// Parameter: whether buoyancy acts (a switchable buoyancy).
    BuoyancyEnabled,
    /// Parameter: added-mass coefficient C_vm \[1\].
    AddedMassCoefficient,
    /// Parameter: mean free path λ of the slip correction \[m\].
    MeanFreePath,
    /// Parameter: the integration method (enumeration `SolverMethod`).
    SolverMethod,
    /// Parameter: relative tolerance of the error-controlled methods.
    SolverTolerance,
    /// Parameter: internal step of the fixed-step methods \[s\].
    SolverStep,
    /// Output: particle position \[m\].
    Position,
    /// Output: particle velocity \[m/s\].
    Velocity,
    /// Output: drag force on the particle \[N\].
    DragForce,
    /// Output: particle Reynolds number.
    Reynolds,
    /// Output: internal steps of the last communication step.
    SolverSteps,
}

/// The outputs the FMU computes (from the motion, the inputs and the parameters); every other
/// quantity is an input or a parameter and holds the value last set.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Computed {
    /// [`Quantity::Position`].
    Position,
    /// [`Quantity::Velocity`].
    Velocity,
    /// [`Quantity::DragForce`].
    DragForce,
    /// [`Quantity::Reynolds`].
    Reynolds,
    /// [`Quantity::SolverSteps`].
    SolverSteps,
}

impl Quantity {
    /// How the quantity is computed, for an output; `None` for an input or a parameter. Every
    /// dispatch on outputs goes through this one exhaustive match, so a new quantity must say
    /// here what it is.
    pub const fn computed(self) -> Option<Computed> {
        match self {
            Quantity::Position => Some(Computed::Position),
            Quantity::Velocity => Some(Computed::Velocity),
            Quantity::DragForce => Some(Computed::DragForce),
            Quantity::Reynolds => Some(Computed::Reynolds),
            Quantity::SolverSteps => Some(Computed::SolverSteps),
            Quantity::FluidVelocity
            | Quantity::FluidDensity
            | Quantity::FluidViscosity
            | Quantity::FluidAcceleration
            | Quantity::ParticleRadius
            | Quantity::ParticleDensity
            | Quantity::InitialPosition
            | Quantity::InitialVelocity
            | Quantity::GravityEnabled
            | Quantity::Gravity
            | Quantity::BuoyancyEnabled
            | Quantity::AddedMassCoefficient
            | Quantity::MeanFreePath
            | Quantity::SolverMethod
            | Quantity::SolverTolerance
            | Quantity::SolverStep => None,
        }
    }

    /// Every quantity, in layout order.
    pub const ALL: [Quantity; 21] = [
        Quantity::FluidVelocity,
        Quantity::FluidDensity,
        Quantity::FluidViscosity,
        Quantity::FluidAcceleration,
        Quantity::ParticleRadius,
        Quantity::ParticleDensity,
        Quantity::InitialPosition,
        Quantity::InitialVelocity,
        Quantity::GravityEnabled,
        Quantity::Gravity,
        Quantity::BuoyancyEnabled,
        Quantity::AddedMassCoefficient,
        Quantity::MeanFreePath,
        Quantity::SolverMethod,
        Quantity::SolverTolerance,
        Quantity::SolverStep,
        Quantity::Position,
        Quantity::Velocity,
        Quantity::DragForce,
        Quantity::Reynolds,
        Quantity::SolverSteps,
    ];

    /// The quantity's position in [`Quantity::ALL`] (declaration order, which a test holds).
    pub const fn index(self) -> usize {
        self as usize
    }

    /// Number of components: 3 for vectors, 1 for scalars.
    pub const fn components(self) -> usize {
        match self {
            Quantity::FluidVelocity
            | Quantity::FluidAcceleration
            | Quantity::InitialPosition
            | Quantity::InitialVelocity
            | Quantity::Gravity
            | Quantity::Position
            | Quantity::Velocity
            | Quantity::DragForce => 3,
            Quantity::FluidDensity
            | Quantity::FluidViscosity
            | Quantity::ParticleRadius
            | Quantity::ParticleDensity
            | Quantity::GravityEnabled
            | Quantity::BuoyancyEnabled
            | Quantity::AddedMassCoefficient
            | Quantity::MeanFreePath
            | Quantity::SolverMethod
            | Quantity::SolverTolerance
            | Quantity::SolverStep
            | Quantity::Reynolds
            | Quantity::SolverSteps => 1,
        }
    }
}

/// One model variable.
#[derive(Clone, Debug, PartialEq)]
pub struct Variable {
    /// Structured name, e.g. `fluid.velocity.x`.
    pub name: String,
    /// What it means, for the model description and the docs.
    pub description: String,
    /// What it holds.
    pub quantity: Quantity,
    /// Which component of a vector quantity (0 for scalars).
    pub component: usize,
    /// Base type.
    pub base: BaseType,
    /// Causality.
    pub causality: Causality,
    /// Variability.
    pub variability: Variability,
    /// `initial` attribute (`None` for inputs, which must not have one).
    pub initial: Option<Initial>,
    /// Start value (`None` for calculated outputs; Booleans as 0/1).
    pub start: Option<f64>,
    /// Unit (Real variables only).
    pub unit: Option<Unit>,
    /// Accepted values.
    pub domain: Domain,
    /// For outputs: the value references of the inputs and parameters the value is computed
    /// from. The `Outputs` dependencies are the inputs among them; `InitialUnknowns` lists all.
    pub depends_on: Vec<u32>,
}

/// The variables of one scene.
#[derive(Clone, Debug, PartialEq)]
pub struct Layout {
    /// The model name (modelIdentifier).
    pub name: String,
    /// The model description's `description`.
    pub description: String,
    /// The drag law (fixed by the scene, not a parameter).
    pub drag: DragLaw,
    /// Whether gravity acts at all (switchable or not).
    pub gravity: bool,
    /// Whether buoyancy acts at all (switchable or not).
    pub buoyancy: bool,
    /// Whether the pressure-gradient force acts.
    pub pressure_gradient: bool,
    /// Every variable, indexed by value reference.
    pub variables: Vec<Variable>,
    /// The value reference of each quantity's first component, by [`Quantity`] position.
    offsets: [Option<u32>; Quantity::ALL.len()],
}

const AXES: [&str; 3] = ["x", "y", "z"];

/// Declares the variables of one quantity, checking each start value against its domain.
struct Builder<'a> {
    scene: &'a Scene,
    variables: Vec<Variable>,
    offsets: [Option<u32>; Quantity::ALL.len()],
}

/// Start values per component, with where the scene wrote them.
struct Start {
    values: Vec<f64>,
    span: Option<Range<usize>>,
    /// The scene key, for messages.
    key: &'static str,
}

/// How one quantity is declared.
struct Declaration {
    quantity: Quantity,
    /// Name stem; vectors get `.x|.y|.z`.
    name: &'static str,
    /// Description; for vectors `{c}` is replaced by the component's name.
    description: String,
    base: BaseType,
    causality: Causality,
    unit: Option<Unit>,
    domain: Domain,
    start: Option<Start>,
    depends_on: Vec<Vec<u32>>,
}

impl Declaration {
    fn new(quantity: Quantity, name: &'static str, causality: Causality, description: impl Into<String>) -> Self {
        Declaration {
            quantity,
            name,
            description: description.into(),
            base: BaseType::Real,
            causality,
            unit: None,
            domain: Domain::Finite,
            start: None,
            depends_on: Vec::new(),
        }
    }

    fn unit(mut self, unit: Unit) -> Self {
        self.unit = Some(unit);
        self
    }

    fn domain(mut self, domain: Domain) -> Self {
        self.domain = domain;
        self
    }

    fn base(mut self, base: BaseType) -> Self {
        self.base = base;
        self
    }

    /// A scalar start value from the scene, checked against the domain; `key` is where the
    /// scene writes it.
    fn start(self, value: &Located<f64>, key: &'static str) -> Self {
        Declaration { start: Some(Start { values: vec![value.value], span: value.span.clone(), key }), ..self }
    }

    /// A vector start value from the scene.
    fn start3(self, value: &Located<[f64; 3]>, key: &'static str) -> Self {
        Declaration { start: Some(Start { values: value.value.to_vec(), span: value.span.clone(), key }), ..self }
    }

    /// A start value the scene does not write (a default of the model).
    fn fixed_start(self, values: Vec<f64>) -> Self {
        Declaration { start: Some(Start { values, span: None, key: "" }), ..self }
    }
}

impl Builder<'_> {
    fn declare(&mut self, d: Declaration) -> Result<(), SceneError> {
        let components = d.quantity.components();
        self.offsets[d.quantity.index()] = Some(self.variables.len() as u32);
        for c in 0..components {
            let (name, description) = if components == 1 {
                (d.name.to_string(), d.description.clone())
            } else {
                (format!("{}.{}", d.name, AXES[c]), d.description.replace("{c}", AXES[c]))
            };
            let start = match &d.start {
                None => None,
                Some(Start { values, span, key }) => {
                    let value = values[c];
                    if let Some(reason) = d.domain.violation(value) {
                        let shown = if components == 1 { key.to_string() } else { format!("{key}[{c}]") };
                        return Err(self.scene.error(
                            span.clone(),
                            key,
                            format!("{shown} = {} {reason}", Decimal(value)),
                        ));
                    }
                    Some(value)
                }
            };
            let variability = match d.causality {
                Causality::Parameter => Variability::Fixed,
                _ if d.base == BaseType::Real => Variability::Continuous,
                _ => Variability::Discrete,
            };
            self.variables.push(Variable {
                name,
                description,
                quantity: d.quantity,
                component: c,
                base: d.base,
                causality: d.causality,
                variability,
                initial: match d.causality {
                    Causality::Input => None,
                    Causality::Parameter => Some(Initial::Exact),
                    Causality::Output => Some(Initial::Calculated),
                },
                start,
                unit: d.unit,
                domain: d.domain,
                depends_on: d.depends_on.get(c).cloned().unwrap_or_default(),
            });
        }
        Ok(())
    }

    fn vr(&self, quantity: Quantity) -> Option<u32> {
        self.offsets[quantity.index()]
    }

    /// The value references of every component of `quantity` (empty when absent).
    fn vrs(&self, quantity: Quantity) -> Vec<u32> {
        self.vr(quantity).map_or_else(Vec::new, |first| (first..first + quantity.components() as u32).collect())
    }
}

impl Layout {
    /// The layout of `scene`, or the first start value outside its variable's domain.
    pub fn build(scene: &Scene) -> Result<Layout, SceneError> {
        use Causality::{Input, Output, Parameter};
        let mut b = Builder { scene, variables: Vec::new(), offsets: [None; Quantity::ALL.len()] };
        let effects = &scene.effects;

        let at_rest = scene.fluid.velocity.value == [0.0; 3];
        b.declare(
            Declaration::new(
                Quantity::FluidVelocity,
                "fluid.velocity",
                Input,
                if at_rest {
                    "Fluid velocity, {c} component (uniform around the particle; at rest by default)"
                } else {
                    "Fluid velocity, {c} component (uniform around the particle)"
                },
            )
            .unit(Unit::MetrePerSecond)
            .start3(&scene.fluid.velocity, "fluid.velocity"),
        )?;
        b.declare(
            Declaration::new(Quantity::FluidDensity, "fluid.density", Input, "Fluid density rho_f (> 0)")
                .unit(Unit::KilogramPerCubicMetre)
                .domain(Domain::Positive)
                .start(&scene.fluid.density, "fluid.density"),
        )?;
        b.declare(
            Declaration::new(Quantity::FluidViscosity, "fluid.viscosity", Input, "Fluid dynamic viscosity mu_f (> 0)")
                .unit(Unit::PascalSecond)
                .domain(Domain::Positive)
                .start(&scene.fluid.viscosity, "fluid.viscosity"),
        )?;
        if effects.needs_fluid_acceleration() {
            b.declare(
                Declaration::new(
                    Quantity::FluidAcceleration,
                    "fluid.acceleration",
                    Input,
                    "Fluid acceleration Du_f/Dt, {c} component, for the pressure-gradient and added-mass forces \
                     (the fluid velocity's input derivative wins where a master gives one)",
                )
                .unit(Unit::MetrePerSecondSquared)
                .fixed_start(vec![0.0; 3]),
            )?;
        }
        b.declare(
            Declaration::new(Quantity::ParticleRadius, "particle.radius", Parameter, "Particle radius r (> 0)")
                .unit(Unit::Metre)
                .domain(Domain::Positive)
                .start(&scene.particle.radius, "particle.radius"),
        )?;
        b.declare(
            Declaration::new(
                Quantity::ParticleDensity,
                "particle.density",
                Parameter,
                "Particle material density rho_p (> 0)",
            )
            .unit(Unit::KilogramPerCubicMetre)
            .domain(Domain::Positive)
            .start(&scene.particle.density, "particle.density"),
        )?;
        b.declare(
            Declaration::new(
                Quantity::InitialPosition,
                "particle.initial_position",
                Parameter,
                "Particle position at the start time, {c} component",
            )
            .unit(Unit::Metre)
            .start3(&scene.particle.initial_position, "particle.initial_position"),
        )?;
        b.declare(
            Declaration::new(
                Quantity::InitialVelocity,
                "particle.initial_velocity",
                Parameter,
                "Particle velocity at the start time, {c} component",
            )
            .unit(Unit::MetrePerSecond)
            .start3(&scene.particle.initial_velocity, "particle.initial_velocity"),
        )?;
        if let Some(gravity) = &effects.gravity {
            if let Some(on) = gravity.switch {
                let text = if on {
                    "Apply gravity m*g (on at the start)"
                } else {
                    "Apply gravity m*g (off by default: drag only, as the LAMMPS fix)"
                };
                b.declare(
                    Declaration::new(Quantity::GravityEnabled, "gravity.enabled", Parameter, text)
                        .base(BaseType::Boolean)
                        .domain(Domain::Flag)
                        .fixed_start(vec![f64::from(u8::from(on))]),
                )?;
            }
            let text = if gravity.switch.is_some() {
                "Gravitational acceleration, {c} component (used when gravity.enabled)"
            } else {
                "Gravitational acceleration, {c} component"
            };
            b.declare(
                Declaration::new(Quantity::Gravity, "gravity", Parameter, text)
                    .unit(Unit::MetrePerSecondSquared)
                    .start3(&gravity.acceleration, "effects.gravity.acceleration"),
            )?;
        }
        if let Some(Some(on)) = effects.buoyancy {
            b.declare(
                Declaration::new(
                    Quantity::BuoyancyEnabled,
                    "buoyancy.enabled",
                    Parameter,
                    "Apply Archimedes buoyancy -rho_f*V*g (acts only together with gravity)",
                )
                .base(BaseType::Boolean)
                .domain(Domain::Flag)
                .fixed_start(vec![f64::from(u8::from(on))]),
            )?;
        }
        if let Some(coefficient) = &effects.added_mass {
            b.declare(
                Declaration::new(
                    Quantity::AddedMassCoefficient,
                    "added_mass.coefficient",
                    Parameter,
                    "Added-mass coefficient C_vm (>= 0; 0.5 for a sphere): the force C_vm*rho_f*V*(Du_f/Dt - dv/dt)",
                )
                .unit(Unit::One)
                .domain(Domain::NonNegative)
                .start(coefficient, "effects.added_mass.coefficient"),
            )?;
        }
        if let Some(lambda) = &effects.slip_correction {
            b.declare(
                Declaration::new(
                    Quantity::MeanFreePath,
                    "slip_correction.mean_free_path",
                    Parameter,
                    "Mean free path lambda of the fluid's molecules (>= 0; 6.65e-8 m: air at 20 C): drag divided by \
                     the Cunningham factor 1 + Kn*(1.257 + 0.4*exp(-1.1/Kn)), Kn = lambda/r",
                )
                .unit(Unit::Metre)
                .domain(Domain::NonNegative)
                .start(lambda, "effects.slip_correction.mean_free_path"),
            )?;
        }
        let method = scene.solver.method;
        b.declare(
            Declaration::new(
                Quantity::SolverMethod,
                "solver.method",
                Parameter,
                format!("Integration method (enumeration SolverMethod; default {})", method.name()),
            )
            .base(BaseType::Enumeration)
            .domain(Domain::Item { count: MethodKind::ALL.len() as u32 })
            .fixed_start(vec![method as u32 as f64]),
        )?;
        b.declare(
            Declaration::new(
                Quantity::SolverTolerance,
                "solver.tolerance",
                Parameter,
                "Relative tolerance of the error-controlled methods (a master's tighter fmi2SetupExperiment tolerance wins)",
            )
            .unit(Unit::One)
            .domain(Domain::Range { min: 1e-14, max: 0.1 })
            .start(&scene.solver.tolerance, "solver.tolerance"),
        )?;
        b.declare(
            Declaration::new(
                Quantity::SolverStep,
                "solver.step",
                Parameter,
                "Internal step of the fixed-step methods; 0 = one step per communication step, sub-stepped to stay stable (ignored by the error-controlled methods)",
            )
            .unit(Unit::Second)
            .domain(Domain::NonNegative)
            .start(&scene.solver.step, "solver.step"),
        )?;

        // Outputs, with what each is computed from.
        let per_component = |vrs: Vec<u32>| vrs.into_iter().map(|vr| vec![vr]).collect::<Vec<_>>();
        let mut drag_depends: Vec<u32> = b.vrs(Quantity::FluidVelocity);
        drag_depends.extend(b.vrs(Quantity::FluidDensity));
        drag_depends.extend(b.vrs(Quantity::FluidViscosity));
        drag_depends.extend(b.vrs(Quantity::ParticleRadius));
        drag_depends.extend(b.vrs(Quantity::MeanFreePath));
        drag_depends.extend(b.vrs(Quantity::InitialVelocity));
        let outputs = scene.outputs;
        if outputs.position {
            let d =
                Declaration::new(Quantity::Position, "particle.position", Output, "Particle position, {c} component")
                    .unit(Unit::Metre);
            b.declare(Declaration { depends_on: per_component(b.vrs(Quantity::InitialPosition)), ..d })?;
        }
        if outputs.velocity {
            let d =
                Declaration::new(Quantity::Velocity, "particle.velocity", Output, "Particle velocity, {c} component")
                    .unit(Unit::MetrePerSecond);
            b.declare(Declaration { depends_on: per_component(b.vrs(Quantity::InitialVelocity)), ..d })?;
        }
        if outputs.drag_force {
            let d = Declaration::new(
                Quantity::DragForce,
                "particle.drag_force",
                Output,
                "Drag force of the fluid on the particle at the current time, {c} component",
            )
            .unit(Unit::Newton);
            b.declare(Declaration { depends_on: vec![drag_depends.clone(); 3], ..d })?;
        }
        if outputs.reynolds {
            let d = Declaration::new(
                Quantity::Reynolds,
                "particle.reynolds",
                Output,
                "Particle Reynolds number rho_f*|v - u_f|*2r/mu_f at the current time",
            )
            .unit(Unit::One)
            .domain(Domain::NonNegative);
            b.declare(Declaration { depends_on: vec![drag_depends.clone()], ..d })?;
        }
        if outputs.solver_steps {
            b.declare(
                Declaration::new(
                    Quantity::SolverSteps,
                    "solver.steps",
                    Output,
                    "Internal integrator steps accepted in the last fmi2DoStep",
                )
                .base(BaseType::Integer)
                .domain(Domain::Count),
            )?;
        }

        Ok(Layout {
            name: scene.name.clone(),
            description: scene.description.clone().unwrap_or_else(|| describe(scene)),
            drag: effects.drag,
            gravity: effects.gravity.is_some(),
            buoyancy: effects.buoyancy.is_some(),
            pressure_gradient: effects.pressure_gradient,
            variables: b.variables,
            offsets: b.offsets,
        })
    }

    /// The value reference of `quantity`'s first component, if the scene has it.
    pub fn vr(&self, quantity: Quantity) -> Option<u32> {
        self.offsets[quantity.index()]
    }

    /// The variable with value reference `vr`.
    pub fn variable(&self, vr: u32) -> Option<&Variable> {
        self.variables.get(vr as usize)
    }

    /// The value reference of the variable named `name`.
    pub fn find(&self, name: &str) -> Option<u32> {
        self.variables.iter().position(|v| v.name == name).map(|i| i as u32)
    }

    /// The scene's fixed physics, as text: what the variables do not show (the drag law, and
    /// which effects act). Hashed into the GUID with the description.
    pub fn physics(&self) -> String {
        format!(
            "drag={} gravity={} buoyancy={} pressure_gradient={}",
            self.drag.name(),
            self.gravity,
            self.buoyancy,
            self.pressure_gradient
        )
    }

    /// Every unit the variables use, in the order of `<UnitDefinitions>`.
    pub fn units(&self) -> Vec<Unit> {
        Unit::ALL.into_iter().filter(|u| self.variables.iter().any(|v| v.unit == Some(*u))).collect()
    }
}

/// A one-line description of a scene that does not give its own.
fn describe(scene: &Scene) -> String {
    let e = &scene.effects;
    let mut acting = vec![format!("{} drag", e.drag.name().replace('_', " "))];
    let named = [
        (e.slip_correction.is_some(), "slip correction"),
        (e.gravity.is_some(), "gravity"),
        (e.buoyancy.is_some(), "buoyancy"),
        (e.pressure_gradient, "pressure gradient"),
        (e.added_mass.is_some(), "added mass"),
    ];
    acting.extend(named.iter().filter(|(on, _)| *on).map(|(_, n)| n.to_string()));
    format!("A solid sphere in a uniform fluid ({}); scene {}", acting.join(", "), scene.name)
}

#[cfg(test)]
mod tests {
    use super::*;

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
        let text = "[model]\nname = \"A\"\n[solver]\ntolerance = 0.5\n";
        let e = Layout::build(&Scene::parse("bad.toml", text).unwrap()).unwrap_err();
        assert!(
            e.to_string().starts_with("bad.toml:4: solver.tolerance: solver.tolerance = 0.5 is out of range"),
            "{e}"
        );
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
        for absent in
            ["gravity.enabled", "buoyancy.enabled", "particle.position.x", "particle.reynolds", "solver.steps"]
        {
            assert!(!names.contains(&absent), "{absent} in {names:?}");
        }
        let first = layout.vr(Quantity::FluidAcceleration).unwrap();
        assert_eq!(layout.find("fluid.acceleration.y"), Some(first + 1));
        assert!(layout.description.contains("added mass"), "{}", layout.description);
    }
}

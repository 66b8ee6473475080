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

use std::borrow::Cow;
use std::ops::Range;

use crate::decimal::Decimal;
use crate::physics::DragLaw;
use crate::scene::{CloudScene, Domain, Face, Located, ScalarSpec, Scene, SceneError, VectorSpec};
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
    /// Output: internal steps of the last communication step (over the whole cloud in a cloud
    /// scene).
    SolverSteps,
    /// Parameter: real particles per parcel \[1\].
    CloudParcelSize,
    /// Parameter: the one radius of every parcel \[m\].
    CloudRadius,
    /// Parameter: median of the log-normal radius \[m\].
    CloudRadiusMedian,
    /// Parameter: geometric standard deviation of the log-normal radius \[1\].
    CloudRadiusSpread,
    /// Parameter: lower bound of the uniform radius \[m\].
    CloudRadiusMin,
    /// Parameter: upper bound of the uniform radius \[m\].
    CloudRadiusMax,
    /// Parameter: the one density of every parcel \[kg/m³\].
    CloudDensity,
    /// Parameter: median of the log-normal density \[kg/m³\].
    CloudDensityMedian,
    /// Parameter: geometric standard deviation of the log-normal density \[1\].
    CloudDensitySpread,
    /// Parameter: lower bound of the uniform density \[kg/m³\].
    CloudDensityMin,
    /// Parameter: upper bound of the uniform density \[kg/m³\].
    CloudDensityMax,
    /// Parameter: the one initial position of every parcel \[m\].
    CloudInitialPosition,
    /// Parameter: the one initial velocity of every parcel \[m/s\].
    CloudInitialVelocity,
    /// Calculated parameter, per parcel: its radius \[m\].
    ParcelRadius,
    /// Calculated parameter, per parcel: its density \[kg/m³\].
    ParcelDensity,
    /// Output, per parcel: position \[m\].
    ParcelPosition,
    /// Output, per parcel: velocity \[m/s\].
    ParcelVelocity,
    /// Output, per parcel: drag force on one of its particles \[N\].
    ParcelDragForce,
    /// Output, per parcel: Reynolds number.
    ParcelReynolds,
    /// Output: parcels in the cloud (not escaped).
    CloudCount,
    /// Output: mass of the real particles in the cloud \[kg\].
    CloudMass,
    /// Output: mass-weighted mean position \[m\].
    CloudMeanPosition,
    /// Output: mass-weighted mean velocity \[m/s\].
    CloudMeanVelocity,
    /// Output: the largest parcel Reynolds number.
    CloudMaxReynolds,
    /// Output: the force of the cloud on the fluid \[N\].
    CloudForceOnFluid,
    /// Output: Σ parcel_size·k·(1 + α) \[kg/s\], the drag's implicit coefficient.
    CloudForceCoefficient,
    /// Output: parcels that left the domain.
    CloudEscapedCount,
    /// Output: mass that left the domain \[kg\].
    CloudEscapedMass,
    /// Output: mass that left through the west face (x = min) \[kg\].
    EscapedWest,
    /// Output: mass that left through the east face (x = max) \[kg\].
    EscapedEast,
    /// Output: mass that left through the south face (y = min) \[kg\].
    EscapedSouth,
    /// Output: mass that left through the north face (y = max) \[kg\].
    EscapedNorth,
    /// Output: mass that left through the bottom face (z = min) \[kg\].
    EscapedBottom,
    /// Output: mass that left through the top face (z = max) \[kg\].
    EscapedTop,
    /// Output: mass-weighted mean residence time of the escaped mass \[s\].
    CloudMeanResidenceTime,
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
    /// [`Quantity::ParcelRadius`].
    ParcelRadius,
    /// [`Quantity::ParcelDensity`].
    ParcelDensity,
    /// [`Quantity::ParcelPosition`].
    ParcelPosition,
    /// [`Quantity::ParcelVelocity`].
    ParcelVelocity,
    /// [`Quantity::ParcelDragForce`].
    ParcelDragForce,
    /// [`Quantity::ParcelReynolds`].
    ParcelReynolds,
    /// [`Quantity::CloudCount`].
    CloudCount,
    /// [`Quantity::CloudMass`].
    CloudMass,
    /// [`Quantity::CloudMeanPosition`].
    CloudMeanPosition,
    /// [`Quantity::CloudMeanVelocity`].
    CloudMeanVelocity,
    /// [`Quantity::CloudMaxReynolds`].
    CloudMaxReynolds,
    /// [`Quantity::CloudForceOnFluid`].
    CloudForceOnFluid,
    /// [`Quantity::CloudForceCoefficient`].
    CloudForceCoefficient,
    /// [`Quantity::CloudEscapedCount`].
    CloudEscapedCount,
    /// [`Quantity::CloudEscapedMass`].
    CloudEscapedMass,
    /// The `Escaped*` quantities: the mass that left through one face.
    EscapedThrough(Face),
    /// [`Quantity::CloudMeanResidenceTime`].
    CloudMeanResidenceTime,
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
            Quantity::ParcelRadius => Some(Computed::ParcelRadius),
            Quantity::ParcelDensity => Some(Computed::ParcelDensity),
            Quantity::ParcelPosition => Some(Computed::ParcelPosition),
            Quantity::ParcelVelocity => Some(Computed::ParcelVelocity),
            Quantity::ParcelDragForce => Some(Computed::ParcelDragForce),
            Quantity::ParcelReynolds => Some(Computed::ParcelReynolds),
            Quantity::CloudCount => Some(Computed::CloudCount),
            Quantity::CloudMass => Some(Computed::CloudMass),
            Quantity::CloudMeanPosition => Some(Computed::CloudMeanPosition),
            Quantity::CloudMeanVelocity => Some(Computed::CloudMeanVelocity),
            Quantity::CloudMaxReynolds => Some(Computed::CloudMaxReynolds),
            Quantity::CloudForceOnFluid => Some(Computed::CloudForceOnFluid),
            Quantity::CloudForceCoefficient => Some(Computed::CloudForceCoefficient),
            Quantity::CloudEscapedCount => Some(Computed::CloudEscapedCount),
            Quantity::CloudEscapedMass => Some(Computed::CloudEscapedMass),
            Quantity::EscapedWest => Some(Computed::EscapedThrough(Face::West)),
            Quantity::EscapedEast => Some(Computed::EscapedThrough(Face::East)),
            Quantity::EscapedSouth => Some(Computed::EscapedThrough(Face::South)),
            Quantity::EscapedNorth => Some(Computed::EscapedThrough(Face::North)),
            Quantity::EscapedBottom => Some(Computed::EscapedThrough(Face::Bottom)),
            Quantity::EscapedTop => Some(Computed::EscapedThrough(Face::Top)),
            Quantity::CloudMeanResidenceTime => Some(Computed::CloudMeanResidenceTime),
            Quantity::CloudParcelSize
            | Quantity::CloudRadius
            | Quantity::CloudRadiusMedian
            | Quantity::CloudRadiusSpread
            | Quantity::CloudRadiusMin
            | Quantity::CloudRadiusMax
            | Quantity::CloudDensity
            | Quantity::CloudDensityMedian
            | Quantity::CloudDensitySpread
            | Quantity::CloudDensityMin
            | Quantity::CloudDensityMax
            | Quantity::CloudInitialPosition
            | Quantity::CloudInitialVelocity
            | Quantity::FluidVelocity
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
    pub const ALL: [Quantity; 56] = [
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
        Quantity::CloudParcelSize,
        Quantity::CloudRadius,
        Quantity::CloudRadiusMedian,
        Quantity::CloudRadiusSpread,
        Quantity::CloudRadiusMin,
        Quantity::CloudRadiusMax,
        Quantity::CloudDensity,
        Quantity::CloudDensityMedian,
        Quantity::CloudDensitySpread,
        Quantity::CloudDensityMin,
        Quantity::CloudDensityMax,
        Quantity::CloudInitialPosition,
        Quantity::CloudInitialVelocity,
        Quantity::ParcelRadius,
        Quantity::ParcelDensity,
        Quantity::ParcelPosition,
        Quantity::ParcelVelocity,
        Quantity::ParcelDragForce,
        Quantity::ParcelReynolds,
        Quantity::CloudCount,
        Quantity::CloudMass,
        Quantity::CloudMeanPosition,
        Quantity::CloudMeanVelocity,
        Quantity::CloudMaxReynolds,
        Quantity::CloudForceOnFluid,
        Quantity::CloudForceCoefficient,
        Quantity::CloudEscapedCount,
        Quantity::CloudEscapedMass,
        Quantity::EscapedWest,
        Quantity::EscapedEast,
        Quantity::EscapedSouth,
        Quantity::EscapedNorth,
        Quantity::EscapedBottom,
        Quantity::EscapedTop,
        Quantity::CloudMeanResidenceTime,
    ];

    /// The escaped-mass output of `face`.
    pub const fn escaped_through(face: Face) -> Quantity {
        match face {
            Face::West => Quantity::EscapedWest,
            Face::East => Quantity::EscapedEast,
            Face::South => Quantity::EscapedSouth,
            Face::North => Quantity::EscapedNorth,
            Face::Bottom => Quantity::EscapedBottom,
            Face::Top => Quantity::EscapedTop,
        }
    }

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
            | Quantity::DragForce
            | Quantity::CloudInitialPosition
            | Quantity::CloudInitialVelocity
            | Quantity::ParcelPosition
            | Quantity::ParcelVelocity
            | Quantity::ParcelDragForce
            | Quantity::CloudMeanPosition
            | Quantity::CloudMeanVelocity
            | Quantity::CloudForceOnFluid => 3,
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
            | Quantity::SolverSteps
            | Quantity::CloudParcelSize
            | Quantity::CloudRadius
            | Quantity::CloudRadiusMedian
            | Quantity::CloudRadiusSpread
            | Quantity::CloudRadiusMin
            | Quantity::CloudRadiusMax
            | Quantity::CloudDensity
            | Quantity::CloudDensityMedian
            | Quantity::CloudDensitySpread
            | Quantity::CloudDensityMin
            | Quantity::CloudDensityMax
            | Quantity::ParcelRadius
            | Quantity::ParcelDensity
            | Quantity::ParcelReynolds
            | Quantity::CloudCount
            | Quantity::CloudMass
            | Quantity::CloudMaxReynolds
            | Quantity::CloudForceCoefficient
            | Quantity::CloudEscapedCount
            | Quantity::CloudEscapedMass
            | Quantity::EscapedWest
            | Quantity::EscapedEast
            | Quantity::EscapedSouth
            | Quantity::EscapedNorth
            | Quantity::EscapedBottom
            | Quantity::EscapedTop
            | Quantity::CloudMeanResidenceTime => 1,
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
    /// The cloud, in a cloud scene: what its parcels are drawn from.
    pub cloud: Option<CloudScene>,
    /// Every variable but the per-parcel ones, indexed by value reference.
    pub variables: Vec<Variable>,
    /// The per-parcel variables, after all the others: value reference
    /// `first + parcel·components + component`.
    blocks: Vec<ParcelBlock>,
    /// The value reference of each quantity's first component, by [`Quantity`] position.
    offsets: [Option<u32>; Quantity::ALL.len()],
}

/// One per-parcel quantity of a cloud: `count` parcels × its components, from `first` on.
#[derive(Clone, Debug, PartialEq)]
struct ParcelBlock {
    first: u32,
    count: u32,
    /// One variable per component, its name with `#` where the parcel's number (from 1) goes.
    templates: Vec<Variable>,
}

/// One per-parcel variable of every parcel, for the docs.
#[derive(Clone, Copy, Debug)]
pub struct ParcelTemplate<'a> {
    /// The variable, its name with `#` for the parcel's number.
    pub variable: &'a Variable,
    /// Value reference of parcel 1's.
    pub first: u32,
    /// Parcels.
    pub count: usize,
    /// Value references from one parcel's to the next's.
    pub stride: usize,
}

impl ParcelTemplate<'_> {
    /// `particle[i].…` with the range of i.
    pub fn name(&self) -> String {
        self.variable.name.replacen('#', &format!("i = 1..{}", self.count), 1)
    }

    /// The value references, as a formula.
    pub fn references(&self) -> String {
        if self.stride == 1 {
            format!("{} + (i - 1)", self.first)
        } else {
            format!("{} + {}*(i - 1)", self.first, self.stride)
        }
    }
}

/// Where a value reference points: a variable, and the parcel (from 0) for a per-parcel one.
#[derive(Clone, Copy, Debug)]
pub struct Entry<'a> {
    /// The variable (for a per-parcel one, its template: the name holds `#`).
    pub variable: &'a Variable,
    /// The parcel, for a per-parcel variable.
    pub parcel: Option<usize>,
}

const AXES: [&str; 3] = ["x", "y", "z"];

/// Declares the variables of one quantity, checking each start value against its domain.
struct Builder<'a> {
    scene: &'a Scene,
    variables: Vec<Variable>,
    /// Per-parcel quantities and their templates, placed after `variables` at the end.
    parcels: Vec<(Quantity, Vec<Variable>)>,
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
    name: String,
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
    fn new(quantity: Quantity, name: impl Into<String>, causality: Causality, description: impl Into<String>) -> Self {
        Declaration {
            quantity,
            name: name.into(),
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
        self.offsets[d.quantity.index()] = Some(self.variables.len() as u32);
        let variables = self.variables_of(d)?;
        self.variables.extend(variables);
        Ok(())
    }

    /// Declares a per-parcel quantity; its value references are given at the end.
    fn declare_parcels(&mut self, d: Declaration) -> Result<(), SceneError> {
        let quantity = d.quantity;
        let templates = self.variables_of(d)?;
        self.parcels.push((quantity, templates));
        Ok(())
    }

    fn variables_of(&self, d: Declaration) -> Result<Vec<Variable>, SceneError> {
        let components = d.quantity.components();
        let mut variables = Vec::with_capacity(components);
        for c in 0..components {
            let (name, description) = if components == 1 {
                (d.name.clone(), d.description.clone())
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
                Causality::Parameter | Causality::CalculatedParameter => Variability::Fixed,
                _ if d.base == BaseType::Real => Variability::Continuous,
                _ => Variability::Discrete,
            };
            variables.push(Variable {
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
                    Causality::Output | Causality::CalculatedParameter => Some(Initial::Calculated),
                },
                start,
                unit: d.unit,
                domain: d.domain,
                depends_on: d.depends_on.get(c).cloned().unwrap_or_default(),
            });
        }
        Ok(variables)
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
        let mut b = Builder { scene, variables: Vec::new(), parcels: Vec::new(), offsets: [None; Quantity::ALL.len()] };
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
        match &scene.cloud {
            None => declare_particle(&mut b, scene)?,
            Some(cloud) => declare_cloud_parameters(&mut b, cloud)?,
        }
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
        for q in CLOUD_PARAMETERS {
            drag_depends.extend(b.vrs(q));
        }
        let outputs = scene.outputs;
        if let Some(cloud) = &scene.cloud {
            declare_cloud_outputs(&mut b, cloud, &drag_depends)?;
        }
        if scene.cloud.is_none() && outputs.position {
            let d =
                Declaration::new(Quantity::Position, "particle.position", Output, "Particle position, {c} component")
                    .unit(Unit::Metre);
            b.declare(Declaration { depends_on: per_component(b.vrs(Quantity::InitialPosition)), ..d })?;
        }
        if scene.cloud.is_none() && outputs.velocity {
            let d =
                Declaration::new(Quantity::Velocity, "particle.velocity", Output, "Particle velocity, {c} component")
                    .unit(Unit::MetrePerSecond);
            b.declare(Declaration { depends_on: per_component(b.vrs(Quantity::InitialVelocity)), ..d })?;
        }
        if scene.cloud.is_none() && outputs.drag_force {
            let d = Declaration::new(
                Quantity::DragForce,
                "particle.drag_force",
                Output,
                "Drag force of the fluid on the particle at the current time, {c} component",
            )
            .unit(Unit::Newton);
            b.declare(Declaration { depends_on: vec![drag_depends.clone(); 3], ..d })?;
        }
        if scene.cloud.is_none() && outputs.reynolds {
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
                    if scene.cloud.is_some() {
                        "Internal integrator steps accepted in the last fmi2DoStep, summed over the parcels"
                    } else {
                        "Internal integrator steps accepted in the last fmi2DoStep"
                    },
                )
                .base(BaseType::Integer)
                .domain(Domain::Count),
            )?;
        }

        if let Some(cloud) = &scene.cloud {
            declare_parcel_outputs(&mut b, scene, &drag_depends)?;
            let _ = cloud;
        }
        let mut blocks = Vec::new();
        let mut next = b.variables.len() as u32;
        let count = scene.cloud.as_ref().map_or(0, |c| c.count as u32);
        for (quantity, templates) in std::mem::take(&mut b.parcels) {
            b.offsets[quantity.index()] = Some(next);
            let size = count.checked_mul(templates.len() as u32).and_then(|s| next.checked_add(s));
            let Some(end) = size else {
                return Err(scene.error(None, "cloud.count", "the cloud has more variables than value references"));
            };
            blocks.push(ParcelBlock { first: next, count, templates });
            next = end;
        }

        Ok(Layout {
            name: scene.name.clone(),
            description: scene.description.clone().unwrap_or_else(|| describe(scene)),
            drag: effects.drag,
            gravity: effects.gravity.is_some(),
            buoyancy: effects.buoyancy.is_some(),
            pressure_gradient: effects.pressure_gradient,
            cloud: scene.cloud.clone(),
            variables: b.variables,
            blocks,
            offsets: b.offsets,
        })
    }

    /// The value reference of `quantity`'s first component, if the scene has it.
    pub fn vr(&self, quantity: Quantity) -> Option<u32> {
        self.offsets[quantity.index()]
    }

    /// Number of variables (value references 0..len).
    pub fn len(&self) -> usize {
        self.variables.len() + self.blocks.iter().map(|b| b.count as usize * b.templates.len()).sum::<usize>()
    }

    /// Whether the layout has no variable (never: every scene has the fluid inputs).
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Parcels in the cloud (0 in a one-particle scene).
    pub fn parcels(&self) -> usize {
        self.cloud.as_ref().map_or(0, |c| c.count)
    }

    /// Where `vr` points, without building a per-parcel variable's name: what the getters and
    /// setters need.
    pub fn entry(&self, vr: u32) -> Option<Entry<'_>> {
        if let Some(variable) = self.variables.get(vr as usize) {
            return Some(Entry { variable, parcel: None });
        }
        let block = self.blocks.iter().rev().find(|b| b.first <= vr)?;
        let offset = (vr - block.first) as usize;
        let components = block.templates.len();
        let parcel = offset / components;
        (parcel < block.count as usize)
            .then(|| Entry { variable: &block.templates[offset % components], parcel: Some(parcel) })
    }

    /// The variable with value reference `vr` (a per-parcel one named for its parcel).
    pub fn variable(&self, vr: u32) -> Option<Cow<'_, Variable>> {
        let entry = self.entry(vr)?;
        Some(match entry.parcel {
            None => Cow::Borrowed(entry.variable),
            Some(i) => Cow::Owned(named(entry.variable, i)),
        })
    }

    /// The name of `vr`'s variable.
    pub fn name_of(&self, vr: u32) -> Option<String> {
        let entry = self.entry(vr)?;
        Some(match entry.parcel {
            None => entry.variable.name.clone(),
            Some(i) => parcel_name(&entry.variable.name, i),
        })
    }

    /// Every variable in value-reference order.
    pub fn all(&self) -> impl Iterator<Item = Cow<'_, Variable>> {
        let parcels = self.blocks.iter().flat_map(|b| {
            (0..b.count as usize).flat_map(move |i| b.templates.iter().map(move |t| Cow::Owned(named(t, i))))
        });
        self.variables.iter().map(Cow::Borrowed).chain(parcels)
    }

    /// The per-parcel variables, one per quantity and component.
    pub fn parcel_templates(&self) -> impl Iterator<Item = ParcelTemplate<'_>> {
        self.blocks.iter().flat_map(|b| {
            b.templates.iter().enumerate().map(move |(c, variable)| ParcelTemplate {
                variable,
                first: b.first + c as u32,
                count: b.count as usize,
                stride: b.templates.len(),
            })
        })
    }

    /// The value reference of `quantity`, component `c`, of parcel `i` (from 0), if the scene has
    /// it.
    pub fn parcel_vr(&self, quantity: Quantity, i: usize, c: usize) -> Option<u32> {
        self.vr(quantity).map(|first| first + (i * quantity.components() + c) as u32)
    }

    /// The value reference of the variable named `name`.
    pub fn find(&self, name: &str) -> Option<u32> {
        if let Some(i) = self.variables.iter().position(|v| v.name == name) {
            return Some(i as u32);
        }
        // `particle[i].…`: look the template up, then the parcel.
        let rest = name.strip_prefix("particle[")?;
        let (number, tail) = rest.split_once(']')?;
        let i: usize = number.parse::<usize>().ok().filter(|i| *i >= 1 && number == i.to_string())?;
        let template = format!("particle[#]{tail}");
        self.blocks.iter().find_map(|b| {
            let c = b.templates.iter().position(|t| t.name == template)?;
            (i <= b.count as usize).then(|| b.first + ((i - 1) * b.templates.len() + c) as u32)
        })
    }

    /// The scene's fixed physics, as text: what the variables do not show (the drag law, and
    /// which effects act). Hashed into the GUID with the description.
    pub fn physics(&self) -> String {
        let mut text = format!(
            "drag={} gravity={} buoyancy={} pressure_gradient={}",
            self.drag.name(),
            self.gravity,
            self.buoyancy,
            self.pressure_gradient
        );
        // A cloud's seed, lists, boxes, truncation and domain are fixed by the scene.
        if let Some(cloud) = &self.cloud {
            text += &format!(" cloud={cloud:?}");
        }
        text
    }

    /// Every unit the variables use, in the order of `<UnitDefinitions>`.
    pub fn units(&self) -> Vec<Unit> {
        let templates = self.blocks.iter().flat_map(|b| b.templates.iter());
        let used: Vec<Option<Unit>> = self.variables.iter().chain(templates).map(|v| v.unit).collect();
        Unit::ALL.into_iter().filter(|u| used.contains(&Some(*u))).collect()
    }
}

/// The cloud's parameters, in layout order.
const CLOUD_PARAMETERS: [Quantity; 13] = [
    Quantity::CloudParcelSize,
    Quantity::CloudRadius,
    Quantity::CloudRadiusMedian,
    Quantity::CloudRadiusSpread,
    Quantity::CloudRadiusMin,
    Quantity::CloudRadiusMax,
    Quantity::CloudDensity,
    Quantity::CloudDensityMedian,
    Quantity::CloudDensitySpread,
    Quantity::CloudDensityMin,
    Quantity::CloudDensityMax,
    Quantity::CloudInitialPosition,
    Quantity::CloudInitialVelocity,
];

/// The one particle's parameters.
fn declare_particle(b: &mut Builder, scene: &Scene) -> Result<(), SceneError> {
    use Causality::Parameter;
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
    Ok(())
}

/// The quantities of one scalar parcel property: one value, median, spread, min, max.
struct ScalarQuantities {
    key: &'static str,
    what: &'static str,
    unit: Unit,
    quantities: [Quantity; 5],
}

/// The parameters of one scalar parcel property, as the scene gives it.
fn declare_scalar(b: &mut Builder, spec: &ScalarSpec, q: &ScalarQuantities) -> Result<(), SceneError> {
    use Causality::Parameter;
    let [value, median, spread, min, max] = q.quantities;
    let name = |suffix: &str| format!("{}{suffix}", q.key);
    match spec {
        ScalarSpec::Value(v) => b.declare(
            Declaration::new(value, name(""), Parameter, format!("{} of every parcel (> 0)", q.what))
                .unit(q.unit)
                .domain(Domain::Positive)
                .start(v, q.key),
        ),
        ScalarSpec::List(..) => Ok(()),
        ScalarSpec::Lognormal { median: m, geometric_std: g, .. } => {
            b.declare(
                Declaration::new(
                    median,
                    name(".median"),
                    Parameter,
                    format!("Median of the parcels' log-normal {} (> 0)", q.what.to_lowercase()),
                )
                .unit(q.unit)
                .domain(Domain::Positive)
                .start(m, q.key),
            )?;
            b.declare(
                Declaration::new(
                    spread,
                    name(".geometric_std"),
                    Parameter,
                    format!("Geometric standard deviation of the parcels' log-normal {} (>= 1)", q.what.to_lowercase()),
                )
                .unit(Unit::One)
                .domain(Domain::Range { min: 1.0, max: 1e3 })
                .start(g, q.key),
            )
        }
        ScalarSpec::Uniform { min: lo, max: hi } => {
            for (quantity, bound, suffix, text) in [(min, lo, ".min", "Lower"), (max, hi, ".max", "Upper")] {
                b.declare(
                    Declaration::new(
                        quantity,
                        name(suffix),
                        Parameter,
                        format!("{text} bound of the parcels' uniform {} (> 0)", q.what.to_lowercase()),
                    )
                    .unit(q.unit)
                    .domain(Domain::Positive)
                    .start(bound, q.key),
                )?;
            }
            Ok(())
        }
    }
}

/// The cloud's parameters: the parcel size, and those of the radius, density and start.
fn declare_cloud_parameters(b: &mut Builder, cloud: &CloudScene) -> Result<(), SceneError> {
    use Causality::Parameter;
    b.declare(
        Declaration::new(
            Quantity::CloudParcelSize,
            "cloud.parcel_size",
            Parameter,
            "Real particles per parcel (> 0): every parcel stands for this many identical particles",
        )
        .unit(Unit::One)
        .domain(Domain::Positive)
        .start(&cloud.parcel_size, "cloud.parcel_size"),
    )?;
    declare_scalar(
        b,
        &cloud.radius,
        &ScalarQuantities {
            key: "cloud.radius",
            what: "Radius",
            unit: Unit::Metre,
            quantities: [
                Quantity::CloudRadius,
                Quantity::CloudRadiusMedian,
                Quantity::CloudRadiusSpread,
                Quantity::CloudRadiusMin,
                Quantity::CloudRadiusMax,
            ],
        },
    )?;
    declare_scalar(
        b,
        &cloud.density,
        &ScalarQuantities {
            key: "cloud.density",
            what: "Material density",
            unit: Unit::KilogramPerCubicMetre,
            quantities: [
                Quantity::CloudDensity,
                Quantity::CloudDensityMedian,
                Quantity::CloudDensitySpread,
                Quantity::CloudDensityMin,
                Quantity::CloudDensityMax,
            ],
        },
    )?;
    for (quantity, spec, key, unit, text) in [
        (
            Quantity::CloudInitialPosition,
            &cloud.initial_position,
            "cloud.initial_position",
            Unit::Metre,
            "Position of every parcel at the start time, {c} component",
        ),
        (
            Quantity::CloudInitialVelocity,
            &cloud.initial_velocity,
            "cloud.initial_velocity",
            Unit::MetrePerSecond,
            "Velocity of every parcel at the start time, {c} component",
        ),
    ] {
        if let VectorSpec::Value(v) = spec {
            b.declare(Declaration::new(quantity, key, Parameter, text).unit(unit).start3(v, key))?;
        }
    }
    Ok(())
}

/// The cloud's aggregate outputs.
fn declare_cloud_outputs(b: &mut Builder, cloud: &CloudScene, drag_depends: &[u32]) -> Result<(), SceneError> {
    use Causality::Output;
    let outputs = b.scene.outputs.cloud;
    let mut motion: Vec<u32> = Vec::new();
    for q in CLOUD_PARAMETERS {
        motion.extend(b.vrs(q));
    }
    let with = |d: Declaration, deps: &[u32]| {
        let components = d.quantity.components();
        Declaration { depends_on: vec![deps.to_vec(); components], ..d }
    };
    let mut coupled = drag_depends.to_vec();
    coupled.extend(b.vrs(Quantity::FluidAcceleration));
    coupled.extend(b.vrs(Quantity::AddedMassCoefficient));
    let list: Vec<(bool, Declaration, &[u32])> = vec![
        (
            outputs.count,
            Declaration::new(Quantity::CloudCount, "cloud.count", Output, "Parcels in the cloud (those not escaped)")
                .base(BaseType::Integer)
                .domain(Domain::Count),
            &motion,
        ),
        (
            outputs.mass,
            Declaration::new(
                Quantity::CloudMass,
                "cloud.mass",
                Output,
                "Mass of the real particles in the cloud: parcel_size times the parcels' mass",
            )
            .unit(Unit::Kilogram)
            .domain(Domain::NonNegative),
            &motion,
        ),
        (
            outputs.mean_position,
            Declaration::new(
                Quantity::CloudMeanPosition,
                "cloud.mean_position",
                Output,
                "Mass-weighted mean position of the cloud, {c} component",
            )
            .unit(Unit::Metre),
            &motion,
        ),
        (
            outputs.mean_velocity,
            Declaration::new(
                Quantity::CloudMeanVelocity,
                "cloud.mean_velocity",
                Output,
                "Mass-weighted mean velocity of the cloud, {c} component",
            )
            .unit(Unit::MetrePerSecond),
            &motion,
        ),
        (
            outputs.max_reynolds,
            Declaration::new(
                Quantity::CloudMaxReynolds,
                "cloud.max_reynolds",
                Output,
                "Largest particle Reynolds number in the cloud",
            )
            .unit(Unit::One)
            .domain(Domain::NonNegative),
            drag_depends,
        ),
        (
            outputs.force_on_fluid,
            Declaration::new(
                Quantity::CloudForceOnFluid,
                "cloud.force_on_fluid",
                Output,
                "Force of the cloud on the fluid, {c} component: minus the sum over parcels of parcel_size times \
                 the drag, pressure-gradient and added-mass forces (not gravity or buoyancy)",
            )
            .unit(Unit::Newton),
            &coupled,
        ),
        (
            outputs.force_coefficient,
            Declaration::new(
                Quantity::CloudForceCoefficient,
                "cloud.force_coefficient",
                Output,
                "Sum over parcels of parcel_size*k*(1 + alpha): a change du of the fluid velocity along the slip \
                 changes cloud.force_on_fluid by -force_coefficient*du (for a semi-implicit coupling)",
            )
            .unit(Unit::KilogramPerSecond)
            .domain(Domain::NonNegative),
            drag_depends,
        ),
    ];
    for (on, d, deps) in list {
        if on {
            b.declare(with(d, deps))?;
        }
    }
    if outputs.escaped
        && let Some(domain) = &cloud.domain
    {
        b.declare(with(
            Declaration::new(
                Quantity::CloudEscapedCount,
                "cloud.escaped_count",
                Output,
                "Parcels that have left cloud.domain",
            )
            .base(BaseType::Integer)
            .domain(Domain::Count),
            &motion,
        ))?;
        b.declare(with(
            Declaration::new(
                Quantity::CloudEscapedMass,
                "cloud.escaped_mass",
                Output,
                "Mass of the real particles that have left cloud.domain",
            )
            .unit(Unit::Kilogram)
            .domain(Domain::NonNegative),
            &motion,
        ))?;
        for face in Face::ALL.into_iter().filter(|f| domain.faces.contains(f)) {
            let name = format!("cloud.escaped_mass.{}", face.name());
            b.declare(with(
                Declaration::new(
                    Quantity::escaped_through(face),
                    name,
                    Output,
                    format!("Mass of the real particles that have left cloud.domain through its {} face", face.name()),
                )
                .unit(Unit::Kilogram)
                .domain(Domain::NonNegative),
                &motion,
            ))?;
        }
        b.declare(with(
            Declaration::new(
                Quantity::CloudMeanResidenceTime,
                "cloud.mean_residence_time",
                Output,
                "Mass-weighted mean time the escaped mass spent in cloud.domain (0 before any escapes)",
            )
            .unit(Unit::Second)
            .domain(Domain::NonNegative),
            &motion,
        ))?;
    }
    Ok(())
}

/// The per-parcel variables: the drawn radius and density, and the per-parcel outputs.
fn declare_parcel_outputs(b: &mut Builder, scene: &Scene, drag_depends: &[u32]) -> Result<(), SceneError> {
    use Causality::{CalculatedParameter, Output};
    let mut radius_deps = b.vrs(Quantity::CloudRadius);
    for q in
        [Quantity::CloudRadiusMedian, Quantity::CloudRadiusSpread, Quantity::CloudRadiusMin, Quantity::CloudRadiusMax]
    {
        radius_deps.extend(b.vrs(q));
    }
    let mut density_deps = b.vrs(Quantity::CloudDensity);
    for q in [
        Quantity::CloudDensityMedian,
        Quantity::CloudDensitySpread,
        Quantity::CloudDensityMin,
        Quantity::CloudDensityMax,
    ] {
        density_deps.extend(b.vrs(q));
    }
    let d = Declaration::new(Quantity::ParcelRadius, "particle[#].radius", CalculatedParameter, "Radius of parcel #")
        .unit(Unit::Metre)
        .domain(Domain::Positive);
    b.declare_parcels(Declaration { depends_on: vec![radius_deps], ..d })?;
    let d = Declaration::new(
        Quantity::ParcelDensity,
        "particle[#].density",
        CalculatedParameter,
        "Material density of parcel #",
    )
    .unit(Unit::KilogramPerCubicMetre)
    .domain(Domain::Positive);
    b.declare_parcels(Declaration { depends_on: vec![density_deps], ..d })?;
    let mut motion: Vec<u32> = Vec::new();
    for q in CLOUD_PARAMETERS {
        motion.extend(b.vrs(q));
    }
    let outputs = scene.outputs;
    let per = |d: Declaration, deps: &[u32]| {
        let components = d.quantity.components();
        Declaration { depends_on: vec![deps.to_vec(); components], ..d }
    };
    if outputs.position {
        let d = Declaration::new(Quantity::ParcelPosition, "particle[#].position", Output, "Position of parcel #, {c}")
            .unit(Unit::Metre);
        b.declare_parcels(per(d, &motion))?;
    }
    if outputs.velocity {
        let d = Declaration::new(Quantity::ParcelVelocity, "particle[#].velocity", Output, "Velocity of parcel #, {c}")
            .unit(Unit::MetrePerSecond);
        b.declare_parcels(per(d, &motion))?;
    }
    if outputs.drag_force {
        let d = Declaration::new(
            Quantity::ParcelDragForce,
            "particle[#].drag_force",
            Output,
            "Drag force on one particle of parcel #, {c}",
        )
        .unit(Unit::Newton);
        b.declare_parcels(per(d, drag_depends))?;
    }
    if outputs.reynolds {
        let d =
            Declaration::new(Quantity::ParcelReynolds, "particle[#].reynolds", Output, "Reynolds number of parcel #")
                .unit(Unit::One)
                .domain(Domain::NonNegative);
        b.declare_parcels(per(d, drag_depends))?;
    }
    Ok(())
}

/// `template`'s name for parcel `i` (from 0): `particle[i+1].…`.
fn parcel_name(template: &str, i: usize) -> String {
    template.replacen('#', &(i + 1).to_string(), 1)
}

/// `template` as the variable of parcel `i`.
fn named(template: &Variable, i: usize) -> Variable {
    Variable {
        name: parcel_name(&template.name, i),
        description: parcel_name(&template.description, i),
        ..template.clone()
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
}

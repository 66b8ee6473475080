//! Building a [`Layout`] from a scene: which variables it declares, in which order, with which
//! start values, each checked against its domain.

use std::ops::Range;

use crate::decimal::Decimal;
use crate::physics::effects::Accepts;
use crate::scene::{DeclaredEffect, Domain, Located, Scene, SceneError};
use crate::solver::MethodKind;

mod cloud;
mod injection;

use super::super::variables::{BaseType, Causality, Initial, Unit, Variability};
use super::parcels::ParcelBlock;
use super::{EffectVariables, Layout, Quantity, Variable};
use cloud::{
    CLOUD_PARAMETERS, declare_cloud_controls, declare_cloud_outputs, declare_cloud_parameters, declare_parcel_outputs,
};
use injection::{declare_injection, declare_injection_outputs};

/// The most threads `cloud.threads` may ask for.
pub const MAX_THREADS: usize = 1024;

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
    key: String,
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
    /// Per cell of the scene's profile (`Some(K)`): `<name>[k]` or `<name>[k].x|y|z` for k = 1…K,
    /// component `k·components + c` (start values and dependencies in that order).
    cells: Option<usize>,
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
            cells: None,
        }
    }

    /// One variable per cell (or per component and cell) of a profile of `cells` cells.
    fn per_cell(mut self, cells: usize) -> Self {
        self.cells = Some(cells);
        self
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
    fn start(self, value: &Located<f64>, key: &str) -> Self {
        self.start_values(&Located { value: vec![value.value], span: value.span.clone() }, key)
    }

    /// A vector start value from the scene.
    fn start3(self, value: &Located<[f64; 3]>, key: &str) -> Self {
        self.start_values(&Located { value: value.value.to_vec(), span: value.span.clone() }, key)
    }

    /// Start values per component from the scene.
    fn start_values(self, value: &Located<Vec<f64>>, key: &str) -> Self {
        let start = Start { values: value.value.clone(), span: value.span.clone(), key: key.to_string() };
        Declaration { start: Some(start), ..self }
    }

    /// A start value the scene does not write (a default of the model).
    fn fixed_start(self, values: Vec<f64>) -> Self {
        Declaration { start: Some(Start { values, span: None, key: String::new() }), ..self }
    }
}

impl Builder<'_> {
    fn declare(&mut self, d: Declaration) -> Result<(), SceneError> {
        if !d.quantity.shared() {
            self.offsets[d.quantity.index()] = Some(self.variables.len() as u32);
        }
        let variables = self.variables_of(d)?;
        self.variables.extend(variables);
        Ok(())
    }

    /// Declares a scalar quantity with one variable per class, `<name>[k]` (k from 1), the
    /// class k − 1 in the component; `describe(k)` says what class k holds.
    fn declare_classes(
        &mut self,
        d: Declaration,
        classes: usize,
        describe: impl Fn(usize) -> String,
    ) -> Result<(), SceneError> {
        self.offsets[d.quantity.index()] = Some(self.variables.len() as u32);
        let template = self.variables_of(d)?.remove(0);
        for k in 0..classes {
            self.variables.push(Variable {
                name: format!("{}[{}]", template.name, k + 1),
                description: format!("{} {}", template.description, describe(k + 1)),
                component: k,
                ..template.clone()
            });
        }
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
        let cells = d.cells.unwrap_or(1);
        let mut variables = Vec::with_capacity(components * cells);
        for c in 0..components * cells {
            let (cell, axis) = (c / components, c % components);
            let stem = match d.cells {
                Some(_) => format!("{}[{}]", d.name, cell + 1),
                None => d.name.clone(),
            };
            let (name, description) = if components == 1 {
                (stem, d.description.replace("{k}", &(cell + 1).to_string()))
            } else {
                (
                    format!("{stem}.{}", AXES[axis]),
                    d.description.replace("{c}", AXES[axis]).replace("{k}", &(cell + 1).to_string()),
                )
            };
            let start = match &d.start {
                None => None,
                Some(Start { values, span, key }) => {
                    let value = values[c];
                    if let Some(reason) = d.domain.violation(value) {
                        let shown = match (components, d.cells) {
                            (1, None) => key.to_string(),
                            (_, None) => format!("{key}[{c}]"),
                            (1, Some(_)) => format!("{key}[{}]", cell + 1),
                            (_, Some(_)) => format!("{key}[{}][{axis}]", cell + 1),
                        };
                        // The range too, as the FMU says it when a master sets the value.
                        let range = match d.domain {
                            Domain::Range { min, max } => format!(" [{}, {}]", Decimal(min), Decimal(max)),
                            _ => String::new(),
                        };
                        return Err(self.scene.error(
                            span.clone(),
                            key,
                            format!("{shown} = {} {reason}{range}", Decimal(value)),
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

    /// The value references of every component of each of `quantities`, in order (those absent
    /// give none).
    fn vrs_of(&self, quantities: &[Quantity]) -> Vec<u32> {
        quantities.iter().flat_map(|&q| self.vrs(q)).collect()
    }

    /// The value references of every component (of every cell) of `quantity` (empty when absent).
    fn vrs(&self, quantity: Quantity) -> Vec<u32> {
        let Some(first) = self.vr(quantity) else { return Vec::new() };
        let holds = |vr: &u32| self.variables.get(*vr as usize).is_some_and(|v| v.quantity == quantity);
        (first..).take_while(holds).collect()
    }
}

impl Layout {
    /// The layout of `scene`, or the first start value outside its variable's domain.
    pub fn build(scene: &Scene) -> Result<Layout, SceneError> {
        use Causality::{Output, Parameter};
        let mut b = Builder { scene, variables: Vec::new(), parcels: Vec::new(), offsets: [None; Quantity::ALL.len()] };
        let effects = &scene.effects;

        declare_fluid(&mut b, scene)?;
        match &scene.cloud {
            None => declare_particle(&mut b, scene)?,
            Some(cloud) => {
                declare_cloud_parameters(&mut b, cloud)?;
                if let Some(injection) = &cloud.injection {
                    declare_injection(&mut b, injection)?;
                }
            }
        }
        let mut declared_effects = Vec::new();
        for effect in &effects.declared {
            declared_effects.push(declare_effect(&mut b, effect)?);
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
        if let Some(cloud) = &scene.cloud {
            declare_cloud_controls(&mut b, cloud)?;
        }

        // Outputs, with what each is computed from.
        let per_component = |vrs: Vec<u32>| vrs.into_iter().map(|vr| vec![vr]).collect::<Vec<_>>();
        let mut drag_depends: Vec<u32> = b.vrs(Quantity::FluidVelocity);
        drag_depends.extend(b.vrs(Quantity::FluidDensity));
        drag_depends.extend(b.vrs(Quantity::FluidViscosity));
        drag_depends.extend(b.vrs(Quantity::ParticleRadius));
        for e in declared_effects.iter().filter(|e| e.kind.spec().changes_drag) {
            drag_depends.extend(e.parameters.clone());
        }
        drag_depends.extend(b.vrs(Quantity::InitialVelocity));
        drag_depends.extend(b.vrs_of(&CLOUD_PARAMETERS));
        let outputs = scene.outputs;
        if let Some(cloud) = &scene.cloud {
            declare_cloud_outputs(&mut b, cloud, &declared_effects, &drag_depends)?;
            if cloud.injection.is_some() {
                let motion = b.vrs_of(&CLOUD_PARAMETERS);
                declare_injection_outputs(&mut b, &motion)?;
            }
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
            effects: declared_effects,
            cloud: scene.cloud.clone(),
            profile: scene.fluid.profile.clone(),
            inputs: (0..b.variables.len() as u32)
                .filter(|&vr| b.variables[vr as usize].causality == Causality::Input)
                .collect(),
            variables: b.variables,
            blocks,
            offsets: b.offsets,
        })
    }
}

/// The fluid inputs: of a uniform fluid (`fluid.velocity.x`, …), or of each cell of the scene's
/// profile (`fluid.velocity[k].x`, … for k = 1…K), their start values the profile's.
fn declare_fluid(b: &mut Builder, scene: &Scene) -> Result<(), SceneError> {
    use Causality::Input;
    let fluid = &scene.fluid;
    // Where each variable is, in its description; how many there are; and each start value
    // with the key it is written under.
    let (place, cells) = match &fluid.profile {
        None => (String::new(), None),
        Some(p) => (format!(" in cell {{k}} of {} along {}", p.cells, ["x", "y", "z"][p.axis]), Some(p)),
    };
    let start = |uniform: &Located<Vec<f64>>, listed: Option<&Located<Vec<f64>>>, name: &str| match listed {
        // A list in [fluid.profile] (its span differs from the [fluid] value's), or the one value
        // [fluid] gives every cell.
        Some(list) if list.span.is_some() && list.span != uniform.span => {
            (list.clone(), format!("fluid.profile.{name}"))
        }
        Some(list) => (Located { value: list.value.clone(), span: uniform.span.clone() }, format!("fluid.{name}")),
        None => (uniform.clone(), format!("fluid.{name}")),
    };
    let scalar = |v: &Located<f64>| Located { value: vec![v.value], span: v.span.clone() };
    let velocity = cells.map(|p| Located {
        value: p.velocity.value.iter().flatten().copied().collect(),
        span: p.velocity.span.clone(),
    });
    let uniform_velocity = Located { value: fluid.velocity.value.to_vec(), span: fluid.velocity.span.clone() };
    let (velocity, velocity_key) = start(&uniform_velocity, velocity.as_ref(), "velocity");
    let (density, density_key) = start(&scalar(&fluid.density), cells.map(|p| &p.density), "density");
    let (viscosity, viscosity_key) = start(&scalar(&fluid.viscosity), cells.map(|p| &p.viscosity), "viscosity");
    let per_cell = |d: Declaration| match cells {
        Some(p) => d.per_cell(p.cells),
        None => d,
    };
    let around = match (cells, fluid.velocity.value == [0.0; 3]) {
        (Some(_), _) => "",
        (None, true) => " (uniform around the particle; at rest by default)",
        (None, false) => " (uniform around the particle)",
    };
    b.declare(per_cell(
        Declaration::new(
            Quantity::FluidVelocity,
            "fluid.velocity",
            Input,
            format!("Fluid velocity{place}, {{c}} component{around}"),
        )
        .unit(Unit::MetrePerSecond)
        .start_values(&velocity, &velocity_key),
    ))?;
    b.declare(per_cell(
        Declaration::new(Quantity::FluidDensity, "fluid.density", Input, format!("Fluid density rho_f{place} (> 0)"))
            .unit(Unit::KilogramPerCubicMetre)
            .domain(Domain::Positive)
            .start_values(&density, &density_key),
    ))?;
    b.declare(per_cell(
        Declaration::new(
            Quantity::FluidViscosity,
            "fluid.viscosity",
            Input,
            format!("Fluid dynamic viscosity mu_f{place} (> 0)"),
        )
        .unit(Unit::PascalSecond)
        .domain(Domain::Positive)
        .start_values(&viscosity, &viscosity_key),
    ))?;
    if scene.effects.needs_fluid_acceleration() {
        b.declare(per_cell(
            Declaration::new(
                Quantity::FluidAcceleration,
                "fluid.acceleration",
                Input,
                format!(
                    "Fluid acceleration Du_f/Dt{place}, {{c}} component, for the pressure-gradient and added-mass \
                     forces (the fluid velocity's input derivative wins where a master gives one)"
                ),
            )
            .unit(Unit::MetrePerSecondSquared)
            .fixed_start(vec![0.0; 3 * cells.map_or(1, |p| p.cells)]),
        ))?;
    }
    Ok(())
}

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

/// The variables of one effect the scene declares, from what the effect declares of itself:
/// its switch first, then its parameters.
fn declare_effect(b: &mut Builder, effect: &DeclaredEffect) -> Result<EffectVariables, SceneError> {
    use Causality::Parameter;
    let spec = effect.kind.spec();
    let switch = match (effect.switch, spec.switch) {
        (Some(on), Some(texts)) => {
            let vr = b.variables.len() as u32;
            b.declare(
                Declaration::new(
                    Quantity::EffectSwitch,
                    format!("{}.enabled", spec.key),
                    Parameter,
                    if on { texts.on } else { texts.off },
                )
                .base(BaseType::Boolean)
                .domain(Domain::Flag)
                .fixed_start(vec![f64::from(u8::from(on))]),
            )?;
            Some(vr)
        }
        _ => None,
    };
    let first = b.variables.len() as u32;
    for (p, start) in spec.parameters.iter().zip(&effect.parameters) {
        let quantity = if p.components == 3 { Quantity::EffectVector } else { Quantity::EffectScalar };
        let description = match switch {
            Some(_) => format!("{} (used when {}.enabled)", p.description, spec.key),
            None => p.description.to_string(),
        };
        let unit =
            Unit::from_symbol(p.unit).expect("every effect parameter's unit is one of Unit::ALL (a test checks)");
        let domain = match p.accepts {
            Accepts::Finite => Domain::Finite,
            Accepts::NonNegative => Domain::NonNegative,
        };
        b.declare(
            Declaration::new(quantity, p.variable, Parameter, description)
                .unit(unit)
                .domain(domain)
                .start_values(start, &format!("effects.{}.{}", spec.key, p.key)),
        )?;
    }
    Ok(EffectVariables { kind: effect.kind, switch, parameters: first..b.variables.len() as u32 })
}

/// A one-line description of a scene that does not give its own: what moves (a sphere, a cloud
/// of parcels, a fed cloud), the drag law and the effects, in their list's order.
fn describe(scene: &Scene) -> String {
    let e = &scene.effects;
    let mut acting = vec![format!("{} drag", e.drag.name().replace('_', " "))];
    acting.extend(e.declared.iter().map(|d| d.kind.spec().title.to_string()));
    let body = match &scene.cloud {
        None => "A solid sphere".to_string(),
        Some(cloud) if cloud.injection.is_some() => {
            format!("A fed cloud of up to {} solid-sphere parcels", cloud.count)
        }
        Some(cloud) => format!("A cloud of {} solid-sphere parcels", cloud.count),
    };
    let fluid = match &scene.fluid.profile {
        None => "a uniform fluid".to_string(),
        Some(p) => format!("a fluid of {} cells along {}", p.cells, ["x", "y", "z"][p.axis]),
    };
    format!("{body} in {fluid} ({}); scene {}", acting.join(", "), scene.name)
}

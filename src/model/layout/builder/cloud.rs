//! A cloud scene's variables: its parameters (one value, or a distribution's), its aggregate
//! outputs, and the per-parcel variables that come after all others.

use crate::decimal::Decimal;
use crate::scene::{CloudScene, Domain, Face, ScalarSpec, Scene, SceneError, VectorSpec};

use super::super::super::cloud::PARALLEL_FROM;
use super::super::super::variables::{BaseType, Causality, Unit};
use super::super::{EffectVariables, Quantity};
use super::{Builder, Declaration, MAX_THREADS};

/// The cloud's parameters, in layout order.
pub(super) const CLOUD_PARAMETERS: [Quantity; 13] = [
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

/// The quantities of one scalar parcel property: one value, median, spread, min, max.
pub(super) struct ScalarQuantities {
    /// The variables' name stem (`cloud.radius`), which is also the scene's key.
    pub key: &'static str,
    /// What the property is, capitalised (`Radius`).
    pub what: &'static str,
    /// Whose property it is, singular (`parcel`).
    pub whose: &'static str,
    /// Its unit.
    pub unit: Unit,
    /// One value, median, spread, min, max.
    pub quantities: [Quantity; 5],
}

/// The parameters of one scalar parcel property, as the scene gives it.
pub(super) fn declare_scalar(b: &mut Builder, spec: &ScalarSpec, q: &ScalarQuantities) -> Result<(), SceneError> {
    use Causality::Parameter;
    let [value, median, spread, min, max] = q.quantities;
    let name = |suffix: &str| format!("{}{suffix}", q.key);
    let whose = q.whose;
    match spec {
        ScalarSpec::Value(v) => b.declare(
            Declaration::new(value, name(""), Parameter, format!("{} of every {whose} (> 0)", q.what))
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
                    format!("Median of the {whose}s' log-normal {} (> 0)", q.what.to_lowercase()),
                )
                .unit(q.unit)
                .domain(Domain::Positive)
                .start(m, &format!("{}.lognormal.median", q.key)),
            )?;
            b.declare(
                Declaration::new(
                    spread,
                    name(".geometric_std"),
                    Parameter,
                    format!(
                        "Geometric standard deviation of the {whose}s' log-normal {} (>= 1)",
                        q.what.to_lowercase()
                    ),
                )
                .unit(Unit::One)
                .domain(Domain::Range { min: 1.0, max: 1e3 })
                .start(g, &format!("{}.lognormal.geometric_std", q.key)),
            )
        }
        ScalarSpec::Uniform { min: lo, max: hi } => {
            for (quantity, bound, suffix, text) in [(min, lo, "min", "Lower"), (max, hi, "max", "Upper")] {
                b.declare(
                    Declaration::new(
                        quantity,
                        name(&format!(".{suffix}")),
                        Parameter,
                        format!("{text} bound of the {whose}s' uniform {} (> 0)", q.what.to_lowercase()),
                    )
                    .unit(q.unit)
                    .domain(Domain::Positive)
                    .start(bound, &format!("{}.uniform.{suffix}", q.key)),
                )?;
            }
            Ok(())
        }
    }
}

/// The cloud's parameters: the parcel size, and those of the radius, density and start.
pub(super) fn declare_cloud_parameters(b: &mut Builder, cloud: &CloudScene) -> Result<(), SceneError> {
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
            whose: "parcel",
            unit: Unit::Metre,
            quantities: Quantity::CLOUD_RADIUS,
        },
    )?;
    declare_scalar(
        b,
        &cloud.density,
        &ScalarQuantities {
            key: "cloud.density",
            what: "Material density",
            whose: "parcel",
            unit: Unit::KilogramPerCubicMetre,
            quantities: Quantity::CLOUD_DENSITY,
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
pub(super) fn declare_cloud_outputs(
    b: &mut Builder,
    cloud: &CloudScene,
    effects: &[EffectVariables],
    drag_depends: &[u32],
) -> Result<(), SceneError> {
    use Causality::Output;
    let outputs = b.scene.outputs.cloud;
    let motion = b.vrs_of(&CLOUD_PARAMETERS);
    let with = |d: Declaration, deps: &[u32]| {
        let components = d.quantity.components();
        Declaration { depends_on: vec![deps.to_vec(); components], ..d }
    };
    let mut coupled = drag_depends.to_vec();
    coupled.extend(b.vrs(Quantity::FluidAcceleration));
    for e in effects.iter().filter(|e| e.kind.spec().changes_fluid_force) {
        coupled.extend(e.parameters.clone());
    }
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
    if let Some(profile) = &b.scene.fluid.profile {
        declare_cell_outputs(b, profile.cells, &motion, &coupled, drag_depends)?;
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
    if outputs.outlets
        && let Some(domain) = &cloud.domain
    {
        for face in Face::ALL.into_iter().filter(|f| domain.faces.contains(f)) {
            b.declare(with(
                Declaration::new(
                    Quantity::outlet_mass_flow(face),
                    format!("outlet.{}.mass_flow", face.name()),
                    Output,
                    format!(
                        "Mass flow of real particles out through cloud.domain's {} face: the mass that left through it \
                         during the last fmi2DoStep, divided by that step (0 before the first)",
                        face.name()
                    ),
                )
                .unit(Unit::KilogramPerSecond)
                .domain(Domain::NonNegative),
                &motion,
            ))?;
            b.declare(with(
                Declaration::new(
                    Quantity::outlet_residence(face),
                    format!("outlet.{}.mean_residence_time", face.name()),
                    Output,
                    format!(
                        "Mass-weighted mean time the mass that left through cloud.domain's {} face spent in the \
                         domain, from its start or its injection (0 before any left)",
                        face.name()
                    ),
                )
                .unit(Unit::Second)
                .domain(Domain::NonNegative),
                &motion,
            ))?;
            if domain.class_count() > 0 {
                let d = Declaration::new(
                    Quantity::outlet_class_flow(face),
                    format!("outlet.{}.mass_flow", face.name()),
                    Output,
                    format!(
                        "Mass flow of real particles out through cloud.domain's {} face over the last step",
                        face.name()
                    ),
                )
                .unit(Unit::KilogramPerSecond)
                .domain(Domain::NonNegative);
                let edges = &domain.size_classes;
                b.declare_classes(with(d, &motion), domain.class_count(), |k| {
                    format!("in size class {k}: diameters {}", class_range(edges, k, "m"))
                })?;
            }
            if domain.residence_class_count() > 0 {
                let d = Declaration::new(
                    Quantity::outlet_residence_mass(face),
                    format!("outlet.{}.residence_mass", face.name()),
                    Output,
                    format!("Mass of real particles that have left through cloud.domain's {} face", face.name()),
                )
                .unit(Unit::Kilogram)
                .domain(Domain::NonNegative);
                let edges = &domain.residence_classes;
                b.declare_classes(with(d, &motion), domain.residence_class_count(), |k| {
                    format!("in residence-time class {k}: after {} in the domain", class_range(edges, k, "s"))
                })?;
            }
        }
    }
    if outputs.walls
        && let Some(domain) = &cloud.domain
    {
        for face in domain.deposit_walls() {
            b.declare(with(
                Declaration::new(
                    Quantity::deposited_on(face),
                    format!("wall.{}.deposited_mass", face.name()),
                    Output,
                    format!(
                        "Mass of the real particles deposited on cloud.domain's {} wall (they stop where they \
                         reach it)",
                        face.name()
                    ),
                )
                .unit(Unit::Kilogram)
                .domain(Domain::NonNegative),
                &motion,
            ))?;
        }
    }
    Ok(())
}

/// The per-parcel variables: the drawn radius and density, and the per-parcel outputs.
pub(super) fn declare_parcel_outputs(b: &mut Builder, scene: &Scene, drag_depends: &[u32]) -> Result<(), SceneError> {
    use Causality::{CalculatedParameter, Output};
    let radius_deps = b.vrs_of(&Quantity::CLOUD_RADIUS);
    let density_deps = b.vrs_of(&Quantity::CLOUD_DENSITY);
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
    let motion = b.vrs_of(&CLOUD_PARAMETERS);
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

/// The cloud's controls: its threads and, with a reflecting wall, the walls' restitution and
/// friction.
pub(super) fn declare_cloud_controls(b: &mut Builder, cloud: &CloudScene) -> Result<(), SceneError> {
    use Causality::Parameter;
    b.declare(
        Declaration::new(
            Quantity::CloudThreads,
            "cloud.threads",
            Parameter,
            format!(
                "Threads of this instance for the cloud's step and sums, from {PARALLEL_FROM} parcels on \
                 (0 = RAYON_NUM_THREADS if set, else one per core; 1 = the calling thread only); \
                 no output depends on it"
            ),
        )
        .base(BaseType::Integer)
        .domain(Domain::Range { min: 0.0, max: MAX_THREADS as f64 })
        .start(&cloud.threads, "cloud.threads"),
    )?;
    if let Some((restitution, friction)) = cloud.domain.as_ref().and_then(|d| d.reflection.as_ref()) {
        b.declare(
            Declaration::new(
                Quantity::WallRestitution,
                "wall.restitution",
                Parameter,
                "Normal restitution of the reflecting walls (0...1): a parcel leaves a wall with -restitution \
                 times the normal velocity it reached it with",
            )
            .unit(Unit::One)
            .domain(Domain::Range { min: 0.0, max: 1.0 })
            .start(restitution, "cloud.domain.restitution"),
        )?;
        b.declare(
            Declaration::new(
                Quantity::WallFriction,
                "wall.friction",
                Parameter,
                "Tangential friction of the reflecting walls (0...1): a parcel leaves a wall with 1 - friction \
                 times the tangential velocity it reached it with",
            )
            .unit(Unit::One)
            .domain(Domain::Range { min: 0.0, max: 1.0 })
            .start(friction, "cloud.domain.friction"),
        )?;
    }
    Ok(())
}

/// Class `k`'s (from 1) range of the classes `edges` make, in `unit`: below the first edge, from
/// one edge to below the next, or from the last up.
fn class_range(edges: &[f64], k: usize, unit: &str) -> String {
    let value = |x: f64| format!("{} {unit}", Decimal(x));
    match (k.checked_sub(2).map(|i| edges[i]), edges.get(k - 1)) {
        (None, Some(&hi)) => format!("below {}", value(hi)),
        (Some(lo), Some(&hi)) => format!("from {} to below {}", value(lo), value(hi)),
        (Some(lo), None) => format!("from {} up", value(lo)),
        (None, None) => unreachable!("a class has an edge"),
    }
}

/// The cloud outputs per cell of a fluid profile of `cells` cells (where the scene has their
/// totals): `cloud.count[k]`, `cloud.holdup[k]`, `cloud.force_on_fluid[k].x|y|z`,
/// `cloud.force_coefficient[k]`, each summing the parcels in its cell (so that Σ_k is the
/// total), and with the force `cloud.momentum_source[k].x|y|z`, the last step's exchange.
fn declare_cell_outputs(
    b: &mut Builder,
    cells: usize,
    motion: &[u32],
    coupled: &[u32],
    drag_depends: &[u32],
) -> Result<(), SceneError> {
    use Causality::Output;
    let outputs = b.scene.outputs.cloud;
    let list: Vec<(bool, Declaration, &[u32])> = vec![
        (
            outputs.count,
            Declaration::new(Quantity::CellCount, "cloud.count", Output, "Parcels in cell {k} of the fluid profile")
                .base(BaseType::Integer)
                .domain(Domain::Count),
            motion,
        ),
        (
            outputs.mass,
            Declaration::new(
                Quantity::CellHoldup,
                "cloud.holdup",
                Output,
                "Mass of the real particles in cell {k} of the fluid profile",
            )
            .unit(Unit::Kilogram)
            .domain(Domain::NonNegative),
            motion,
        ),
        (
            outputs.force_on_fluid,
            Declaration::new(
                Quantity::CellForceOnFluid,
                "cloud.force_on_fluid",
                Output,
                "Force of the parcels in cell {k} on the fluid of that cell, {c} component (as cloud.force_on_fluid)",
            )
            .unit(Unit::Newton),
            coupled,
        ),
        (
            outputs.force_coefficient,
            Declaration::new(
                Quantity::CellForceCoefficient,
                "cloud.force_coefficient",
                Output,
                "cloud.force_coefficient of the parcels in cell {k}: the linearisation of that cell's force",
            )
            .unit(Unit::KilogramPerSecond)
            .domain(Domain::NonNegative),
            drag_depends,
        ),
        (
            outputs.force_on_fluid,
            Declaration::new(
                Quantity::CellMomentumSource,
                "cloud.momentum_source",
                Output,
                "Momentum the gas of cell {k} received from the parcels over the last step, divided by the step, {c} \
                 component: the impulse average of the force on the fluid (minus the parcels' change of momentum \
                 less the impulse of gravity and buoyancy)",
            )
            .unit(Unit::Newton),
            coupled,
        ),
    ];
    for (on, d, deps) in list {
        if on {
            let variables = d.quantity.components() * cells;
            b.declare(Declaration { depends_on: vec![deps.to_vec(); variables], ..d.per_cell(cells) })?;
        }
    }
    Ok(())
}

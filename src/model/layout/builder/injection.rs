//! A fed cloud's variables: the feed's mass-flow input, the injected parcels' parameters, and
//! the outputs a plant closes its mass balance on.

use crate::scene::{Domain, InjectionPlace, InjectionScene, InjectionVelocity, ParcelRate, SceneError, VectorSpec};

use super::super::super::variables::{Causality, Unit};
use super::super::Quantity;
use super::cloud::{ScalarQuantities, declare_scalar};
use super::{Builder, Declaration};

/// The injection's input and parameters.
pub(super) fn declare_injection(b: &mut Builder, injection: &InjectionScene) -> Result<(), SceneError> {
    use Causality::{Input, Parameter};
    b.declare(
        Declaration::new(
            Quantity::InletMassFlow,
            "inlet.mass_flow",
            Input,
            "Mass flow of real particles fed into the cloud (>= 0; 0 stops the feed), held over each fmi2DoStep",
        )
        .unit(Unit::KilogramPerSecond)
        .domain(Domain::NonNegative)
        .start(&injection.mass_flow, "cloud.injection.mass_flow"),
    )?;
    match &injection.rate {
        ParcelRate::Mass(m) => b.declare(
            Declaration::new(
                Quantity::InletParcelMass,
                "inlet.parcel_mass",
                Parameter,
                "Mass of the real particles one injected parcel stands for (> 0)",
            )
            .unit(Unit::Kilogram)
            .domain(Domain::Positive)
            .start(m, "cloud.injection.parcel_mass"),
        )?,
        ParcelRate::PerSecond(n) => b.declare(
            Declaration::new(
                Quantity::InletParcelRate,
                "inlet.parcels_per_second",
                Parameter,
                "Parcels injected per second (> 0): each stands for inlet.mass_flow divided by this",
            )
            .unit(Unit::PerSecond)
            .domain(Domain::Positive)
            .start(n, "cloud.injection.parcels_per_second"),
        )?,
    }
    declare_scalar(
        b,
        &injection.radius,
        &ScalarQuantities {
            key: "inlet.radius",
            what: "Radius",
            whose: "injected parcel",
            unit: Unit::Metre,
            quantities: Quantity::INLET_RADIUS,
        },
    )?;
    declare_scalar(
        b,
        &injection.density,
        &ScalarQuantities {
            key: "inlet.density",
            what: "Material density",
            whose: "injected parcel",
            unit: Unit::KilogramPerCubicMetre,
            quantities: Quantity::INLET_DENSITY,
        },
    )?;
    if let InjectionPlace::Vector(VectorSpec::Value(p)) = &injection.place {
        b.declare(
            Declaration::new(
                Quantity::InletPosition,
                "inlet.position",
                Parameter,
                "Where parcels are injected, {c} component (inside cloud.domain)",
            )
            .unit(Unit::Metre)
            .start3(p, "cloud.injection.position"),
        )?;
    }
    match &injection.velocity {
        InjectionVelocity::Vector(VectorSpec::Value(v)) => b.declare(
            Declaration::new(
                Quantity::InletVelocity,
                "inlet.velocity",
                Parameter,
                "Velocity of an injected parcel when it appears, {c} component",
            )
            .unit(Unit::MetrePerSecond)
            .start3(v, "cloud.injection.velocity"),
        )?,
        InjectionVelocity::FluidRelative(slip) => b.declare(
            Declaration::new(
                Quantity::InletSlip,
                "inlet.slip",
                Parameter,
                "Velocity of an injected parcel over the fluid's when it appears, {c} component",
            )
            .unit(Unit::MetrePerSecond)
            .start3(slip, "cloud.injection.fluid_relative"),
        )?,
        InjectionVelocity::Vector(_) => {}
    }
    Ok(())
}

/// The injection's outputs, computed from the motion (which `depends` lists).
pub(super) fn declare_injection_outputs(b: &mut Builder, depends: &[u32]) -> Result<(), SceneError> {
    use Causality::Output;
    for (quantity, name, description) in [
        (
            Quantity::CloudHoldup,
            "cloud.holdup",
            "Mass of the real particles in cloud.domain (as cloud.mass): injected - escaped - deposited mass, \
             plus what was there at the start",
        ),
        (Quantity::InletInjectedMass, "inlet.injected_mass", "Mass of the real particles injected so far"),
        (
            Quantity::InletRefusedMass,
            "inlet.mass_refused",
            "Mass the feed brought while every slot of the cloud (cloud.count of the scene) was taken: not injected",
        ),
        (
            Quantity::InletPendingMass,
            "inlet.pending_mass",
            "Mass fed but not yet injected (less than one parcel's): the integral of inlet.mass_flow equals \
             injected + pending + refused mass",
        ),
    ] {
        b.declare(Declaration {
            depends_on: vec![depends.to_vec()],
            ..Declaration::new(quantity, name, Output, description).unit(Unit::Kilogram).domain(Domain::NonNegative)
        })?;
    }
    Ok(())
}

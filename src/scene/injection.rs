//! `[cloud.injection]`: parcels fed into the cloud while it runs, at a mass flow a master sets.
//!
//! The feed's mass flow becomes the input `inlet.mass_flow`; how much real mass one injected
//! parcel stands for is fixed (`parcel_mass`) or follows the feed (`parcels_per_second`). Where
//! parcels appear, how fast they move and what they are made of use the cloud's forms (one
//! value, a box, a distribution), drawn from the injection's own `seed` on streams of their own:
//! the injected parcels never repeat the cloud's draws.

use std::ops::Range;

use toml::Spanned;

use super::boundary::{CloudDomain, Face};
use super::forms::{Reader, ScalarSpec, VectorSpec};
use super::{Located, SceneError};

/// How much real mass one injected parcel stands for.
#[derive(Clone, Debug, PartialEq)]
pub enum ParcelRate {
    /// A fixed mass per parcel \[kg\]: the start value of `inlet.parcel_mass`.
    Mass(Located<f64>),
    /// A fixed number of parcels per second \[1/s\] (each then carries `inlet.mass_flow` divided
    /// by it): the start value of `inlet.parcels_per_second`.
    PerSecond(Located<f64>),
}

/// Where injected parcels appear.
#[derive(Clone, Debug, PartialEq)]
pub enum InjectionPlace {
    /// One point (the parameter `inlet.position.*`) or a box, drawn uniformly.
    Vector(VectorSpec),
    /// Uniformly over a face of the cloud's domain, on its plane.
    Face(Face),
}

/// How fast injected parcels move when they appear.
#[derive(Clone, Debug, PartialEq)]
pub enum InjectionVelocity {
    /// One velocity (the parameter `inlet.velocity.*`) or a box, drawn uniformly.
    Vector(VectorSpec),
    /// The fluid's velocity at the injection time plus this slip (the parameter `inlet.slip.*`).
    FluidRelative(Located<[f64; 3]>),
}

/// A checked `[cloud.injection]` table.
#[derive(Clone, Debug, PartialEq)]
pub struct InjectionScene {
    /// The start value of the input `inlet.mass_flow` \[kg/s\].
    pub mass_flow: Located<f64>,
    /// The real mass per injected parcel.
    pub rate: ParcelRate,
    /// Where parcels appear.
    pub place: InjectionPlace,
    /// How fast they move when they appear.
    pub velocity: InjectionVelocity,
    /// Radius of the injected particles \[m\] (one value or a distribution).
    pub radius: ScalarSpec,
    /// Their material density \[kg/m³\] (one value or a distribution).
    pub density: ScalarSpec,
    /// The seed of the injection's draws.
    pub seed: u64,
}

/// `[cloud.injection]` as written.
#[derive(Clone, Debug, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct InjectionSection {
    /// Feed mass flow at the start \[kg/s\] (default 0).
    pub mass_flow: Option<Spanned<f64>>,
    /// Real mass per injected parcel \[kg\].
    pub parcel_mass: Option<Spanned<f64>>,
    /// Injected parcels per second \[1/s\].
    pub parcels_per_second: Option<Spanned<f64>>,
    /// A vector or `{ box = { min = […], max = […] } }`.
    pub position: Option<Spanned<toml::Value>>,
    /// A face of `[cloud.domain]`.
    pub face: Option<Spanned<String>>,
    /// A vector or a box.
    pub velocity: Option<Spanned<toml::Value>>,
    /// The slip `[x, y, z]` over the fluid velocity.
    pub fluid_relative: Option<Spanned<[f64; 3]>>,
    /// As `cloud.radius`, without the list form.
    pub radius: Option<Spanned<toml::Value>>,
    /// As `cloud.density`, without the list form.
    pub density: Option<Spanned<toml::Value>>,
    /// Seed of the injection's draws (default 0).
    pub seed: Option<Spanned<i64>>,
}

/// Reads `[cloud.injection]` of a cloud in `domain` (if it has one).
pub(super) fn parse(
    reader: &Reader,
    raw: Spanned<InjectionSection>,
    domain: Option<&CloudDomain>,
) -> Result<InjectionScene, SceneError> {
    let table_span = raw.span();
    let raw = raw.into_inner();
    let error = |span: &Range<usize>, key: &str, message: String| reader.error(span, key, message);
    let number = |value: &Spanned<f64>, key: &str, positive: bool| {
        let x = *value.get_ref();
        let ok = x.is_finite() && if positive { x > 0.0 } else { x >= 0.0 };
        if ok {
            Ok(Located { value: x, span: Some(value.span()) })
        } else {
            let bound = if positive { "> 0" } else { ">= 0" };
            Err(error(&value.span(), key, format!("{key} = {x} must be a finite number {bound}")))
        }
    };
    let mass_flow = match &raw.mass_flow {
        Some(m) => number(m, "cloud.injection.mass_flow", false)?,
        None => Located { value: 0.0, span: None },
    };
    let rate = match (&raw.parcel_mass, &raw.parcels_per_second) {
        (Some(m), None) => ParcelRate::Mass(number(m, "cloud.injection.parcel_mass", true)?),
        (None, Some(n)) => ParcelRate::PerSecond(number(n, "cloud.injection.parcels_per_second", true)?),
        (Some(_), Some(n)) => {
            return Err(error(
                &n.span(),
                "cloud.injection.parcels_per_second",
                "give parcel_mass or parcels_per_second, not both".into(),
            ));
        }
        (None, None) => {
            return Err(error(
                &table_span,
                "cloud.injection",
                "cloud.injection needs parcel_mass [kg] or parcels_per_second [1/s]".into(),
            ));
        }
    };
    let place = match (raw.position, &raw.face) {
        (Some(position), None) => {
            let span = position.span();
            let spec = vector_form(reader, "cloud.injection.position", position)?;
            if let Some(domain) = domain {
                let inside = match &spec {
                    VectorSpec::Value(v) => domain.contains(v.value),
                    VectorSpec::Box { min, max } => domain.contains(*min) && domain.contains(*max),
                    VectorSpec::List(_) => unreachable!("vector_form refuses lists"),
                };
                if !inside {
                    return Err(error(&span, "cloud.injection.position", "is outside cloud.domain".into()));
                }
            }
            InjectionPlace::Vector(spec)
        }
        (None, Some(name)) => {
            let key = "cloud.injection.face";
            let face = super::boundary::face_named(reader.source, name, key)?;
            if domain.is_none() {
                return Err(error(&name.span(), key, "injection on a face needs a [cloud.domain]".into()));
            }
            InjectionPlace::Face(face)
        }
        (Some(_), Some(name)) => {
            return Err(error(&name.span(), "cloud.injection.face", "give position or face, not both".into()));
        }
        (None, None) => {
            return Err(error(
                &table_span,
                "cloud.injection",
                "cloud.injection needs a position (a point or a box) or a face of cloud.domain".into(),
            ));
        }
    };
    let velocity = match (raw.velocity, raw.fluid_relative) {
        (Some(v), None) => InjectionVelocity::Vector(vector_form(reader, "cloud.injection.velocity", v)?),
        (None, slip) => {
            let slip = Located::new(slip, [0.0; 3]);
            if let (false, Some(span)) = (slip.value.iter().all(|c| c.is_finite()), &slip.span) {
                return Err(error(span, "cloud.injection.fluid_relative", "must be finite".into()));
            }
            InjectionVelocity::FluidRelative(slip)
        }
        (Some(_), Some(slip)) => {
            return Err(error(
                &slip.span(),
                "cloud.injection.fluid_relative",
                "give velocity or fluid_relative, not both".into(),
            ));
        }
    };
    let radius = scalar_form(reader, "cloud.injection.radius", raw.radius, 50e-6)?;
    let density = scalar_form(reader, "cloud.injection.density", raw.density, 2650.0)?;
    let seed = match raw.seed {
        None => 0,
        Some(s) if *s.get_ref() >= 0 => *s.get_ref() as u64,
        Some(s) => {
            return Err(error(
                &s.span(),
                "cloud.injection.seed",
                "cloud.injection.seed must be an integer >= 0".into(),
            ));
        }
    };
    Ok(InjectionScene { mass_flow, rate, place, velocity, radius, density, seed })
}

/// One vector or a box: a list (one vector per parcel) has no meaning for parcels yet to come.
fn vector_form(reader: &Reader, key: &str, raw: Spanned<toml::Value>) -> Result<VectorSpec, SceneError> {
    if let toml::Value::Array(items) = raw.get_ref()
        && items.iter().any(|item| item.is_array())
    {
        return Err(reader.error(&raw.span(), key, format!("{key} is a vector [x, y, z] or {{ box = {{ … }} }}")));
    }
    reader.vector(key, Some(raw))
}

/// One value or a distribution, as for the cloud, but no list.
fn scalar_form(
    reader: &Reader,
    key: &str,
    raw: Option<Spanned<toml::Value>>,
    default: f64,
) -> Result<ScalarSpec, SceneError> {
    if let Some(r) = &raw
        && r.get_ref().is_array()
    {
        return Err(reader.error(&r.span(), key, format!("{key} is a number or a distribution table")));
    }
    reader.scalar(key, raw, default)
}

//! The `[cloud]` table: many particles in one FMU, each standing for `parcel_size` real ones.
//!
//! A quantity of the particles (radius, density, initial position, initial velocity) is given
//! as one value for all, as an explicit list with one entry per parcel, or as a distribution
//! drawn from the scene's `seed` ([`super::sampling`]). One value and the parameters of a
//! distribution become FMU parameters (`cloud.radius`, `cloud.radius.median`, …), so that a
//! master can change them before initialization without repackaging; a list and a box are fixed
//! by the scene.

use std::ops::Range;

use toml::Spanned;

use super::boundary::{CloudDomain, DomainSection};
use super::error::Source;
use super::forms::{Reader, ScalarSpec, VectorSpec};
use super::injection::{InjectionScene, InjectionSection};
use super::{Located, SceneError};

/// The most parcels a cloud may have (memory stays below a few hundred MB).
pub const MAX_COUNT: u64 = 10_000_000;

/// A checked `[cloud]` table.
#[derive(Clone, Debug, PartialEq)]
pub struct CloudScene {
    /// Number of parcels.
    pub count: usize,
    /// Real particles per parcel: the start value of `cloud.parcel_size`.
    pub parcel_size: Located<f64>,
    /// The seed of every drawn quantity.
    pub seed: u64,
    /// The start value of the parameter `cloud.threads` (0: one thread per core).
    pub threads: Located<f64>,
    /// Radius \[m\].
    pub radius: ScalarSpec,
    /// Material density \[kg/m³\].
    pub density: ScalarSpec,
    /// Positions at the start time \[m\].
    pub initial_position: VectorSpec,
    /// Velocities at the start time \[m/s\].
    pub initial_velocity: VectorSpec,
    /// The bounding box, if any.
    pub domain: Option<CloudDomain>,
    /// Parcels present at the start time (the first `initial` of `count`; the others are free
    /// slots for injection).
    pub initial: usize,
    /// Parcels fed in while the cloud runs, if any.
    pub injection: Option<InjectionScene>,
}

/// `[cloud]` as written.
#[derive(Clone, Debug, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CloudSection {
    /// Number of parcels.
    pub count: Spanned<i64>,
    /// Real particles per parcel (default 1).
    pub parcel_size: Option<Spanned<f64>>,
    /// Seed of the drawn quantities (default 0).
    pub seed: Option<Spanned<i64>>,
    /// Threads for the cloud's step and sums (default 0: one per core).
    pub threads: Option<Spanned<i64>>,
    /// A number, a list, `{ lognormal = {…} }` or `{ uniform = {…} }`.
    pub radius: Option<Spanned<toml::Value>>,
    /// As `radius`.
    pub density: Option<Spanned<toml::Value>>,
    /// A vector, a list of vectors, or `{ box = { min = […], max = […] } }`.
    pub initial_position: Option<Spanned<toml::Value>>,
    /// As `initial_position`.
    pub initial_velocity: Option<Spanned<toml::Value>>,
    /// `[cloud.domain]`.
    pub domain: Option<Spanned<DomainSection>>,
    /// Parcels present at the start (default `count`; fewer only with an injection).
    pub initial: Option<Spanned<i64>>,
    /// `[cloud.injection]`.
    pub injection: Option<Spanned<InjectionSection>>,
}

/// Reads the `[cloud]` table.
pub(super) fn parse(source: &Source, raw: Spanned<CloudSection>) -> Result<CloudScene, SceneError> {
    let raw = raw.into_inner();
    let count = *raw.count.get_ref();
    if !(1..=MAX_COUNT as i64).contains(&count) {
        return Err(source.error(
            Some(raw.count.span()),
            "cloud.count",
            format!("cloud.count = {count} must be between 1 and {MAX_COUNT}"),
        ));
    }
    let count = count as usize;
    let seed = match raw.seed {
        None => 0,
        Some(s) if *s.get_ref() >= 0 => *s.get_ref() as u64,
        Some(s) => {
            return Err(source.error(Some(s.span()), "cloud.seed", "cloud.seed must be an integer >= 0"));
        }
    };
    let reader = Reader { source, count };
    let radius = reader.scalar("cloud.radius", raw.radius, 50e-6)?;
    let density = reader.scalar("cloud.density", raw.density, 2650.0)?;
    let position_span = raw.initial_position.as_ref().map(|p| p.span());
    let initial_position = reader.vector("cloud.initial_position", raw.initial_position)?;
    let initial_velocity = reader.vector("cloud.initial_velocity", raw.initial_velocity)?;
    let domain = super::boundary::domain(source, raw.domain, |domain, span| {
        inside(&reader, domain, &initial_position, position_span.clone().unwrap_or(span))
    })?;
    let injection = match raw.injection {
        Some(section) => Some(super::injection::parse(&reader, section, domain.as_ref())?),
        None => None,
    };
    let initial = match raw.initial {
        None => count,
        Some(i) => {
            let value = *i.get_ref();
            if !(0..=count as i64).contains(&value) {
                return Err(source.error(
                    Some(i.span()),
                    "cloud.initial",
                    format!("cloud.initial = {value} must be between 0 and cloud.count = {count}"),
                ));
            }
            if injection.is_none() && value < count as i64 {
                return Err(source.error(
                    Some(i.span()),
                    "cloud.initial",
                    "cloud.initial < cloud.count leaves slots only a [cloud.injection] can fill",
                ));
            }
            value as usize
        }
    };
    Ok(CloudScene {
        count,
        parcel_size: Located::new(raw.parcel_size, 1.0),
        seed,
        // The layout checks the range, naming the line.
        threads: Located::new(raw.threads.map(|t| Spanned::new(t.span(), *t.get_ref() as f64)), 0.0),
        radius,
        density,
        initial_position,
        initial_velocity,
        domain,
        initial,
        injection,
    })
}

/// Checks that the parcels start inside the domain, where the scene fixes where they start;
/// the error points at `span`: the start positions, or the domain where they are the default.
fn inside(reader: &Reader, domain: &CloudDomain, spec: &VectorSpec, span: Range<usize>) -> Result<(), SceneError> {
    let outside = match spec {
        VectorSpec::Value(v) => (!domain.contains(v.value)).then_some(0),
        VectorSpec::List(list) => list.iter().position(|x| !domain.contains(*x)),
        VectorSpec::Box { min, max } => (!(domain.contains(*min) && domain.contains(*max))).then_some(0),
    };
    match outside {
        None => Ok(()),
        Some(i) => Err(reader.error(
            &span,
            "cloud.initial_position",
            format!("cloud.initial_position (parcel {}) is outside cloud.domain", i + 1),
        )),
    }
}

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
use super::injection::{InjectionScene, InjectionSection};
use super::sampling::Distribution;
use super::{Located, SceneError};

/// The most parcels a cloud may have (memory stays below a few hundred MB).
pub const MAX_COUNT: u64 = 10_000_000;

/// A scalar property of the parcels, as the scene gives it.
#[derive(Clone, Debug, PartialEq)]
pub enum ScalarSpec {
    /// One value for every parcel: the start value of the parameter `cloud.<name>`.
    Value(Located<f64>),
    /// One value per parcel, fixed by the scene.
    List(Vec<f64>, Option<Range<usize>>),
    /// Log-normal: start values of `cloud.<name>.median` and `cloud.<name>.geometric_std`,
    /// optionally truncated to `[min, max]` (fixed by the scene).
    Lognormal {
        /// The median.
        median: Located<f64>,
        /// The geometric standard deviation (≥ 1).
        geometric_std: Located<f64>,
        /// Lower truncation.
        min: Option<f64>,
        /// Upper truncation.
        max: Option<f64>,
    },
    /// Uniform: start values of `cloud.<name>.min` and `cloud.<name>.max`.
    Uniform {
        /// Lower bound.
        min: Located<f64>,
        /// Upper bound.
        max: Located<f64>,
    },
}

impl ScalarSpec {
    /// The distribution with the parameters `values` (median and spread, or min and max, in
    /// that order), for the drawn forms.
    pub fn distribution(&self, values: [f64; 2]) -> Option<Distribution> {
        match self {
            ScalarSpec::Lognormal { min, max, .. } => {
                Some(Distribution::Lognormal { median: values[0], geometric_std: values[1], min: *min, max: *max })
            }
            ScalarSpec::Uniform { .. } => Some(Distribution::Uniform { min: values[0], max: values[1] }),
            ScalarSpec::Value(_) | ScalarSpec::List(..) => None,
        }
    }
}

/// A vector property of the parcels (initial position or velocity), as the scene gives it.
#[derive(Clone, Debug, PartialEq)]
pub enum VectorSpec {
    /// One vector for every parcel: the start value of the parameter `cloud.<name>.x|y|z`.
    Value(Located<[f64; 3]>),
    /// One vector per parcel, fixed by the scene.
    List(Vec<[f64; 3]>),
    /// Uniform in the axis-aligned box `[min, max]`, fixed by the scene.
    Box {
        /// The low corner.
        min: [f64; 3],
        /// The high corner.
        max: [f64; 3],
    },
}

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
    let initial_position = reader.vector("cloud.initial_position", raw.initial_position)?;
    let initial_velocity = reader.vector("cloud.initial_velocity", raw.initial_velocity)?;
    let domain =
        super::boundary::domain(source, raw.domain, |domain, span| reader.inside(domain, &initial_position, span))?;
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

/// Reads the forms of one quantity, naming `key` in errors.
pub(super) struct Reader<'a> {
    /// The scene file.
    pub(super) source: &'a Source<'a>,
    /// The parcels a list must give a value for.
    pub(super) count: usize,
}

fn number(value: &toml::Value) -> Option<f64> {
    match value {
        toml::Value::Float(x) => Some(*x),
        toml::Value::Integer(i) => Some(*i as f64),
        _ => None,
    }
}

fn vector(value: &toml::Value) -> Option<[f64; 3]> {
    let toml::Value::Array(items) = value else { return None };
    let numbers: Option<Vec<f64>> = items.iter().map(number).collect();
    numbers.and_then(|n| <[f64; 3]>::try_from(n).ok())
}

impl Reader<'_> {
    pub(super) fn error(&self, span: &Range<usize>, key: &str, message: impl Into<String>) -> SceneError {
        self.source.error(Some(span.clone()), key, message)
    }

    /// The one table `{ <form> = { … } }` of `value`, with its keys checked against `known`.
    fn form<'v>(
        &self,
        key: &str,
        span: &Range<usize>,
        value: &'v toml::Value,
        forms: &[(&str, &[&str])],
    ) -> Result<Option<(&'v str, &'v toml::Table)>, SceneError> {
        let toml::Value::Table(table) = value else { return Ok(None) };
        let names: Vec<&str> = forms.iter().map(|(f, _)| *f).collect();
        let mut entries = table.iter();
        let (Some((form, inner)), None) = (entries.next(), entries.next()) else {
            return Err(self.error(span, key, format!("{key} takes one table of: {}", names.join(", "))));
        };
        let Some((_, keys)) = forms.iter().find(|(f, _)| f == form) else {
            return Err(self.error(span, key, format!("unknown form \"{form}\" (one of: {})", names.join(", "))));
        };
        let toml::Value::Table(inner) = inner else {
            return Err(self.error(span, key, format!("{key}.{form} must be a table")));
        };
        if let Some(unknown) = inner.keys().find(|k| !keys.contains(&k.as_str())) {
            return Err(self.error(
                span,
                key,
                format!("unknown key \"{unknown}\" in {key}.{form} (known: {})", keys.join(", ")),
            ));
        }
        Ok(Some((form.as_str(), inner)))
    }

    pub(super) fn scalar(
        &self,
        key: &str,
        raw: Option<Spanned<toml::Value>>,
        default: f64,
    ) -> Result<ScalarSpec, SceneError> {
        let Some(raw) = raw else { return Ok(ScalarSpec::Value(Located { value: default, span: None })) };
        let span = raw.span();
        let value = raw.into_inner();
        let located = |x: f64| Located { value: x, span: Some(span.clone()) };
        if let Some(x) = number(&value) {
            return Ok(ScalarSpec::Value(located(x)));
        }
        if let toml::Value::Array(items) = &value {
            let numbers: Option<Vec<f64>> = items.iter().map(number).collect();
            let Some(numbers) = numbers else {
                return Err(self.error(&span, key, format!("{key} as a list takes numbers")));
            };
            self.check_length(key, &span, numbers.len())?;
            if let Some((i, x)) = numbers.iter().enumerate().find(|(_, x)| !(x.is_finite() && **x > 0.0)) {
                return Err(self.error(&span, key, format!("{key}[{i}] = {x} must be a finite number > 0")));
            }
            return Ok(ScalarSpec::List(numbers, Some(span)));
        }
        let forms: [(&str, &[&str]); 2] =
            [("lognormal", &["median", "geometric_std", "min", "max"]), ("uniform", &["min", "max"])];
        let Some((form, table)) = self.form(key, &span, &value, &forms)? else {
            return Err(self.error(
                &span,
                key,
                format!("{key} is a number, a list of numbers or a distribution table"),
            ));
        };
        let get = |name: &str| -> Result<Option<f64>, SceneError> {
            match table.get(name) {
                None => Ok(None),
                Some(v) => number(v)
                    .map(Some)
                    .ok_or_else(|| self.error(&span, key, format!("{key}.{form}.{name} must be a number"))),
            }
        };
        let required =
            |name: &str| get(name)?.ok_or_else(|| self.error(&span, key, format!("{key}.{form} needs \"{name}\"")));
        if form == "lognormal" {
            let (min, max) = (get("min")?, get("max")?);
            if [min, max].iter().flatten().any(|b| !(b.is_finite() && *b > 0.0)) {
                return Err(self.error(&span, key, format!("{key}.lognormal bounds must be finite numbers > 0")));
            }
            if let (Some(lo), Some(hi)) = (min, max)
                && lo >= hi
            {
                return Err(self.error(&span, key, format!("{key}.lognormal needs min < max")));
            }
            Ok(ScalarSpec::Lognormal {
                median: located(required("median")?),
                geometric_std: located(required("geometric_std")?),
                min,
                max,
            })
        } else {
            // (NaN and infinite bounds are refused with the parameters' domain.)
            let (min, max) = (required("min")?, required("max")?);
            if min > max {
                return Err(self.error(&span, key, format!("{key}.uniform needs min <= max")));
            }
            Ok(ScalarSpec::Uniform { min: located(min), max: located(max) })
        }
    }

    pub(super) fn vector(&self, key: &str, raw: Option<Spanned<toml::Value>>) -> Result<VectorSpec, SceneError> {
        let Some(raw) = raw else { return Ok(VectorSpec::Value(Located { value: [0.0; 3], span: None })) };
        let span = raw.span();
        let value = raw.into_inner();
        if let Some(v) = vector(&value) {
            return Ok(VectorSpec::Value(Located { value: v, span: Some(span) }));
        }
        if let toml::Value::Array(items) = &value {
            let vectors: Option<Vec<[f64; 3]>> = items.iter().map(vector).collect();
            let Some(vectors) = vectors else {
                return Err(self.error(&span, key, format!("{key} as a list takes vectors [x, y, z]")));
            };
            self.check_length(key, &span, vectors.len())?;
            if let Some(i) = vectors.iter().position(|v| !v.iter().all(|c| c.is_finite())) {
                return Err(self.error(&span, key, format!("{key}[{i}] must be finite")));
            }
            return Ok(VectorSpec::List(vectors));
        }
        let forms: [(&str, &[&str]); 1] = [("box", &["min", "max"])];
        let Some((_, table)) = self.form(key, &span, &value, &forms)? else {
            return Err(self.error(&span, key, format!("{key} is a vector, a list of vectors or {{ box = {{ … }} }}")));
        };
        let corner = |name: &str| {
            table
                .get(name)
                .and_then(vector)
                .filter(|v| v.iter().all(|c| c.is_finite()))
                .ok_or_else(|| self.error(&span, key, format!("{key}.box needs \"{name}\" = [x, y, z], finite")))
        };
        let (min, max) = (corner("min")?, corner("max")?);
        if !(0..3).all(|c| min[c] <= max[c]) {
            return Err(self.error(&span, key, format!("{key}.box needs min <= max in every component")));
        }
        Ok(VectorSpec::Box { min, max })
    }

    fn check_length(&self, key: &str, span: &Range<usize>, len: usize) -> Result<(), SceneError> {
        if len == self.count {
            Ok(())
        } else {
            Err(self.error(span, key, format!("{key} lists {len} values for cloud.count = {} parcels", self.count)))
        }
    }

    /// Checks that the parcels start inside the domain, where the scene fixes where they start.
    fn inside(&self, domain: &CloudDomain, spec: &VectorSpec, span: Range<usize>) -> Result<(), SceneError> {
        let outside = match spec {
            VectorSpec::Value(v) => (!domain.contains(v.value)).then_some(0),
            VectorSpec::List(list) => list.iter().position(|x| !domain.contains(*x)),
            VectorSpec::Box { min, max } => (!(domain.contains(*min) && domain.contains(*max))).then_some(0),
        };
        match outside {
            None => Ok(()),
            Some(i) => Err(self.error(
                &span,
                "cloud.domain",
                format!("cloud.initial_position (parcel {}) is outside cloud.domain", i + 1),
            )),
        }
    }
}

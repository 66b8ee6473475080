//! The forms a quantity of the parcels takes in a scene: one value, a list with one entry per
//! parcel, a distribution (scalars) or a box (vectors), read with their errors naming the file,
//! the line and the key. The cloud's table and its injection read theirs through [`Reader`].

use std::ops::Range;

use toml::Spanned;

use super::error::Source;
use super::sampling::Distribution;
use super::{Located, SceneError};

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
}

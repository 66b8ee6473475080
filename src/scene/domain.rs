//! The values a quantity accepts: one definition for the scene file's checks at build time, the
//! FMU's checks on every set and step, and the min/max of the model description.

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
    /// A count ≥ 0 (Integer outputs).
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

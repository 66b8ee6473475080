//! Numbers as messages write them: the shortest decimal that reads back as the same `f64`.
//!
//! Rust's `{:e}` writes `-1e0` and `0e0`, and `{}` writes 1e-300 with 300 zeros; a user reading
//! "particle.radius = -1e0 m" has to decode it. [`Decimal`] writes `-1`, `0`, `2650`, `1.8e-5`,
//! `1e300`: plain notation where that is short, scientific notation outside 1e-4 ≤ |x| < 1e16,
//! and in both cases the fewest digits that identify the value exactly (what `{}`/`{:e}` choose).

use std::fmt;

/// Displays an `f64` as the shortest exact decimal; see the [module documentation](self).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Decimal(pub f64);

impl fmt::Display for Decimal {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let x = self.0;
        let magnitude = x.abs();
        // NaN and the infinities have their own words; zero and moderate magnitudes read best
        // without an exponent.
        if !x.is_finite() || x == 0.0 || (1e-4..1e16).contains(&magnitude) {
            write!(f, "{x}")
        } else {
            write!(f, "{x:e}")
        }
    }
}

/// Displays a vector of `f64` as `[a, b, c]`, each a [`Decimal`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Decimals<'a>(pub &'a [f64]);

impl fmt::Display for Decimals<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("[")?;
        for (i, &x) in self.0.iter().enumerate() {
            if i > 0 {
                f.write_str(", ")?;
            }
            write!(f, "{}", Decimal(x))?;
        }
        f.write_str("]")
    }
}

#[cfg(test)]
mod tests {
    use super::{Decimal, Decimals};

    #[test]
    fn writes_a_vector_as_a_list_of_decimals() {
        assert_eq!(Decimals(&[-1.0, 0.4, 1e-300]).to_string(), "[-1, 0.4, 1e-300]");
        assert_eq!(Decimals(&[]).to_string(), "[]");
    }

    #[test]
    fn writes_the_shortest_decimal_in_a_readable_notation() {
        for (x, text) in [
            (-1.0, "-1"),
            (0.0, "0"),
            (-0.0, "-0"),
            (2650.0, "2650"),
            (1.8e-5, "1.8e-5"),
            (50e-6, "5e-5"),
            (0.0001, "0.0001"),
            (0.25, "0.25"),
            (1e16, "1e16"),
            (9999999999999998.0, "9999999999999998"),
            (1e300, "1e300"),
            (-2.5e-310, "-2.5e-310"),
            (f64::NAN, "NaN"),
            (f64::NEG_INFINITY, "-inf"),
        ] {
            assert_eq!(Decimal(x).to_string(), text, "{x:?}");
        }
    }

    #[test]
    fn reads_back_as_the_same_number() {
        let mut x = f64::from_bits(12_345); // a subnormal
        while x < 1e300 {
            for v in [x, -x, x * (1.0 + f64::EPSILON)] {
                let text = Decimal(v).to_string();
                assert_eq!(text.parse::<f64>().unwrap().to_bits(), v.to_bits(), "{text}");
            }
            x *= 7.77;
        }
    }
}

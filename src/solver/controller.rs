//! Step-size control for embedded error estimates.

/// An elementary (integral) step-size controller with a safety factor and bounded changes.
///
/// The error `err` it is given is already normalised: `err <= 1` means the step meets the
/// tolerance. For an estimate that scales as h^(q+1), the optimal next step is
/// h·err^(−1/(q+1)); the controller damps that with a safety factor and clamps the ratio.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepSizeController {
    /// 1/(q+1), where q is the order of the embedded (lower-order) solution.
    pub exponent: f64,
    /// Safety factor applied to the optimal ratio (< 1).
    pub safety: f64,
    /// Largest growth per accepted step.
    pub max_growth: f64,
    /// Largest shrink per rejected step (the smallest ratio).
    pub min_ratio: f64,
}

impl StepSizeController {
    /// A controller for an embedded estimate of order `q`.
    pub const fn for_embedded_order(q: u32) -> Self {
        Self { exponent: 1.0 / (q as f64 + 1.0), safety: 0.9, max_growth: 5.0, min_ratio: 0.1 }
    }

    /// Whether a step with normalised error `err` is accepted.
    #[inline]
    pub fn accepts(&self, err: f64) -> bool {
        err <= 1.0
    }

    /// The next step size after a step of size `h` with normalised error `err`.
    ///
    /// A NaN or infinite error (the trial step blew up) shrinks by the largest factor.
    #[inline]
    pub fn next(&self, h: f64, err: f64) -> f64 {
        let ratio = if err == 0.0 {
            self.max_growth
        } else if err.is_finite() {
            (self.safety * err.powf(-self.exponent)).clamp(self.min_ratio, self.max_growth)
        } else {
            self.min_ratio
        };
        // After a rejection never grow, whatever the estimate says.
        if self.accepts(err) { h * ratio } else { h * ratio.min(self.safety) }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn grows_on_small_errors_and_shrinks_on_large_ones() {
        let c = StepSizeController::for_embedded_order(3);
        assert_eq!(c.next(1.0, 0.0), 5.0);
        assert!(c.next(1.0, 0.5) > 1.0);
        assert!(c.next(1.0, 2.0) < 1.0);
        assert_eq!(c.next(1.0, f64::NAN), 0.1);
        assert_eq!(c.next(1.0, 1e30), 0.1);
        // err = 1.0 is accepted; the ratio is the safety factor.
        assert!((c.next(1.0, 1.0) - 0.9).abs() < 1e-15);
    }
}

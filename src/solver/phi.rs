//! The φ-functions of exponential integrators, for scalar arguments.
//!
//! φ_0(z) = e^z and φ_{k+1}(z) = (φ_k(z) − 1/k!)/z, so φ_k(z) = Σ_j z^j/(j+k)!.
//! The recurrence cancels catastrophically for small |z|; there the Taylor series of φ_5
//! is summed and the lower ones follow from the stable backward form φ_k = 1/k! + z·φ_{k+1}.

/// Below this |z| the series is used (here and in the vector lanes, [`super::batch`]).
pub(crate) const SERIES_LIMIT: f64 = 1.0;
/// Terms of the φ_5 series: the first neglected term is below 1e-21 of φ_5 for |z| < 1.
const SERIES_TERMS: usize = 17;

/// Taylor coefficients of φ_5: 1/(j+5)! for j = 0..SERIES_TERMS.
pub(crate) const PHI5_SERIES: [f64; SERIES_TERMS] = {
    let mut c = [0.0; SERIES_TERMS];
    let mut value = 1.0 / 120.0;
    let mut j = 0;
    while j < SERIES_TERMS {
        c[j] = value;
        value /= (j + 6) as f64;
        j += 1;
    }
    c
};

/// 1/k! for k = 0..=4.
const INV_FACTORIAL: [f64; 5] = [1.0, 1.0, 0.5, 1.0 / 6.0, 1.0 / 24.0];

/// φ_1(z) = (e^z − 1)/z, with φ_1(0) = 1. Accurate to a few ulps for every z (`expm1`).
#[inline]
pub fn phi1(z: f64) -> f64 {
    if z == 0.0 { 1.0 } else { z.exp_m1() / z }
}

/// [φ_1(z), …, φ_5(z)].
#[inline]
pub fn phi_1_to_5(z: f64) -> [f64; 5] {
    let a = z.abs();
    if a < SERIES_LIMIT {
        // Fewer terms for smaller |z|: the first neglected term stays below 1e-17 of φ_5.
        let terms = if a < 0.0625 {
            8
        } else if a < 0.25 {
            11
        } else {
            SERIES_TERMS
        };
        let mut p5 = 0.0;
        for c in PHI5_SERIES[..terms].iter().rev() {
            p5 = p5 * z + c;
        }
        let p4 = INV_FACTORIAL[4] + z * p5;
        let p3 = INV_FACTORIAL[3] + z * p4;
        let p2 = INV_FACTORIAL[2] + z * p3;
        let p1 = INV_FACTORIAL[1] + z * p2;
        [p1, p2, p3, p4, p5]
    } else {
        let p1 = z.exp_m1() / z;
        let p2 = (p1 - INV_FACTORIAL[1]) / z;
        let p3 = (p2 - INV_FACTORIAL[2]) / z;
        let p4 = (p3 - INV_FACTORIAL[3]) / z;
        let p5 = (p4 - INV_FACTORIAL[4]) / z;
        [p1, p2, p3, p4, p5]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// φ_k by a long, plainly summed Taylor series: independent of both branches above.
    fn series(k: usize, z: f64) -> f64 {
        let mut term = 1.0;
        for j in 1..=k {
            term /= j as f64;
        }
        let mut sum = 0.0;
        for j in 0..80 {
            sum += term;
            term *= z / (j + k + 1) as f64;
        }
        sum
    }

    #[test]
    fn agrees_with_the_plain_series_on_both_sides_of_the_switch() {
        for &z in &[
            0.0, -1e-12, 1e-8, -0.05, 0.0624, -0.0625, 0.2, -0.2499, -0.25, -0.3, 0.7, -0.999_999, -1.0, -1.000_001,
            1.3, -2.5, -4.0,
        ] {
            let got = phi_1_to_5(z);
            for k in 1..=5 {
                let want = series(k, z);
                let rel = (got[k - 1] - want).abs() / want.abs();
                assert!(rel < 5e-13, "phi_{k}({z}) = {} vs {want} (rel {rel:e})", got[k - 1]);
            }
            assert!((phi1(z) - series(1, z)).abs() <= 4.0 * f64::EPSILON * series(1, z));
        }
    }

    #[test]
    fn behaves_like_minus_one_over_z_for_very_stiff_arguments() {
        // z = −1e9: φ_1 ≈ 1/1e9, φ_2 ≈ 1/1e9 as well, all finite and positive.
        let p = phi_1_to_5(-1e9);
        assert!((p[0] * 1e9 - 1.0).abs() < 1e-8);
        assert!((p[1] * 1e9 - 1.0).abs() < 1e-8);
        assert!(p.iter().all(|v| v.is_finite() && *v > 0.0));
        assert!(phi_1_to_5(f64::MIN_POSITIVE).iter().all(|v| v.is_finite()));
    }
}

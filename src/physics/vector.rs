//! Three-vectors and an overflow-safe Euclidean norm.

/// A 3-vector of `f64` (SI units: the meaning is given by the variable holding it).
pub type Vec3 = nalgebra::Vector3<f64>;

/// Euclidean norm that neither overflows nor underflows.
///
/// The naive `sqrt(x² + y² + z²)` overflows to infinity once a component exceeds ~1e154 and
/// flushes to zero below ~1e-162; both happen in real inputs (`|v_rel|` of 1e-300 at
/// equilibrium, or 1e200 in a stress test). Scaling by the largest component first keeps every
/// square in `[0, 1]`, so the result is correct to a few ulps over the whole `f64` range,
/// subnormals included.
pub fn safe_norm(v: &Vec3) -> f64 {
    // Fast path: when the plain sum of squares is well inside the normal range, no square can
    // have overflowed, and any square that underflowed is below 1e-18 of the sum.
    let sum = v.x * v.x + v.y * v.y + v.z * v.z;
    if sum > 1e-290 && sum < 1e290 {
        return sum.sqrt();
    }
    let scale = v.x.abs().max(v.y.abs()).max(v.z.abs());
    if scale == 0.0 {
        return 0.0;
    }
    if !scale.is_finite() || v.iter().any(|c| c.is_nan()) {
        // `f64::max` skips NaN, so look for it explicitly: NaN wins over inf.
        return if v.iter().any(|c| c.is_nan()) { f64::NAN } else { f64::INFINITY };
    }
    let (x, y, z) = (v.x / scale, v.y / scale, v.z / scale);
    scale * (x * x + y * y + z * z).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn matches_pythagoras_on_ordinary_values() {
        assert_eq!(safe_norm(&Vec3::new(3.0, 4.0, 12.0)), 13.0);
        assert_eq!(safe_norm(&Vec3::zeros()), 0.0);
    }

    #[test]
    fn survives_the_extremes_of_the_f64_range() {
        // 1e200 * (3,4,12): the naive norm would overflow to inf.
        let big = safe_norm(&Vec3::new(3e200, 4e200, 12e200));
        assert!((big / 13e200 - 1.0).abs() < 4.0 * f64::EPSILON);
        // 1e-300 * (3,4,0): the naive norm underflows to 0.
        let small = safe_norm(&Vec3::new(3e-300, 4e-300, 0.0));
        assert!((small / 5e-300 - 1.0).abs() < 4.0 * f64::EPSILON);
        // Subnormal components.
        let sub = safe_norm(&Vec3::new(1e-320, 0.0, 0.0));
        assert_eq!(sub, 1e-320);
    }

    #[test]
    fn propagates_non_finite_components() {
        assert!(safe_norm(&Vec3::new(f64::NAN, 1.0, 0.0)).is_nan());
        assert_eq!(safe_norm(&Vec3::new(f64::INFINITY, 1.0, 0.0)), f64::INFINITY);
    }
}

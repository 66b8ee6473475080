//! The draws: uniformity, independence of streams, the normal CDF and quantile to their bounds, the distributions' quantiles, KS against each CDF.

use super::*;
use std::collections::HashSet;
use std::f64::consts::PI;

/// The Kolmogorov–Smirnov statistic of `sample` against `cdf`.
fn ks_statistic(mut sample: Vec<f64>, cdf: impl Fn(f64) -> f64) -> f64 {
    sample.sort_by(f64::total_cmp);
    let n = sample.len() as f64;
    sample.iter().enumerate().fold(0.0, |d: f64, (i, &x)| {
        let f = cdf(x);
        d.max((i + 1) as f64 / n - f).max(f - i as f64 / n)
    })
}

/// The 1 % critical value of the KS statistic for `n` draws (asymptotic, n large).
fn ks_critical(n: usize) -> f64 {
    1.63 / (n as f64).sqrt()
}

/// The Pearson correlation of two equally long samples.
fn correlation(a: &[f64], b: &[f64]) -> f64 {
    let n = a.len() as f64;
    let (ma, mb) = (a.iter().sum::<f64>() / n, b.iter().sum::<f64>() / n);
    let (mut sab, mut saa, mut sbb) = (0.0, 0.0, 0.0);
    for (&x, &y) in a.iter().zip(b) {
        sab += (x - ma) * (y - mb);
        saa += (x - ma) * (x - ma);
        sbb += (y - mb) * (y - mb);
    }
    sab / (saa * sbb).sqrt()
}

#[test]
fn mix_is_the_published_splitmix64_finaliser() {
    // The first two outputs of Vigna's reference splitmix64.c seeded with 0 are mix(γ)
    // and mix(2γ).
    assert_eq!(mix(GAMMA), 0xe220_a839_7b1d_cdaf);
    assert_eq!(mix(GAMMA.wrapping_mul(2)), 0x6e78_9e6a_a1b9_65f4);
}

#[test]
fn unit_draw_is_the_documented_function_of_two_splitmix64_sequences() {
    // A stateful splitmix64, as in the reference code: the draws must be the documented
    // outputs of it, whatever the order in which they are asked for.
    struct SplitMix64(u64);
    impl SplitMix64 {
        fn next(&mut self) -> u64 {
            self.0 = self.0.wrapping_add(GAMMA);
            mix(self.0)
        }
    }
    for seed in [0, 1, 42, u64::MAX] {
        let mut keys = SplitMix64(mix(seed));
        for stream in 0..10 {
            let key = keys.next();
            let mut sequence = SplitMix64(key);
            let expected: Vec<f64> = (0..100).map(|_| to_unit(mix(sequence.next() ^ key))).collect();
            for index in (0..100u64).rev() {
                assert_eq!(unit_draw(seed, stream, index).to_bits(), expected[index as usize].to_bits());
            }
        }
    }
}

#[test]
fn the_unit_mapping_never_reaches_0_or_1() {
    let (lowest, highest) = (to_unit(0), to_unit(u64::MAX));
    assert_eq!(lowest, 2f64.powi(-53));
    assert_eq!(highest, 1.0 - 2f64.powi(-53));
    assert!(lowest > 0.0 && highest < 1.0);
    // Equal cells: the step between neighbouring values is exactly 2⁻⁵².
    assert_eq!(to_unit(1 << 12) - lowest, 2f64.powi(-52));
    assert_eq!(highest - to_unit(u64::MAX - (1 << 12)), 2f64.powi(-52));
}

#[test]
fn unit_draws_are_in_the_open_interval_and_deterministic() {
    for index in 0..10_000 {
        let u = unit_draw(7, stream::RADIUS, index);
        assert!(u > 0.0 && u < 1.0, "{u}");
        assert_eq!(u.to_bits(), unit_draw(7, stream::RADIUS, index).to_bits());
    }
}

#[test]
fn neighbouring_seeds_streams_and_indices_give_different_draws() {
    let mut seen = HashSet::new();
    let mut count = 0;
    for seed in [0, 1, 2, 3, u64::MAX] {
        for stream in 0..=stream::VELOCITY_Z {
            for index in 0..200 {
                seen.insert(unit_draw(seed, stream, index).to_bits());
                count += 1;
            }
        }
    }
    assert_eq!(seen.len(), count, "two of {count} draws coincide");
}

#[test]
fn unit_draws_pass_a_kolmogorov_smirnov_test_against_the_uniform() {
    let n = 100_000;
    let sample: Vec<f64> = (0..n).map(|i| unit_draw(2024, stream::POSITION_X, i as u64)).collect();
    let d = ks_statistic(sample, |x| x);
    println!("uniform KS statistic {d:.5}, 1 % critical value {:.5}", ks_critical(n));
    assert!(d < ks_critical(n), "KS statistic {d}");
}

#[test]
fn unit_draws_pass_a_chi_square_test_of_pairs() {
    // Consecutive pairs in a 32 × 32 grid: a 2-D test that sees dependence between
    // neighbouring indices which a 1-D test cannot.
    let (bins, pairs) = (32usize, 200_000usize);
    let mut counts = vec![0u32; bins * bins];
    for i in 0..pairs {
        let a = unit_draw(99, stream::DENSITY, 2 * i as u64);
        let b = unit_draw(99, stream::DENSITY, 2 * i as u64 + 1);
        counts[(a * bins as f64) as usize * bins + (b * bins as f64) as usize] += 1;
    }
    let expected = pairs as f64 / (bins * bins) as f64;
    let chi2: f64 = counts.iter().map(|&c| (c as f64 - expected).powi(2) / expected).sum();
    // 1023 degrees of freedom: mean 1023, standard deviation √2046 ≈ 45; the 1 % upper
    // point is about mean + 2.33 sd (Wilson–Hilferty gives 1131).
    let dof = (bins * bins - 1) as f64;
    let critical = dof + 2.33 * (2.0 * dof).sqrt();
    println!("pairs chi-square {chi2:.1}, 1 % critical value {critical:.1}");
    assert!(chi2 < critical, "chi-square {chi2}");
}

#[test]
fn adjacent_indices_and_different_streams_are_uncorrelated() {
    let n = 100_000;
    let draws = |stream| (0..n).map(|i| unit_draw(5, stream, i as u64)).collect::<Vec<f64>>();
    let (x, y) = (draws(stream::POSITION_X), draws(stream::POSITION_Y));
    let limit = 5.0 / (n as f64).sqrt();
    let lag1 = correlation(&x[..n - 1], &x[1..]);
    let across = correlation(&x, &y);
    println!("lag-1 correlation {lag1:.2e}, across streams {across:.2e}, limit {limit:.2e}");
    assert!(lag1.abs() < limit && across.abs() < limit);
}

/// A double-double number hi + lo (about 106 bits), for the reference values.
#[derive(Clone, Copy)]
struct Dd(f64, f64);

impl Dd {
    fn sum(a: f64, b: f64) -> Dd {
        let s = a + b;
        let v = s - a;
        Dd(s, (a - (s - v)) + (b - v))
    }
    fn add(self, o: Dd) -> Dd {
        let s = Dd::sum(self.0, o.0);
        let t = Dd::sum(self.1, o.1);
        let s = Dd::sum(s.0, s.1 + t.0);
        Dd::sum(s.0, s.1 + t.1)
    }
    fn neg(self) -> Dd {
        Dd(-self.0, -self.1)
    }
    fn mul(self, o: Dd) -> Dd {
        let p = self.0 * o.0;
        let e = libm::fma(self.0, o.0, -p) + (self.0 * o.1 + self.1 * o.0);
        Dd::sum(p, e)
    }
    fn div(self, o: Dd) -> Dd {
        let q1 = self.0 / o.0;
        let r = self.add(o.mul(Dd(q1, 0.0)).neg());
        let q2 = r.0 / o.0;
        let r = r.add(o.mul(Dd(q2, 0.0)).neg());
        Dd::sum(q1, q2).add(Dd(r.0 / o.0, 0.0))
    }
    fn sqrt(self) -> Dd {
        let s = self.0.sqrt();
        let r = self.add(Dd(s, 0.0).mul(Dd(s, 0.0)).neg());
        Dd::sum(s, r.0 / (2.0 * s))
    }
}

/// π in double-double: sin(π − δ) = δ to 1e-32 relative, so sin(PI) is the remainder of PI.
fn pi_dd() -> Dd {
    Dd::sum(PI, libm::sin(PI))
}

/// 1/√2 in double-double: the low part solves (hi + lo)² = ½ to first order.
fn frac_1_sqrt_2_dd() -> Dd {
    let hi = FRAC_1_SQRT_2;
    Dd(hi, libm::fma(-hi, hi, 0.5) / (2.0 * hi))
}

/// Φ(z) for |z| ≤ 3 from the Taylor series of erf, summed in double-double: its terms grow
/// to about 17 before they fall, which costs two of the 32 digits.
fn reference_cdf_series(z: f64) -> f64 {
    let x = Dd(z, 0.0).mul(frac_1_sqrt_2_dd());
    let x2 = x.mul(x);
    let (mut term, mut sum) = (x, Dd(0.0, 0.0));
    for n in 0..120 {
        let signed = if n % 2 == 0 { term } else { term.neg() };
        sum = sum.add(signed.div(Dd((2 * n + 1) as f64, 0.0)));
        term = term.mul(x2).div(Dd((n + 1) as f64, 0.0));
    }
    let erf = Dd(2.0, 0.0).div(pi_dd().sqrt()).mul(sum);
    let phi = Dd(0.5, 0.0).add(Dd(0.5, 0.0).mul(erf));
    phi.0 + phi.1
}

/// The upper tail 1 − Φ(t) for t ≥ 3 from Laplace's continued fraction
/// φ(t)/(t + 1/(t + 2/(t + 3/(t + …)))), which 300 terms converge far below 1e-16 at t = 3.
/// φ(t) is e^(−t²/2) with t² split exactly into s + e, so that exp sees an exact argument.
fn reference_upper_tail(t: f64) -> f64 {
    let mut f = t;
    for k in (1..=300).rev() {
        f = t + k as f64 / f;
    }
    let s = t * t;
    let e = libm::fma(t, t, -s);
    let density = libm::exp(-0.5 * s) * (1.0 - 0.5 * e);
    let frac_1_sqrt_2pi = Dd(1.0, 0.0).div(Dd(2.0, 0.0).mul(pi_dd()).sqrt());
    density * (frac_1_sqrt_2pi.0 + frac_1_sqrt_2pi.1) / f
}

fn reference_cdf(z: f64) -> f64 {
    if z.abs() <= 3.0 {
        reference_cdf_series(z)
    } else if z < 0.0 {
        reference_upper_tail(-z)
    } else {
        1.0 - reference_upper_tail(z)
    }
}

#[test]
fn the_low_part_of_1_over_sqrt_2_is_the_remainder_of_the_double() {
    let derived = frac_1_sqrt_2_dd().1;
    assert!((FRAC_1_SQRT_2_LO - derived).abs() <= 2.0 * f64::EPSILON * derived.abs(), "{derived:e}");
}

#[test]
fn the_reference_agrees_with_itself_where_series_and_continued_fraction_overlap() {
    // Both reference methods at |z| in [2.5, 3.5]: the series still converges there and the
    // continued fraction already does, so they check each other.
    let mut worst: f64 = 0.0;
    for i in 0..=100 {
        let t = 2.5 + i as f64 * 0.01;
        let series = reference_cdf_series(-t);
        worst = worst.max((series - reference_upper_tail(t)).abs() / series);
    }
    println!("series against continued fraction: {worst:.2e} relative");
    assert!(worst < 1e-15);
}

#[test]
fn normal_cdf_matches_a_high_precision_reference_in_both_tails() {
    let mut worst: f64 = 0.0;
    let mut at = 0.0;
    // A step that is not a round number, so the grid is not aligned with any branch point.
    let mut z = -38.0;
    while z < 9.0 {
        let reference = reference_cdf(z);
        if reference >= f64::MIN_POSITIVE {
            let error = (normal_cdf(z) - reference).abs() / reference;
            if error > worst {
                (worst, at) = (error, z);
            }
        }
        z += 0.001_373;
    }
    println!("normal_cdf: largest relative error {worst:.2e} at z = {at}");
    assert!(worst <= 1e-14, "{worst:e} at {at}");
}

#[test]
fn normal_cdf_identities_hold() {
    assert_eq!(normal_cdf(0.0), 0.5);
    assert_eq!(normal_cdf(f64::NEG_INFINITY), 0.0);
    assert_eq!(normal_cdf(f64::INFINITY), 1.0);
    assert!(normal_cdf(f64::NAN).is_nan());
    assert_eq!(normal_cdf(-40.0), 0.0);
    for i in 0..=800 {
        let z = i as f64 * 0.01;
        let sum = normal_cdf(z) + normal_cdf(-z);
        assert!((sum - 1.0).abs() <= f64::EPSILON, "{z}: {sum}");
        assert!(normal_cdf(z + 0.01) >= normal_cdf(z) && normal_cdf(-z - 0.01) <= normal_cdf(-z));
    }
}

/// The relative error of Φ(Φ⁻¹(p)) = p, and what one unit in the last place of z moves Φ by
/// (relative): φ(z)/Φ(z)·ulp(z). No double z can do better than half of the latter, which
/// beyond |z| ≈ 5 exceeds 2e-15 (2.6e-13 at p = 1e-300), so that is allowed on top.
fn round_trip(p: f64) -> (f64, f64) {
    let z = normal_quantile(p);
    let error = (normal_cdf(z) - p).abs() / p;
    let density = libm::exp(-0.5 * z * z) / TAU.sqrt();
    let ulp = f64::from_bits(z.abs().to_bits() + 1) - z.abs();
    (error, density / p * ulp)
}

#[test]
fn normal_quantile_inverts_normal_cdf_from_1e_minus_300_to_1_minus_1e_minus_16() {
    let (mut worst, mut worst_ratio) = (0.0f64, 0.0f64);
    let mut check = |p: f64| {
        let (error, per_ulp) = round_trip(p);
        worst = worst.max(error);
        worst_ratio = worst_ratio.max(error / (2e-15 + per_ulp));
        assert!(error <= 2e-15 + per_ulp, "p = {p:e}: error {error:e}, one ulp of z {per_ulp:e}");
    };
    // 20 000 points per decade-spanning tail: p = 10^(−300 … log10 ½) and 1 − 10^(−16 … ).
    let m = 20_000;
    for i in 0..=m {
        let exponent = -300.0 + i as f64 * (300.0 + libm::log10(0.5)) / m as f64;
        check(libm::pow(10.0, exponent));
    }
    for i in 0..=m {
        let exponent = -16.0 + i as f64 * (16.0 + libm::log10(0.5)) / m as f64;
        check(1.0 - libm::pow(10.0, exponent));
    }
    println!("normal_quantile round trip: largest relative error {worst:.2e}, {worst_ratio:.2} of the tolerance");
}

#[test]
fn normal_quantile_is_within_2e_minus_15_where_a_double_z_can_be() {
    // Where one ulp of z moves Φ by less than 1e-15 the plain 2e-15 of the brief holds.
    let mut worst: f64 = 0.0;
    for i in 1..100_000 {
        let p = i as f64 / 100_000.0;
        let (error, per_ulp) = round_trip(p);
        if per_ulp < 1e-15 {
            worst = worst.max(error);
        }
    }
    println!("normal_quantile round trip in (1e-5, 1 - 1e-5): {worst:.2e}");
    assert!(worst <= 2e-15);
}

#[test]
fn normal_quantile_keeps_its_relative_precision_near_the_median() {
    // Φ⁻¹(½ + q) = √(2π)·(q + πq³/3 + 7π²q⁵/30 + …): for |q| ≤ 1e-5 the first two terms are
    // exact to 1e-19, a reference for the digits that Φ(z) ≈ ½ could not resolve.
    let sqrt_2pi = Dd(2.0, 0.0).mul(pi_dd()).sqrt();
    let mut worst: f64 = 0.0;
    for i in 0..=2_000 {
        for sign in [1.0, -1.0] {
            let p = 0.5 + sign * libm::pow(10.0, -17.0 + i as f64 * 0.006);
            let q = p - 0.5;
            let reference = sqrt_2pi.mul(Dd(q, 0.0)).mul(Dd::sum(1.0, PI * q * q / 3.0));
            // The difference in double-double, so that the reference is not rounded first.
            let ulp = f64::from_bits(reference.0.abs().to_bits() + 1) - reference.0.abs();
            worst = worst.max(((normal_quantile(p) - reference.0) - reference.1).abs() / ulp);
        }
    }
    println!("normal_quantile near the median: within {worst:.2} ulp");
    assert!(worst <= 2.0, "{worst} ulp");
}

#[test]
fn normal_quantile_is_odd_where_1_minus_p_is_exact() {
    let mut checked = 0;
    for i in 1..=200_000u64 {
        // Dyadic p, and |u − ½| for a draw u: an odd multiple of 2⁻⁵³, whose complement is
        // exact.
        for p in [i as f64 / (1u64 << 19) as f64, (unit_draw(3, 0, i) - 0.5).abs()] {
            if p < 1.0 && 1.0 - (1.0 - p) == p {
                assert_eq!(normal_quantile(1.0 - p), -normal_quantile(p), "{p}");
                checked += 1;
            }
        }
    }
    assert_eq!(checked, 400_000);
}

#[test]
fn normal_quantile_takes_its_limits_and_refuses_what_is_not_a_probability() {
    assert_eq!(normal_quantile(0.5), 0.0);
    assert_eq!(normal_quantile(0.0), f64::NEG_INFINITY);
    assert_eq!(normal_quantile(1.0), f64::INFINITY);
    for p in [-0.1, 1.1, f64::NAN, f64::INFINITY] {
        assert!(normal_quantile(p).is_nan());
    }
    // The smallest positive probabilities still give finite, ordered values.
    let tiny = normal_quantile(f64::from_bits(1));
    assert!(tiny.is_finite() && tiny < normal_quantile(f64::MIN_POSITIVE) && tiny < -38.0);
}

#[test]
fn acklam_is_within_its_published_1_15e_minus_9() {
    let mut worst: f64 = 0.0;
    for i in 0..=20_000 {
        let p = libm::pow(10.0, -300.0 + i as f64 * (300.0 + libm::log10(0.5)) / 20_000.0);
        let z = normal_quantile(p);
        worst = worst.max(((acklam(p) - z) / z).abs());
    }
    println!("Acklam's approximation alone: {worst:.3e} relative");
    assert!(worst < 1.15e-9, "{worst:e}");
}

const MEDIAN: f64 = 50e-6;

fn lognormal(min: Option<f64>, max: Option<f64>) -> Distribution {
    Distribution::Lognormal { median: MEDIAN, geometric_std: 1.5, min, max }
}

/// Log-normals truncated on both sides, on one, on none, and in a far tail; and a uniform.
fn distributions() -> Vec<Distribution> {
    vec![
        lognormal(Some(20e-6), Some(150e-6)),
        lognormal(Some(20e-6), None),
        lognormal(None, Some(150e-6)),
        lognormal(None, None),
        // Beyond 6σ above the median: the upper-tail formulas carry it.
        lognormal(Some(MEDIAN * libm::pow(1.5, 6.0)), Some(MEDIAN * libm::pow(1.5, 8.0))),
        lognormal(Some(MEDIAN * libm::pow(1.5, -9.0)), Some(MEDIAN * libm::pow(1.5, -6.0))),
        Distribution::Lognormal { median: 1.0, geometric_std: 10.0, min: Some(1.0), max: None },
        Distribution::Uniform { min: 0.1, max: 0.3 },
    ]
}

/// Probabilities from 1e-12 to 1 − 1e-12, dense in both tails.
fn probabilities() -> Vec<f64> {
    let mut u: Vec<f64> = (0..=240).map(|i| libm::pow(10.0, -12.0 + i as f64 * 0.05)).filter(|&u| u < 0.5).collect();
    u.extend(u.clone().iter().map(|&u| 1.0 - u));
    u.extend((1..100).map(|i| i as f64 / 100.0));
    u
}

/// The density at `x`, for the conditioning of the round trips.
fn density(distribution: Distribution, x: f64) -> f64 {
    match distribution {
        Distribution::Uniform { min, max } => 1.0 / (max - min),
        Distribution::Lognormal { median, geometric_std, min, max } => {
            let sigma = geometric_std.ln();
            let z = |x: f64| (x / median).ln() / sigma;
            let mass = Tails::new(z(min.unwrap_or(0.0)), z(max.unwrap_or(f64::INFINITY))).mass;
            (-0.5 * z(x) * z(x)).exp() / TAU.sqrt() / (x * sigma * mass)
        }
    }
}

#[test]
fn quantile_inverts_cdf() {
    // A probability u is only resolved to ε·min(u, 1 − u) and the value x to ε·x, so the
    // errors are counted in units of ε·min(u, 1 − u) + f(x)·ε·x (f the density): what the
    // last bits of u and x are worth.
    let (mut worst_u, mut worst_x): (f64, f64) = (0.0, 0.0);
    for distribution in distributions() {
        for u in probabilities() {
            let x = distribution.quantile(u);
            let back = distribution.cdf(x);
            let unit = f64::EPSILON * (u.min(1.0 - u) + density(distribution, x) * x);
            let error = (back - u).abs() / unit;
            worst_u = worst_u.max(error);
            assert!(error < 64.0, "{distribution:?} at u = {u:e}: cdf(quantile) = {back:e}, {error:.1} units");
            let again = distribution.quantile(back);
            let error = (again - x).abs() / (unit / density(distribution, x));
            worst_x = worst_x.max(error);
            assert!(error < 64.0, "{distribution:?} at x = {x:e}: quantile(cdf) = {again:e}, {error:.1} units");
        }
    }
    println!("cdf(quantile(u)) = u to {worst_u:.1} units, quantile(cdf(x)) = x to {worst_x:.1} units");
}

#[test]
fn quantiles_stay_within_the_truncation_bounds() {
    let mut cases = distributions();
    // Bounds a rounding away from each other, and a truncation so far out that its
    // probability underflows.
    cases.push(Distribution::Lognormal { median: 1.0, geometric_std: 2.0, min: Some(1.0), max: Some(1.0 + 1e-15) });
    cases.push(Distribution::Lognormal { median: 1.0, geometric_std: 1.01, min: Some(2.0), max: None });
    cases.push(Distribution::Lognormal { median: 1.0, geometric_std: 1.01, min: None, max: Some(0.5) });
    cases.push(Distribution::Lognormal { median: 2.0, geometric_std: 1.0, min: Some(3.0), max: Some(4.0) });
    for distribution in cases {
        let (lo, hi) = match distribution {
            Distribution::Lognormal { min, max, .. } => (min.unwrap_or(0.0), max.unwrap_or(f64::INFINITY)),
            Distribution::Uniform { min, max } => (min, max),
        };
        let mut previous = lo;
        let mut us = vec![0.0, f64::from_bits(1), 1e-300, 1.0 - f64::EPSILON / 2.0, 1.0];
        us.extend((0..2_000).map(|i| unit_draw(11, stream::RADIUS, i)));
        us.sort_by(f64::total_cmp);
        for u in us {
            let x = distribution.quantile(u);
            assert!(x >= lo && x <= hi, "{distribution:?} at u = {u:e}: {x:e}");
            assert!(x >= previous, "{distribution:?} is not monotone at u = {u:e}");
            previous = x;
        }
    }
}

#[test]
fn a_single_value_and_the_ends_of_the_range() {
    let single = Distribution::Lognormal { median: 2.5e-5, geometric_std: 1.0, min: None, max: None };
    for u in [1e-300, 0.3, 0.5, 0.9] {
        assert_eq!(single.quantile(u), 2.5e-5);
    }
    assert_eq!((single.cdf(2.4e-5), single.cdf(2.5e-5)), (0.0, 1.0));
    let truncated = lognormal(Some(20e-6), Some(150e-6));
    assert_eq!((truncated.quantile(0.0), truncated.quantile(1.0)), (20e-6, 150e-6));
    assert_eq!((truncated.cdf(20e-6), truncated.cdf(150e-6)), (0.0, 1.0));
    assert_eq!((lognormal(None, None).quantile(0.0), lognormal(None, None).quantile(1.0)), (0.0, f64::INFINITY));
    // The median is the median, and the geometric standard deviation one σ of ln x.
    let free = lognormal(None, None);
    assert!((free.quantile(0.5) - MEDIAN).abs() <= 1e-15 * MEDIAN);
    assert!((free.quantile(normal_cdf(1.0)) - 1.5 * MEDIAN).abs() <= 1e-14 * MEDIAN);
    let uniform = Distribution::Uniform { min: 2.0, max: 6.0 };
    assert_eq!((uniform.quantile(0.0), uniform.quantile(0.25), uniform.quantile(1.0)), (2.0, 3.0, 6.0));
    assert_eq!((uniform.cdf(1.0), uniform.cdf(3.0), uniform.cdf(7.0)), (0.0, 0.25, 1.0));
}

#[test]
fn lognormal_draws_pass_a_ks_test_that_a_5_percent_wrong_median_fails() {
    let n = 10_000;
    for (min, max) in [(Some(20e-6), Some(150e-6)), (Some(20e-6), None), (None, None)] {
        let distribution = lognormal(min, max);
        let sample: Vec<f64> = (0..n).map(|i| distribution.quantile(unit_draw(1, stream::RADIUS, i))).collect();
        let d = ks_statistic(sample.clone(), |x| distribution.cdf(x));
        let shifted = Distribution::Lognormal { median: 1.05 * MEDIAN, geometric_std: 1.5, min, max };
        let d_shifted = ks_statistic(sample, |x| shifted.cdf(x));
        println!(
            "lognormal [{min:?}, {max:?}]: KS {d:.4}, against a 5 % larger median {d_shifted:.4}, \
             critical {:.4}",
            ks_critical(n as usize)
        );
        assert!(d < ks_critical(n as usize), "{d}");
        assert!(d_shifted > ks_critical(n as usize), "{d_shifted}");
    }
}

#[test]
fn the_quantile_is_a_smooth_function_of_the_median_and_spread() {
    // Truncation by inverse CDF: at a fixed u the value moves by a difference quotient that
    // settles as the step shrinks, as a least-squares fit needs. Rejection would jump.
    let at = |median: f64, gsd: f64| {
        Distribution::Lognormal { median, geometric_std: gsd, min: Some(20e-6), max: Some(150e-6) }.quantile(0.8)
    };
    for (h1, h2) in [(1e-4, 1e-5), (1e-5, 1e-6)] {
        let by_median = |h: f64| (at(MEDIAN * (1.0 + h), 1.5) - at(MEDIAN, 1.5)) / (MEDIAN * h);
        let by_spread = |h: f64| (at(MEDIAN, 1.5 + h) - at(MEDIAN, 1.5)) / h;
        assert!((by_median(h1) - by_median(h2)).abs() <= 1e-3 * by_median(h2).abs());
        assert!((by_spread(h1) - by_spread(h2)).abs() <= 1e-3 * by_spread(h2).abs());
    }
}

//! Each lane function against std's (glibc's) on dense grids and at its edge cases.

use super::*;

/// Distance in units in the last place between two finite or equal values: the number of
/// representable doubles between them (0 for bit-equal or both NaN, and for ±0).
fn ulps(a: f64, b: f64) -> f64 {
    if a.is_nan() && b.is_nan() || a == b {
        return 0.0;
    }
    if a.is_nan() || b.is_nan() || a.is_infinite() || b.is_infinite() {
        return f64::INFINITY;
    }
    // Map the doubles monotonically onto integers.
    let key = |x: f64| {
        let bits = x.to_bits() as i64;
        if bits < 0 { i64::MIN - bits } else { bits }
    };
    (key(a) as i128 - key(b) as i128).unsigned_abs() as f64
}

/// The largest ulp distance of `lanes` from `reference` over `xs`, and where.
fn worst(xs: &[f64], lanes: impl Fn(F64x8) -> F64x8, reference: impl Fn(f64) -> f64) -> (f64, f64) {
    let mut worst = (0.0, f64::NAN);
    for chunk in xs.chunks(LANES) {
        let mut v = F64x8::splat(chunk[0]);
        v.0[..chunk.len()].copy_from_slice(chunk);
        let got = lanes(v);
        for (i, &x) in chunk.iter().enumerate() {
            let d = ulps(got.0[i], reference(x));
            if d > worst.0 {
                worst = (d, x);
            }
        }
    }
    worst
}

/// `per_decade` log-spaced points per decade from 10^lo to 10^hi, each perturbed by a
/// pseudo-random mantissa so the grid does not sit on round numbers.
fn log_grid(lo: i32, hi: i32, per_decade: usize) -> Vec<f64> {
    let mut seed = 0x2545_f491_4f6c_dd1d_u64;
    let n = (hi - lo) as usize * per_decade;
    (0..=n)
        .map(|i| {
            seed = seed.wrapping_mul(6_364_136_223_846_793_005).wrapping_add(1_442_695_040_888_963_407);
            let jitter = (seed >> 11) as f64 / (1u64 << 53) as f64;
            10f64.powf(lo as f64 + (i as f64 + jitter) / per_decade as f64)
        })
        .collect()
}

fn linear_grid(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    (0..=n).map(|i| lo + (hi - lo) * i as f64 / n as f64).collect()
}

/// Values whose results are exact or special, and the boundaries of the branches.
fn edges() -> Vec<f64> {
    let mut v = vec![
        0.0,
        -0.0,
        f64::MIN_POSITIVE,
        f64::MIN_POSITIVE / 3.0,
        5e-324,
        1e-310,
        1.0,
        1.0 + f64::EPSILON,
        1.0 - f64::EPSILON / 2.0,
        0.5,
        2.0,
        std::f64::consts::SQRT_2,
        std::f64::consts::FRAC_1_SQRT_2,
        1.224_744_871_391_589, // √(3/2)
        1.732_050_807_568_877, // √3
        1e8,
        1e300,
        f64::MAX,
        f64::INFINITY,
    ];
    v.extend(v.clone().iter().map(|x| -x));
    v
}

#[test]
fn ln_is_within_one_ulp_of_std() {
    let mut xs = log_grid(-320, 308, 2000);
    xs.extend(linear_grid(0.5, 2.0, 200_000));
    xs.extend(edges());
    xs.push(f64::NAN);
    let (err, at) = worst(&xs, ln, f64::ln);
    assert!(err <= 1.0, "ln: {err} ulp at {at:e}");
    println!("ln: at most {err} ulp from std (at {at:e})");
    for x in [0.0, -0.0] {
        assert_eq!(ln(F64x8::splat(x)).0[0], f64::NEG_INFINITY);
    }
    assert!(ln(F64x8::splat(-1.0)).0[0].is_nan() && ln(F64x8::splat(f64::NAN)).0[0].is_nan());
    assert_eq!(ln(F64x8::splat(1.0)).0[0].to_bits(), 0);
}

#[test]
fn exp_is_within_one_ulp_of_std_and_underflows_gracefully() {
    let mut xs = linear_grid(-746.0, 710.0, 400_000);
    xs.extend(linear_grid(-1.0, 1.0, 100_000));
    xs.extend(log_grid(-300, 2, 500).iter().flat_map(|&x| [x, -x]));
    // The subnormal results, one by one near the bottom.
    xs.extend(linear_grid(-745.2, -708.0, 50_000));
    xs.extend(edges());
    xs.extend([709.78, 709.782_712_893_384, 709.8, -745.13, -745.14, -1e12, 1e12, f64::NAN]);
    let (err, at) = worst(&xs, exp, f64::exp);
    assert!(err <= 1.0, "exp: {err} ulp at {at:e}");
    println!("exp: at most {err} ulp from std (at {at:e})");
    assert_eq!(exp(F64x8::splat(-1e12)).0[0].to_bits(), 0);
    assert_eq!(exp(F64x8::splat(f64::NEG_INFINITY)).0[0].to_bits(), 0);
    assert_eq!(exp(F64x8::splat(0.0)).0[0], 1.0);
}

#[test]
fn expm1_is_within_one_ulp_of_std_over_the_arguments_of_the_phi_functions() {
    // The kernel's z = −β·h runs from −1e12 to 0; positive arguments for completeness.
    let mut xs: Vec<f64> = log_grid(-320, 12, 3000).iter().map(|x| -x).collect();
    xs.extend(log_grid(-320, 3, 2000));
    xs.extend(linear_grid(-60.0, 60.0, 400_000));
    xs.extend(linear_grid(-1.1, 1.1, 200_000));
    xs.extend(edges());
    // The branch boundaries of fdlibm: ½ln 2, 1.5 ln 2, 56 ln 2, k = 20.
    for b in [0.5, 1.5, 19.5, 20.5, 56.0, 56.5] {
        let x = b * std::f64::consts::LN_2;
        xs.extend([x, x.next_up(), x.next_down(), -x, -x.next_up(), -x.next_down()]);
    }
    xs.extend([709.78, 709.8, -1e12, f64::NAN]);
    let (err, at) = worst(&xs, expm1, f64::exp_m1);
    assert!(err <= 1.0, "expm1: {err} ulp at {at:e}");
    println!("expm1: at most {err} ulp from std (at {at:e})");
    assert_eq!(expm1(F64x8::splat(-0.0)).0[0].to_bits(), (-0.0f64).to_bits());
    assert_eq!(expm1(F64x8::splat(-1e12)).0[0], -1.0);
    assert_eq!(expm1(F64x8::splat(f64::NEG_INFINITY)).0[0], -1.0);
    assert_eq!(expm1(F64x8::splat(f64::INFINITY)).0[0], f64::INFINITY);
}

#[test]
fn pow_is_within_one_ulp_of_std_for_the_reynolds_exponent_and_others() {
    // Re from subnormal to 1e8 densely, then on to the largest f64.
    let mut xs = log_grid(-323, 8, 3000);
    xs.extend(log_grid(8, 308, 300));
    xs.extend(linear_grid(0.0, 2000.0, 200_000));
    xs.extend(linear_grid(0.7, 2.1, 100_000));
    xs.extend(edges());
    xs.push(f64::NAN);
    // Negative bases are outside the contract (std gives values for integer y).
    xs.retain(|x| x.is_nan() || *x >= 0.0);
    // The kernel's exponent on all of them, the others on every fifth (the tests run
    // unoptimised too).
    let sparse: Vec<f64> = xs.iter().copied().step_by(5).chain(edges()).filter(|x| x.is_nan() || *x >= 0.0).collect();
    for y in [0.687, 0.5, 1.0 / 3.0, 2.5, -0.3, -1.7, 1.0, 2.0, 3.0, 0.0] {
        let xs = if y == 0.687 { &xs } else { &sparse };
        let (err, at) = worst(xs, |x| pow(x, y), |x| x.powf(y));
        assert!(err <= 1.0, "pow(x, {y}): {err} ulp at {at:e}");
        println!("pow(x, {y}): at most {err} ulp from std (at {at:e})");
    }
    // Over- and underflowing results.
    for y in [300.0, -300.0, 1000.0] {
        let xs = log_grid(-3, 3, 20_000);
        let (err, at) = worst(&xs, |x| pow(x, y), |x| x.powf(y));
        assert!(err <= 1.0, "pow(x, {y}): {err} ulp at {at:e}");
    }
    assert!(pow(F64x8::splat(-2.0), 0.687).0[0].is_nan());
}

#[test]
fn the_helpers_round_and_scale_exactly() {
    let (k, biased) = round_with_biased_integer(Lanes([-2.5, -1.5, -0.5, 0.5, 1.5, 2.4, 1075.0, -1100.0]));
    assert_eq!(k.0, [-2.0, -2.0, -0.0, 0.0, 2.0, 2.0, 1075.0, -1100.0]);
    assert_eq!(biased.0, [2046, 2046, 2048, 2048, 2050, 2050, 2048 + 1075, 2048 - 1100]);
    // 2^k for every k that the functions need, including the subnormal powers.
    for k in -1074i64..=1023 {
        let got = scale(Lanes([1.0]), Bits([(k + 2048) as u64])).0[0];
        let want = if k >= -1022 { f64::from_bits(((k + 1023) as u64) << 52) } else { f64::from_bits(1 << (k + 1074)) };
        assert_eq!(got, want, "2^{k}");
    }
    assert_eq!(scale(Lanes([1.5]), Bits([2048 + 1024])).0[0], f64::INFINITY);
    assert_eq!(exponent_field(Bits([1f64.to_bits()])).0[0], 1023.0);
}

//! Deterministic random draws for particle clouds.
//!
//! A cloud's particles must come out the same on every machine, with every compiler, for any
//! thread count and in any order of evaluation. So the generator has no state: the draw of
//! particle `i` of a quantity is a pure function of `(seed, stream, i)` ([`unit_draw`]), built
//! from 64-bit integer arithmetic only. The draw is turned into a value by the inverse CDF of a
//! [`Distribution`], computed with the pure-Rust `libm` functions rather than `f64::exp` and
//! friends, which call the platform's C library and may differ in the last bit from one system
//! to the next.

use std::f64::consts::{FRAC_1_SQRT_2, FRAC_2_SQRT_PI, TAU};

/// Streams: one per drawn quantity, so adding a quantity never changes another's draws.
pub mod stream {
    /// The particle radius.
    pub const RADIUS: u64 = 1;
    /// The particle density.
    pub const DENSITY: u64 = 2;
    /// The x component of the initial position.
    pub const POSITION_X: u64 = 3;
    /// The y component of the initial position.
    pub const POSITION_Y: u64 = 4;
    /// The z component of the initial position.
    pub const POSITION_Z: u64 = 5;
    /// The x component of the initial velocity.
    pub const VELOCITY_X: u64 = 6;
    /// The y component of the initial velocity.
    pub const VELOCITY_Y: u64 = 7;
    /// The z component of the initial velocity.
    pub const VELOCITY_Z: u64 = 8;
    /// An injected parcel's radius, drawn from the injection's seed (as are those below).
    pub const INLET_RADIUS: u64 = 9;
    /// An injected parcel's density.
    pub const INLET_DENSITY: u64 = 10;
    /// The components of an injected parcel's position (in a box, or on a face).
    pub const INLET_POSITION: [u64; 3] = [11, 12, 13];
    /// The components of an injected parcel's velocity (in a box).
    pub const INLET_VELOCITY: [u64; 3] = [14, 15, 16];
}

/// The increment of splitmix64 (2⁶⁴ divided by the golden ratio, made odd).
const GAMMA: u64 = 0x9e37_79b9_7f4a_7c15;

/// The splitmix64 output function (Stafford's "Mix13" finaliser): a bijection of `u64` in which
/// every input bit affects every output bit.
fn mix(mut z: u64) -> u64 {
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

/// The midpoint of one of 2⁵² equal cells of (0, 1), chosen by the top 52 bits.
///
/// 52 and not 53 bits: the midpoints (k + ½)·2⁻⁵² are 53-bit odd multiples of 2⁻⁵³, all exact
/// doubles, the largest 1 − 2⁻⁵³. With 53 bits the midpoints in [½, 1) would need a 54th bit,
/// and the last one would round to 1.
fn to_unit(bits: u64) -> f64 {
    ((bits >> 12) as f64 + 0.5) * (1.0 / (1u64 << 52) as f64)
}

/// A uniform draw in the open interval (0, 1) for particle `index` (0-based) of `stream`: a pure
/// function of its arguments.
///
/// The key of `(seed, stream)` is output `stream` (0-based) of splitmix64 seeded with
/// `mix(seed)`; the draw is `mix(h ^ key)` with `h` output `index` of splitmix64 seeded with the
/// key, its top 52 bits mapped to the midpoint (k + ½)·2⁻⁵² of a cell, so that neither 0 nor 1
/// occurs (a quantile of 0 or 1 would be infinite). The values have 53 significant bits and a
/// spacing of 2⁻⁵², the smallest 2⁻⁵³ and the largest 1 − 2⁻⁵³.
///
/// The seed is mixed before the stream is added so that no simple relation between two seeds
/// (such as a difference of a multiple of the increment) makes their streams coincide; the
/// final keyed mix keeps two streams from being shifted copies of one splitmix64 sequence.
pub fn unit_draw(seed: u64, stream: u64, index: u64) -> f64 {
    let key = mix(mix(seed).wrapping_add(stream.wrapping_add(1).wrapping_mul(GAMMA)));
    let h = mix(key.wrapping_add(index.wrapping_add(1).wrapping_mul(GAMMA)));
    to_unit(mix(h ^ key))
}

/// The low part of 1/√2: `FRAC_1_SQRT_2 + FRAC_1_SQRT_2_LO` is 1/√2 to about 2⁻¹⁰⁶.
const FRAC_1_SQRT_2_LO: f64 = -4.833646656726457e-17;

/// Φ(z), the standard normal CDF, to about 5e-16 relative in both tails, down to the smallest
/// normal result near z = −37.5 (a subnormal result keeps only the bits it has).
///
/// Φ(z) = erfc(−z/√2)/2, erfc of the lower tail so that a small Φ keeps its relative precision.
/// The argument x = −z/√2 cannot be exact, and erfc's relative slope there is about 2x: the
/// rounding of x alone would cost 2x²·2⁻⁵³ relative, 1.5e-13 at z = −37. So the exact remainder
/// of x (from a fused multiply-add and the low part of 1/√2) is carried and applied to first
/// order, erfc(x + δ) ≈ erfc(x)·(1 − rδ) with r = −erfc′(x)/erfc(x).
pub fn normal_cdf(z: f64) -> f64 {
    let x = -z * FRAC_1_SQRT_2;
    let erfc = libm::erfc(x);
    if !x.is_finite() || erfc == 0.0 {
        return 0.5 * erfc;
    }
    let delta = libm::fma(-z, FRAC_1_SQRT_2, -x) + -z * FRAC_1_SQRT_2_LO;
    // Beyond x = 26 both e^(−x²) and erfc(x) approach the subnormals, so the ratio is taken
    // from the asymptotic series instead; r·δ needs only a few digits.
    let r = if x < 26.0 {
        FRAC_2_SQRT_PI * libm::exp(-x * x) / erfc
    } else {
        let w = 1.0 / (2.0 * x * x);
        2.0 * x / (1.0 - w + 3.0 * w * w)
    };
    0.5 * erfc * (1.0 - r * delta)
}

/// Φ(z) − ½ = erf(z/√2)/2, to the relative precision of erf however small z is. The remainder of
/// z/√2 is carried as in [`normal_cdf`]: here it is worth up to one ulp.
fn cdf_above_half(z: f64) -> f64 {
    let x = z * FRAC_1_SQRT_2;
    let delta = libm::fma(z, FRAC_1_SQRT_2, -x) + z * FRAC_1_SQRT_2_LO;
    0.5 * (libm::erf(x) + FRAC_2_SQRT_PI * libm::exp(-x * x) * delta)
}

/// Evaluates a polynomial with coefficients from the highest power down.
fn horner(coefficients: &[f64], x: f64) -> f64 {
    coefficients.iter().fold(0.0, |acc, &c| acc * x + c)
}

/// Acklam's rational approximation of Φ⁻¹(p) for p in (0, ½], relative error below 1.15e-9.
fn acklam(p: f64) -> f64 {
    const A: [f64; 6] = [
        -3.969683028665376e+01,
        2.209460984245205e+02,
        -2.759285104469687e+02,
        1.38357751867269e+02,
        -3.066479806614716e+01,
        2.506628277459239e+00,
    ];
    const B: [f64; 6] = [
        -5.447609879822406e+01,
        1.615858368580409e+02,
        -1.556989798598866e+02,
        6.680131188771972e+01,
        -1.328068155288572e+01,
        1.0,
    ];
    const C: [f64; 6] = [
        -7.784894002430293e-03,
        -3.223964580411365e-01,
        -2.400758277161838e+00,
        -2.549732539343734e+00,
        4.374664141464968e+00,
        2.938163982698783e+00,
    ];
    const D: [f64; 5] =
        [7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00, 3.754408661907416e+00, 1.0];
    if p < 0.02425 {
        let q = libm::sqrt(-2.0 * libm::log(p));
        horner(&C, q) / horner(&D, q)
    } else {
        let q = p - 0.5;
        let r = q * q;
        q * horner(&A, r) / horner(&B, r)
    }
}

/// Φ⁻¹(p) for p in (0, ½].
fn lower_quantile(p: f64) -> f64 {
    let z = acklam(p);
    // One Halley step on Φ(z) − p triples the 1e-9 digits of Acklam's approximation, so the
    // result is as good as the residual. Near the median Φ(z) − p is taken as erf(z/√2)/2 −
    // (p − ½), both good to their last bit however small, where Φ(z) itself, close to ½, would
    // leave z only its absolute precision; the two are equally good at p = ¼. The residual e is
    // divided by φ(z) as (e/p)·√(2π)·exp(ln p + z²/2): e^(z²/2) alone overflows for subnormal p.
    let e = if p < 0.25 { normal_cdf(z) - p } else { cdf_above_half(z) - (p - 0.5) };
    let u = e / p * libm::sqrt(TAU) * libm::exp(libm::log(p) + 0.5 * z * z);
    z - u / (1.0 + 0.5 * z * u)
}

/// Φ⁻¹(p), the standard normal quantile, for p in (0, 1), to full precision: within 0.6 units in
/// the last place of the result in the tails and 2 near the median, where the ≤ 1 ulp of
/// `libm::erf` is what remains (Acklam's approximation, refined by one Halley step on
/// [`normal_cdf`], or on erf near the median).
///
/// Above ½ it is −Φ⁻¹(1 − p), so the upper tail is computed from the small 1 − p (exact for
/// p ≥ ½) and Φ⁻¹(1 − p) = −Φ⁻¹(p) holds exactly whenever 1 − p is exact. It is −∞ at 0, +∞ at
/// 1 and NaN outside [0, 1].
pub fn normal_quantile(p: f64) -> f64 {
    if p > 0.0 && p <= 0.5 {
        lower_quantile(p)
    } else if p > 0.5 && p < 1.0 {
        -lower_quantile(1.0 - p)
    } else if p == 0.0 {
        f64::NEG_INFINITY
    } else if p == 1.0 {
        f64::INFINITY
    } else {
        f64::NAN
    }
}

/// A distribution of a positive quantity.
///
/// The parameters are not checked here (that is for the scene's checks, which can say where):
/// the log-normal needs a finite `median > 0`, `geometric_std ≥ 1` and `0 ≤ min < max` where
/// given, the uniform finite `min ≤ max`. Invalid ones give NaN or a bound, never a panic.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Distribution {
    /// Log-normal with median `median` and geometric standard deviation `geometric_std` (≥ 1; ln
    /// of it is σ of ln x), optionally truncated to [min, max] (either may be absent).
    Lognormal {
        /// The median, e^μ.
        median: f64,
        /// The geometric standard deviation e^σ (1 for a single value).
        geometric_std: f64,
        /// The lower truncation bound, if any.
        min: Option<f64>,
        /// The upper truncation bound, if any.
        max: Option<f64>,
    },
    /// Uniform on [min, max].
    Uniform {
        /// The lower end.
        min: f64,
        /// The upper end.
        max: f64,
    },
}

/// The standard normal probabilities of a truncation interval [za, zb], each kept where it is
/// small so that a far tail keeps its relative precision.
struct Tails {
    /// Φ(za): the probability below the interval.
    below: f64,
    /// 1 − Φ(zb): the probability above the interval.
    above: f64,
    /// Φ(zb) − Φ(za): the probability of the interval.
    mass: f64,
}

impl Tails {
    fn new(za: f64, zb: f64) -> Self {
        let (below, above) = (normal_cdf(za), normal_cdf(-zb));
        // Subtract the two small tail probabilities on the side the interval lies on; across
        // the middle both are at most ½ and 1 − below − above cancels nothing.
        let mass = if zb <= 0.0 {
            normal_cdf(zb) - below
        } else if za >= 0.0 {
            normal_cdf(-za) - above
        } else {
            1.0 - below - above
        };
        Tails { below, above, mass }
    }
}

/// `x` moved into [lo, hi]; a NaN stays NaN (`f64::clamp` would panic on a NaN bound).
fn clamp(x: f64, lo: f64, hi: f64) -> f64 {
    if x < lo {
        lo
    } else if x > hi {
        hi
    } else {
        x
    }
}

impl Distribution {
    /// The value at cumulative probability `u` in (0,1): the inverse CDF (of the truncated
    /// distribution when truncated). At 0 and 1 it is the end of the range (0 and +∞ for an
    /// untruncated log-normal).
    ///
    /// Truncation by inverse CDF, not by rejection: u maps into [F(min), F(max)], so the value
    /// is a smooth function of the parameters at a fixed u (a least-squares fit of
    /// median/spread then sees a smooth objective).
    ///
    /// The log-normal value is median·exp(σ·z) with z = Φ⁻¹(Φ(za) + u·(Φ(zb) − Φ(za))), where
    /// za, zb are the truncation bounds in z = ln(x/median)/σ; in the upper half z is taken as
    /// −Φ⁻¹((1 − Φ(zb)) + (1 − u)·(Φ(zb) − Φ(za))), so a small upper-tail probability keeps its
    /// digits. The result is clamped into [min, max] against rounding. Where the truncation
    /// interval lies so far out in a tail that its probability underflows (beyond about 38σ), the
    /// value is the bound nearer the median.
    pub fn quantile(&self, u: f64) -> f64 {
        match *self {
            Distribution::Uniform { min, max } => clamp(min + u * (max - min), min, max),
            Distribution::Lognormal { median, geometric_std, min, max } => {
                let (lo, hi) = (min.unwrap_or(0.0), max.unwrap_or(f64::INFINITY));
                let sigma = libm::log(geometric_std);
                if sigma == 0.0 {
                    return clamp(median, lo, hi);
                }
                let z_of = |x: f64| libm::log(x / median) / sigma;
                let (za, zb) = (z_of(lo), z_of(hi));
                let tails = Tails::new(za, zb);
                if tails.mass <= 0.0 {
                    return if za > 0.0 { lo } else { hi };
                }
                let p = tails.below + u * tails.mass;
                let z =
                    if p <= 0.5 { normal_quantile(p) } else { -normal_quantile(tails.above + (1.0 - u) * tails.mass) };
                clamp(median * libm::exp(sigma * z), lo, hi)
            }
        }
    }

    /// The CDF at `x` (of the truncated distribution when truncated), for tests and docs.
    ///
    /// Below the median (z ≤ 0) it is computed from the lower tail probabilities, above it as 1
    /// minus the upper ones, so that it is precise near whichever end of [0, 1] it approaches.
    pub fn cdf(&self, x: f64) -> f64 {
        match *self {
            Distribution::Uniform { min, max } => {
                if x < min {
                    0.0
                } else if x >= max {
                    1.0
                } else {
                    (x - min) / (max - min)
                }
            }
            Distribution::Lognormal { median, geometric_std, min, max } => {
                let (lo, hi) = (min.unwrap_or(0.0), max.unwrap_or(f64::INFINITY));
                let sigma = libm::log(geometric_std);
                let z_of = |x: f64| libm::log(x / median) / sigma;
                let (za, zb) = (z_of(lo), z_of(hi));
                let tails = if sigma == 0.0 { None } else { Some(Tails::new(za, zb)) };
                let tails = match tails {
                    Some(tails) if tails.mass > 0.0 => tails,
                    // A single value (σ = 0, or a truncation beyond reach): a step there.
                    _ => {
                        let at = if sigma == 0.0 { clamp(median, lo, hi) } else { self.quantile(0.5) };
                        return if x < at { 0.0 } else { 1.0 };
                    }
                };
                if x <= lo {
                    return 0.0;
                }
                if x >= hi {
                    return 1.0;
                }
                let z = z_of(x);
                let f = if z <= 0.0 {
                    (normal_cdf(z) - tails.below) / tails.mass
                } else {
                    1.0 - (normal_cdf(-z) - tails.above) / tails.mass
                };
                clamp(f, 0.0, 1.0)
            }
        }
    }
}

#[cfg(test)]
mod tests;

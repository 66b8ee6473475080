//! Lane-wise elementary functions for [`super::batch`]: ln, exp, expm1 and pow of N lanes at a
//! time.
//!
//! [`Lanes<N>`] is a plain array with `#[inline(always)]` element-wise operators; the functions
//! are written once over it, branch-free: every branch of the scalar algorithm is computed and a
//! [`Mask`] selects between them. So a loop that calls them has no control flow, and LLVM
//! vectorises it for whatever target features the function it is inlined into has: the batch
//! kernel calls them one lane at a time (N = 1) inside loops over a group of particles; the
//! adaptive kernel ([`super::batch`]'s `rosenbrock`) calls `expm1` and `pow` on its whole group
//! at once; the tests evaluate eight values at once (N = 8, `F64x8`), also with `ln` and `exp`,
//! which only they use. No intrinsics and only +, −, ×, ÷, sqrt, comparisons and bit operations (never `mul_add`): without fast-math LLVM does not
//! contract a product and a sum, so the rounding of every operation is fixed by the source and
//! SSE2, AVX2 and AVX-512 code give the same bits.
//!
//! The kernels transcribe the fdlibm algorithms (FreeBSD msun via musl, as the `libm` crate has
//! them) with their Cody–Waite reductions and minimax polynomials. What fdlibm does with
//! integers (a rounded multiple of ln 2, an exponent field) is done with the 1.5·2⁵² shift trick
//! and unsigned bit arithmetic, which every x86-64 vector unit has. All are within 1 ulp of std's
//! (glibc's, correctly rounded nearly everywhere) on the grids of the tests.

// The polynomial and splitting constants are fdlibm's decimal literals, verbatim (with their
// hexadecimal bits in comments where fdlibm gives them), so that they can be checked against
// the source; they carry more digits than an f64 holds, as fdlibm's do.
#![allow(clippy::excessive_precision)]

use std::ops::{Add, BitAnd, BitOr, Div, Mul, Neg, Not, Shl, Shr, Sub};

/// The lane count of `F64x8` (the tests' width).
#[cfg(test)]
pub const LANES: usize = 8;

/// N `f64` lanes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Lanes<const N: usize>(pub [f64; N]);

/// Eight `f64` lanes.
#[cfg(test)]
pub type F64x8 = Lanes<LANES>;

/// N `u64` lanes: bit patterns and integers of the kernels.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Bits<const N: usize>(pub [u64; N]);

/// N lanes of a condition.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Mask<const N: usize>(pub [bool; N]);

/// `[f(0), …, f(N − 1)]` as an explicit loop (fully unrolled for small N).
macro_rules! each {
    ($n:expr, $zero:expr, |$i:ident| $e:expr) => {{
        let mut out = [$zero; $n];
        let mut $i = 0;
        while $i < $n {
            out[$i] = $e;
            $i += 1;
        }
        out
    }};
}

macro_rules! float_op {
    ($trait:ident, $method:ident, $op:tt) => {
        impl<const N: usize> $trait for Lanes<N> {
            type Output = Lanes<N>;
            #[inline(always)]
            fn $method(self, rhs: Lanes<N>) -> Lanes<N> {
                Lanes(each!(N, 0.0, |i| self.0[i] $op rhs.0[i]))
            }
        }
        impl<const N: usize> $trait<f64> for Lanes<N> {
            type Output = Lanes<N>;
            #[inline(always)]
            fn $method(self, rhs: f64) -> Lanes<N> {
                Lanes(each!(N, 0.0, |i| self.0[i] $op rhs))
            }
        }
        impl<const N: usize> $trait<Lanes<N>> for f64 {
            type Output = Lanes<N>;
            #[inline(always)]
            fn $method(self, rhs: Lanes<N>) -> Lanes<N> {
                Lanes(each!(N, 0.0, |i| self $op rhs.0[i]))
            }
        }
    };
}

float_op!(Add, add, +);
float_op!(Sub, sub, -);
float_op!(Mul, mul, *);
float_op!(Div, div, /);

impl<const N: usize> Neg for Lanes<N> {
    type Output = Lanes<N>;
    #[inline(always)]
    fn neg(self) -> Lanes<N> {
        Lanes(each!(N, 0.0, |i| -self.0[i]))
    }
}

macro_rules! bits_op {
    ($trait:ident, $method:ident, |$a:ident, $b:ident| $e:expr) => {
        impl<const N: usize> $trait for Bits<N> {
            type Output = Bits<N>;
            #[inline(always)]
            fn $method(self, rhs: Bits<N>) -> Bits<N> {
                Bits(each!(N, 0, |i| {
                    let ($a, $b) = (self.0[i], rhs.0[i]);
                    $e
                }))
            }
        }
        impl<const N: usize> $trait<u64> for Bits<N> {
            type Output = Bits<N>;
            #[inline(always)]
            fn $method(self, rhs: u64) -> Bits<N> {
                Bits(each!(N, 0, |i| {
                    let ($a, $b) = (self.0[i], rhs);
                    $e
                }))
            }
        }
    };
}

bits_op!(Add, add, |a, b| a.wrapping_add(b));
bits_op!(Sub, sub, |a, b| a.wrapping_sub(b));
bits_op!(BitAnd, bitand, |a, b| a & b);
bits_op!(BitOr, bitor, |a, b| a | b);

impl<const N: usize> Shl<u32> for Bits<N> {
    type Output = Bits<N>;
    #[inline(always)]
    fn shl(self, n: u32) -> Bits<N> {
        Bits(each!(N, 0, |i| self.0[i] << n))
    }
}

impl<const N: usize> Shr<u32> for Bits<N> {
    type Output = Bits<N>;
    #[inline(always)]
    fn shr(self, n: u32) -> Bits<N> {
        Bits(each!(N, 0, |i| self.0[i] >> n))
    }
}

impl<const N: usize> BitAnd for Mask<N> {
    type Output = Mask<N>;
    #[inline(always)]
    fn bitand(self, rhs: Mask<N>) -> Mask<N> {
        Mask(each!(N, false, |i| self.0[i] & rhs.0[i]))
    }
}

impl<const N: usize> BitOr for Mask<N> {
    type Output = Mask<N>;
    #[inline(always)]
    fn bitor(self, rhs: Mask<N>) -> Mask<N> {
        Mask(each!(N, false, |i| self.0[i] | rhs.0[i]))
    }
}

impl<const N: usize> Not for Mask<N> {
    type Output = Mask<N>;
    #[inline(always)]
    fn not(self) -> Mask<N> {
        Mask(each!(N, false, |i| !self.0[i]))
    }
}

macro_rules! compare {
    ($name:ident, $op:tt, $doc:literal) => {
        #[doc = $doc]
        #[inline(always)]
        pub fn $name(self, rhs: f64) -> Mask<N> {
            Mask(each!(N, false, |i| self.0[i] $op rhs))
        }
    };
}

impl<const N: usize> Lanes<N> {
    /// Every lane `x`.
    #[inline(always)]
    pub const fn splat(x: f64) -> Self {
        Lanes([x; N])
    }

    /// |x| of every lane.
    #[inline(always)]
    pub fn abs(self) -> Self {
        Lanes(each!(N, 0.0, |i| self.0[i].abs()))
    }

    /// The bit patterns.
    #[inline(always)]
    pub fn to_bits(self) -> Bits<N> {
        Bits(each!(N, 0, |i| self.0[i].to_bits()))
    }

    /// The lanes with bit patterns `bits`.
    #[inline(always)]
    pub fn from_bits(bits: Bits<N>) -> Self {
        Lanes(each!(N, 0.0, |i| f64::from_bits(bits.0[i])))
    }

    compare!(lt, <, "Lanes below `rhs` (false for NaN).");
    compare!(le, <=, "Lanes at or below `rhs` (false for NaN).");
    compare!(gt, >, "Lanes above `rhs` (false for NaN).");
    compare!(ge, >=, "Lanes at or above `rhs` (false for NaN).");
    compare!(eq, ==, "Lanes equal to `rhs` (false for NaN; −0 equals +0).");

    /// NaN lanes.
    #[inline(always)]
    pub fn is_nan(self) -> Mask<N> {
        Mask(each!(N, false, |i| self.0[i].is_nan()))
    }

    /// Every lane with its low 32 bits cleared: at most 21 significant bits, so that its products
    /// with another such value are exact (fdlibm's `SET_LOW_WORD(x, 0)`).
    #[inline(always)]
    pub fn high_part(self) -> Self {
        Lanes::from_bits(self.to_bits() & 0xffff_ffff_0000_0000)
    }
}

impl<const N: usize> Mask<N> {
    /// `a` in the set lanes, `b` in the others (both computed: a select, not a branch).
    #[inline(always)]
    pub fn select(self, a: Lanes<N>, b: Lanes<N>) -> Lanes<N> {
        Lanes(each!(N, 0.0, |i| if self.0[i] { a.0[i] } else { b.0[i] }))
    }

    /// `a` in the set lanes, `b` in the others, with constants.
    #[inline(always)]
    pub fn pick(self, a: f64, b: f64) -> Lanes<N> {
        self.select(Lanes::splat(a), Lanes::splat(b))
    }

    /// `a` in the set lanes, `b` in the others, for bit patterns.
    #[inline(always)]
    pub fn select_bits(self, a: u64, b: u64) -> Bits<N> {
        Bits(each!(N, 0, |i| if self.0[i] { a } else { b }))
    }
}

/// 1.5·2⁵²: adding it to |x| < 2⁵¹ rounds x to the nearest integer (ties to even) and leaves that
/// integer, two's complement, in the low mantissa bits.
const SHIFT: f64 = 6_755_399_441_055_744.0;
/// 2⁵²: `from_bits(bits(2⁵²) + e) − 2⁵²` is the small unsigned integer e as an `f64`.
const TWO52: f64 = 4_503_599_627_370_496.0;

/// `round(x)` for |x| < 2⁵¹, as an `f64` and as the integer k biased by 2048 (k + 2048, for
/// [`scale`]).
#[inline(always)]
fn round_with_biased_integer<const N: usize>(x: Lanes<N>) -> (Lanes<N>, Bits<N>) {
    let shifted = x + SHIFT;
    (shifted - SHIFT, shifted.to_bits() - (SHIFT.to_bits() - 2048))
}

/// `y·2^k` for k + 2048 = `k_biased`, k ∈ [−1100, 1100], rounded once.
///
/// Two multiplications by 2^⌊k/2⌋ and 2^(k − ⌊k/2⌋), both normal powers of two: the first is
/// exact for y in [0.5, 4), the second rounds once, also into the subnormal range and to
/// infinity (fdlibm's `scalbn`, without its branches).
#[inline(always)]
fn scale<const N: usize>(y: Lanes<N>, k_biased: Bits<N>) -> Lanes<N> {
    let half = k_biased >> 1; // ⌊k/2⌋ + 1024
    let first = Lanes::from_bits((half - 1) << 52);
    let second = Lanes::from_bits((k_biased - half - 1) << 52);
    y * first * second
}

/// The biased exponent field of each lane of `bits` as an `f64` (0 to 2047).
#[inline(always)]
fn exponent_field<const N: usize>(bits: Bits<N>) -> Lanes<N> {
    Lanes::from_bits(((bits >> 52) & 0x7ff) + TWO52.to_bits()) - TWO52
}

const LN2_HI: f64 = 6.931_471_803_691_238_164_90e-1; // 0x3fe62e42 fee00000
const LN2_LO: f64 = 1.908_214_929_270_587_700_02e-10; // 0x3dea39ef 35793c76
const INV_LN2: f64 = std::f64::consts::LOG2_E; // 0x3ff71547 652b82fe, fdlibm's invln2

/// 2⁵⁴, to bring a subnormal into the normal range.
#[cfg(test)]
const TWO54: f64 = 18_014_398_509_481_984.0;

/// The natural logarithm (fdlibm `e_log.c` in musl's branch-free form), under 1 ulp.
///
/// ln(0) = −∞, ln(x < 0) = NaN, ln(+∞) = +∞, NaN stays NaN; subnormals are scaled by 2⁵⁴ first.
#[cfg(test)]
#[inline(always)]
pub fn ln<const N: usize>(x: Lanes<N>) -> Lanes<N> {
    const LG1: f64 = 6.666_666_666_666_735_130e-1;
    const LG2: f64 = 3.999_999_999_940_941_908e-1;
    const LG3: f64 = 2.857_142_874_366_239_149e-1;
    const LG4: f64 = 2.222_219_843_214_978_396e-1;
    const LG5: f64 = 1.818_357_216_161_805_012e-1;
    const LG6: f64 = 1.531_383_769_920_937_332e-1;
    const LG7: f64 = 1.479_819_860_511_658_591e-1;
    let subnormal = x.lt(f64::MIN_POSITIVE);
    let bits = subnormal.select(x * TWO54, x).to_bits();
    // Reduce into [√2/2, √2): add the offset that carries the exponent up at √2, take the
    // exponent, and put the mantissa back under the exponent of √2/2.
    let hx = (bits >> 32) + (0x3ff0_0000 - 0x3fe6_a09e);
    let k = exponent_field(hx << 32) - subnormal.pick(1023.0 + 54.0, 1023.0);
    let high = (hx & 0x000f_ffff) + 0x3fe6_a09e;
    let f = Lanes::from_bits((high << 32) | (bits & 0xffff_ffff)) - 1.0;
    let hfsq = 0.5 * f * f;
    let s = f / (2.0 + f);
    let z = s * s;
    let w = z * z;
    let t1 = w * (LG2 + w * (LG4 + w * LG6));
    let t2 = z * (LG1 + w * (LG3 + w * (LG5 + w * LG7)));
    let r = t2 + t1;
    let result = s * (hfsq + r) + k * LN2_LO - hfsq + f + k * LN2_HI;
    let result = x.eq(f64::INFINITY).select(x, result);
    let result = x.eq(0.0).select(Lanes::splat(f64::NEG_INFINITY), result);
    // Negative and NaN lanes: NaN.
    x.ge(0.0).select(result, Lanes::splat(f64::NAN))
}

const P1: f64 = 1.666_666_666_666_660_190_37e-1;
const P2: f64 = -2.777_777_777_701_559_338_42e-3;
const P3: f64 = 6.613_756_321_437_934_361_17e-5;
const P4: f64 = -1.653_390_220_546_525_153_90e-6;
const P5: f64 = 4.138_136_797_057_238_460_39e-8;

/// eˣ (fdlibm `e_exp.c`), under 1 ulp: x = k·ln 2 + r with |r| ≤ ½ln 2, eʳ from a degree-5
/// rational form, then scaled by 2ᵏ.
///
/// Overflows to +∞ above 709.78, underflows gracefully through the subnormals to 0 below
/// −745.13; exp(−∞) = 0, exp(+∞) = +∞, NaN stays NaN.
#[cfg(test)]
#[inline(always)]
pub fn exp<const N: usize>(x: Lanes<N>) -> Lanes<N> {
    // Beyond these the result is ∞ or 0 anyway; clamping keeps k in range (NaN passes).
    let clamped = x.gt(710.0).select(Lanes::splat(710.0), x);
    let clamped = clamped.lt(-746.0).select(Lanes::splat(-746.0), clamped);
    let (k, k_biased) = round_with_biased_integer(clamped * INV_LN2);
    let hi = clamped - k * LN2_HI; // k·LN2_HI is exact: LN2_HI has 32 trailing zero bits
    let lo = k * LN2_LO;
    let r = hi - lo;
    let rr = r * r;
    let c = r - rr * (P1 + rr * (P2 + rr * (P3 + rr * (P4 + rr * P5))));
    let y = 1.0 + (r * c / (2.0 - c) - lo + hi);
    scale(y, k_biased)
}

/// eˣ − 1 (fdlibm `s_expm1.c`), under 1 ulp, accurate for tiny x.
///
/// −1 below about −38.8 (exactly −1.0 once eˣ is below half an ulp of 1), +∞ above 709.78, NaN
/// stays NaN, −0 stays −0.
#[inline(always)]
pub fn expm1<const N: usize>(x: Lanes<N>) -> Lanes<N> {
    const Q1: f64 = -3.333_333_333_333_313_164_28e-2;
    const Q2: f64 = 1.587_301_587_254_814_601_65e-3;
    const Q3: f64 = -7.936_507_578_674_879_424_73e-5;
    const Q4: f64 = 4.008_217_827_329_362_395_52e-6;
    const Q5: f64 = -2.010_992_181_836_243_713_26e-7;
    // Below −50, eˣ < 2⁻⁷² and the result rounds to −1 on every path; above 710 it overflows.
    let clamped = x.gt(710.0).select(Lanes::splat(710.0), x);
    let clamped = clamped.lt(-50.0).select(Lanes::splat(-50.0), clamped);
    // fdlibm takes k = 0 for |x| ≤ ½ln 2 and k = round(x/ln 2) beyond: the same k, but for ties.
    let (k, k_biased) = round_with_biased_integer(clamped * INV_LN2);
    let hi = clamped - k * LN2_HI;
    let lo = k * LN2_LO;
    let r = hi - lo;
    let c = (hi - r) - lo;
    let hfx = 0.5 * r;
    let hxs = r * hfx;
    let r1 = 1.0 + hxs * (Q1 + hxs * (Q2 + hxs * (Q3 + hxs * (Q4 + hxs * Q5))));
    let t = 3.0 - r1 * hfx;
    let e = hxs * ((r1 - t) / (6.0 - r * t));
    // k = 0: c = 0 and no scaling.
    let k_zero = r - (r * e - hxs);
    let e = r * (e - c) - c;
    let e = e - hxs;
    let k_minus_one = 0.5 * (r - e) - 0.5;
    let k_one = r.lt(-0.25).select(-2.0 * (e - (r + 0.5)), 1.0 + 2.0 * (r - e));
    // |k| large: 2ᵏ·(r − e + 1) − 1 (k > 56: the −1 is below an ulp; k < 0: the scaling
    // cannot lose the −1). 2ᵏ via `scale` also covers k = 1024.
    let far = scale(r - e + 1.0, k_biased) - 1.0;
    // 2 ≤ k ≤ 56: 2ᵏ·(r − e + 1 − 2⁻ᵏ), with the 2⁻ᵏ added where it loses least.
    let two_pk = Lanes::from_bits((k_biased - (2048 - 1023)) << 52);
    let two_mk = Lanes::from_bits((Bits([2048 + 1023; N]) - k_biased) << 52);
    let near = k.lt(20.0).select((r - e + (1.0 - two_mk)) * two_pk, (r - (e + two_mk) + 1.0) * two_pk);
    let result = (k.ge(2.0) & k.le(56.0)).select(near, far);
    let result = k.eq(1.0).select(k_one, result);
    let result = k.eq(-1.0).select(k_minus_one, result);
    let result = k.eq(0.0).select(k_zero, result);
    x.is_nan().select(x, result)
}

/// xʸ for x ≥ 0 and a finite exponent |y| < 2³¹ (fdlibm `e_pow.c`, main path), under 1 ulp:
/// [`pow_finish`] of [`log2_pieces`].
///
/// log₂x is formed in extra precision (a 21-bit head and a tail), multiplied by y in two pieces
/// and 2^(y·log₂x) evaluated with the carried tail: a plain exp(y·ln x) would lose
/// |y·ln x|·ε, 6 ulp at x = 10⁸ and y = 0.687.
///
/// pow(0, y > 0) = 0, pow(0, y < 0) = +∞, pow(+∞, y) = +∞ or 0, pow(x, 0) = 1, pow(1, y) = 1;
/// negative x and NaN give NaN. Results beyond the `f64` range are +∞ or 0.
#[inline(always)]
pub fn pow<const N: usize>(x: Lanes<N>, y: f64) -> Lanes<N> {
    let (t1, t2) = log2_pieces(x);
    pow_finish(x, y, t1, t2)
}

/// The first half of [`pow`]: log₂x = t1 + t2 for x > 0, t1 with 21 significant bits, t2 the
/// tail (fdlibm's reduction around 1 or 1.5 and its rational approximation). Other lanes give
/// finite garbage that [`pow_finish`] replaces.
///
/// Split from [`pow_finish`] so that a kernel can run each half as its own loop over many lanes:
/// each is a long serial chain, and shorter loop bodies overlap better in the core.
#[inline(always)]
pub fn log2_pieces<const N: usize>(x: Lanes<N>) -> (Lanes<N>, Lanes<N>) {
    const DP_H1: f64 = 5.849_624_872_207_641_601_56e-1; // 0x3fe2b803 40000000
    const DP_L1: f64 = 1.350_039_202_129_748_971_28e-8; // 0x3E4CFDEB 43CFD006
    const TWO53: f64 = 9_007_199_254_740_992.0;
    const L1: f64 = 5.999_999_999_999_946_487_25e-1;
    const L2: f64 = 4.285_714_285_785_501_842_52e-1;
    const L3: f64 = 3.333_333_298_183_774_329_18e-1;
    const L4: f64 = 2.727_281_238_085_340_064_89e-1;
    const L5: f64 = 2.306_607_457_755_617_540_67e-1;
    const L6: f64 = 2.069_750_178_003_384_177_84e-1;
    const CP: f64 = 9.617_966_939_259_755_543_29e-1; // 2/(3 ln 2)
    const CP_H: f64 = 9.617_967_009_544_372_558_59e-1; // (float)cp
    const CP_L: f64 = -7.028_461_650_952_758_265_16e-9; // tail of cp_h

    let subnormal = x.lt(f64::MIN_POSITIVE);
    let bits = subnormal.select(x * TWO53, x).to_bits();
    // x = 2ⁿ·m with m in [1, 2); then m in [1, √(3/2)) is taken around 1, [√(3/2), √3) around
    // 1.5, and [√3, 2) as m/2 around 1 with n + 1.
    let m = Lanes::from_bits((bits & 0x000f_ffff_ffff_ffff) | 0x3ff0_0000_0000_0000);
    let around_one = m.lt(f64::from_bits(0x3ff3_988f_0000_0000));
    let upper = m.ge(f64::from_bits(0x3ffb_b67a_0000_0000));
    let around_one_half = !(around_one | upper);
    let n = exponent_field(bits) - subnormal.pick(1023.0 + 53.0, 1023.0) + upper.pick(1.0, 0.0);
    let ax = upper.select(m * 0.5, m);
    let bp = around_one_half.pick(1.5, 1.0);
    let dp_h = around_one_half.pick(DP_H1, 0.0);
    let dp_l = around_one_half.pick(DP_L1, 0.0);

    // ss = s_h + s_l = (ax − bp)/(ax + bp).
    let u = ax - bp;
    let v = 1.0 / (ax + bp);
    let ss = u * v;
    let s_h = ss.high_part();
    // t_h = the high part of ax + bp, from the bits of ax.
    let ix = ax.to_bits() >> 32;
    let t_h =
        Lanes::from_bits((((ix >> 1) | 0x2000_0000) + 0x0008_0000 + around_one_half.select_bits(1 << 18, 0)) << 32);
    let t_l = ax - (t_h - bp);
    let s_l = v * ((u - s_h * t_h) - s_h * t_l);
    // log(ax) in pieces.
    let s2 = ss * ss;
    let r = s2 * s2 * (L1 + s2 * (L2 + s2 * (L3 + s2 * (L4 + s2 * (L5 + s2 * L6)))));
    let r = r + s_l * (s_h + ss);
    let s2 = s_h * s_h;
    let t_h = (3.0 + s2 + r).high_part();
    let t_l = r - ((t_h - 3.0) - s2);
    // u + v = ss·(1 + …).
    let u = s_h * t_h;
    let v = s_l * t_h + t_l * ss;
    // 2/(3 ln 2)·(ss + …).
    let p_h = (u + v).high_part();
    let p_l = v - (p_h - u);
    let z_h = CP_H * p_h;
    let z_l = CP_L * p_h + p_l * CP + dp_l;
    // log₂(ax) = n + dp_h + z_h + z_l = t1 + t2.
    let t1 = (((z_h + z_l) + dp_h) + n).high_part();
    let t2 = z_l - (((t1 - n) - dp_h) - z_h);
    (t1, t2)
}

/// The second half of [`pow`]: xʸ = 2^(y·(t1 + t2)) from [`log2_pieces`] of `x`, with the
/// special bases and the over- and underflows.
#[inline(always)]
pub fn pow_finish<const N: usize>(x: Lanes<N>, y: f64, t1: Lanes<N>, t2: Lanes<N>) -> Lanes<N> {
    const LG2: f64 = std::f64::consts::LN_2; // 0x3fe62e42 fefa39ef, fdlibm's lg2
    const LG2_H: f64 = 6.931_471_824_645_996_093_75e-1; // 0x3fe62e43 00000000
    const LG2_L: f64 = -1.904_654_299_957_768_045_25e-9; // 0xbe205c61 0ca86c39
    const OVT: f64 = 8.008_566_259_537_294_437_2e-17; // −(1024 − log2(ovfl + .5ulp))

    // y·log₂x = p_h + p_l, with y split so that y1·t1 is exact.
    let y1 = f64::from_bits(y.to_bits() & 0xffff_ffff_0000_0000);
    let p_l = (y - y1) * t1 + y * t2;
    let p_h = y1 * t1;
    let z = p_l + p_h;
    let overflow = z.gt(1024.0) | (z.eq(1024.0) & Mask(each!(N, false, |i| p_l.0[i] + OVT > z.0[i] - p_h.0[i])));
    let underflow = z.lt(-1075.0) | (z.eq(-1075.0) & Mask(each!(N, false, |i| p_l.0[i] <= z.0[i] - p_h.0[i])));

    // 2^z = 2ⁿ·2^(z − n), n = round(z); the lanes out of range are replaced below, the clamp
    // only keeps their n from wrapping.
    let zc = z.gt(1100.0).select(Lanes::splat(1100.0), z);
    let zc = zc.lt(-1100.0).select(Lanes::splat(-1100.0), zc);
    let (nd, n_biased) = round_with_biased_integer(zc);
    let p_h = p_h - nd;
    let t = (p_l + p_h).high_part();
    let u = t * LG2_H;
    let v = (p_l - (t - p_h)) * LG2 + t * LG2_L;
    let z = u + v;
    let w = v - (z - u);
    let t = z * z;
    let t1 = z - t * (P1 + t * (P2 + t * (P3 + t * (P4 + t * P5))));
    let r = (z * t1) / (t1 - 2.0) - (w + z * w);
    let z = 1.0 - (r - z);
    let result = scale(z, n_biased);
    let result = overflow.select(Lanes::splat(f64::INFINITY), result);
    let result = underflow.select(Lanes::splat(0.0), result);

    // The special bases (fdlibm answers them before the main path).
    let (at_zero, at_infinity) = if y > 0.0 { (0.0, f64::INFINITY) } else { (f64::INFINITY, 0.0) };
    let result = x.eq(0.0).select(Lanes::splat(at_zero), result);
    let result = x.eq(f64::INFINITY).select(Lanes::splat(at_infinity), result);
    let result = x.eq(1.0).select(Lanes::splat(1.0), result);
    let result = x.ge(0.0).select(result, Lanes::splat(f64::NAN));
    if y == 0.0 { Lanes::splat(1.0) } else { result }
}

#[cfg(test)]
mod tests;

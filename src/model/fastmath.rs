//! The Hertz power δ^(10/9) and e^x, branch-free and table-free: the kernels of the race-contact
//! pass (race_contacts.rs), which evaluates them over chunks of eight contacts.
//!
//! Every operation is an IEEE basic operation (+, −, ×, ÷, comparisons and selects) or an
//! integer operation on the bits; there are no table loads, no branches and no fused
//! multiply-adds (Rust never contracts a·b + c). A loop over these functions therefore
//! vectorizes for any instruction set, and every instruction set computes the same bits: the
//! baseline, AVX2 and AVX-512 copies of the model agree exactly (`crate::dispatch_unsafe`), and
//! so do linux64 and win64 (no libm in them). The constants (`fastmath_constants.rs`, written
//! by `tools/fastmath_constants.py` in exact arithmetic) are the coefficients of short
//! polynomials. The polynomials are evaluated in Estrin's form, (a + b x) + (c + d x) x²,
//! whose dependency chains are a few operations deep rather than one Horner step per term
//! (without fused multiply-adds a Horner step costs two latencies), and whose order of
//! operations is fixed, so every instruction set gives the same bits.
//!
//! Accuracy (tests below; measured 2026-12-19): e^x within 1 ulp of libm's `exp` on [−708, 0]
//! (the test allows 2); δ^(10/9) within 1.74 ulp of δ·∛∛δ (libm's `cbrt`, itself within 1 ulp)
//! for δ from 1e-270 to 1 m, and k δ^(10/9) as the model calls it within 1.99 ulp (the test
//! allows 4).

use super::fastmath_constants::{EXP_SERIES, NINTH_ROOT_GUESS, TWO_NINTHS_GUESS};

/// 1.5 · 2^52: adding it rounds a double of magnitude below 2^51 to an integer, which then sits
/// in the low bits of the sum.
const ROUNDING_SHIFT: f64 = 6_755_399_441_055_744.0;
/// 2^52 + 1023: the biased exponent placed in a double's mantissa, minus the bias.
const EXPONENT_SHIFT: f64 = 4_503_599_627_371_519.0;
const MANTISSA_MASK: u64 = (1 << 52) - 1;
const ONE_BITS: u64 = 0x3ff0_0000_0000_0000;

/// ln 2 in two parts (fdlibm's split): the high part has 21 trailing zero bits, so k · high is
/// exact for |k| < 2^21.
const LN2_HI: f64 = f64::from_bits(0x3fe6_2e42_fee0_0000);
const LN2_LO: f64 = f64::from_bits(0x3dea_39ef_3579_3c76);

/// The integer n = round(x) (|x| < 2^51) of `shifted` = x + ROUNDING_SHIFT.
#[inline(always)]
fn shifted_integer(shifted: f64) -> i64 {
    shifted.to_bits().wrapping_sub(ROUNDING_SHIFT.to_bits()) as i64
}

/// 2^n for an integer −1022 ≤ n ≤ 1023, from its bits.
#[inline(always)]
fn two_power(n: i64) -> f64 {
    f64::from_bits(((n + 1023) as u64) << 52)
}

/// e^x for x ≤ 0 (the traction law's e^(−C v)); below −708 the result is e^(−708) ≈ 3e-308, and
/// NaN gives NaN.
///
/// x = k ln 2 + r with k = round(x / ln 2) and |r| ≤ ln2/2 (Cody–Waite, ln 2 in two parts);
/// e^x = 2^k (1 + r P(r)), P of degree 10 (`EXP_SERIES`: (e^r − 1)/r interpolated at
/// Chebyshev nodes of [−0.3466, 0.3466] by `tools/fastmath_constants.py`; 1 + r P(r) with the
/// rounded coefficients, evaluated exactly, is within 9.8e-18 of e^r there: two degrees fewer
/// than the Taylor series to r^13 it replaced, for the same accuracy), in Estrin's form: no
/// division, so that the traction, on the critical path of the right-hand side like the load,
/// waits on nothing slow. (fdlibm's rational form, e^r = 1 + r + r c/(2 − c), takes fewer
/// operations but a division, and ran 3 % slower on the AVX-512 path.)
#[inline(always)]
pub fn exp_nonpositive(x: f64) -> f64 {
    let x = x.clamp(-708.0, 0.0);
    let shifted = x * std::f64::consts::LOG2_E + ROUNDING_SHIFT;
    let k = shifted - ROUNDING_SHIFT;
    let r = (x - k * LN2_HI) - k * LN2_LO;
    let c = EXP_SERIES;
    let (r2, r4) = (r * r, (r * r) * (r * r));
    let low = estrin_pair(c[0], c[1], c[2], c[3], r, r2)
        + estrin_pair(c[4], c[5], c[6], c[7], r, r2) * r4;
    let high = (c[8] + c[9] * r) + c[10] * r2;
    let p = low + high * (r4 * r4);
    (1.0 + p * r) * two_power(shifted_integer(shifted))
}

/// a + b x + c x² + d x³ as (a + b x) + (c + d x) x², with x² given: one step of Estrin's
/// scheme.
#[inline(always)]
fn estrin_pair(a: f64, b: f64, c: f64, d: f64, x: f64, x2: f64) -> f64 {
    (a + b * x) + (c + d * x) * x2
}

/// δ^(10/9) for normal δ > 0, else 0 (the Hertz line-contact exponent, Eq. 2); subnormal δ
/// (below 2.2e-308 m) and NaN give 0. (The model takes [`scaled_ten_ninths_power`].)
#[cfg(test)]
pub fn ten_ninths_power(deflection: f64) -> f64 {
    scaled_ten_ninths_power(deflection, 1.0)
}

/// k δ^(10/9) for normal δ > 0, else 0 (k finite and positive: the contact stiffness).
///
/// δ = 2^e m with m ∈ [1, 2); e = 9q + s with q = round(e/9), s ∈ −4..4; δ^(1/9) = 2^q M^(1/9)
/// with M = 2^s m ∈ [1/16, 32) (exact: s added to m's exponent). M^(1/9) = 2^(s/9) m^(1/9) starts
/// from t = (1 + y R(y)) (1 + s Q(s)), y = m − 1 (exact): R of degree 5 (`NINTH_ROOT_GUESS`,
/// interpolated at Chebyshev nodes by `tools/fastmath_constants.py`), 1 + y R(y) within
/// 4.2e-7 of m^(1/9); Q of degree 4 (`TWO_NINTHS_GUESS`, interpolated at five integers),
/// 1 + s Q(s) within 9e-8 of 2^(s/9) at every s; so t is within 5.1e-7 of M^(1/9). Then one
/// correction, no iteration: with x = (M − t⁹)/M = 1 − t⁹/M (|x| < 4.6e-6; M − t⁹ is exact),
/// M^(1/9) = t (1 − x)^(−1/9) = t (1 + x/9 + 5x²/81 + …), whose first omitted term,
/// 190x³/4374, is below 5e-18. The correction absorbs every error of t, the rounding of its
/// product included, so 2^(s/9) needs neither a table nor a nine-way choice: only the rounding
/// errors of t⁹ reach x, and so the root, divided by nine. At δ = 2^(9q) (m = 1, s = 0) every
/// step is exact, so those powers come out exact.
///
/// The kernel is on the critical path of every right-hand side (stage state → deflection →
/// load → ring forces → derivatives → next stage), so it is arranged for latency: 1/M is
/// divided beside the polynomials, and k δ 2^q is formed beside the root, which then takes a
/// single multiplication.
#[inline(always)]
pub fn scaled_ten_ninths_power(deflection: f64, factor: f64) -> f64 {
    let valid = deflection >= f64::MIN_POSITIVE;
    let d = if valid { deflection } else { 1.0 };
    let bits = d.to_bits();
    let e = f64::from_bits((bits >> 52) | 0x4330_0000_0000_0000) - EXPONENT_SHIFT;
    let m_bits = (bits & MANTISSA_MASK) | ONE_BITS;
    let m = f64::from_bits(m_bits);
    // q = round(e/9): the fraction of e/9 is a ninth, never near a half.
    let shifted = e * (1.0 / 9.0) + ROUNDING_SHIFT;
    let q = shifted - ROUNDING_SHIFT;
    let s = e - 9.0 * q;
    let big_m = f64::from_bits(
        m_bits.wrapping_add((shifted_integer(s + ROUNDING_SHIFT) as u64).wrapping_shl(52)),
    );
    let inverse_big_m = 1.0 / big_m;
    let scale = (factor * d) * two_power(shifted_integer(shifted));
    let y = m - 1.0;
    let (y2, r) = (y * y, NINTH_ROOT_GUESS);
    let root_guess = estrin_pair(r[0], r[1], r[2], r[3], y, y2) + (r[4] + r[5] * y) * (y2 * y2);
    let (s2, g) = (s * s, TWO_NINTHS_GUESS);
    let two_guess = estrin_pair(g[0], g[1], g[2], g[3], s, s2) + g[4] * (s2 * s2);
    let t = (1.0 + y * root_guess) * (1.0 + s * two_guess);
    let t2 = t * t;
    let t4 = t2 * t2;
    let x = (big_m - t4 * t4 * t) * inverse_big_m;
    let root = t + t * (x * ((1.0 / 9.0) + x * (5.0 / 81.0)));
    if valid { scale * root } else { 0.0 }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The starting value of 2^(s/9) is as close as the kernel's doc says at every s = −4..4
    /// (against the project's own x^y, within 2 ulp), and exactly 1 at s = 0.
    #[test]
    fn two_ninths_guess_is_within_its_bound() {
        let g = TWO_NINTHS_GUESS;
        let mut worst = 0.0f64;
        for s in -4..=4 {
            let s = s as f64;
            let guess = 1.0 + s * (g[0] + s * (g[1] + s * (g[2] + s * (g[3] + s * g[4]))));
            let want = crate::model::elementary::pow(2.0, s / 9.0);
            worst = worst.max((guess / want - 1.0).abs());
        }
        println!("2^(s/9) starting value: worst relative error {worst:e}");
        assert!(worst < 9e-8, "{worst:e}");
    }

    fn ulps(a: f64, b: f64) -> f64 {
        (a - b).abs() / (b.abs() * f64::EPSILON)
    }

    /// e^x against libm over [−708, 0]: dense near 0 (traction slips of µm/s to m/s), spread
    /// over the whole range, and the ends.
    #[test]
    fn exp_is_within_2_ulp_of_libm() {
        let mut worst = 0.0f64;
        let mut check = |x: f64| {
            let (got, want) = (exp_nonpositive(x), x.max(-708.0).exp());
            worst = worst.max(ulps(got, want));
        };
        for k in 0..400_000 {
            check(-(k as f64) * 1.77e-3);
            check(-(k as f64) * 1.3e-9);
        }
        for x in [
            0.0,
            -0.0,
            -1e-300,
            -0.5 * std::f64::consts::LN_2,
            -708.0,
            -707.9,
        ] {
            check(x);
        }
        println!("e^x: worst {worst} ulp against libm");
        assert!(worst <= 2.0, "worst {worst} ulp");
        assert_eq!(exp_nonpositive(-1e6), exp_nonpositive(-708.0));
        assert_eq!(exp_nonpositive(0.0), 1.0);
        assert!(exp_nonpositive(f64::NAN).is_nan());
    }

    /// The starting value of m^(1/9) is as close as its doc says, over [1, 2) (the correction's
    /// omitted term rests on that bound).
    #[test]
    fn ninth_root_guess_is_within_its_bound() {
        let r = NINTH_ROOT_GUESS;
        let mut worst = 0.0f64;
        for k in 0..=1_000_000 {
            let y = k as f64 * 1e-6;
            let guess =
                1.0 + y * (r[0] + y * (r[1] + y * (r[2] + y * (r[3] + y * (r[4] + y * r[5])))));
            let want = (1.0 + y).cbrt().cbrt();
            worst = worst.max((guess / want - 1.0).abs());
        }
        println!("m^(1/9) starting value: worst relative error {worst:e}");
        assert!(worst < 4.2e-7, "{worst:e}");
    }

    /// δ^(10/9) against δ ∛∛δ over every binade from 1e-270 to 1 m (below, δ^(10/9) is subnormal) (1000 points per binade near
    /// the deflections of the model, 1e-12 to 1e-3 m) and on both sides of every mantissa
    /// boundary; zero, negative, subnormal and NaN give 0.
    #[test]
    fn ten_ninths_power_is_within_4_ulp_of_nested_cube_roots() {
        let mut worst = 0.0f64;
        let mut check = |d: f64| {
            let want = d * d.cbrt().cbrt();
            worst = worst.max(ulps(ten_ninths_power(d), want));
        };
        let mut d = 1e-270f64;
        while d < 1.0 {
            let per_binade = if (1e-12..1e-3).contains(&d) { 1000 } else { 20 };
            for i in 0..per_binade {
                check(d * (1.0 + i as f64 / per_binade as f64));
            }
            // Both ends of the binade (m = 1 and m just below 2).
            check(d);
            check(f64::from_bits((2.0 * d).to_bits() - 1));
            d *= 2.0;
        }
        println!("δ^(10/9): worst {worst} ulp against δ ∛∛δ");
        // As the model calls it, with a contact stiffness as the factor, over the deflections
        // the model meets.
        let mut scaled_worst = 0.0f64;
        for stiffness in [1e8, 3.7e9, 5e9, 2e11] {
            let mut d = 1e-12f64;
            while d < 1e-3 {
                for i in 0..200 {
                    let x = d * (1.0 + i as f64 / 200.0);
                    let want = stiffness * (x * x.cbrt().cbrt());
                    scaled_worst =
                        scaled_worst.max(ulps(scaled_ten_ninths_power(x, stiffness), want));
                }
                d *= 2.0;
            }
        }
        println!("k δ^(10/9): worst {scaled_worst} ulp against k δ ∛∛δ");
        assert!(scaled_worst <= 4.0, "scaled: worst {scaled_worst} ulp");
        assert!(worst <= 4.0, "worst {worst} ulp");
        for bad in [0.0, -0.0, -1e-6, 1e-310, f64::NAN, f64::NEG_INFINITY] {
            assert_eq!(ten_ninths_power(bad), 0.0, "{bad}");
        }
        assert_eq!(ten_ninths_power(1.0), 1.0);
        assert_eq!(ten_ninths_power(512.0), 1024.0);
    }
}

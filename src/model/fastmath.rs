//! The Hertz power δ^(10/9) and e^x by short table-driven arithmetic.
//!
//! libm's `pow` and `exp` cost about 125 and 50 instructions a call and were 45 % of the
//! instructions of a right-hand-side evaluation (callgrind, `make profile`). These versions
//! reduce the argument with 64-entry tables (δ^(10/9) also with one entry per binary exponent)
//! and finish with a short polynomial, in about 25 instructions each. They are not a change of
//! the physics: the tests below bound their error (e^x within 4.5e-16 of libm, 2 ulp; δ^(10/9)
//! within 7e-16 of δ·∛∛δ, 3 ulp, closer than libm's `powf(10.0 / 9.0)`, which is off by up to
//! 2e-15 for δ from 1 fm to 10 mm, and more below, because 10/9 is rounded to a double).

use super::fastmath_constants::{NINTH_ROOT_OF_CENTRE, TWO_TO_NINTHS, TWO_TO_SIXTY_FOURTHS};

/// Mantissa bits that select a table entry: 2^6 = 64 entries.
const TABLE_BITS: u32 = 6;
const TABLE_SIZE: usize = 1 << TABLE_BITS;
const MANTISSA_BITS: u32 = 52;
const MANTISSA_MASK: u64 = (1 << MANTISSA_BITS) - 1;
const EXPONENT_BIAS: i64 = 1023;
/// 1.5 · 2^52: adding it rounds a double of magnitude below 2^51 to an integer, which then
/// sits in the low bits of the sum.
const ROUNDING_SHIFT: f64 = 6_755_399_441_055_744.0;

/// Tables for [`FastMath::ten_ninths_power`] and [`FastMath::exp`] (17 KiB), made once per
/// process by [`tables`] from the correctly rounded constants of `fastmath_constants.rs` (no
/// libm: the same bits on every platform) and shared by all models (static memory, not heap: nothing to free when
/// the FMU is unloaded).
#[derive(Clone, PartialEq)]
pub struct FastMath {
    /// c_i^(1/9) and 1/c_i at the centres c_i = 1 + (i + ½)/64 of the mantissa intervals.
    ninth_root_of_centre: [f64; TABLE_SIZE],
    inverse_centre: [f64; TABLE_SIZE],
    /// 2^(e/9) for every biased exponent e + 1023 = 1..2046 of a normal double (index 0 and
    /// 2047 unused): exactly 2^q times a correctly rounded 2^(s/9), e = 9q + s.
    ninth_root_of_exponent: [f64; 2048],
    /// 2^(i/64) for i = 0..63.
    two_power: [f64; TABLE_SIZE],
}

/// Binomial coefficients of (1 + r)^(1/9) = Σ a_k r^k, k = 1..7 (a_0 = 1).
const NINTH_ROOT_SERIES: [f64; 7] = {
    let mut a = [0.0; 7];
    let mut coefficient = 1.0;
    let mut k = 0;
    while k < 7 {
        // a_(k+1) = a_k (1/9 − k)/(k + 1)
        coefficient *= (1.0 / 9.0 - k as f64) / (k as f64 + 1.0);
        a[k] = coefficient;
        k += 1;
    }
    a
};

/// ln 2 / 64 in two parts (fdlibm's split of ln 2, 0x3fe62e42fee00000 + 1.9e-10): the high
/// part has 21 trailing zero bits, so k · high is exact for the |k| ≤ 65 400 used here.
const LN2_BY_64_HI: f64 = f64::from_bits(0x3fe6_2e42_fee0_0000) / 64.0;
const LN2_BY_64_LO: f64 = f64::from_bits(0x3dea_39ef_3579_3c76) / 64.0;

impl std::fmt::Debug for FastMath {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("FastMath { .. }")
    }
}

/// The process-wide tables, made on first use.
pub fn tables() -> &'static FastMath {
    static TABLES: std::sync::OnceLock<FastMath> = std::sync::OnceLock::new();
    TABLES.get_or_init(FastMath::new)
}

impl FastMath {
    pub fn new() -> Self {
        let centre = |i: usize| 1.0 + (i as f64 + 0.5) / TABLE_SIZE as f64;
        let mut ninth_root_of_exponent = [0.0; 2048];
        for (biased, value) in ninth_root_of_exponent
            .iter_mut()
            .enumerate()
            .take(2047)
            .skip(1)
        {
            let e = biased as i64 - EXPONENT_BIAS;
            let (q, s) = (e.div_euclid(9), e.rem_euclid(9));
            // 2^q exactly (|q| ≤ 114), times the correctly rounded 2^(s/9).
            *value = TWO_TO_NINTHS[s as usize] * f64::from_bits(((q + EXPONENT_BIAS) as u64) << 52);
        }
        FastMath {
            ninth_root_of_centre: NINTH_ROOT_OF_CENTRE,
            inverse_centre: std::array::from_fn(|i| 1.0 / centre(i)),
            ninth_root_of_exponent,
            two_power: TWO_TO_SIXTY_FOURTHS,
        }
    }

    /// δ^(10/9) for δ > 0, else 0 (the Hertz line-contact exponent, Eq. 2).
    ///
    /// δ = 2^e m, m ∈ [1, 2): δ^(1/9) = 2^(e/9) c^(1/9) (1 + r)^(1/9) with 2^(e/9) from a table
    /// over all exponents, c the nearest of 64 table centres and r = m/c − 1, |r| < 1/128, by
    /// its binomial series to r^7 (remainder below 1e-17). Subnormal δ (below 2.2e-308 m) and
    /// NaN give 0.
    #[inline]
    pub fn ten_ninths_power(&self, deflection: f64) -> f64 {
        if deflection >= f64::MIN_POSITIVE {
            let bits = deflection.to_bits();
            let biased_exponent = (bits >> MANTISSA_BITS) as usize & 2047;
            let index = ((bits >> (MANTISSA_BITS - TABLE_BITS)) as usize) & (TABLE_SIZE - 1);
            let m = f64::from_bits((bits & MANTISSA_MASK) | 1.0f64.to_bits());
            let r = m * self.inverse_centre[index] - 1.0;
            let a = NINTH_ROOT_SERIES;
            let p = a[6];
            let p = p * r + a[5];
            let p = p * r + a[4];
            let p = p * r + a[3];
            let p = p * r + a[2];
            let p = p * r + a[1];
            let p = p * r + a[0];
            let root_m = self.ninth_root_of_centre[index] * (1.0 + p * r);
            deflection * (root_m * self.ninth_root_of_exponent[biased_exponent])
        } else {
            0.0
        }
    }

    /// e^x for x ≤ 0 (the traction law's e^(−C v)); below −708 the result is e^(−708) ≈ 3e-308.
    ///
    /// x = (64 q + i) ln2/64 + r, |r| ≤ ln2/128; e^x = 2^q 2^(i/64) e^r with e^r by its Taylor
    /// series to r^6 (remainder below 4e-18).
    #[inline]
    pub fn exp(&self, x: f64) -> f64 {
        let x = x.clamp(-708.0, 0.0);
        let shifted = x * (TABLE_SIZE as f64 / std::f64::consts::LN_2) + ROUNDING_SHIFT;
        let k = shifted - ROUNDING_SHIFT;
        let r = (x - k * LN2_BY_64_HI) - k * LN2_BY_64_LO;
        let p = 1.0 / 720.0;
        let p = p * r + 1.0 / 120.0;
        let p = p * r + 1.0 / 24.0;
        let p = p * r + 1.0 / 6.0;
        let p = p * r + 0.5;
        let p = p * r + 1.0;
        let e_r = 1.0 + p * r;
        let k_int = shifted.to_bits().wrapping_sub(ROUNDING_SHIFT.to_bits()) as i64;
        let (q, i) = (
            k_int >> TABLE_BITS,
            (k_int & (TABLE_SIZE as i64 - 1)) as usize,
        );
        let two_q = f64::from_bits(((q + EXPONENT_BIAS) as u64) << MANTISSA_BITS);
        e_r * (self.two_power[i] * two_q)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The generated constants are what they claim (within 4 ulp of the project's own x^y,
    /// which is itself within 4 ulp; the generator rounds correctly): a guard against an edited
    /// file. tests/python/test_package.py re-runs the generator.
    #[test]
    fn generated_constants_are_the_powers() {
        use crate::model::elementary::pow;
        let close = |a: f64, b: f64| (a - b).abs() <= 4.0 * f64::EPSILON * b;
        for (i, &v) in NINTH_ROOT_OF_CENTRE.iter().enumerate() {
            let c = 1.0 + (i as f64 + 0.5) / TABLE_SIZE as f64;
            assert!(close(v, pow(c, 1.0 / 9.0)), "centre {i}");
        }
        for (s, &v) in TWO_TO_NINTHS.iter().enumerate() {
            assert!(close(v, pow(2.0, s as f64 / 9.0)), "2^({s}/9)");
        }
        for (i, &v) in TWO_TO_SIXTY_FOURTHS.iter().enumerate() {
            assert!(close(v, pow(2.0, i as f64 / 64.0)), "2^({i}/64)");
        }
        assert_eq!(TWO_TO_NINTHS[0], 1.0);
        assert_eq!(TWO_TO_SIXTY_FOURTHS[0], 1.0);
    }

    /// Largest relative difference of `f` from `reference` over `xs`, and where.
    fn worst(f: impl Fn(f64) -> f64, reference: impl Fn(f64) -> f64, xs: &[f64]) -> (f64, f64) {
        let mut worst = (0.0, 0.0);
        for &x in xs {
            let (a, b) = (f(x), reference(x));
            let e = ((a - b) / b).abs();
            if e > worst.0 {
                worst = (e, x);
            }
        }
        worst
    }

    fn grid(lo: f64, hi: f64, count: usize) -> Vec<f64> {
        (0..=count)
            .map(|i| lo + (hi - lo) * i as f64 / count as f64)
            .collect()
    }

    #[test]
    fn exp_matches_libm() {
        let f = FastMath::new();
        let mut xs = grid(-708.0, 0.0, 400_000);
        xs.extend(grid(-2.0, 0.0, 200_001));
        let (e, x) = worst(|x| f.exp(x), f64::exp, &xs);
        println!("exp: largest relative difference from libm {e:e} at {x}");
        assert!(e <= 4.5e-16, "exp: relative error {e:e} at {x}");
        assert_eq!(f.exp(0.0), 1.0);
        assert_eq!(f.exp(-1e4), f.exp(-708.0));
        assert!(f.exp(-708.0) > 0.0 && f.exp(-708.0) < 4e-308);
    }

    #[test]
    fn power_matches_exact_over_contact_deflections() {
        let f = FastMath::new();
        // Deflections from 1e-250 m (below, δ^(10/9) is subnormal) through 1 fm to 1 m (a
        // roller contact carries µm).
        let mut xs: Vec<f64> = grid(-15.0, -2.0, 1_000_000)
            .iter()
            .map(|e| 10f64.powf(*e))
            .collect();
        xs.extend(grid(-250.0, 0.0, 25_000).iter().map(|e| 10f64.powf(*e)));
        // Reference δ · ∛∛δ (each cube root within 1 ulp).
        let exact = |d: f64| d * d.cbrt().cbrt();
        let (e, x) = worst(|d| f.ten_ninths_power(d), exact, &xs);
        let (e_libm, _) = worst(|d| d.powf(10.0 / 9.0), exact, &xs);
        println!("δ^(10/9): largest relative difference {e:e} (at {x:e}); libm powf {e_libm:e}");
        assert!(e <= 7e-16, "δ^(10/9): relative error {e:e} at {x:e}");
        assert!(
            e < e_libm,
            "δ^(10/9) is less exact than libm: {e:e} vs {e_libm:e}"
        );
        for d in [0.0, -1e-6, f64::NEG_INFINITY, f64::NAN, 1e-310] {
            assert_eq!(f.ten_ninths_power(d), 0.0, "{d}");
        }
    }
}

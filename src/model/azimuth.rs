//! [`AzimuthCache`]: sin θ and cos θ of every roller without a trigonometric call per stage.

use super::elementary;
use super::parameters::MAX_ROLLERS;

/// sin θ_j and cos θ_j without a trigonometric call per stage: each roller's angle is anchored
/// at the nearest multiple a_j of 2^-7 rad, whose sine and cosine are cached, and
/// sin(a + Δ) = sin a cos Δ + cos a sin Δ with cos Δ, sin Δ from their Taylor series to Δ⁴, Δ⁵
/// (remainders Δ⁶/720 < 2.2e-17 and Δ⁷/5040 < 1.6e-20 for |Δ| ≤ 5e-3, a fifth of an ulp of
/// cos Δ and far below one of sin Δ). An anchor moves about every eighty 1 µs substeps at
/// 2100 rpm, so `sin_cos` runs for about one roller in eighty per substep. Beyond |Δ| = 5e-3
/// rad (only in a substep far longer than any the model runs) the direct `sin_cos` is used.
/// The anchors are a function of the state at the step's start, so results do not depend on
/// the history of the cache (a restored model continues bit-identically). The physics is
/// unchanged: the sine and cosine agree with libm to 2 ulp wherever a stage angle can fall
/// (test `azimuth_cache_is_exact_and_history_free`).
#[derive(Debug, Clone)]
pub(super) struct AzimuthCache {
    anchor: [f64; MAX_ROLLERS],
    sin: [f64; MAX_ROLLERS],
    cos: [f64; MAX_ROLLERS],
}

/// Spacing of the anchors of [`AzimuthCache`]: 2^-7 rad (a power of two, so anchoring is exact).
const ANCHOR_SPACING: f64 = 1.0 / 128.0;
/// Beyond this distance from its anchor [rad] a roller's sine and cosine come from `sin_cos`.
const ANCHOR_REACH: f64 = 5e-3;

impl AzimuthCache {
    pub fn new() -> Self {
        AzimuthCache {
            anchor: [f64::NAN; MAX_ROLLERS],
            sin: [0.0; MAX_ROLLERS],
            cos: [1.0; MAX_ROLLERS],
        }
    }

    /// Anchors the orbital angles `theta` of the step's start, computing sin and cos of the
    /// anchors that moved.
    #[inline(always)]
    pub fn refresh(&mut self, theta: &[f64]) {
        for (j, &t) in theta.iter().enumerate() {
            let anchor = elementary::nearest_integer(t * (1.0 / ANCHOR_SPACING)) * ANCHOR_SPACING;
            // NaN never equals itself: a new cache computes every anchor.
            if anchor != self.anchor[j] {
                let (s, c) = elementary::sin_cos(anchor);
                self.anchor[j] = anchor;
                self.sin[j] = s;
                self.cos[j] = c;
            }
        }
    }

    /// (sin θ, cos θ) of every roller at the angles `theta` into `sin` and `cos`: first the
    /// series about the anchors for all rollers (a loop without branches, which vectorizes),
    /// then the direct `sin_cos` for the rare roller farther than [`ANCHOR_REACH`] from its
    /// anchor.
    #[inline(always)]
    pub fn sin_cos_all(&self, theta: &[f64], sin: &mut [f64], cos: &mut [f64]) {
        let n = theta.len();
        let (sin, cos) = (&mut sin[..n], &mut cos[..n]);
        let (anchor, sin_a, cos_a) = (&self.anchor[..n], &self.sin[..n], &self.cos[..n]);
        // Whether any roller is that far, as a reduction in the same loop; only then the loop
        // with the direct `sin_cos`. Without the test first, a wide instruction set if-converts
        // that loop: it evaluates `sin_cos` for every roller and discards all but the far ones.
        let mut far = false;
        for j in 0..n {
            let d = theta[j] - anchor[j];
            far |= d.abs() > ANCHOR_REACH;
            let d2 = d * d;
            let sin_d = d * (1.0 - d2 * (1.0 / 6.0) * (1.0 - d2 * (1.0 / 20.0)));
            let cos_d = 1.0 - d2 * 0.5 * (1.0 - d2 * (1.0 / 12.0));
            let (s, c) = (sin_a[j], cos_a[j]);
            sin[j] = s * cos_d + c * sin_d;
            cos[j] = c * cos_d - s * sin_d;
        }
        if far {
            for j in 0..n {
                if (theta[j] - anchor[j]).abs() > ANCHOR_REACH {
                    (sin[j], cos[j]) = elementary::sin_cos(theta[j]);
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The cached sine and cosine agree with libm to 2 ulp wherever a stage angle can fall, and
    /// depend only on the angle at the step's start, not on what the cache held before.
    /// (sin θ, cos θ) of roller 0 at `theta` through [`AzimuthCache::sin_cos_all`].
    fn one(cache: &AzimuthCache, theta: f64) -> (f64, f64) {
        let (mut s, mut c) = ([0.0], [0.0]);
        cache.sin_cos_all(&[theta], &mut s, &mut c);
        (s[0], c[0])
    }

    #[test]
    fn azimuth_cache_is_exact_and_history_free() {
        let mut worst = 0.0f64;
        let mut seasoned = AzimuthCache::new();
        for k in 0..200_000 {
            let start = -7.0 + k as f64 * 7.3e-5; // an unwrapped angle, crossing anchors
            // Stage angles up to 1e-3 rad from the start (a 10 µs substep at 10 000 rpm).
            let stage = start + 1e-3 * ((k % 7) as f64 - 3.0) / 3.0;
            seasoned.refresh(&[start]);
            let mut fresh = AzimuthCache::new();
            fresh.refresh(&[start]);
            let (s, c) = one(&seasoned, stage);
            assert_eq!(
                (s, c),
                one(&fresh, stage),
                "history changed the result at {start}"
            );
            let (s_ref, c_ref) = stage.sin_cos();
            worst = worst.max((s - s_ref).abs()).max((c - c_ref).abs());
        }
        assert!(
            worst <= 2.0 * f64::EPSILON,
            "sin/cos differ from libm by {worst:e}"
        );
        // Far from the anchor the direct sin_cos is used.
        let mut cache = AzimuthCache::new();
        cache.refresh(&[1.0]);
        assert_eq!(one(&cache, 1.1), 1.1f64.sin_cos());
        assert_eq!(
            one(&cache, 1.0 + ANCHOR_REACH + 1e-4),
            elementary::sin_cos(1.0 + ANCHOR_REACH + 1e-4)
        );
    }
}

//! Vertical track irregularity from the German high-speed spectrum (Eq. 25, docs/model.md §7).
//!
//! The profile is generated in **space**, once at initialization, so that the speed may change
//! during a run and speed sweeps with the same seed run over the same track: for a track of
//! length L and N samples (ΔΩ = 2π/L, Ω_k = k ΔΩ), X_k = (a_k/2) e^(iφ_k) with
//! a_k = sqrt(2 S_v(Ω_k) ΔΩ) inside the wavelength band and 0 outside, random phases φ_k from a
//! seeded ChaCha20 generator, X_(N−k) = conj(X_k), X_0 = X_(N/2) = 0; the unnormalised inverse
//! FFT gives z(x_n) = Σ_k a_k cos(Ω_k x_n + φ_k), whose variance is Σ S_v(Ω_k) ΔΩ exactly. The
//! wheel reads z at the distance travelled x = ∫ V dt, V = ω_i R, by periodic cubic
//! (Catmull–Rom) interpolation; beyond L the track repeats (it is periodic by construction).

use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha20Rng;
use serde::{Deserialize, Serialize};

pub use super::declared::TrackSource;
use super::elementary;
pub use super::track_file::MeasuredTrack;

/// Cut-off spatial frequency Ω_c of Eq. 25 [rad/m].
pub const OMEGA_C: f64 = 0.8246;
/// Cut-off spatial frequency Ω_r of Eq. 25 [rad/m].
pub const OMEGA_R: f64 = 0.0206;
/// Roughness A_v of the German low-disturbance spectrum [m·rad].
pub const A_V_LOW: f64 = 4.032e-7;
/// Roughness A_v of the German high-disturbance spectrum [m·rad].
pub const A_V_HIGH: f64 = 1.080e-6;

/// Samples per shortest wavelength of the generated table.
const SAMPLES_PER_WAVELENGTH: f64 = 16.0;
/// Largest table (2²² samples, 32 MiB).
pub const MAX_TRACK_SAMPLES: usize = 1 << 22;

impl TrackSource {
    /// Roughness A_v [m·rad] of the generated spectra.
    pub fn roughness(self) -> Option<f64> {
        match self {
            TrackSource::GermanLowDisturbance => Some(A_V_LOW),
            TrackSource::GermanHighDisturbance => Some(A_V_HIGH),
            _ => None,
        }
    }
}

/// German high-speed vertical irregularity spectrum, one-sided (Eq. 25)
/// S_v(Ω) = A_v Ω_c² / ((Ω² + Ω_r²)(Ω² + Ω_c²)) [m²/(rad/m)], Ω [rad/m].
pub fn german_vertical_psd(omega: f64, roughness: f64) -> f64 {
    let w2 = omega * omega;
    roughness * OMEGA_C * OMEGA_C / ((w2 + OMEGA_R * OMEGA_R) * (w2 + OMEGA_C * OMEGA_C))
}

/// What defines a generated track: spectrum, seed, wavelength band [m] and length [m].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct TrackSpec {
    pub roughness: f64,
    pub seed: u64,
    pub wavelength_min: f64,
    pub wavelength_max: f64,
    pub length: f64,
}

impl TrackSpec {
    /// Number of table samples: a power of two with at least 16 per shortest wavelength.
    pub fn sample_count(&self) -> usize {
        let wanted = (SAMPLES_PER_WAVELENGTH * self.length / self.wavelength_min).ceil();
        (wanted.max(1024.0) as usize).next_power_of_two()
    }

    /// Indices k of the spectral lines inside the band λ_min ≤ 2π/Ω_k ≤ λ_max, 1 ≤ k < N/2.
    pub fn band(&self) -> std::ops::RangeInclusive<usize> {
        let n = self.sample_count();
        let lowest = (self.length / self.wavelength_max).ceil().max(1.0) as usize;
        let highest = ((self.length / self.wavelength_min).floor() as usize).min(n / 2 - 1);
        lowest..=highest
    }

    /// Σ S_v(Ω_k) ΔΩ over the band: the exact variance of the generated profile [m²].
    pub fn variance(&self) -> f64 {
        let d_omega = std::f64::consts::TAU / self.length;
        self.band()
            .map(|k| german_vertical_psd(k as f64 * d_omega, self.roughness) * d_omega)
            .sum()
    }
}

/// The profile the wheel reads when the track is not external: generated or measured.
#[derive(Debug, Clone, PartialEq)]
pub enum TrackTable {
    Generated(TrackProfile),
    Measured(MeasuredTrack),
}

impl TrackTable {
    /// z at distance `x` [m].
    #[inline(always)]
    pub fn at(&self, x: f64) -> f64 {
        match self {
            TrackTable::Generated(profile) => profile.at(x),
            TrackTable::Measured(profile) => profile.at(x),
        }
    }

    /// dz/dx at distance `x` [-].
    #[inline(always)]
    pub fn slope(&self, x: f64) -> f64 {
        match self {
            TrackTable::Generated(profile) => profile.slope(x),
            TrackTable::Measured(profile) => profile.slope(x),
        }
    }
}

/// A generated, periodic track profile z(x) sampled every `spacing` metres.
#[derive(Debug, Clone, PartialEq)]
pub struct TrackProfile {
    spacing: f64,
    values: Vec<f64>,
}

impl TrackProfile {
    /// Generates the profile of `spec` (see the module documentation).
    pub fn generate(spec: &TrackSpec) -> TrackProfile {
        let n = spec.sample_count();
        let d_omega = std::f64::consts::TAU / spec.length;
        let mut rng = ChaCha20Rng::seed_from_u64(spec.seed);
        let mut re = vec![0.0; n];
        let mut im = vec![0.0; n];
        // One phase per line of the whole half-spectrum, drawn in order, so that the phase of a
        // line does not depend on the band chosen.
        for k in 1..n / 2 {
            let phase: f64 = rng.random::<f64>() * std::f64::consts::TAU;
            if spec.band().contains(&k) {
                let omega = k as f64 * d_omega;
                let amplitude = (2.0 * german_vertical_psd(omega, spec.roughness) * d_omega).sqrt();
                let (sin, cos) = elementary::sin_cos(phase);
                re[k] = amplitude / 2.0 * cos;
                im[k] = amplitude / 2.0 * sin;
            }
        }
        for k in 1..n / 2 {
            re[n - k] = re[k];
            im[n - k] = -im[k];
        }
        inverse_fft(&mut re, &mut im);
        TrackProfile {
            spacing: spec.length / n as f64,
            values: re,
        }
    }

    /// The table samples z(n Δx) [m].
    pub fn samples(&self) -> &[f64] {
        &self.values
    }

    /// Sample spacing Δx [m].
    pub fn spacing(&self) -> f64 {
        self.spacing
    }

    /// The four samples around distance `x` and the fraction t ∈ [0, 1) between the middle two
    /// (periodic indexing). The sample count is a power of two ([`TrackProfile::generate`]), so
    /// the period is taken with a mask: no `fmod` call and no integer division on the right-hand
    /// side's path. The results are those of reducing u = x/Δx modulo N first (both exact).
    #[inline(always)]
    fn neighbours(&self, x: f64) -> ([f64; 4], f64) {
        let n = self.values.len();
        debug_assert!(n.is_power_of_two());
        let u = x / self.spacing;
        // ⌊u⌋ without `f64::floor` (a library call on the x86-64 baseline), exact for
        // |u| < 2^51 samples (at 1 cm spacing, 2e11 km); beyond, an index still in range.
        let nearest = elementary::nearest_integer(u);
        let whole = if nearest > u { nearest - 1.0 } else { nearest };
        let i = (whole as i64 as usize) & (n - 1);
        let v = |k: usize| self.values[k & (n - 1)];
        ([v(i + n - 1), v(i), v(i + 1), v(i + 2)], u - whole)
    }

    /// z at distance `x` [m] by periodic Catmull–Rom interpolation (C¹, exact at the samples).
    #[inline(always)]
    pub fn at(&self, x: f64) -> f64 {
        let ([p0, p1, p2, p3], t) = self.neighbours(x);
        let t2 = t * t;
        let t3 = t2 * t;
        0.5 * (2.0 * p1
            + (p2 - p0) * t
            + (2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3) * t2
            + (3.0 * (p1 - p2) + p3 - p0) * t3)
    }

    /// dz/dx at distance `x` [-]: the derivative of the interpolation of [`TrackProfile::at`].
    #[inline(always)]
    pub fn slope(&self, x: f64) -> f64 {
        let ([p0, p1, p2, p3], t) = self.neighbours(x);
        0.5 * ((p2 - p0)
            + 2.0 * (2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3) * t
            + 3.0 * (3.0 * (p1 - p2) + p3 - p0) * t * t)
            / self.spacing
    }
}

/// The unnormalised inverse DFT x_n = Σ_k X_k e^(+2πi kn/N) in place, for N a power of two
/// (iterative radix-2, decimation in time). Written here rather than taken from an FFT crate so
/// that its twiddle factors come from [`elementary::sin_cos`]: the same bits on every platform.
fn inverse_fft(re: &mut [f64], im: &mut [f64]) {
    let n = re.len();
    assert!(n.is_power_of_two() && im.len() == n);
    let bits = n.trailing_zeros();
    // Bit-reversed order.
    for i in 0..n {
        let j = if bits == 0 {
            0
        } else {
            i.reverse_bits() >> (usize::BITS - bits)
        };
        if j > i {
            re.swap(i, j);
            im.swap(i, j);
        }
    }
    // Twiddles e^(+2πi k/N), k < N/2; k/N is exact, so each angle is rounded once.
    let twiddles: Vec<(f64, f64)> = (0..n / 2)
        .map(|k| {
            let (s, c) = elementary::sin_cos(std::f64::consts::TAU * (k as f64 / n as f64));
            (c, s)
        })
        .collect();
    let mut half = 1;
    while half < n {
        let stride = n / (2 * half);
        for start in (0..n).step_by(2 * half) {
            for k in 0..half {
                let (wr, wi) = twiddles[k * stride];
                let (a, b) = (start + k, start + k + half);
                let tr = re[b] * wr - im[b] * wi;
                let ti = re[b] * wi + im[b] * wr;
                re[b] = re[a] - tr;
                im[b] = im[a] - ti;
                re[a] += tr;
                im[a] += ti;
            }
        }
        half *= 2;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The masked period gives the samples and fractions of reducing x/Δx modulo N with
    /// `rem_euclid` (the former formula): bit for bit at x ≥ 0 (that remainder is exact), and
    /// the same samples at x < 0, where the remainder u + N rounded: the fraction is now exact,
    /// and the former one within an ulp of N of it. Distances either side of zero and of
    /// period boundaries.
    #[test]
    fn neighbours_are_those_of_the_remainder() {
        let track = TrackProfile::generate(&TrackSpec {
            roughness: 1.0,
            seed: 3,
            wavelength_min: 1.0,
            wavelength_max: 100.0,
            length: 200.0,
        });
        let n = track.values.len();
        let old = |x: f64| {
            let u = (x / track.spacing).rem_euclid(n as f64);
            let i = (u.floor() as usize).min(n - 1);
            let v = |k: usize| track.values[k % n];
            ([v(i + n - 1), v(i), v(i + 1), v(i + 2)], u - i as f64)
        };
        let period = track.spacing * n as f64;
        let mut rng = ChaCha20Rng::seed_from_u64(11);
        for k in 0..200_000 {
            let x = match k % 4 {
                0 => (rng.random::<f64>() - 0.5) * 1e6,
                1 => (rng.random::<f64>() - 0.5) * 10.0,
                2 => {
                    period * (rng.random::<f64>() * 20.0 - 10.0).round() + (k as f64 - 1e5) * 1e-12
                }
                _ => track.spacing * (k as f64 - 1e5),
            };
            let ((samples, t), (old_samples, old_t)) = (track.neighbours(x), old(x));
            if x >= 0.0 {
                assert_eq!((samples, t), (old_samples, old_t), "at x = {x}");
            } else if (t - old_t).abs() > 0.5 {
                // The old fraction rounded up to 1 and took the next sample pair.
                assert!(1.0 - t <= n as f64 * f64::EPSILON, "at x = {x}");
            } else {
                assert_eq!(samples, old_samples, "at x = {x}");
                assert!((t - old_t).abs() <= n as f64 * f64::EPSILON, "at x = {x}");
                assert_eq!(t, x / track.spacing - (x / track.spacing).floor());
            }
        }
    }

    /// The own inverse FFT against rustfft's (a test-only dependency) on random data.
    #[test]
    fn inverse_fft_matches_rustfft() {
        use rustfft::{FftPlanner, num_complex::Complex};
        let mut rng = ChaCha20Rng::seed_from_u64(7);
        for n in [1, 2, 8, 1024, 1 << 16] {
            let input: Vec<(f64, f64)> = (0..n)
                .map(|_| (rng.random::<f64>() - 0.5, rng.random::<f64>() - 0.5))
                .collect();
            let (mut re, mut im): (Vec<f64>, Vec<f64>) = input.iter().copied().unzip();
            inverse_fft(&mut re, &mut im);
            let mut reference: Vec<Complex<f64>> =
                input.iter().map(|&(r, i)| Complex::new(r, i)).collect();
            FftPlanner::new()
                .plan_fft_inverse(n)
                .process(&mut reference);
            let scale = (n as f64).sqrt();
            for (k, c) in reference.iter().enumerate() {
                assert!((re[k] - c.re).abs() < 1e-13 * scale, "n {n}, k {k}");
                assert!((im[k] - c.im).abs() < 1e-13 * scale, "n {n}, k {k}");
            }
        }
    }

    fn spec(seed: u64) -> TrackSpec {
        TrackSpec {
            roughness: A_V_LOW,
            seed,
            wavelength_min: 1.0,
            wavelength_max: 80.0,
            length: 4096.0,
        }
    }

    #[test]
    fn interpolation_is_exact_at_samples_and_periodic() {
        let profile = TrackProfile::generate(&spec(3));
        let dx = profile.spacing();
        for n in [0usize, 1, 17, 1000] {
            assert!((profile.at(n as f64 * dx) - profile.samples()[n]).abs() < 1e-15);
        }
        assert!((profile.at(4096.0 + 12.3) - profile.at(12.3)).abs() < 1e-12);
        assert!((profile.at(-4.0) - profile.at(4092.0)).abs() < 1e-12);
        // The slope is the derivative of the interpolation.
        for x in [0.0, 3.21, 100.0 + 0.5 * dx] {
            let h = 1e-6;
            let numeric = (profile.at(x + h) - profile.at(x - h)) / (2.0 * h);
            assert!((profile.slope(x) - numeric).abs() < 1e-6 * numeric.abs().max(1e-3));
        }
    }
}

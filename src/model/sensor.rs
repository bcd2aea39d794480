//! The measurement chain on the housing: an accelerometer followed by an anti-alias filter,
//! applied to the outer ring's acceleration (the `outerRing.acceleration.*` outputs) and
//! integrated with the bearing, at every RK4 stage of every substep.
//!
//! Not in the paper: a real axle-box signal reaches the analysis only through a sensor of
//! finite bandwidth and a low-pass before the sampler. Without them the FMU's outputs are point
//! samples of a signal with content up to the contact resonances (≈ 19 kHz and above), and any
//! sample rate below ≈ 100 kHz aliases them into the fault bands.
//!
//! Transfer function from the housing acceleration a to the sensor output s, per axis:
//!
//! H(s) = ω_b² / (s² + √2 ω_b s + ω_b²) · Π_{k=1,2} ω_a² / (s² + 2 ζ_k ω_a s + ω_a²),
//! ω_b = 2π `sensor.bandwidth`, ω_a = 2π `sensor.antiAliasCutoff`, ζ_1 = cos(π/8), ζ_2 = cos(3π/8).
//!
//! - The accelerometer is its seismic mass on its spring, read as acceleration: a second-order
//!   low-pass, here damped to the Butterworth value 1/√2 so that `sensor.bandwidth` is its
//!   −3 dB frequency and the response is flat below it (a real piezoelectric sensor has a sharp
//!   mounted resonance above its usable range instead; its usable range is what we keep).
//! - The anti-alias filter is a 4th-order Butterworth low-pass (two sections): −3 dB at the
//!   cut-off, −24 dB per octave above it.
//! - Unit DC gain; the gravity is not measured (the input is the kinematic acceleration, as the
//!   AC-coupled output of an ICP accelerometer).
//!
//! Each section k is x_k'' + 2 ζ_k ω_k x_k' + ω_k² x_k = ω_k² x_(k−1), with x_0 = a; the output is
//! x_3. Six states per axis: (x_k, x_k') for k = 1..3, Y then Z. At initialization every section
//! sits at rest on the initial acceleration (x_k = a(0), x_k' = 0): the filters start in steady
//! state at the equilibrium.

use super::elementary;

/// States of the measurement chain: 2 axes × 3 sections × (value, rate).
pub const SENSOR_STATES: usize = 12;
const SECTIONS: usize = 3;

/// One second-order low-pass section with unit DC gain.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Section {
    /// ω² [1/s²].
    omega_squared: f64,
    /// 2 ζ ω [1/s].
    two_zeta_omega: f64,
}

impl Section {
    fn new(frequency: f64, zeta: f64) -> Section {
        let omega = std::f64::consts::TAU * frequency;
        Section {
            omega_squared: omega * omega,
            two_zeta_omega: 2.0 * zeta * omega,
        }
    }
}

/// The accelerometer and anti-alias sections (module documentation).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SensorChain {
    sections: [Section; SECTIONS],
    /// The fastest pole's |λ| = max(ω_b, ω_a) [rad/s], for the stability limit of the substep.
    fastest: f64,
}

impl SensorChain {
    /// The chain for a sensor of −3 dB `bandwidth` [Hz] and an anti-alias cut-off `cutoff` [Hz].
    pub fn new(bandwidth: f64, cutoff: f64) -> SensorChain {
        let eighth = std::f64::consts::PI / 8.0;
        SensorChain {
            sections: [
                Section::new(bandwidth, std::f64::consts::FRAC_1_SQRT_2),
                Section::new(cutoff, elementary::cos(eighth)),
                Section::new(cutoff, elementary::cos(3.0 * eighth)),
            ],
            fastest: std::f64::consts::TAU * bandwidth.max(cutoff),
        }
    }

    /// max(ω_b, ω_a) [rad/s]: every pole has this magnitude or less, with ζ ≤ 1.
    pub fn fastest_pole(&self) -> f64 {
        self.fastest
    }

    /// Time derivatives `dy` of the chain's states `y` (both [`SENSOR_STATES`] long) driven by
    /// the housing acceleration `input` (Y, Z) [m/s²].
    #[inline(always)]
    pub fn derivatives(&self, input: [f64; 2], y: &[f64], dy: &mut [f64]) {
        for (axis, &a) in input.iter().enumerate() {
            let base = axis * 2 * SECTIONS;
            let mut upstream = a;
            for (k, s) in self.sections.iter().enumerate() {
                let (x, v) = (y[base + 2 * k], y[base + 2 * k + 1]);
                dy[base + 2 * k] = v;
                dy[base + 2 * k + 1] = s.omega_squared * (upstream - x) - s.two_zeta_omega * v;
                upstream = x;
            }
        }
    }

    /// Every section at rest on the acceleration `input` (Y, Z): the steady state of a constant
    /// input.
    pub fn at_rest(input: [f64; 2], y: &mut [f64]) {
        for (axis, &a) in input.iter().enumerate() {
            for k in 0..SECTIONS {
                y[axis * 2 * SECTIONS + 2 * k] = a;
                y[axis * 2 * SECTIONS + 2 * k + 1] = 0.0;
            }
        }
    }

    /// The sensor's output (Y, Z) [m/s²] from the chain's states.
    pub fn output(y: &[f64]) -> [f64; 2] {
        let last = 2 * (SECTIONS - 1);
        [y[last], y[2 * SECTIONS + last]]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::integrator::{Rk4Workspace, rk4_step};

    /// Integrated with RK4 at 1 µs, a sine through the chain comes out with the amplitude and
    /// phase of H(jω) (module documentation) to 1e-3 of |H|, at frequencies below, at and above the
    /// cut-offs; a constant input at rest stays exactly at rest.
    #[test]
    fn the_chain_has_its_transfer_function() {
        let (bandwidth, cutoff) = (20e3, 10e3);
        let chain = SensorChain::new(bandwidth, cutoff);
        let response = |f: f64| {
            // H(jω) as a complex product (re, im).
            let w = std::f64::consts::TAU * f;
            let section = |f0: f64, zeta: f64| {
                let w0 = std::f64::consts::TAU * f0;
                let (re, im) = (w0 * w0 - w * w, 2.0 * zeta * w0 * w);
                let d = re * re + im * im;
                (w0 * w0 * re / d, -w0 * w0 * im / d)
            };
            let e = std::f64::consts::PI / 8.0;
            [
                section(bandwidth, std::f64::consts::FRAC_1_SQRT_2),
                section(cutoff, e.cos()),
                section(cutoff, (3.0 * e).cos()),
            ]
            .iter()
            .fold((1.0, 0.0), |(ar, ai), &(br, bi)| {
                (ar * br - ai * bi, ar * bi + ai * br)
            })
        };
        for f in [500.0, 5e3, 10e3, 20e3] {
            let h = 1e-6;
            let w = std::f64::consts::TAU * f;
            let mut y = vec![0.0; SENSOR_STATES];
            let mut work = Rk4Workspace::new(SENSOR_STATES);
            let mut t = 0.0;
            let (mut cos_sum, mut sin_sum) = (0.0, 0.0);
            // 20 ms of settling (the slowest pole decays as e^(−0.38 ω_a t)), then 10 periods.
            let settle = (0.02 / h) as usize;
            let measure = (10.0 / f / h).round() as usize;
            for i in 0..settle + measure {
                rk4_step(
                    &mut y,
                    h,
                    &mut work,
                    |stage, state: &[f64], d: &mut [f64]| {
                        let offset = match stage {
                            crate::model::integrator::StageTime::Start => 0.0,
                            crate::model::integrator::StageTime::Middle => 0.5 * h,
                            crate::model::integrator::StageTime::End => h,
                        };
                        let a = (w * (t + offset)).sin();
                        chain.derivatives([a, 0.0], state, d);
                    },
                );
                t = (i + 1) as f64 * h;
                if i >= settle {
                    let s = SensorChain::output(&y)[0];
                    cos_sum += s * (w * t).cos();
                    sin_sum += s * (w * t).sin();
                }
            }
            // s = |H| sin(ωt + φ) = Re(H) sin ωt + Im(H) cos ωt.
            let measured = (
                2.0 * sin_sum / measure as f64,
                2.0 * cos_sum / measure as f64,
            );
            let expected = response(f);
            let error = (measured.0 - expected.0).hypot(measured.1 - expected.1);
            assert!(
                error < 1e-3 * expected.0.hypot(expected.1).max(1e-3),
                "{f} Hz: measured {measured:?}, expected {expected:?}"
            );
        }
        let mut y = vec![0.0; SENSOR_STATES];
        SensorChain::at_rest([3.0, -7.5], &mut y);
        let mut dy = vec![1.0; SENSOR_STATES];
        chain.derivatives([3.0, -7.5], &y, &mut dy);
        assert!(dy.iter().all(|&d| d == 0.0));
        assert_eq!(SensorChain::output(&y), [3.0, -7.5]);
    }
}

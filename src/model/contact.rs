//! Contact laws: Hertz line contact (Eq. 2), contact damping (Eq. 4, clamped), traction (Eqs. 5–6).
//!
//! δ^(10/9) and e^x come from the branch-free kernels of `fastmath.rs` (within 4 and 2 ulp of
//! exact; see there). Every law here is branch-free too, so the race-contact pass evaluates
//! them over chunks of contacts that vectorize (race_contacts.rs).

use super::elementary;
use super::fastmath;

/// Coefficients of the traction law k(v) = (A + B v) e^(−C v) + D, v = |slip| in m/s (Eq. 6).
const TRACTION_A: f64 = -0.04;
const TRACTION_B: f64 = 0.05;
const TRACTION_C: f64 = 0.86;
const TRACTION_D: f64 = 0.04;

/// How a contact is damped (parameter `contactDampingModel`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ContactDamping {
    /// The paper's constant c_rr [N·s/m] (Eq. 4).
    Constant(f64),
    /// A damping ratio ζ of the contact's own linearised oscillator: c = 2 ζ √(k_lin(δ) m_eff)
    /// with k_lin = dQ/dδ = (10/9) K_c δ^(1/9). It grows with the load as the stiffness does, so
    /// every contact rings down in the same number of its own periods, as a lubricated (EHL)
    /// contact, whose film damps the approach, does; c → 0 as δ → 0, so the force is
    /// continuous at contact onset.
    Ratio(f64),
}

/// The contact laws of one bearing: Hertz stiffness K_c [N/m^(10/9)], the damping model and
/// the damping constant each law needs, computed once (δ^(10/9) and e^x come from `fastmath`).
#[derive(Debug, Clone, PartialEq)]
pub struct ContactLaws {
    pub stiffness: f64,
    pub damping: ContactDamping,
    /// 2 ζ √(10/9 · K_c) for [`ContactDamping::Ratio`] (0 for the constant model), so that
    /// c = this · √(m_eff · Q/δ).
    ratio_factor: f64,
    /// c_rr for [`ContactDamping::Constant`] (0 for the ratio model).
    constant_damping: f64,
}

impl ContactLaws {
    pub fn new(stiffness: f64, damping: ContactDamping) -> Self {
        let ratio_factor = match damping {
            ContactDamping::Constant(_) => 0.0,
            ContactDamping::Ratio(zeta) => 2.0 * zeta * (10.0 / 9.0_f64).sqrt(),
        };
        ContactLaws {
            stiffness,
            damping,
            ratio_factor,
            constant_damping: match damping {
                ContactDamping::Constant(c) => c,
                ContactDamping::Ratio(_) => 0.0,
            },
        }
    }

    /// Hertz line-contact load Q = K_c δ^(10/9) for δ > 0, else 0 (Eq. 2): δ [m] → Q [N].
    #[inline(always)]
    pub fn load(&self, deflection: f64) -> f64 {
        fastmath::scaled_ten_ninths_power(deflection, self.stiffness)
    }

    /// Normal force of a damped contact N = max(Q + c δ̇, 0) [N] (Eq. 4), c the constant
    /// c_rr or, for the damping-ratio law, c = 2ζ √((10/9) (Q/δ) m), since k_lin = (10/9) K_c δ^(1/9)
    /// = (10/9) Q/δ, with the effective mass `mass` [kg] (the roller for a race contact, half of
    /// it between rollers), and the power
    /// the contact dissipates, (N − Q) δ̇ ≥ 0 [W]: c δ̇² while it pushes, −Q δ̇ while the clamp
    /// holds it at zero.
    ///
    /// δ̇ [m/s] is the rate of change of the deflection (positive while compressing), so the
    /// damping force opposes the approach. The paper's −Q + c_rr v_rb3 can turn adhesive while
    /// the bodies separate quickly; a contact can only push, so the sum is clamped at zero. No
    /// contact (δ ≤ 0), no force, whatever δ̇.
    #[inline]
    pub fn damped_normal_force(&self, deflection: f64, rate: f64, mass: f64) -> (f64, f64) {
        match self.damping {
            ContactDamping::Constant(_) => {
                self.damped_normal_force_of::<false>(deflection, rate, mass)
            }
            ContactDamping::Ratio(_) => self.damped_normal_force_of::<true>(deflection, rate, mass),
        }
    }

    /// [`ContactLaws::damped_normal_force`] for a damping model known at compile time (`RATIO`:
    /// [`ContactDamping::Ratio`], else the constant c_rr), branch-free: the race-contact pass
    /// calls it in loops that vectorize, with the model's choice taken once outside the loop.
    #[inline(always)]
    pub fn damped_normal_force_of<const RATIO: bool>(
        &self,
        deflection: f64,
        rate: f64,
        mass: f64,
    ) -> (f64, f64) {
        // Q = 0 for δ ≤ 0 (the kernel's own rule).
        let load = self.load(deflection);
        let damping = if RATIO {
            self.ratio_factor * (mass * load / deflection).sqrt()
        } else {
            self.constant_damping
        };
        let force = (load + damping * rate).max(0.0);
        // No contact, no force, whatever δ̇ (and whatever 0/δ gave the ratio law).
        let force = if deflection > 0.0 { force } else { 0.0 };
        (force, (force - load) * rate)
    }

    /// Signed traction coefficient κ(v_s) = sign(v_s) k(|v_s|) (Eqs. 5–6); the traction force
    /// on the roller is κ N along the contact tangent. k(0) = 0, so κ is continuous through zero
    /// slip. Its maximum is 0.0508 at |v_s| = 1.963 m/s.
    #[inline(always)]
    pub fn traction_coefficient(&self, slip: f64) -> f64 {
        let speed = slip.abs();
        let k = (TRACTION_A + TRACTION_B * speed) * fastmath::exp_nonpositive(-TRACTION_C * speed)
            + TRACTION_D;
        k.copysign(slip)
    }
}

/// Potential energy of the Hertz contact, ∫₀^δ K_c s^(10/9) ds = (9/19) K_c δ^(19/9) [J].
pub fn hertz_energy(stiffness: f64, deflection: f64) -> f64 {
    if deflection > 0.0 {
        9.0 / 19.0 * stiffness * elementary::pow(deflection, 19.0 / 9.0)
    } else {
        0.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn laws() -> ContactLaws {
        ContactLaws::new(5e9, ContactDamping::Constant(5.0))
    }

    #[test]
    fn traction_law_is_continuous_and_peaks_where_stated() {
        assert_eq!(laws().traction_coefficient(0.0), 0.0);
        assert!(laws().traction_coefficient(1e-9).abs() < 1e-9);
        assert_eq!(
            laws().traction_coefficient(-0.5),
            -laws().traction_coefficient(0.5)
        );
        // Maximum: d/dv [(A + B v) e^(−C v)] = 0 ⇔ v = 1/C − A/B = 1.9628 m/s.
        let v_peak = 1.0 / TRACTION_C - TRACTION_A / TRACTION_B;
        assert!((v_peak - 1.963).abs() < 1e-3);
        let k_peak = laws().traction_coefficient(v_peak);
        assert!((k_peak - 0.0508).abs() < 1e-4, "{k_peak}");
        assert!(laws().traction_coefficient(v_peak * 1.01) < k_peak);
        assert!(laws().traction_coefficient(v_peak * 0.99) < k_peak);
    }

    #[test]
    fn contact_never_pulls() {
        let m = 0.2;
        assert_eq!(laws().damped_normal_force(-1e-6, 10.0, m).0, 0.0);
        assert_eq!(laws().damped_normal_force(1e-9, -1e6, m).0, 0.0);
        let q = laws().load(1e-6);
        assert!((laws().damped_normal_force(1e-6, 0.1, m).0 - (q + 0.5)).abs() < 1e-9);
        // The damping-ratio law: never pulls, continuous at δ = 0 whatever the rate, and
        // c = 2ζ√(k_lin m) with k_lin = (10/9) K_c δ^(1/9).
        let ratio = ContactLaws::new(5e9, ContactDamping::Ratio(0.1));
        assert_eq!(ratio.damped_normal_force(-1e-12, 10.0, m).0, 0.0);
        assert_eq!(ratio.damped_normal_force(1e-9, -1e6, m).0, 0.0);
        // c ∝ δ^(1/18): continuous, if steep — at 1 m/s approach 980 N at 1 fm, under 0.1 N
        // at 1e-100 m, falling all the way.
        let mut previous = f64::INFINITY;
        for exponent in [-9, -15, -30, -60, -100] {
            let near = ratio.damped_normal_force(10f64.powi(exponent), 1.0, m).0;
            assert!(near < previous, "{near} N at 1e{exponent} m");
            previous = near;
        }
        assert!(previous < 0.1, "{previous}");
        let d: f64 = 5e-6;
        let k_lin = 10.0 / 9.0 * 5e9 * d.powf(1.0 / 9.0);
        let c = 2.0 * 0.1 * (k_lin * m).sqrt();
        let expected = ratio.load(d) + c * 0.01;
        assert!((ratio.damped_normal_force(d, 0.01, m).0 / expected - 1.0).abs() < 1e-12);
    }

    /// A roller (0.2 kg) pressed between two rigid races by 5 kN and released from a small
    /// displacement rings down with the logarithmic decrement of the chosen ζ (within 5 %), with
    /// the effective mass m_b/2 per contact that the race and roller contacts use (constants.rs).
    #[test]
    fn roller_between_races_decays_with_the_chosen_damping_ratio() {
        use super::super::integrator::{Rk4Workspace, rk4_step};
        let (k, m) = (5.26e9, 0.2);
        for zeta in [0.02, 0.05, 0.1, 0.2] {
            let laws = ContactLaws::new(k, ContactDamping::Ratio(zeta));
            let preload = (5000.0f64 / k).powf(0.9);
            // y = (x, ẋ): x the roller's displacement towards the outer race.
            let mut y = [0.01 * preload, 0.0];
            let mut work = Rk4Workspace::new(2);
            let h = 2e-8;
            let (mut peaks, mut last, mut rising) = (Vec::new(), y[0], false);
            for _ in 0..200_000 {
                rk4_step(&mut y, h, &mut work, |_, y: &[f64], dy: &mut [f64]| {
                    let outer = laws.damped_normal_force(preload + y[0], y[1], 0.5 * m).0;
                    let inner = laws.damped_normal_force(preload - y[0], -y[1], 0.5 * m).0;
                    dy[0] = y[1];
                    dy[1] = (inner - outer) / m;
                });
                if y[0] < last && rising {
                    peaks.push(last);
                }
                rising = y[0] > last;
                last = y[0];
                if peaks.len() == 4 {
                    break;
                }
            }
            assert_eq!(peaks.len(), 4, "zeta {zeta}");
            let decrement = (peaks[0] / peaks[3]).ln() / 3.0;
            let measured =
                decrement / (4.0 * std::f64::consts::PI.powi(2) + decrement.powi(2)).sqrt();
            assert!(
                (measured / zeta - 1.0).abs() < 0.05,
                "zeta {zeta}: measured {measured}"
            );
        }
    }

    /// The energy is the integral of the load: (U(δ + h) − U(δ − h)) / 2h = Q(δ).
    #[test]
    fn hertz_energy_is_the_integral_of_the_load() {
        let (k, d, h) = (5.3e9, 4e-6, 1e-10);
        let dq = (hertz_energy(k, d + h) - hertz_energy(k, d - h)) / (2.0 * h);
        assert!(
            (dq / ContactLaws::new(k, ContactDamping::Constant(0.0)).load(d) - 1.0).abs() < 1e-6
        );
    }
}

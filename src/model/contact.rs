//! Contact laws: Hertz line contact (Eq. 2), contact damping (Eq. 4, clamped), traction (Eqs. 5–6).
//!
//! δ^(10/9) and e^x come from [`FastMath`]'s tables (within 3 ulp of exact; see there), which
//! is why the laws are methods of [`ContactLaws`].

use super::fastmath::{FastMath, tables};

/// Coefficients of the traction law k(v) = (A + B v) e^(−C v) + D, v = |slip| in m/s (Eq. 6).
const TRACTION_A: f64 = -0.04;
const TRACTION_B: f64 = 0.05;
const TRACTION_C: f64 = 0.86;
const TRACTION_D: f64 = 0.04;

/// The contact laws of one bearing: Hertz stiffness K_c [N/m^(10/9)], damping c_rr [N·s/m] and
/// the tables of the powers they need.
#[derive(Debug, Clone, PartialEq)]
pub struct ContactLaws {
    pub stiffness: f64,
    pub damping: f64,
    math: &'static FastMath,
}

impl ContactLaws {
    pub fn new(stiffness: f64, damping: f64) -> Self {
        ContactLaws {
            stiffness,
            damping,
            math: tables(),
        }
    }

    /// Hertz line-contact load Q = K_c δ^(10/9) for δ > 0, else 0 (Eq. 2): δ [m] → Q [N].
    #[inline]
    pub fn load(&self, deflection: f64) -> f64 {
        self.stiffness * self.math.ten_ninths_power(deflection)
    }

    /// Normal force of a damped contact N = max(Q + c_rr δ̇, 0) [N] (Eq. 4).
    ///
    /// δ̇ [m/s] is the rate of change of the deflection (positive while compressing), so the
    /// damping force opposes the approach. The paper's −Q + c_rr v_rb3 can turn adhesive while
    /// the bodies separate quickly; a contact can only push, so the sum is clamped at zero. No
    /// contact (δ ≤ 0), no force, whatever δ̇.
    #[inline]
    pub fn damped_normal_force(&self, deflection: f64, rate: f64) -> f64 {
        if deflection > 0.0 {
            (self.load(deflection) + self.damping * rate).max(0.0)
        } else {
            0.0
        }
    }

    /// Signed traction coefficient κ(v_s) = sign(v_s) k(|v_s|) (Eqs. 5–6); the traction force
    /// on the roller is κ N along the contact tangent. k(0) = 0, so κ is continuous through zero
    /// slip. Its maximum is 0.0508 at |v_s| = 1.963 m/s.
    #[inline]
    pub fn traction_coefficient(&self, slip: f64) -> f64 {
        let speed = slip.abs();
        let k = (TRACTION_A + TRACTION_B * speed) * self.math.exp(-TRACTION_C * speed) + TRACTION_D;
        k.copysign(slip)
    }
}

/// Potential energy of the Hertz contact, ∫₀^δ K_c s^(10/9) ds = (9/19) K_c δ^(19/9) [J].
pub fn hertz_energy(stiffness: f64, deflection: f64) -> f64 {
    if deflection > 0.0 {
        9.0 / 19.0 * stiffness * deflection.powf(19.0 / 9.0)
    } else {
        0.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn laws() -> ContactLaws {
        ContactLaws::new(5e9, 5.0)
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
        assert_eq!(laws().damped_normal_force(-1e-6, 10.0), 0.0);
        assert_eq!(laws().damped_normal_force(1e-9, -1e6), 0.0);
        let q = laws().load(1e-6);
        assert!((laws().damped_normal_force(1e-6, 0.1) - (q + 0.5)).abs() < 1e-9);
    }

    /// The energy is the integral of the load: (U(δ + h) − U(δ − h)) / 2h = Q(δ).
    #[test]
    fn hertz_energy_is_the_integral_of_the_load() {
        let (k, d, h) = (5.3e9, 4e-6, 1e-10);
        let dq = (hertz_energy(k, d + h) - hertz_energy(k, d - h)) / (2.0 * h);
        assert!((dq / ContactLaws::new(k, 0.0).load(d) - 1.0).abs() < 1e-6);
    }
}

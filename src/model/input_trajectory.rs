//! Inputs that change smoothly across a communication step (docs/model.md §8, README "Coupling").
//!
//! A co-simulation master sets each input at the communication point t_k. Held over the step,
//! an input that moves (a rail profile, a bogie frame) reaches the model as a staircase; each
//! stair meets the stiff wheel–rail and roller contacts as a force step. Inside a step the model
//! therefore reads every continuous input on its Taylor polynomial about t_k,
//!
//!   u(t_k + τ) = u_k + u̇_k τ + ü_k τ²/2,
//!
//! at the time of each RK4 stage. The derivatives come from, in this order:
//! 1. `fmi2SetRealInputDerivatives` (orders 1 and 2) for this step;
//! 2. otherwise, for the three inputs that have a rate input, the rate input as the first
//!    derivative and the rate input's own first derivative (if the master set one) as the second:
//!    `frameVelocity.y/z` for `frameDisplacement.y/z`, `trackIrregularityRate` for
//!    `trackIrregularity`;
//! 3. otherwise zero (the input is held, as before input derivatives existed).
//!
//! A master that sends rate inputs but no second derivatives gets a second order all the same:
//! the second derivative of `frameDisplacement.y/z` and `trackIrregularity` is estimated from
//! the change of their rate input over the previous step, (v_k − v_(k−1))/h_(k−1)
//! ([`InputDerivatives::completed`]). Linear extrapolation alone leaves the error ü τ²/2 at each
//! step's end, a jump that meets the stiff contacts (+21 % on the wheel–rail force amplitude in
//! the measurement of issue 12); the backward difference needs no delay and brings the error to
//! the order of ü' h τ. The rate input itself is not extrapolated by the estimate, so a rate
//! that the master changes as a step (or never renews) cannot run away.
//!
//! Derivatives from the master hold for the one step that follows them and are then cleared;
//! after the step every input holds its value at the step's end, u(t_k + h), until the master
//! sets a new one. An extrapolated value is kept inside the input's accepted range.

use serde::{Deserialize, Serialize};

use super::inputs::{INPUT_COUNT, INPUT_RANGES, Inputs};

/// For each input, the index of its rate input (whose value is its first derivative), if any.
const RATE_INPUT: [Option<usize>; INPUT_COUNT] = [
    None,
    None,
    Some(4),
    Some(5),
    None,
    None,
    Some(7),
    None,
    None,
];

/// Highest derivative order `fmi2SetRealInputDerivatives` accepts.
pub const MAX_INPUT_DERIVATIVE_ORDER: i32 = 2;

impl Inputs {
    /// The inputs at τ [s] after the communication point whose values these are, extrapolated
    /// with `derivatives` and the rate inputs (module documentation).
    pub fn extrapolated(&self, derivatives: &InputDerivatives, tau: f64) -> Inputs {
        let x = self.to_array();
        let mut out = x;
        for (i, value) in out.iter_mut().enumerate() {
            let (first, second) = derivatives.slopes(i, &x);
            if first != 0.0 || second != 0.0 {
                let (lo, hi) = INPUT_RANGES[i];
                *value = (x[i] + tau * (first + 0.5 * tau * second)).clamp(lo, hi);
            }
        }
        Inputs::from_array(&out)
    }

    /// The first and second time derivatives of `trackIrregularity` at the communication point
    /// [m/s, m/s²]: the master's input derivatives, else the rate input and its derivative.
    pub fn track_irregularity_slopes(&self, derivatives: &InputDerivatives) -> (f64, f64) {
        derivatives.slopes(6, &self.to_array())
    }
}

/// Time derivatives of the continuous inputs at the communication point, as a master sets them
/// with `fmi2SetRealInputDerivatives` (orders 1 and 2; `None`: not set for this step).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct InputDerivatives {
    pub first: [Option<f64>; INPUT_COUNT],
    pub second: [Option<f64>; INPUT_COUNT],
}

/// The inputs at the start of the previous step and that step's length [s]: the history from
/// which [`InputDerivatives::completed`] estimates second derivatives.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct InputHistory {
    pub step: f64,
    pub inputs: [f64; INPUT_COUNT],
}

impl InputDerivatives {
    /// These derivatives, completed with second derivatives estimated from `history` for the
    /// inputs whose first derivative is their rate input and which have no second derivative
    /// from the master (module documentation).
    pub fn completed(&self, inputs: &Inputs, history: Option<&InputHistory>) -> InputDerivatives {
        let mut d = *self;
        let Some(history) = history.filter(|h| h.step > 0.0) else {
            return d;
        };
        let x = inputs.to_array();
        for (i, rate) in RATE_INPUT.iter().enumerate() {
            if let Some(k) = *rate
                && d.first[i].is_none()
                && d.second[i].is_none()
                && d.first[k].is_none()
            {
                d.second[i] = Some((x[k] - history.inputs[k]) / history.step);
            }
        }
        d
    }

    /// Sets the derivative of `order` (1 or 2) of input `index`; the caller has checked both.
    pub fn set(&mut self, index: usize, order: i32, value: f64) {
        match order {
            1 => self.first[index] = Some(value),
            _ => self.second[index] = Some(value),
        }
    }

    /// Whether the inputs `inputs` move over a step with these derivatives.
    pub fn moves(&self, inputs: &Inputs) -> bool {
        let x = inputs.to_array();
        (0..INPUT_COUNT).any(|i| self.slopes(i, &x) != (0.0, 0.0))
    }

    /// (first, second) time derivative used for input `i` with input values `x`.
    fn slopes(&self, i: usize, x: &[f64; INPUT_COUNT]) -> (f64, f64) {
        let rate = RATE_INPUT[i];
        let first = self.first[i].or_else(|| rate.map(|k| x[k])).unwrap_or(0.0);
        let second = self.second[i]
            .or_else(|| rate.and_then(|k| self.first[k]))
            .unwrap_or(0.0);
        (first, second)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::inputs::Input;

    /// The polynomial of each source, which source wins, and the range clamp.
    #[test]
    fn extrapolation_follows_the_documented_precedence() {
        let inputs = Inputs {
            frame_displacement: [0.001, 0.002],
            frame_velocity: [0.1, -0.2],
            track_irregularity: 1e-4,
            track_irregularity_rate: 0.05,
            ..Inputs::default()
        };
        let none = InputDerivatives::default();
        let tau = 1e-3;
        // Rate inputs only: first order from the rate input.
        let a = inputs.extrapolated(&none, tau);
        assert_eq!(a.frame_displacement[0], 0.001 + tau * 0.1);
        assert_eq!(a.frame_displacement[1], 0.002 + tau * -0.2);
        assert_eq!(a.track_irregularity, 1e-4 + tau * 0.05);
        assert_eq!(a.shaft_speed, inputs.shaft_speed);
        assert_eq!(a.frame_velocity, inputs.frame_velocity);
        // The master's derivatives win over the rate input; the rate input's derivative is the
        // second derivative of its displacement; every input follows its own derivatives.
        let mut d = InputDerivatives::default();
        d.set(6, 1, 0.07);
        d.set(6, 2, 3.0);
        d.set(5, 1, 40.0); // frame acceleration along z
        d.set(0, 1, 100.0); // shaft run-up
        let b = inputs.extrapolated(&d, tau);
        assert_eq!(b.track_irregularity, 1e-4 + tau * (0.07 + 0.5 * tau * 3.0));
        assert_eq!(
            b.frame_displacement[1],
            0.002 + tau * (-0.2 + 0.5 * tau * 40.0)
        );
        assert_eq!(b.frame_velocity[1], -0.2 + tau * 40.0);
        assert_eq!(b.shaft_speed, inputs.shaft_speed + tau * 100.0);
        assert_eq!(inputs.track_irregularity_slopes(&d), (0.07, 3.0));
        assert_eq!(inputs.track_irregularity_slopes(&none), (0.05, 0.0));
        // Clamped to the accepted range: a wheel-rail force never goes negative.
        let mut e = InputDerivatives::default();
        e.set(8, 1, -1e9);
        assert_eq!(inputs.extrapolated(&e, tau).wheel_rail_force, 0.0);
        assert!(!none.moves(&Inputs::default()));
        assert!(none.moves(&inputs));
        // The second derivative estimated from the rate input's history, only where the master
        // gave none; the rate input itself stays held.
        let history = InputHistory {
            step: 1e-3,
            inputs: Inputs {
                track_irregularity_rate: 0.04,
                frame_velocity: [0.1, -0.25],
                ..inputs
            }
            .to_array(),
        };
        let c = d.completed(&inputs, Some(&history));
        assert_eq!(c.second[2], Some((0.1 - 0.1) / 1e-3));
        assert_eq!(c.second[6], Some(3.0)); // the master's
        assert_eq!(c.second[3], None); // frameVelocity.z has the master's derivative
        let c = none.completed(&inputs, Some(&history));
        assert_eq!(c.second[6], Some((0.05 - 0.04) / 1e-3));
        assert_eq!(c.second[3], Some((-0.2 - -0.25) / 1e-3));
        let e = inputs.extrapolated(&c, tau);
        assert_eq!(e.frame_velocity, inputs.frame_velocity);
        assert_eq!(none.completed(&inputs, None), none);
        // Array round trip, and the enum in array order.
        assert_eq!(Inputs::from_array(&inputs.to_array()), inputs);
        for (i, input) in Input::ALL.iter().enumerate() {
            assert_eq!(*input as usize, i);
        }
        assert_eq!(
            inputs.to_array()[Input::TrackIrregularityRate as usize],
            0.05
        );
    }
}

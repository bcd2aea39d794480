//! Classical fourth-order Runge–Kutta with a fixed step, on preallocated buffers.

/// Scratch buffers for one RK4 step, made once at initialization: a step allocates nothing.
#[derive(Debug, Clone, Default)]
pub struct Rk4Workspace {
    k1: Vec<f64>,
    k2: Vec<f64>,
    k3: Vec<f64>,
    k4: Vec<f64>,
    stage: Vec<f64>,
}

impl Rk4Workspace {
    /// Buffers for a state of `len` values.
    pub fn new(len: usize) -> Self {
        Rk4Workspace {
            k1: vec![0.0; len],
            k2: vec![0.0; len],
            k3: vec![0.0; len],
            k4: vec![0.0; len],
            stage: vec![0.0; len],
        }
    }
}

/// Time of an RK4 stage within its step: the start, the middle (stages 2 and 3) or the end.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StageTime {
    Start,
    Middle,
    End,
}

/// A right-hand side ẏ = f(t, y): `evaluate(time, y, dy)` writes the derivative of `y` at the
/// stage time `time` into `dy`. Closures are right-hand sides; the model's is a struct whose
/// `#[inline(always)]` method inlines into each instruction-set copy of the step
/// (`crate::dispatch_unsafe`), where a closure's body, called from four places, was compiled
/// once, for the baseline, and called from the copies.
pub trait RightHandSide {
    fn evaluate(&mut self, time: StageTime, y: &[f64], dy: &mut [f64]);
}

impl<F: FnMut(StageTime, &[f64], &mut [f64])> RightHandSide for F {
    #[inline(always)]
    fn evaluate(&mut self, time: StageTime, y: &[f64], dy: &mut [f64]) {
        self(time, y, dy)
    }
}

/// One classical RK4 step of size `h` for ẏ = f(t, y), in place:
/// y ← y + h/6 (k1 + 2 k2 + 2 k3 + k4). The four stages run in a loop with one call of `f`, so
/// that an inlined right-hand side appears once in the code, not four times; the arithmetic is
/// the same, operation for operation.
#[inline(always)]
pub fn rk4_step<F: RightHandSide>(y: &mut [f64], h: f64, work: &mut Rk4Workspace, mut f: F) {
    let Rk4Workspace {
        k1,
        k2,
        k3,
        k4,
        stage,
    } = work;
    for k in 0..4 {
        let (time, slope) = match k {
            0 => (StageTime::Start, &mut *k1),
            1 => (StageTime::Middle, &mut *k2),
            2 => (StageTime::Middle, &mut *k3),
            _ => (StageTime::End, &mut *k4),
        };
        f.evaluate(time, if k == 0 { y } else { stage }, slope);
        // The next stage's state: y + h/2 k1, y + h/2 k2, y + h k3.
        let (factor, previous) = match k {
            0 => (0.5 * h, &*k1),
            1 => (0.5 * h, &*k2),
            2 => (h, &*k3),
            _ => break,
        };
        stage_state(stage, y, factor, previous);
    }
    combine(y, h / 6.0, [k1, k2, k3, k4]);
}

/// stage ← y + factor · slope. The slices are arguments of their own, so the compiler knows
/// they do not overlap and vectorizes the loop without run-time overlap checks (taken from
/// the workspace's fields inside one function, they were checked on every stage).
#[inline(always)]
fn stage_state(stage: &mut [f64], y: &[f64], factor: f64, slope: &[f64]) {
    let n = stage.len();
    let (y, slope) = (&y[..n], &slope[..n]);
    for j in 0..n {
        stage[j] = y[j] + factor * slope[j];
    }
}

/// y ← y + sixth (k1 + 2 (k2 + k3) + k4), the slices as in [`stage_state`].
#[inline(always)]
fn combine(y: &mut [f64], sixth: f64, [k1, k2, k3, k4]: [&[f64]; 4]) {
    let n = y.len();
    let (k1, k2, k3, k4) = (&k1[..n], &k2[..n], &k3[..n], &k4[..n]);
    for j in 0..n {
        y[j] += sixth * (k1[j] + 2.0 * (k2[j] + k3[j]) + k4[j]);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The stability margin of the substep limit (parameters.rs): for a damped oscillator with
    /// damping ratio 0 ≤ ζ ≤ 1, every |hλ| ≤ 2.0 is inside RK4's stability region.
    #[test]
    fn stable_for_damping_ratios_up_to_one_at_the_limit() {
        for k in 0..=100 {
            let zeta = k as f64 / 100.0;
            let (re, im) = (-zeta, (1.0 - zeta * zeta).max(0.0).sqrt());
            for j in 1..=200 {
                let h = 2.0 * j as f64 / 200.0;
                // R(z) = 1 + z + z²/2 + z³/6 + z⁴/24 for z = h λ, in complex arithmetic.
                let z = (h * re, h * im);
                let mul =
                    |a: (f64, f64), b: (f64, f64)| (a.0 * b.0 - a.1 * b.1, a.0 * b.1 + a.1 * b.0);
                let z2 = mul(z, z);
                let z3 = mul(z2, z);
                let z4 = mul(z3, z);
                let r = (
                    1.0 + z.0 + z2.0 / 2.0 + z3.0 / 6.0 + z4.0 / 24.0,
                    z.1 + z2.1 / 2.0 + z3.1 / 6.0 + z4.1 / 24.0,
                );
                assert!(r.0.hypot(r.1) <= 1.0, "zeta {zeta}, h omega {h}");
            }
        }
    }

    /// Harmonic oscillator: the one-step error of RK4 is O(h⁵), the global error O(h⁴).
    #[test]
    fn fourth_order_on_an_oscillator() {
        let run = |h: f64| {
            let mut y = [1.0, 0.0];
            let mut work = Rk4Workspace::new(2);
            let steps = (1.0 / h).round() as usize;
            for _ in 0..steps {
                rk4_step(&mut y, h, &mut work, |_, y: &[f64], dy: &mut [f64]| {
                    dy[0] = y[1];
                    dy[1] = -y[0];
                });
            }
            (y[0] - 1f64.cos()).abs()
        };
        let ratio = run(0.02) / run(0.01);
        assert!((ratio - 16.0).abs() < 0.5, "{ratio}");
    }
}

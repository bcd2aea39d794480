//! Quasi-static equilibrium at the end of initialization (docs/model.md §9).
//!
//! The paper starts from the undeformed geometry; with c_rr = 5 N·s/m (≈ 1e-4 of critical) and
//! an undamped wheel–rail contact that leaves a start-up transient lasting seconds. Instead the
//! ring offsets and roller radial positions are solved so that, with the rollers at their
//! kinematic orbital and spin speeds, every radial force balances:
//!
//! - roller j: e_r·(N_i n_i − N_o n_o) + m_b r_j θ̇² − m_b g sin θ_j = 0 (Eq. 28, radial part,
//!   ṙ = r̈ = 0), solved by bisection in r_j: the left side falls monotonically with r_j;
//! - outer ring: Σ N_o n_o − k_o (q_o − q_f) − (0, m_o g + W) = 0 (Eq. 26);
//! - inner ring: −Σ N_i n_i + (0, P0 − m_r g) = 0 (Eq. 27 with P = P0),
//!
//! by Newton's method on the four ring coordinates (finite-difference Jacobian, backtracking).
//! The inner-ring height found is the zero of the wheel–rail deflection, so P = P0 at rest.
//! The rollers are placed about the outer-ring centre (docs/model.md §8), wherever the support and
//! the frame inputs put the rings: an offset bearing starts on the same steady state.
//! Tangential forces (gravity along e_θ) are not balanced: a cageless roller is free to
//! accelerate along its orbit, and does.

use nalgebra::{Matrix4, Vector4};

use super::api::Model;
use super::constants::{Constants, wheel_rail_force};
use super::declared::WheelRailMode;
use super::defects::{inner_race_angle, outer_race_angle, roller_angles};
use super::elementary;
use super::error::ModelError;
use super::input_trajectory::InputDerivatives;
use super::inputs::{Input, Inputs};
use super::layout::{
    DISTANCE, INNER_ANGLE, INNER_VZ, INNER_Y, INNER_Z, OUTER_VZ, OUTER_Y, OUTER_Z,
};
use super::parameters::{GRAVITY, MAX_ROLLERS};
use super::track::TrackSource;

const MAX_NEWTON_ITERATIONS: usize = 60;

/// Static radial force on a roller at radius `r` and azimuth (sin, cos) about the outer-ring
/// centre (docs/model.md §8), with the inner-ring centre at `inner_centre` relative to it, and the
/// contact loads (inner, outer) with their normals.
struct RollerContacts {
    radial_force: f64,
    inner: (f64, [f64; 2]),
    outer: (f64, [f64; 2]),
}

fn roller_contacts(
    c: &Constants,
    roller: &RollerAtRest,
    r: f64,
    centrifugal: f64,
    gravity: f64,
    inner_centre: [f64; 2],
) -> RollerContacts {
    let sin_cos = roller.sin_cos;
    let (s, co) = sin_cos;
    let p = [r * co, r * s];
    let normal = |centre: [f64; 2]| {
        let d = [p[0] - centre[0], p[1] - centre[1]];
        let dist = (d[0] * d[0] + d[1] * d[1]).sqrt();
        (dist, [d[0] / dist, d[1] / dist])
    };
    let (di, ni) = normal(inner_centre);
    let (d_o, no) = (r, [co, s]);
    let qi = c
        .contact
        .load(c.inner_radius + c.roller_radius - di - roller.inner_reduction);
    let qo = c
        .contact
        .load(d_o + c.roller_radius - c.outer_radius - roller.outer_reduction);
    let f = [qi * ni[0] - qo * no[0], qi * ni[1] - qo * no[1]];
    RollerContacts {
        radial_force: f[0] * co + f[1] * s + centrifugal - c.roller_mass * gravity * s,
        inner: (qi, ni),
        outer: (qo, no),
    }
}

/// A roller at t = 0: (sin θ, cos θ) and the defect reductions of its inner and outer
/// deflections [m] (Eqs. 14–24 at θ_i = 0 and η = 0).
#[derive(Debug, Clone, Copy, Default)]
struct RollerAtRest {
    sin_cos: (f64, f64),
    inner_reduction: f64,
    outer_reduction: f64,
}

impl RollerAtRest {
    fn new(c: &Constants, j: usize, azimuth: f64) -> Self {
        let mut roller = RollerAtRest {
            sin_cos: elementary::sin_cos(azimuth),
            ..Default::default()
        };
        if let Some((shape, position)) = c.defects.outer {
            roller.outer_reduction += shape.reduction(outer_race_angle(azimuth, position), 0.0).0;
        }
        if let Some((shape, position)) = c.defects.inner {
            roller.inner_reduction += shape
                .reduction(inner_race_angle(azimuth, 0.0, position), 0.0)
                .0;
        }
        if let Some((k, outer, inner)) = c.defects.roller
            && k == j
        {
            let (eta_outer, eta_inner) = roller_angles(azimuth, azimuth);
            roller.outer_reduction += outer.reduction(eta_outer, 0.0).0;
            roller.inner_reduction += inner.reduction(eta_inner, 0.0).0;
        }
        roller
    }
}

/// Solves the radial position of one roller by bisection (the radial force falls with r).
fn roller_radius(
    c: &Constants,
    roller: &RollerAtRest,
    orbital_speed: f64,
    gravity: f64,
    inner_centre: [f64; 2],
) -> f64 {
    let span = c.roller_radius * 0.05
        + (inner_centre[0] * inner_centre[0] + inner_centre[1] * inner_centre[1]).sqrt();
    let (mut lo, mut hi) = (c.pitch_radius - span, c.pitch_radius + span);
    let force = |r: f64| {
        let centrifugal = c.roller_mass * r * orbital_speed * orbital_speed;
        roller_contacts(c, roller, r, centrifugal, gravity, inner_centre).radial_force
    };
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        if force(mid) > 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

/// What the bearing carries at t = 0: the wheel–rail force and the gravity felt in the frame
/// that moves with the rail, g + (rail acceleration).
#[derive(Clone, Copy)]
struct Start {
    orbital_speed: f64,
    wheel_rail: f64,
    gravity: f64,
}

/// Ring force residuals [N] for ring coordinates x = (y_o, z_o, y_r, z_r); fills `radii`.
fn residual(
    c: &Constants,
    inputs: &Inputs,
    rollers: &[RollerAtRest],
    start: Start,
    x: &Vector4<f64>,
    radii: &mut [f64],
) -> Vector4<f64> {
    let Start {
        orbital_speed,
        wheel_rail,
        gravity,
    } = start;
    // Rollers about the outer-ring centre: only the rings' relative position matters to them.
    let inner_centre = [x[2] - x[0], x[3] - x[1]];
    let mut outer = [0.0f64; 2];
    let mut inner = [0.0f64; 2];
    for (j, roller) in rollers.iter().enumerate() {
        let r = roller_radius(c, roller, orbital_speed, gravity, inner_centre);
        radii[j] = r;
        let centrifugal = c.roller_mass * r * orbital_speed * orbital_speed;
        let contacts = roller_contacts(c, roller, r, centrifugal, gravity, inner_centre);
        let (qo, no) = contacts.outer;
        let (qi, ni) = contacts.inner;
        outer[0] += qo * no[0];
        outer[1] += qo * no[1];
        inner[0] -= qi * ni[0];
        inner[1] -= qi * ni[1];
    }
    let support = [
        -c.support_stiffness * (x[0] - inputs.frame_displacement[0]),
        -c.support_stiffness * (x[1] - inputs.frame_displacement[1]),
    ];
    Vector4::new(
        outer[0] + support[0],
        outer[1] + support[1] - c.outer_mass * gravity - inputs.car_body_load,
        inner[0],
        inner[1] + wheel_rail - c.inner_mass * gravity,
    )
}

impl Model {
    /// Places the model in its quasi-static equilibrium (see the module documentation) for the
    /// inputs at t = 0 and their time derivatives `derivatives` (the rail's velocity).
    pub(super) fn settle(&mut self, derivatives: &InputDerivatives) -> Result<(), ModelError> {
        let c = self.constants.clone();
        let inputs = self.inputs;
        let n = c.layout.n;
        let p0 = match c.wheel_rail_mode {
            WheelRailMode::Hertz => self.derived.static_wheel_load,
            WheelRailMode::External => inputs.wheel_rail_force,
        };
        let (orbital_speed, spin_rate) = c.kinematic_speeds(inputs.shaft_speed);
        // The rail may be moving at t = 0: on a generated track the vehicle has been running on
        // it before, rising at dTI/dt = V dz/dx; on an external track the master says how fast
        // and how it accelerates (input derivatives, or `trackIrregularityRate` and its
        // derivative). The whole bearing moves with the rail: it starts with the rail's
        // velocity, and in equilibrium in the frame that accelerates with the rail (gravity
        // g + a), the support at its static deflection, so the wheel carries P0 + M a. (Starting
        // at rest on a moving rail hits the undamped wheel-rail contact and rings for a fraction
        // of a second.) The rollers, described relative to the outer ring (docs/model.md §8), keep
        // their kinematic speeds.
        let (rise, rise_rate) = match (c.wheel_rail_mode, c.track_source) {
            (WheelRailMode::Hertz, TrackSource::External) => {
                inputs.track_irregularity_slopes(derivatives)
            }
            (WheelRailMode::Hertz, _) => (c.track_rate(&inputs, 0.0), 0.0),
            (WheelRailMode::External, _) => (0.0, 0.0),
        };
        let bearing_mass = c.outer_mass + c.inner_mass + n as f64 * c.roller_mass;
        let start = Start {
            orbital_speed,
            wheel_rail: p0 + bearing_mass * rise_rate,
            gravity: GRAVITY + rise_rate,
        };
        if start.wheel_rail <= 0.0 {
            return Err(ModelError::InvalidInput {
                input: Input::TrackIrregularity,
                value: rise_rate,
                rule: format!(
                    "the rail's acceleration at t = 0 (its second time derivative, m/s²) must \
                     exceed -P0/M = {:.3} m/s², else the wheel cannot follow the rail",
                    -p0 / bearing_mass
                ),
            });
        }
        let mut rollers = [RollerAtRest::default(); MAX_ROLLERS];
        let step = std::f64::consts::TAU / n as f64;
        let first = self.parameters.first_roller_azimuth;
        for (j, roller) in rollers.iter_mut().enumerate().take(n) {
            *roller = RollerAtRest::new(&c, j, first + step * j as f64);
        }
        let angles = &rollers[..n];
        let mut radii = [0.0f64; MAX_ROLLERS];

        // Initial guess: support deflection of the load balance, inner ring raised by the
        // Stribeck deflection at the load-zone centre (docs/model.md §11).
        let total_weight = bearing_mass * start.gravity;
        let p0 = start.wheel_rail;
        let support_z = inputs.frame_displacement[1]
            + (p0 - inputs.car_body_load - total_weight) / c.support_stiffness;
        let radial_load = (p0 - c.inner_mass * start.gravity).abs();
        let q_max = 4.08 * radial_load / n as f64;
        let approach = 2.0 * elementary::pow(q_max / c.contact.stiffness, 0.9)
            + 0.5 * self.derived.radial_clearance;
        let mut x = Vector4::new(
            inputs.frame_displacement[0],
            support_z,
            inputs.frame_displacement[0],
            support_z + approach.copysign(p0 - c.inner_mass * start.gravity),
        );

        let scale = p0.max(inputs.car_body_load).max(total_weight);
        let tolerance = 1e-10 * scale;
        let mut r = residual(&c, &inputs, angles, start, &x, &mut radii);
        let mut iterations = 0;
        while r.amax() > tolerance {
            if iterations == MAX_NEWTON_ITERATIONS {
                return Err(ModelError::EquilibriumFailed {
                    iterations,
                    residual: r.amax(),
                });
            }
            iterations += 1;
            let mut jacobian = Matrix4::zeros();
            let h = 1e-10;
            for k in 0..4 {
                let mut xk = x;
                xk[k] += h;
                let rk = residual(&c, &inputs, angles, start, &xk, &mut radii);
                jacobian.set_column(k, &((rk - r) / h));
            }
            let Some(dx) = jacobian.lu().solve(&(-r)) else {
                return Err(ModelError::EquilibriumFailed {
                    iterations,
                    residual: r.amax(),
                });
            };
            // Backtracking: halve the step until the residual falls.
            let mut t = 1.0;
            let limit = c.roller_radius * 1e-3;
            let dx_max = dx.amax();
            if dx_max > limit {
                t = limit / dx_max;
            }
            let mut accepted = false;
            for _ in 0..40 {
                let trial = x + dx * t;
                let rt = residual(&c, &inputs, angles, start, &trial, &mut radii);
                if rt.amax() < r.amax() {
                    x = trial;
                    r = rt;
                    accepted = true;
                    break;
                }
                t *= 0.5;
            }
            if !accepted {
                // No further descent possible at this precision.
                break;
            }
        }
        if r.amax() > 1e-6 * scale {
            return Err(ModelError::EquilibriumFailed {
                iterations,
                residual: r.amax(),
            });
        }
        // Final roller radii for the accepted ring position.
        residual(&c, &inputs, angles, start, &x, &mut radii);

        let l = c.layout;
        let y = &mut self.state;
        y.iter_mut().for_each(|v| *v = 0.0);
        y[OUTER_Y] = x[0];
        y[OUTER_Z] = x[1];
        y[INNER_Y] = x[2];
        y[INNER_Z] = x[3];
        for j in 0..n {
            let theta = first + step * j as f64;
            y[l.radius(j)] = radii[j];
            y[l.azimuth(j)] = theta;
            y[l.orbital_rate(j)] = orbital_speed;
            y[l.spin(j)] = theta;
            y[l.spin_rate(j)] = spin_rate;
        }
        debug_assert_eq!(c.layout.len(), y.len());
        y[OUTER_VZ] = rise;
        y[INNER_VZ] = rise;
        // The zero of the wheel–rail deflection: the bracket of Eq. 13 is P0^(2/3) where the
        // static load P0 is carried, so here, carrying P0 + M a, z_r − z_ref = TI(0) −
        // G (P_start^(2/3) − P0^(2/3)) (= TI(0) on a rail that does not accelerate).
        let irregularity = c.rail_under_wheel(&inputs, 0.0, y[INNER_ANGLE]);
        self.reference_z = x[3] - irregularity
            + c.wheel_rail_constant * (elementary::pow(p0, 2.0 / 3.0) - c.static_load_two_thirds);
        // A flexible track starts at rest under the same load, its rail lowered by w_r: the
        // reference rises by w_r so that the bracket, which lowers it again (Constants::
        // wheel_reference), is the same.
        if let Some(track) = &c.flexible_track {
            let at = l.track();
            let rest = track.at_rest(p0, y[DISTANCE]);
            y[at..at + rest.len()].copy_from_slice(&rest);
            self.reference_z += rest[0];
        }
        debug_assert!(
            c.wheel_rail_mode == WheelRailMode::External
                || (wheel_rail_force(c.wheel_rail_bracket(
                    irregularity,
                    x[3],
                    c.wheel_reference(self.reference_z, y)
                )) - p0)
                    .abs()
                    < 1e-6 * p0
        );
        self.start_sensor_at_rest();
        Ok(())
    }
}

//! The state vector's layout: the ring states, then the roller states as arrays (one array per
//! quantity), the energy account and the measurement chain.
//!
//! State vector (first-order, 10 + 6 N_b + 2 values), roller data laid out as arrays (one array per
//! quantity) so the loops over rollers read contiguous memory:
//!
//! | index | value |
//! |---|---|
//! | 0, 1 / 2, 3 | outer ring y_o, z_o [m] / ẏ_o, ż_o [m/s] |
//! | 4, 5 / 6, 7 | inner ring y_r, z_r [m] / ẏ_r, ż_r [m/s] |
//! | 8 | inner ring rotation angle θ_i [rad] (θ̇_i = ω_i, the shaft-speed input) |
//! | 9 | distance travelled x [m] (ẋ = V = ω_i R, R the wheel radius) |
//! | 10 + j | roller j radial position r_j about the outer-ring centre [m] |
//! | 10 + N + j | ṙ_j [m/s] |
//! | 10 + 2N + j | orbital angle θ_j about the outer-ring centre [rad] |
//! | 10 + 3N + j | orbital speed θ̇_j [rad/s] |
//! | 10 + 4N + j | absolute spin angle φ_j about +X [rad] |
//! | 10 + 5N + j | absolute spin rate ω_b,j [rad/s] |
//! | 10 + 6N | work done by the shaft drive W [J] (accounting: Ẇ = M_drive ω_i) |
//! | 10 + 6N + 1 | energy dissipated D [J] (contact damping, traction slip, support damper) |
//! | 10 + 6N + 2 … + 13 | measurement chain (sensor.rs): per axis Y then Z, (x_k, ẋ_k) of its three sections |
//! | 10 + 6N + 14 … + 17 | flexible track only (flexible_track.rs): w_r, ẇ_r, w_s, ẇ_s [m, m/s] |
//!
//! Ring states are absolute (inertial): displacements from the FMU's origin, where the support's
//! frame sits at zero frame displacement. Roller states are relative to the outer ring (housing):
//! polar coordinates about its centre in a frame that translates with it without rotating
//! (docs/model.md §8, Gupta's formulation), so a rigid offset of the bearing changes nothing but the
//! ring coordinates. The wheel–rail deflection is measured from the static equilibrium found at
//! initialization (docs/model.md §4).

use super::sensor::SENSOR_STATES;

pub(super) const OUTER_Y: usize = 0;
pub(super) const OUTER_Z: usize = 1;
pub(super) const OUTER_VY: usize = 2;
pub(super) const OUTER_VZ: usize = 3;
pub(super) const INNER_Y: usize = 4;
pub(super) const INNER_Z: usize = 5;
pub(super) const INNER_VY: usize = 6;
pub(super) const INNER_VZ: usize = 7;
pub(super) const INNER_ANGLE: usize = 8;
pub(super) const DISTANCE: usize = 9;
/// Number of ring states before the roller arrays.
pub(super) const RING_STATES: usize = 10;

/// Offsets of the roller arrays in the state vector for N rollers.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct RollerLayout {
    pub n: usize,
    /// Whether the state carries the flexible track's [`TRACK_STATES`] states (at the end, so
    /// that without them the layout is the rigid rail's).
    pub track: bool,
}

/// States of the flexible track under the wheel: rail and sleeper deflections and their rates.
pub(super) const TRACK_STATES: usize = 4;

impl RollerLayout {
    pub fn radius(self, j: usize) -> usize {
        RING_STATES + j
    }
    pub fn radial_rate(self, j: usize) -> usize {
        RING_STATES + self.n + j
    }
    pub fn azimuth(self, j: usize) -> usize {
        RING_STATES + 2 * self.n + j
    }
    pub fn orbital_rate(self, j: usize) -> usize {
        RING_STATES + 3 * self.n + j
    }
    pub fn spin(self, j: usize) -> usize {
        RING_STATES + 4 * self.n + j
    }
    pub fn spin_rate(self, j: usize) -> usize {
        RING_STATES + 5 * self.n + j
    }
    /// One past the last roller state.
    pub fn rollers_end(self) -> usize {
        RING_STATES + 6 * self.n
    }
    /// Work done by the shaft drive since initialization [J] (an accounting state).
    pub fn drive_work(self) -> usize {
        RING_STATES + 6 * self.n
    }
    /// Energy dissipated by contact damping, traction slip and the support damper [J].
    pub fn dissipated(self) -> usize {
        RING_STATES + 6 * self.n + 1
    }
    /// First of the [`SENSOR_STATES`] states of the measurement chain (sensor.rs).
    pub fn sensor(self) -> usize {
        RING_STATES + 6 * self.n + 2
    }
    /// First of the [`TRACK_STATES`] states of the flexible track (if `track`).
    pub fn track(self) -> usize {
        RING_STATES + 6 * self.n + 2 + SENSOR_STATES
    }
    pub fn len(self) -> usize {
        self.track() + if self.track { TRACK_STATES } else { 0 }
    }
}

//! Equations of motion of the bearing system (Eqs. 1–6, 13, 26–29; docs/model.md §2–5, §8–9).
//!
//! Frames (docs/model.md §1): Y horizontal, Z vertical up (gravity −Z), X = Y × Z the shaft axis.
//! Roller azimuth θ from +Y towards +Z; e_r = (cos θ, sin θ), e_θ = (−sin θ, cos θ). With no tilt
//! and no skew (the paper's assumption 3) the Cardan chain of Eqs. 7–10 is exact 2-D vector
//! algebra in the plane, done here with the exact contact normals.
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
//!
//! Ring states are absolute (inertial): displacements from the FMU's origin, where the support's
//! frame sits at zero frame displacement. Roller states are relative to the outer ring (housing):
//! polar coordinates about its centre in a frame that translates with it without rotating
//! (docs/model.md §8, Gupta's formulation), so a rigid offset of the bearing changes nothing but the
//! ring coordinates. The wheel–rail deflection is measured from the static equilibrium found at
//! initialization (docs/model.md §4).

use serde::{Deserialize, Serialize};

use super::contact::{ContactDamping, ContactLaws, hertz_energy};
use super::defects::{DefectShape, Defects, inner_race_angle, outer_race_angle, roller_angles};
use super::elementary;
use super::error::ModelError;
use super::frequencies::Frequencies;
use super::input_trajectory::InputDerivatives;
use super::integrator::{RightHandSide, Rk4Workspace, StageTime, rk4_step};
use super::parameters::{
    ContactDampingModel, Derived, GRAVITY, Inputs, MAX_ROLLERS, Parameters, WheelRailMode,
};
use super::sensor::{SENSOR_STATES, SensorChain};
use super::track::{TrackProfile, TrackSource};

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
}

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
    pub fn len(self) -> usize {
        RING_STATES + 6 * self.n + 2 + SENSOR_STATES
    }
}

/// Motion of a ring centre in (y, z): displacement [m], velocity [m/s], acceleration [m/s²].
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct RingMotion {
    pub displacement: [f64; 2],
    pub velocity: [f64; 2],
    /// From the equations of motion at the communication point (not differenced).
    pub acceleration: [f64; 2],
}

/// State of one roller: radial position r [m], ṙ [m/s], orbital angle θ (unwrapped) [rad],
/// θ̇ [rad/s], absolute spin angle φ [rad] and rate ω_b [rad/s] about +X.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RollerState {
    pub radius: f64,
    pub radial_rate: f64,
    pub azimuth: f64,
    pub orbital_rate: f64,
    pub spin: f64,
    pub spin_rate: f64,
}

/// Everything observable at a communication point.
#[derive(Debug, Clone, PartialEq)]
pub struct Outputs {
    /// Outer ring + housing.
    pub outer_ring: RingMotion,
    /// Inner ring + half wheelset.
    pub inner_ring: RingMotion,
    /// Wheel–rail normal force P (Eq. 13) [N], pushing the wheelset up; 0 when contact is lost.
    pub wheel_rail_force: f64,
    /// True when the wheel–rail contact is lost now or was lost at any substep of the last step.
    pub wheel_rail_contact_lost: bool,
    /// Force (y, z) the support spring-damper exerts on the housing [N]; the frame (bogie)
    /// receives the opposite.
    pub support_force: [f64; 2],
    /// Mean orbital speed of the rollers (cage speed) [rad/s].
    pub cage_speed: f64,
    /// Torque about +X the shaft drive must supply to hold the prescribed speed against the
    /// roller traction on the inner ring [N·m].
    pub friction_torque: f64,
    /// Smallest surface gap between neighbouring rollers [m] (negative: they are in contact).
    pub minimum_roller_gap: f64,
    /// Normal load of roller k on the inner race [N] (0 beyond the roller count).
    pub roller_inner_load: [f64; MAX_ROLLERS],
    /// Normal load of roller k on the outer race [N].
    pub roller_outer_load: [f64; MAX_ROLLERS],
    /// Orbital angle θ of roller k in [0, 2π) [rad].
    pub roller_azimuth: [f64; MAX_ROLLERS],
    /// Characteristic frequencies at the current shaft speed.
    pub frequencies: Frequencies,
    /// Track irregularity TI under the wheel [m] (positive up: a rise of the rail).
    pub track_irregularity_at_wheel: f64,
    /// Vehicle speed V = ω_i R [m/s].
    pub vehicle_speed: f64,
    /// Distance travelled x = ∫ V dt since initialization [m].
    pub distance: f64,
    /// The housing acceleration (Y, Z) through the accelerometer and the anti-alias filter
    /// (sensor.rs) [m/s²].
    pub sensor_acceleration: [f64; 2],
}

/// Constants of the equations of motion, computed once from parameters and derived values.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Constants {
    pub layout: RollerLayout,
    /// Hertz stiffness, damping and traction of every contact (Eqs. 2, 4–6).
    pub contact: ContactLaws,
    pub roller_radius: f64,
    pub roller_diameter: f64,
    /// d_b² (1 + 1e-12): two rollers whose centres are closer than its square root may touch
    /// (the margin keeps a touching pair from being missed by the squared-distance test).
    pub pair_contact_limit: f64,
    pub inner_radius: f64,
    pub outer_radius: f64,
    pub pitch_radius: f64,
    pub roller_mass: f64,
    /// Effective mass of every roller contact for the damping-ratio law, m_b/2: a loaded roller
    /// between the two races (two equal contacts on one mass) and two rollers against each
    /// other (reduced mass m_b/2) then both ring down with the chosen ζ.
    pub contact_mass: f64,
    pub roller_inertia: f64,
    pub inner_mass: f64,
    pub outer_mass: f64,
    pub support_stiffness: f64,
    pub support_damping: f64,
    pub wheel_rail_constant: f64,
    /// P0^(2/3) [N^(2/3)].
    pub static_load_two_thirds: f64,
    pub traction: bool,
    pub defects: Defects,
    pub wheel_radius: f64,
    pub track_source: TrackSource,
    /// The generated profile when the track source is a spectrum.
    pub track: Option<TrackProfile>,
    pub wheel_rail_mode: WheelRailMode,
    /// The accelerometer and anti-alias filter on the housing acceleration.
    pub sensor: SensorChain,
}

impl Constants {
    pub fn new(parameters: &Parameters, derived: &Derived) -> Constants {
        Constants {
            wheel_radius: parameters.wheel_radius,
            track_source: parameters.track_source,
            track: parameters.track_profile(derived),
            wheel_rail_mode: parameters.wheel_rail_mode,
            sensor: SensorChain::new(
                parameters.sensor_bandwidth,
                parameters.sensor_anti_alias_cutoff,
            ),
            layout: RollerLayout {
                n: parameters.roller_count,
            },
            contact: ContactLaws::new(
                derived.contact_stiffness,
                match parameters.contact_damping_model {
                    ContactDampingModel::Constant => {
                        ContactDamping::Constant(parameters.contact_damping)
                    }
                    ContactDampingModel::DampingRatio => {
                        ContactDamping::Ratio(parameters.contact_damping_ratio)
                    }
                },
            ),
            roller_radius: derived.roller_radius,
            roller_diameter: parameters.roller_diameter,
            pair_contact_limit: parameters.roller_diameter
                * parameters.roller_diameter
                * (1.0 + 1e-12),
            inner_radius: derived.inner_radius,
            outer_radius: derived.outer_radius,
            pitch_radius: derived.pitch_radius,
            roller_mass: parameters.roller_mass,
            contact_mass: 0.5 * parameters.roller_mass,
            roller_inertia: derived.roller_inertia,
            inner_mass: parameters.inner_ring_mass,
            outer_mass: parameters.outer_ring_mass,
            support_stiffness: parameters.support_stiffness,
            support_damping: parameters.support_damping,
            wheel_rail_constant: derived.wheel_rail_constant,
            static_load_two_thirds: elementary::pow(derived.static_wheel_load, 2.0 / 3.0),
            traction: parameters.traction_enabled,
            defects: Defects {
                outer: (parameters.outer_race_defect_width > 0.0).then_some((
                    derived.outer_race_defect,
                    parameters.outer_race_defect_position,
                )),
                inner: (parameters.inner_race_defect_width > 0.0).then_some((
                    derived.inner_race_defect,
                    parameters.inner_race_defect_position,
                )),
                roller: (parameters.roller_defect_width > 0.0).then_some((
                    parameters.roller_defect_roller - 1,
                    derived.roller_defect_outer,
                    derived.roller_defect_inner,
                )),
            },
        }
    }

    /// Kinematic (pure-rolling) orbital speed θ̇ = ω_i R_i / (2 r_m) and absolute roller spin
    /// ω_b = −r_m θ̇ / r_b (docs/model.md §3).
    pub fn kinematic_speeds(&self, shaft_speed: f64) -> (f64, f64) {
        let orbital = shaft_speed * self.inner_radius / (2.0 * self.pitch_radius);
        (orbital, -self.pitch_radius * orbital / self.roller_radius)
    }

    /// The bracket P0^(2/3) + (TI − (z_r − z_ref))/G of Eq. 13 [N^(2/3)]; contact when > 0.
    #[inline]
    pub fn wheel_rail_bracket(&self, irregularity: f64, inner_z: f64, reference_z: f64) -> f64 {
        self.static_load_two_thirds
            + (irregularity - (inner_z - reference_z)) / self.wheel_rail_constant
    }

    /// Track irregularity TI under the wheel [m] at distance `distance` (docs/model.md §7).
    #[inline]
    pub fn track_irregularity(&self, inputs: &Inputs, distance: f64) -> f64 {
        match (self.track_source, &self.track) {
            (TrackSource::External, _) => inputs.track_irregularity,
            (_, Some(profile)) => profile.at(distance),
            _ => 0.0,
        }
    }

    /// Rate dTI/dt = V dz/dx of a generated track under the wheel [m/s]; 0 otherwise (an
    /// external profile's rate comes from the master: `Inputs::track_irregularity_slopes`).
    pub fn track_rate(&self, inputs: &Inputs, distance: f64) -> f64 {
        match (self.track_source, &self.track) {
            (TrackSource::External, _) | (_, None) => 0.0,
            (_, Some(profile)) => inputs.shaft_speed * self.wheel_radius * profile.slope(distance),
        }
    }

    /// Wheel–rail force P [N] and the Eq. 13 bracket (in external mode, the input force and
    /// that force^(2/3), so that "bracket ≤ 0" means contact lost in both modes).
    #[inline(always)]
    pub fn wheel_rail(&self, inputs: &Inputs, y: &[f64], reference_z: f64) -> (f64, f64) {
        match self.wheel_rail_mode {
            WheelRailMode::Hertz => {
                let ti = self.track_irregularity(inputs, y[DISTANCE]);
                let bracket = self.wheel_rail_bracket(ti, y[INNER_Z], reference_z);
                (wheel_rail_force(bracket), bracket)
            }
            WheelRailMode::External => (
                inputs.wheel_rail_force,
                elementary::pow(inputs.wheel_rail_force, 2.0 / 3.0),
            ),
        }
    }
}

/// Wheel–rail force P = bracket^(3/2) for a positive bracket, else 0 (Eq. 13).
#[inline]
pub(super) fn wheel_rail_force(bracket: f64) -> f64 {
    if bracket > 0.0 {
        bracket * bracket.sqrt()
    } else {
        0.0
    }
}

/// sin θ_j and cos θ_j without a trigonometric call per stage: each roller's angle is anchored
/// at the nearest multiple a_j of 2^-7 rad, whose sine and cosine are cached, and
/// sin(a + Δ) = sin a cos Δ + cos a sin Δ with cos Δ, sin Δ from their Taylor series to Δ⁴, Δ⁵
/// (remainders Δ⁶/720 < 2.2e-17 and Δ⁷/5040 < 1.6e-20 for |Δ| ≤ 5e-3, a fifth of an ulp of
/// cos Δ and far below one of sin Δ). An anchor moves about every eighty 1 µs substeps at
/// 2100 rpm, so `sin_cos` runs for about one roller in eighty per substep. Beyond |Δ| = 5e-3
/// rad (only in a substep far longer than any the model runs) the direct `sin_cos` is used.
/// The anchors are a function of the state at the step's start, so results do not depend on
/// the history of the cache (a restored model continues bit-identically). The physics is
/// unchanged; results agree to round-off (test `azimuth_cache_agrees_with_sin_cos`).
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
        // that loop and evaluates `sin_cos` for every roller and discards it (the AVX-512 copy
        // did: RTF 1.66 with it, 1.42 without).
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

/// The right-hand side of one substep: [`derivatives`] at the stage's inputs. A struct with an
/// `#[inline(always)]` method, not a closure, so that the whole substep inlines into each
/// instruction-set copy of the step (`integrator::RightHandSide`).
struct SubstepRhs<'a> {
    constants: &'a Constants,
    stage: &'a [Inputs; 3],
    reference_z: f64,
    azimuths: &'a AzimuthCache,
    scratch: &'a mut Scratch,
}

impl RightHandSide for SubstepRhs<'_> {
    #[inline(always)]
    fn evaluate(&mut self, time: StageTime, y: &[f64], dy: &mut [f64]) {
        let inputs = match time {
            StageTime::Start => &self.stage[0],
            StageTime::Middle => &self.stage[1],
            StageTime::End => &self.stage[2],
        };
        derivatives(
            self.constants,
            inputs,
            self.reference_z,
            y,
            dy,
            Some(self.azimuths),
            self.scratch,
            None,
        )
    }
}

/// Quantities recorded by a right-hand-side evaluation for the outputs.
#[derive(Debug, Clone)]
pub(super) struct Probe {
    pub inner_load: [f64; MAX_ROLLERS],
    pub outer_load: [f64; MAX_ROLLERS],
    pub wheel_rail_force: f64,
    pub wheel_rail_bracket: f64,
    pub support_force: [f64; 2],
    pub friction_torque: f64,
    pub minimum_roller_gap: f64,
}

impl Default for Probe {
    fn default() -> Self {
        Probe {
            inner_load: [0.0; MAX_ROLLERS],
            outer_load: [0.0; MAX_ROLLERS],
            wheel_rail_force: 0.0,
            wheel_rail_bracket: 0.0,
            support_force: [0.0; 2],
            friction_torque: 0.0,
            minimum_roller_gap: f64::INFINITY,
        }
    }
}

/// What the defects do to one contact of every roller (Eqs. 14–24), one row per quantity: the
/// deflection reduction δ_d [m], its rate dδ_d/dt [m/s], and its slopes with respect to the
/// roller's azimuth θ, the inner ring's rotation θ_i and the roller's spin φ [m/rad].
///
/// The slopes make the defects energy-consistent (a departure from the paper): the contact force
/// is the gradient of the contact potential U(δ_geometric − δ_d), so besides the normal force a
/// defect gives the roller a tangential force N (∂δ_d/∂θ)/d along the contact tangent (d the
/// distance between the centres), a spin moment N ∂δ_d/∂φ, and the inner ring a torque
/// N ∂δ_d/∂θ_i, each with its reaction on the body of the other side. The paper applies only the
/// reduced normal force, so a pit does work on the bearing: little force while a roller enters
/// it, a large one at the exit (+33 W for Table 1's outer-race defect at 1590 rpm, more than
/// the shaft's drive).
#[derive(Debug, Clone)]
struct DefectRows {
    reduction: [f64; MAX_ROLLERS],
    rate: [f64; MAX_ROLLERS],
    slope_azimuth: [f64; MAX_ROLLERS],
    slope_ring: [f64; MAX_ROLLERS],
    slope_spin: [f64; MAX_ROLLERS],
    /// The rollers whose terms the last evaluation set (the others are zero), so that the next
    /// one clears just those: a roller is inside a defect's zone for a few percent of a turn.
    touched: [usize; 2 * MAX_ROLLERS],
    touched_count: usize,
}

impl DefectRows {
    fn new() -> Self {
        let z = [0.0; MAX_ROLLERS];
        DefectRows {
            reduction: z,
            rate: z,
            slope_azimuth: z,
            slope_ring: z,
            slope_spin: z,
            touched: [0; 2 * MAX_ROLLERS],
            touched_count: 0,
        }
    }

    /// Every term zero again.
    #[inline(always)]
    fn clear(&mut self) {
        for &j in &self.touched[..self.touched_count] {
            self.reduction[j] = 0.0;
            self.rate[j] = 0.0;
            self.slope_azimuth[j] = 0.0;
            self.slope_ring[j] = 0.0;
            self.slope_spin[j] = 0.0;
        }
        self.touched_count = 0;
    }

    /// Adds a defect's profile (δ_d, dδ_d/dφ) at roller j with the angle's rate and the
    /// angle's sensitivities to θ, θ_i and φ (±1 or 0).
    #[inline(always)]
    fn add(
        &mut self,
        j: usize,
        (d, slope): (f64, f64),
        rate: f64,
        [azimuth, ring, spin]: [f64; 3],
    ) {
        self.reduction[j] += d;
        self.rate[j] += slope * rate;
        self.slope_azimuth[j] += azimuth * slope;
        self.slope_ring[j] += ring * slope;
        self.slope_spin[j] += spin * slope;
        self.touched[self.touched_count] = j;
        self.touched_count += 1;
    }
}

/// Width of the chunks in which the race-contact pass evaluates the contact laws: eight
/// doubles, one AVX-512 register, two AVX2 and four SSE2 registers. The chunk is a
/// fixed-length loop that the compiler turns into vector instructions of whatever width the
/// instruction set has; every lane does the same operations in the same order, so the result
/// does not depend on the width (`crate::dispatch_unsafe`).
pub(super) const LANES: usize = 8;
/// Room for the race contacts of all rollers (inner and outer), padded to whole chunks.
const CONTACTS: usize = 2 * MAX_ROLLERS + LANES;
const _: () = assert!(
    MAX_ROLLERS.is_multiple_of(LANES),
    "the per-roller arrays hold whole chunks"
);
const _: () = assert!(
    CONTACTS / LANES <= u32::BITS as usize,
    "race_contact_laws keeps one bit per chunk in a u32"
);

/// The race contacts of one evaluation (pass 4 of [`derivatives`]), per contact: the outer
/// contact of roller j at index j, the inner one at N + j, so that the 2N contacts fill whole
/// chunks but the last. Outer first: every outer contact carries load (the rollers' weight and
/// centrifugal force press them outwards), while the inner contacts outside the load zone do
/// not, and the last chunk, which holds inner contacts only (N + 15, N + 16 for 17 rollers),
/// is then skipped whenever those lack contact (with the outer contacts last, the last chunk
/// was never skipped: RTF −3 %).
#[derive(Debug, Clone)]
struct ContactRows {
    /// (δ, δ̇, v_s) in, (N, F_t, dissipated power) out.
    input: [[f64; CONTACTS]; 3],
    output: [[f64; CONTACTS]; 3],
    /// Unit normal of the inner contact (from the inner-ring centre to the roller's) and the
    /// inverse distance of the centres.
    inner_nx: [f64; MAX_ROLLERS],
    inner_nz: [f64; MAX_ROLLERS],
    inner_inverse: [f64; MAX_ROLLERS],
    /// Per roller j, for the ring sums: its forces on the inner and the outer ring, its torque
    /// on the inner ring and the power its two contacts dissipate. Zero past N (never
    /// written), so that the sums can run over whole chunks.
    ring_terms: [[f64; MAX_ROLLERS]; 6],
}

impl ContactRows {
    fn new() -> Self {
        let z = [0.0; MAX_ROLLERS];
        ContactRows {
            input: [[0.0; CONTACTS]; 3],
            output: [[0.0; CONTACTS]; 3],
            inner_nx: z,
            inner_nz: z,
            inner_inverse: z,
            ring_terms: [z; 6],
        }
    }
}

/// Σ_j row[j] over whole chunks in a fixed order, the same on every instruction set: lane l
/// sums rows l, l + 8, l + 16, …; then the eight lane sums pairwise. The rows past N are zero.
#[inline(always)]
fn chunked_sum(row: &[f64; MAX_ROLLERS], n: usize) -> f64 {
    let mut lanes = [0.0; LANES];
    for k in 0..n.div_ceil(LANES) {
        let chunk = chunk(row, k * LANES);
        for l in 0..LANES {
            lanes[l] += chunk[l];
        }
    }
    let [a, b, c, d, e, f, g, h] = lanes;
    ((a + b) + (c + d)) + ((e + f) + (g + h))
}

/// Per-roller working arrays of one right-hand-side evaluation, one array per quantity. The
/// model owns one, so an evaluation does not allocate: every array is written (for rollers
/// 0..N) before it is read in the same evaluation, except the defect rows (zero but where the
/// last evaluation set them, which the next clears first; a model without defects never writes
/// them) and the rows of the ring sums past N (never written, so zero).
#[derive(Debug, Clone)]
pub(super) struct Scratch {
    sin: [f64; MAX_ROLLERS],
    cos: [f64; MAX_ROLLERS],
    px: [f64; MAX_ROLLERS],
    pz: [f64; MAX_ROLLERS],
    vx: [f64; MAX_ROLLERS],
    vz: [f64; MAX_ROLLERS],
    /// 1/r_j.
    inverse_radius: [f64; MAX_ROLLERS],
    /// What the defects do at the inner and outer contacts (Eqs. 14–24).
    inner_defect: DefectRows,
    outer_defect: DefectRows,
    /// Angles into a defect zone, one per roller.
    defect_angle: [f64; MAX_ROLLERS],
    contacts: ContactRows,
    /// Force of the race contacts on roller j [N] and its spin moment [N·m].
    fy: [f64; MAX_ROLLERS],
    fz: [f64; MAX_ROLLERS],
    moment: [f64; MAX_ROLLERS],
    /// Roller–roller pair j (rollers j and j + 1, cyclic): force on roller j + 1 [N].
    pair_fy: [f64; MAX_ROLLERS],
    pair_fz: [f64; MAX_ROLLERS],
}

impl Scratch {
    pub fn new() -> Self {
        let z = [0.0; MAX_ROLLERS];
        Scratch {
            sin: z,
            cos: z,
            px: z,
            pz: z,
            vx: z,
            vz: z,
            inverse_radius: z,
            inner_defect: DefectRows::new(),
            outer_defect: DefectRows::new(),
            defect_angle: [0.0; MAX_ROLLERS],
            contacts: ContactRows::new(),
            fy: z,
            fz: z,
            moment: z,
            pair_fy: z,
            pair_fz: z,
        }
    }
}

/// Normal load, traction force (along the contact tangent, on the roller) and dissipated power
/// (damping and traction slip) of damped race contacts with deflections `deflection`, rates
/// `rate` and slips `slip` (Eqs. 2, 4–6) [N, N, W], one contact per index. The damping law and
/// whether there is traction are compile-time choices (`RATIO`, `TRACTION`), taken once per
/// evaluation outside the loop; the body has no branch, and the loop's length is known only at
/// run time, so the compiler's loop vectorizer turns it into vector code of the instruction
/// set's full width. (A loop of a constant eight lanes is unrolled first and then left to the
/// straight-line vectorizer, which packed it for AVX2 and not for AVX-512.) Every index does
/// the same operations in the same order, so the width does not change a bit.
#[inline(always)]
fn race_contact_run<const RATIO: bool, const TRACTION: bool>(
    c: &Constants,
    [deflection, rate, slip]: [&[f64]; 3],
    [load, traction, power]: [&mut [f64]; 3],
) {
    let n = deflection.len();
    let (rate, slip) = (&rate[..n], &slip[..n]);
    let (load, traction, power) = (&mut load[..n], &mut traction[..n], &mut power[..n]);
    for l in 0..n {
        let (normal, damping_power) =
            c.contact
                .damped_normal_force_of::<RATIO>(deflection[l], rate[l], c.contact_mass);
        let ft = if TRACTION {
            c.contact.traction_coefficient(slip[l]) * normal
        } else {
            0.0
        };
        load[l] = normal;
        traction[l] = ft;
        // The traction acts along the slip: its power κ N v_s ≥ 0 is lost.
        power[l] = damping_power + ft * slip[l];
    }
}

/// The contact laws of the first `count` contacts of `input` into `output`, in chunks of
/// [`LANES`] (the lanes past `count` are computed from whatever they hold, and ignored). A chunk
/// of contacts that all lack contact (the inner contacts outside the load zone) has no load,
/// traction or power: the laws give exactly these zeros for δ ≤ 0, so it is zero-filled; each
/// maximal run of consecutive chunks with contact is evaluated by one [`race_contact_run`].
#[inline(always)]
fn race_contact_laws<const RATIO: bool, const TRACTION: bool>(
    c: &Constants,
    count: usize,
    input: &[[f64; CONTACTS]; 3],
    output: &mut [[f64; CONTACTS]; 3],
) {
    let [d, r, s] = input;
    let [load, traction, power] = output;
    // Bit k: chunk k has a contact (branch-free over its lanes).
    let mut touching = 0u32;
    for k in 0..count.div_ceil(LANES) {
        let mut any = false;
        for &dl in chunk(d, k * LANES) {
            any |= dl > 0.0;
        }
        touching |= u32::from(any) << k;
    }
    let mut k = 0;
    while k < count.div_ceil(LANES) {
        if touching & (1 << k) == 0 {
            for row in [&mut *load, &mut *traction, &mut *power] {
                *chunk_mut(row, k * LANES) = [0.0; LANES];
            }
            k += 1;
            continue;
        }
        // The run of touching chunks from k: as many as there are one bits from bit k on.
        let end = k + (!(touching >> k)).trailing_zeros() as usize;
        let run = k * LANES..end * LANES;
        race_contact_run::<RATIO, TRACTION>(
            c,
            [&d[run.clone()], &r[run.clone()], &s[run.clone()]],
            [
                &mut load[run.clone()],
                &mut traction[run.clone()],
                &mut power[run],
            ],
        );
        k = end;
    }
}

/// The [`LANES`] values of `row` from `at`.
#[inline(always)]
fn chunk(row: &[f64], at: usize) -> &[f64; LANES] {
    row[at..at + LANES]
        .try_into()
        .expect("a chunk has LANES values")
}

#[inline(always)]
fn chunk_mut(row: &mut [f64], at: usize) -> &mut [f64; LANES] {
    (&mut row[at..at + LANES])
        .try_into()
        .expect("a chunk has LANES values")
}

/// Roller–roller contact between centres (x_j, z_j) and (x_k, z_k) with velocities (Eqs. 2, 4,
/// docs/model.md §9): the force on roller k along the line of centres (its negative acts on j) and
/// the power the contact's damping dissipates [N, N, W]. Rollers farther apart than a diameter
/// are told apart by the squared distance, without a square root (the comparison has a margin
/// of 1e-12, so a touching pair is never missed).
#[inline(always)]
fn roller_pair(
    c: &Constants,
    (xj, zj): (f64, f64),
    (xk, zk): (f64, f64),
    (vxj, vzj): (f64, f64),
    (vxk, vzk): (f64, f64),
) -> (f64, f64, f64) {
    let (dx, dz) = (xk - xj, zk - zj);
    let squared = dx * dx + dz * dz;
    if squared >= c.pair_contact_limit {
        return (0.0, 0.0, 0.0);
    }
    let dist = squared.sqrt();
    let inverse = 1.0 / dist;
    let (nx, nz) = (dx * inverse, dz * inverse);
    let rate = -(nx * (vxk - vxj) + nz * (vzk - vzj));
    let (load, dissipated) =
        c.contact
            .damped_normal_force(c.roller_diameter - dist, rate, c.contact_mass);
    (load * nx, load * nz, dissipated)
}

/// Position and velocity (y, z, ẏ, ż) of the inner-ring centre relative to the outer-ring
/// centre, and the inner race surface speed.
struct RingKinematics {
    inner: [f64; 4],
    inner_surface_speed: f64,
}

/// Forces of all rollers on the rings, summed lane by lane in a fixed order, the torque about +X on the
/// inner ring [N, N·m], and the power the race contacts dissipate [W].
struct RingLoads {
    inner: [f64; 2],
    outer: [f64; 2],
    inner_torque: f64,
    dissipated: f64,
}

/// Step 1 of [`race_contacts`] for rollers 0..N, on slices the compiler knows to be disjoint
/// (each its own argument), so that the loop vectorizes without run-time overlap checks.
/// `DEFECTS`: whether the model has defects; without, the defect rows (all zero) are not read.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn contact_geometry<const DEFECTS: bool>(
    (rings, rb, ri, ro): (&RingKinematics, f64, f64, f64),
    px: &[f64],
    pz: &[f64],
    vx: &[f64],
    vz: &[f64],
    spin_rate: &[f64],
    radius: &[f64],
    radial_rate: &[f64],
    orbital_rate: &[f64],
    inner_reduction: &[f64],
    inner_rate: &[f64],
    outer_reduction: &[f64],
    outer_rate: &[f64],
    deflection: &mut [f64],
    rate: &mut [f64],
    slip: &mut [f64],
    outer_deflection: &mut [f64],
    outer_rate_out: &mut [f64],
    outer_slip: &mut [f64],
    nx_out: &mut [f64],
    nz_out: &mut [f64],
    inverse_out: &mut [f64],
) {
    let [yr, zr, vyr, vzr] = rings.inner;
    let n = px.len();
    for j in 0..n {
        let (dx, dz) = (px[j] - yr, pz[j] - zr);
        let squared = dx * dx + dz * dz;
        // 1/dist as √q · (1/q): the root and the division run side by side, not one after the
        // other (within 1.5 ulp of 1/dist, for the normal; δ uses the root itself).
        let (dist, inverse_squared) = (squared.sqrt(), 1.0 / squared);
        let inverse = dist * inverse_squared;
        let (nx, nz) = (dx * inverse, dz * inverse);
        let (rvx, rvz) = (vyr - vx[j], vzr - vz[j]);
        // x − 0 is x, so the rows without defects give the same bits as the rows of zeros.
        deflection[j] = if DEFECTS {
            ri + rb - dist - inner_reduction[j]
        } else {
            ri + rb - dist
        };
        // δ̇_i = −n·(ṗ − ċ_r) − dδ_d/dt; v_s = t·(ċ_r − ṗ) + ω_i R_i + ω_b r_b, t = (−n_z, n_y)
        rate[j] = if DEFECTS {
            nx * rvx + nz * rvz - inner_rate[j]
        } else {
            nx * rvx + nz * rvz
        };
        slip[j] = -nz * rvx + nx * rvz + rings.inner_surface_speed + spin_rate[j] * rb;
        nx_out[j] = nx;
        nz_out[j] = nz;
        if DEFECTS {
            // Read only by the defects' slope terms.
            inverse_out[j] = inverse;
        }
        outer_deflection[j] = if DEFECTS {
            radius[j] + rb - ro - outer_reduction[j]
        } else {
            radius[j] + rb - ro
        };
        outer_rate_out[j] = if DEFECTS {
            radial_rate[j] - outer_rate[j]
        } else {
            radial_rate[j]
        };
        outer_slip[j] = -(radius[j] * orbital_rate[j]) - spin_rate[j] * rb;
    }
}

/// Step 3 of [`race_contacts`] for rollers 0..N (each slice its own argument, as in
/// [`contact_geometry`]). Without `DEFECTS` the defects' slope terms (zero) are left out; the
/// results differ from adding the zeros at most in the sign of a zero.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn contact_forces<const DEFECTS: bool>(
    (rb, ri): (f64, f64),
    load: &[f64],
    ft: &[f64],
    power: &[f64],
    outer_load: &[f64],
    outer_ft: &[f64],
    outer_power: &[f64],
    nx: &[f64],
    nz: &[f64],
    inverse: &[f64],
    sin: &[f64],
    cos: &[f64],
    inverse_radius: &[f64],
    inner_slope: &[f64],
    inner_ring_slope: &[f64],
    inner_spin_slope: &[f64],
    outer_slope: &[f64],
    outer_spin_slope: &[f64],
    fy: &mut [f64],
    fz: &mut [f64],
    moment: &mut [f64],
    inner_fy: &mut [f64],
    inner_fz: &mut [f64],
    outer_fy: &mut [f64],
    outer_fz: &mut [f64],
    inner_torque: &mut [f64],
    dissipated: &mut [f64],
) {
    let n = load.len();
    for j in 0..n {
        // Inner contact: N along +n on the roller, the traction and the tangential force of
        // a defect's slope (energy-consistent defects) along t = (−n_z, n_y).
        let (load_i, ft_i) = (load[j], ft[j]);
        let tangential = if DEFECTS {
            ft_i + load_i * inner_slope[j] * inverse[j]
        } else {
            ft_i
        };
        let fy_i = load_i * nx[j] - tangential * nz[j];
        let fz_i = load_i * nz[j] + tangential * nx[j];
        // Outer contact: N along −e_r, the tangential force along e_θ.
        let (load_o, ft_o) = (outer_load[j], outer_ft[j]);
        let tangential = if DEFECTS {
            ft_o + load_o * outer_slope[j] * inverse_radius[j]
        } else {
            ft_o
        };
        let fy_o = -load_o * cos[j] - tangential * sin[j];
        let fz_o = -load_o * sin[j] + tangential * cos[j];
        fy[j] = fy_i + fy_o;
        fz[j] = fz_i + fz_o;
        moment[j] = if DEFECTS {
            -(rb * ft_i) + rb * ft_o + load_i * inner_spin_slope[j] + load_o * outer_spin_slope[j]
        } else {
            -(rb * ft_i) + rb * ft_o
        };
        // The rings get the opposite forces.
        inner_fy[j] = -fy_i;
        inner_fz[j] = -fz_i;
        outer_fy[j] = -fy_o;
        outer_fz[j] = -fz_o;
        inner_torque[j] = if DEFECTS {
            load_i * inner_ring_slope[j] - ri * ft_i
        } else {
            -(ri * ft_i)
        };
        dissipated[j] = power[j] + outer_power[j];
    }
}

/// The rollers' kinematics a race-contact pass reads: polar state (r, ṙ, θ̇, ω_b), e_r =
/// (cos θ, sin θ), 1/r, and centres and velocities relative to the outer ring.
struct RollerRows<'a> {
    radius: &'a [f64],
    radial_rate: &'a [f64],
    orbital_rate: &'a [f64],
    spin_rate: &'a [f64],
    sin: &'a [f64],
    cos: &'a [f64],
    inverse_radius: &'a [f64],
    px: &'a [f64],
    pz: &'a [f64],
    vx: &'a [f64],
    vz: &'a [f64],
}

/// `f::<true>(args)` if `defects`, else `f::<false>(args)`: the call of a pass with a
/// compile-time choice of whether the model has defects, written once.
macro_rules! with_defects {
    ($defects:expr, $f:ident($($arg:expr),* $(,)?)) => {
        if $defects { $f::<true>($($arg),*) } else { $f::<false>($($arg),*) }
    };
}

/// The race contacts of all rollers (pass 4 of [`derivatives`]): loads, the forces and moment
/// on each roller, and the loads on the rings. Positions and velocities are relative to the
/// outer-ring centre (the roller frame of docs/model.md §8), so the outer race is centred at the
/// origin and at rest, and `rings.inner` is c_r − c_o and ċ_r − ċ_o.
///
/// In four steps, none of which branches per contact:
/// 1. geometry of both contacts of every roller (a loop over rollers that vectorizes): the
///    inner contact from the distance of the centres; the outer one in the frame's own polar
///    coordinates, δ_o = r + r_b − R_o − δ_d, δ̇_o = ṙ − δ̇_d, v_s = −r θ̇ − ω_b r_b (the
///    outer-ring centre is the frame's origin, so n = e_r and ṗ·e_r = ṙ, ṗ·e_θ = r θ̇ exactly);
/// 2. the contact laws of all 2N contacts in chunks of [`LANES`] (δ^(10/9), damping, traction
///    and its exponential: most of the cost); an unloaded contact gives zeros. Gathering the
///    loaded ones first cost more than it saved (about 25 of the 34 contacts of Table 1's
///    bearing carry load);
/// 3. the forces and moments of every roller (vectorizes);
/// 4. the ring sums, lane by lane in a fixed order ([`chunked_sum`]).
///
/// Steps 1 and 3 come in two copies, with and without the defect rows (`defects`: whether the
/// model has any), so that a healthy bearing does not read and add rows of zeros.
#[inline(always)]
fn race_contacts(
    c: &Constants,
    rings: &RingKinematics,
    rollers: &RollerRows,
    (defects, [inner_defect, outer_defect]): (bool, [&DefectRows; 2]),
    work: &mut ContactRows,
    [fy, fz, moment]: [&mut [f64]; 3],
) -> RingLoads {
    let n = rollers.px.len();
    let (rb, ri, ro) = (c.roller_radius, c.inner_radius, c.outer_radius);
    let w = work;

    // 1. Geometry.
    {
        let (px, pz) = (&rollers.px[..n], &rollers.pz[..n]);
        let (vx, vz) = (&rollers.vx[..n], &rollers.vz[..n]);
        let spin_rate = &rollers.spin_rate[..n];
        let (radius, radial_rate) = (&rollers.radius[..n], &rollers.radial_rate[..n]);
        let orbital_rate = &rollers.orbital_rate[..n];
        let (inner_reduction, inner_rate) = (&inner_defect.reduction[..n], &inner_defect.rate[..n]);
        let (outer_reduction, outer_rate) = (&outer_defect.reduction[..n], &outer_defect.rate[..n]);
        let [deflection, rate, slip] = &mut w.input;
        let (outer_deflection, deflection) = deflection[..2 * n].split_at_mut(n);
        let (outer_rate_out, rate) = rate[..2 * n].split_at_mut(n);
        let (outer_slip, slip) = slip[..2 * n].split_at_mut(n);
        let (nx_out, nz_out, inverse_out) = (
            &mut w.inner_nx[..n],
            &mut w.inner_nz[..n],
            &mut w.inner_inverse[..n],
        );
        with_defects!(
            defects,
            contact_geometry(
                (rings, rb, ri, ro),
                px,
                pz,
                vx,
                vz,
                spin_rate,
                radius,
                radial_rate,
                orbital_rate,
                inner_reduction,
                inner_rate,
                outer_reduction,
                outer_rate,
                deflection,
                rate,
                slip,
                outer_deflection,
                outer_rate_out,
                outer_slip,
                nx_out,
                nz_out,
                inverse_out,
            )
        );
    }

    // 2. The contact laws of all 2N contacts.
    let count = 2 * n;
    match (c.contact.damping, c.traction) {
        (ContactDamping::Constant(_), true) => {
            race_contact_laws::<false, true>(c, count, &w.input, &mut w.output)
        }
        (ContactDamping::Constant(_), false) => {
            race_contact_laws::<false, false>(c, count, &w.input, &mut w.output)
        }
        (ContactDamping::Ratio(_), true) => {
            race_contact_laws::<true, true>(c, count, &w.input, &mut w.output)
        }
        (ContactDamping::Ratio(_), false) => {
            race_contact_laws::<true, false>(c, count, &w.input, &mut w.output)
        }
    }

    // 3. The forces and moments.
    {
        let [load, ft, power] = &w.output;
        let (outer_load, load) = load[..2 * n].split_at(n);
        let (outer_ft, ft) = ft[..2 * n].split_at(n);
        let (outer_power, power) = power[..2 * n].split_at(n);
        let (nx, nz, inverse) = (&w.inner_nx[..n], &w.inner_nz[..n], &w.inner_inverse[..n]);
        let (sin, cos, inverse_radius) = (
            &rollers.sin[..n],
            &rollers.cos[..n],
            &rollers.inverse_radius[..n],
        );
        let [
            inner_fy,
            inner_fz,
            outer_fy,
            outer_fz,
            inner_torque,
            dissipated,
        ] = &mut w.ring_terms;
        let (inner_fy, inner_fz) = (&mut inner_fy[..n], &mut inner_fz[..n]);
        let (outer_fy, outer_fz) = (&mut outer_fy[..n], &mut outer_fz[..n]);
        let (inner_torque, dissipated) = (&mut inner_torque[..n], &mut dissipated[..n]);
        let (fy, fz, moment) = (&mut fy[..n], &mut fz[..n], &mut moment[..n]);
        let (inner_slope, inner_ring_slope, inner_spin_slope) = (
            &inner_defect.slope_azimuth[..n],
            &inner_defect.slope_ring[..n],
            &inner_defect.slope_spin[..n],
        );
        let (outer_slope, outer_spin_slope) = (
            &outer_defect.slope_azimuth[..n],
            &outer_defect.slope_spin[..n],
        );
        with_defects!(
            defects,
            contact_forces(
                (rb, ri),
                load,
                ft,
                power,
                outer_load,
                outer_ft,
                outer_power,
                nx,
                nz,
                inverse,
                sin,
                cos,
                inverse_radius,
                inner_slope,
                inner_ring_slope,
                inner_spin_slope,
                outer_slope,
                outer_spin_slope,
                fy,
                fz,
                moment,
                inner_fy,
                inner_fz,
                outer_fy,
                outer_fz,
                inner_torque,
                dissipated,
            )
        );
    }

    // 4. The rings.
    let [
        inner_fy,
        inner_fz,
        outer_fy,
        outer_fz,
        inner_torque,
        dissipated,
    ] = &w.ring_terms;
    RingLoads {
        inner: [chunked_sum(inner_fy, n), chunked_sum(inner_fz, n)],
        outer: [chunked_sum(outer_fy, n), chunked_sum(outer_fz, n)],
        inner_torque: chunked_sum(inner_torque, n),
        dissipated: chunked_sum(dissipated, n),
    }
}

/// The angle into a race defect's zone, `angle_of(θ_j)`, of every roller, in a loop that
/// vectorizes, and how many of them lie inside the zone of `shape`: mostly none, and then the
/// caller skips its scan of the rollers (N compares and branches, one by one).
#[inline(always)]
fn race_angles(
    azimuth: &[f64],
    angle: &mut [f64],
    shape: &DefectShape,
    angle_of: impl Fn(f64) -> f64,
) -> usize {
    let angle = &mut angle[..azimuth.len()];
    let mut inside = 0;
    for (a, &theta) in angle.iter_mut().zip(azimuth) {
        *a = angle_of(theta);
        inside += usize::from(shape.contains(*a));
    }
    inside
}

/// Pass 3 of [`derivatives`], and the defects' part of [`Model::energy`]: what the defects do to
/// every roller's contacts, for rollers 0..N. At the outer contact: an outer-race defect (angle
/// θ − φ0) and a roller defect (angle η = φ − θ); at the inner contact: an inner-race defect
/// (angle θ − θ_i − φ0, Eqs. 14–18) and a roller defect (angle η + π, Eqs. 19–24). The angle of
/// the inner contact is taken as θ, the azimuth about the outer-ring centre (the rings are
/// micrometres apart; the error in the defect's position is ≈ 1e-4 of its extent). The angles
/// into a race defect's zone are computed for all rollers in a loop that vectorizes; only the
/// roller or two inside the zone evaluate the profile.
#[inline(always)]
fn defect_rows(
    c: &Constants,
    (ring_angle, omega_i): (f64, f64),
    [azimuth, orbital_rate, spin, spin_rate]: [&[f64]; 4],
    [inner, outer]: [&mut DefectRows; 2],
    angle: &mut [f64; MAX_ROLLERS],
) {
    let n = azimuth.len();
    inner.clear();
    outer.clear();
    if let Some((shape, position)) = c.defects.outer {
        let inside = race_angles(azimuth, angle, &shape, |theta| {
            outer_race_angle(theta, position)
        });
        if inside > 0 {
            for j in 0..n {
                if shape.contains(angle[j]) {
                    outer.add(j, shape.profile(angle[j]), orbital_rate[j], [1.0, 0.0, 0.0]);
                }
            }
        }
    }
    if let Some((shape, position)) = c.defects.inner {
        let inside = race_angles(azimuth, angle, &shape, |theta| {
            inner_race_angle(theta, ring_angle, position)
        });
        if inside > 0 {
            for j in 0..n {
                if shape.contains(angle[j]) {
                    let rate = orbital_rate[j] - omega_i;
                    inner.add(j, shape.profile(angle[j]), rate, [1.0, -1.0, 0.0]);
                }
            }
        }
    }
    if let Some((j, outer_shape, inner_shape)) = c.defects.roller {
        let (outer_angle, inner_angle) = roller_angles(spin[j], azimuth[j]);
        let relative_spin = spin_rate[j] - orbital_rate[j];
        // Outside its zone the profile is (0, 0), and adding it (times a finite spin rate)
        // would leave the rows as they are.
        if outer_shape.contains(outer_angle) {
            outer.add(
                j,
                outer_shape.profile(outer_angle),
                relative_spin,
                [-1.0, 0.0, 1.0],
            );
        }
        if inner_shape.contains(inner_angle) {
            inner.add(
                j,
                inner_shape.profile(inner_angle),
                relative_spin,
                [-1.0, 0.0, 1.0],
            );
        }
    }
}

/// Pass 2 of [`derivatives`]: centres p = r e_r and velocities ṙ e_r + r θ̇ e_θ relative to
/// the outer ring, and 1/r. Each slice is its own argument, so the compiler knows they do not
/// overlap and the loop vectorizes without run-time checks (as in the other per-roller passes).
///
/// Returns whether any two neighbouring rollers (cyclic) are closer than √`pair_limit` (their
/// diameter, with a margin), from the centres as the loop forms them: roller j is compared
/// with roller j − 1 of the previous iteration (a recurrence the vectorizer turns into a lane
/// shift), not by reading the centres back. Read back, roller j + 1's centre straddled two
/// stores that had just been made, which the processor cannot forward; those loads waited
/// for the stores to reach the cache (RTF 1.19 with it, 1.11 without, on the AVX-512 path).
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn roller_centres(
    radius: &[f64],
    radial_rate: &[f64],
    orbital_rate: &[f64],
    sin: &[f64],
    cos: &[f64],
    pair_limit: f64,
    px: &mut [f64],
    pz: &mut [f64],
    vx: &mut [f64],
    vz: &mut [f64],
    inverse_radius: &mut [f64],
) -> bool {
    let n = radius.len();
    let (radial_rate, orbital_rate, sin, cos) =
        (&radial_rate[..n], &orbital_rate[..n], &sin[..n], &cos[..n]);
    let (px, pz, vx, vz, inverse_radius) = (
        &mut px[..n],
        &mut pz[..n],
        &mut vx[..n],
        &mut vz[..n],
        &mut inverse_radius[..n],
    );
    // The first roller has no predecessor in the loop: an infinitely distant one.
    let (mut previous_x, mut previous_z) = (f64::INFINITY, f64::INFINITY);
    let mut touching = false;
    for j in 0..n {
        let (r, rdot, thdot, s, co) = (radius[j], radial_rate[j], orbital_rate[j], sin[j], cos[j]);
        let (x, z) = (r * co, r * s);
        px[j] = x;
        pz[j] = z;
        vx[j] = rdot * co - r * thdot * s;
        vz[j] = rdot * s + r * thdot * co;
        inverse_radius[j] = 1.0 / r;
        let (dx, dz) = (x - previous_x, z - previous_z);
        touching |= dx * dx + dz * dz < pair_limit;
        (previous_x, previous_z) = (x, z);
    }
    // The pair that closes the ring: roller N − 1 and roller 0.
    let (dx, dz) = (px[0] - previous_x, pz[0] - previous_z);
    touching | (dx * dx + dz * dz < pair_limit)
}

/// The roller equations of motion in the outer ring's translating frame (Eqs. 28–29,
/// docs/model.md §8): gravity and the frame's acceleration act together as (gy, gz) =
/// g ẑ + q̈_o; 1/m_b and 1/I_b given.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn roller_equations(
    (gy, gz, inverse_mass, inverse_inertia): (f64, f64, f64, f64),
    radius: &[f64],
    radial_rate: &[f64],
    orbital_rate: &[f64],
    spin_rate: &[f64],
    sin: &[f64],
    cos: &[f64],
    inverse_radius: &[f64],
    fy: &[f64],
    fz: &[f64],
    moment: &[f64],
    d_radius: &mut [f64],
    d_radial_rate: &mut [f64],
    d_azimuth: &mut [f64],
    d_orbital_rate: &mut [f64],
    d_spin: &mut [f64],
    d_spin_rate: &mut [f64],
) {
    let n = radius.len();
    let (radial_rate, orbital_rate, spin_rate) =
        (&radial_rate[..n], &orbital_rate[..n], &spin_rate[..n]);
    let (sin, cos, inverse_radius) = (&sin[..n], &cos[..n], &inverse_radius[..n]);
    let (fy, fz, moment) = (&fy[..n], &fz[..n], &moment[..n]);
    let (d_radius, d_radial_rate, d_azimuth) = (
        &mut d_radius[..n],
        &mut d_radial_rate[..n],
        &mut d_azimuth[..n],
    );
    let (d_orbital_rate, d_spin, d_spin_rate) = (
        &mut d_orbital_rate[..n],
        &mut d_spin[..n],
        &mut d_spin_rate[..n],
    );
    for j in 0..n {
        let (r, rdot, thdot, s, co) = (radius[j], radial_rate[j], orbital_rate[j], sin[j], cos[j]);
        let f_r = fy[j] * co + fz[j] * s;
        let f_t = -fy[j] * s + fz[j] * co;
        let g_r = gy * co + gz * s;
        let g_t = -gy * s + gz * co;
        d_radius[j] = rdot;
        d_radial_rate[j] = r * thdot * thdot + f_r * inverse_mass - g_r;
        d_azimuth[j] = thdot;
        d_orbital_rate[j] = (f_t * inverse_mass - g_t - 2.0 * rdot * thdot) * inverse_radius[j];
        d_spin[j] = spin_rate[j];
        d_spin_rate[j] = moment[j] * inverse_inertia;
    }
}

/// Right-hand side ẏ = f(y) of the equations of motion for the inputs `inputs` of this
/// instant (Eqs. 26–29).
///
/// Rollers are described in the frame of the outer ring (docs/model.md §8, as in Gupta's model): r_j,
/// θ_j are polar coordinates about the outer-ring centre c_o, and that frame translates with the
/// housing without rotating. Per roller j (centre p = c_o + r e_r, velocity relative to the ring
/// ṗ − ċ_o = ṙ e_r + r θ̇ e_θ):
/// - inner contact: n = (p − c_r)/|p − c_r|, δ_i = R_i + r_b − |p − c_r| (Eq. 1), normal force
///   N_i = max(K_c δ_i^(10/9) + c_rr δ̇_i, 0) along +n on the roller; tangent t = X × n;
///   slip of race over roller v_s = t·(ċ_r − ṗ) + ω_i R_i + ω_b r_b (Eq. 3); traction
///   κ(v_s) N_i along t on the roller (Eqs. 5–6), spin moment −r_b κ N_i, ring gets the opposite
///   force and the torque −R_i κ N_i;
/// - outer contact: n = (p − c_o)/|p − c_o| = e_r, δ_o = r + r_b − R_o, normal force along −n,
///   slip v_s = t·(ċ_o − ṗ) − ω_b r_b, spin moment +r_b κ N_o, ring gets the opposite force;
/// - roller–roller contact with the next roller (docs/model.md §9): Hertz line contact with the same
///   K_c and c_rr, δ = d_b − |p_(j+1) − p_j|, normal force only;
/// - Eq. 28 in the translating frame: m_b (r̈ − r θ̇²) = F_r − m_b (g ẑ + q̈_o)·e_r,
///   m_b (r θ̈ + 2 ṙ θ̇) = F_θ − m_b (g ẑ + q̈_o)·e_θ, where q̈_o + g ẑ is the outer ring's
///   acceleration without gravity, computed first from this evaluation's forces (they depend on
///   positions and velocities only); Eq. 29: I_b ω̇_b = M_b.
///
/// Rings (Eqs. 26–27 with the support attached to a moving frame, docs/model.md §5), absolute:
/// m_o q̈_o = Σ F_(rollers→outer) − k_o (q_o − q_f) − c_o (q̇_o − q̇_f) − (0, m_o g + W);
/// m_r q̈_r = Σ F_(rollers→inner) + (0, P − m_r g).
///
/// A rigid translation of the whole bearing changes only the ring coordinates, never the
/// contact geometry: the results do not depend on where the bearing sits. The work is done in
/// passes over the rollers, on the arrays of [`Scratch`]; the ring loads are summed in roller
/// order.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
pub(super) fn derivatives(
    c: &Constants,
    inputs: &Inputs,
    reference_z: f64,
    y: &[f64],
    dy: &mut [f64],
    azimuths: Option<&AzimuthCache>,
    scratch: &mut Scratch,
    probe: Option<&mut Probe>,
) {
    let layout = c.layout;
    let n = layout.n;
    let (yo, zo, vyo, vzo) = (y[OUTER_Y], y[OUTER_Z], y[OUTER_VY], y[OUTER_VZ]);
    let (yr, zr, vyr, vzr) = (y[INNER_Y], y[INNER_Z], y[INNER_VY], y[INNER_VZ]);
    let omega_i = inputs.shaft_speed;
    let inner_surface_speed = omega_i * c.inner_radius;
    // First, though used last: its division and square root then overlap the roller passes.
    let (wheel_rail, bracket) = c.wheel_rail(inputs, y, reference_z);

    let rollers = &y[RING_STATES..layout.rollers_end()];
    let (radius, rest) = rollers.split_at(n);
    let (radial_rate, rest) = rest.split_at(n);
    let (azimuth, rest) = rest.split_at(n);
    let (orbital_rate, rest) = rest.split_at(n);
    let (spin, spin_rate) = rest.split_at(n);

    let Scratch {
        sin,
        cos,
        px,
        pz,
        vx,
        vz,
        inverse_radius,
        inner_defect,
        outer_defect,
        defect_angle,
        contacts,
        fy,
        fz,
        moment,
        pair_fy,
        pair_fz,
    } = scratch;
    // Slices of exactly N values, so that indexing them by 0..N needs no bounds checks.
    let sin = &mut sin[..n];
    let cos = &mut cos[..n];
    let px = &mut px[..n];
    let pz = &mut pz[..n];
    let vx = &mut vx[..n];
    let vz = &mut vz[..n];
    let inverse_radius = &mut inverse_radius[..n];
    let fy = &mut fy[..n];
    let fz = &mut fz[..n];
    let moment = &mut moment[..n];
    let pair_fy = &mut pair_fy[..n];
    let pair_fz = &mut pair_fz[..n];

    // Pass 1: sin θ, cos θ (from the step's cache when there is one).
    match azimuths {
        Some(cache) => cache.sin_cos_all(azimuth, sin, cos),
        None => {
            for j in 0..n {
                (sin[j], cos[j]) = elementary::sin_cos(azimuth[j]);
            }
        }
    }
    // Pass 2: roller centres and velocities relative to the outer ring, ṙ e_r + r θ̇ e_θ.
    let pairs_touch = roller_centres(
        radius,
        radial_rate,
        orbital_rate,
        sin,
        cos,
        c.pair_contact_limit,
        px,
        pz,
        vx,
        vz,
        inverse_radius,
    );
    // Pass 3: defect terms. Without defects the rows keep the zeros of `Scratch::new` (a
    // model's defects never change, and each model has its own scratch); with defects they are
    // a function of this state alone (`defect_rows` clears what the last evaluation set).
    let has_defects = c.defects != Defects::default();
    if has_defects {
        defect_rows(
            c,
            (y[INNER_ANGLE], omega_i),
            [azimuth, orbital_rate, spin, spin_rate],
            [inner_defect, outer_defect],
            defect_angle,
        );
    }
    // Pass 4: race contacts.
    let ring = race_contacts(
        c,
        &RingKinematics {
            inner: [yr - yo, zr - zo, vyr - vyo, vzr - vzo],
            inner_surface_speed,
        },
        &RollerRows {
            radius,
            radial_rate,
            orbital_rate,
            spin_rate,
            sin,
            cos,
            inverse_radius,
            px,
            pz,
            vx,
            vz,
        },
        (has_defects, [inner_defect, outer_defect]),
        contacts,
        [fy, fz, moment],
    );
    // Pass 5: roller–roller contact between neighbours j and j + 1 (cyclic), computed only
    // when a pair touches (a loop that vectorizes tells); without contact the pairs change
    // nothing.
    let mut pair_dissipated = 0.0;
    if pairs_touch {
        for j in 0..n {
            let k = if j + 1 < n { j + 1 } else { 0 };
            let dissipated;
            (pair_fy[j], pair_fz[j], dissipated) = roller_pair(
                c,
                (px[j], pz[j]),
                (px[k], pz[k]),
                (vx[j], vz[j]),
                (vx[k], vz[k]),
            );
            pair_dissipated += dissipated;
        }
        fy[0] = fy[0] - pair_fy[0] + pair_fy[n - 1];
        fz[0] = fz[0] - pair_fz[0] + pair_fz[n - 1];
        for j in 1..n {
            fy[j] = fy[j] + pair_fy[j - 1] - pair_fy[j];
            fz[j] = fz[j] + pair_fz[j - 1] - pair_fz[j];
        }
    }

    let (outer_force, inner_force, torque) = (ring.outer, ring.inner, ring.inner_torque);

    // Support (Eq. 26 with the frame of docs/model.md §5) and wheel–rail force (Eq. 13).
    let support = [
        -c.support_stiffness * (yo - inputs.frame_displacement[0])
            - c.support_damping * (vyo - inputs.frame_velocity[0]),
        -c.support_stiffness * (zo - inputs.frame_displacement[1])
            - c.support_damping * (vzo - inputs.frame_velocity[1]),
    ];

    // Rings first: the outer ring's acceleration enters the roller equations. `carried` is
    // q̈_o + g ẑ, the acceleration of the roller frame less gravity [m/s²].
    let inverse_outer_mass = 1.0 / c.outer_mass;
    let carried = [
        (outer_force[0] + support[0]) * inverse_outer_mass,
        (outer_force[1] + support[1] - inputs.car_body_load) * inverse_outer_mass,
    ];
    dy[OUTER_Y] = vyo;
    dy[OUTER_Z] = vzo;
    dy[OUTER_VY] = carried[0];
    dy[OUTER_VZ] = carried[1] - GRAVITY;
    let sensor = layout.sensor();
    c.sensor.derivatives(
        [dy[OUTER_VY], dy[OUTER_VZ]],
        &y[sensor..sensor + SENSOR_STATES],
        &mut dy[sensor..sensor + SENSOR_STATES],
    );
    dy[INNER_Y] = vyr;
    dy[INNER_Z] = vzr;
    dy[INNER_VY] = inner_force[0] / c.inner_mass;
    dy[INNER_VZ] = (inner_force[1] + wheel_rail) / c.inner_mass - GRAVITY;
    dy[INNER_ANGLE] = omega_i;
    dy[DISTANCE] = omega_i * c.wheel_radius;
    // Energy account: the drive's power (its torque −Σ M on the inner ring times ω_i) and the
    // power lost in the contacts and the support's damper.
    let support_slip = [
        vyo - inputs.frame_velocity[0],
        vzo - inputs.frame_velocity[1],
    ];
    dy[layout.drive_work()] = -torque * omega_i;
    dy[layout.dissipated()] = ring.dissipated
        + pair_dissipated
        + c.support_damping
            * (support_slip[0] * support_slip[0] + support_slip[1] * support_slip[1]);

    // Roller equations of motion in the outer ring's translating frame (Eqs. 28–29, docs/model.md
    // §8): gravity and the frame's acceleration act together as (gy, gz) = g ẑ + q̈_o.
    let (d_radius, rest) = dy[RING_STATES..layout.rollers_end()].split_at_mut(n);
    let (d_radial_rate, rest) = rest.split_at_mut(n);
    let (d_azimuth, rest) = rest.split_at_mut(n);
    let (d_orbital_rate, rest) = rest.split_at_mut(n);
    let (d_spin, d_spin_rate) = rest.split_at_mut(n);
    // Multiplications by 1/m_b and 1/I_b: a division costs several multiplications' time.
    roller_equations(
        (
            carried[0],
            carried[1],
            1.0 / c.roller_mass,
            1.0 / c.roller_inertia,
        ),
        radius,
        radial_rate,
        orbital_rate,
        spin_rate,
        sin,
        cos,
        inverse_radius,
        fy,
        fz,
        moment,
        d_radius,
        d_radial_rate,
        d_azimuth,
        d_orbital_rate,
        d_spin,
        d_spin_rate,
    );

    if let Some(p) = probe {
        p.inner_load[..n].copy_from_slice(&contacts.output[0][n..2 * n]);
        p.outer_load[..n].copy_from_slice(&contacts.output[0][..n]);
        p.wheel_rail_force = wheel_rail;
        p.wheel_rail_bracket = bracket;
        p.support_force = support;
        p.friction_torque = -torque;
        p.minimum_roller_gap = (0..n)
            .map(|j| {
                let k = (j + 1) % n;
                let (dx, dz) = (px[k] - px[j], pz[k] - pz[j]);
                (dx * dx + dz * dz).sqrt() - c.roller_diameter
            })
            .fold(f64::INFINITY, f64::min);
    }
}

/// Plain-data snapshot of a model: everything that, with its [`Parameters`], determines its
/// future (for FMU states). The parameters are not in it: the FMU state holds them once, and
/// [`Model::restore`] takes them beside the snapshot.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ModelSnapshot {
    /// Car-body load at initialization: P0 and the stability check derive from it.
    initial_car_body_load: f64,
    inputs: Inputs,
    state: Vec<f64>,
    reference_z: f64,
    rhs_evaluations: u64,
    contact_loss_count: u64,
    contact_lost_in_last_step: bool,
}

/// The bearing model: parameters, inputs held over a step, and the state at the current time.
#[derive(Debug, Clone)]
pub struct Model {
    pub(super) parameters: Parameters,
    pub(super) derived: Derived,
    initial_car_body_load: f64,
    pub(super) constants: Constants,
    pub(super) inputs: Inputs,
    pub(super) state: Vec<f64>,
    /// z_r of the static equilibrium: the zero of the wheel–rail deflection (docs/model.md §4) [m].
    pub(super) reference_z: f64,
    rhs_evaluations: u64,
    contact_loss_count: u64,
    contact_lost_in_last_step: bool,
    work: Rk4Workspace,
    azimuths: AzimuthCache,
    scratch: Box<Scratch>,
    backup: Vec<f64>,
}

impl Model {
    /// Validates parameters and inputs, then places the bearing in its quasi-static equilibrium
    /// (docs/model.md §9) with rollers at their kinematic orbital and spin speeds.
    pub fn new(parameters: Parameters, inputs: Inputs) -> Result<Model, ModelError> {
        Model::new_with(parameters, inputs, &InputDerivatives::default())
    }

    /// As [`Model::new`], with the inputs' time derivatives at t = 0 (a rail already moving).
    pub fn new_with(
        parameters: Parameters,
        inputs: Inputs,
        derivatives: &InputDerivatives,
    ) -> Result<Model, ModelError> {
        inputs.validate()?;
        let derived = parameters.derive(inputs.car_body_load)?;
        let constants = Constants::new(&parameters, &derived);
        let len = constants.layout.len();
        let mut model = Model {
            parameters,
            derived,
            initial_car_body_load: inputs.car_body_load,
            constants,
            inputs,
            state: vec![0.0; len],
            reference_z: 0.0,
            rhs_evaluations: 0,
            contact_loss_count: 0,
            contact_lost_in_last_step: false,
            work: Rk4Workspace::new(len),
            azimuths: AzimuthCache::new(),
            scratch: Box::new(Scratch::new()),
            backup: vec![0.0; len],
        };
        model.settle(derivatives)?;
        Ok(model)
    }

    pub fn parameters(&self) -> &Parameters {
        &self.parameters
    }

    pub fn derived(&self) -> &Derived {
        &self.derived
    }

    pub fn inputs(&self) -> &Inputs {
        &self.inputs
    }

    /// The raw state vector (layout in the module documentation).
    pub fn state(&self) -> &[f64] {
        &self.state
    }

    /// State of roller `j` (0-based).
    pub fn roller(&self, j: usize) -> RollerState {
        let l = self.constants.layout;
        let y = &self.state;
        RollerState {
            radius: y[l.radius(j)],
            radial_rate: y[l.radial_rate(j)],
            azimuth: y[l.azimuth(j)],
            orbital_rate: y[l.orbital_rate(j)],
            spin: y[l.spin(j)],
            spin_rate: y[l.spin_rate(j)],
        }
    }

    /// Kinematic (pure-rolling) orbital speed and absolute spin rate at the current shaft speed
    /// [rad/s] (docs/model.md §3).
    pub fn kinematic_speeds(&self) -> (f64, f64) {
        self.constants.kinematic_speeds(self.inputs.shaft_speed)
    }

    /// Replaces all inputs after validating them; on error nothing changes.
    pub fn set_inputs(&mut self, inputs: Inputs) -> Result<(), ModelError> {
        inputs.validate()?;
        self.inputs = inputs;
        Ok(())
    }

    /// Advances the state by `step` seconds with the inputs held (no input derivatives): see
    /// [`Model::advance_with`].
    pub fn advance(&mut self, step: f64) -> Result<(), ModelError> {
        self.advance_with(step, &InputDerivatives::default())
    }

    /// [`Model::advance_compiled`] on the instruction-set path of this process
    /// (`crate::dispatch_unsafe`: the fastest this processor runs, or the one
    /// `AXLEBOXBEARING_ISA` names), the same path the FMU takes. Every path gives the same bits.
    pub fn advance_with(
        &mut self,
        step: f64,
        derivatives: &InputDerivatives,
    ) -> Result<(), ModelError> {
        let isa = crate::dispatch_unsafe::Isa::of_process().isa;
        crate::dispatch_unsafe::advance(isa, self, step, derivatives)
    }

    /// Advances the state by `step` seconds with fixed RK4 substeps of `substepSize`; the last
    /// substep is shorter when `step` is not a whole number of substeps (within 1e-9 of a
    /// substep it is treated as whole). Each RK4 stage reads the inputs on their Taylor
    /// polynomial about the step's start, with `derivatives` and the rate inputs
    /// (`input_trajectory.rs`); after the step the inputs hold their values at its end. On a
    /// non-finite or physically impossible state the state and inputs at the start of the step
    /// are restored and `ModelError::Diverged` returned, with `time` the offset into the step
    /// where it was detected.
    ///
    /// Inlined with the whole substep into each copy `crate::dispatch_unsafe` compiles for an
    /// instruction set; call [`Model::advance_with`], which picks the copy.
    #[inline(always)]
    pub(crate) fn advance_compiled(
        &mut self,
        step: f64,
        derivatives: &InputDerivatives,
    ) -> Result<(), ModelError> {
        let h = self.parameters.substep_size;
        let ratio = step / h;
        let mut whole = ratio.round();
        if (ratio - whole).abs() > 1e-9 * ratio.max(1.0) {
            whole = ratio.floor();
        }
        let whole = whole as u64;
        let rest = step - whole as f64 * h;
        let last = if rest > 1e-9 * h { Some(rest) } else { None };
        self.backup.copy_from_slice(&self.state);
        let saved = (
            self.rhs_evaluations,
            self.contact_loss_count,
            self.contact_lost_in_last_step,
        );
        self.contact_lost_in_last_step = false;
        let start = self.inputs;
        let moving = derivatives.moves(&start);
        let substeps = whole + u64::from(last.is_some());
        for i in 0..substeps {
            let this = if i < whole { h } else { rest };
            // Stage inputs at the substep's start, middle and end; τ = i h, never a sum.
            let stage = if moving {
                let tau = i as f64 * h;
                [
                    start.extrapolated(derivatives, tau),
                    start.extrapolated(derivatives, tau + 0.5 * this),
                    start.extrapolated(derivatives, tau + this),
                ]
            } else {
                [start; 3]
            };
            self.substep(this, &stage);
            // A cheap check every 1024 substeps and at the end keeps a blow-up from running on.
            if (i % 1024 == 1023 || i + 1 == substeps)
                && let Err(cause) = self.check_state(&stage[2])
            {
                self.state.copy_from_slice(&self.backup);
                (
                    self.rhs_evaluations,
                    self.contact_loss_count,
                    self.contact_lost_in_last_step,
                ) = saved;
                let elapsed = (i.min(whole)) as f64 * h;
                return Err(ModelError::Diverged {
                    time: elapsed,
                    cause,
                });
            }
        }
        if moving {
            self.inputs = start.extrapolated(derivatives, step);
        }
        Ok(())
    }

    /// One RK4 substep of `h` with the inputs `stage` at its start, middle and end.
    #[inline(always)]
    fn substep(&mut self, h: f64, stage: &[Inputs; 3]) {
        let Model {
            constants,
            reference_z,
            state,
            work,
            azimuths,
            scratch,
            ..
        } = self;
        let n = constants.layout.n;
        azimuths.refresh(&state[constants.layout.azimuth(0)..constants.layout.azimuth(0) + n]);
        let rhs = SubstepRhs {
            constants,
            stage,
            reference_z: *reference_z,
            azimuths,
            scratch,
        };
        rk4_step(state, h, work, rhs);
        self.rhs_evaluations += 4;
        let (_, bracket) = self
            .constants
            .wheel_rail(&stage[2], &self.state, self.reference_z);
        if bracket <= 0.0 {
            self.contact_loss_count += 1;
            self.contact_lost_in_last_step = true;
        }
    }

    /// Finite state, rollers between the races within a roller radius (measured from the
    /// outer-ring centre, so wherever the bearing sits), the rings within 10 mm of
    /// each other and the housing within 250 mm of its frame (a soft primary suspension
    /// carrying the car body deflects by tens of millimetres; more is a blow-up): anything else
    /// means the integration has diverged.
    fn check_state(&self, inputs: &Inputs) -> Result<(), String> {
        if let Some(i) = self.state.iter().position(|v| !v.is_finite()) {
            return Err(format!("state component {i} is not finite"));
        }
        let c = &self.constants;
        for j in 0..c.layout.n {
            let r = self.state[c.layout.radius(j)];
            if (r - c.pitch_radius).abs() > c.roller_radius {
                return Err(format!(
                    "roller {} left the raceways (radial position {r:.6} m about the outer-ring \
                     centre, pitch radius {:.6} m)",
                    j + 1,
                    c.pitch_radius
                ));
            }
        }
        let to_frame = [
            self.state[OUTER_Y] - inputs.frame_displacement[0],
            self.state[OUTER_Z] - inputs.frame_displacement[1],
        ];
        let between = [
            self.state[INNER_Y] - self.state[OUTER_Y],
            self.state[INNER_Z] - self.state[OUTER_Z],
        ];
        if to_frame.iter().any(|d| d.abs() > 0.25) || between.iter().any(|d| d.abs() > 0.01) {
            return Err(format!(
                "ring displacement out of range (housing vs frame {:.3e}, {:.3e} m, limit \
                 0.25 m; inner vs outer ring {:.3e}, {:.3e} m, limit 0.01 m)",
                to_frame[0], to_frame[1], between[0], between[1]
            ));
        }
        Ok(())
    }

    /// Outputs at the current state and inputs (one extra right-hand-side evaluation, not
    /// counted in [`Model::rhs_evaluations`]).
    pub fn outputs(&self) -> Outputs {
        let c = &self.constants;
        let n = c.layout.n;
        let mut dy = [0.0f64; RING_STATES + 6 * MAX_ROLLERS + 2 + SENSOR_STATES];
        let mut probe = Probe::default();
        derivatives(
            c,
            &self.inputs,
            self.reference_z,
            &self.state,
            &mut dy[..c.layout.len()],
            None,
            &mut Scratch::new(),
            Some(&mut probe),
        );
        let y = &self.state;
        let mut azimuth = [0.0; MAX_ROLLERS];
        let mut cage = 0.0;
        for j in 0..n {
            azimuth[j] = y[c.layout.azimuth(j)].rem_euclid(std::f64::consts::TAU);
            cage += y[c.layout.orbital_rate(j)];
        }
        Outputs {
            outer_ring: RingMotion {
                displacement: [y[OUTER_Y], y[OUTER_Z]],
                velocity: [y[OUTER_VY], y[OUTER_VZ]],
                acceleration: [dy[OUTER_VY], dy[OUTER_VZ]],
            },
            inner_ring: RingMotion {
                displacement: [y[INNER_Y], y[INNER_Z]],
                velocity: [y[INNER_VY], y[INNER_VZ]],
                acceleration: [dy[INNER_VY], dy[INNER_VZ]],
            },
            wheel_rail_force: probe.wheel_rail_force,
            wheel_rail_contact_lost: probe.wheel_rail_bracket <= 0.0
                || self.contact_lost_in_last_step,
            support_force: probe.support_force,
            cage_speed: cage / n as f64,
            friction_torque: probe.friction_torque,
            minimum_roller_gap: probe.minimum_roller_gap,
            roller_inner_load: probe.inner_load,
            roller_outer_load: probe.outer_load,
            roller_azimuth: azimuth,
            frequencies: Frequencies::new(&self.parameters, self.inputs.shaft_speed),
            track_irregularity_at_wheel: c.track_irregularity(&self.inputs, y[DISTANCE]),
            vehicle_speed: self.inputs.shaft_speed * c.wheel_radius,
            distance: y[DISTANCE],
            sensor_acceleration: SensorChain::output(&y[c.layout.sensor()..]),
        }
    }

    /// Right-hand-side evaluations since initialization (4 per RK4 substep).
    pub fn rhs_evaluations(&self) -> u64 {
        self.rhs_evaluations
    }

    /// Substeps, since initialization, that ended with the wheel–rail contact lost.
    pub fn contact_loss_count(&self) -> u64 {
        self.contact_loss_count
    }

    /// Total mechanical energy [J]: kinetic energy of rings and rollers (orbit and spin; the
    /// prescribed shaft rotation excluded), Hertz potentials of all contacts (with the defects'
    /// reductions), support spring (frame at rest), wheel–rail contact U = (2/5) G
    /// bracket^(5/2), gravity and the car-body load as a constant force. With constant inputs, a
    /// smooth track and the Hertz wheel–rail contact its change equals the drive's work less
    /// the dissipated energy ([`Model::energy_account`]); conserved when traction and all
    /// damping are off and there is no inner-race defect (whose rotation with the shaft is
    /// driven).
    pub fn energy(&self) -> f64 {
        let c = &self.constants;
        let y = &self.state;
        let l = c.layout;
        let mut e = 0.5 * c.outer_mass * (y[OUTER_VY].powi(2) + y[OUTER_VZ].powi(2))
            + 0.5 * c.inner_mass * (y[INNER_VY].powi(2) + y[INNER_VZ].powi(2));
        e += 0.5
            * c.support_stiffness
            * ((y[OUTER_Y] - self.inputs.frame_displacement[0]).powi(2)
                + (y[OUTER_Z] - self.inputs.frame_displacement[1]).powi(2));
        e += (c.outer_mass * GRAVITY + self.inputs.car_body_load) * y[OUTER_Z];
        e += c.inner_mass * GRAVITY * y[INNER_Z];
        let bracket = c.wheel_rail_bracket(0.0, y[INNER_Z], self.reference_z);
        if bracket > 0.0 {
            e += 0.4 * c.wheel_rail_constant * bracket * bracket * bracket.sqrt();
        }
        // Rollers: positions relative to the outer ring; absolute velocity ċ_o + ṙ e_r + r θ̇ e_θ.
        let mut p = [[0.0f64; 2]; MAX_ROLLERS];
        let (yr, zr) = (y[INNER_Y] - y[OUTER_Y], y[INNER_Z] - y[OUTER_Z]);
        // The potentials of the contacts as they are, defects included.
        let (mut inner_d, mut outer_d) = (DefectRows::new(), DefectRows::new());
        let row = |first: usize| &y[first..first + l.n];
        defect_rows(
            c,
            (y[INNER_ANGLE], self.inputs.shaft_speed),
            [
                row(l.azimuth(0)),
                row(l.orbital_rate(0)),
                row(l.spin(0)),
                row(l.spin_rate(0)),
            ],
            [&mut inner_d, &mut outer_d],
            &mut [0.0; MAX_ROLLERS],
        );
        for j in 0..l.n {
            let (r, rdot, thdot) = (y[l.radius(j)], y[l.radial_rate(j)], y[l.orbital_rate(j)]);
            let (s, co) = elementary::sin_cos(y[l.azimuth(j)]);
            p[j] = [r * co, r * s];
            let v = [
                y[OUTER_VY] + rdot * co - r * thdot * s,
                y[OUTER_VZ] + rdot * s + r * thdot * co,
            ];
            e += 0.5 * c.roller_mass * (v[0] * v[0] + v[1] * v[1]);
            e += 0.5 * c.roller_inertia * y[l.spin_rate(j)].powi(2);
            e += c.roller_mass * GRAVITY * (y[OUTER_Z] + r * s);
            let di = c.inner_radius + c.roller_radius
                - ((p[j][0] - yr).powi(2) + (p[j][1] - zr).powi(2)).sqrt()
                - inner_d.reduction[j];
            let d_o = r + c.roller_radius - c.outer_radius - outer_d.reduction[j];
            e += hertz_energy(c.contact.stiffness, di) + hertz_energy(c.contact.stiffness, d_o);
        }
        for j in 0..l.n {
            let k = (j + 1) % l.n;
            let dist = ((p[k][0] - p[j][0]).powi(2) + (p[k][1] - p[j][1]).powi(2)).sqrt();
            e += hertz_energy(c.contact.stiffness, c.roller_diameter - dist);
        }
        e
    }

    /// (work done by the shaft drive, energy dissipated) since initialization [J], integrated
    /// with the state: the drive's power is its torque on the inner ring times ω_i, the
    /// dissipation that of contact damping (N − Q) δ̇, traction slip κ N v_s and the support
    /// damper c_o |q̇_o − q̇_f|².
    pub fn energy_account(&self) -> (f64, f64) {
        let l = self.constants.layout;
        (self.state[l.drive_work()], self.state[l.dissipated()])
    }

    /// Puts the measurement chain at rest on the housing acceleration of the current state and
    /// inputs (sensor.rs): the filters start in steady state at the equilibrium.
    pub(super) fn start_sensor_at_rest(&mut self) {
        let c = &self.constants;
        let mut dy = vec![0.0; c.layout.len()];
        derivatives(
            c,
            &self.inputs,
            self.reference_z,
            &self.state,
            &mut dy,
            None,
            &mut Scratch::new(),
            None,
        );
        let sensor = c.layout.sensor();
        SensorChain::at_rest(
            [dy[OUTER_VY], dy[OUTER_VZ]],
            &mut self.state[sensor..sensor + SENSOR_STATES],
        );
    }

    /// Plain-data copy of everything that determines the future of this model.
    pub fn snapshot(&self) -> ModelSnapshot {
        ModelSnapshot {
            initial_car_body_load: self.initial_car_body_load,
            inputs: self.inputs,
            state: self.state.clone(),
            reference_z: self.reference_z,
            rhs_evaluations: self.rhs_evaluations,
            contact_loss_count: self.contact_loss_count,
            contact_lost_in_last_step: self.contact_lost_in_last_step,
        }
    }

    /// Rebuilds a model from its parameters and a snapshot; it continues bit-identically. Both
    /// are checked (parameters valid, state of the right length for them and finite) since
    /// they may come from a file.
    pub fn restore(parameters: Parameters, snapshot: ModelSnapshot) -> Result<Model, ModelError> {
        let derived = parameters.derive(snapshot.initial_car_body_load)?;
        snapshot.inputs.validate()?;
        let constants = Constants::new(&parameters, &derived);
        let len = constants.layout.len();
        if snapshot.state.len() != len
            || snapshot.state.iter().any(|v| !v.is_finite())
            || !snapshot.reference_z.is_finite()
        {
            return Err(ModelError::InvalidSnapshot {
                rule: format!(
                    "it holds {} values and must hold {len} finite values for {} rollers",
                    snapshot.state.len(),
                    constants.layout.n
                ),
            });
        }
        Ok(Model {
            parameters,
            derived,
            initial_car_body_load: snapshot.initial_car_body_load,
            constants,
            inputs: snapshot.inputs,
            state: snapshot.state,
            reference_z: snapshot.reference_z,
            rhs_evaluations: snapshot.rhs_evaluations,
            contact_loss_count: snapshot.contact_loss_count,
            contact_lost_in_last_step: snapshot.contact_lost_in_last_step,
            work: Rk4Workspace::new(len),
            azimuths: AzimuthCache::new(),
            scratch: Box::new(Scratch::new()),
            backup: vec![0.0; len],
        })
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

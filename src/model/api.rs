//! The [`Model`] API: construction (with the equilibrium start of equilibrium.rs), the step
//! (`advance`, `advance_with` through the instruction-set dispatch, `advance_compiled`), the
//! state check, the outputs, and snapshot and restore; and the public types of the outputs.

use serde::{Deserialize, Serialize};

use super::azimuth::AzimuthCache;
use super::constants::Constants;
use super::declared::Parameters;
use super::derivatives::{
    Probe, Scratch, SubstepRhs, add_flexible_track, add_longitudinal_creep, derivatives,
};
use super::derived::Derived;
use super::error::ModelError;
use super::frequencies::Frequencies;
use super::friction::PalmgrenTorque;
use super::input_trajectory::InputDerivatives;
use super::inputs::Inputs;
use super::integrator::{Rk4Workspace, rk4_step};
use super::layout::{
    DISTANCE, INNER_ANGLE, INNER_VY, INNER_VZ, INNER_Y, INNER_Z, OUTER_VY, OUTER_VZ, OUTER_Y,
    OUTER_Z, RING_STATES, TRACK_STATES,
};
use super::parameters::MAX_ROLLERS;
use super::sensor::{SENSOR_STATES, SensorChain};
use super::track::TrackTable;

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
    /// Radial load the bearing carries: |force of the rollers on the inner ring| [N].
    pub bearing_radial_load: f64,
    /// Palmgren's empirical friction torque at that load and the shaft speed (friction.rs).
    pub bearing_friction: PalmgrenTorque,
    /// How much the wheel's flat and polygon lower the wheel at the contact [m] (wheel.rs).
    pub wheel_radius_reduction: f64,
    /// The rail's deflection under the wheel, down from the unloaded track [m] (0 on the rigid
    /// rail; flexible_track.rs).
    pub rail_deflection: f64,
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
        let (derived, constants) = build(&parameters, inputs.car_body_load)?;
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
        let (_, bracket) = self.constants.wheel_rail(
            &stage[2],
            &self.state,
            self.constants
                .wheel_reference(self.reference_z, &self.state),
        );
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
        let mut dy = [0.0f64; RING_STATES + 6 * MAX_ROLLERS + 2 + SENSOR_STATES + TRACK_STATES];
        let mut probe = Probe::default();
        let reference_z = c.wheel_reference(self.reference_z, &self.state);
        derivatives(
            c,
            &self.inputs,
            reference_z,
            &self.state,
            &mut dy[..c.layout.len()],
            &mut Scratch::new(),
            (None, Some(&mut probe)),
        );
        if let Some(creep) = &c.longitudinal_creep {
            add_longitudinal_creep(c, creep, &self.inputs, reference_z, &self.state, &mut dy);
        }
        if let Some(track) = &c.flexible_track {
            add_flexible_track(c, track, &self.inputs, reference_z, &self.state, &mut dy);
        }
        let y = &self.state;
        let p = &self.parameters;
        let [fy, fz] = probe.bearing_load;
        let bearing_radial_load = (fy * fy + fz * fz).sqrt();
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
            bearing_radial_load,
            wheel_radius_reduction: c.wheel.map_or(0.0, |w| w.reduction(y[INNER_ANGLE])),
            rail_deflection: if c.layout.track {
                y[c.layout.track()]
            } else {
                0.0
            },
            bearing_friction: PalmgrenTorque::new(
                (p.friction_viscous_factor, p.friction_load_factor),
                p.lubricant_viscosity,
                self.inputs.shaft_speed,
                bearing_radial_load,
                2.0 * c.pitch_radius,
            ),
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

    /// Puts the measurement chain at rest on the housing acceleration of the current state and
    /// inputs (sensor.rs): the filters start in steady state at the equilibrium.
    pub(super) fn start_sensor_at_rest(&mut self) {
        let c = &self.constants;
        let mut dy = vec![0.0; c.layout.len()];
        derivatives(
            c,
            &self.inputs,
            c.wheel_reference(self.reference_z, &self.state),
            &self.state,
            &mut dy,
            &mut Scratch::new(),
            (None, None),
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
        let (derived, constants) = build(&parameters, snapshot.initial_car_body_load)?;
        snapshot.inputs.validate()?;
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

/// The derived quantities and the constants of `parameters` at the car-body load
/// `car_body_load` of initialization, with the track profile (a file track is read here, and
/// its standard deviation is the one reported).
fn build(parameters: &Parameters, car_body_load: f64) -> Result<(Derived, Constants), ModelError> {
    let mut derived = parameters.derive(car_body_load)?;
    let track = parameters.track_table(&derived)?;
    if let Some(TrackTable::Measured(measured)) = &track {
        derived.track_standard_deviation = measured.standard_deviation();
    }
    let constants = Constants::new(parameters, &derived, track);
    Ok((derived, constants))
}

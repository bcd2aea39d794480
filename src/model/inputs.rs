//! The continuous inputs: [`Inputs`], the values at one instant; [`Input`], the name of each
//! (its position in [`Inputs::to_array`]); and the range each is accepted in ([`INPUT_RANGES`]).
//! Their checks, which refuse with a [`ModelError`](super::error::ModelError), are in
//! parameters.rs; their extrapolation inside a step is in input_trajectory.rs.

use serde::{Deserialize, Serialize};

/// Inputs at the current time; inside a communication step they follow their Taylor polynomial
/// (`input_trajectory.rs`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Inputs {
    /// Shaft (inner ring) angular speed ω_i about +X [rad/s].
    pub shaft_speed: f64,
    /// Car-body load W pressing the housing down [N].
    pub car_body_load: f64,
    /// Displacement (y, z) of the frame the support spring is attached to [m] (docs/model.md §5).
    pub frame_displacement: [f64; 2],
    /// Velocity (y, z) of that frame [m/s].
    pub frame_velocity: [f64; 2],
    /// Track irregularity TI at the wheel [m], used when the track source is external.
    pub track_irregularity: f64,
    /// Its rate dTI/dt [m/s], for masters that cannot send input derivatives: the first
    /// derivative of `track_irregularity` over a step, and the rail's velocity at t = 0.
    pub track_irregularity_rate: f64,
    /// Wheel–rail force [N], used when the wheel–rail mode is external.
    pub wheel_rail_force: f64,
}

impl Default for Inputs {
    fn default() -> Self {
        Inputs {
            shaft_speed: 1590.0 * std::f64::consts::PI / 30.0,
            car_body_load: 21_250.0,
            frame_displacement: [0.0; 2],
            frame_velocity: [0.0; 2],
            track_irregularity: 0.0,
            track_irregularity_rate: 0.0,
            wheel_rail_force: 0.0,
        }
    }
}

/// Largest accepted |shaft speed| [rad/s]: 6 207 rpm, 1 006 km/h on Table 1's 0.43 m wheel
/// (702 km/h on a 0.3 m one). No wheel on a rail has come near it (the rail speed record, a
/// TGV's 574.8 km/h of 2007); more is a careless unit (1590 rpm entered as 1590 rad/s would be
/// 2 461 km/h), not a train. The XML declares the same range (a test ties them).
pub const MAX_SHAFT_SPEED: f64 = 650.0;
/// Largest accepted car-body load [N] (100 t on one axle box).
pub const MAX_CAR_BODY_LOAD: f64 = 1.0e6;
/// Largest accepted |frame displacement| [m].
pub const MAX_FRAME_DISPLACEMENT: f64 = 0.1;
/// Largest accepted |frame velocity| [m/s].
pub const MAX_FRAME_VELOCITY: f64 = 10.0;
/// Largest accepted |track irregularity| [m].
pub const MAX_TRACK_IRREGULARITY: f64 = 0.1;
/// Largest accepted |track irregularity rate| [m/s] (a 1 % rail slope at 1000 m/s).
pub const MAX_TRACK_IRREGULARITY_RATE: f64 = 10.0;
/// Largest accepted external wheel–rail force [N].
pub const MAX_WHEEL_RAIL_FORCE: f64 = 1.0e7;

/// Number of continuous inputs.
pub const INPUT_COUNT: usize = 9;

/// The continuous inputs, in the order of [`Inputs::to_array`] (`input as usize` is the
/// position). The FMI layer maps each to its FMI variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Input {
    ShaftSpeed,
    CarBodyLoad,
    FrameDisplacementY,
    FrameDisplacementZ,
    FrameVelocityY,
    FrameVelocityZ,
    TrackIrregularity,
    TrackIrregularityRate,
    WheelRailForce,
}

impl Input {
    /// Every input, in array order.
    pub const ALL: [Input; INPUT_COUNT] = [
        Input::ShaftSpeed,
        Input::CarBodyLoad,
        Input::FrameDisplacementY,
        Input::FrameDisplacementZ,
        Input::FrameVelocityY,
        Input::FrameVelocityZ,
        Input::TrackIrregularity,
        Input::TrackIrregularityRate,
        Input::WheelRailForce,
    ];

    /// The accepted range [`INPUT_RANGES`] of this input.
    pub fn range(self) -> (f64, f64) {
        INPUT_RANGES[self as usize]
    }

    /// The SI unit of this input.
    pub fn unit(self) -> &'static str {
        match self {
            Input::ShaftSpeed => "rad/s",
            Input::CarBodyLoad | Input::WheelRailForce => "N",
            Input::FrameDisplacementY | Input::FrameDisplacementZ | Input::TrackIrregularity => "m",
            Input::FrameVelocityY | Input::FrameVelocityZ | Input::TrackIrregularityRate => "m/s",
        }
    }

    /// What the input is, in words.
    pub fn describe(self) -> &'static str {
        match self {
            Input::ShaftSpeed => "shaft speed",
            Input::CarBodyLoad => "car-body load",
            Input::FrameDisplacementY => "frame displacement y",
            Input::FrameDisplacementZ => "frame displacement z",
            Input::FrameVelocityY => "frame velocity y",
            Input::FrameVelocityZ => "frame velocity z",
            Input::TrackIrregularity => "track irregularity",
            Input::TrackIrregularityRate => "track irregularity rate",
            Input::WheelRailForce => "external wheel-rail force",
        }
    }
}

impl std::fmt::Display for Input {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.describe())
    }
}

/// Accepted range of each input, in the order of [`Input::ALL`] (the limits [`Inputs::check`]
/// enforces). The model description declares the same `min` and `max` (a test in
/// tests/fmi2_api.rs compares them with the generated `INPUT_LIMITS`).
pub const INPUT_RANGES: [(f64, f64); INPUT_COUNT] = [
    (-MAX_SHAFT_SPEED, MAX_SHAFT_SPEED),
    (0.0, MAX_CAR_BODY_LOAD),
    (-MAX_FRAME_DISPLACEMENT, MAX_FRAME_DISPLACEMENT),
    (-MAX_FRAME_DISPLACEMENT, MAX_FRAME_DISPLACEMENT),
    (-MAX_FRAME_VELOCITY, MAX_FRAME_VELOCITY),
    (-MAX_FRAME_VELOCITY, MAX_FRAME_VELOCITY),
    (-MAX_TRACK_IRREGULARITY, MAX_TRACK_IRREGULARITY),
    (-MAX_TRACK_IRREGULARITY_RATE, MAX_TRACK_IRREGULARITY_RATE),
    (0.0, MAX_WHEEL_RAIL_FORCE),
];

impl Inputs {
    /// The inputs as an array in the order of [`Input::ALL`].
    pub fn to_array(&self) -> [f64; INPUT_COUNT] {
        [
            self.shaft_speed,
            self.car_body_load,
            self.frame_displacement[0],
            self.frame_displacement[1],
            self.frame_velocity[0],
            self.frame_velocity[1],
            self.track_irregularity,
            self.track_irregularity_rate,
            self.wheel_rail_force,
        ]
    }

    /// The inverse of [`Inputs::to_array`].
    pub fn from_array(a: &[f64; INPUT_COUNT]) -> Inputs {
        Inputs {
            shaft_speed: a[0],
            car_body_load: a[1],
            frame_displacement: [a[2], a[3]],
            frame_velocity: [a[4], a[5]],
            track_irregularity: a[6],
            track_irregularity_rate: a[7],
            wheel_rail_force: a[8],
        }
    }
}

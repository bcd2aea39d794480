//! The bearing model: plain safe Rust, no FMI, no `unsafe`.
//!
//! Specification: `docs/model.md` (the model as implemented) and the paper
//! "Vibration Analysis of Axle Box Bearing Considering the Coupling Effects of Local Defects and
//! Track Irregularities". Equation numbers (Eq. n) are the paper's.
#![forbid(unsafe_code)]

mod api;
mod azimuth;
mod constants;
mod contact;
mod creep;
mod declared;
mod defect_rows;
mod defects;
mod derivatives;
mod derived;
pub mod elementary;
mod energy;
mod equilibrium;
mod error;
mod fastmath;
mod fastmath_constants;
mod flexible_track;
mod frequencies;
mod friction;
mod input_trajectory;
mod inputs;
mod integrator;
mod layout;
mod parameters;
mod race_contacts;
mod roller_passes;
mod sensor;
mod track;
mod track_file;
mod wheel;

pub use api::{Model, ModelSnapshot, Outputs, RingMotion, RollerState};
pub use creep::{LongitudinalCreep, MIN_CREEP_SPEED, kalker_c11};
// Everything the XML declares (the parameters, their names and bounds, the enumerations).
pub use declared::*;
pub use defects::DefectShape;
pub use derived::Derived;
pub use error::ModelError;
pub use frequencies::Frequencies;
pub use friction::PalmgrenTorque;
pub use input_trajectory::{InputDerivatives, InputHistory, MAX_INPUT_DERIVATIVE_ORDER};
pub use inputs::{INPUT_COUNT, INPUT_RANGES, Input, Inputs};
pub use parameters::{MAX_ROLLERS, range_rule};
pub use sensor::{SENSOR_STATES, SensorChain};
pub use track::{
    A_V_HIGH, A_V_LOW, MeasuredTrack, TrackProfile, TrackSpec, TrackTable, german_vertical_psd,
};
pub use wheel::WheelOutOfRoundness;

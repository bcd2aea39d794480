//! AxleBoxBearing: a Gupta-type dynamic model of a high-speed-train axle-box cylindrical roller
//! bearing, exported as an FMI 2.0 co-simulation FMU.
//!
//! - [`model`]: the physics, plain safe Rust, no FMI.
//! - `fmi2`: the FMI 2.0 C interface (all `unsafe` lives there).

pub mod model;

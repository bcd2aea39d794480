//! AxleBoxBearing: a Gupta-type dynamic model of a high-speed-train axle-box cylindrical roller
//! bearing, exported as an FMI 2.0 co-simulation FMU.
//!
//! - [`model`]: the physics, plain safe Rust, no FMI.
//! - [`interface`]: the variables, value references and GUID generated from
//!   `modelDescription/modelDescription.xml`.
//! - `fmi2`: the FMI 2.0 C interface.
//! - [`dispatch_unsafe`]: the model's step compiled per instruction set, the fastest chosen at
//!   run time; `Model::advance_with` and the FMU both step through it.
//!
//! All `unsafe` lives in files named `*_unsafe.rs`: the FMI layer's and the dispatch.
#![deny(unsafe_code)]
#![warn(
    clippy::undocumented_unsafe_blocks,
    clippy::multiple_unsafe_ops_per_block,
    clippy::missing_safety_doc
)]

#[allow(unsafe_code)]
pub mod dispatch_unsafe;
pub mod fmi2;
pub mod interface;
pub mod model;

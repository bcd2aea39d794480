//! The FMI 2.0 co-simulation interface. All `unsafe` code is in the `*_unsafe.rs` files:
//! `exports_unsafe.rs` (the 34 `extern "C"` functions: pointer checks, then one safe call),
//! and `callbacks_unsafe.rs` (the one call of the host's logger). Everything else is safe Rust.
//! (The model's step per instruction set is `crate::dispatch_unsafe`.)

#[allow(unsafe_code)]
mod callbacks_unsafe;
#[allow(unsafe_code)]
pub mod exports_unsafe;
pub mod fmu_state;
mod instance;
mod logging;
mod panic_guard;
pub mod state_machine;
pub mod types;
mod variables;

#[cfg(feature = "panic-test")]
pub use variables::{PANIC_TEST_ROLLER_COUNT, PANIC_TEST_STEP};

/// The FMI variable of each model input (tests tie the model's ranges to the declared ones).
pub use variables::input_variable;

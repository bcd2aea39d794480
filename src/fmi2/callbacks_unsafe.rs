//! The one call into the host's logger function pointer.

use std::ffi::CStr;

use super::types::{Fmi2CallbackLogger, Fmi2ComponentEnvironment, Fmi2Status};

/// Calls the host logger as `logger(env, name, status, category, "%s", message)`.
///
/// Safe to call because of the FMI contract, not because Rust can check it: the host promised at
/// `fmi2Instantiate` that `logger` stays callable with `environment` for the instance's life.
/// All strings are NUL-terminated and outlive the call; the format is fixed, so a `%` in the
/// message cannot be read as a conversion.
pub fn call_logger(
    logger: Fmi2CallbackLogger,
    environment: Fmi2ComponentEnvironment,
    instance_name: &CStr,
    status: Fmi2Status,
    category: &CStr,
    message: &CStr,
) {
    // SAFETY: see above; the vararg is exactly one `const char*` matching the "%s" format.
    unsafe {
        logger(
            environment,
            instance_name.as_ptr(),
            status,
            category.as_ptr(),
            c"%s".as_ptr(),
            message.as_ptr(),
        );
    }
}

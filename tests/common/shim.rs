//! The C-variadic logger of every test driver: tests/c/logger_shim.c, compiled by build.rs
//! (its path comes in `AXLEBOXBEARING_LOGGER_SHIM`) and loaded here once per process. It
//! formats the message and passes it to one non-variadic sink per process (the last one given
//! to [`logger_with`]). Rust cannot define a C-variadic function on stable, and calling a
//! non-variadic function through the variadic `fmi2CallbackLogger` type is undefined behaviour.

use std::ffi::{c_char, c_void};
use std::sync::OnceLock;

use axle_box_bearing::fmi2::types::{Fmi2CallbackLogger, Fmi2Status};

/// What the shim calls: (environment, instance name, status, category, the raw format, the
/// formatted message).
pub type Sink = extern "C" fn(
    *mut c_void,
    *const c_char,
    Fmi2Status,
    *const c_char,
    *const c_char,
    *const c_char,
);

type SetSink = unsafe extern "C" fn(Sink);

fn library() -> (Fmi2CallbackLogger, SetSink) {
    static LIBRARY: OnceLock<(usize, usize)> = OnceLock::new();
    let &(logger, set_sink) = LIBRARY.get_or_init(|| {
        let path = format!(
            "{}\0",
            option_env!("AXLEBOXBEARING_LOGGER_SHIM").unwrap_or_else(|| panic!(
                "build.rs could not compile tests/c/logger_shim.c (see its cargo warning): \
                 install a C compiler (gcc) and build again"
            ))
        );
        // SAFETY: a NUL-terminated path; dlopen has no other precondition.
        let handle = unsafe { libc::dlopen(path.as_ptr().cast(), libc::RTLD_NOW) };
        assert!(
            !handle.is_null(),
            "{} could not be loaded (built by build.rs from tests/c/logger_shim.c)",
            path.trim_end_matches('\0')
        );
        // SAFETY: a live handle and NUL-terminated symbol names.
        let logger = unsafe { libc::dlsym(handle, c"logger_shim".as_ptr()) };
        // SAFETY: as above.
        let set_sink = unsafe { libc::dlsym(handle, c"logger_shim_set_sink".as_ptr()) };
        assert!(
            !logger.is_null() && !set_sink.is_null(),
            "the shim exports both symbols"
        );
        (logger as usize, set_sink as usize)
    });
    // SAFETY: the addresses of `logger_shim` (a C-variadic function of exactly the
    // fmi2CallbackLogger signature) and `logger_shim_set_sink` (void (*)(sink)); the library
    // stays loaded for the process (never dlclosed).
    unsafe {
        (
            std::mem::transmute::<usize, Fmi2CallbackLogger>(logger),
            std::mem::transmute::<usize, SetSink>(set_sink),
        )
    }
}

/// The shim as an `fmi2CallbackLogger`, with `sink` receiving its calls from now on.
pub fn logger_with(sink: Sink) -> Fmi2CallbackLogger {
    let (logger, set_sink) = library();
    // SAFETY: `set_sink` takes a function pointer of this signature.
    unsafe { set_sink(sink) };
    logger
}

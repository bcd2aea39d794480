//! Panic containment: a panic must never cross `extern "C"` (it would abort the host).
//!
//! Each export runs its body inside [`std::panic::catch_unwind`]; the catch site logs the
//! message through the FMI logger and poisons the instance. The quiet hook installed here (once,
//! [`std::sync::Once`]) stops std from printing the message or a backtrace to stderr, even with
//! `RUST_BACKTRACE=1`.
//!
//! The hook is process-wide for the copy of std it belongs to. In the packaged FMU that copy is
//! the FMU's own. When the rlib is linked into a Rust test, the hook would also silence the
//! test's own failed assertions, so panics located in a `tests/` file are passed on to the hook
//! that was there before (the test harness's); nothing inside the FMU's code is.

use std::any::Any;
use std::sync::Once;

static QUIET_HOOK: Once = Once::new();

pub fn install_quiet_panic_hook() {
    QUIET_HOOK.call_once(|| {
        let previous = std::panic::take_hook();
        std::panic::set_hook(Box::new(move |info| {
            let in_test_file = info
                .location()
                .is_some_and(|location| location.file().starts_with("tests/"));
            if in_test_file {
                previous(info);
            }
        }));
    });
}

/// The message of a caught panic payload.
pub fn panic_message(payload: &(dyn Any + Send)) -> String {
    if let Some(text) = payload.downcast_ref::<&str>() {
        (*text).to_string()
    } else if let Some(text) = payload.downcast_ref::<String>() {
        text.clone()
    } else {
        "(panic payload is not a string)".into()
    }
}

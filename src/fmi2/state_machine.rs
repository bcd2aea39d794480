//! The co-simulation lifecycle: one enum of states and one table of the states each function is
//! allowed in (FMI 2.0 section 4.2.4 as docs/fmi.md states it), checked in one place:
//! [`check`].

use std::fmt;

use serde::{Deserialize, Serialize};

/// Lifecycle state of an instance.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum LifecycleState {
    Instantiated,
    InitializationMode,
    StepComplete,
    /// Never entered: `fmi2DoStep` is synchronous. Kept so the table is the standard's.
    StepInProgress,
    /// A step diverged (`fmi2Discard`): outputs are those of the last successful time.
    StepFailed,
    /// Never entered: `fmi2CancelStep` is not supported.
    StepCanceled,
    Terminated,
    /// After any call that returned fmi2Error (a refusal or a caught panic): only get,
    /// terminate, reset, free and the FMU-state functions except fmi2GetFMUstate are accepted.
    Error,
    /// Only free is accepted (never entered by this FMU today).
    Fatal,
}

impl fmt::Display for LifecycleState {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Debug::fmt(self, f)
    }
}

/// The exported functions that take an instance and their C names, generated from
/// include/fmi2_interface.h by build.rs.
pub use super::types::Function;

use LifecycleState as S;

const ANY_BUT_FATAL: &[LifecycleState] = &[
    S::Instantiated,
    S::InitializationMode,
    S::StepComplete,
    S::StepInProgress,
    S::StepFailed,
    S::StepCanceled,
    S::Terminated,
    S::Error,
];
const ANY_HEALTHY: &[LifecycleState] = &[
    S::Instantiated,
    S::InitializationMode,
    S::StepComplete,
    S::StepInProgress,
    S::StepFailed,
    S::StepCanceled,
    S::Terminated,
];
const SETTABLE: &[LifecycleState] = &[S::Instantiated, S::InitializationMode, S::StepComplete];
const GETTABLE: &[LifecycleState] = &[
    S::InitializationMode,
    S::StepComplete,
    S::StepFailed,
    S::StepCanceled,
    S::Terminated,
    S::Error,
];

/// The table: the states each function is allowed in. After Error only get, terminate, reset,
/// free and the FMU-state functions except get are accepted; after Fatal only free.
pub fn allowed_states(function: Function) -> &'static [LifecycleState] {
    use Function::*;
    match function {
        SetDebugLogging => ANY_BUT_FATAL,
        SetupExperiment | EnterInitializationMode => &[S::Instantiated],
        ExitInitializationMode => &[S::InitializationMode],
        Terminate => &[S::StepComplete, S::StepFailed, S::Error],
        Reset => ANY_BUT_FATAL,
        GetReal | GetInteger | GetBoolean | GetString => GETTABLE,
        // "Restrictions on using the function are the same as for fmi2SetReal" (FMI 2.0 §4.2.1).
        SetReal | SetInteger | SetBoolean | SetString | SetRealInputDerivatives => SETTABLE,
        GetFmuState => ANY_HEALTHY,
        // States saved before an error can be restored, freed and (de)serialized after it.
        SetFmuState
        | FreeFmuState
        | SerializedFmuStateSize
        | SerializeFmuState
        | DeSerializeFmuState => ANY_BUT_FATAL,
        // Unsupported: refused in every state, with their own message.
        GetDirectionalDerivative | GetRealOutputDerivatives | CancelStep => ANY_BUT_FATAL,
        DoStep => &[S::StepComplete],
        GetStatus | GetRealStatus | GetIntegerStatus | GetBooleanStatus | GetStringStatus => {
            &[S::StepComplete, S::StepFailed, S::Terminated]
        }
    }
}

/// The one place the table is checked. `Err` carries the log message.
pub fn check(function: Function, state: LifecycleState) -> Result<(), String> {
    if allowed_states(function).contains(&state) {
        Ok(())
    } else {
        Err(format!(
            "illegal call sequence: {} not allowed in state {state}",
            function.c_name()
        ))
    }
}

//! Hardening, part 1: every fmi2 function in every lifecycle state (against the FMI 2.0.4 table
//! transcribed from the standard, tests/common/fmi2_standard.rs), NULL instances and NULL arrays, unknown and wrongly typed value
//! references, fixed parameters after initialization, refused inputs, every parameter rule,
//! doStep and fmi2SetupExperiment edge cases, what the divergence test in Python does not
//! check, and freeing in every state. Called through the exported `extern "C"` functions.

mod common;

use std::ffi::{CStr, c_char};

use axle_box_bearing::fmi2::exports_unsafe::*;
use axle_box_bearing::fmi2::types::*;
use axle_box_bearing::interface::{Causality, VARIABLES, ValueType, Variability};
use common::*;

/// The lifecycle states a test can reach (StepInProgress, StepCanceled and Fatal are never
/// entered by this FMU).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum State {
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
}

impl State {
    /// The standard's name of the state.
    fn standard(self) -> fmi2_standard::StdState {
        use fmi2_standard::StdState as Std;
        match self {
            State::Instantiated => Std::Instantiated,
            State::InitializationMode => Std::InitializationMode,
            State::StepComplete => Std::StepComplete,
            State::StepFailed => Std::StepFailed,
            State::Terminated => Std::Terminated,
            State::Error => Std::Error,
        }
    }
}

const STATES: [State; 6] = [
    State::Instantiated,
    State::InitializationMode,
    State::StepComplete,
    State::StepFailed,
    State::Terminated,
    State::Error,
];

/// A fresh instance in `state`.
fn instance_in(state: State) -> Fmu {
    let fmu = Fmu::new();
    match state {
        State::Instantiated => {}
        State::InitializationMode => {
            fmu.setup(Some(1.0));
            fmu.enter();
        }
        State::StepComplete => fmu.initialize(),
        State::StepFailed => {
            fmu.initialize();
            // After a first step (before it the bearing would settle on the new frame position)
            // the frame jumps by 100 mm (the largest accepted value) under the rigid default
            // support: the step diverges. (At 50 mm whether the step diverged or only lost the
            // wheel contact depended on the realisation: the rounding of the kernels.)
            assert_eq!(fmu.step(0.0, 1e-5), OK);
            assert_eq!(fmu.set_real("frameDisplacement.z", 0.1), OK);
            let status = fmu.step(1e-5, 1e-3);
            assert_eq!(status, DISCARD, "{}", fmu.last_message());
        }
        State::Terminated => {
            fmu.initialize();
            assert_eq!(unsafe { fmi2Terminate(fmu.c) }, OK);
        }
        State::Error => {
            fmu.initialize();
            let mut value = 0.0;
            let status = unsafe { fmi2GetReal(fmu.c, &77_777, 1, &mut value) };
            assert_eq!(status, ERROR);
        }
    }
    fmu
}

/// The functions that take an instance, as this test calls them (valid arguments).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Call {
    SetDebugLogging,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    GetReal,
    GetInteger,
    GetBoolean,
    GetString,
    SetReal,
    SetInteger,
    SetBoolean,
    SetString,
    GetFmuState,
    SetFmuState,
    FreeFmuState,
    SerializedFmuStateSize,
    SerializeFmuState,
    DeSerializeFmuState,
    GetDirectionalDerivative,
    SetRealInputDerivatives,
    GetRealOutputDerivatives,
    DoStep,
    CancelStep,
    GetStatus,
    GetRealStatus,
    GetIntegerStatus,
    GetBooleanStatus,
    GetStringStatus,
}

const CALLS: [Call; 30] = {
    use Call::*;
    [
        SetDebugLogging,
        SetupExperiment,
        EnterInitializationMode,
        ExitInitializationMode,
        Terminate,
        Reset,
        GetReal,
        GetInteger,
        GetBoolean,
        GetString,
        SetReal,
        SetInteger,
        SetBoolean,
        SetString,
        GetFmuState,
        SetFmuState,
        FreeFmuState,
        SerializedFmuStateSize,
        SerializeFmuState,
        DeSerializeFmuState,
        GetDirectionalDerivative,
        SetRealInputDerivatives,
        GetRealOutputDerivatives,
        DoStep,
        CancelStep,
        GetStatus,
        GetRealStatus,
        GetIntegerStatus,
        GetBooleanStatus,
        GetStringStatus,
    ]
};

impl Call {
    fn c_name(self) -> String {
        let debug = format!("{self:?}");
        format!("fmi2{}", debug.replace("FmuState", "FMUstate"))
    }

    /// The standard's table with this FMU's deviations (tests/common/fmi2_standard.rs).
    fn allowed_in(self, state: State) -> bool {
        fmi2_standard::allowed(&self.c_name(), state.standard())
    }

    /// Refused with fmi2Error even where allowed (not supported, or no such status).
    fn refuses_on_its_own(self) -> bool {
        use Call::*;
        matches!(
            self,
            GetDirectionalDerivative
                | GetRealOutputDerivatives
                | CancelStep
                | GetStatus
                | GetIntegerStatus
                | GetStringStatus
        )
    }

    /// Calls the function on `fmu` with valid arguments. `good` is an FMU state of another
    /// instance (StepComplete at t = 0) and `blob` its serialized form; `spare` lends a state
    /// to free.
    fn call(self, fmu: &Fmu, good: Fmi2FmuState, blob: &[u8], spare: &Fmu) -> Fmi2Status {
        use Call::*;
        let c = fmu.c;
        unsafe {
            match self {
                SetDebugLogging => fmi2SetDebugLogging(c, FMI2_TRUE, 0, std::ptr::null()),
                SetupExperiment => fmi2SetupExperiment(c, FMI2_FALSE, 0.0, 0.0, FMI2_TRUE, 1.0),
                EnterInitializationMode => fmi2EnterInitializationMode(c),
                ExitInitializationMode => fmi2ExitInitializationMode(c),
                Terminate => fmi2Terminate(c),
                Reset => fmi2Reset(c),
                GetReal => {
                    let mut value = f64::NAN;
                    let status = fmi2GetReal(c, &vr("shaftSpeed"), 1, &mut value);
                    if status == OK {
                        assert!(value.is_finite());
                    }
                    status
                }
                GetInteger => {
                    let mut value = 0;
                    fmi2GetInteger(c, &vr("rollerCount"), 1, &mut value)
                }
                GetBoolean => {
                    let mut value = 0;
                    fmi2GetBoolean(c, &vr("wheelRailContactLost"), 1, &mut value)
                }
                GetString => fmi2GetString(c, std::ptr::null(), 0, std::ptr::null_mut()),
                SetReal => fmi2SetReal(c, &vr("shaftSpeed"), 1, &100.0),
                // No Integer or Boolean input exists: an empty set passes the state check only.
                SetInteger => fmi2SetInteger(c, std::ptr::null(), 0, std::ptr::null()),
                SetBoolean => fmi2SetBoolean(c, std::ptr::null(), 0, std::ptr::null()),
                SetString => fmi2SetString(c, std::ptr::null(), 0, std::ptr::null()),
                GetFmuState => {
                    let mut state: Fmi2FmuState = std::ptr::null_mut();
                    let status = fmi2GetFMUstate(c, &mut state);
                    assert_eq!(state.is_null(), status != OK);
                    if !state.is_null() {
                        spare.free_state(state);
                    }
                    status
                }
                SetFmuState => fmi2SetFMUstate(c, good),
                FreeFmuState => {
                    let mut state = spare.get_state();
                    let status = fmi2FreeFMUstate(c, &mut state);
                    if state.is_null() {
                        assert_eq!(status, OK);
                    } else {
                        spare.free_state(state);
                    }
                    status
                }
                SerializedFmuStateSize => {
                    let mut size = 0;
                    let status = fmi2SerializedFMUstateSize(c, good, &mut size);
                    if status == OK {
                        assert_eq!(size, blob.len());
                    }
                    status
                }
                SerializeFmuState => {
                    let mut bytes = vec![0u8; blob.len()];
                    let status =
                        fmi2SerializeFMUstate(c, good, bytes.as_mut_ptr().cast(), bytes.len());
                    if status == OK {
                        assert_eq!(bytes, blob);
                    }
                    status
                }
                DeSerializeFmuState => {
                    let mut state: Fmi2FmuState = std::ptr::null_mut();
                    let status =
                        fmi2DeSerializeFMUstate(c, blob.as_ptr().cast(), blob.len(), &mut state);
                    assert_eq!(state.is_null(), status != OK);
                    if !state.is_null() {
                        spare.free_state(state);
                    }
                    status
                }
                GetDirectionalDerivative => fmi2GetDirectionalDerivative(
                    c,
                    std::ptr::null(),
                    0,
                    std::ptr::null(),
                    0,
                    std::ptr::null(),
                    std::ptr::null_mut(),
                ),
                SetRealInputDerivatives => fmi2SetRealInputDerivatives(
                    c,
                    std::ptr::null(),
                    0,
                    std::ptr::null(),
                    std::ptr::null(),
                ),
                GetRealOutputDerivatives => fmi2GetRealOutputDerivatives(
                    c,
                    std::ptr::null(),
                    0,
                    std::ptr::null(),
                    std::ptr::null_mut(),
                ),
                DoStep => fmi2DoStep(c, 0.0, 1e-5, FMI2_TRUE),
                CancelStep => fmi2CancelStep(c),
                GetStatus => {
                    let mut value = Fmi2Status::Ok;
                    fmi2GetStatus(c, FMI2_DO_STEP_STATUS, &mut value)
                }
                GetRealStatus => {
                    let mut value = f64::NAN;
                    let status = fmi2GetRealStatus(c, FMI2_LAST_SUCCESSFUL_TIME, &mut value);
                    assert_eq!(value.is_nan(), status != OK, "written only on success");
                    status
                }
                GetIntegerStatus => {
                    let mut value = 0;
                    fmi2GetIntegerStatus(c, FMI2_LAST_SUCCESSFUL_TIME, &mut value)
                }
                GetBooleanStatus => {
                    let mut value = -1;
                    let status = fmi2GetBooleanStatus(c, FMI2_TERMINATED, &mut value);
                    assert_eq!(value == -1, status != OK, "written only on success");
                    status
                }
                GetStringStatus => {
                    let mut value: Fmi2String = std::ptr::null();
                    fmi2GetStringStatus(c, FMI2_PENDING_STATUS, &mut value)
                }
            }
        }
    }

    /// The same function with a NULL instance.
    fn call_null(self) -> Fmi2Status {
        let probe = Fmu::new();
        let saved = probe.get_state();
        let blob = probe.serialize(saved);
        let null = Fmu {
            c: std::ptr::null_mut(),
            sink: Sink::new(true),
        };
        let status = self.call(&null, saved, &blob, &probe);
        std::mem::forget(null); // nothing to free (fmi2FreeInstance(NULL) is checked elsewhere)
        probe.free_state(saved);
        status
    }
}

/// The matrix below covers every function of the interface: the C names of `CALLS` and the
/// four functions that take no instance or are allowed everywhere are exactly the 34 function
/// types that include/fmi2_interface.h declares (read here, independently of build.rs), each
/// once. (A typo in `Call::c_name` would also make the matrix look for the wrong log line.)
#[test]
fn the_call_matrix_covers_every_function_of_the_header() {
    let header = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/include/fmi2_interface.h"
    ))
    .expect("the header");
    let mut declared: Vec<String> = header
        .split("typedef ")
        .filter_map(|declaration| declaration.split_once("TYPE(").map(|(head, _)| head))
        .map(|head| head.rsplit(' ').next().expect("a name").to_string())
        .collect();
    declared.sort();
    assert_eq!(declared.len(), 34, "{declared:?}");
    let mut covered: Vec<String> = CALLS.iter().map(|c| c.c_name()).collect();
    covered.extend(
        [
            "fmi2GetTypesPlatform",
            "fmi2GetVersion",
            "fmi2Instantiate",
            "fmi2FreeInstance",
        ]
        .map(String::from),
    );
    covered.sort();
    assert_eq!(covered, declared);
    unsafe {
        assert_eq!(
            CStr::from_ptr(fmi2GetTypesPlatform()).to_str(),
            Ok("default")
        );
        assert_eq!(CStr::from_ptr(fmi2GetVersion()).to_str(), Ok("2.0"));
    }
}

/// 30 functions × 6 states: allowed calls succeed (or refuse on their own, never as an
/// illegal call sequence), forbidden ones return fmi2Error with one log line "illegal call
/// sequence: <function> not allowed in state <state>" and leave the instance in state Error.
#[test]
fn every_function_in_every_state_follows_the_table() {
    let donor = Fmu::initialized();
    let good = donor.get_state();
    let blob = donor.serialize(good);
    for state in STATES {
        for call in CALLS {
            let fmu = instance_in(state);
            let before = fmu.log_len();
            let status = call.call(&fmu, good, &blob, &donor);
            let lines = fmu.messages_since(before);
            let name = call.c_name();
            let what = format!("{name} in {state:?}: {status:?} {lines:?}");
            let illegal = format!("illegal call sequence: {name} not allowed in state {state:?}");
            if call.allowed_in(state) {
                assert!(
                    !lines.iter().any(|m| m.contains("illegal call sequence")),
                    "allowed: {what}"
                );
                if call.refuses_on_its_own() {
                    fmu.assert_refused(status, &[&name]);
                } else {
                    assert_eq!(status, OK, "{what}");
                }
            } else {
                fmu.assert_refused(status, &[&illegal]);
                assert_eq!(lines.len(), 1, "one log line: {what}");
                fmu.assert_in_error_state();
            }
        }
    }
    donor.free_state(good);
}

/// Every function with a NULL instance returns fmi2Error (and writes no output); the
/// instance-free functions do not crash.
#[test]
fn null_instance_is_an_error_for_every_function() {
    for call in CALLS {
        assert_eq!(call.call_null(), ERROR, "{}", call.c_name());
    }
    unsafe { fmi2FreeInstance(std::ptr::null_mut()) };
}

fn c_name_list(names: &[&CStr]) -> Vec<*const c_char> {
    names.iter().map(|n| n.as_ptr()).collect()
}

/// NULL arrays: with a count of 0 every array function is OK and leaves the instance usable;
/// with a count > 0 (or a NULL out-pointer) it is an Error naming the function and NULL.
#[test]
fn null_arrays_with_zero_and_nonzero_counts() {
    let fmu = Fmu::initialized();
    let healthy = fmu.get_state();
    let null_u32 = std::ptr::null::<u32>();
    let reference = vr("shaftSpeed");
    let integer_reference = vr("rollerCount");
    let boolean_reference = vr("wheelRailContactLost");
    unsafe {
        let zero_count: [(&str, Fmi2Status); 9] = [
            (
                "fmi2GetReal",
                fmi2GetReal(fmu.c, null_u32, 0, std::ptr::null_mut()),
            ),
            (
                "fmi2GetInteger",
                fmi2GetInteger(fmu.c, null_u32, 0, std::ptr::null_mut()),
            ),
            (
                "fmi2GetBoolean",
                fmi2GetBoolean(fmu.c, null_u32, 0, std::ptr::null_mut()),
            ),
            (
                "fmi2GetString",
                fmi2GetString(fmu.c, null_u32, 0, std::ptr::null_mut()),
            ),
            (
                "fmi2SetReal",
                fmi2SetReal(fmu.c, null_u32, 0, std::ptr::null()),
            ),
            (
                "fmi2SetInteger",
                fmi2SetInteger(fmu.c, null_u32, 0, std::ptr::null()),
            ),
            (
                "fmi2SetBoolean",
                fmi2SetBoolean(fmu.c, null_u32, 0, std::ptr::null()),
            ),
            (
                "fmi2SetString",
                fmi2SetString(fmu.c, null_u32, 0, std::ptr::null()),
            ),
            (
                "fmi2SetDebugLogging",
                fmi2SetDebugLogging(fmu.c, FMI2_TRUE, 0, std::ptr::null()),
            ),
        ];
        for (name, status) in zero_count {
            assert_eq!(status, OK, "{name}: {}", fmu.last_message());
        }
    }
    assert_eq!(fmu.step(0.0, 1e-5), OK, "usable after the empty calls");

    let time = 1e-5;
    type Case<'a> = (&'a str, Box<dyn Fn() -> Fmi2Status + 'a>);
    let c = fmu.c;
    let state_for_size = fmu.get_state();
    let cases: Vec<Case> = unsafe {
        vec![
            (
                "fmi2GetReal",
                Box::new(|| fmi2GetReal(c, null_u32, 1, &mut 0.0)),
            ),
            (
                "fmi2GetReal",
                Box::new(|| fmi2GetReal(c, &reference, 1, std::ptr::null_mut())),
            ),
            (
                "fmi2GetInteger",
                Box::new(|| fmi2GetInteger(c, null_u32, 1, &mut 0)),
            ),
            (
                "fmi2GetInteger",
                Box::new(|| fmi2GetInteger(c, &integer_reference, 1, std::ptr::null_mut())),
            ),
            (
                "fmi2GetBoolean",
                Box::new(|| fmi2GetBoolean(c, null_u32, 1, &mut 0)),
            ),
            (
                "fmi2GetBoolean",
                Box::new(|| fmi2GetBoolean(c, &boolean_reference, 1, std::ptr::null_mut())),
            ),
            (
                "fmi2GetString",
                Box::new(|| fmi2GetString(c, null_u32, 1, &mut std::ptr::null())),
            ),
            (
                "fmi2GetString",
                Box::new(|| fmi2GetString(c, &reference, 1, std::ptr::null_mut())),
            ),
            (
                "fmi2SetReal",
                Box::new(|| fmi2SetReal(c, null_u32, 1, &1.0)),
            ),
            (
                "fmi2SetReal",
                Box::new(|| fmi2SetReal(c, &reference, 1, std::ptr::null())),
            ),
            (
                "fmi2SetInteger",
                Box::new(|| fmi2SetInteger(c, null_u32, 1, &1)),
            ),
            (
                "fmi2SetInteger",
                Box::new(|| fmi2SetInteger(c, &integer_reference, 1, std::ptr::null())),
            ),
            (
                "fmi2SetBoolean",
                Box::new(|| fmi2SetBoolean(c, null_u32, 1, &1)),
            ),
            (
                "fmi2SetBoolean",
                Box::new(|| fmi2SetBoolean(c, &boolean_reference, 1, std::ptr::null())),
            ),
            (
                "fmi2SetString",
                Box::new(|| fmi2SetString(c, null_u32, 1, &c"x".as_ptr())),
            ),
            (
                "fmi2SetString",
                Box::new(|| fmi2SetString(c, &reference, 1, std::ptr::null())),
            ),
            (
                "fmi2SetDebugLogging",
                Box::new(|| fmi2SetDebugLogging(c, FMI2_TRUE, 2, std::ptr::null())),
            ),
            (
                "fmi2SetDebugLogging",
                Box::new(|| {
                    let names = [c"logEvents".as_ptr(), std::ptr::null()];
                    fmi2SetDebugLogging(c, FMI2_TRUE, 2, names.as_ptr())
                }),
            ),
            (
                "fmi2GetFMUstate",
                Box::new(|| fmi2GetFMUstate(c, std::ptr::null_mut())),
            ),
            (
                "fmi2SetFMUstate",
                Box::new(|| fmi2SetFMUstate(c, std::ptr::null_mut())),
            ),
            (
                "fmi2SerializedFMUstateSize",
                Box::new(|| fmi2SerializedFMUstateSize(c, state_for_size, std::ptr::null_mut())),
            ),
            (
                "fmi2SerializeFMUstate",
                Box::new(|| fmi2SerializeFMUstate(c, state_for_size, std::ptr::null_mut(), 16)),
            ),
            (
                "fmi2SerializeFMUstate",
                Box::new(|| {
                    fmi2SerializeFMUstate(c, std::ptr::null_mut(), std::ptr::null_mut(), 0)
                }),
            ),
            (
                "fmi2DeSerializeFMUstate",
                Box::new(|| {
                    let mut state: Fmi2FmuState = std::ptr::null_mut();
                    fmi2DeSerializeFMUstate(c, std::ptr::null(), 16, &mut state)
                }),
            ),
            (
                "fmi2DeSerializeFMUstate",
                Box::new(|| fmi2DeSerializeFMUstate(c, c"x".as_ptr(), 1, std::ptr::null_mut())),
            ),
            (
                "fmi2GetStatus",
                Box::new(|| fmi2GetStatus(c, FMI2_DO_STEP_STATUS, std::ptr::null_mut())),
            ),
            (
                "fmi2GetRealStatus",
                Box::new(|| fmi2GetRealStatus(c, FMI2_LAST_SUCCESSFUL_TIME, std::ptr::null_mut())),
            ),
            (
                "fmi2GetIntegerStatus",
                Box::new(|| fmi2GetIntegerStatus(c, 0, std::ptr::null_mut())),
            ),
            (
                "fmi2GetBooleanStatus",
                Box::new(|| fmi2GetBooleanStatus(c, FMI2_TERMINATED, std::ptr::null_mut())),
            ),
        ]
    };
    for (name, call) in &cases {
        fmu.set_state(healthy);
        assert_eq!(fmu.step(0.0, time), OK);
        let status = call();
        fmu.assert_refused(status, &[name]);
        let message = fmu.last_message();
        assert!(
            message.contains("NULL") || message.contains("null"),
            "{name}: {message}"
        );
        fmu.assert_in_error_state();
    }
    // A serialization buffer that is too small is refused as well.
    fmu.set_state(healthy);
    let mut small = [0u8; 8];
    let status =
        unsafe { fmi2SerializeFMUstate(fmu.c, state_for_size, small.as_mut_ptr().cast(), 8) };
    fmu.assert_refused(status, &["fmi2SerializeFMUstate", "smaller"]);
    // fmi2FreeFMUstate with NULL, or with a pointer to NULL, does nothing.
    let mut empty: Fmi2FmuState = std::ptr::null_mut();
    unsafe {
        assert_eq!(fmi2FreeFMUstate(fmu.c, std::ptr::null_mut()), OK);
        assert_eq!(fmi2FreeFMUstate(fmu.c, &mut empty), OK);
    }
    // The category list names: one unknown among known ones changes nothing.
    fmu.set_state(healthy);
    let names = c_name_list(&[c"logEvents", c"logBogus"]);
    let status = unsafe { fmi2SetDebugLogging(fmu.c, FMI2_FALSE, 2, names.as_ptr()) };
    fmu.assert_refused(status, &["logBogus"]);
    fmu.free_state(state_for_size);
    fmu.free_state(healthy);
    assert_eq!(cases.len(), 29);
}

/// Unknown value references and value references of another type, for every setter and
/// getter: an Error naming the reference (and the variable), nothing changed; fmi2Set* is all
/// or nothing.
#[test]
fn unknown_and_wrongly_typed_value_references() {
    let fmu = Fmu::initialized();
    let healthy = fmu.get_state();
    let before = fmu.reals();
    // Each from a healthy instance (a refusal puts the instance in state Error).
    type Case = (
        &'static str,
        fn(&Fmu) -> Fmi2Status,
        &'static [&'static str],
    );
    let one_by_one: [Case; 12] = [
        (
            "set integer unknown",
            |f| unsafe { fmi2SetInteger(f.c, &999_999, 1, &1) },
            &["fmi2SetInteger", "unknown value reference 999999"],
        ),
        (
            "set boolean unknown",
            |f| unsafe { fmi2SetBoolean(f.c, &999_999, 1, &1) },
            &["fmi2SetBoolean", "unknown value reference 999999"],
        ),
        (
            "set string unknown",
            |f| unsafe { fmi2SetString(f.c, &999_999, 1, &c"t".as_ptr()) },
            &["fmi2SetString", "unknown value reference 999999"],
        ),
        (
            "get integer unknown",
            |f| unsafe { fmi2GetInteger(f.c, &999_999, 1, &mut 0) },
            &["fmi2GetInteger", "unknown value reference 999999"],
        ),
        (
            "get boolean unknown",
            |f| unsafe { fmi2GetBoolean(f.c, &999_999, 1, &mut 0) },
            &["fmi2GetBoolean", "unknown value reference 999999"],
        ),
        (
            "get string unknown",
            |f| unsafe { fmi2GetString(f.c, &999_999, 1, &mut std::ptr::null()) },
            &["fmi2GetString", "unknown value reference 999999"],
        ),
        (
            "set real on integer",
            |f| unsafe { fmi2SetReal(f.c, &vr("rollerCount"), 1, &17.0) },
            &["fmi2SetReal", "rollerCount", "is Integer, not Real"],
        ),
        (
            "set integer on real",
            |f| unsafe { fmi2SetInteger(f.c, &vr("shaftSpeed"), 1, &100) },
            &["fmi2SetInteger", "shaftSpeed", "is Real, not Integer"],
        ),
        (
            "set boolean on real",
            |f| unsafe { fmi2SetBoolean(f.c, &vr("shaftSpeed"), 1, &1) },
            &["fmi2SetBoolean", "shaftSpeed", "is Real, not Boolean"],
        ),
        (
            "set string on real",
            |f| unsafe { fmi2SetString(f.c, &vr("shaftSpeed"), 1, &c"t".as_ptr()) },
            &["fmi2SetString", "shaftSpeed", "is Real, not String"],
        ),
        (
            "set real valid + unknown",
            |f| unsafe {
                fmi2SetReal(
                    f.c,
                    [vr("shaftSpeed"), 999_999].as_ptr(),
                    2,
                    [100.0, 1.0].as_ptr(),
                )
            },
            &["fmi2SetReal", "unknown value reference 999999"],
        ),
        (
            "set real valid + integer",
            |f| unsafe {
                fmi2SetReal(
                    f.c,
                    [vr("carBodyLoad"), vr("rollerCount")].as_ptr(),
                    2,
                    [1.0, 1.0].as_ptr(),
                )
            },
            &["fmi2SetReal", "rollerCount"],
        ),
    ];
    for (what, call, parts) in one_by_one {
        fmu.set_state(healthy);
        let status = call(&fmu);
        fmu.assert_refused(status, parts);
        assert_eq!(fmu.reals(), before, "{what}: nothing changed");
        fmu.assert_in_error_state();
    }
    // All or nothing for a refused input too: the valid carBodyLoad before it is not kept.
    fmu.set_state(healthy);
    let status = unsafe {
        fmi2SetReal(
            fmu.c,
            [vr("carBodyLoad"), vr("shaftSpeed")].as_ptr(),
            2,
            [30_000.0, f64::NAN].as_ptr(),
        )
    };
    assert_eq!(status, DISCARD, "{}", fmu.last_message());
    assert_eq!(fmu.reals(), before);
    assert_eq!(
        fmu.step(0.0, 1e-5),
        OK,
        "a Discard does not poison the instance"
    );
    fmu.free_state(healthy);
}

/// Every fixed parameter (from the generated table), set to its own current value after
/// initialization: Error naming it, every Real unchanged; in StepFailed and Terminated it is an
/// illegal call sequence. Calculated parameters and outputs are never settable.
#[test]
fn every_fixed_parameter_is_refused_after_initialization() {
    let fmu = Fmu::initialized();
    assert_eq!(fmu.step(0.0, 1e-5), OK);
    let healthy = fmu.get_state();
    let before = fmu.reals();
    let mut checked = 0;
    for info in VARIABLES {
        let r = info.value_reference;
        let settable_kind = match (info.causality, info.variability) {
            (Causality::Parameter, Variability::Fixed) => "fixed parameter",
            (Causality::Parameter, _) => panic!(
                "{}: a tunable parameter appeared: extend this test",
                info.name
            ),
            (Causality::Input, _) => continue,
            _ => "cannot be set",
        };
        fmu.set_state(healthy);
        let status = unsafe {
            match info.value_type {
                ValueType::Real => {
                    let mut x = 0.0;
                    assert_eq!(fmi2GetReal(fmu.c, &r, 1, &mut x), OK);
                    fmi2SetReal(fmu.c, &r, 1, &x)
                }
                ValueType::Integer => {
                    let mut n = 0;
                    assert_eq!(fmi2GetInteger(fmu.c, &r, 1, &mut n), OK);
                    fmi2SetInteger(fmu.c, &r, 1, &n)
                }
                ValueType::Boolean => {
                    let mut b = 0;
                    assert_eq!(fmi2GetBoolean(fmu.c, &r, 1, &mut b), OK);
                    fmi2SetBoolean(fmu.c, &r, 1, &b)
                }
                ValueType::String => continue,
            }
        };
        fmu.assert_refused(status, &[info.name, settable_kind]);
        assert_eq!(fmu.reals(), before, "{}", info.name);
        fmu.assert_in_error_state();
        checked += 1;
    }
    assert!(checked > 150, "{checked}");
    // After a failed step and after fmi2Terminate the table refuses any set.
    for state in [State::StepFailed, State::Terminated] {
        let fmu = instance_in(state);
        let status = fmu.set_real("rollerMass", 0.2);
        fmu.assert_refused(
            status,
            &[&format!("fmi2SetReal not allowed in state {state:?}")],
        );
        assert_eq!(fmu.real("rollerMass"), 0.2);
    }
    fmu.free_state(healthy);
}

/// Non-finite and out-of-range inputs, in each state where inputs can be set: fmi2Discard, a
/// Discard log line naming the input, its value and the rule, the old value kept, the instance
/// not poisoned. The limits themselves are accepted.
#[test]
fn refused_inputs_are_discarded_and_the_old_value_kept() {
    let inf = f64::INFINITY;
    let nan = f64::NAN;
    let refused: &[(&str, f64, &str)] = &[
        ("shaftSpeed", 650.001, "at most 650"),
        ("shaftSpeed", -650.001, "at most 650"),
        // 1590 rpm given as rad/s: a careless unit.
        ("shaftSpeed", 1590.0, "at most 650"),
        ("carBodyLoad", -1.0, "must lie in [0, 1000000]"),
        ("carBodyLoad", 1.0e6 + 1.0, "must lie in [0, 1000000]"),
        ("frameDisplacement.y", 0.1001, "at most 0.1"),
        ("frameDisplacement.y", -0.1001, "at most 0.1"),
        ("frameDisplacement.z", 0.1001, "at most 0.1"),
        ("frameDisplacement.z", -0.1001, "at most 0.1"),
        ("frameVelocity.y", 10.01, "at most 10"),
        ("frameVelocity.z", -10.01, "at most 10"),
        ("trackIrregularity", 0.1001, "at most 0.1"),
        ("trackIrregularity", -0.1001, "at most 0.1"),
        ("trackIrregularityRate", 10.01, "at most 10 m/s"),
        ("trackIrregularityRate", -10.01, "at most 10 m/s"),
        ("wheelRailForce.input", -1e-9, "must lie in [0, 10000000]"),
        (
            "wheelRailForce.input",
            1.0e7 + 1.0,
            "must lie in [0, 10000000]",
        ),
    ];
    let inputs: Vec<&str> = VARIABLES
        .iter()
        .filter(|v| v.causality == Causality::Input)
        .map(|v| v.name)
        .collect();
    assert_eq!(inputs.len(), 9);
    let mut all: Vec<(&str, f64, &str)> = refused.to_vec();
    for &name in &inputs {
        for value in [nan, inf, -inf] {
            all.push((name, value, "must be finite"));
        }
    }
    let accepted: &[(&str, f64)] = &[
        ("shaftSpeed", 650.0),
        ("shaftSpeed", -650.0),
        ("carBodyLoad", 0.0),
        ("carBodyLoad", 1.0e6),
        ("frameDisplacement.y", -0.1),
        ("frameDisplacement.z", 0.1),
        ("frameVelocity.y", 10.0),
        ("trackIrregularity", -0.1),
        ("wheelRailForce.input", 0.0),
        ("wheelRailForce.input", 1.0e7),
    ];
    let mut cases = 0;
    for state in [
        State::Instantiated,
        State::InitializationMode,
        State::StepComplete,
    ] {
        let fmu = instance_in(state);
        for &(name, value, rule) in &all {
            let before = fmu.log_len();
            let status = fmu.set_real(name, value);
            let last = fmu.last().expect("a log line");
            assert_eq!(
                status, DISCARD,
                "{state:?} {name} = {value}: {}",
                last.message
            );
            assert_eq!(fmu.log_len(), before + 1);
            assert_eq!(
                (last.status, last.category.as_str()),
                (DISCARD, "logStatusDiscard")
            );
            let value_text = format!("{name} = {value}");
            for part in [name, &value_text, rule, "keeps its value"] {
                assert!(
                    last.message.contains(part),
                    "{part:?} not in {:?}",
                    last.message
                );
            }
            cases += 1;
        }
        // The start values were kept; the limits are accepted.
        if state == State::Instantiated {
            fmu.setup(Some(1.0));
            fmu.enter();
        }
        for info in VARIABLES.iter().filter(|v| v.causality == Causality::Input) {
            let Some(axle_box_bearing::interface::Value::Real(start)) = info.start else {
                panic!("{}: Real start", info.name)
            };
            assert_eq!(
                fmu.real(info.name).to_bits(),
                start.to_bits(),
                "{}",
                info.name
            );
        }
        for &(name, value) in accepted {
            // At the start time in StepComplete the bearing settles again on the new inputs;
            // where no equilibrium exists (−650 rad/s without car-body load) the value is
            // still taken, with a warning that the start state is kept.
            let status = fmu.set_real(name, value);
            let warned = state == State::StepComplete
                && status == WARNING
                && fmu.last_message().contains("keeps the start state");
            assert!(
                status == OK || warned,
                "{name} = {value}: {status:?} {}",
                fmu.last_message()
            );
            assert_eq!(fmu.real(name), value);
        }
    }
    // Still usable in StepComplete after all those refusals (inputs back to sane values).
    let fmu = instance_in(State::StepComplete);
    for &(name, value, _) in &all {
        assert_eq!(fmu.set_real(name, value), DISCARD);
    }
    assert_eq!(fmu.step(0.0, 1e-5), OK, "{}", fmu.last_message());
    assert_eq!(cases, 3 * (17 + 27));
}

/// (parameters set, name in the message, value in the message, part of the rule)
type Rule<'a, T, V> = (Vec<(&'a str, T)>, &'a str, V, &'a str);

/// Every rule of `Parameters::check_values`, `check_track` and `derive`: a fresh instance,
/// the parameters set in InitializationMode, and fmi2ExitInitializationMode refuses with
/// "invalid parameter <name> = <value>: <rule>"; the instance is then in state Error and
/// readable, and fmi2Reset brings it back.
#[test]
fn every_parameter_rule_is_refused_at_exit_initialization() {
    let nan = f64::NAN;
    let inf = f64::INFINITY;
    // (parameters set, name in the message, value in the message, part of the rule)
    let mut rules: Vec<Rule<f64, String>> = Vec::new();
    let positive = [
        "rollerDiameter",
        "rollerLength",
        "innerRacewayDiameter",
        "outerRacewayDiameter",
        "rollerMass",
        "innerRingMass",
        "outerRingMass",
        "youngsModulus",
        "supportStiffness",
        "wheelRadius",
    ];
    // The declared bounds (min="0" with minExclusive): the message names the unit.
    for name in positive {
        for (value, rule) in [
            (0.0, "must be > 0"),
            (-1.0, "must be > 0"),
            (nan, "must be finite"),
            (inf, "must be finite"),
        ] {
            rules.push((vec![(name, value)], name, format!("{value}"), rule));
        }
    }
    rules.push((
        vec![("rollerMass", 0.0)],
        "rollerMass",
        "0".into(),
        "must be > 0 kg",
    ));
    for name in [
        "contactDamping",
        "supportDamping",
        "contactStiffnessOverride",
        "wheelRailConstantOverride",
        "staticWheelLoadOverride",
    ] {
        for (value, rule) in [
            (-1.0, "must be >= 0"),
            (nan, "must be finite"),
            (inf, "must be finite"),
        ] {
            rules.push((vec![(name, value)], name, format!("{value}"), rule));
        }
    }
    for (value, rule) in [
        (-0.1, "must lie in [0, 0.5)"),
        (0.5, "must lie in [0, 0.5)"),
        (nan, "must be finite"),
    ] {
        rules.push((
            vec![("poissonRatio", value)],
            "poissonRatio",
            format!("{value}"),
            rule,
        ));
    }
    for value in [nan, -inf] {
        rules.push((
            vec![("firstRollerAzimuth", value)],
            "firstRollerAzimuth",
            format!("{value}"),
            "must be finite",
        ));
    }
    for name in [
        "outerRaceDefect.width",
        "innerRaceDefect.width",
        "rollerDefect.width",
    ] {
        // Table 1's roller: 26 mm, so at most 13 mm (its radius).
        for (value, rule) in [
            (-1e-3, "must be >= 0 m"),
            (0.0131, "at most the roller radius 0.013 m"),
            (0.0259, "at most the roller radius 0.013 m"),
            (0.026, "at most the roller radius 0.013 m"),
            (nan, "must be finite"),
        ] {
            rules.push((vec![(name, value)], name, format!("{value}"), rule));
        }
    }
    for name in [
        "outerRaceDefect.angularPosition",
        "innerRaceDefect.angularPosition",
    ] {
        for value in [nan, inf] {
            rules.push((
                vec![(name, value)],
                name,
                format!("{value}"),
                "must be finite",
            ));
        }
    }
    rules.push((
        vec![("track.wavelengthMin", 0.005)],
        "track.wavelengthMin",
        "0.005".into(),
        "must be >= 0.01 m",
    ));
    rules.push((
        vec![("track.wavelengthMin", nan)],
        "track.wavelengthMin",
        "NaN".into(),
        "must be finite",
    ));
    rules.push((
        vec![("track.wavelengthMax", 1.0)],
        "track.wavelengthMax",
        "1".into(),
        "must be > track.wavelengthMin = 1 m",
    ));
    rules.push((
        vec![("track.wavelengthMax", inf)],
        "track.wavelengthMax",
        "inf".into(),
        "must be finite",
    ));
    rules.push((
        vec![("track.length", 50.0)],
        "track.length",
        "50".into(),
        "must be >= track.wavelengthMax = 80 m",
    ));
    rules.push((
        vec![("track.wavelengthMin", 0.01)],
        "track.length",
        "4096".into(),
        "at most 4194304 are allowed",
    ));
    rules.push((
        vec![("track.wavelengthMax", 1.001), ("track.length", 100.5)],
        "track.wavelengthMax",
        "1.001".into(),
        "no spectral line",
    ));
    rules.push((
        vec![("outerRacewayDiameter", 0.16)],
        "outerRacewayDiameter",
        "0.16".into(),
        "must exceed innerRacewayDiameter = 0.164 m",
    ));
    rules.push((
        vec![("substepSize", 2e-3)],
        "substepSize",
        "0.002".into(),
        "must lie in [1e-9, 1e-3] s",
    ));
    rules.push((
        vec![("contactDampingRatio", 1.5)],
        "contactDampingRatio",
        "1.5".into(),
        "must lie in [0, 1]",
    ));
    rules.push((
        vec![("substepSize", 1e-12)],
        "substepSize",
        "0.000000000001".into(),
        "must lie in [1e-9, 1e-3] s (below 1 ns a millisecond takes a million substeps",
    ));
    for value in [0.0, -1.0] {
        rules.push((
            vec![("substepSize", value)],
            "substepSize",
            format!("{value}"),
            "must lie in [1e-9, 1e-3] s",
        ));
    }
    rules.push((
        vec![("contactDampingRatio", -0.1)],
        "contactDampingRatio",
        "-0.1".into(),
        "must lie in [0, 1] (a damping ratio; 1 is critical damping)",
    ));
    rules.push((
        vec![("sensor.bandwidth", 2.0e6)],
        "sensor.bandwidth",
        "2000000".into(),
        "must lie in [1, 1e6] Hz (a frequency in Hz, not rad/s or kHz)",
    ));
    // Parameters::derive
    rules.push((
        vec![("outerRacewayDiameter", 0.217)],
        "outerRacewayDiameter",
        "0.217".into(),
        "rollers would rattle freely",
    ));
    rules.push((
        vec![("outerRacewayDiameter", 0.2159)],
        "outerRacewayDiameter",
        "0.2159".into(),
        "beyond the Hertz line-contact law",
    ));
    rules.push((
        vec![("substepSize", 1e-4)],
        "substepSize",
        "0.0001".into(),
        "must not exceed the RK4 stability limit",
    ));
    // Integer rules at exit (rollerCount range, fit on the pitch circle, defect roller).
    let integer_rules: Vec<Rule<i32, &str>> = vec![
        (
            vec![("rollerCount", 2)],
            "rollerCount",
            "2",
            "must lie in [3, 40]",
        ),
        (
            vec![("rollerCount", 41)],
            "rollerCount",
            "41",
            "must lie in [3, 40]",
        ),
        (
            vec![("rollerCount", 40)],
            "rollerCount",
            "40",
            "do not fit on the pitch circle",
        ),
        (
            vec![("rollerDefect.roller", 0)],
            "rollerDefect.roller",
            "0",
            "must lie in [1, 40]",
        ),
        (
            vec![("rollerDefect.roller", 18)],
            "rollerDefect.roller",
            "18",
            "must lie in 1..=17 (1..=rollerCount)",
        ),
    ];
    let mut cases = 0;
    let check = |fmu: &Fmu, name: &str, value: &str, rule: &str| {
        let status = unsafe { fmi2ExitInitializationMode(fmu.c) };
        let expected = format!("invalid parameter {name} = {value}: ");
        fmu.assert_refused(status, &["fmi2ExitInitializationMode", &expected, rule]);
        fmu.assert_in_error_state();
        // Readable in state Error; fmi2Reset brings the instance back with the start values.
        assert_eq!(unsafe { fmi2Reset(fmu.c) }, OK);
        fmu.initialize_with(&[("substepSize", 1e-5)]);
        assert_eq!(fmu.step(0.0, 1e-4), OK, "{}", fmu.last_message());
        assert_eq!(unsafe { fmi2Reset(fmu.c) }, OK);
    };
    let fmu = Fmu::new();
    for (sets, name, value, rule) in &rules {
        fmu.setup(Some(1.0));
        fmu.enter();
        for &(parameter, x) in sets {
            assert_eq!(
                fmu.set_real(parameter, x),
                OK,
                "{parameter}: {}",
                fmu.last_message()
            );
        }
        check(&fmu, name, value, rule);
        cases += 1;
    }
    for (sets, name, value, rule) in &integer_rules {
        fmu.setup(Some(1.0));
        fmu.enter();
        for &(parameter, n) in sets {
            assert_eq!(
                fmu.set_integer(parameter, n),
                OK,
                "{parameter}: {}",
                fmu.last_message()
            );
        }
        check(&fmu, name, value, rule);
        cases += 1;
    }
    // Refused already at fmi2SetInteger: negative counts and enumeration values outside the
    // items. The old value is kept (readable in state Error).
    for (name, value, rule, kept) in [
        ("rollerCount", -1, "must not be negative", 17),
        ("rollerDefect.roller", -3, "must not be negative", 1),
        ("track.source", 6, "must be one of 1 (none)", 1),
        ("track.source", 0, "must be one of 1 (none)", 1),
        (
            "wheelRail.mode",
            3,
            "must be one of 1 (hertz), 2 (external)",
            1,
        ),
    ] {
        let fmu = Fmu::new();
        fmu.setup(Some(1.0));
        fmu.enter();
        let status = fmu.set_integer(name, value);
        let expected = format!("invalid parameter {name} = {value}: ");
        fmu.assert_refused(status, &["fmi2SetInteger", name, &expected, rule]);
        assert_eq!(fmu.integer(name), kept);
        cases += 1;
    }
    println!("{cases} parameter rules refused");
    assert_eq!(cases, rules.len() + integer_rules.len() + 5);
}

/// What `do_step_refuses_bad_steps` in fmi2_api.rs does not check: -0 and -inf, a
/// communication point off by more or less than the tolerance, a start time other than 0, a
/// step ending exactly at the stop time, the step after it; and fmi2SetupExperiment's own
/// refusals.
#[test]
fn do_step_and_setup_experiment_edge_cases() {
    let fmu = Fmu::new();
    fmu.setup(Some(10.0 + 2e-4));
    unsafe {
        assert_eq!(
            fmi2SetupExperiment(fmu.c, FMI2_FALSE, 0.0, 10.0, FMI2_TRUE, 10.0 + 2e-4),
            OK
        );
    }
    fmu.enter();
    fmu.set_real("substepSize", 1e-5);
    fmu.exit();
    let start = fmu.get_state();
    for (time, h, parts) in [
        (
            10.0,
            -0.0,
            vec!["communicationStepSize = -0 must be finite and > 0"],
        ),
        (
            10.0,
            f64::NEG_INFINITY,
            vec!["communicationStepSize = -inf must be finite and > 0"],
        ),
        (
            f64::INFINITY,
            1e-4,
            vec!["currentCommunicationPoint = inf is not the current time 10"],
        ),
        (
            0.0,
            1e-4,
            vec!["currentCommunicationPoint = 0 is not the current time 10"],
        ),
        (10.0 + 1e-7, 1e-4, vec!["is not the current time 10"]),
        (10.0, 3e-4, vec!["passes stopTime"]),
    ] {
        fmu.set_state(start);
        fmu.assert_refused(fmu.step(time, h), &parts);
        fmu.assert_in_error_state();
    }
    fmu.set_state(start);
    // Within the relative tolerance (1e-9 × 10 s) the point is accepted.
    assert_eq!(fmu.step(10.0 + 1e-9, 1e-4), OK, "{}", fmu.last_message());
    let mut time = 0.0;
    assert_eq!(
        unsafe { fmi2GetRealStatus(fmu.c, FMI2_LAST_SUCCESSFUL_TIME, &mut time) },
        OK
    );
    assert_eq!(time, 10.0 + 1e-9 + 1e-4, "time = communication point + h");
    // A step that ends at the stop time (within the tolerance) is accepted; the next is not.
    assert_eq!(
        fmu.step(time, 10.0 + 2e-4 - time),
        OK,
        "{}",
        fmu.last_message()
    );
    fmu.assert_refused(fmu.step(10.0 + 2e-4, 1e-5), &["passes stopTime"]);
    fmu.free_state(start);

    // fmi2SetupExperiment refuses a non-finite start and a stop before the start.
    for (start, stop_defined, stop, part) in [
        (f64::NAN, FMI2_FALSE, 0.0, "startTime = NaN must be finite"),
        (
            f64::INFINITY,
            FMI2_FALSE,
            0.0,
            "startTime = inf must be finite",
        ),
        (
            1.0,
            FMI2_TRUE,
            0.5,
            "stopTime = 0.5 must be finite and >= startTime = 1",
        ),
        (0.0, FMI2_TRUE, f64::NAN, "stopTime = NaN must be finite"),
    ] {
        let fmu = Fmu::new();
        let status =
            unsafe { fmi2SetupExperiment(fmu.c, FMI2_FALSE, 0.0, start, stop_defined, stop) };
        fmu.assert_refused(status, &["fmi2SetupExperiment", part]);
        fmu.assert_in_error_state();
    }
    // Without a stop time any step length is accepted.
    let fmu = Fmu::new();
    fmu.setup(None);
    fmu.enter();
    fmu.set_real("substepSize", 1e-5);
    fmu.exit();
    assert_eq!(fmu.step(0.0, 2e-3), OK, "{}", fmu.last_message());
}

/// Divergence, beyond tests/python/test_divergence.py: fmi2LastSuccessfulTime and
/// fmi2Terminated through the C ABI before and after, every Real finite and bit-identical to
/// before the step except the outputs that feed through from the frame input, the refused
/// step is an illegal call sequence naming StepFailed, a state taken in StepFailed restores to
/// StepFailed, and a state saved before the divergence (or fmi2Reset) brings the instance back.
#[test]
fn divergence_keeps_the_last_good_state_and_recovers() {
    let fmu = Fmu::initialized();
    let h = 1e-4;
    for k in 0..3 {
        assert_eq!(fmu.step(k as f64 * h, h), OK);
    }
    let good = fmu.get_state();
    let before = fmu.reals();
    assert_eq!(fmu.set_real("frameDisplacement.z", 0.1), OK);
    let feedthrough: Vec<u32> = [
        "frameDisplacement.z",
        "supportForce.y",
        "supportForce.z",
        "outerRing.acceleration.y",
        "outerRing.acceleration.z",
    ]
    .iter()
    .map(|n| vr(n))
    .collect();
    let status = fmu.step(3.0 * h, 1e-3);
    assert_eq!(status, DISCARD, "{}", fmu.last_message());
    let last = fmu.last().unwrap();
    assert_eq!(
        (last.status, last.category.as_str()),
        (DISCARD, "logStatusDiscard")
    );
    assert!(last.message.contains("diverged"), "{}", last.message);
    let after = fmu.reals();
    for ((reference, a), b) in real_references().iter().zip(&before).zip(&after) {
        assert!(f64::from_bits(*b).is_finite());
        if !feedthrough.contains(reference) {
            assert_eq!(
                a, b,
                "value reference {reference} changed by the discarded step"
            );
        }
    }
    let mut time = 0.0;
    let mut terminated = FMI2_FALSE;
    unsafe {
        assert_eq!(
            fmi2GetRealStatus(fmu.c, FMI2_LAST_SUCCESSFUL_TIME, &mut time),
            OK
        );
        assert_eq!(
            fmi2GetBooleanStatus(fmu.c, FMI2_TERMINATED, &mut terminated),
            OK
        );
    }
    assert_eq!(time, 3.0 * h);
    assert_eq!(terminated, FMI2_TRUE);
    let failed = fmu.get_state();
    fmu.assert_refused(
        fmu.step(3.0 * h, h),
        &["illegal call sequence: fmi2DoStep not allowed in state StepFailed"],
    );
    // A state taken after the divergence restores to StepFailed (terminated, same time).
    fmu.set_state(failed);
    fmu.assert_refused(fmu.step(3.0 * h, h), &["not allowed in state StepFailed"]);
    // The state before the divergence continues, bit-identically to a run that never
    // diverged.
    fmu.set_state(good);
    unsafe {
        assert_eq!(
            fmi2GetBooleanStatus(fmu.c, FMI2_TERMINATED, &mut terminated),
            OK
        );
    }
    assert_eq!(terminated, FMI2_FALSE);
    assert_eq!(fmu.step(3.0 * h, h), OK, "{}", fmu.last_message());
    let reference = Fmu::initialized();
    for k in 0..4 {
        assert_eq!(reference.step(k as f64 * h, h), OK);
    }
    assert_eq!(fmu.reals(), reference.reals());
    // Or fmi2Terminate, then fmi2Reset.
    fmu.set_state(failed);
    assert_eq!(unsafe { fmi2Terminate(fmu.c) }, OK);
    assert_eq!(unsafe { fmi2Reset(fmu.c) }, OK);
    fmu.initialize();
    assert_eq!(fmu.step(0.0, h), OK);
    fmu.free_state(failed);
    fmu.free_state(good);
}

/// fmi2FreeInstance in every state (without fmi2Terminate), after an Error, after fmi2Reset
/// from Error; FMU states outlive the instance that made them and are freed through another;
/// fmi2FreeInstance(NULL) does nothing. (Leaks are measured by soak_memory.rs and valgrind.)
#[test]
fn free_in_every_state_and_states_outlive_their_instance() {
    for state in STATES {
        let fmu = instance_in(state);
        let c = fmu.c;
        let sink = unsafe { std::ptr::read(&fmu.sink) };
        std::mem::forget(fmu);
        unsafe { fmi2FreeInstance(c) };
        drop(sink);
    }
    // Reset after Error, then free.
    let fmu = instance_in(State::Error);
    assert_eq!(unsafe { fmi2Reset(fmu.c) }, OK);
    fmu.initialize();
    assert_eq!(fmu.step(0.0, 1e-5), OK);
    drop(fmu);
    // A state of a freed instance is plain data: another instance restores and frees it.
    let first = Fmu::initialized();
    assert_eq!(first.step(0.0, 1e-5), OK);
    let state = first.get_state();
    let expected = first.reals();
    drop(first);
    let second = Fmu::new();
    second.set_state(state);
    assert_eq!(second.reals(), expected);
    second.free_state(state);
    unsafe { fmi2FreeInstance(std::ptr::null_mut()) };
}

/// fmi2SetRealInputDerivatives: orders 1 and 2 of continuous inputs; each stays until the
/// master sets it again (a step starts from the input's value at the previous step's end), and
/// one never set is 0. Refusals: an order outside 1..=2 or a variable
/// that is not a continuous input is an Error naming it, a non-finite value a Discard that sets
/// nothing; an empty call is OK.
#[test]
fn input_derivatives_stay_until_set_again_and_are_refused_clearly() {
    let set = |fmu: &Fmu, names: &[&str], orders: &[i32], values: &[f64]| {
        let refs: Vec<u32> = names.iter().map(|n| vr(n)).collect();
        unsafe {
            fmi2SetRealInputDerivatives(
                fmu.c,
                refs.as_ptr(),
                refs.len(),
                orders.as_ptr(),
                values.as_ptr(),
            )
        }
    };
    let fmu = Fmu::new();
    fmu.setup(Some(1.0));
    fmu.enter();
    assert_eq!(fmu.set_integer("track.source", 4), OK); // external
    fmu.exit();
    let (ti, rate, curvature, h) = (1e-4, 0.05, 40.0, 1e-3);
    assert_eq!(fmu.set_real("trackIrregularity", ti), OK);
    assert_eq!(
        set(
            &fmu,
            &["trackIrregularity", "trackIrregularity"],
            &[1, 2],
            &[rate, curvature]
        ),
        OK,
        "{}",
        fmu.last_message()
    );
    // Before the first step the bearing settles on the moving rail: it rises at the rail's rate.
    let rise = fmu.real("innerRing.velocity.z");
    assert!((rise / rate - 1.0).abs() < 1e-12, "{rise}");
    assert_eq!(fmu.step(0.0, h), OK, "{}", fmu.last_message());
    let end = ti + rate * h + 0.5 * curvature * h * h;
    assert_eq!(fmu.real("trackIrregularityAtWheel"), end);
    assert_eq!(fmu.real("trackIrregularity"), end);
    // Not renewed: both derivatives stay, from the value at the step's end.
    assert_eq!(fmu.step(h, h), OK);
    let second = end + rate * h + 0.5 * curvature * h * h;
    assert!((fmu.real("trackIrregularity") - second).abs() < 1e-18);
    // Only the first derivative renewed: the second stays.
    assert_eq!(set(&fmu, &["trackIrregularity"], &[1], &[-rate]), OK);
    assert_eq!(fmu.step(2.0 * h, h), OK);
    let third = second - rate * h + 0.5 * curvature * h * h;
    assert!((fmu.real("trackIrregularity") - third).abs() < 1e-18);
    // A derivative the master never set is 0: the frame does not move.
    assert_eq!(fmu.real("frameDisplacement.z"), 0.0);

    // Another instance, whose master sends no derivative: the rate input is the first
    // derivative, with the second estimated from its change over the previous step
    // ((−0.02 − 0)/h): −0.02 h − 0.01 h.
    let fmu = Fmu::new();
    fmu.setup(Some(1.0));
    fmu.enter();
    assert_eq!(fmu.set_integer("track.source", 4), OK);
    fmu.exit();
    assert_eq!(fmu.set_real("trackIrregularity", end), OK);
    assert_eq!(fmu.step(0.0, h), OK);
    assert_eq!(fmu.set_real("trackIrregularityRate", -0.02), OK);
    assert_eq!(fmu.step(h, h), OK);
    let expected = end + h * (-0.02 + 0.5 * h * (-0.02 / h));
    assert!((fmu.real("trackIrregularity") - expected).abs() < 1e-18);
    // Held rate: no further second derivative, the rail goes on at −0.02 m/s.
    assert_eq!(fmu.step(2.0 * h, h), OK);
    assert!((fmu.real("trackIrregularity") - (expected - 0.02 * h)).abs() < 1e-18);

    let before = fmu.reals();
    fmu.assert_refused(
        set(&fmu, &["trackIrregularity"], &[3], &[1.0]),
        &["fmi2SetRealInputDerivatives", "order 3", "order 1 and 2"],
    );
    assert_eq!(fmu.reals(), before);
    let fmu = Fmu::initialized();
    fmu.assert_refused(
        set(&fmu, &["distance"], &[1], &[1.0]),
        &[
            "fmi2SetRealInputDerivatives",
            "distance",
            "not a continuous Real input",
        ],
    );
    let fmu = Fmu::initialized();
    fmu.assert_refused(
        set(&fmu, &["supportStiffness"], &[1], &[1.0]),
        &["supportStiffness", "not a continuous Real input"],
    );
    let fmu = Fmu::initialized();
    assert_eq!(
        set(
            &fmu,
            &["frameDisplacement.z", "frameDisplacement.z"],
            &[1, 2],
            &[0.1, f64::NAN]
        ),
        DISCARD
    );
    assert!(
        fmu.last_message().contains("must be finite"),
        "{}",
        fmu.last_message()
    );
    assert_eq!(set(&fmu, &[], &[], &[]), OK);
    assert_eq!(fmu.step(0.0, h), OK);
    // Nothing of the refused call was set: the frame did not move.
    assert_eq!(fmu.real("frameDisplacement.z"), 0.0);
}

/// With loggingOn false no events are logged, but every notice, Warning, Discard and Error
/// message reaches the logger, naming what was wrong; and in state Error every refusal repeats the cause
/// that put the instance there.
#[test]
fn warnings_discards_and_errors_reach_the_logger_with_logging_off() {
    let fmu = Fmu::with("quiet", false, true);
    fmu.setup(Some(1.0));
    fmu.enter();
    assert_eq!(fmu.set_integer("track.source", 4), OK); // external
    fmu.exit();
    assert!(
        fmu.log().is_empty(),
        "events with loggingOn false: {:?}",
        fmu.log()
    );
    // A refused input: Discard, naming the variable and the rule.
    assert_eq!(fmu.set_real("shaftSpeed", f64::NAN), DISCARD);
    let last = fmu.last().expect("the Discard reached the logger");
    assert_eq!(last.status, DISCARD);
    assert!(
        last.message.contains("shaftSpeed") && last.message.contains("finite"),
        "{}",
        last.message
    );
    // The wheel leaves the rail: fmi2OK (the physics working) with a notice, which reaches the
    // logger with logging off, and the output says so.
    assert_eq!(fmu.step(0.0, 1e-4), OK);
    assert_eq!(fmu.set_real("trackIrregularity", -1e-3), OK);
    assert_eq!(fmu.step(1e-4, 1e-4), OK);
    let last = fmu.last().expect("the notice reached the logger");
    assert_eq!(last.status, OK);
    assert!(last.message.contains("lost contact"), "{}", last.message);
    let lost = vr("wheelRailContactLost");
    let mut flag = FMI2_FALSE;
    assert_eq!(unsafe { fmi2GetBoolean(fmu.c, &lost, 1, &mut flag) }, OK);
    assert_eq!(flag, FMI2_TRUE);
    // A refused parameter: an Error naming it; every later refusal repeats it.
    fmu.assert_refused(fmu.set_real("rollerMass", 0.5), &["rollerMass"]);
    let cause = fmu.last_message();
    fmu.assert_refused(
        fmu.step(2e-4, 1e-4),
        &["fmi2DoStep not allowed in state Error", &cause],
    );
    fmu.assert_refused(
        fmu.set_real("shaftSpeed", 1.0),
        &["fmi2SetReal not allowed in state Error", "rollerMass"],
    );
    // Recovered by fmi2Reset: the cause is gone with the Error.
    assert_eq!(unsafe { fmi2Reset(fmu.c) }, OK);
    fmu.assert_refused(fmu.step(0.0, 1e-4), &["not allowed in state Instantiated"]);
    assert!(
        !fmu.last_message().contains("rollerMass"),
        "{}",
        fmu.last_message()
    );
}

/// The accuracy guard: a substep above `accuracyLimitSubstep` (0.12 of the stability limit,
/// ≈ 1.9 µs for Table 1) is accepted with fmi2OK at fmi2ExitInitializationMode (a deliberate
/// choice: a strict master runs on) and a notice naming the value and the limit, delivered even
/// with logging off; the default 1 µs passes silently.
#[test]
fn a_substep_beyond_the_accuracy_limit_is_accepted_with_a_notice() {
    for (h, warned) in [(1e-5, true), (2e-6, true), (1e-6, false)] {
        let fmu = Fmu::with("accuracy", false, true);
        fmu.setup(Some(1.0));
        fmu.enter();
        assert_eq!(fmu.set_real("substepSize", h), OK);
        let status = unsafe { fmi2ExitInitializationMode(fmu.c) };
        let limit = fmu.real("accuracyLimitSubstep");
        assert!((limit / (0.12 * fmu.real("stableSubstep")) - 1.0).abs() < 1e-12);
        assert!((1.5e-6..2.5e-6).contains(&limit), "{limit}");
        if warned {
            assert_eq!(status, OK, "{h}");
            let last = fmu
                .last()
                .expect("the notice reached the logger with logging off");
            assert_eq!(last.status, OK);
            let message = last.message;
            assert!(
                message.contains("substepSize") && message.contains(&format!("{h:e}")),
                "{message}"
            );
            assert_eq!(fmu.step(0.0, 1e-4), OK, "accepted: it runs");
        } else {
            assert_eq!(status, OK, "{h}: {}", fmu.last_message());
            assert!(fmu.log().is_empty(), "{:?}", fmu.log());
        }
    }
}

/// The deviation list is honest: each deviation changes the standard's answer in at least one
/// state this FMU reaches.
#[test]
fn every_deviation_changes_the_standard_somewhere() {
    for deviation in fmi2_standard::DEVIATIONS {
        for &function in deviation.functions {
            let differs = STATES.iter().any(|state| {
                let std = state.standard();
                deviation.state.is_none_or(|s| s == std)
                    && (fmi2_standard::cell(function, std) != fmi2_standard::Cell::No)
                        != deviation.allowed
            });
            assert!(differs, "{function}: {}", deviation.why);
        }
    }
}

/// In Initialization Mode a master may read before its settings are complete (libcosim reads
/// every variable after setting the Integers and before the Reals): what needs a model that the
/// settings so far do not give reads as NaN with one fmi2Warning, the instance stays usable, and
/// once the settings are complete the values are computed; fmi2ExitInitializationMode refuses
/// settings that stay incomplete.
#[test]
fn reading_before_the_settings_are_complete_is_a_warning_not_an_error() {
    let fmu = Fmu::new();
    fmu.setup(Some(1.0));
    fmu.enter();
    assert_eq!(fmu.set_integer("wheelRail.modeAsInteger", 2), OK); // external, force still 0
    let (status, clearance) = fmu.get_real("radialClearance");
    assert_eq!(status, WARNING, "{}", fmu.last_message());
    assert!(clearance.is_nan());
    assert!(
        fmu.last_message()
            .contains("fmi2ExitInitializationMode checks them")
    );
    assert_eq!(
        fmu.integer("wheelRail.mode"),
        2,
        "the twin is the same setting"
    );
    assert_eq!(fmu.set_real("wheelRailForce.input", 31_000.0), OK);
    let (status, clearance) = fmu.get_real("radialClearance");
    assert_eq!((status, clearance.is_finite()), (OK, true));
    fmu.exit();
    assert_eq!(fmu.real("wheelRailForce"), 31_000.0);

    // Settings that stay incomplete are refused when initialization ends.
    let fmu = Fmu::new();
    fmu.setup(Some(1.0));
    fmu.enter();
    assert_eq!(fmu.set_integer("wheelRail.mode", 2), OK);
    assert_eq!(fmu.get_real("wheelRailForce").0, WARNING);
    fmu.assert_refused(
        unsafe { fmi2ExitInitializationMode(fmu.c) },
        &["fmi2ExitInitializationMode"],
    );
}

/// Restoring an FMU state taken with other parameters replaces this instance's parameters (the
/// state carries them): the notice names each one with both values; a state with the same
/// parameters restores without it.
#[test]
fn restoring_a_state_of_other_parameters_says_which_it_replaces() {
    let donor = Fmu::new();
    donor.setup(Some(1.0));
    donor.enter();
    assert_eq!(donor.set_real("rollerMass", 0.25), OK);
    assert_eq!(donor.set_integer("contactDampingModel", 2), OK);
    donor.exit();
    let state = donor.get_state();
    let fmu = Fmu::with("restore", false, true);
    fmu.initialize();
    let before = fmu.log_len();
    assert_eq!(unsafe { fmi2SetFMUstate(fmu.c, state) }, OK);
    let lines = fmu.messages_since(before);
    assert_eq!(lines.len(), 1, "{lines:?}");
    assert!(
        lines[0].contains("rollerMass 0.2 -> 0.25")
            && lines[0].contains("contactDampingModel 1 -> 2")
            && !lines[0].contains("AsInteger")
            && !lines[0].contains("rollerDiameter"),
        "{}",
        lines[0]
    );
    assert_eq!(fmu.real("rollerMass"), 0.25);
    let same = fmu.get_state();
    let before = fmu.log_len();
    assert_eq!(unsafe { fmi2SetFMUstate(fmu.c, same) }, OK);
    assert!(fmu.messages_since(before).is_empty());
    fmu.free_state(same);
    donor.free_state(state);
}

/// A defect wider than the model was checked at (15 % of the roller diameter, 3.9 mm on
/// Table 1) is accepted with a notice naming it at fmi2ExitInitializationMode (delivered with
/// logging off; the status stays fmi2OK); the paper's 3.132 mm passes silently.
#[test]
fn a_defect_beyond_the_checked_widths_is_accepted_with_a_notice() {
    for (width, noticed) in [(5e-3, true), (3.132e-3, false)] {
        let fmu = Fmu::with("wide", false, true);
        fmu.setup(Some(1.0));
        fmu.enter();
        assert_eq!(fmu.set_real("outerRaceDefect.width", width), OK);
        let before = fmu.log_len();
        assert_eq!(unsafe { fmi2ExitInitializationMode(fmu.c) }, OK);
        let lines = fmu.messages_since(before);
        if noticed {
            assert_eq!(lines.len(), 1, "{lines:?}");
            assert!(
                lines[0].contains("outerRaceDefect.width = 0.005 is accepted but wider than"),
                "{}",
                lines[0]
            );
        } else {
            assert!(lines.is_empty(), "{lines:?}");
        }
    }
}

/// A shaft speed beyond the speeds the model was checked at (2400 rpm) is accepted (its
/// declared range is wider) with one notice per run, at fmi2ExitInitializationMode or at the
/// first step after it is set; 1590 rpm passes silently.
#[test]
fn a_shaft_speed_beyond_the_checked_speeds_is_accepted_with_one_notice() {
    let fmu = Fmu::with("fast", false, true);
    fmu.setup(Some(1.0));
    fmu.enter();
    assert_eq!(fmu.set_real("shaftSpeed", 500.0), OK);
    assert_eq!(fmu.set_real("carBodyLoad", 21_250.0), OK);
    let before = fmu.log_len();
    assert_eq!(unsafe { fmi2ExitInitializationMode(fmu.c) }, OK);
    let lines = fmu.messages_since(before);
    assert_eq!(lines.len(), 1, "{lines:?}");
    assert!(
        lines[0].contains("shaftSpeed = 500 rad/s (4775 rpm, 774 km/h"),
        "{}",
        lines[0]
    );
    let before = fmu.log_len();
    assert_eq!(fmu.step(0.0, 1e-5), OK);
    assert!(fmu.messages_since(before).is_empty(), "once per run");

    let fmu = Fmu::with("normal", false, true);
    fmu.initialize();
    let before = fmu.log_len();
    assert_eq!(fmu.step(0.0, 1e-5), OK);
    assert!(fmu.messages_since(before).is_empty());
    assert_eq!(fmu.set_real("shaftSpeed", 300.0), OK);
    assert_eq!(fmu.step(1e-5, 1e-5), OK);
    let lines = fmu.messages_since(before);
    assert!(
        lines.len() == 1 && lines[0].starts_with("fmi2DoStep: shaftSpeed = 300"),
        "{lines:?}"
    );
}

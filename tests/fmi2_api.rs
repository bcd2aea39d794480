//! The FMI 2.0 API, called from Rust through the exported `extern "C"` functions of the rlib
//! (no dynamic loading). Run with `cargo test --release` (and `--features panic-test` for the
//! panic-containment test).
//!
//! The logger: the C-variadic shim of tests/c/logger_shim.c (tests/common/shim.rs), which
//! formats each message and passes it, with the raw format, to `record`.

use std::ffi::{CStr, CString, c_char, c_void};
use std::sync::Mutex;

#[path = "common/shim.rs"]
mod shim;

use axle_box_bearing::fmi2::exports_unsafe::*;
use axle_box_bearing::fmi2::types::*;
use axle_box_bearing::interface::{GUID, VARIABLES, ValueType, lookup};

/// What the logger received: (status, category, message).
type Records = Mutex<Vec<(Fmi2Status, String, String)>>;

extern "C" fn record(
    environment: *mut c_void,
    _instance_name: *const c_char,
    status: Fmi2Status,
    category: *const c_char,
    format: *const c_char,
    message: *const c_char,
) {
    // No assertion here: a panic cannot unwind out of an `extern "C"` function (it would
    // abort the whole test binary). A format other than "%s" is recorded as a message that
    // `log` rejects.
    // SAFETY: the FMU passes back the environment we gave it and NUL-terminated strings.
    let (records, format, category, message) = unsafe {
        (
            &*(environment as *const Records),
            CStr::from_ptr(format).to_string_lossy().into_owned(),
            CStr::from_ptr(category).to_string_lossy().into_owned(),
            CStr::from_ptr(message).to_string_lossy().into_owned(),
        )
    };
    let message = if format == "%s" {
        message
    } else {
        format!("{BAD_FORMAT}{format:?}")
    };
    records.lock().unwrap().push((status, category, message));
}

/// Marks a logger call whose format was not "%s" (see `record`).
const BAD_FORMAT: &str = "<the FMU logged with a format other than \"%s\">";

fn logger() -> Fmi2CallbackLogger {
    shim::logger_with(record)
}

const OK: Fmi2Status = Fmi2Status::Ok;
const DISCARD: Fmi2Status = Fmi2Status::Discard;
const ERROR: Fmi2Status = Fmi2Status::Error;

fn vr(name: &str) -> u32 {
    VARIABLES
        .iter()
        .find(|v| v.name == name)
        .unwrap_or_else(|| panic!("{name} is declared"))
        .value_reference
}

/// An instance and the log it writes to; freed on drop.
struct Fmu {
    c: Fmi2Component,
    records: Box<Records>,
}

fn instantiate_with(
    name: Option<&str>,
    fmu_type: i32,
    guid: Option<&str>,
    logging_on: bool,
    with_logger: bool,
) -> (Fmi2Component, Box<Records>) {
    let records: Box<Records> = Box::default();
    let callbacks = Fmi2CallbackFunctions {
        logger: with_logger.then(logger),
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: &*records as *const Records as *mut c_void,
    };
    let name = name.map(|n| CString::new(n).unwrap());
    let guid = guid.map(|g| CString::new(g).unwrap());
    let c = unsafe {
        fmi2Instantiate(
            name.as_ref().map_or(std::ptr::null(), |n| n.as_ptr()),
            fmu_type,
            guid.as_ref().map_or(std::ptr::null(), |g| g.as_ptr()),
            c"file:///tmp/resources".as_ptr(),
            &callbacks,
            FMI2_FALSE,
            if logging_on { FMI2_TRUE } else { FMI2_FALSE },
        )
    };
    (c, records)
}

impl Fmu {
    fn new() -> Fmu {
        let (c, records) =
            instantiate_with(Some("test"), FMI2_CO_SIMULATION, Some(GUID), true, true);
        assert!(!c.is_null());
        Fmu { c, records }
    }

    /// Instantiated → StepComplete at t = 0, stopTime 1 s.
    fn initialized() -> Fmu {
        let fmu = Fmu::new();
        fmu.initialize();
        fmu
    }

    fn initialize(&self) {
        unsafe {
            assert_eq!(
                fmi2SetupExperiment(self.c, FMI2_FALSE, 0.0, 0.0, FMI2_TRUE, 1.0),
                OK
            );
            assert_eq!(fmi2EnterInitializationMode(self.c), OK);
            assert_eq!(fmi2ExitInitializationMode(self.c), OK, "{:?}", self.log());
        }
    }

    fn log(&self) -> Vec<(Fmi2Status, String, String)> {
        let log = self.records.lock().unwrap().clone();
        assert!(
            log.iter().all(|r| !r.2.starts_with(BAD_FORMAT)),
            "every logger call uses the format \"%s\": {log:?}"
        );
        log
    }

    fn last_message(&self) -> String {
        self.log().last().map(|r| r.2.clone()).unwrap_or_default()
    }

    /// The last call returned fmi2Error with one log line (status Error) containing each of
    /// `parts`.
    fn assert_refused(&self, status: Fmi2Status, parts: &[&str]) {
        let message = self.last_message();
        assert_eq!(status, ERROR, "{message}");
        assert_eq!(self.log().last().map(|r| r.0), Some(ERROR), "{message}");
        for part in parts {
            assert!(message.contains(part), "{part:?} not in {message:?}");
        }
    }

    /// Right after an fmi2Error the instance is in state Error: fmi2DoStep is refused as an
    /// illegal call sequence naming that state, while a get is still accepted. Leaves the
    /// instance in state Error.
    fn assert_in_error_state(&self) {
        self.assert_refused(
            self.step(0.0, 1e-4),
            &["illegal call sequence: fmi2DoStep not allowed in state Error"],
        );
        let (status, value) = self.get_real("shaftSpeed");
        assert_eq!(
            status,
            OK,
            "a get is accepted in state Error: {}",
            self.last_message()
        );
        assert!(value.is_finite());
    }

    /// fmi2Reset, then initialized again (StepComplete at t = 0).
    fn reset_and_initialize(&self) {
        assert_eq!(unsafe { fmi2Reset(self.c) }, OK, "{}", self.last_message());
        self.initialize();
    }

    fn set_state(&self, state: Fmi2FmuState) {
        assert_eq!(
            unsafe { fmi2SetFMUstate(self.c, state) },
            OK,
            "{}",
            self.last_message()
        );
    }

    fn get_real(&self, name: &str) -> (Fmi2Status, f64) {
        let mut value = f64::NAN;
        let status = unsafe { fmi2GetReal(self.c, &vr(name), 1, &mut value) };
        (status, value)
    }

    fn real(&self, name: &str) -> f64 {
        let (status, value) = self.get_real(name);
        assert_eq!(status, OK, "{name}: {}", self.last_message());
        value
    }

    fn set_real(&self, name: &str, value: f64) -> Fmi2Status {
        unsafe { fmi2SetReal(self.c, &vr(name), 1, &value) }
    }

    fn step(&self, time: f64, h: f64) -> Fmi2Status {
        unsafe { fmi2DoStep(self.c, time, h, FMI2_TRUE) }
    }

    /// Every Real output, bit for bit.
    fn real_outputs(&self) -> Vec<u64> {
        let refs: Vec<u32> = VARIABLES
            .iter()
            .filter(|v| v.value_type == ValueType::Real)
            .map(|v| v.value_reference)
            .collect();
        let mut values = vec![0.0; refs.len()];
        let status = unsafe { fmi2GetReal(self.c, refs.as_ptr(), refs.len(), values.as_mut_ptr()) };
        assert_eq!(status, OK, "{}", self.last_message());
        values.iter().map(|x| x.to_bits()).collect()
    }

    fn get_state(&self) -> Fmi2FmuState {
        let mut state: Fmi2FmuState = std::ptr::null_mut();
        assert_eq!(unsafe { fmi2GetFMUstate(self.c, &mut state) }, OK);
        assert!(!state.is_null());
        state
    }

    fn serialize(&self, state: Fmi2FmuState) -> Vec<u8> {
        let mut size = 0;
        assert_eq!(
            unsafe { fmi2SerializedFMUstateSize(self.c, state, &mut size) },
            OK
        );
        let mut blob = vec![0u8; size];
        let status =
            unsafe { fmi2SerializeFMUstate(self.c, state, blob.as_mut_ptr().cast(), blob.len()) };
        assert_eq!(status, OK);
        blob
    }

    fn deserialize(&self, blob: &[u8]) -> (Fmi2Status, Fmi2FmuState) {
        let mut state: Fmi2FmuState = std::ptr::null_mut();
        let status = unsafe {
            fmi2DeSerializeFMUstate(self.c, blob.as_ptr().cast(), blob.len(), &mut state)
        };
        (status, state)
    }

    fn free_state(&self, mut state: Fmi2FmuState) {
        assert_eq!(unsafe { fmi2FreeFMUstate(self.c, &mut state) }, OK);
        assert!(state.is_null());
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        unsafe { fmi2FreeInstance(self.c) };
    }
}

/// `lookup` (a binary search over the table build.rs sorts) finds every declared variable and
/// nothing else. (Duplicate value references and names already fail the build.)
#[test]
fn lookup_finds_every_declared_variable_and_nothing_else() {
    for v in VARIABLES {
        assert_eq!(lookup(v.value_reference).map(|i| i.name), Some(v.name));
    }
    let declared: std::collections::HashSet<u32> =
        VARIABLES.iter().map(|v| v.value_reference).collect();
    for reference in 0..4000 {
        assert_eq!(
            lookup(reference).is_some(),
            declared.contains(&reference),
            "{reference}"
        );
    }
    assert!(lookup(u32::MAX).is_none());
}

/// An independent reading of the XML (plain string search, not quick-xml) agrees with the
/// generated table on the number of variables and their value references and names.
#[test]
fn xml_and_generated_table_agree() {
    let xml = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/modelDescription/modelDescription.xml"
    ))
    .unwrap();
    let attribute = |tag: &str, key: &str| -> String {
        let start = tag.find(&format!(" {key}=\"")).unwrap() + key.len() + 3;
        tag[start..start + tag[start..].find('"').unwrap()].to_string()
    };
    let tags: Vec<String> = xml
        .split("<ScalarVariable ")
        .skip(1)
        .map(|t| format!(" {}", &t[..t.find('>').unwrap()]))
        .collect();
    assert_eq!(xml.matches("valueReference=\"").count(), VARIABLES.len());
    assert_eq!(tags.len(), VARIABLES.len());
    for (position, tag) in tags.iter().enumerate() {
        let reference: u32 = attribute(tag, "valueReference").parse().unwrap();
        let info = lookup(reference).expect("declared VR is in the table");
        assert_eq!(info.name, attribute(tag, "name"));
        assert_eq!(info.index, position + 1);
    }
    assert!(xml.contains(&format!("guid=\"{GUID}\"")));
}

#[test]
fn every_variable_is_gettable_with_its_type_and_refused_by_the_others() {
    let fmu = Fmu::initialized();
    assert_eq!(fmu.step(0.0, 1e-4), OK);
    // Each refusal puts the instance in state Error: restore this state after it, so every
    // get runs in StepComplete.
    let healthy = fmu.get_state();
    for info in VARIABLES {
        let r = info.value_reference;
        for value_type in [
            ValueType::Real,
            ValueType::Integer,
            ValueType::Boolean,
            ValueType::String,
        ] {
            let mut real = 0.0;
            let mut integer = 0;
            let mut boolean = 0;
            let mut string: Fmi2String = std::ptr::null();
            let status = unsafe {
                match value_type {
                    ValueType::Real => fmi2GetReal(fmu.c, &r, 1, &mut real),
                    ValueType::Integer => fmi2GetInteger(fmu.c, &r, 1, &mut integer),
                    ValueType::Boolean => fmi2GetBoolean(fmu.c, &r, 1, &mut boolean),
                    ValueType::String => fmi2GetString(fmu.c, &r, 1, &mut string),
                }
            };
            if value_type == info.value_type {
                assert_eq!(status, OK, "{}: {}", info.name, fmu.last_message());
                if value_type == ValueType::Real {
                    assert!(real.is_finite(), "{} = {real}", info.name);
                }
            } else {
                fmu.assert_refused(status, &[info.name]);
                fmu.set_state(healthy);
            }
        }
    }
    // Roller entries past rollerCount are 0.
    assert_eq!(fmu.real("roller[40].innerLoad"), 0.0);
    fmu.free_state(healthy);
}

#[test]
fn unknown_value_reference_is_an_error_naming_it() {
    let fmu = Fmu::initialized();
    let mut value = 0.0;
    fmu.assert_refused(
        unsafe { fmi2GetReal(fmu.c, &77_777, 1, &mut value) },
        &["fmi2GetReal", "unknown value reference 77777"],
    );
    fmu.assert_in_error_state();

    fmu.reset_and_initialize();
    fmu.assert_refused(
        unsafe { fmi2SetReal(fmu.c, &77_777, 1, &value) },
        &["fmi2SetReal", "unknown value reference 77777"],
    );
    fmu.assert_in_error_state();

    // NULL with length 0 is legal (and leaves the instance usable); NULL with length > 0 is
    // an Error, not a crash.
    fmu.reset_and_initialize();
    assert_eq!(
        unsafe { fmi2GetReal(fmu.c, std::ptr::null(), 0, std::ptr::null_mut()) },
        OK
    );
    assert_eq!(fmu.step(0.0, 1e-4), OK, "{}", fmu.last_message());
    fmu.assert_refused(
        unsafe { fmi2GetReal(fmu.c, std::ptr::null(), 1, &mut value) },
        &["fmi2GetReal", "NULL"],
    );
    fmu.assert_in_error_state();
    assert_eq!(
        unsafe { fmi2DoStep(std::ptr::null_mut(), 0.0, 1e-4, FMI2_TRUE) },
        ERROR
    );
}

#[test]
fn lifecycle_and_illegal_call_sequence() {
    let fmu = Fmu::new();
    unsafe {
        fmu.assert_refused(
            fmu.step(0.0, 1e-4),
            &["illegal call sequence: fmi2DoStep not allowed in state Instantiated"],
        );
        fmu.assert_in_error_state();
        assert_eq!(fmi2Reset(fmu.c), OK);
        fmu.assert_refused(
            fmu.get_real("shaftSpeed").0,
            &["illegal call sequence: fmi2GetReal not allowed in state Instantiated"],
        );
        fmu.assert_in_error_state();
        assert_eq!(fmi2Reset(fmu.c), OK);
        fmu.assert_refused(
            fmi2ExitInitializationMode(fmu.c),
            &["illegal call sequence: fmi2ExitInitializationMode not allowed in state Instantiated"],
        );
        fmu.assert_in_error_state();
        assert_eq!(fmi2Reset(fmu.c), OK);

        fmu.initialize();
        fmu.assert_refused(
            fmi2EnterInitializationMode(fmu.c),
            &["illegal call sequence: fmi2EnterInitializationMode not allowed in state StepComplete"],
        );
        fmu.assert_in_error_state();
        fmu.reset_and_initialize();
        for k in 0..10 {
            assert_eq!(fmu.step(k as f64 * 1e-4, 1e-4), OK);
        }
        let mut time = 0.0;
        assert_eq!(
            fmi2GetRealStatus(fmu.c, FMI2_LAST_SUCCESSFUL_TIME, &mut time),
            OK
        );
        assert_eq!(time, 10.0 * 1e-4);
        assert_eq!(fmi2Terminate(fmu.c), OK);
        assert_eq!(fmu.get_real("shaftSpeed").0, OK, "a get after terminate");
        fmu.assert_refused(
            fmu.step(1e-3, 1e-4),
            &["illegal call sequence: fmi2DoStep not allowed in state Terminated"],
        );
        fmu.assert_in_error_state();

        assert_eq!(fmi2Reset(fmu.c), OK);
        fmu.assert_refused(fmu.get_real("shaftSpeed").0, &["state Instantiated"]);
        assert_eq!(fmi2Reset(fmu.c), OK);
        fmu.initialize();
        assert_eq!(fmu.step(0.0, 1e-4), OK, "time is back at the start");
        // Unsupported functions log and return Error (and the instance enters state Error).
        fmu.assert_refused(fmi2CancelStep(fmu.c), &["fmi2CancelStep", "not supported"]);
        fmu.assert_in_error_state();
        fmu.reset_and_initialize();
        fmu.assert_refused(
            fmi2GetRealOutputDerivatives(
                fmu.c,
                std::ptr::null(),
                0,
                std::ptr::null(),
                std::ptr::null_mut(),
            ),
            &["fmi2GetRealOutputDerivatives", "not supported"],
        );
        fmu.assert_in_error_state();
        fmi2FreeInstance(std::ptr::null_mut());
    }
}

#[test]
fn reset_restores_start_values() {
    let fmu = Fmu::initialized();
    assert_eq!(fmu.set_real("shaftSpeed", 10.0), OK);
    assert_eq!(unsafe { fmi2Reset(fmu.c) }, OK);
    fmu.initialize();
    assert_eq!(fmu.real("shaftSpeed"), 166.504410640259);
}

#[test]
fn instantiate_refusals_return_null() {
    let (c, records) =
        instantiate_with(Some("x"), FMI2_CO_SIMULATION, Some("{wrong}"), false, true);
    assert!(c.is_null());
    let log = records.lock().unwrap().clone();
    assert!(
        log.iter().any(|r| r.0 == ERROR && r.2.contains("{wrong}")),
        "{log:?}"
    );
    let (c, _) = instantiate_with(Some(""), FMI2_CO_SIMULATION, Some(GUID), false, true);
    assert!(c.is_null());
    let (c, _) = instantiate_with(None, FMI2_CO_SIMULATION, Some(GUID), false, true);
    assert!(c.is_null());
    let (c, _) = instantiate_with(Some("x"), FMI2_MODEL_EXCHANGE, Some(GUID), false, true);
    assert!(c.is_null());
    let (c, _) = instantiate_with(Some("x"), FMI2_CO_SIMULATION, Some(GUID), false, false);
    assert!(c.is_null(), "no logger");
    let c = unsafe {
        fmi2Instantiate(
            c"x".as_ptr(),
            FMI2_CO_SIMULATION,
            c"g".as_ptr(),
            std::ptr::null(),
            std::ptr::null(),
            0,
            0,
        )
    };
    assert!(c.is_null(), "no callbacks");
}

#[test]
fn logging_honours_logging_on_and_categories() {
    let (c, records) = instantiate_with(Some("quiet"), FMI2_CO_SIMULATION, Some(GUID), false, true);
    let fmu = Fmu { c, records };
    fmu.initialize();
    assert!(
        fmu.log().is_empty(),
        "no events with loggingOn = false: {:?}",
        fmu.log()
    );
    let category = c"logEvents";
    let categories = [category.as_ptr()];
    assert_eq!(
        unsafe { fmi2SetDebugLogging(fmu.c, FMI2_TRUE, 1, categories.as_ptr()) },
        OK
    );
    assert_eq!(unsafe { fmi2Terminate(fmu.c) }, OK);
    assert!(
        fmu.log()
            .iter()
            .any(|r| r.1 == "logEvents" && r.2.contains("fmi2Terminate"))
    );
    let bogus = [c"logNothing".as_ptr()];
    assert_eq!(
        unsafe { fmi2SetDebugLogging(fmu.c, FMI2_TRUE, 1, bogus.as_ptr()) },
        ERROR
    );
    assert!(fmu.last_message().contains("logNothing"));
    assert_eq!(fmu.log().last().unwrap().1, "logStatusError");
}

#[test]
fn fixed_parameter_after_initialization_is_refused_and_kept() {
    let fmu = Fmu::initialized();
    let healthy = fmu.get_state();
    fmu.assert_refused(
        fmu.set_real("rollerMass", 0.5),
        &["fmi2SetReal", "rollerMass"],
    );
    fmu.assert_in_error_state();
    assert_eq!(
        fmu.real("rollerMass"),
        0.2,
        "kept, and readable in state Error"
    );
    fmu.set_state(healthy);
    let mut count = 0;
    fmu.assert_refused(
        unsafe { fmi2SetInteger(fmu.c, &vr("rollerCount"), 1, &20) },
        &["fmi2SetInteger", "rollerCount"],
    );
    fmu.assert_in_error_state();
    assert_eq!(
        unsafe { fmi2GetInteger(fmu.c, &vr("rollerCount"), 1, &mut count) },
        OK
    );
    assert_eq!(count, 17);
    // Calculated parameters and outputs are never settable.
    for name in ["staticWheelLoad", "wheelRailForce"] {
        fmu.set_state(healthy);
        fmu.assert_refused(fmu.set_real(name, 1.0), &["fmi2SetReal", name]);
        fmu.assert_in_error_state();
    }
    fmu.set_state(healthy);
    assert_eq!(fmu.step(0.0, 1e-4), OK, "{}", fmu.last_message());
    fmu.free_state(healthy);
}

#[test]
fn invalid_input_is_refused_and_the_old_value_kept() {
    let fmu = Fmu::initialized();
    // A refused input is fmi2Discard, logged as such, naming the input and the rule; the old
    // value is kept, nothing else changes, and the instance is not in state Error.
    let assert_discarded = |status: Fmi2Status, parts: &[&str]| {
        let last = fmu
            .log()
            .last()
            .cloned()
            .unwrap_or((OK, String::new(), String::new()));
        assert_eq!(status, DISCARD, "{}", last.2);
        assert_eq!(
            (last.0, last.1.as_str()),
            (DISCARD, "logStatusDiscard"),
            "{}",
            last.2
        );
        for part in ["fmi2SetReal", "keeps its value"].iter().chain(parts) {
            assert!(last.2.contains(part), "{part:?} not in {:?}", last.2);
        }
    };
    assert_eq!(fmu.set_real("carBodyLoad", 30_000.0), OK);
    let speed = fmu.real("shaftSpeed");
    let outputs = fmu.real_outputs();
    assert_discarded(
        fmu.set_real("carBodyLoad", f64::NAN),
        &["carBodyLoad", "must be finite"],
    );
    assert_eq!(fmu.real("carBodyLoad"), 30_000.0);
    assert_discarded(
        fmu.set_real("carBodyLoad", -1.0),
        &["carBodyLoad", "must lie in"],
    );
    assert_eq!(fmu.real("carBodyLoad"), 30_000.0);
    assert_discarded(
        fmu.set_real("shaftSpeed", 1.0e6),
        &["shaftSpeed", "must be at most"],
    );
    assert_eq!(fmu.real("shaftSpeed"), speed);
    assert_discarded(
        fmu.set_real("frameDisplacement.z", f64::INFINITY),
        &["frameDisplacement.z"],
    );
    assert_eq!(fmu.real_outputs(), outputs, "nothing changed");
    // Still usable: steps, and accepts a valid value again.
    assert_eq!(fmu.step(0.0, 1e-4), OK, "{}", fmu.last_message());
    assert_eq!(fmu.set_real("carBodyLoad", 31_000.0), OK);
    assert_eq!(fmu.real("carBodyLoad"), 31_000.0);
    assert_discarded(fmu.set_real("carBodyLoad", f64::INFINITY), &["carBodyLoad"]);
    assert_eq!(fmu.real("carBodyLoad"), 31_000.0);
    assert_eq!(fmu.step(1e-4, 1e-4), OK, "{}", fmu.last_message());
}

#[test]
fn outputs_follow_inputs_without_a_step() {
    let fmu = Fmu::initialized();
    let before = fmu.real("frequency.shaft");
    assert_eq!(
        fmu.set_real("shaftSpeed", 2.0 * std::f64::consts::PI * 10.0),
        OK
    );
    let after = fmu.real("frequency.shaft");
    assert!(
        (before - 26.5).abs() < 1e-6 && (after - 10.0).abs() < 1e-12,
        "{before} {after}"
    );
}

#[test]
fn initialization_mode_builds_the_model_on_demand() {
    let fmu = Fmu::new();
    unsafe {
        assert_eq!(fmi2EnterInitializationMode(fmu.c), OK);
    }
    let load = fmu.real("staticWheelLoad");
    assert!((load - 29_975.0).abs() < 1.0, "{load}");
    assert_eq!(fmu.set_real("carBodyLoad", 31_250.0), OK);
    assert!((fmu.real("staticWheelLoad") - load - 10_000.0).abs() < 1e-6);
    assert_eq!(fmu.real("pitchDiameter"), 0.19);
}

#[test]
fn bad_parameter_is_refused_at_exit_initialization_naming_it() {
    let fmu = Fmu::new();
    unsafe {
        assert_eq!(fmi2EnterInitializationMode(fmu.c), OK);
        let initialization = fmu.get_state();
        assert_eq!(fmu.set_real("substepSize", 1e-4), OK);
        fmu.assert_refused(
            fmi2ExitInitializationMode(fmu.c),
            &["fmi2ExitInitializationMode", "substepSize", "0.0001"],
        );
        fmu.assert_in_error_state();
        assert_eq!(fmu.real("substepSize"), 1e-4, "readable in state Error");
        fmu.assert_refused(
            fmu.set_real("substepSize", 1e-6),
            &["illegal call sequence: fmi2SetReal not allowed in state Error"],
        );
        // Back to InitializationMode with the state saved there, fixed and retried.
        fmu.set_state(initialization);
        assert_eq!(fmu.set_real("substepSize", 1e-6), OK);
        assert_eq!(
            fmi2ExitInitializationMode(fmu.c),
            OK,
            "{}",
            fmu.last_message()
        );
        assert_eq!(fmu.step(0.0, 1e-4), OK, "{}", fmu.last_message());
        fmu.free_state(initialization);

        // Or through fmi2Reset.
        assert_eq!(fmi2Reset(fmu.c), OK);
        assert_eq!(fmi2EnterInitializationMode(fmu.c), OK);
        assert_eq!(fmu.set_real("substepSize", 1e-4), OK);
        fmu.assert_refused(fmi2ExitInitializationMode(fmu.c), &["substepSize"]);
        fmu.assert_in_error_state();
        fmu.reset_and_initialize();
        assert_eq!(fmu.step(0.0, 1e-4), OK, "{}", fmu.last_message());
    }
}

#[test]
fn do_step_refuses_bad_steps() {
    let fmu = Fmu::initialized();
    let start = fmu.get_state();
    for (time, h, reason) in [
        (0.0, 0.0, "communicationStepSize = 0 must be finite and > 0"),
        (
            0.0,
            -1e-4,
            "communicationStepSize = -0.0001 must be finite and > 0",
        ),
        (
            0.0,
            f64::NAN,
            "communicationStepSize = NaN must be finite and > 0",
        ),
        (
            0.0,
            f64::INFINITY,
            "communicationStepSize = inf must be finite and > 0",
        ),
        (
            1e-3,
            1e-4,
            "currentCommunicationPoint = 0.001 is not the current time 0",
        ),
        (
            f64::NAN,
            1e-4,
            "currentCommunicationPoint = NaN is not the current time 0",
        ),
        (0.0, 2.0, "passes stopTime = 1"),
    ] {
        fmu.assert_refused(fmu.step(time, h), &["fmi2DoStep", reason]);
        fmu.assert_in_error_state();
        fmu.set_state(start);
    }
    assert_eq!(fmu.step(0.0, 1e-4), OK, "usable again");
    assert_eq!(fmu.step(1e-4, 3e-4), OK, "variable step size");
    fmu.free_state(start);
}

#[test]
fn fmu_state_round_trip_continues_bit_identically() {
    let fmu = Fmu::initialized();
    let h = 1e-4;
    for k in 0..5 {
        assert_eq!(fmu.step(k as f64 * h, h), OK);
    }
    let state = fmu.get_state();
    let run = |from: usize| {
        (from..from + 5)
            .map(|k| {
                assert_eq!(fmu.step(k as f64 * h, h), OK, "{}", fmu.last_message());
                fmu.real_outputs()
            })
            .collect::<Vec<_>>()
    };
    let first = run(5);
    assert_eq!(unsafe { fmi2SetFMUstate(fmu.c, state) }, OK);
    assert_eq!(run(5), first);

    // Serialized, and restored into a different instance.
    let blob = fmu.serialize(state);
    let other = Fmu::new();
    let (status, restored) = other.deserialize(&blob);
    assert_eq!(status, OK, "{}", other.last_message());
    assert_eq!(unsafe { fmi2SetFMUstate(other.c, restored) }, OK);
    let second = (5..10)
        .map(|k| {
            assert_eq!(other.step(k as f64 * h, h), OK);
            other.real_outputs()
        })
        .collect::<Vec<_>>();
    assert_eq!(second, first);
    // The blob of the restored state is the same bytes.
    assert_eq!(other.serialize(restored), blob);
    // fmi2GetFMUstate into an existing state overwrites it.
    let mut reused = state;
    assert_eq!(unsafe { fmi2GetFMUstate(fmu.c, &mut reused) }, OK);
    assert_eq!(reused, state);
    fmu.free_state(state);
    other.free_state(restored);
}

#[test]
fn damaged_blobs_are_refused_and_the_instance_stays_usable() {
    let fmu = Fmu::initialized();
    assert_eq!(fmu.step(0.0, 1e-4), OK);
    let state = fmu.get_state();
    let blob = fmu.serialize(state);
    // What the instance gives at the saved state and one step later.
    let outputs = fmu.real_outputs();
    assert_eq!(fmu.step(1e-4, 1e-4), OK);
    let stepped = fmu.real_outputs();
    let mut cases: Vec<(String, Vec<u8>)> = vec![
        ("empty".into(), vec![]),
        ("truncated".into(), blob[..blob.len() - 1].to_vec()),
        ("header only".into(), blob[..12].to_vec()),
        (
            "foreign".into(),
            b"PK\x03\x04 definitely not a state".to_vec(),
        ),
    ];
    for position in [0, 9, 20, blob.len() / 2, blob.len() - 1] {
        let mut flipped = blob.clone();
        flipped[position] ^= 0x10;
        cases.push((format!("bit flipped at {position}"), flipped));
    }
    for (what, bytes) in cases {
        fmu.set_state(state);
        let (status, restored) = fmu.deserialize(&bytes);
        assert!(restored.is_null(), "{what}");
        let message = fmu.last_message();
        assert_eq!(status, ERROR, "{what}: {message}");
        assert!(
            message.contains("fmi2DeSerializeFMUstate"),
            "{what}: {message}"
        );
        fmu.assert_in_error_state();
        // The state saved before brings the instance back, as it was.
        fmu.set_state(state);
        assert_eq!(fmu.real_outputs(), outputs, "{what}");
        assert_eq!(fmu.step(1e-4, 1e-4), OK, "{what}: {}", fmu.last_message());
        assert_eq!(fmu.real_outputs(), stepped, "{what}");
    }
    let mut size = 0;
    fmu.assert_refused(
        unsafe { fmi2SerializedFMUstateSize(fmu.c, std::ptr::null_mut(), &mut size) },
        &["fmi2SerializedFMUstateSize", "NULL"],
    );
    fmu.assert_in_error_state();
    fmu.set_state(state);
    assert_eq!(fmu.step(1e-4, 1e-4), OK);
    assert_eq!(fmu.real_outputs(), stepped);
    fmu.free_state(state);
}

/// What a call in state Error must do (FMI 2.0 §4.2.4 and the refusal policy in
/// `src/fmi2/instance.rs`).
#[derive(Clone, Copy, Debug, PartialEq)]
enum InError {
    /// Accepted; the instance stays in state Error.
    Accepted,
    /// Accepted and brings the instance back (the case checks that it steps again).
    Recovers,
    /// Passes the state check but is refused with its own message (not supported).
    Unsupported,
    /// Refused: "illegal call sequence: fmi2X not allowed in state Error".
    Forbidden,
}

/// The value reference of the first Boolean variable.
fn first_boolean() -> u32 {
    VARIABLES
        .iter()
        .find(|v| v.value_type == ValueType::Boolean)
        .expect("a Boolean variable is declared")
        .value_reference
}

type ErrorStateCase = (
    &'static str,
    InError,
    fn(&Fmu, &mut Fmi2FmuState, &[u8]) -> Fmi2Status,
);

#[test]
fn error_state_accepts_only_get_terminate_reset_free_and_state_restore() {
    use InError::*;
    // Every function that takes an instance (fmi2FreeInstance: see the end).
    let cases: [ErrorStateCase; 30] = [
        ("fmi2SetDebugLogging", Accepted, |f, _, _| unsafe {
            fmi2SetDebugLogging(f.c, FMI2_TRUE, 0, std::ptr::null())
        }),
        ("fmi2SetupExperiment", Forbidden, |f, _, _| unsafe {
            fmi2SetupExperiment(f.c, FMI2_FALSE, 0.0, 0.0, FMI2_TRUE, 1.0)
        }),
        ("fmi2EnterInitializationMode", Forbidden, |f, _, _| unsafe {
            fmi2EnterInitializationMode(f.c)
        }),
        ("fmi2ExitInitializationMode", Forbidden, |f, _, _| unsafe {
            fmi2ExitInitializationMode(f.c)
        }),
        ("fmi2Terminate", Accepted, |f, _, _| unsafe {
            fmi2Terminate(f.c)
        }),
        ("fmi2Reset", Recovers, |f, _, _| {
            let status = unsafe { fmi2Reset(f.c) };
            assert_eq!(status, OK, "{}", f.last_message());
            f.initialize();
            assert_eq!(f.step(0.0, 1e-4), OK, "{}", f.last_message());
            status
        }),
        ("fmi2GetReal", Accepted, |f, _, _| {
            let mut value = f64::NAN;
            let status = unsafe { fmi2GetReal(f.c, &vr("shaftSpeed"), 1, &mut value) };
            assert_eq!(value, 166.504410640259);
            status
        }),
        ("fmi2GetInteger", Accepted, |f, _, _| {
            let mut value = 0;
            let status = unsafe { fmi2GetInteger(f.c, &vr("rollerCount"), 1, &mut value) };
            assert_eq!(value, 17);
            status
        }),
        ("fmi2GetBoolean", Accepted, |f, _, _| {
            let reference = first_boolean();
            let mut value = -1;
            let status = unsafe { fmi2GetBoolean(f.c, &reference, 1, &mut value) };
            assert!(value == FMI2_TRUE || value == FMI2_FALSE, "{value}");
            status
        }),
        // No String variable is declared: an empty get passes the state check only.
        ("fmi2GetString", Accepted, |f, _, _| unsafe {
            fmi2GetString(f.c, std::ptr::null(), 0, std::ptr::null_mut())
        }),
        ("fmi2SetReal", Forbidden, |f, _, _| {
            f.set_real("shaftSpeed", 10.0)
        }),
        ("fmi2SetInteger", Forbidden, |f, _, _| unsafe {
            fmi2SetInteger(f.c, &vr("rollerCount"), 1, &20)
        }),
        ("fmi2SetBoolean", Forbidden, |f, _, _| {
            let reference = first_boolean();
            unsafe { fmi2SetBoolean(f.c, &reference, 1, &FMI2_FALSE) }
        }),
        ("fmi2SetString", Forbidden, |f, _, _| unsafe {
            fmi2SetString(f.c, std::ptr::null(), 0, std::ptr::null())
        }),
        ("fmi2GetFMUstate", Forbidden, |f, _, _| {
            let mut state: Fmi2FmuState = std::ptr::null_mut();
            let status = unsafe { fmi2GetFMUstate(f.c, &mut state) };
            assert!(state.is_null(), "no state handed out");
            status
        }),
        ("fmi2SetFMUstate", Recovers, |f, saved, _| {
            let status = unsafe { fmi2SetFMUstate(f.c, *saved) };
            assert_eq!(status, OK, "{}", f.last_message());
            assert_eq!(f.step(1e-4, 1e-4), OK, "{}", f.last_message());
            status
        }),
        ("fmi2FreeFMUstate", Accepted, |f, saved, _| {
            let status = unsafe { fmi2FreeFMUstate(f.c, saved) };
            assert!(saved.is_null());
            status
        }),
        ("fmi2SerializedFMUstateSize", Accepted, |f, saved, blob| {
            let mut size = 0;
            let status = unsafe { fmi2SerializedFMUstateSize(f.c, *saved, &mut size) };
            assert_eq!(size, blob.len());
            status
        }),
        ("fmi2SerializeFMUstate", Accepted, |f, saved, blob| {
            let mut bytes = vec![0u8; blob.len()];
            let status = unsafe {
                fmi2SerializeFMUstate(f.c, *saved, bytes.as_mut_ptr().cast(), bytes.len())
            };
            assert_eq!(bytes, blob);
            status
        }),
        // A state deserialized in state Error is a state saved before: it restores.
        ("fmi2DeSerializeFMUstate", Recovers, |f, _, blob| {
            let (status, restored) = f.deserialize(blob);
            assert_eq!(status, OK, "{}", f.last_message());
            assert!(!restored.is_null());
            f.set_state(restored);
            assert_eq!(f.step(1e-4, 1e-4), OK, "{}", f.last_message());
            f.free_state(restored);
            status
        }),
        (
            "fmi2GetDirectionalDerivative",
            Unsupported,
            |f, _, _| unsafe {
                fmi2GetDirectionalDerivative(
                    f.c,
                    std::ptr::null(),
                    0,
                    std::ptr::null(),
                    0,
                    std::ptr::null(),
                    std::ptr::null_mut(),
                )
            },
        ),
        ("fmi2SetRealInputDerivatives", Forbidden, |f, _, _| unsafe {
            fmi2SetRealInputDerivatives(
                f.c,
                std::ptr::null(),
                0,
                std::ptr::null(),
                std::ptr::null(),
            )
        }),
        (
            "fmi2GetRealOutputDerivatives",
            Unsupported,
            |f, _, _| unsafe {
                fmi2GetRealOutputDerivatives(
                    f.c,
                    std::ptr::null(),
                    0,
                    std::ptr::null(),
                    std::ptr::null_mut(),
                )
            },
        ),
        ("fmi2DoStep", Forbidden, |f, _, _| f.step(1e-4, 1e-4)),
        ("fmi2CancelStep", Unsupported, |f, _, _| unsafe {
            fmi2CancelStep(f.c)
        }),
        ("fmi2GetStatus", Forbidden, |f, _, _| {
            let mut status = Fmi2Status::Ok;
            unsafe { fmi2GetStatus(f.c, FMI2_DO_STEP_STATUS, &mut status) }
        }),
        ("fmi2GetRealStatus", Forbidden, |f, _, _| {
            let mut time = f64::NAN;
            let status = unsafe { fmi2GetRealStatus(f.c, FMI2_LAST_SUCCESSFUL_TIME, &mut time) };
            assert!(time.is_nan(), "not written");
            status
        }),
        ("fmi2GetIntegerStatus", Forbidden, |f, _, _| {
            let mut value = 0;
            unsafe { fmi2GetIntegerStatus(f.c, FMI2_LAST_SUCCESSFUL_TIME, &mut value) }
        }),
        ("fmi2GetBooleanStatus", Forbidden, |f, _, _| {
            let mut value = -1;
            let status = unsafe { fmi2GetBooleanStatus(f.c, FMI2_TERMINATED, &mut value) };
            assert_eq!(value, -1, "not written");
            status
        }),
        ("fmi2GetStringStatus", Forbidden, |f, _, _| {
            let mut value: Fmi2String = std::ptr::null();
            unsafe { fmi2GetStringStatus(f.c, FMI2_PENDING_STATUS, &mut value) }
        }),
    ];
    let mut names: Vec<&str> = cases.iter().map(|c| c.0).collect();
    names.sort();
    names.dedup();
    assert_eq!(names.len(), cases.len(), "each function once");

    for (name, expected, call) in cases {
        // StepComplete at t = 1e-4 with a state saved there, then an Error.
        let fmu = Fmu::initialized();
        assert_eq!(fmu.step(0.0, 1e-4), OK);
        let mut saved = fmu.get_state();
        let blob = fmu.serialize(saved);
        let before = fmu.real_outputs();
        let mut value = 0.0;
        fmu.assert_refused(
            unsafe { fmi2GetReal(fmu.c, &77_777, 1, &mut value) },
            &["fmi2GetReal", "unknown value reference 77777"],
        );
        let logged = fmu.log().len();

        let status = call(&fmu, &mut saved, &blob);
        let new_lines: Vec<String> = fmu.log()[logged..].iter().map(|r| r.2.clone()).collect();
        let illegal = format!("illegal call sequence: {name} not allowed in state Error");
        match expected {
            Forbidden => {
                fmu.assert_refused(status, &[&illegal]);
                assert_eq!(new_lines.len(), 1, "{name}: {new_lines:?}");
            }
            Unsupported => fmu.assert_refused(status, &[name, "not supported"]),
            Accepted | Recovers => assert_eq!(status, OK, "{name}: {new_lines:?}"),
        }
        assert!(
            !new_lines
                .iter()
                .any(|m| m.contains("illegal call sequence") && expected != Forbidden),
            "{name} is accepted in state Error: {new_lines:?}"
        );
        if expected != Recovers {
            fmu.assert_in_error_state();
            // Nothing was changed by the call: the values are those before the Error.
            assert_eq!(fmu.real_outputs(), before, "{name}");
            // And a state saved before still brings the instance back.
            if !saved.is_null() {
                fmu.set_state(saved);
                assert_eq!(fmu.step(1e-4, 1e-4), OK, "{name}: {}", fmu.last_message());
            }
        }
        if !saved.is_null() {
            fmu.free_state(saved);
        }
        // fmi2FreeInstance of this instance (in state Error unless it recovered): on drop.
    }
}

#[test]
fn status_functions() {
    let fmu = Fmu::initialized();
    let mut terminated = FMI2_TRUE;
    assert_eq!(
        unsafe { fmi2GetBooleanStatus(fmu.c, FMI2_TERMINATED, &mut terminated) },
        OK
    );
    assert_eq!(terminated, FMI2_FALSE);
    let mut status = Fmi2Status::Ok;
    assert_eq!(
        unsafe { fmi2GetStatus(fmu.c, FMI2_DO_STEP_STATUS, &mut status) },
        ERROR
    );
}

#[cfg(feature = "panic-test")]
#[test]
fn a_panic_is_contained_and_poisons_the_instance() {
    use axle_box_bearing::fmi2::PANIC_TEST_ROLLER_COUNT;
    let fmu = Fmu::new();
    let status = unsafe { fmi2SetInteger(fmu.c, &vr("rollerCount"), 1, &PANIC_TEST_ROLLER_COUNT) };
    assert_eq!(status, ERROR);
    let message = fmu.last_message();
    assert!(
        message.contains("panic") && message.contains("fmi2SetInteger"),
        "{message}"
    );
    // Poisoned: only get, terminate, reset, free.
    assert_eq!(fmu.set_real("shaftSpeed", 1.0), ERROR);
    assert!(fmu.last_message().contains("state Error"));
    unsafe {
        assert_eq!(fmi2EnterInitializationMode(fmu.c), ERROR);
        assert_eq!(fmi2Reset(fmu.c), OK);
    }
    fmu.initialize();
    assert_eq!(fmu.step(0.0, 1e-4), OK);
}

/// The model's input ranges (its physics, `INPUT_RANGES`) are what the model description
/// declares as each input's `min` and `max` (`INPUT_LIMITS`, generated from the XML): every
/// input, and nothing else.
#[test]
fn input_ranges_are_the_declared_min_and_max() {
    use axle_box_bearing::fmi2::input_variable;
    use axle_box_bearing::interface::{INPUT_LIMITS, info_of};
    use axle_box_bearing::model::Input;
    assert_eq!(INPUT_LIMITS.len(), Input::ALL.len());
    for input in Input::ALL {
        let name = info_of(input_variable(input)).name;
        let declared = INPUT_LIMITS
            .iter()
            .find(|limit| limit.name == name)
            .unwrap_or_else(|| panic!("{name} is a declared input"));
        assert_eq!((declared.min, declared.max), input.range(), "{name}");
        assert_eq!(declared.unit, input.unit(), "{name}");
    }
}

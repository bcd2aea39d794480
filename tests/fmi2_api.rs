//! The FMI 2.0 API, called from Rust through the exported `extern "C"` functions of the rlib
//! (no dynamic loading). Run with `cargo test --release` (and `--features panic-test` for the
//! panic-containment test).
//!
//! The logger: FMI's `fmi2CallbackLogger` is C-variadic and Rust cannot define a variadic
//! function on stable. The FMU always calls it with the fixed format `"%s"` and exactly one
//! vararg (the message), so the test passes a non-variadic
//! `extern "C" fn(env, name, status, category, fmt, msg)` transmuted to the variadic pointer
//! type. On x86_64 SysV a variadic call passes that one pointer argument exactly where the
//! non-variadic callee reads it (the `%al` vector-register count is ignored by the callee).

use std::ffi::{CStr, CString, c_char, c_void};
use std::sync::Mutex;

use axle_box_bearing::fmi2::exports_unsafe::*;
use axle_box_bearing::fmi2::types::*;
use axle_box_bearing::interface::{Causality, GUID, VARIABLES, ValueType, lookup};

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
    // SAFETY: the FMU passes back the environment we gave it and NUL-terminated strings.
    unsafe {
        assert_eq!(CStr::from_ptr(format).to_str().unwrap(), "%s");
        let records = &*(environment as *const Records);
        records.lock().unwrap().push((
            status,
            CStr::from_ptr(category).to_string_lossy().into_owned(),
            CStr::from_ptr(message).to_string_lossy().into_owned(),
        ));
    }
}

fn logger() -> Fmi2CallbackLogger {
    type Plain = extern "C" fn(
        *mut c_void,
        *const c_char,
        Fmi2Status,
        *const c_char,
        *const c_char,
        *const c_char,
    );
    // SAFETY: see the module comment (one `%s` vararg, x86_64 SysV).
    unsafe { std::mem::transmute::<Plain, Fmi2CallbackLogger>(record) }
}

const OK: Fmi2Status = Fmi2Status::Ok;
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
        self.records.lock().unwrap().clone()
    }

    fn last_message(&self) -> String {
        self.log().last().map(|r| r.2.clone()).unwrap_or_default()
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

#[test]
fn generated_table_has_unique_value_references_and_names() {
    let mut references: Vec<u32> = VARIABLES.iter().map(|v| v.value_reference).collect();
    assert!(
        references.windows(2).all(|w| w[0] < w[1]),
        "sorted and unique"
    );
    references.dedup();
    assert_eq!(references.len(), VARIABLES.len());
    let mut names: Vec<&str> = VARIABLES.iter().map(|v| v.name).collect();
    names.sort();
    names.dedup();
    assert_eq!(names.len(), VARIABLES.len());
    for v in VARIABLES {
        assert_eq!(lookup(v.value_reference).map(|i| i.name), Some(v.name));
    }
    assert!(lookup(0).is_none() && lookup(999_999).is_none());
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
    for info in VARIABLES {
        let r = info.value_reference;
        let mut real = 0.0;
        let mut integer = 0;
        let mut boolean = 0;
        let mut string: Fmi2String = std::ptr::null();
        let statuses = unsafe {
            [
                (ValueType::Real, fmi2GetReal(fmu.c, &r, 1, &mut real)),
                (
                    ValueType::Integer,
                    fmi2GetInteger(fmu.c, &r, 1, &mut integer),
                ),
                (
                    ValueType::Boolean,
                    fmi2GetBoolean(fmu.c, &r, 1, &mut boolean),
                ),
                (ValueType::String, fmi2GetString(fmu.c, &r, 1, &mut string)),
            ]
        };
        for (value_type, status) in statuses {
            if value_type == info.value_type {
                assert_eq!(status, OK, "{}: {}", info.name, fmu.last_message());
            } else {
                assert_eq!(status, ERROR, "{} read as {value_type:?}", info.name);
                assert!(
                    fmu.last_message().contains(info.name),
                    "{}",
                    fmu.last_message()
                );
            }
        }
        if info.value_type == ValueType::Real {
            assert!(real.is_finite(), "{} = {real}", info.name);
        }
    }
    // Roller entries past rollerCount are 0.
    assert_eq!(fmu.real("roller[40].innerLoad"), 0.0);
}

#[test]
fn unknown_value_reference_is_an_error_naming_it() {
    let fmu = Fmu::initialized();
    let mut value = 0.0;
    assert_eq!(unsafe { fmi2GetReal(fmu.c, &77_777, 1, &mut value) }, ERROR);
    assert!(
        fmu.last_message().contains("77777"),
        "{}",
        fmu.last_message()
    );
    assert_eq!(unsafe { fmi2SetReal(fmu.c, &77_777, 1, &value) }, ERROR);
    assert!(fmu.last_message().contains("77777"));
    // NULL with length 0 is legal; NULL with length > 0 is an Error, not a crash.
    assert_eq!(
        unsafe { fmi2GetReal(fmu.c, std::ptr::null(), 0, std::ptr::null_mut()) },
        OK
    );
    assert_eq!(
        unsafe { fmi2GetReal(fmu.c, std::ptr::null(), 1, &mut value) },
        ERROR
    );
    assert_eq!(
        unsafe { fmi2DoStep(std::ptr::null_mut(), 0.0, 1e-4, FMI2_TRUE) },
        ERROR
    );
}

#[test]
fn lifecycle_and_illegal_call_sequence() {
    let fmu = Fmu::new();
    unsafe {
        assert_eq!(fmu.step(0.0, 1e-4), ERROR);
        assert!(
            fmu.last_message()
                .contains("illegal call sequence: fmi2DoStep not allowed in state Instantiated"),
            "{}",
            fmu.last_message()
        );
        assert_eq!(fmu.get_real("shaftSpeed").0, ERROR);
        assert!(fmu.last_message().contains("fmi2GetReal"));
        assert_eq!(fmi2ExitInitializationMode(fmu.c), ERROR);
        assert!(fmu.last_message().contains("fmi2ExitInitializationMode"));

        fmu.initialize();
        assert_eq!(fmi2EnterInitializationMode(fmu.c), ERROR);
        assert!(fmu.last_message().contains("state StepComplete"));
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
        assert_eq!(fmu.step(1e-3, 1e-4), ERROR);
        assert!(fmu.last_message().contains("state Terminated"));
        assert_eq!(fmu.get_real("shaftSpeed").0, OK);

        assert_eq!(fmi2Reset(fmu.c), OK);
        assert_eq!(fmu.get_real("shaftSpeed").0, ERROR, "Instantiated again");
        fmu.initialize();
        assert_eq!(fmu.step(0.0, 1e-4), OK, "time is back at the start");
        // Unsupported functions log and return Error.
        assert_eq!(fmi2CancelStep(fmu.c), ERROR);
        assert_eq!(
            fmi2GetRealOutputDerivatives(
                fmu.c,
                std::ptr::null(),
                0,
                std::ptr::null(),
                std::ptr::null_mut()
            ),
            ERROR
        );
        assert!(fmu.last_message().contains("fmi2GetRealOutputDerivatives"));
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
    assert_eq!(fmu.set_real("rollerMass", 0.5), ERROR);
    assert!(fmu.last_message().contains("rollerMass"));
    assert_eq!(fmu.real("rollerMass"), 0.2);
    let mut count = 0;
    assert_eq!(
        unsafe { fmi2SetInteger(fmu.c, &vr("rollerCount"), 1, &20) },
        ERROR
    );
    assert_eq!(
        unsafe { fmi2GetInteger(fmu.c, &vr("rollerCount"), 1, &mut count) },
        OK
    );
    assert_eq!(count, 17);
    // Calculated parameters and outputs are never settable.
    assert_eq!(fmu.set_real("staticWheelLoad", 1.0), ERROR);
    assert_eq!(fmu.set_real("wheelRailForce", 1.0), ERROR);
}

#[test]
fn invalid_input_is_refused_and_the_old_value_kept() {
    let fmu = Fmu::initialized();
    assert_eq!(fmu.set_real("carBodyLoad", 30_000.0), OK);
    assert_eq!(fmu.set_real("carBodyLoad", f64::NAN), ERROR);
    assert!(
        fmu.last_message().contains("carBodyLoad"),
        "{}",
        fmu.last_message()
    );
    assert_eq!(fmu.real("carBodyLoad"), 30_000.0);
    assert_eq!(fmu.set_real("shaftSpeed", 1.0e6), ERROR);
    assert!(fmu.last_message().contains("shaftSpeed"));
    assert_eq!(fmu.step(0.0, 1e-4), OK, "still usable");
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
        assert_eq!(fmu.set_real("substepSize", 1e-4), OK);
        assert_eq!(fmi2ExitInitializationMode(fmu.c), ERROR);
        let message = fmu.last_message();
        assert!(
            message.contains("substepSize") && message.contains("0.0001"),
            "{message}"
        );
        // Fixed and retried.
        assert_eq!(fmu.set_real("substepSize", 1e-6), OK);
        assert_eq!(fmi2ExitInitializationMode(fmu.c), OK);
    }
}

#[test]
fn do_step_refuses_bad_steps() {
    let fmu = Fmu::initialized();
    for (time, h) in [
        (0.0, 0.0),
        (0.0, -1e-4),
        (0.0, f64::NAN),
        (0.0, f64::INFINITY),
        (1e-3, 1e-4),
        (f64::NAN, 1e-4),
    ] {
        assert_eq!(fmu.step(time, h), ERROR, "t = {time}, h = {h}");
        assert!(fmu.last_message().contains("fmi2DoStep"));
    }
    assert_eq!(fmu.step(0.0, 2.0), ERROR, "past stopTime");
    assert!(fmu.last_message().contains("stopTime"));
    assert_eq!(fmu.step(0.0, 1e-4), OK, "still usable");
    assert_eq!(fmu.step(1e-4, 3e-4), OK, "variable step size");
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
        let (status, restored) = fmu.deserialize(&bytes);
        assert_eq!(status, ERROR, "{what}");
        assert!(restored.is_null(), "{what}");
        assert!(
            fmu.last_message().contains("fmi2DeSerializeFMUstate"),
            "{what}"
        );
    }
    assert_eq!(fmu.step(1e-4, 1e-4), OK, "still usable");
    let mut size = 0;
    assert_eq!(
        unsafe { fmi2SerializedFMUstateSize(fmu.c, std::ptr::null_mut(), &mut size) },
        ERROR
    );
    fmu.free_state(state);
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

#[test]
fn inputs_are_declared_with_their_causality() {
    for name in [
        "shaftSpeed",
        "carBodyLoad",
        "frameDisplacement.y",
        "frameVelocity.z",
    ] {
        assert_eq!(lookup(vr(name)).unwrap().causality, Causality::Input);
    }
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

//! The FMI 2.0 API, called from Rust through the exported `extern "C"` functions of the rlib
//! (no dynamic loading), with the driver every Rust FMI test shares (tests/common: `Fmu`, its
//! recording logger and `instantiate`). Run with `cargo test --release` (and `--features
//! panic-test` for the panic-containment test).
//!
//! Stricter than the common defaults where these tests rely on it: `initialize_strict`
//! (fmi2ExitInitializationMode exactly OK) and `assert_in_error_state_readable` (a get is still
//! accepted in state Error).

mod common;

use axle_box_bearing::fmi2::exports_unsafe::*;
use axle_box_bearing::fmi2::types::*;
use axle_box_bearing::interface::{GUID, VARIABLES, ValueType, lookup};
use common::{DISCARD, ERROR, Fmu, OK, instantiate, vr};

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
    let fmu = Fmu::initialized_strict();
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
    let fmu = Fmu::initialized_strict();
    let mut value = 0.0;
    fmu.assert_refused(
        unsafe { fmi2GetReal(fmu.c, &77_777, 1, &mut value) },
        &["fmi2GetReal", "unknown value reference 77777"],
    );
    fmu.assert_in_error_state_readable();

    fmu.reset_and_initialize();
    fmu.assert_refused(
        unsafe { fmi2SetReal(fmu.c, &77_777, 1, &value) },
        &["fmi2SetReal", "unknown value reference 77777"],
    );
    fmu.assert_in_error_state_readable();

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
    fmu.assert_in_error_state_readable();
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
        fmu.assert_in_error_state_readable();
        assert_eq!(fmi2Reset(fmu.c), OK);
        fmu.assert_refused(
            fmu.get_real("shaftSpeed").0,
            &["illegal call sequence: fmi2GetReal not allowed in state Instantiated"],
        );
        fmu.assert_in_error_state_readable();
        assert_eq!(fmi2Reset(fmu.c), OK);
        fmu.assert_refused(
            fmi2ExitInitializationMode(fmu.c),
            &["illegal call sequence: fmi2ExitInitializationMode not allowed in state Instantiated"],
        );
        fmu.assert_in_error_state_readable();
        assert_eq!(fmi2Reset(fmu.c), OK);

        fmu.initialize_strict();
        fmu.assert_refused(
            fmi2EnterInitializationMode(fmu.c),
            &["illegal call sequence: fmi2EnterInitializationMode not allowed in state StepComplete"],
        );
        fmu.assert_in_error_state_readable();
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
        fmu.assert_in_error_state_readable();

        assert_eq!(fmi2Reset(fmu.c), OK);
        fmu.assert_refused(fmu.get_real("shaftSpeed").0, &["state Instantiated"]);
        assert_eq!(fmi2Reset(fmu.c), OK);
        fmu.initialize_strict();
        assert_eq!(fmu.step(0.0, 1e-4), OK, "time is back at the start");
        // Unsupported functions log and return Error (and the instance enters state Error).
        fmu.assert_refused(fmi2CancelStep(fmu.c), &["fmi2CancelStep", "not supported"]);
        fmu.assert_in_error_state_readable();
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
        fmu.assert_in_error_state_readable();
        fmi2FreeInstance(std::ptr::null_mut());
    }
}

#[test]
fn reset_restores_start_values() {
    let fmu = Fmu::initialized_strict();
    assert_eq!(fmu.set_real("shaftSpeed", 10.0), OK);
    assert_eq!(unsafe { fmi2Reset(fmu.c) }, OK);
    fmu.initialize_strict();
    assert_eq!(fmu.real("shaftSpeed"), 166.504410640259);
}

#[test]
fn instantiate_refusals_return_null() {
    let (c, sink) = instantiate(Some("x"), FMI2_CO_SIMULATION, Some("{wrong}"), false, true);
    assert!(c.is_null());
    let log = sink.log();
    assert!(
        log.iter()
            .any(|r| r.status == ERROR && r.message.contains("{wrong}")),
        "{log:?}"
    );
    let (c, _) = instantiate(Some(""), FMI2_CO_SIMULATION, Some(GUID), false, true);
    assert!(c.is_null());
    let (c, _) = instantiate(None, FMI2_CO_SIMULATION, Some(GUID), false, true);
    assert!(c.is_null());
    let (c, _) = instantiate(Some("x"), FMI2_MODEL_EXCHANGE, Some(GUID), false, true);
    assert!(c.is_null());
    let (c, _) = instantiate(Some("x"), FMI2_CO_SIMULATION, Some(GUID), false, false);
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
    let fmu = Fmu::with("quiet", false, true);
    fmu.initialize_strict();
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
            .any(|r| r.category == "logEvents" && r.message.contains("fmi2Terminate"))
    );
    let bogus = [c"logNothing".as_ptr()];
    assert_eq!(
        unsafe { fmi2SetDebugLogging(fmu.c, FMI2_TRUE, 1, bogus.as_ptr()) },
        ERROR
    );
    assert!(fmu.last_message().contains("logNothing"));
    assert_eq!(fmu.log().last().unwrap().category, "logStatusError");
}

#[test]
fn fixed_parameter_after_initialization_is_refused_and_kept() {
    let fmu = Fmu::initialized_strict();
    let healthy = fmu.get_state();
    fmu.assert_refused(
        fmu.set_real("rollerMass", 0.5),
        &["fmi2SetReal", "rollerMass"],
    );
    fmu.assert_in_error_state_readable();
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
    fmu.assert_in_error_state_readable();
    assert_eq!(
        unsafe { fmi2GetInteger(fmu.c, &vr("rollerCount"), 1, &mut count) },
        OK
    );
    assert_eq!(count, 17);
    // Calculated parameters and outputs are never settable.
    for name in ["staticWheelLoad", "wheelRailForce"] {
        fmu.set_state(healthy);
        fmu.assert_refused(fmu.set_real(name, 1.0), &["fmi2SetReal", name]);
        fmu.assert_in_error_state_readable();
    }
    fmu.set_state(healthy);
    assert_eq!(fmu.step(0.0, 1e-4), OK, "{}", fmu.last_message());
    fmu.free_state(healthy);
}

#[test]
fn invalid_input_is_refused_and_the_old_value_kept() {
    let fmu = Fmu::initialized_strict();
    // A refused input is fmi2Discard, logged as such, naming the input and the rule; the old
    // value is kept, nothing else changes, and the instance is not in state Error.
    let assert_discarded = |status: Fmi2Status, parts: &[&str]| {
        let last = fmu.last();
        let message = last.as_ref().map_or("", |r| r.message.as_str());
        assert_eq!(status, DISCARD, "{message}");
        assert_eq!(
            last.as_ref().map(|r| (r.status, r.category.as_str())),
            Some((DISCARD, "logStatusDiscard")),
            "{message}"
        );
        for part in ["fmi2SetReal", "keeps its value"].iter().chain(parts) {
            assert!(message.contains(part), "{part:?} not in {message:?}");
        }
    };
    assert_eq!(fmu.set_real("carBodyLoad", 30_000.0), OK);
    let speed = fmu.real("shaftSpeed");
    let outputs = fmu.reals();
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
    assert_eq!(fmu.reals(), outputs, "nothing changed");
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
    let fmu = Fmu::initialized_strict();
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
        fmu.assert_in_error_state_readable();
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
        fmu.assert_in_error_state_readable();
        fmu.reset_and_initialize();
        assert_eq!(fmu.step(0.0, 1e-4), OK, "{}", fmu.last_message());
    }
}

#[test]
fn do_step_refuses_bad_steps() {
    let fmu = Fmu::initialized_strict();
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
        fmu.assert_in_error_state_readable();
        fmu.set_state(start);
    }
    assert_eq!(fmu.step(0.0, 1e-4), OK, "usable again");
    assert_eq!(fmu.step(1e-4, 3e-4), OK, "variable step size");
    fmu.free_state(start);
}

#[test]
fn fmu_state_round_trip_continues_bit_identically() {
    let fmu = Fmu::initialized_strict();
    let h = 1e-4;
    for k in 0..5 {
        assert_eq!(fmu.step(k as f64 * h, h), OK);
    }
    let state = fmu.get_state();
    let run = |from: usize| {
        (from..from + 5)
            .map(|k| {
                assert_eq!(fmu.step(k as f64 * h, h), OK, "{}", fmu.last_message());
                fmu.reals()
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
            other.reals()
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
    let fmu = Fmu::initialized_strict();
    assert_eq!(fmu.step(0.0, 1e-4), OK);
    let state = fmu.get_state();
    let blob = fmu.serialize(state);
    // What the instance gives at the saved state and one step later.
    let outputs = fmu.reals();
    assert_eq!(fmu.step(1e-4, 1e-4), OK);
    let stepped = fmu.reals();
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
        fmu.assert_in_error_state_readable();
        // The state saved before brings the instance back, as it was.
        fmu.set_state(state);
        assert_eq!(fmu.reals(), outputs, "{what}");
        assert_eq!(fmu.step(1e-4, 1e-4), OK, "{what}: {}", fmu.last_message());
        assert_eq!(fmu.reals(), stepped, "{what}");
    }
    let mut size = 0;
    fmu.assert_refused(
        unsafe { fmi2SerializedFMUstateSize(fmu.c, std::ptr::null_mut(), &mut size) },
        &["fmi2SerializedFMUstateSize", "NULL"],
    );
    fmu.assert_in_error_state_readable();
    fmu.set_state(state);
    assert_eq!(fmu.step(1e-4, 1e-4), OK);
    assert_eq!(fmu.reals(), stepped);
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
            f.initialize_strict();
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
        // An empty get passes the state check only.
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
        let fmu = Fmu::initialized_strict();
        assert_eq!(fmu.step(0.0, 1e-4), OK);
        let mut saved = fmu.get_state();
        let blob = fmu.serialize(saved);
        let before = fmu.reals();
        let mut value = 0.0;
        fmu.assert_refused(
            unsafe { fmi2GetReal(fmu.c, &77_777, 1, &mut value) },
            &["fmi2GetReal", "unknown value reference 77777"],
        );
        let logged = fmu.log().len();

        let status = call(&fmu, &mut saved, &blob);
        let new_lines = fmu.messages_since(logged);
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
            fmu.assert_in_error_state_readable();
            // Nothing was changed by the call: the values are those before the Error.
            assert_eq!(fmu.reals(), before, "{name}");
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
    let fmu = Fmu::initialized_strict();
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
    fmu.initialize_strict();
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

/// `track.file`, the String parameter: fmi2SetString copies the string (the host's buffer may
/// change afterwards), fmi2GetString returns it from memory the instance owns (valid after the
/// host's copy is gone, until the next fmi2GetString), and a NULL string is refused with
/// fmi2Error, naming its position and value reference, setting nothing of the call.
#[test]
fn the_string_parameter_is_copied_returned_and_null_is_refused() {
    let fmu = Fmu::new();
    fmu.setup(None);
    fmu.enter();
    let r = vr("track.file");
    let read = |fmu: &Fmu| {
        let mut value: Fmi2String = std::ptr::null();
        assert_eq!(unsafe { fmi2GetString(fmu.c, &r, 1, &mut value) }, OK);
        unsafe { std::ffi::CStr::from_ptr(value) }
            .to_str()
            .unwrap()
            .to_owned()
    };
    assert_eq!(read(&fmu), "");
    let mut buffer = b"/data/track.csv\0".to_vec();
    let pointer = buffer.as_ptr().cast::<std::ffi::c_char>();
    assert_eq!(unsafe { fmi2SetString(fmu.c, &r, 1, &pointer) }, OK);
    buffer[1] = b'X';
    drop(buffer);
    let mut first: Fmi2String = std::ptr::null();
    assert_eq!(unsafe { fmi2GetString(fmu.c, &r, 1, &mut first) }, OK);
    // Still readable after another call that is not fmi2GetString.
    assert_eq!(fmu.get_real("shaftSpeed").0, OK);
    assert_eq!(
        unsafe { std::ffi::CStr::from_ptr(first) }.to_str(),
        Ok("/data/track.csv")
    );
    let references = [r, r];
    let values = [c"/other.csv".as_ptr(), std::ptr::null()];
    fmu.assert_refused(
        unsafe { fmi2SetString(fmu.c, references.as_ptr(), 2, values.as_ptr()) },
        &[
            "fmi2SetString",
            "value[1]",
            &format!("value reference {r}"),
            "is NULL",
        ],
    );
    assert_eq!(read(&fmu), "/data/track.csv");
}

//! Cost snapshot: right-hand-side evaluations per `fmi2DoStep`, observed through the C ABI, so
//! that a cost regression (an extra RHS per substep, a substep too many, a retry) fails as a
//! diff of a small golden table.
//!
//! The evaluation count is not an FMI variable; it is read from the serialized FMU state
//! (`fmi2GetFMUstate` + `fmi2SerializeFMUstate`): the blob layout of `src/fmi2/fmu_state.rs`
//! (magic, version, GUID, payload length, postcard payload, FNV-1a), the payload decoded with a
//! mirror of `FmuState` whose `model` field is the public `ModelSnapshot`, and
//! `Model::restore(snapshot).rhs_evaluations()`. If `FmuState` changes, update `Mirror`.
//!
//! To re-make the golden table after an intended cost change: run
//! `COST_SNAPSHOT_PRINT=1 cargo test --release --test cost_snapshot -- --nocapture`, check the
//! printed table is what the change should give, and paste it over `GOLDEN`.

use std::ffi::{CString, c_char, c_void};

use axle_box_bearing::fmi2::exports_unsafe::*;
use axle_box_bearing::fmi2::types::*;
use axle_box_bearing::interface::{GUID, VARIABLES};
use axle_box_bearing::model::{Inputs, Model, ModelSnapshot, Parameters};
use serde::Deserialize;

/// (communication step [s], RHS evaluations of that doStep) at the default substep 1 µs, the
/// steps taken one after the other from t = 0. 4 evaluations per RK4 substep; a step that is
/// not a whole number of substeps ends with one shorter substep; within 1e-9 of a whole number
/// it is treated as whole.
const GOLDEN: &[(f64, u64)] = &[
    (1e-6, 4),
    (10e-6, 40),
    (100e-6, 400),
    (2.5e-6, 12),
    (0.4e-6, 4),
    (1e-6 * (1.0 + 1e-12), 4),
    (7.3e-6, 32),
    (1e-3, 4000),
];

extern "C" fn quiet(
    _environment: *mut c_void,
    _instance_name: *const c_char,
    _status: Fmi2Status,
    _category: *const c_char,
    _format: *const c_char,
    _message: *const c_char,
) {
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
    // SAFETY: the FMU calls the logger with format "%s" and one vararg; on x86_64 SysV a
    // non-variadic callee reads it where it was passed (see tests/fmi2_api.rs).
    unsafe { std::mem::transmute::<Plain, Fmi2CallbackLogger>(quiet) }
}

/// Mirror of `FmuState` (src/fmi2/fmu_state.rs) for postcard: the lifecycle enum is a varint
/// variant index, read here as a u32.
#[derive(Deserialize)]
#[allow(dead_code)]
struct Mirror {
    lifecycle: u32,
    time: f64,
    start_time: f64,
    stop_time: Option<f64>,
    terminated: bool,
    parameters: Parameters,
    inputs: Inputs,
    model: Option<ModelSnapshot>,
}

struct Fmu {
    c: Fmi2Component,
    time: f64,
}

impl Fmu {
    fn new() -> Fmu {
        let callbacks = Fmi2CallbackFunctions {
            logger: Some(logger()),
            allocate_memory: None,
            free_memory: None,
            step_finished: None,
            component_environment: std::ptr::null_mut(),
        };
        let name = CString::new("cost").unwrap();
        let guid = CString::new(GUID).unwrap();
        // SAFETY: valid strings and callbacks for the duration of the call.
        let c = unsafe {
            fmi2Instantiate(
                name.as_ptr(),
                FMI2_CO_SIMULATION,
                guid.as_ptr(),
                c"file:///tmp/resources".as_ptr(),
                &callbacks,
                FMI2_FALSE,
                FMI2_FALSE,
            )
        };
        assert!(!c.is_null());
        // SAFETY: `c` is live.
        unsafe {
            assert_eq!(
                fmi2SetupExperiment(c, FMI2_FALSE, 0.0, 0.0, FMI2_FALSE, 0.0),
                Fmi2Status::Ok
            );
            assert_eq!(fmi2EnterInitializationMode(c), Fmi2Status::Ok);
            assert_eq!(fmi2ExitInitializationMode(c), Fmi2Status::Ok);
        }
        Fmu { c, time: 0.0 }
    }

    fn do_step(&mut self, h: f64) {
        // SAFETY: `c` is live.
        assert_eq!(
            unsafe { fmi2DoStep(self.c, self.time, h, FMI2_TRUE) },
            Fmi2Status::Ok
        );
        self.time += h;
    }

    /// Reads a few outputs as a master would (must not change the count).
    fn read_outputs(&self) {
        let vrs: Vec<u32> = ["outerRing.acceleration.z", "wheelRailForce"]
            .iter()
            .map(|n| {
                VARIABLES
                    .iter()
                    .find(|v| v.name == *n)
                    .unwrap()
                    .value_reference
            })
            .collect();
        let mut out = [0.0; 2];
        // SAFETY: equal lengths, `c` live.
        let status = unsafe { fmi2GetReal(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        assert_eq!(status, Fmi2Status::Ok);
    }

    /// RHS evaluations since initialization, through the serialized FMU state.
    fn rhs_evaluations(&self) -> u64 {
        let mut state: Fmi2FmuState = std::ptr::null_mut();
        let mut size = 0usize;
        // SAFETY: `c` live; `state` and `size` are valid out-pointers; the buffer holds `size`.
        let blob = unsafe {
            assert_eq!(fmi2GetFMUstate(self.c, &mut state), Fmi2Status::Ok);
            assert_eq!(
                fmi2SerializedFMUstateSize(self.c, state, &mut size),
                Fmi2Status::Ok
            );
            let mut blob = vec![0u8; size];
            assert_eq!(
                fmi2SerializeFMUstate(self.c, state, blob.as_mut_ptr().cast(), size),
                Fmi2Status::Ok
            );
            assert_eq!(fmi2FreeFMUstate(self.c, &mut state), Fmi2Status::Ok);
            blob
        };
        assert_eq!(&blob[..8], b"ABBFMUS\0");
        let guid_len = u32::from_le_bytes(blob[12..16].try_into().unwrap()) as usize;
        let at = 16 + guid_len;
        let payload_len = u64::from_le_bytes(blob[at..at + 8].try_into().unwrap()) as usize;
        let payload = &blob[at + 8..at + 8 + payload_len];
        let mirror: Mirror = postcard::from_bytes(payload).expect("FmuState mirror matches");
        let snapshot = mirror.model.expect("model built at initialization");
        Model::restore(snapshot)
            .expect("snapshot restores")
            .rhs_evaluations()
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        // SAFETY: live, freed once.
        unsafe { fmi2FreeInstance(self.c) };
    }
}

#[test]
fn rhs_evaluations_per_do_step_match_the_golden_table() {
    let mut fmu = Fmu::new();
    let mut model = Model::new(Parameters::default(), Inputs::default()).unwrap();
    assert_eq!(fmu.rhs_evaluations(), 0, "initialization counts no RHS");
    let mut measured = Vec::new();
    for &(step, _) in GOLDEN {
        let before = fmu.rhs_evaluations();
        fmu.do_step(step);
        fmu.read_outputs();
        let cost = fmu.rhs_evaluations() - before;
        // The model API counts the same.
        let direct_before = model.rhs_evaluations();
        model.advance(step).unwrap();
        assert_eq!(
            model.rhs_evaluations() - direct_before,
            cost,
            "step {step:e}"
        );
        measured.push((step, cost));
    }
    if std::env::var_os("COST_SNAPSHOT_PRINT").is_some() {
        println!("const GOLDEN: &[(f64, u64)] = &[");
        for (step, cost) in &measured {
            println!("    ({step:e}, {cost}),");
        }
        println!("];");
    }
    let expected: Vec<(f64, u64)> = GOLDEN.to_vec();
    assert_eq!(measured, expected, "RHS evaluations per doStep changed");
}

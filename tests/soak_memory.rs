//! Hardening, part 4 (its own test binary, so no other test shares the process): 10 000
//! instantiate → initialize → 10 steps → free cycles (substeps of 1e-5 s, steps of 1e-4 s),
//! each with an FMU state got, serialized, deserialized and freed, and an Error and a Reset;
//! the resident set size after a warm-up of 100 cycles stays flat within 2 MB.

mod common;

use axle_box_bearing::fmi2::exports_unsafe::*;
use common::*;

const WARM_UP: usize = 100;
const CYCLES: usize = 10_000;
const TOLERANCE: u64 = 2 << 20;

fn cycle(k: usize) {
    // Logging off and the records not kept: the test's own log must not grow.
    let fmu = Fmu::with("soak", false, false);
    fmu.setup(Some(1.0));
    fmu.enter();
    assert_eq!(fmu.set_real("substepSize", 1e-5), OK);
    fmu.exit();
    let h = 1e-4;
    for n in 0..10 {
        assert_eq!(fmu.step(n as f64 * h, h), OK);
    }
    let state = fmu.get_state();
    let blob = fmu.serialize(state);
    let (status, copy) = fmu.deserialize(&blob);
    assert_eq!(status, OK);
    fmu.free_state(copy);
    if k.is_multiple_of(2) {
        // An Error (logged: the message is built and passed to the logger), then fmi2Reset.
        let mut x = 0.0;
        assert_eq!(unsafe { fmi2GetReal(fmu.c, &999_999, 1, &mut x) }, ERROR);
        assert_eq!(unsafe { fmi2Reset(fmu.c) }, OK);
    } else {
        assert_eq!(unsafe { fmi2Terminate(fmu.c) }, OK);
    }
    fmu.free_state(state);
}

#[test]
fn resident_memory_is_flat_over_many_lifecycles() {
    for k in 0..WARM_UP {
        cycle(k);
    }
    let after_warm_up = resident_bytes();
    let mut peak = after_warm_up;
    for k in 0..CYCLES {
        cycle(k);
        if k.is_multiple_of(500) {
            peak = peak.max(resident_bytes());
        }
    }
    let end = resident_bytes();
    peak = peak.max(end);
    let mib = |b: u64| b as f64 / (1u64 << 20) as f64;
    println!(
        "{CYCLES} cycles after {WARM_UP} warm-up: RSS {:.2} MiB -> {:.2} MiB (peak {:.2} MiB, \
         growth {:+.3} MiB)",
        mib(after_warm_up),
        mib(end),
        mib(peak),
        mib(end) - mib(after_warm_up)
    );
    assert!(
        peak <= after_warm_up + TOLERANCE,
        "RSS grew from {after_warm_up} to {peak} bytes"
    );
}

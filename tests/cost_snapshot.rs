//! Cost snapshot: right-hand-side evaluations per `fmi2DoStep`, observed through the C ABI, so
//! that a cost regression (an extra RHS per substep, a substep too many, a retry) fails as a
//! diff of a small golden table.
//!
//! The evaluation count is not an FMI variable; it is read from the serialized FMU state
//! (`fmi2GetFMUstate` + `fmi2SerializeFMUstate`), decoded by the crate's own
//! `fmi2::fmu_state::deserialize` (so no copy of the blob's layout lives here), and
//! `Model::restore(parameters, snapshot).rhs_evaluations()`.
//!
//! To re-make the golden table after an intended cost change: run
//! `COST_SNAPSHOT_PRINT=1 cargo test --release --test cost_snapshot -- --nocapture`, check the
//! printed table is what the change should give, and paste it over `GOLDEN`.

mod common;

use axle_box_bearing::fmi2::fmu_state;
use axle_box_bearing::model::{Inputs, Model, Parameters};

use common::{Fmu, OK};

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

/// RHS evaluations since initialization, through the serialized FMU state.
fn rhs_evaluations(fmu: &Fmu) -> u64 {
    let state = fmu.get_state();
    let blob = fmu.serialize(state);
    fmu.free_state(state);
    let state = fmu_state::deserialize(&blob).expect("the FMU's own blob decodes");
    let snapshot = state.model.expect("model built at initialization");
    Model::restore(state.parameters, snapshot)
        .expect("snapshot restores")
        .rhs_evaluations()
}

#[test]
fn rhs_evaluations_per_do_step_match_the_golden_table() {
    let fmu = Fmu::with("cost", false, false);
    fmu.initialize();
    let mut model = Model::new(Parameters::default(), Inputs::default()).unwrap();
    assert_eq!(rhs_evaluations(&fmu), 0, "initialization counts no RHS");
    let mut measured = Vec::new();
    let mut time = 0.0;
    for &(step, _) in GOLDEN {
        let before = rhs_evaluations(&fmu);
        assert_eq!(fmu.step(time, step), OK, "{}", fmu.last_message());
        time += step;
        // Reading outputs as a master would must not change the count.
        fmu.real("outerRing.acceleration.z");
        fmu.real("wheelRailForce");
        let cost = rhs_evaluations(&fmu) - before;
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

"""Two independent co-simulation engines must see the same FMU.

fmpy computes communication points in floating point (start + n h); libcosim counts integer
nanoseconds and converts. A correct FMU takes either as the same point, so the results must agree
to round-off. Differences here mean the FMU depends on how the importer spells time (accumulated
time, substep count from a floating-point division, ...), or on call order.
"""

from __future__ import annotations

import numpy as np

STEPS = 200
RELATIVE_TOLERANCE = 1e-9
COMPARED = [
    "outerRing.acceleration.z",
    "outerRing.displacement.z",
    "outerRing.velocity.z",
    "innerRing.displacement.z",
    "wheelRailForce",
    "supportForce.z",
    "cageSpeed",
]


def simulate_with_fmpy(fmu_path, start, step):
    from fmpy import simulate_fmu

    result = simulate_fmu(
        str(fmu_path),
        start_time=start,
        stop_time=start + STEPS * step,
        output_interval=step,
        output=COMPARED,
        validate=False,  # validation has its own test (test_package.py)
    )
    return result["time"], {name: result[name] for name in COMPARED}


def simulate_with_libcosim(fmu_path, step, value_references):
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave

    log_output_level(CosimLogLevel.WARNING)  # libcosim's debug chatter would bury a failure
    step_ns = round(step * 1e9)
    assert step_ns * 1e-9 == step or abs(step_ns * 1e-9 - step) < 1e-12 * step
    execution = CosimExecution.from_step_size(step_size=step_ns)
    slave = CosimLocalSlave(fmu_path=str(fmu_path), instance_name="bearing")
    index = execution.add_local_slave(local_slave=slave)
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer=observer)

    rows = []
    for _ in range(STEPS):
        assert execution.step(step_count=1), "libcosim step failed"
        rows.append(observer.last_real_values(slave_index=index, variable_references=value_references))
    assert execution.status().current_time == STEPS * step_ns
    return np.array(rows).T


def test_fmpy_and_libcosim_agree_on_the_default_experiment(fmu_path, model_description):
    experiment = model_description.defaultExperiment
    start = float(experiment.startTime or 0.0)
    step = float(experiment.stepSize)
    assert start == 0.0, "libcosim executions start at t = 0"
    by_name = {v.name: v for v in model_description.modelVariables}
    value_references = [by_name[name].valueReference for name in COMPARED]

    times, fmpy_values = simulate_with_fmpy(fmu_path, start, step)
    assert len(times) == STEPS + 1
    np.testing.assert_allclose(times[1:], start + step * np.arange(1, STEPS + 1), rtol=1e-12)
    libcosim_values = simulate_with_libcosim(fmu_path, step, value_references)

    report = []
    for name, theirs in zip(COMPARED, libcosim_values):
        ours = fmpy_values[name][1:]  # fmpy also records t = start; libcosim from the first step
        assert np.all(np.isfinite(ours)) and np.all(np.isfinite(theirs)), name
        # Relative to the signal's own size, so a signal crossing zero is not held to 1e-9 of 0.
        scale = max(np.max(np.abs(ours)), np.max(np.abs(theirs)))
        difference = np.max(np.abs(ours - theirs))
        if difference > RELATIVE_TOLERANCE * scale:
            step_index = int(np.argmax(np.abs(ours - theirs)))
            report.append(
                f"{name}: max |fmpy - libcosim| = {difference:.3g} (scale {scale:.3g}) "
                f"first worst at step {step_index + 1}: {ours[step_index]!r} vs {theirs[step_index]!r}"
            )
    assert not report, "\n".join(report)

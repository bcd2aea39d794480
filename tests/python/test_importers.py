"""Two independent co-simulation engines must see the same FMU.

fmpy computes communication points in floating point (start + n h); libcosim counts integer
nanoseconds and converts. A correct FMU takes either as the same point, so the results must agree
to round-off. Differences here mean the FMU depends on how the importer spells time (accumulated
time, substep count from a floating-point division, ...), or on call order.
"""

from __future__ import annotations

import numpy as np
import pytest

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


# Every option from engines that cannot set Enumerations (libcosim, Ecos): each Enumeration
# parameter has an Integer twin (`<name>AsInteger`), the same setting. Each case sets the twin
# and an input, and reads what the option changes; the damping law is compared with fmpy's run
# that sets the Enumeration itself.
OPTION_STEPS, OPTION_STEP = 20, 1e-4
OPTION_CASES = {
    "external track": ({"track.sourceAsInteger": 4}, {"trackIrregularity": 2.5e-5}),
    "external wheel-rail force": ({"wheelRail.modeAsInteger": 2}, {"wheelRailForce.input": 31_000.0}),
    "damping-ratio law": ({"contactDampingModelAsInteger": 2}, {}),
}
OPTION_OUTPUTS = ("trackIrregularityAtWheel", "wheelRailForce", "outerRing.acceleration.z")


def options_with_fmpy(fmu_path, integers, reals):
    from fmpy import simulate_fmu

    r = simulate_fmu(str(fmu_path), stop_time=OPTION_STEPS * OPTION_STEP,
                     output_interval=OPTION_STEP, start_values={**integers, **reals},
                     output=list(OPTION_OUTPUTS), validate=False)
    return {name: float(r[name][-1]) for name in OPTION_OUTPUTS}


def options_with_libcosim(fmu_path, model_description, integers, reals):
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave

    log_output_level(CosimLogLevel.WARNING)
    vr = {v.name: v.valueReference for v in model_description.modelVariables}
    execution = CosimExecution.from_step_size(step_size=round(OPTION_STEP * 1e9))
    index = execution.add_local_slave(CosimLocalSlave(fmu_path=str(fmu_path), instance_name="bearing"))
    for name, value in integers.items():
        assert execution.integer_initial_value(index, vr[name], value), name
    for name, value in reals.items():
        assert execution.real_initial_value(index, vr[name], value), name
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer=observer)
    assert execution.step(step_count=OPTION_STEPS)
    values = observer.last_real_values(slave_index=index,
                                       variable_references=[vr[n] for n in OPTION_OUTPUTS])
    return dict(zip(OPTION_OUTPUTS, values))


def options_with_ecos(fmu_path, integers, reals):
    from ecospy import EcosSimulation, EcosSimulationStructure

    structure = EcosSimulationStructure()
    structure.add_model("bearing", str(fmu_path))
    structure.add_parameter_set("options", {f"bearing::{k}": v for k, v in {**integers, **reals}.items()})
    with EcosSimulation(structure=structure, step_size=OPTION_STEP) as simulation:
        simulation.init(parameter_set="options")
        simulation.step(OPTION_STEPS)
        values = {n: simulation.get_real(f"bearing::{n}") for n in OPTION_OUTPUTS}
        integer_values = {n: simulation.get_integer(f"bearing::{n}") for n in integers}
        simulation.terminate()
    assert integer_values == integers, integer_values
    return values


def check_option_took_effect(case, got, default, reference):
    """`got`: the engine's run with the Integer twin; `default`: fmpy without the option;
    `reference`: fmpy setting the Enumeration itself."""
    print(case, got)
    if case == "external track":
        assert got["trackIrregularityAtWheel"] == 2.5e-5
        assert default["trackIrregularityAtWheel"] == 0.0
    elif case == "external wheel-rail force":
        assert got["wheelRailForce"] == 31_000.0
        assert default["wheelRailForce"] != 31_000.0
    else:
        assert got["outerRing.acceleration.z"] != default["outerRing.acceleration.z"]
    for name in OPTION_OUTPUTS:
        assert got[name] == pytest.approx(reference[name], rel=RELATIVE_TOLERANCE, abs=1e-12), name


def enumeration_of(integers):
    return {name.replace("AsInteger", ""): value for name, value in integers.items()}


@pytest.mark.parametrize("case", list(OPTION_CASES))
def test_every_option_is_settable_from_libcosim(fmu_path, model_description, case):
    integers, reals = OPTION_CASES[case]
    default = options_with_fmpy(fmu_path, {}, {})
    reference = options_with_fmpy(fmu_path, enumeration_of(integers), reals)
    got = options_with_libcosim(fmu_path, model_description, integers, reals)
    check_option_took_effect(case, got, default, reference)


@pytest.mark.parametrize("case", list(OPTION_CASES))
def test_every_option_is_settable_from_ecos(fmu_path, case):
    integers, reals = OPTION_CASES[case]
    default = options_with_fmpy(fmu_path, {}, {})
    reference = options_with_fmpy(fmu_path, enumeration_of(integers), reals)
    got = options_with_ecos(fmu_path, integers, reals)
    check_option_took_effect(case, got, default, reference)

"""The FMI 2.0 lifecycle through fmpy's low-level FMU2Slave: refusal of a foreign GUID, refusal
of an illegal call sequence (with a log line saying why), and FMU state round trips — in the same
process and through a serialized blob read by another process. State comparisons are bit for bit.
"""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import fmi2Error, fmi2True
from fmu_driver import LogCapture, as_hex, initialize, open_slave, real_outputs, run_steps

WARM_UP_STEPS = 20
COMPARED_STEPS = 20
HELPER = Path(__file__).resolve().parent / "state_continuation.py"


def test_a_foreign_guid_is_refused_and_logged(unzipdir, model_description):
    log = LogCapture()
    with pytest.raises(Exception, match="Failed to instantiate"):
        open_slave(unzipdir, model_description, guid="{00000000-0000-0000-0000-000000000000}", log=log)
    assert any("guid" in message.lower() for message in log.messages()), log.records


def test_do_step_before_initialization_is_an_error_naming_function_and_state(
    unzipdir, model_description
):
    log = LogCapture()
    slave = open_slave(unzipdir, model_description, log=log)
    try:
        with pytest.raises(FMICallException) as raised:
            slave.fmi2DoStep(slave.component, 0.0, 1e-4, fmi2True)
        assert raised.value.status == fmi2Error
        lines = [m for status, _, m in log.records if "fmi2DoStep" in m]
        assert lines, f"no log line names fmi2DoStep: {log.records}"
        assert any("instantiated" in line.lower() for line in lines), lines
        assert not any(m.startswith("<unformatted") for m in log.messages()), log.records
        # The refusal put the instance in state Error: a second fmi2DoStep is refused naming
        # that state, a get is still accepted, and fmi2Reset brings the instance back.
        with pytest.raises(FMICallException) as raised:
            slave.fmi2DoStep(slave.component, 0.0, 1e-4, fmi2True)
        assert raised.value.status == fmi2Error
        assert "fmi2DoStep not allowed in state Error" in log.messages()[-1], log.records
        speed = next(v for v in model_description.modelVariables if v.name == "shaftSpeed")
        assert slave.getReal([speed.valueReference]) == [float(speed.start)]
        slave.reset()
        initialize(slave)
        slave.doStep(currentCommunicationPoint=0.0, communicationStepSize=1e-4)
    finally:
        slave.freeInstance()


def test_get_state_step_set_state_step_repeats_bit_identically(unzipdir, model_description):
    _, vrs = real_outputs(model_description)
    slave = open_slave(unzipdir, model_description)
    try:
        initialize(slave)
        run_steps(slave, vrs, 0, WARM_UP_STEPS)
        state = slave.getFMUstate()
        first = run_steps(slave, vrs, WARM_UP_STEPS, COMPARED_STEPS)
        slave.setFMUstate(state)
        second = run_steps(slave, vrs, WARM_UP_STEPS, COMPARED_STEPS)
        slave.freeFMUstate(state)
        assert as_hex(first) == as_hex(second)
    finally:
        slave.terminate()
        slave.freeInstance()


def test_serialized_state_continues_bit_identically_in_a_new_process(
    unzipdir, model_description, tmp_path
):
    _, vrs = real_outputs(model_description)
    slave = open_slave(unzipdir, model_description)
    try:
        initialize(slave)
        run_steps(slave, vrs, 0, WARM_UP_STEPS)
        state = slave.getFMUstate()
        blob = slave.serializeFMUstate(state)
        slave.freeFMUstate(state)
        expected = as_hex(run_steps(slave, vrs, WARM_UP_STEPS, COMPARED_STEPS))
    finally:
        slave.terminate()
        slave.freeInstance()

    state_file = tmp_path / "state.bin"
    state_file.write_bytes(blob)
    completed = subprocess.run(
        [sys.executable, str(HELPER), str(unzipdir), str(state_file), str(WARM_UP_STEPS), str(COMPARED_STEPS)],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert completed.returncode == 0, completed.stderr
    assert completed.stdout.split("\n")[:COMPARED_STEPS] == expected


def test_refusals_and_warnings_reach_the_logger_with_logging_off(unzipdir, model_description):
    """fmpy's default, loggingOn = false: no events, but a refused NaN input (Discard), the
    wheel-loss notice (with fmi2OK: the physics working) and a refused parameter (Error) each
    reach the logger callback naming the variable, and a call in state Error repeats the
    cause."""
    from fmpy.fmi2 import fmi2Discard, fmi2OK

    log = LogCapture()
    slave = open_slave(unzipdir, model_description, log=log, logging_on=False)
    vr = {v.name: v.valueReference for v in model_description.modelVariables}
    try:
        slave.setupExperiment(startTime=0.0)
        slave.enterInitializationMode()
        slave.setInteger([vr["track.source"]], [4])  # external
        slave.exitInitializationMode()
        assert log.records == [], log.records
        with pytest.raises(FMICallException):
            slave.setReal([vr["shaftSpeed"]], [float("nan")])
        status, _, message = log.records[-1]
        assert status == fmi2Discard and "shaftSpeed" in message, log.records
        slave.doStep(currentCommunicationPoint=0.0, communicationStepSize=1e-4)
        slave.setReal([vr["trackIrregularity"]], [-1e-3])
        assert slave.fmi2DoStep(slave.component, 1e-4, 1e-4, fmi2True) == fmi2OK
        status, _, message = log.records[-1]
        assert status == fmi2OK and "lost contact" in message, log.records
        with pytest.raises(FMICallException):
            slave.setReal([vr["rollerMass"]], [0.5])
        status, _, cause = log.records[-1]
        assert status == fmi2Error and "rollerMass" in cause
        with pytest.raises(FMICallException):
            slave.doStep(currentCommunicationPoint=2e-4, communicationStepSize=1e-4)
        status, _, message = log.records[-1]
        assert status == fmi2Error and "state Error" in message and cause in message, message
    finally:
        slave.freeInstance()
        slave.freeLibrary()

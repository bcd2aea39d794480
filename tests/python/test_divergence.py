"""A diverging run is caught, undone and reported, never returned as data (docs/fmi.md: Refusals).

The divergence is forced with an extreme but accepted input: the frame under the rigid Table 1
support (2.5e9 N/m) jumps by 100 mm, the largest accepted value, which throws the housing
against the rollers with ~2.5e8 N. (At 50 mm, whether the step diverged or only lost the wheel
contact depended on the rounding of the kernels.)
"""

from __future__ import annotations

import math
import re

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import fmi2Discard, fmi2LastSuccessfulTime, fmi2Terminated

from fmu_driver import STEP, LogCapture, initialize, open_slave, real_outputs

JUMP_AT = 5e-3


def test_diverging_step_is_discarded_with_the_last_good_state(unzipdir, model_description):
    log = LogCapture()
    slave = open_slave(unzipdir, model_description, log=log)
    names, vrs = real_outputs(model_description)
    frame_z = next(v.valueReference for v in model_description.modelVariables
                   if v.name == "frameDisplacement.z")
    try:
        initialize(slave)
        steps = round(JUMP_AT / STEP)
        for n in range(steps):
            slave.doStep(currentCommunicationPoint=n * STEP, communicationStepSize=STEP)
        before = slave.getReal(vrs)
        slave.setReal([frame_z], [0.1])
        with pytest.raises(FMICallException) as failure:
            slave.doStep(currentCommunicationPoint=steps * STEP, communicationStepSize=1e-3)
        assert failure.value.status == fmi2Discard
        assert slave.getBooleanStatus(fmi2Terminated)
        assert slave.getRealStatus(fmi2LastSuccessfulTime) == pytest.approx(JUMP_AT, abs=1e-12)
        after = slave.getReal(vrs)
        assert all(math.isfinite(v) for v in after)
        # The state of the last good time is kept; only outputs that feed through from the new
        # frame input (support force, outer-ring acceleration) may differ.
        feedthrough = {"supportForce.z", "outerRing.acceleration.z", "outerRing.acceleration.y",
                       "supportForce.y"}
        for name, a, b in zip(names, before, after):
            if name not in feedthrough:
                assert a == b, name
        discards = [m for s, _, m in log.records if s == fmi2Discard]
        assert any("fmi2DoStep" in m and "diverged" in m for m in discards), discards
        # The message gives the absolute time of the failure, inside the refused step.
        times = [float(t) for m in discards for t in re.findall(r"diverged at t = ([0-9.e+-]+) s", m)]
        assert times and all(JUMP_AT < t <= JUMP_AT + 1e-3 for t in times), discards
        # Stepping on is refused; terminate is allowed.
        with pytest.raises(FMICallException):
            slave.doStep(currentCommunicationPoint=JUMP_AT, communicationStepSize=STEP)
        slave.terminate()
    finally:
        slave.freeInstance()
        slave.freeLibrary()


def test_simulate_fmu_returns_the_results_up_to_the_divergence(fmu_path):
    signal = np.array([(0.0, 0.0), (JUMP_AT, 0.0), (JUMP_AT + 1e-9, 0.1), (1.0, 0.1)],
                      dtype=[("time", np.float64), ("frameDisplacement.z", np.float64)])
    result = simulate_fmu(str(fmu_path), stop_time=0.02, step_size=STEP, output_interval=STEP,
                          input=signal, output=["outerRing.acceleration.z", "wheelRailForce"])
    t = result["time"]
    print(f"simulate_fmu stopped at t = {t[-1]} s")
    assert JUMP_AT - 1e-12 <= t[-1] < 0.02
    assert np.all(np.isfinite(result["outerRing.acceleration.z"]))
    assert np.all(np.isfinite(result["wheelRailForce"]))

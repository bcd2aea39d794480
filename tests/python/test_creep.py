"""wheelRail.longitudinalCreep: the rail's Kalker creep force on the wheelset's horizontal
motion (docs/model.md §4). Off by default (the paper's model); on, it damps the horizontal
wheelset mode (≈ 196 Hz) that Table 1's varying-compliance frequency drives at 1590 rpm."""

from __future__ import annotations

import math

import numpy as np
import pytest

from fmu_driver import in_initialization_mode, run_steps

STEP = 1e-4


def run(unzipdir, model_description, rpm, creep, duration=0.2):
    """RMS of the inner ring's a_y and the housing's a_z over `duration`, and f11 [N]."""
    values = {"shaftSpeed": rpm * 2 * math.pi / 60}
    if creep is not None:
        values["wheelRail.longitudinalCreep"] = creep
    slave, vr = in_initialization_mode(unzipdir, model_description, values)
    try:
        slave.exitInitializationMode()
        f11 = slave.getReal([vr["wheelRail.creepCoefficient"]])[0]
        rows = run_steps(slave, [vr["innerRing.acceleration.y"], vr["outerRing.acceleration.z"]],
                         0, round(duration / STEP), step=STEP)
        slave.terminate()
    finally:
        slave.freeInstance()
    if not rows:
        return None, f11
    a = np.array(rows)
    return np.sqrt((a**2).mean(axis=0)), f11


def test_creep_coefficient_is_kalkers_for_table_1(unzipdir, model_description):
    """f11 = G c^2 C11 at P0 = 29 975 N, worked by hand in docs/model.md §4: 6.28 MN."""
    _, f11 = run(unzipdir, model_description, 1590, None, duration=0.0)
    assert f11 == pytest.approx(6.28e6, rel=0.01)


def test_off_by_default_is_the_papers_model(unzipdir, model_description):
    default, _ = run(unzipdir, model_description, 1590, None, duration=0.02)
    off, _ = run(unzipdir, model_description, 1590, False, duration=0.02)
    assert default.tolist() == off.tolist()


def test_the_restraint_damps_the_horizontal_wheelset_mode(unzipdir, model_description):
    """At 1590 rpm (f_vc = 194.4 Hz on the ≈ 196 Hz mode) the inner ring's a_y RMS over 0.2 s
    falls from 2.19 to 0.61 m/s² and the housing's a_z from 0.34 to 0.13 (measured); at
    1000 rpm, off resonance, the creep changes less (0.063 → 0.043)."""
    (on_resonance_off, housing_off), _ = run(unzipdir, model_description, 1590, False)
    (on_resonance_on, housing_on), _ = run(unzipdir, model_description, 1590, True)
    (off_resonance_off, _), _ = run(unzipdir, model_description, 1000, False)
    (off_resonance_on, _), _ = run(unzipdir, model_description, 1000, True)
    assert on_resonance_off > 1.5
    assert on_resonance_on < 0.4 * on_resonance_off
    assert housing_on < 0.5 * housing_off
    assert 0.5 < off_resonance_on / off_resonance_off < 1.0

"""Wheel flats and polygonal wheels in the wheel–rail contact (docs/model.md §4, "Wheel flats
and polygons"): a 50 mm flat strikes once per wheel revolution; a polygon of order 20 shows at
20 times the shaft frequency."""

from __future__ import annotations

import math

import numpy as np
import pytest

from fmu_driver import LogCapture, in_initialization_mode, refusal_at_initialization, run_steps

STEP = 1e-4
RADIUS = 0.43


def run(unzipdir, model_description, settings, integers=(), duration=0.2, outputs=()):
    log = LogCapture()
    slave, vr = in_initialization_mode(unzipdir, model_description,
                                       {**settings, **dict(integers)}, log)
    try:
        slave.exitInitializationMode()
        depth = slave.getReal([vr["wheel.flatDepth"]])[0]
        rows = run_steps(slave, [vr[n] for n in outputs], 0, round(duration / STEP), step=STEP)
        slave.terminate()
    finally:
        slave.freeInstance()
    return np.array(rows), depth, log


@pytest.mark.parametrize("kmh", [100, 200])
def test_a_flat_strikes_once_per_revolution(unzipdir, model_description, kmh):
    omega = kmh / 3.6 / RADIUS
    period = 2 * math.pi / omega
    rows, depth, _ = run(unzipdir, model_description,
                         {"shaftSpeed": omega, "wheel.flatLength": 0.05,
                          "supportStiffness": 1e6, "supportDamping": 1e4},
                         duration=2.5 * period + 0.01,
                         outputs=["wheelRailForce", "wheel.radiusReduction"])
    # The sagitta of a 50 mm chord on the 0.43 m wheel.
    assert depth == pytest.approx(RADIUS - math.sqrt(RADIUS**2 - 0.025**2), rel=1e-12)
    force, reduction = rows[:, 0], rows[:, 1]
    t = STEP * np.arange(1, len(force) + 1)
    # The flat reaches the contact at half a revolution, then every revolution.
    for n in range(2):
        centre = (0.5 + n) * period
        near = np.abs(t - centre) < 0.3 * period
        # Sampled every 0.1 ms: within one sample's turn (ω h) of the sharp bottom, where Δ
        # falls at R sin θ0 per radian.
        slack = RADIUS * (0.025 / RADIUS) * omega * STEP
        assert depth - slack <= reduction[near].max() <= depth
        # The impact: the wheel cannot follow the flat (it would fall its 0.73 mm in about
        # 6 ms, and passes it in 1.8 ms at 100 km/h), loses contact and lands beyond it:
        # measured 95 and 56 kN at the first flat passage at 100 and 200 km/h.
        assert force[near].min() == 0.0, (kmh, n)
        assert force[near].max() > 1.5 * 29_975.0, (kmh, n, force[near].max())


def test_a_polygon_of_order_20_excites_20_times_the_shaft_frequency(unzipdir,
                                                                   model_description):
    omega = 1590 * math.pi / 30
    rows, _, _ = run(unzipdir, model_description, {"wheel.polygonAmplitude": 2e-5},
                     integers=[("wheel.polygonOrder", 20)], duration=0.2,
                     outputs=["wheelRailForce"])
    force = rows[:, 0] - rows[:, 0].mean()
    spectrum = np.abs(np.fft.rfft(force * np.hanning(len(force))))
    freqs = np.fft.rfftfreq(len(force), STEP)
    band = freqs > 100
    peak = freqs[band][np.argmax(spectrum[band])]
    expected = 20 * omega / (2 * math.pi)  # 530 Hz
    assert abs(peak - expected) <= freqs[1], (peak, expected)


def test_a_flat_longer_than_the_wheel_radius_is_refused(unzipdir, model_description):
    log = LogCapture()
    slave, _ = in_initialization_mode(unzipdir, model_description,
                                      {"wheelRadius": 0.05, "wheel.flatLength": 0.08}, log)
    try:
        with pytest.raises(Exception):
            slave.exitInitializationMode()
        assert "invalid parameter wheel.flatLength = 0.08: must be at most wheelRadius" in \
            log.messages()[-1]
    finally:
        slave.freeInstance()


def test_a_flat_with_an_external_wheel_rail_force_is_refused(unzipdir, model_description):
    """The flat acts through the model's own Hertz contact: with wheelRail.mode = external it
    would do nothing, so the combination is refused, naming both."""
    message = refusal_at_initialization(unzipdir, model_description,
                                        {"wheel.flatLength": 0.05, "wheelRail.mode": 2})
    assert "invalid parameter wheel.flatLength = 0.05: has no effect with wheelRail.mode = " \
        "external" in message, message


def test_the_surroundings_example_draws_its_figure(fmu_path, tmp_path, capsys):
    import surroundings

    assert surroundings.main([str(fmu_path), "--out", str(tmp_path)]) == 0
    printed = capsys.readouterr().out
    assert (tmp_path / "surroundings.png").stat().st_size > 10_000
    assert "strongest line 529.7 Hz, expected 20 f_w = 530.0 Hz" in printed
    assert "inner-ring a_y RMS 2.18 -> 0.61" in printed
    assert "sleepers: strongest line 140.0 Hz (V/l_s = 138.9 Hz)" in printed
    assert "wheel flat, rigid track: peak wheel-rail force 95 kN" in printed
    assert "wheel flat, flexible track: peak wheel-rail force 149 kN" in printed

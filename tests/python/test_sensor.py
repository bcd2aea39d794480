"""The measurement chain inside the FMU (src/model/sensor.rs): `sensor.acceleration.*` is the
housing acceleration through the accelerometer (sensor.bandwidth) and the 4th-order Butterworth
anti-alias filter (sensor.antiAliasCutoff), integrated at every substep.

Runs: Table 1 with the outer-race defect, 0.12 s, output at every 1 µs substep, the anti-alias
cut-off at 0.4 x 20 kHz = 8 kHz (what the dataset builder sets for 20 kHz sampling); once with the
paper's contact damping (the FMU default: the most high-frequency content, the worst aliasing)
and once with the lubricated model the dataset builder uses. The analysis window is 0.02-0.12 s.
The filter states are part of the FMU state: test_lifecycle.py restores serialized states and
compares every Real output, these included, bit for bit.
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy import signal as sp

from bearing_runs import (
    DEFECTS, LUBRICATED, band_power, sensor_transfer_function, simulate, welch_spectrum)

STOP, START, SUBSTEP, FS = 0.12, 0.02, 1e-6, 20e3
CUTOFF = 0.4 * FS
SIGNALS = ("outerRing.acceleration.z", "sensor.acceleration.z")
CASES = {"paper": {}, "lubricated": LUBRICATED}


@pytest.fixture(scope="module")
def runs(fmu_path):
    return {name: simulate(fmu_path, {**DEFECTS["outer"], **extra, "sensor.antiAliasCutoff": CUTOFF},
                           STOP, SUBSTEP, SIGNALS)
            for name, extra in CASES.items()}


def _offline(result):
    """The raw acceleration at every substep through H(s) with scipy, from rest on its first value."""
    raw, t = result["outerRing.acceleration.z"], result["time"]
    a, b, c, d = sp.tf2ss(*sensor_transfer_function(20e3, CUTOFF))
    x0 = -np.linalg.solve(a, b[:, 0]) * raw[0]
    _, y, _ = sp.lsim((a, b, c, d), raw, t, X0=x0, interp=True)
    return y


def _band_power(x, fs, lo, hi):
    return band_power(*welch_spectrum(x, fs), lo, hi)


@pytest.mark.parametrize("case", list(CASES))
def test_sensor_output_is_the_raw_acceleration_through_its_transfer_function(runs, case):
    """Sampled at 20 kHz, sensor.acceleration.z equals the raw acceleration of every substep
    filtered offline by the same H(s) and decimated, within 2 % RMS over 0.1 s; at t = 0 the
    filters sit at rest on the raw value."""
    result = runs[case]
    keep = result["time"] >= START - 1e-9
    step = int(round(1 / (FS * SUBSTEP)))
    fmu = result["sensor.acceleration.z"][keep][::step]
    offline = _offline(result)[keep][::step]
    error = np.sqrt(np.mean((fmu - offline) ** 2)) / np.sqrt(np.mean(offline ** 2))
    print(f"{case}: sensor vs offline filter, RMS difference {error:.2e} of the RMS")
    assert error < 0.02
    assert result["sensor.acceleration.z"][0] == result["outerRing.acceleration.z"][0]


@pytest.mark.parametrize("case", list(CASES))
def test_sampling_the_sensor_at_20_kHz_keeps_the_band_power(runs, case):
    """The 2-8 kHz band power of the sensor signal sampled at 20 kHz against the truth (the raw
    acceleration's at 1 MHz): within 10 % for the lubricated model the dataset builder uses; for
    the paper's damping, whose contact modes put ~100x more power above 10 kHz than inside the
    band, within 35 %, where point samples of the raw signal hold 36-61x. That run is chaotic
    and its band power varies between realisations: over six (contactDamping 5 (1 + k 1e-9),
    k = 0..5) the sensor's error was +13 % to +26 % and the raw samples' 36x to 61x; what a
    4th-order filter at 0.4 fs lets through of so much power above the band is a property of
    the chain, not of the FMU."""
    result = runs[case]
    keep = result["time"] >= START - 1e-9
    step = int(round(1 / (FS * SUBSTEP)))
    raw = result["outerRing.acceleration.z"][keep]
    truth = _band_power(raw, 1 / SUBSTEP, 2e3, 8e3)
    sensor = _band_power(result["sensor.acceleration.z"][keep][::step], FS, 2e3, 8e3)
    aliased = _band_power(raw[::step], FS, 2e3, 8e3)
    print(f"{case}: 2-8 kHz band power truth {truth:.4g}, sensor at 20 kHz {sensor:.4g} "
          f"({sensor / truth - 1:+.1%}), raw point samples at 20 kHz {aliased:.4g} ({aliased / truth:.1f}x)")
    assert abs(sensor / truth - 1) < (0.10 if case == "lubricated" else 0.35)
    if case == "paper":
        assert aliased > 5 * truth  # the aliasing the sensor removes


def test_a_20_kHz_run_samples_the_same_sensor_signal(fmu_path, runs):
    """Communication steps of 50 µs give, at their points, exactly the 1 µs run's sensor values:
    the filters run at the substep rate whatever the sampling."""
    coarse = simulate(fmu_path, {**DEFECTS["outer"], "sensor.antiAliasCutoff": CUTOFF}, 0.02, 1 / FS,
                      SIGNALS)
    fine = runs["paper"]
    step = int(round(1 / (FS * SUBSTEP)))
    n = len(coarse)
    assert np.array_equal(coarse["sensor.acceleration.z"], fine["sensor.acceleration.z"][: (n - 1) * step + 1: step])


def _log_text(fmu_path, values) -> str:
    """The log of a run with `values` that must fail at initialization."""
    from fmpy import simulate_fmu

    messages = []

    def logger(component, instance, status, category, message):
        messages.append(message.decode() if isinstance(message, bytes) else str(message))

    with pytest.raises(Exception):
        simulate_fmu(str(fmu_path), start_values=values, stop_time=1e-4, logger=logger)
    return " ".join(messages)


@pytest.mark.parametrize("values, expected", [
    ({"sensor.bandwidth": 2e7}, "sensor.bandwidth = 20000000: must lie in [1, 1e6] Hz"),
    ({"sensor.antiAliasCutoff": 0.0}, "sensor.antiAliasCutoff = 0: must lie in [1, 1e6] Hz"),
    ({"sensor.bandwidth": 1e6}, "of the sensor filters (sensor.bandwidth 1000000 Hz"),
])
def test_sensor_parameters_are_checked(fmu_path, values, expected):
    """A careless unit (kHz or rad/s where Hz is meant) gets a message naming the parameter; a
    sensor faster than the substep can follow is refused by the stability limit, naming it."""
    text = _log_text(fmu_path, values)
    print(values, text)
    assert expected in text

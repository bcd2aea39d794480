"""examples/envelope.py on signals whose answer is known."""

from __future__ import annotations

import math

import numpy as np
import pytest
from envelope import peak_near, squared_envelope_spectrum

FS = 10_000.0
BAND = (1_000.0, 4_000.0)


def test_modulation_frequency_is_found_with_sub_bin_accuracy():
    # A 2.5 kHz resonance, amplitude-modulated at 87.3 Hz (not on a bin: 1 s gives 1 Hz bins).
    t = np.arange(int(FS)) / FS
    modulation = 87.3
    signal = (1 + 0.5 * np.cos(2 * np.pi * modulation * t)) * np.sin(2 * np.pi * 2_500 * t)
    freqs, spectrum = squared_envelope_spectrum(signal, FS, BAND)
    f, amplitude = peak_near(freqs, spectrum, 85.0, 0.1)
    assert abs(f - modulation) < 0.1  # better than the 1 Hz bin width
    # The squared envelope 1 + cos + cos²/4 has a line of amplitude 1 at the modulation frequency.
    assert amplitude == pytest.approx(1.0, rel=0.2)
    # ... and nothing of that size away from it
    _, elsewhere = peak_near(freqs, spectrum, 300.0, 0.1)
    assert elsewhere < 0.05 * amplitude


@pytest.mark.parametrize(
    "signal", [np.full(2000, 3.0), np.zeros(2000), np.ones(3), np.array([]), [1e-300] * 50]
)
def test_degenerate_signals_have_an_empty_spectrum_and_no_line(signal):
    """A constant, empty, too short or subnormal signal has nothing in the band: the spectrum is
    all zeros (not NaN), and no line is found (frequency NaN, amplitude 0)."""
    freqs, spectrum = squared_envelope_spectrum(signal, FS, BAND)
    assert freqs.shape == spectrum.shape and len(freqs) >= 1
    assert np.all(spectrum == 0.0), spectrum
    f, amplitude = peak_near(freqs, spectrum, 100.0, 0.05)
    assert math.isnan(f) and amplitude == 0.0, (f, amplitude)


def test_short_signal_is_filtered_without_error():
    rng = np.random.default_rng(1)
    freqs, spectrum = squared_envelope_spectrum(rng.standard_normal(12), FS, BAND)
    assert np.all(np.isfinite(spectrum))


def test_band_must_lie_below_nyquist():
    with pytest.raises(ValueError):
        squared_envelope_spectrum(np.ones(100), FS, (1_000.0, 6_000.0))


def test_peak_near_without_bins_in_the_window():
    freqs = np.array([0.0, 10.0, 20.0])
    assert math.isnan(peak_near(freqs, np.ones(3), 5.0, 0.1)[0])
    assert math.isnan(peak_near(freqs, np.ones(3), -1.0, 0.1)[0])
    f, amplitude = peak_near(freqs, np.zeros(3), 10.0, 0.1)  # a flat zero spectrum has no line
    assert math.isnan(f) and amplitude == 0.0

"""The bearing's surroundings beyond the paper: a wheel flat, a polygonal wheel, the rail's
longitudinal creep on the wheelset and the flexible track with its sleepers (docs/model.md §4),
each off by default.

Writes results/surroundings.png (four panels) and prints what each shows:
1. a 50 mm fresh wheel flat at 100 km/h on a primary-suspension-like support (1e6 N/m): the
   wheel–rail force, one impact per wheel revolution, the wheel flying over the flat, on the
   paper's rigid rail, where the wheel bounces on the undamped Hertz spring after it, and on the
   flexible (ballasted) track, where the impact is one short peak that the track damps;
2. the sleeper-passing line: the housing's vertical acceleration on a smooth rail at 300 km/h,
   rigid against flexible track, a line at V/l_s = 138.9 Hz;
3. an order-20 polygon (0.02 mm) at 1590 rpm: the wheel–rail force's spectrum, a line at
   20 f_w = 530 Hz;
4. Table 1 at 1590 rpm with and without `wheelRail.longitudinalCreep`: the inner ring's
   horizontal acceleration, the undamped 196 Hz wheelset mode that the varying-compliance
   frequency drives, and the same run held by the rail's creep force.

Run: .venv/bin/python examples/surroundings.py [path/to/AxleBoxBearing.fmu] [--out DIR]
(after `make fmu`; about 20 s)
"""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")  # no display needed

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from fmpy import simulate_fmu  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
DEFAULT_FMU = ROOT / "target" / "fmu" / "AxleBoxBearing.fmu"
RADIUS = 0.43  # Table 1's wheel [m]
STEP = 1e-4
SLEEPER_SPEED = 300 / 3.6  # [m/s]
SLEEPER_SPACING = 0.6  # the default track.sleeperSpacing [m]
STRUCTURES = {"rigid": 1, "flexible": 2}  # track.structure's items


def simulate(fmu, stop, start_values, outputs):
    return simulate_fmu(str(fmu), stop_time=stop, output_interval=STEP,
                        start_values=start_values, output=outputs)


def flat(fmu, structure):
    """The flat's run on the rigid rail (`structure` "rigid") or the flexible track."""
    omega = 100 / 3.6 / RADIUS
    period = 2 * math.pi / omega
    r = simulate(fmu, 2.5 * period, {"shaftSpeed": omega, "wheel.flatLength": 0.05,
                                     "supportStiffness": 1e6, "supportDamping": 1e4,
                                     "track.structure": STRUCTURES[structure]},
                 ["wheelRailForce", "wheel.radiusReduction"])
    return r, period


def sleepers(fmu):
    """The housing's vertical acceleration spectrum on a smooth rail at 300 km/h, rigid and
    flexible track, over the last 0.4 s of 0.5 s; and V/l_s."""
    spectra = {}
    for structure in ("rigid", "flexible"):
        r = simulate(fmu, 0.5, {"shaftSpeed": SLEEPER_SPEED / RADIUS,
                                "track.structure": STRUCTURES[structure]},
                     ["outerRing.acceleration.z"])
        a = r["outerRing.acceleration.z"][r["time"] >= 0.1]
        a = a - a.mean()
        spectra[structure] = np.abs(np.fft.rfft(a * np.hanning(len(a)))) * 4 / len(a)
    return np.fft.rfftfreq(len(a), STEP), spectra, SLEEPER_SPEED / SLEEPER_SPACING


def polygon(fmu):
    r = simulate(fmu, 0.2, {"wheel.polygonOrder": 20, "wheel.polygonAmplitude": 2e-5},
                 ["wheelRailForce", "frequency.shaft"])
    force = r["wheelRailForce"] - r["wheelRailForce"].mean()
    spectrum = np.abs(np.fft.rfft(force * np.hanning(len(force)))) * 2 / len(force)
    return np.fft.rfftfreq(len(force), STEP), spectrum, 20 * float(r["frequency.shaft"][-1])


def creep(fmu):
    runs = {}
    for on in (False, True):
        runs[on] = simulate(fmu, 0.2, {"wheelRail.longitudinalCreep": on},
                            ["innerRing.acceleration.y"])
    return runs


def rms(x) -> float:
    return float(np.sqrt(np.mean(np.square(x))))


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("fmu", nargs="?", default=str(DEFAULT_FMU))
    parser.add_argument("--out", type=Path, default=ROOT / "results",
                        help="directory for surroundings.png (default: %(default)s)")
    args = parser.parse_args(argv)
    fmu = Path(args.fmu)
    if not fmu.is_file():
        print(f"{fmu} not found: build it with `make fmu`", file=sys.stderr)
        return 1

    flat_runs = {}
    for structure in ("rigid", "flexible"):
        flat_runs[structure], period = flat(fmu, structure)
    sleeper_freqs, sleeper_spectra, passing = sleepers(fmu)
    freqs, spectrum, line = polygon(fmu)
    creep_runs = creep(fmu)

    figure, (top, second, middle, bottom) = plt.subplots(4, 1, figsize=(10, 13),
                                                         constrained_layout=True)
    for structure, colour in (("rigid", "tab:blue"), ("flexible", "tab:green")):
        r = flat_runs[structure]
        top.plot(1e3 * r["time"], r["wheelRailForce"] / 1e3, linewidth=0.7, color=colour,
                 label=f"{structure} track: peak {r['wheelRailForce'].max() / 1e3:.0f} kN")
    top.legend(loc="upper right", fontsize="small")
    for n in range(2):
        top.axvline(1e3 * (0.5 + n) * period, color="grey", linestyle="--", linewidth=0.8)
    top.set_xlabel("time [ms]")
    top.set_ylabel("wheel–rail force [kN]")
    top.set_title("50 mm fresh wheel flat at 100 km/h (dashed: the flat's centre at the contact, "
                  "once per revolution)")
    top.grid(True, alpha=0.3)

    band = (sleeper_freqs > 20) & (sleeper_freqs < 600)
    for structure, colour in (("rigid", "tab:blue"), ("flexible", "tab:green")):
        second.semilogy(sleeper_freqs[band], sleeper_spectra[structure][band], linewidth=0.8,
                        color=colour, label=f"{structure} track")
    second.axvline(passing, color="tab:red", linestyle="--", linewidth=1,
                   label=f"V/l_s = {passing:.1f} Hz")
    second.set_xlabel("frequency [Hz]")
    second.set_ylabel("amplitude [m/s²]")
    second.set_title("Housing vertical acceleration on a smooth rail at 300 km/h: "
                     "the sleeper-passing line")
    second.legend(loc="upper right", fontsize="small")
    second.grid(True, alpha=0.3)

    band = (freqs > 50) & (freqs < 1500)
    middle.plot(freqs[band], spectrum[band] / 1e3, linewidth=0.8, color="black")
    middle.axvline(line, color="tab:red", linestyle="--", linewidth=1,
                   label=f"20 f_w = {line:.1f} Hz")
    middle.set_xlabel("frequency [Hz]")
    middle.set_ylabel("amplitude [kN]")
    middle.set_title("Wheel–rail force of an order-20 polygonal wheel (0.02 mm) at 1590 rpm")
    middle.legend(loc="upper right")
    middle.grid(True, alpha=0.3)

    for on, colour, label in ((False, "tab:blue", "the paper's model"),
                              (True, "tab:orange", "with the rail's longitudinal creep")):
        r = creep_runs[on]
        bottom.plot(r["time"], r["innerRing.acceleration.y"], linewidth=0.6, color=colour,
                    label=f"{label}: RMS {rms(r['innerRing.acceleration.y']):.2f} m/s²")
    bottom.set_xlabel("time [s]")
    bottom.set_ylabel("inner ring acceleration y [m/s²]")
    bottom.set_title("Table 1 at 1590 rpm: the horizontal wheelset mode driven at f_vc")
    bottom.legend(loc="upper left", fontsize="small")
    bottom.grid(True, alpha=0.3)

    args.out.mkdir(parents=True, exist_ok=True)
    path = args.out / "surroundings.png"
    figure.savefig(path, dpi=110)
    plt.close(figure)

    for structure in ("rigid", "flexible"):
        force = flat_runs[structure]["wheelRailForce"]
        print(f"wheel flat, {structure} track: peak wheel-rail force {force.max() / 1e3:.0f} kN, "
              f"contact lost in {int((force == 0).sum())} of {len(force)} samples")
    near = (sleeper_freqs > 100) & (sleeper_freqs < 200)
    strongest = sleeper_freqs[near][np.argmax(sleeper_spectra["flexible"][near])]
    print(f"sleepers: strongest line {strongest:.1f} Hz (V/l_s = {passing:.1f} Hz), "
          f"{sleeper_spectra['flexible'][near].max():.3f} against "
          f"{sleeper_spectra['rigid'][near].max():.1e} m/s² on the rigid rail")
    band = (freqs > 50) & (freqs < 1500)
    peak = freqs[band][np.argmax(spectrum[band])]
    print(f"polygon: strongest line {peak:.1f} Hz, expected 20 f_w = {line:.1f} Hz")
    print(f"creep: inner-ring a_y RMS {rms(creep_runs[False]['innerRing.acceleration.y']):.2f} "
          f"-> {rms(creep_runs[True]['innerRing.acceleration.y']):.2f} m/s²")
    print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

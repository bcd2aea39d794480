"""Coupling checks of the FMU as a vehicle-model user meets them (README "Coupling to a vehicle
model"); prints two tables.

1. Where the bearing sits: the healthy Table 1 bearing at 1590 rpm on a primary-suspension-like
   support (5e6 N/m, 1e4 N s/m, carBodyLoad 0, staticWheelLoadOverride 63.9 kN), the frame input
   placing the rings 0 / 0.1 / 1 / 5 / 11 / 30 mm above the origin: outer-ring vertical
   acceleration RMS over 20 ms (10 us samples). The result must not depend on the offset.
2. Communication steps: the quarter bogie of cosim_vehicle.py (64 kN wheel load, 1.2e6 N/m) on a
   1 mm, 10 m cosine rail at 300 km/h, 0.3 s at 10 us, 0.1 ms and 1 ms steps, with input
   derivatives, with rate inputs only, and with neither: dynamic wheel-rail force amplitude
   max |P - mean P| after 20 ms on a common 1 ms grid.
3. The rule for the communication step: the same bogie at 250 km/h on a rough rail (the sum of
   `ROUGH_RAIL` cosines, wavelengths 20 m down to 1 m, 0.5 mm RMS in all), 0.3 s, with input
   derivatives: the RMS difference of the wheel-rail force from the 10 us run on the common
   1 ms grid after 20 ms, relative to the 10 us run's dynamic RMS, at 0.1, 0.25, 0.5 and 1 ms.
   The shortest wavelength passes at V/lambda = 69 Hz. The inputs follow Taylor polynomials of
   order 2 inside a step, so the error grows about as (step x frequency)^3.

An FMU without input derivatives (canInterpolateInputs="false") runs the 'held' column only.

Run: .venv/bin/python examples/coupling_study.py [--fmu path/to/AxleBoxBearing.fmu]
"""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from cosim_vehicle import (  # noqa: E402
    DEFAULT_FMU, Scenario, cosine_rail, force_amplitude, run_fmpy, step_sequence)

OFFSETS_MM = (0.0, 0.1, 1.0, 5.0, 11.0, 30.0)
SUPPORT = {"supportStiffness": 5.0e6, "supportDamping": 1.0e4, "staticWheelLoadOverride": 63_900.0,
           "carBodyLoad": 0.0}
RAIL_SPEED = 300 / 3.6
ROUGH_SPEED = 250 / 3.6
# (wavelength [m], amplitude [m], phase [rad]): a rail with wavelengths from 20 m down to 1 m.
ROUGH_RAIL = ((20.0, 5e-4, 0.3), (7.0, 3e-4, 1.1), (3.0, 1.5e-4, 2.0), (1.5, 8e-5, 0.7),
              (1.0, 5e-5, 2.9))


def rough_rail(x: float) -> float:
    return sum(a * math.cos(2 * math.pi * x / w + p) for w, a, p in ROUGH_RAIL)


def on_grid(r, every_s=1e-3, after_s=0.02):
    t = r["time"]
    keep = (np.abs(t / every_s - np.round(t / every_s)) < 1e-6) & (t >= after_s - 1e-12)
    return r["wheelRailForce"][keep]


def offset_rms(fmu: str, offset: float) -> tuple[float, float]:
    """(a_z RMS [m/s2], ring height [m]) with the rings placed `offset` above the origin."""
    from fmpy import simulate_fmu

    rest = simulate_fmu(fmu, stop_time=1e-5, output_interval=1e-5, start_values=SUPPORT,
                        output=["outerRing.displacement.z"], validate=False)
    natural = float(rest["outerRing.displacement.z"][0])
    start = dict(SUPPORT, **{"frameDisplacement.z": offset - natural})
    try:
        r = simulate_fmu(fmu, stop_time=0.02, output_interval=1e-5, start_values=start,
                         output=["outerRing.acceleration.z", "outerRing.displacement.z"], validate=False)
    except Exception as error:  # a run that stops (the old formulation's divergence guard)
        print(f"    offset {offset * 1e3:g} mm: the run failed: {error}")
        return math.nan, math.nan
    a = r["outerRing.acceleration.z"]
    return float(np.sqrt(np.mean((a - a.mean()) ** 2))), float(np.mean(r["outerRing.displacement.z"]))


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--fmu", default=str(DEFAULT_FMU), help="the FMU to study (default: %(default)s)")
    args = parser.parse_args()
    if not Path(args.fmu).is_file():
        print(f"{args.fmu} not found: build it with `make fmu`", file=sys.stderr)
        return 1
    from fmpy import read_model_description

    interpolates = read_model_description(args.fmu, validate=False).coSimulation.canInterpolateInputs

    print("1. rings offset from the origin (healthy Table 1, 1590 rpm, 20 ms):")
    print("| offset [mm] | ring height [mm] | a_z RMS [m/s²] |")
    print("|---|---|---|")
    for mm in OFFSETS_MM:
        rms, height = offset_rms(args.fmu, mm * 1e-3)
        print(f"| {mm:g} | {height * 1e3:.3f} | {rms:.4g} |", flush=True)

    print("\n2. wheel-rail force amplitude on a 1 mm, 10 m cosine rail at 300 km/h [N]:")
    modes = ("derivatives", "rates", "held") if interpolates else ("held",)
    print("| step | " + " | ".join(modes) + " |")
    print("|---|" + "---|" * len(modes))
    for step_us in (10, 100, 1000):
        cells = []
        for mode in modes:
            scenario = Scenario(track="external", profile=cosine_rail(1e-3, 10.0),
                                parameters={"shaftSpeed": RAIL_SPEED / 0.43}, interpolation=mode)
            try:
                r = run_fmpy(args.fmu, scenario, step_sequence(0.3, (step_us,)))
                cells.append(f"{force_amplitude(r):.0f}")
            except Exception as error:
                cells.append(f"failed ({str(error)[:40]})")
        print(f"| {step_us} us | " + " | ".join(cells) + " |", flush=True)
    if not interpolates:
        return 0

    print("\n3. wheel-rail force on a rough rail (wavelengths 20 m to 1 m) at 250 km/h, input "
          "derivatives: RMS difference from the 10 us run, relative to its dynamic RMS:")
    print("| step | RMS error | max error [N] |")
    print("|---|---|---|")
    scenario = Scenario(track="external", profile=rough_rail,
                        parameters={"shaftSpeed": ROUGH_SPEED / 0.43}, interpolation="derivatives")
    reference = on_grid(run_fmpy(args.fmu, scenario, step_sequence(0.3, (10,))))
    dynamic = float(np.sqrt(np.mean((reference - reference.mean()) ** 2)))
    for step_us in (100, 250, 500, 1000):
        p = on_grid(run_fmpy(args.fmu, scenario, step_sequence(0.3, (step_us,))))
        error = p - reference
        print(f"| {step_us / 1000:g} ms | {100 * np.sqrt(np.mean(error ** 2)) / dynamic:.2f} % | "
              f"{np.max(np.abs(error)):.0f} |", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())

"""The paper's cases, reproduced: healthy, outer-race, inner-race and roller defect at 1590 rpm,
each on a smooth track and on a German low-disturbance track.

For each case it writes results/paper_<case>.png like the paper's Figs. 7-14: (a) the outer-ring
vertical acceleration, (b) an enlarged window, (c) its squared-envelope spectrum with the
characteristic frequencies marked; and it prints (and writes to results/paper_table3.md) a table
like the paper's Table 3: theoretical values (MODEL.md §10), the paper's values, and the values
measured from the simulation.

Choices, and why:
- Defects: Table 1's width 3.132 mm; the race defects at 2π − 5.5 = 0.783 rad, the paper's
  5.5 rad read in our angle convention (MODEL.md §6); the roller defect on roller 1.
- Smooth-track cases use Table 1 unchanged. Track cases use a primary-suspension-like support
  (1e6 N/m, 1e4 N·s/m) instead of the paper's 2.5e9 N/m: a wheelset held that rigidly cannot
  follow millimetre irregularities (a 1 mm dip loses the wheel-rail contact, MODEL.md §5).
- Each run is 1.1 s at 1 µs substeps with output every 10 µs; the first 0.1 s is discarded.
- Envelope band: of four candidate bands, the one where the expected line is most prominent
  (examples/bearing_runs.py explains the rule and the prominence measure).

Run: .venv/bin/python examples/paper_cases.py  (after `make demo`, which builds the FMU)
"""

from __future__ import annotations

import math
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bearing_runs import (  # noqa: E402
    DEFAULT_FMU, DEFECTS, ROOT, fault_line, simulate, steady_part)
from fmu_pool import Progress  # noqa: E402

RESULTS = ROOT / "results"
STOP, DISCARD, INTERVAL = 1.1, 0.1, 1e-5
SIGNAL = "outerRing.acceleration.z"
OUTPUTS = (SIGNAL, "cageSpeed", "frequency.shaft", "frequency.cage", "frequency.outerRacePass",
           "frequency.innerRacePass", "frequency.rollerSpin", "wheelRailContactLost")

TRACK = {"track.source": 2, "track.seed": 1, "supportStiffness": 1e6, "supportDamping": 1e4}
# The line each case is judged by: (label, output, multiple).
LINE = {"healthy": ("f_vc", "frequency.varyingCompliance", 1.0),
        "outer": ("f_o", "frequency.outerRacePass", 1.0),
        "inner": ("f_i", "frequency.innerRacePass", 1.0),
        "roller": ("2 f_r", "frequency.rollerSpin", 2.0)}
PAPER_TABLE3 = {"f_ω": 26.5, "f_c": 11.44, "f_o": 194.8971, "f_i": 255.6029, "f_r": 95.0687}


def run(case):
    defect, track = case
    start = {**DEFECTS[defect], **(TRACK if track else {})}
    outputs = OUTPUTS + (("frequency.varyingCompliance",) if defect == "healthy" else ())
    started = time.perf_counter()
    result = simulate(DEFAULT_FMU, start, STOP, INTERVAL, outputs)
    return case, result, time.perf_counter() - started


def name(case):
    return f"{case[0]}{'_track' if case[1] else ''}"


def figure(case, result):
    defect, track = case
    signal, fs = steady_part(result, SIGNAL, DISCARD)
    t = result["time"][result["time"] >= DISCARD]
    label, output, multiple = LINE[defect]
    expected = multiple * float(result[output][-1])
    line = fault_line(signal, fs, expected)
    fig, (a, b, c) = plt.subplots(3, 1, figsize=(9, 9), constrained_layout=True)
    title = f"{defect} bearing{' with track irregularity' if track else ''}, 1590 rpm"
    fig.suptitle(title)
    a.plot(t, signal, lw=0.4)
    a.set(xlabel="time [s]", ylabel="outer ring a_z [m/s²]", title="(a) vertical acceleration")
    zoom = (t >= 0.5) & (t < 0.55)
    b.plot(t[zoom], signal[zoom], lw=0.7)
    b.set(xlabel="time [s]", ylabel="a_z [m/s²]", title="(b) enlarged: 0.50-0.55 s")
    keep = line.freqs <= 600
    c.plot(line.freqs[keep], line.spectrum[keep], lw=0.7)
    marks = [("f_ω", "frequency.shaft", 1), ("f_c", "frequency.cage", 1),
             ("f_o", "frequency.outerRacePass", 1), ("f_i", "frequency.innerRacePass", 1),
             ("2f_r", "frequency.rollerSpin", 2)]
    top = float(line.spectrum[keep].max()) if np.any(line.spectrum[keep] > 0) else 1.0
    for text, var, k in marks:
        f = k * float(result[var][-1])
        c.axvline(f, color="tab:red", lw=0.6, ls="--")
        c.text(f, top * 0.95, text, rotation=90, va="top", ha="right", fontsize=8)
    c.set(xlabel="frequency [Hz]", ylabel="amplitude [(m/s²)²]",
          title=f"(c) squared-envelope spectrum, band {line.band[0]:.0f}-{line.band[1]:.0f} Hz; "
                f"{label} line at {line.frequency:.2f} Hz (prominence {line.prominence:.1f})")
    RESULTS.mkdir(exist_ok=True)
    path = RESULTS / f"paper_{name(case)}.png"
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return line, path


def main() -> int:
    if not DEFAULT_FMU.is_file():
        print(f"{DEFAULT_FMU} not found: run `make demo` (or `make fmu`) first", file=sys.stderr)
        return 1
    cases = [(d, t) for t in (False, True) for d in DEFECTS]
    lines, cage = {}, {}
    started = time.perf_counter()
    progress = Progress(len(cases), "paper cases")
    with ProcessPoolExecutor(max_workers=2) as pool:
        for case, result, seconds in pool.map(run, cases):
            progress.update()
            line, path = figure(case, result)
            lost = bool(np.any(result["wheelRailContactLost"]))
            lines[case] = line
            steady = result["time"] >= DISCARD
            cage[case] = float(np.mean(result["cageSpeed"][steady])) / (2 * math.pi)
            print(f"{name(case):15s} {seconds:5.1f} s wall  {path.relative_to(ROOT)}  "
                  f"line {line.frequency:8.3f} Hz (expected {line.expected:8.3f})  "
                  f"RMS {np.sqrt(np.mean(steady_part(result, SIGNAL, DISCARD)[0] ** 2)):9.3f} "
                  f"m/s²{'  CONTACT LOST' if lost else ''}")
            freqs = {v: float(result[v][-1]) for v in OUTPUTS if v.startswith("frequency.")}
    theory = {"f_ω": freqs["frequency.shaft"], "f_c": freqs["frequency.cage"],
              "f_o": freqs["frequency.outerRacePass"], "f_i": freqs["frequency.innerRacePass"],
              "f_r": freqs["frequency.rollerSpin"]}
    measured = {
        "f_ω": freqs["frequency.shaft"],  # prescribed: the shaft-speed input
        "f_c": cage[("healthy", False)],
        "f_o": lines[("outer", False)].frequency,
        "f_i": lines[("inner", False)].frequency,
        "f_r": lines[("roller", False)].frequency / 2,
    }
    rows = ["| quantity | theory (MODEL.md §10) [Hz] | paper Table 3 [Hz] | simulated [Hz] | "
            "simulated vs theory |", "|---|---|---|---|---|"]
    for q in theory:
        rows.append(f"| {q} | {theory[q]:.5f} | {PAPER_TABLE3[q]} | {measured[q]:.4f} | "
                    f"{100 * (measured[q] / theory[q] - 1):+.3f} % |")
    note = ("f_ω is the prescribed shaft speed; f_c the mean cage speed of the healthy run; "
            "f_o, f_i, 2 f_r the envelope-spectrum peaks (parabolic sub-bin interpolation) of "
            f"the smooth-track defect runs; {STOP - DISCARD:.1f} s analysed per run.")
    table = "\n".join(rows) + "\n\n" + note + "\n"
    (RESULTS / "paper_table3.md").write_text(table)
    print("\n" + table)
    print(f"total {time.perf_counter() - started:.0f} s; figures and table in results/")
    return 0


if __name__ == "__main__":
    sys.exit(main())

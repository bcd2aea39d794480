"""The paper's cases, reproduced: healthy, outer-race, inner-race and roller defect at 1590 rpm,
each on a smooth track and on a German low-disturbance track.

For each case it writes results/paper_<case>.png like the paper's Figs. 7-14: (a) the outer-ring
vertical acceleration, (b) an enlarged window, (c) its squared-envelope spectrum with the
characteristic frequencies marked; and it prints (and writes to results/paper_table3.md) a table
like the paper's Table 3: theoretical values (docs/model.md §10), the paper's values, and the values
measured from the simulation.

Choices, and why:
- Defects: Table 1's width 3.132 mm; the race defects at 2π − 5.5 = 0.783 rad, the paper's
  5.5 rad read in our angle convention (docs/model.md §6); the roller defect on roller 1.
- Smooth-track cases use Table 1 unchanged. Track cases use a primary-suspension-like support
  (1e6 N/m, 1e4 N·s/m) instead of the paper's 2.5e9 N/m: a wheelset held that rigidly cannot
  follow millimetre irregularities (a 1 mm dip loses the wheel-rail contact, docs/model.md §5).
- Each run is 1.1 s at 1 µs substeps with output every 10 µs; the first 0.1 s is discarded.
- Envelope band: of four candidate bands, the one where the expected line is most prominent
  (examples/bearing_runs.py explains the rule and the prominence measure).

- Time domain: the smooth-track cases run twice, with the paper's constant contact damping
  (c_rr = 5 N·s/m) and with the lubricated-contact model (contactDampingModel = dampingRatio,
  ζ = LUBRICATED_ZETA); for each, the RMS, kurtosis, crest factor, the band of largest kurtosis
  and the dominant impact interval there (autocorrelation of the squared envelope,
  bearing_runs.time_indicators) beside the
  interval the paper states, into results/paper_time_domain.md, and the paper's panel (b), a 50 ms
  window, for both models into results/paper_time_domain.png.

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
    DEFAULT_FMU, DEFECTS, LUBRICATED, LUBRICATED_ZETA, ROOT, fault_line, simulate, steady_part,
    time_indicators)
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
# The interval each case is read at (the characteristic period whose impacts it shows), and the
# interval the paper states for it (Figs. 7, 9, 11, 13).
INTERVAL_OF = {"healthy": ("1/f_c", "frequency.cage", 1.0, "0.087 s (one roller revolution)"),
               "outer": ("1/f_o", "frequency.outerRacePass", 1.0, "5.15 ms"),
               "inner": ("1/f_i", "frequency.innerRacePass", 1.0, "3.742 ms"),
               "roller": ("1/f_r", "frequency.rollerSpin", 1.0, "0.0105 s (cycles of 0.084 s)")}


def run(case):
    defect, track = case[:2]
    lubricated = len(case) > 2
    start = {**DEFECTS[defect], **(TRACK if track else {}), **(LUBRICATED if lubricated else {})}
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


def time_domain(results) -> str:
    """The table and the panel-(b) figure of both damping models (module docstring)."""
    rows = ["| case | damping | RMS [m/s²] | kurtosis | crest factor | band of largest kurtosis: "
            "kurtosis | impact interval (autocorrelation) | read at | paper states |",
            "|---|---|---|---|---|---|---|---|---|"]
    fig, axes = plt.subplots(len(DEFECTS), 2, figsize=(11, 9), constrained_layout=True)
    for row, defect in enumerate(DEFECTS):
        for col, (label, key) in enumerate((("c_rr = 5 N·s/m (paper)", (defect, False)),
                                            (f"ζ = {LUBRICATED_ZETA} (lubricated)", (defect, False, "lub")))):
            result = results[key]
            signal, fs = steady_part(result, SIGNAL, DISCARD)
            name_, output, k, stated = INTERVAL_OF[defect]
            period = 1.0 / (k * float(result[output][-1]))
            ti = time_indicators(signal, fs, period)
            rows.append(f"| {defect} | {label} | {ti.rms:.3g} | {ti.kurtosis:.2f} | {ti.crest_factor:.2f} | "
                        f"{ti.band[0] / 1e3:g}-{ti.band[1] / 1e3:g} kHz: {ti.band_kurtosis:.1f} | {ti.interval * 1e3:.3f} ms ({ti.correlation:.2f}) | {name_} = {period * 1e3:.3f} ms "
                        f"| {stated} |")
            t = result["time"][result["time"] >= DISCARD]
            zoom = (t >= 0.5) & (t < 0.55)
            ax = axes[row, col]
            ax.plot(t[zoom], signal[zoom], lw=0.6)
            ax.set_title(f"{defect}, {label}: kurtosis {ti.kurtosis:.1f}", fontsize=9)
            ax.set_ylabel("a_z [m/s²]")
            if row == len(DEFECTS) - 1:
                ax.set_xlabel("time [s]")
    fig.suptitle("(b) outer-ring vertical acceleration, 0.50-0.55 s, 1590 rpm, smooth track")
    path = RESULTS / "paper_time_domain.png"
    fig.savefig(path, dpi=100)
    plt.close(fig)
    note = (f"{STOP - DISCARD:.1f} s analysed per run at 100 kHz; RMS, kurtosis (about the mean: 3 for "
            "Gaussian noise) and crest factor of the broadband signal; then, in the band of largest "
            "kurtosis of 0.5-3, 2-8 and 8-20 kHz (the kurtogram rule), that kurtosis and the impact "
            "interval: the largest autocorrelation of the squared envelope within ±3 % of the period "
            "read at.")
    table = "\n".join(rows) + "\n\n" + note + "\n"
    (RESULTS / "paper_time_domain.md").write_text(table)
    return table


def main() -> int:
    import argparse

    parser = argparse.ArgumentParser(
        description="The paper's cases (healthy, outer, inner, roller defect at 1590 rpm, smooth "
                    "and German low-disturbance track), Table 3 and the time-domain indicators; "
                    "writes results/paper_*.png, paper_table3.md, paper_time_domain.md/.png.")
    parser.parse_args()
    if not DEFAULT_FMU.is_file():
        print(f"{DEFAULT_FMU} not found: run `make demo` (or `make fmu`) first", file=sys.stderr)
        return 1
    cases = [(d, t) for t in (False, True) for d in DEFECTS]
    lubricated = [(d, False, "lub") for d in DEFECTS]
    lines, cage, results = {}, {}, {}
    started = time.perf_counter()
    progress = Progress(len(cases) + len(lubricated), "paper cases")
    with ProcessPoolExecutor(max_workers=2) as pool:
        for case, result, seconds in pool.map(run, cases + lubricated):
            progress.update()
            if len(case) > 2:
                results[case] = result
                continue
            results[case] = result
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
    rows = ["| quantity | theory (closed forms, Appendix A corrected) [Hz] | paper Table 3 [Hz] | simulated [Hz] | "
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
    print(time_domain(results))
    print(f"total {time.perf_counter() - started:.0f} s; figures and table in results/")
    return 0


if __name__ == "__main__":
    sys.exit(main())

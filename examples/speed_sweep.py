"""RMS of the outer-ring vertical acceleration against shaft speed, per defect, on a smooth track
and with track irregularity: the paper's Fig. 15.

Writes results/speed_sweep.csv (one row per run) and results/speed_sweep.png (two panels, smooth
and track, one line per defect). Runs are Dask tasks (examples/fmu_pool.py): a LocalCluster of
``--workers`` single-threaded processes, or the cluster at ``--scheduler tcp://host:port``, whose
workers may run anywhere (they are sent the FMU and the logger shim); ``--workers 0`` runs them
here, one by one, without Dask. ``--quick`` changes the defaults only (the cases, the duration and
the discarded start-up); ``--speeds``, ``--duration`` and ``--discard`` given explicitly apply.

Choices, and why:
- Defects as examples/paper_cases.py: Table 1's width 3.132 mm; the race defects at
  2π − 5.5 = 0.783 rad (the paper's 5.5 rad in our angle convention, docs/model.md §6); the roller
  defect on roller 1.
- Track cases: German low-disturbance spectrum (track.source = 2, seed 1) on a primary-suspension-
  like support (supportStiffness 1e6 N/m, supportDamping 1e4 N·s/m) instead of Table 1's
  2.5e9 N/m: a wheelset held that rigidly cannot follow millimetre irregularities and loses the
  wheel-rail contact (docs/model.md §5). The same seed gives the same track at every speed (§7).
  A run that loses the contact anyway is kept and flagged: wheelRailContactLost over the whole
  run, contactLostAfterDiscard over the analysed part (the figure marks these). In the default
  sweep every track run loses the contact in the start-up transient, and every track run at
  900 rpm and above loses it in the analysed part too (even on the soft support): read the
  track panel with that in mind.
- RMS over t >= 0.1 s (the start-up transient discarded) of the samples every
  ``--output-interval``; the mean is not removed (it is ~0 for an acceleration).

Run: .venv/bin/python examples/speed_sweep.py            (after `make fmu`; ~2 min on 2 cores)
     .venv/bin/python examples/speed_sweep.py --quick    (smoke test: 8 short runs)
"""

from __future__ import annotations

import argparse
import csv
import math
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import fmu_pool  # noqa: E402
from bearing_runs import DEFECTS, accept_negative_numbers  # noqa: E402

SIGNAL = "outerRing.acceleration.z"
TRACK = {**fmu_pool.TRACK, "track.seed": 1}
DEFAULT_SPEEDS = tuple(np.linspace(600, 2400, 7))
# The defaults (speeds, defects, duration [s], discard [s]) and --quick's; options given win.
DEFAULTS = {"speeds": DEFAULT_SPEEDS, "defects": tuple(DEFECTS), "duration": 0.6, "discard": 0.1}
QUICK = {"speeds": (900.0, 1800.0), "defects": ("healthy", "outer"), "duration": 0.05,
         "discard": 0.01}
COLUMNS = ("track", "defect", "speed_rpm", "shaftSpeed_rad_s", "rms_az", "wheelRailContactLost",
           "contactLostAfterDiscard",
           "status", "samples", "wall_s")


def grid(speeds_rpm, defects=tuple(DEFECTS), tracks=(False, True)):
    """Cases (track, defect, speed in rpm) in a fixed order."""
    return [(track, defect, float(rpm)) for track in tracks for defect in defects
            for rpm in speeds_rpm]


def start_values(case) -> dict:
    track, defect, rpm = case
    return {**DEFECTS[defect], **(TRACK if track else {}), "shaftSpeed": rpm * math.pi / 30}


def sweep(cases, client=None, fmu=fmu_pool.DEFAULT_FMU, duration=0.6, discard=0.1,
          output_interval=1e-5, progress=True) -> list[dict]:
    """One row per case (``COLUMNS``), in the order of ``cases``; ``client`` None: no Dask."""
    tasks = {case: dict(start_values=start_values(case), stop_time=duration,
                        step=output_interval, outputs=(SIGNAL,), discard=discard)
             for case in cases}
    rows = {}
    for case, result in fmu_pool.run_all(client, fmu, tasks, "speed sweep", progress):
        signal = result[SIGNAL]
        rows[case] = {"track": case[0], "defect": case[1], "speed_rpm": case[2],
                      "shaftSpeed_rad_s": case[2] * math.pi / 30,
                      "rms_az": float(np.sqrt(np.mean(signal ** 2))),
                      "wheelRailContactLost": result["wheelRailContactLost"],
                      "contactLostAfterDiscard": result["contactLostAfterDiscard"],
                      "status": result["status"], "samples": len(signal),
                      "wall_s": round(result["wall"], 2),
                      "fmu_loaded_from": result["fmu_loaded_from"]}  # not a CSV column
    return [rows[case] for case in cases]


def write_csv(rows, path: Path):
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=COLUMNS, extrasaction="ignore")
        writer.writeheader()
        for row in rows:
            writer.writerow({**row, "rms_az": repr(row["rms_az"]),
                             "shaftSpeed_rad_s": repr(row["shaftSpeed_rad_s"])})


def figure(rows, path: Path, duration: float, discard: float):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(11, 4.5), sharey=True, constrained_layout=True)
    for ax, track in zip(axes, (False, True)):
        for defect in DEFECTS:
            mine = [r for r in rows if r["track"] == track and r["defect"] == defect]
            if not mine:
                continue
            ax.plot([r["speed_rpm"] for r in mine], [r["rms_az"] for r in mine], "o-",
                    label=defect)
            lost = [r for r in mine if r["contactLostAfterDiscard"]]
            if lost:
                ax.plot([r["speed_rpm"] for r in lost], [r["rms_az"] for r in lost], "kx",
                        ms=9, label="_contact lost")
        ax.set(xlabel="shaft speed [rpm]",
               title="with track irregularity (German low, soft support)" if track
               else "smooth track (Table 1 support)")
        ax.set_yscale("log")
        ax.grid(True, which="both", alpha=0.3)
        if ax.lines:
            ax.legend()
    axes[0].set_ylabel("RMS of outer-ring a_z [m/s²]")
    fig.suptitle(f"Outer-ring vertical acceleration vs speed ({duration - discard:.2f} s after "
                 f"{discard:.2f} s; x = wheel-rail contact lost after {discard:.2f} s)")
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    # Not set when not given (None), so --quick can change the defaults without overriding them.
    parser.add_argument("--speeds", type=float, nargs="+", metavar="RPM",
                        help="shaft speeds [rpm] (default: 7 from 600 to 2400; with --quick: 900 "
                             "1800)")
    parser.add_argument("--duration", type=float,
                        help="simulated time [s] (default: 0.6; with --quick: 0.05)")
    parser.add_argument("--discard", type=float,
                        help="start-up discarded [s] (default: 0.1; with --quick: 0.01)")
    parser.add_argument("--output-interval", type=float, default=1e-5,
                        help="communication step = sampling interval [s]")
    parser.add_argument("--workers", type=int, default=2,
                        help="LocalCluster worker processes (0: run here without Dask)")
    parser.add_argument("--scheduler", help="tcp://host:port of an existing Dask scheduler")
    parser.add_argument("--fmu", type=Path, default=fmu_pool.DEFAULT_FMU)
    parser.add_argument("--out", type=Path, default=fmu_pool.ROOT / "results",
                        help="directory for speed_sweep.csv and speed_sweep.png")
    parser.add_argument("--quick", action="store_true",
                        help="smoke test: by default 2 speeds x (healthy, outer) x (smooth, "
                             "track), 0.05 s; options given still apply")
    args = accept_negative_numbers(parser).parse_args(argv)
    if not args.fmu.is_file():
        print(f"{args.fmu} not found: run `make fmu` first", file=sys.stderr)
        return 1
    defaults = QUICK if args.quick else DEFAULTS
    for name in ("speeds", "duration", "discard"):
        if getattr(args, name) is None:
            setattr(args, name, defaults[name])
    cases = grid(args.speeds, defaults["defects"])
    if args.workers == 0 and not args.scheduler:
        rows = sweep(cases, None, args.fmu, args.duration, args.discard, args.output_interval)
    else:
        with fmu_pool.open_client(args.scheduler, args.workers) as client:
            rows = sweep(cases, client, args.fmu, args.duration, args.discard,
                         args.output_interval)
    for where in sorted({row["fmu_loaded_from"] for row in rows}):
        print(f"FMU loaded from {where}")
    write_csv(rows, args.out / "speed_sweep.csv")
    figure(rows, args.out / "speed_sweep.png", args.duration, args.discard)
    for row in rows:
        print(f"{'track ' if row['track'] else 'smooth'} {row['defect']:8s} "
              f"{row['speed_rpm']:6.0f} rpm  RMS {row['rms_az']:10.4g} m/s²"
              f"{'  contact lost in start-up' if row['wheelRailContactLost'] else ''}"
              f"{', CONTACT LOST after it' if row['contactLostAfterDiscard'] else ''}"
              f"{'  ' + row['status'] if row['status'] != 'ok' else ''}")
    print(f"wrote {args.out / 'speed_sweep.csv'} and {args.out / 'speed_sweep.png'}")
    return 0 if all(row["status"] == "ok" for row in rows) else 2


if __name__ == "__main__":
    sys.exit(main())

"""A labelled synthetic dataset for bearing diagnosis, made with the AxleBoxBearing FMU.

Each run is one bearing condition: defect type (healthy / outer / inner / roller), defect width,
defect position, shaft speed, car-body load, track seed and contact damping ratio, taken as a full grid of the given
values or as ``--random N`` seeded draws from their ranges. Per run it stores the FMU's sensor
signals ``sensor.acceleration.y`` and ``.z`` (the housing acceleration through the accelerometer
and the anti-alias filter inside the FMU, docs/sensor.md) sampled at ``--sample-rate`` (the
communication step is 1/rate) after the first ``--discard`` seconds. The anti-alias cut-off is
0.4 x the sample rate unless ``--anti-alias-cutoff`` says otherwise (then the sample rate must be
at least 2.5 x the cut-off). Optional white Gaussian sensor noise, seeded by (``--noise-seed``, run
number), so reproducible and independent of the order in which runs finish: ``--noise-floor`` a
fixed RMS [m/s²] (a sensor's noise floor, the same in every run), or ``--snr-db`` (per channel:
noise power = mean square of the clean signal / 10^(SNR/10)).

Axes and what the numbers mean (``CONVENTIONS``, stored in every run and in dataset.json): X is
the shaft axis, Y horizontal, Z vertical up; the signals are the housing's acceleration in the
inertial frame, without gravity (docs/model.md §1, docs/sensor.md). The characteristic
frequencies are the kinematic (rigid-body, no-slip) values; the simulated rollers slip, so the
lines in the signals can sit up to about 1 % away from them. For this geometry the
varying-compliance frequency N_b·f_c equals the outer-race pass frequency f_o, so a noise-free
healthy signal already shows a line at f_o. Each run also stores the signal-to-noise ratio it got
(``snr_db_measured_y``/``_z``; null without noise).

Writes, under ``--out DIR``:
- ``DIR/plan.json``: the settings and the full list of runs (written first; a restart with other
  settings is refused rather than mixing two datasets);
- ``DIR/runs/<run_id>.npz``: ``time``, one array per signal, and ``metadata`` (a JSON string:
  the run's parameters, start values, the units of every signal, the axis conventions, the
  bearing geometry, the characteristic frequencies at the run's speed, the defect in words and
  numbers, the track source by name, the sensor, the noise model and the measured SNR, FMU GUID
  and version, status);
- ``DIR/metadata.csv``: one row per finished run, rebuilt from the run files;
- ``DIR/dataset.json``: what is common to all runs (settings, signals and units, conventions,
  geometry, sensor, noise model) and the counts: planned, finished, failed;
- ``DIR/failed.json``: the runs that failed, with the FMU's message. A failed run gets no run
  file and no label, is not counted as finished, makes the exit status non-zero (3), and is tried
  again by the next start of the same command.

``--dry-run`` prints the number of runs (and a summary) and writes nothing; every start prints
the number before it begins.

Restartable: a run is done iff its file exists, loads and belongs to this plan; a run file is
written to a temporary name and renamed, so an interrupted build leaves only whole files, and
running the same command again makes exactly the missing runs. Runs are Dask tasks on workers
that each reuse one loaded FMU (examples/fmu_pool.py): a LocalCluster of ``--workers`` processes,
or the cluster at ``--scheduler tcp://host:port``, whose workers may run anywhere (they are sent
the FMU and the logger shim; they need only the Python environment). ``--workers 0`` makes the
runs here, without Dask: the same bits.

``--quick`` changes the defaults only (one 3.132 mm defect of each type at 1590 rpm on a smooth
track, 0.05 s with 0.01 s discarded); an option given explicitly keeps its value.

Choices, and why:
- Track seed 0 means a smooth track on Table 1's support (read from the FMU); seed s >= 1 the
  German low-disturbance track with seed s on the soft support of the track cases (docs/model.md §5, as
  examples/paper_cases.py). The support values are in every metadata row.
- Position applies to race defects (outer: fixed in space; inner: at t = 0, turning with the
  shaft); a roller defect sits on roller 1 and has no position.
- Healthy runs have no width or position, so the grid makes one healthy run per
  (speed, load, track seed, damping ratio).
- Contact damping: the lubricated-contact model (contactDampingModel = dampingRatio) with
  ζ = bearing_runs.LUBRICATED_ZETA = 0.15 by default (the low end of the range a published
  stiffness-proportional bearing damping gives; README, "Contact damping") (``--damping-ratios`` sweeps it): with the paper's constant 5 N·s/m a
  loaded roller rings for ~80 ms, so the fault signals are Gaussian-like (kurtosis ≈ 3) and a
  diagnosis model trained on them learns what no accelerometer shows (README, "Contact
  damping"). ``--paper-damping`` gives the paper's constant instead. The model and ζ are in
  every metadata row.

Run: .venv/bin/python examples/make_dataset.py --out results/dataset           (grid, ~5 min)
     .venv/bin/python examples/make_dataset.py --out results/ds --random 200 --seed 7 --snr-db 20
     .venv/bin/python examples/make_dataset.py --out results/dataset_quick --quick
"""

from __future__ import annotations

import argparse
import csv
import itertools
import json
import math
import os
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import fmu_pool  # noqa: E402
from bearing_runs import LUBRICATED_ZETA, accept_negative_numbers  # noqa: E402

SIGNALS = ("sensor.acceleration.y", "sensor.acceleration.z")
UNITS = {"time": "s", "sensor.acceleration.y": "m/s2", "sensor.acceleration.z": "m/s2"}
# Read from the FMU once per run (at its end): characteristic frequencies at the run's speed and
# the defect shapes the FMU computed.
FREQUENCIES = ("frequency.shaft", "frequency.cage", "frequency.varyingCompliance",
               "frequency.outerRacePass", "frequency.innerRacePass", "frequency.rollerSpin")
CALCULATED = ("pitchDiameter", "outerRaceDefect.depth", "innerRaceDefect.depth")
GEOMETRY = ("rollerCount", "rollerDiameter", "rollerLength", "innerRacewayDiameter",
            "outerRacewayDiameter")
# The anti-alias cut-off as a fraction of the sample rate when not given (docs/sensor.md), and
# at most MAX_DEFAULT_CUTOFF: far above the accelerometer's bandwidth a cut-off changes nothing,
# and a pole above ~150 kHz would no longer be stable at the 1 µs substep.
CUTOFF_FRACTION = 0.4
MAX_DEFAULT_CUTOFF = 100e3
DEFECT_TYPES = ("healthy", "outer", "inner", "roller")
# 4: the run files hold the conventions and the measured SNR (a version-3 dataset lacks them).
PLAN_VERSION = 4
# What the signals and the frequencies mean, stated in every run and in dataset.json.
CONVENTIONS = {
    "axes": "X is the shaft axis, Y horizontal, Z vertical up (gravity along -Z); the race-defect "
            "position runs from +Y towards +Z (docs/model.md §1)",
    "signals": "sensor.acceleration.y and .z are the acceleration of the housing (outer-ring "
               "centre) along Y and Z in the inertial frame (the FMU's fixed axes; the support's "
               "frame is at rest in these runs), through the accelerometer and the anti-alias "
               "filter (docs/sensor.md)",
    "gravity": "not in the signals: they are the kinematic acceleration, as an AC-coupled "
               "accelerometer delivers it (no 1 g offset on Z); gravity acts on the bodies and "
               "so shapes the motion",
    "characteristic_frequencies": "kinematic values at the run's shaft speed: rigid-body, no-slip "
                                  "formulas (docs/model.md §10). The simulated rollers and cage "
                                  "slip, so the lines in the signals can sit up to about 1 % "
                                  "away from them (measured lines: docs/validation.md)",
    "healthy_bearing_line": "the varying-compliance frequency N_b·f_c (a roller passing the "
                            "load zone) equals the outer-race pass frequency f_o for this "
                            "geometry (docs/model.md §10), so a noise-free healthy signal shows "
                            "a line at f_o: a line at f_o alone does not mean an outer-race defect",
    "snr_db_measured": "per run and channel (snr_db_measured_y, snr_db_measured_z): 10·log10(mean "
                       "square of the clean signal / mean square of the noise added), over the "
                       "stored samples; null when no noise was added (or the noise is zero)",
}
COLUMNS = ("run_id", "defect", "width_m", "position_rad", "roller", "speed_rpm",
           "carBodyLoad_N", "track_seed", "contact_damping_model", "contact_damping_ratio",
           "track_source", "supportStiffness", "supportDamping",
           "sample_rate_hz", "sensor_bandwidth_hz", "anti_alias_cutoff_hz", "duration_s",
           "discard_s", "noise_model", "snr_db", "noise_floor", "noise_seed",
           "noise_std_y", "noise_std_z", "snr_db_measured_y", "snr_db_measured_z", "samples",
           "wheelRailContactLost",
           "contactLostAfterDiscard", "status",
           "fmu_guid", "fmu_version", "file", "start_values")


def start_values(run: dict, settings: dict) -> dict:
    """FMU start values of one run (a plan entry); the support is always given explicitly."""
    values = {"shaftSpeed": run["speed_rpm"] * math.pi / 30, "carBodyLoad": run["carBodyLoad_N"],
              **settings["table1_support"],
              "sensor.bandwidth": settings["sensor_bandwidth_hz"],
              "sensor.antiAliasCutoff": settings["anti_alias_cutoff_hz"]}
    defect = run["defect"]
    if defect in ("outer", "inner"):
        values[f"{defect}RaceDefect.width"] = run["width_m"]
        values[f"{defect}RaceDefect.angularPosition"] = run["position_rad"]
    elif defect == "roller":
        values["rollerDefect.width"] = run["width_m"]
        values["rollerDefect.roller"] = run["roller"]
    if run["track_seed"] > 0:
        values.update(fmu_pool.TRACK)
        values["track.seed"] = run["track_seed"]
    if run["contact_damping_ratio"] is None:
        values["contactDampingModel"] = 1  # the paper's constant contactDamping
    else:
        values["contactDampingModel"] = 2
        values["contactDampingRatio"] = run["contact_damping_ratio"]
    return values


def _condition(defect, width, position, speed, load, seed, zeta) -> dict:
    return {"defect": defect,
            "width_m": float(width) if defect != "healthy" else 0.0,
            "position_rad": float(position) if defect in ("outer", "inner") else None,
            "roller": 1 if defect == "roller" else None,
            "speed_rpm": float(speed), "carBodyLoad_N": float(load), "track_seed": int(seed),
            "contact_damping_ratio": None if zeta is None else float(zeta)}


def grid_conditions(defects, widths, positions, speeds, loads, seeds, zetas=(LUBRICATED_ZETA,)) -> list[dict]:
    """The full grid; a damping ratio of None is the paper's constant damping."""
    conditions, seen = [], set()
    for defect, width, position, speed, load, seed, zeta in itertools.product(
            defects, widths, positions, speeds, loads, seeds, zetas):
        condition = _condition(defect, width, position, speed, load, seed, zeta)
        key = json.dumps(condition, sort_keys=True)
        if key not in seen:
            seen.add(key)
            conditions.append(condition)
    return conditions


def random_conditions(n, seed, defects, widths, speeds, loads, seeds, zetas=(LUBRICATED_ZETA,)) -> list[dict]:
    """``n`` draws: defect and track seed from the lists; width, speed and load uniform in the
    range of the given values; position uniform in [0, 2π); damping ratio from the list."""
    rng = np.random.default_rng(seed)
    conditions = []
    for _ in range(n):
        defect = defects[rng.integers(len(defects))]
        width = rng.uniform(min(widths), max(widths))
        position = rng.uniform(0.0, 2 * math.pi)
        speed = rng.uniform(min(speeds), max(speeds))
        load = rng.uniform(min(loads), max(loads))
        track = seeds[rng.integers(len(seeds))]
        zeta = zetas[rng.integers(len(zetas))] if len(zetas) > 1 else zetas[0]
        conditions.append(_condition(defect, width, position, speed, load, track, zeta))
    return conditions


def make_plan(conditions, settings: dict) -> dict:
    runs = [{"run_id": f"run{i:05d}", **c} for i, c in enumerate(conditions)]
    return {"version": PLAN_VERSION, "settings": settings, "runs": runs}


def _atomic_write(path: Path, write):
    """``write(file)`` into a temporary file beside ``path``, then rename it over ``path``."""
    temporary = path.with_name(f".{path.name}.tmp{os.getpid()}")
    try:
        with open(temporary, "wb") as f:
            write(f)
            f.flush()
            os.fsync(f.fileno())
        os.replace(temporary, path)
    finally:
        if temporary.exists():
            temporary.unlink()


def snr_noise(signal, snr_db: float, rng):
    """White Gaussian noise for ``signal``, of power mean(signal²) / 10^(snr_db/10), and its
    standard deviation."""
    power = float(np.mean(signal ** 2))
    std = math.sqrt(power / 10 ** (snr_db / 10))
    return std * rng.standard_normal(len(signal)), std


def snr_db_measured(clean, noise):
    """10·log10(mean square of ``clean`` / mean square of ``noise``); None without noise."""
    if noise is None:
        return None
    signal_power, noise_power = float(np.mean(clean ** 2)), float(np.mean(noise ** 2))
    if noise_power == 0 or signal_power == 0:
        return None
    return 10 * math.log10(signal_power / noise_power)


def noise_model(settings: dict) -> dict:
    """The noise model in words and numbers (stored in every run and in dataset.json)."""
    if settings["noise_floor"] is not None:
        return {"kind": "floor", "description": "white Gaussian, the same RMS in every run and channel",
                "rms_m_s2": settings["noise_floor"], "seed": settings["noise_seed"]}
    if settings["snr_db"] is not None:
        return {"kind": "snr", "description": "white Gaussian, power = mean square of the clean "
                "signal / 10^(SNR/10), per run and channel", "snr_db": settings["snr_db"],
                "seed": settings["noise_seed"]}
    return {"kind": "none", "description": "no noise added"}


def describe_defect(run: dict, info: dict) -> dict:
    """The run's defect in words and numbers."""
    defect, width = run["defect"], run["width_m"]
    if defect == "healthy":
        return {"type": "healthy", "text": "no defect"}
    numbers = {"type": defect, "width_m": width}
    if defect in ("outer", "inner"):
        depth = info[f"{defect}RaceDefect.depth"]
        numbers.update(position_rad=run["position_rad"], depth_m=depth)
        where = ("fixed in space" if defect == "outer" else "at t = 0, turning with the shaft")
        text = (f"{defect}-race defect {width * 1e3:.3f} mm wide, {depth * 1e6:.1f} um deep, at "
                f"{run['position_rad']:.4f} rad from +Y towards +Z ({where}; the load-zone centre "
                f"is at pi/2)")
    else:
        numbers["roller"] = run["roller"]
        text = f"roller defect {width * 1e3:.3f} mm wide on roller {run['roller']}"
    return {**numbers, "text": text}


def run_record(run: dict, result: dict, settings: dict) -> tuple[dict, dict]:
    """The arrays and the metadata of one finished run (noise added here, seeded per run)."""
    arrays = {"time": result["time"]}
    noise, measured = {}, {}
    snr, floor = settings["snr_db"], settings["noise_floor"]
    rng = np.random.default_rng([settings["noise_seed"], int(run["run_id"][3:])])
    for name in SIGNALS:
        clean = result[name]
        if floor is not None:
            added, noise[name] = floor * rng.standard_normal(len(clean)), floor
        elif snr is not None:
            added, noise[name] = snr_noise(clean, snr, rng)
        else:
            added, noise[name] = None, 0.0
        arrays[name] = clean if added is None else clean + added
        measured[name] = snr_db_measured(clean, added)
    values = start_values(run, settings)
    info = {name: float(result[name][-1]) for name in FREQUENCIES + CALCULATED}
    metadata = {
        **run,
        "units": UNITS,
        "conventions": CONVENTIONS,
        "geometry": {**settings["geometry"], "pitchDiameter": info["pitchDiameter"]},
        "geometry_unit": "m (rollerCount: a number)",
        "characteristic_frequencies_hz": {name.split(".")[1]: info[name] for name in FREQUENCIES},
        "defect_description": describe_defect(run, info),
        "track_source": settings["track_items"][str(values.get("track.source", 1))],
        "sensor": {"bandwidth_hz": settings["sensor_bandwidth_hz"],
                   "anti_alias_cutoff_hz": settings["anti_alias_cutoff_hz"],
                   "model": "2nd-order Butterworth accelerometer x 4th-order Butterworth "
                            "anti-alias low-pass (docs/sensor.md)"},
        "noise": noise_model(settings),
        "contact_damping_model": "constant" if run["contact_damping_ratio"] is None else "dampingRatio",
        "supportStiffness": values["supportStiffness"],
        "supportDamping": values["supportDamping"],
        "sample_rate_hz": settings["sample_rate_hz"], "duration_s": settings["duration_s"],
        "sensor_bandwidth_hz": settings["sensor_bandwidth_hz"],
        "anti_alias_cutoff_hz": settings["anti_alias_cutoff_hz"],
        "discard_s": settings["discard_s"], "noise_model": noise_model(settings)["kind"],
        "snr_db": snr, "noise_floor": floor, "noise_seed": settings["noise_seed"],
        "noise_std_y": noise[SIGNALS[0]], "noise_std_z": noise[SIGNALS[1]],
        "snr_db_measured_y": measured[SIGNALS[0]], "snr_db_measured_z": measured[SIGNALS[1]],
        "samples": len(result["time"]),
        "wheelRailContactLost": bool(result["wheelRailContactLost"]),
        "contactLostAfterDiscard": bool(result["contactLostAfterDiscard"]),
        "status": result["status"],
        "fmu_guid": settings["fmu_guid"], "fmu_version": settings["fmu_version"],
        "file": f"runs/{run['run_id']}.npz", "start_values": values,
    }
    return arrays, metadata


def write_run(out: Path, arrays: dict, metadata: dict):
    def write(f):
        np.savez(f, metadata=np.array(json.dumps(metadata, sort_keys=True)), **arrays)

    _atomic_write(out / metadata["file"], write)


def load_run(out: Path, run: dict):
    """(arrays, metadata) of a finished run of this plan, or None if it is not done."""
    path = out / "runs" / f"{run['run_id']}.npz"
    if not path.is_file():
        return None
    try:
        with np.load(path, allow_pickle=False) as data:
            metadata = json.loads(str(data["metadata"]))
            arrays = {name: data[name] for name in ("time",) + SIGNALS}
    except Exception:  # a damaged file (say, copied half-way) is not a finished run
        return None
    if any(metadata.get(k) != v for k, v in run.items()):
        return None
    if any(len(a) != metadata["samples"] for a in arrays.values()):
        return None
    return arrays, metadata


def write_metadata_table(out: Path, plan: dict) -> int:
    """Rebuilds DIR/metadata.csv from the run files; returns the number of finished runs."""
    rows = []
    for run in plan["runs"]:
        loaded = load_run(out, run)
        if loaded is not None:
            rows.append(loaded[1])

    def write(f):
        import io

        text = io.StringIO()
        writer = csv.DictWriter(text, fieldnames=COLUMNS, extrasaction="ignore")
        writer.writeheader()
        for row in rows:
            writer.writerow({k: ("" if row.get(k) is None else
                                 json.dumps(row[k], sort_keys=True) if k == "start_values" else
                                 repr(row[k]) if isinstance(row[k], float) else row[k])
                             for k in COLUMNS})
        f.write(text.getvalue().encode())

    _atomic_write(out / "metadata.csv", write)
    return len(rows)


def _open_plan(out: Path, plan: dict):
    path = out / "plan.json"
    if path.is_file():
        existing = json.loads(path.read_text())
        if existing != plan:
            raise SystemExit(f"{out} holds a dataset made with other settings or runs "
                             f"({path}); use another --out, or delete it to start over")
        return
    (out / "runs").mkdir(parents=True, exist_ok=True)
    _atomic_write(path, lambda f: f.write(json.dumps(plan, indent=1, sort_keys=True).encode()))


def _write_json(path: Path, value):
    _atomic_write(path, lambda f: f.write(json.dumps(value, indent=1, sort_keys=True).encode()))


def write_summary(out: Path, plan: dict, finished: int, failed: dict):
    """DIR/failed.json (the runs that failed, with the FMU's message) and DIR/dataset.json."""
    settings = plan["settings"]
    _write_json(out / "failed.json", [{**run, "status": failed[run["run_id"]]}
                                      for run in plan["runs"] if run["run_id"] in failed])
    _write_json(out / "dataset.json", {
        "signals": list(SIGNALS), "units": UNITS, "conventions": CONVENTIONS,
        "geometry": settings["geometry"],
        "geometry_unit": "m (rollerCount: a number)",
        "sensor": {"bandwidth_hz": settings["sensor_bandwidth_hz"],
                   "anti_alias_cutoff_hz": settings["anti_alias_cutoff_hz"]},
        "noise": noise_model(settings), "settings": settings,
        "runs_planned": len(plan["runs"]), "runs_finished": finished,
        "runs_failed": sorted(failed), "metadata_table": "metadata.csv", "run_files": "runs/"})


def build(out: Path, plan: dict, client=None, fmu=fmu_pool.DEFAULT_FMU, stop_after=None,
          progress=True) -> dict:
    """Makes the runs of ``plan`` not yet in ``out`` (failed ones included: they are tried
    again); returns counts (done before, made, failed, finished, total) and ``loaded_from``
    ({FMU file a run loaded: number of runs})."""
    out = Path(out)
    _open_plan(out, plan)
    settings = plan["settings"]
    todo = [run for run in plan["runs"] if load_run(out, run) is None]
    before = len(plan["runs"]) - len(todo)
    step = 1.0 / settings["sample_rate_hz"]
    tasks = {run["run_id"]: dict(start_values=start_values(run, settings),
                                 stop_time=settings["duration_s"], step=step,
                                 outputs=SIGNALS + FREQUENCIES + CALCULATED,
                                 discard=settings["discard_s"])
             for run in todo}
    by_id = {run["run_id"]: run for run in todo}
    made, failed, loaded_from = 0, {}, {}
    results = fmu_pool.run_all(client, fmu, tasks, f"dataset ({before} done before)", progress)
    try:
        for run_id, result in results:
            where = result["fmu_loaded_from"]
            loaded_from[where] = loaded_from.get(where, 0) + 1
            if result["status"] == "ok":
                write_run(out, *run_record(by_id[run_id], result, settings))
                made += 1
            else:
                failed[run_id] = result["status"]
            if stop_after is not None and made + len(failed) >= stop_after:
                break
    finally:
        results.close()
        finished = write_metadata_table(out, plan)
        write_summary(out, plan, finished, failed)
    return {"before": before, "made": made, "failed": failed, "finished": finished,
            "total": len(plan["runs"]), "loaded_from": loaded_from}


def fmu_identity(fmu) -> dict:
    """GUID, version, Table 1's support and geometry (start values) and the track-source names,
    from the FMU's model description."""
    from fmpy import read_model_description

    md = read_model_description(str(fmu), validate=False)
    start = {v.name: v.start for v in md.modelVariables}
    track = next(t for t in md.typeDefinitions if t.name == "TrackSource")
    return {"fmu_guid": md.guid, "fmu_version": md.version,
            "table1_support": {k: float(start[k]) for k in ("supportStiffness", "supportDamping")},
            "geometry": {k: (int(start[k]) if k == "rollerCount" else float(start[k]))
                         for k in GEOMETRY},
            "track_items": {str(item.value): item.name for item in track.items}}


# The defaults of the options that --quick changes, and its values; an option given explicitly
# wins over both (the parser leaves these unset when not given: ``apply_defaults``).
DEFAULTS = {"widths": [1e-3, 2e-3, 3.132e-3], "positions": [math.pi / 2, 2 * math.pi - 5.5],
            "speeds": [1200.0, 1590.0, 2000.0], "loads": [21250.0], "track_seeds": [0, 1],
            "duration": 0.6, "discard": 0.1}
QUICK = {"widths": [3.132e-3], "positions": [2 * math.pi - 5.5], "speeds": [1590.0],
         "loads": [21250.0], "track_seeds": [0], "duration": 0.05, "discard": 0.01}


def _default(name: str) -> str:
    def show(value):
        return " ".join(f"{v:g}" for v in value) if isinstance(value, list) else f"{value:g}"

    return f"default: {show(DEFAULTS[name])}; with --quick: {show(QUICK[name])}"


def apply_defaults(args):
    """Sets each option of ``DEFAULTS`` that was not given: to ``QUICK``'s value with --quick."""
    for name, value in DEFAULTS.items():
        if not hasattr(args, name):
            value = QUICK[name] if args.quick else value
            setattr(args, name, list(value) if isinstance(value, list) else value)
    return args


def parser() -> argparse.ArgumentParser:
    class Formatter(argparse.RawDescriptionHelpFormatter, argparse.ArgumentDefaultsHelpFormatter):
        pass

    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0], formatter_class=Formatter,
                                epilog="Every start prints the number of runs first; --dry-run "
                                       "prints it and stops.")
    accept_negative_numbers(p)
    p.add_argument("--out", type=Path, required=True, help="dataset directory")
    p.add_argument("--defects", nargs="+", choices=DEFECT_TYPES, default=list(DEFECT_TYPES))
    unset = argparse.SUPPRESS  # not given: apply_defaults
    p.add_argument("--widths", type=float, nargs="+", default=unset, metavar="M",
                   help=f"defect widths [m] (random: their range; {_default('widths')})")
    p.add_argument("--positions", type=float, nargs="+", default=unset, metavar="RAD",
                   help="race-defect positions [rad] (random: uniform in [0, 2π); "
                        f"{_default('positions')})")
    p.add_argument("--speeds", type=float, nargs="+", default=unset, metavar="RPM",
                   help=f"shaft speeds [rpm] (random: their range; {_default('speeds')})")
    p.add_argument("--loads", type=float, nargs="+", default=unset, metavar="N",
                   help=f"car-body loads [N] (random: their range; {_default('loads')})")
    p.add_argument("--track-seeds", type=int, nargs="+", default=unset, metavar="S",
                   help="track seeds; 0 = smooth track (random: drawn from the list; "
                        f"{_default('track_seeds')})")
    p.add_argument("--damping-ratios", type=float, nargs="+", default=[LUBRICATED_ZETA], metavar="ZETA",
                   help="contact damping ratios zeta (lubricated-contact model), a grid dimension")
    p.add_argument("--paper-damping", action="store_true",
                   help="the paper's constant contact damping (5 N s/m) instead of --damping-ratios")
    p.add_argument("--random", type=int, metavar="N", help="N random draws instead of the grid")
    p.add_argument("--seed", type=int, default=0, help="seed of the random draws")
    p.add_argument("--duration", type=float, default=unset,
                   help=f"simulated time per run [s] ({_default('duration')})")
    p.add_argument("--discard", type=float, default=unset,
                   help=f"start-up not stored [s] ({_default('discard')})")
    p.add_argument("--sample-rate", type=float, default=20000.0, help="samples per second [Hz]")
    p.add_argument("--anti-alias-cutoff", type=float, metavar="HZ",
                   help="the sensor's anti-alias cut-off [Hz] (default: 0.4 x --sample-rate, at "
                        "most 100 kHz)")
    p.add_argument("--sensor-bandwidth", type=float, default=20000.0, metavar="HZ",
                   help="the accelerometer's -3 dB bandwidth [Hz]")
    noise = p.add_mutually_exclusive_group()
    noise.add_argument("--noise-floor", type=float, metavar="RMS",
                       help="add white sensor noise of this fixed RMS [m/s2], the same in every run")
    noise.add_argument("--snr-db", type=float, help="add white sensor noise at this SNR [dB], per run")
    p.add_argument("--noise-seed", type=int, default=0, help="seed of the noise")
    p.add_argument("--dry-run", action="store_true",
                   help="print the number of runs and a summary, write nothing")
    p.add_argument("--workers", type=int, default=2,
                   help="LocalCluster worker processes (0: run here without Dask)")
    p.add_argument("--scheduler", help="tcp://host:port of an existing Dask scheduler")
    p.add_argument("--fmu", type=Path, default=fmu_pool.DEFAULT_FMU)
    p.add_argument("--quick", action="store_true",
                   help="smoke test: other defaults (see each option), 4 runs "
                        "(healthy/outer/inner/roller) of 0.05 s; options given still apply")
    p.add_argument("--stop-after", type=int, metavar="K",
                   help="(for tests) stop after making K runs, as if interrupted")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    return p


def plan_from_args(args) -> dict:
    apply_defaults(args)
    zetas = [None] if args.paper_damping else args.damping_ratios
    bad = [z for z in zetas if z is not None and not 0.0 <= z <= 1.0]
    if bad:
        raise SystemExit(f"--damping-ratios must lie in [0, 1], not {bad}")
    if args.random is not None:
        conditions = random_conditions(args.random, args.seed, args.defects, args.widths,
                                       args.speeds, args.loads, args.track_seeds, zetas)
    else:
        conditions = grid_conditions(args.defects, args.widths, args.positions, args.speeds,
                                     args.loads, args.track_seeds, zetas)
    if not (args.sample_rate > 0 and math.isfinite(args.sample_rate)):
        raise SystemExit(f"--sample-rate must be a positive number of Hz, not {args.sample_rate}")
    cutoff = args.anti_alias_cutoff if args.anti_alias_cutoff is not None else \
        min(CUTOFF_FRACTION * args.sample_rate, MAX_DEFAULT_CUTOFF)
    if args.sample_rate < cutoff / CUTOFF_FRACTION * (1 - 1e-12):
        raise SystemExit(
            f"--sample-rate {args.sample_rate:g} Hz cannot carry the band up to "
            f"--anti-alias-cutoff {cutoff:g} Hz: it needs at least {cutoff / CUTOFF_FRACTION:g} Hz "
            f"({1 / CUTOFF_FRACTION:g} x the cut-off, so the filter has attenuated what would alias); "
            f"raise the sample rate or lower the cut-off")
    if args.noise_floor is not None and not args.noise_floor >= 0:
        raise SystemExit(f"--noise-floor must be an RMS >= 0 in m/s2, not {args.noise_floor}")
    settings = {"sample_rate_hz": args.sample_rate, "duration_s": args.duration,
                "discard_s": args.discard, "snr_db": args.snr_db, "noise_floor": args.noise_floor,
                "noise_seed": args.noise_seed, "sensor_bandwidth_hz": args.sensor_bandwidth,
                "anti_alias_cutoff_hz": cutoff, "signals": list(SIGNALS),
                **fmu_identity(args.fmu), "random": args.random,
                "seed": args.seed if args.random is not None else None}
    return make_plan(conditions, settings)


def summary(plan: dict) -> str:
    """One line: how many runs, of what."""
    runs = plan["runs"]
    by_defect = {d: sum(r["defect"] == d for r in runs) for d in DEFECT_TYPES}
    speeds = sorted({r["speed_rpm"] for r in runs})
    s = plan["settings"]
    return (f"{len(runs)} runs ({', '.join(f'{n} {d}' for d, n in by_defect.items() if n)}; "
            f"{len(speeds)} speed(s)), {s['duration_s']:g} s each at {s['sample_rate_hz']:g} Hz "
            f"(anti-alias cut-off {s['anti_alias_cutoff_hz']:g} Hz)")


def main(argv=None) -> int:
    args = parser().parse_args(argv)
    if not args.fmu.is_file():
        print(f"{args.fmu} not found: run `make fmu` first", file=sys.stderr)
        return 1
    plan = plan_from_args(args)
    print(f"{args.out}: {summary(plan)}", flush=True)
    if args.dry_run:
        return 0
    progress = not args.no_progress
    if args.workers == 0 and not args.scheduler:
        counts = build(args.out, plan, None, args.fmu, args.stop_after, progress)
    else:
        with fmu_pool.open_client(args.scheduler, args.workers) as client:
            counts = build(args.out, plan, client, args.fmu, args.stop_after, progress)
    for where, n in sorted(counts["loaded_from"].items()):
        print(f"FMU loaded from {where} ({n} run(s))")
    print(f"{args.out}: {counts['finished']}/{counts['total']} runs finished "
          f"({counts['before']} before, {counts['made']} made now); "
          f"metadata in {args.out / 'metadata.csv'}")
    if counts["failed"]:
        print(f"{len(counts['failed'])} run(s) FAILED, listed in {args.out / 'failed.json'} (not "
              f"labelled, not counted; the same command tries them again):", file=sys.stderr)
        for run_id, status in sorted(counts["failed"].items()):
            print(f"  {run_id}: {status}", file=sys.stderr)
    return 0 if counts["finished"] == counts["total"] else 3


if __name__ == "__main__":
    sys.exit(main())

"""The user's workbench: the Dask speed sweep (examples/speed_sweep.py), the restartable dataset
builder (examples/make_dataset.py) and the FMU reuse they share (examples/fmu_pool.py).

Short runs only (≤ 0.05 s simulated each). Values are compared bit for bit: every run is
deterministic, whichever worker makes it and in whatever order.
"""

from __future__ import annotations

import csv
import json
import math
import subprocess
import sys

import numpy as np
import pytest

import fmu_pool
import make_dataset
import speed_sweep
from bearing_runs import simulate

SCRIPT = fmu_pool.ROOT / "examples" / "make_dataset.py"


def test_speed_sweep_on_two_dask_workers_equals_the_sequential_sweep(fmu_path):
    cases = [(False, "outer", 900.0), (False, "outer", 2100.0),
             (True, "roller", 900.0), (True, "roller", 2100.0)]
    options = dict(fmu=fmu_path, duration=0.05, discard=0.01, progress=False)
    sequential = speed_sweep.sweep(cases, None, **options)
    with fmu_pool.open_client(None, workers=2) as client:
        parallel = speed_sweep.sweep(cases, client, **options)
        # Each worker process loaded the FMU once and reused it: its runs count 1, 2, ...
        runs = fmu_pool.run_all(client, fmu_path, {
            i: dict(start_values={}, stop_time=1e-4, step=1e-5, outputs=("cageSpeed",))
            for i in range(6)}, progress=False)
        per_worker = {}
        for _, result in runs:
            per_worker.setdefault(result["pid"], []).append(result["instance_runs"])
    for s, p in zip(sequential, parallel):
        print(s["track"], s["defect"], s["speed_rpm"], s["rms_az"], p["rms_az"])
        assert s["status"] == p["status"] == "ok"
        assert p["rms_az"] == s["rms_az"], (s, p)
        assert p["wheelRailContactLost"] == s["wheelRailContactLost"]
        assert p["contactLostAfterDiscard"] == s["contactLostAfterDiscard"]
        assert p["samples"] == s["samples"] == 4001
    assert len(set(r["rms_az"] for r in sequential)) == 4  # four different runs
    assert len(per_worker) == 2, per_worker
    for counts in per_worker.values():
        # 4 sweep runs came before on the two workers; numbering goes on without restarting
        assert counts == sorted(counts) and len(set(counts)) == len(counts), per_worker
    assert sum(max(c) for c in per_worker.values()) == 4 + 6


def _build(out, *options, stop_after=None):
    """make_dataset.py in a subprocess on a 2-worker LocalCluster."""
    command = [sys.executable, str(SCRIPT), "--out", str(out), "--workers", "2", "--no-progress",
               *options] + (["--stop-after", str(stop_after)] if stop_after else [])
    return subprocess.run(command, capture_output=True, text=True, timeout=120)


def _rows(out):
    with open(out / "metadata.csv", newline="") as f:
        return list(csv.DictReader(f))


def _arrays(out, row):
    with np.load(out / row["file"], allow_pickle=False) as data:
        return {k: data[k] for k in data.files}


# The dataset of tests (b) and (c): 4 defect types at 1590 rpm, 0.05 s (0.04 s kept) at 100 kHz.
DATASET = ["--quick", "--sample-rate", "100000"]
SNR = ["--snr-db", "20", "--noise-seed", "5"]


@pytest.fixture(scope="module")
def reference(fmu_path, tmp_path_factory):
    """Uninterrupted builds, in this process and without Dask: noisy and noise-free."""
    out = tmp_path_factory.mktemp("reference")
    assert make_dataset.main(["--out", str(out / "noisy"), "--workers", "0", "--no-progress",
                              *DATASET, *SNR]) == 0
    assert make_dataset.main(["--out", str(out / "clean"), "--workers", "0", "--no-progress",
                              *DATASET]) == 0
    return out / "noisy", out / "clean"


def test_interrupted_and_restarted_dataset_equals_the_uninterrupted_one(reference, tmp_path):
    out = tmp_path / "restarted"
    first = _build(out, *DATASET, *SNR, stop_after=2)
    assert first.returncode == 3, first.stderr  # stopped before the end
    assert len(_rows(out)) == 2 and len(list((out / "runs").glob("*.npz"))) == 2
    # A damaged run file (a copy broken off, say) is not a finished run: it is made again.
    missing = sorted({f"run{i:05d}.npz" for i in range(4)} -
                     {p.name for p in (out / "runs").glob("*.npz")})
    (out / "runs" / missing[0]).write_bytes(b"PK\x03\x04 not a whole file")
    # Another dataset in the same directory is refused, the files untouched.
    other = _build(out, *DATASET, "--snr-db", "10")
    assert other.returncode != 0 and "other settings" in other.stderr
    second = _build(out, *DATASET, *SNR)
    assert second.returncode == 0, second.stderr
    assert "2 before, 2 made now" in second.stdout, second.stdout
    # Nothing left to do: a third start makes nothing.
    assert "4 before, 0 made now" in _build(out, *DATASET, *SNR).stdout

    ref_rows, rows = _rows(reference[0]), _rows(out)
    assert [r["run_id"] for r in rows] == [r["run_id"] for r in ref_rows] == \
        [f"run{i:05d}" for i in range(4)]
    assert not list((out / "runs").glob(".*"))  # no temporary files left
    for ref_row, row in zip(ref_rows, rows):
        assert row == ref_row
        ref, mine = _arrays(reference[0], ref_row), _arrays(out, row)
        assert sorted(mine) == ["metadata", "sensor.acceleration.y",
                                "sensor.acceleration.z", "time"]
        for name in ("time", "sensor.acceleration.y", "sensor.acceleration.z"):
            assert mine[name].tobytes() == ref[name].tobytes(), (row["run_id"], name)
            assert len(mine[name]) == int(row["samples"]) == 4001
        # The file's own metadata is its table row.
        metadata = json.loads(str(mine["metadata"]))
        assert metadata["run_id"] == row["run_id"] and metadata["file"] == row["file"]
        assert metadata["defect"] == row["defect"] and metadata["status"] == row["status"] == "ok"
        assert repr(metadata["width_m"]) == row["width_m"]
        assert metadata["fmu_guid"] == row["fmu_guid"] and row["fmu_guid"].startswith("{")
        assert json.loads(row["start_values"]) == metadata["start_values"]
    assert {r["defect"] for r in rows} == {"healthy", "outer", "inner", "roller"}


def check_dataset_json(dataset, runs=4):
    """dataset.json of a DATASET build with SNR noise: counts, units, sensor, noise, geometry,
    conventions (also used by test_remote_cluster.py)."""
    assert dataset["runs_planned"] == dataset["runs_finished"] == runs
    assert dataset["runs_failed"] == []
    assert dataset["units"] == {"time": "s", "sensor.acceleration.y": "m/s2", "sensor.acceleration.z": "m/s2"}
    assert dataset["sensor"] == {"bandwidth_hz": 20000.0, "anti_alias_cutoff_hz": 40000.0}
    assert dataset["noise"]["kind"] == "snr" and dataset["noise"]["snr_db"] == 20.0
    assert isinstance(dataset["geometry"]["rollerCount"], int) and dataset["geometry"]["rollerCount"] == 17
    check_conventions(dataset["conventions"])


def check_conventions(conventions):
    """The stated axes, gravity, frequency and SNR conventions, as docs/model.md and docs/sensor.md
    say."""
    assert conventions == make_dataset.CONVENTIONS
    assert "Y horizontal, Z vertical up" in conventions["axes"]
    assert "inertial frame" in conventions["signals"] and "housing" in conventions["signals"]
    assert conventions["gravity"].startswith("not in the signals")
    frequencies = conventions["characteristic_frequencies"]
    assert "kinematic" in frequencies and "no-slip" in frequencies and "slip" in frequencies
    assert "1 %" in frequencies
    healthy = conventions["healthy_bearing_line"]
    assert "N_b·f_c" in healthy and "equals the outer-race pass frequency f_o" in healthy
    assert "10·log10" in conventions["snr_db_measured"]
    assert "null" in conventions["snr_db_measured"]


def check_run_metadata(m, arrays):
    """One run's metadata of a DATASET build with SNR noise: each field present and typed, and
    the values of Table 1 at 1590 rpm (also used by test_remote_cluster.py)."""
    assert set(m["units"]) == set(arrays) - {"metadata"}
    geometry = m["geometry"]
    assert geometry["rollerCount"] == 17 and isinstance(geometry["rollerCount"], int)
    for key in ("rollerDiameter", "rollerLength", "innerRacewayDiameter", "outerRacewayDiameter",
                "pitchDiameter"):
        assert isinstance(geometry[key], float) and 0 < geometry[key] < 1, key
    assert abs(geometry["pitchDiameter"] - 0.19) < 1e-12
    f = m["characteristic_frequencies_hz"]
    assert sorted(f) == sorted(["shaft", "cage", "varyingCompliance", "outerRacePass",
                                "innerRacePass", "rollerSpin"])
    assert abs(f["shaft"] - 1590 / 60) < 1e-9 and abs(f["outerRacePass"] - 194.426) < 0.01
    # What conventions["healthy_bearing_line"] states: N_b f_c = f_vc = f_o.
    assert f["varyingCompliance"] == pytest.approx(f["outerRacePass"], rel=1e-12)
    assert f["outerRacePass"] == pytest.approx(geometry["rollerCount"] * f["cage"], rel=1e-12)
    d = m["defect_description"]
    assert d["type"] == m["defect"] and isinstance(d["text"], str) and d["text"]
    if m["defect"] in ("outer", "inner"):
        assert d["depth_m"] == pytest.approx({"outer": 83.31e-6, "inner": 109.62e-6}[m["defect"]], abs=0.02e-6)
        assert "mm wide" in d["text"] and "um deep" in d["text"]
    assert m["track_source"] == "none"
    assert m["sensor"]["anti_alias_cutoff_hz"] == 40000.0 and m["noise"]["kind"] == "snr"
    check_conventions(m["conventions"])
    for axis in "yz":
        assert abs(m[f"snr_db_measured_{axis}"] - 20.0) < 0.5, (m["run_id"], axis)
    assert m["status"] == "ok"


def test_every_run_carries_complete_metadata(reference):
    """Per run and in dataset.json: units of every signal, the axis, gravity and frequency
    conventions, geometry, the characteristic frequencies of the run's speed, the defect in
    words and numbers, the track source by name, the sensor, the noise model and the measured
    SNR, each present and typed."""
    noisy, clean = reference
    check_dataset_json(json.loads((noisy / "dataset.json").read_text()))
    check_conventions(json.loads((clean / "dataset.json").read_text())["conventions"])
    for row, row_clean in zip(_rows(noisy), _rows(clean)):
        arrays, arrays_clean = _arrays(noisy, row), _arrays(clean, row_clean)
        m = json.loads(str(arrays["metadata"]))
        check_run_metadata(m, arrays)
        # The measured SNR is that of the stored signal against the noise-free build's.
        for axis, name in (("y", "sensor.acceleration.y"), ("z", "sensor.acceleration.z")):
            assert m[f"snr_db_measured_{axis}"] == pytest.approx(
                _snr_db(arrays_clean[name], arrays[name]), abs=1e-9)
            assert float(row[f"snr_db_measured_{axis}"]) == m[f"snr_db_measured_{axis}"]
            # No noise added: no SNR (null in the run file, empty in metadata.csv).
            assert json.loads(str(arrays_clean["metadata"]))[f"snr_db_measured_{axis}"] is None
            assert row_clean[f"snr_db_measured_{axis}"] == ""


def test_failed_runs_are_listed_not_labelled_and_tried_again(fmu_path, tmp_path, capsys):
    """A negative width: the FMU refuses the two defect runs. They get no run file and no row,
    are listed in failed.json with the FMU's message, the exit status is 3, and the same command
    tries them again (the healthy run is not made twice)."""
    options = ["--out", str(tmp_path), "--workers", "0", "--no-progress", "--defects", "healthy",
               "outer", "roller", "--widths", "-1e-3", "--positions", "1.5", "--speeds", "1590",
               "--track-seeds", "0", "--duration", "0.02", "--discard", "0.01"]
    assert make_dataset.main(options) == 3
    first = capsys.readouterr()
    assert "1/3 runs finished" in first.out and "2 run(s) FAILED" in first.err, (first.out, first.err)
    failed = json.loads((tmp_path / "failed.json").read_text())
    assert sorted(r["defect"] for r in failed) == ["outer", "roller"]
    assert all("width" in r["status"] and "-0.001" in r["status"] for r in failed), failed
    assert [r["defect"] for r in _rows(tmp_path)] == ["healthy"]
    assert len(list((tmp_path / "runs").glob("*.npz"))) == 1
    assert json.loads((tmp_path / "dataset.json").read_text())["runs_failed"] == [r["run_id"] for r in failed]
    assert make_dataset.main(options) == 3
    again = capsys.readouterr()
    assert "1/3 runs finished (1 before, 0 made now)" in again.out and "2 run(s) FAILED" in again.err


def test_dry_run_count_equals_the_runs_made(fmu_path, tmp_path, capsys):
    """--dry-run writes nothing and announces as many runs as the build then makes."""
    options = ["--out", str(tmp_path / "ds"), "--workers", "0", "--no-progress", "--speeds", "1590",
               "--track-seeds", "0", "--widths", "3.132e-3", "--positions", "-1e-3", "1.5",
               "--duration", "0.02", "--discard", "0.01", "--noise-floor", "0.5"]
    assert make_dataset.main([*options, "--dry-run"]) == 0
    announced = int(capsys.readouterr().out.split(": ")[1].split(" runs")[0])
    assert not (tmp_path / "ds").exists()
    assert make_dataset.main(options) == 0
    assert announced == len(_rows(tmp_path / "ds")) == 6  # healthy, roller, 2 outer, 2 inner
    dataset = json.loads((tmp_path / "ds" / "dataset.json").read_text())
    assert dataset["noise"] == {"kind": "floor", "description": dataset["noise"]["description"],
                                "rms_m_s2": 0.5, "seed": 0}


def test_quick_changes_only_the_defaults(fmu_path, tmp_path, capsys):
    """--quick sets the defaults; an option given explicitly keeps its value (make_dataset.py and
    speed_sweep.py), and the help text still states the defaults."""
    bad = tmp_path / "bad"
    assert make_dataset.main(["--out", str(bad), "--quick", "--widths", "-1e-3", "--workers", "0",
                              "--no-progress"]) == 3
    failed = json.loads((bad / "failed.json").read_text())
    assert sorted(r["defect"] for r in failed) == ["inner", "outer", "roller"]
    assert all(r["width_m"] == -1e-3 and "-0.001" in r["status"] for r in failed), failed
    assert [r["defect"] for r in _rows(bad)] == ["healthy"]

    short = tmp_path / "short"
    assert make_dataset.main(["--out", str(short), "--quick", "--duration", "0.02", "--workers",
                              "0", "--no-progress"]) == 0
    settings = json.loads((short / "plan.json").read_text())["settings"]
    assert settings["duration_s"] == 0.02 and settings["discard_s"] == 0.01  # the rest: --quick's
    rows = _rows(short)
    assert [r["defect"] for r in rows] == ["healthy", "outer", "inner", "roller"]
    assert {r["width_m"] for r in rows[1:]} == {repr(3.132e-3)} and rows[0]["speed_rpm"] == "1590.0"
    for row in rows:
        time = _arrays(short, row)["time"]
        assert int(row["samples"]) == len(time) == 201 and time[-1] == pytest.approx(0.02)
    capsys.readouterr()

    text = " ".join(make_dataset.parser().format_help().split())
    assert "default: 0.001 0.002 0.003132; with --quick: 0.003132" in text
    assert "(default: 0.6; with --quick: 0.05)" in text

    out = tmp_path / "sweep"
    assert speed_sweep.main(["--quick", "--speeds", "1200", "--duration", "0.02", "--workers", "0",
                             "--out", str(out)]) == 0
    with open(out / "speed_sweep.csv", newline="") as f:
        sweep = list(csv.DictReader(f))
    assert [(r["track"], r["defect"]) for r in sweep] == [
        ("False", "healthy"), ("False", "outer"), ("True", "healthy"), ("True", "outer")]
    assert {r["speed_rpm"] for r in sweep} == {"1200.0"}
    assert {r["samples"] for r in sweep} == {"1001"}


def test_a_sample_rate_too_low_for_the_band_is_refused(fmu_path, tmp_path):
    with pytest.raises(SystemExit) as refused:
        make_dataset.main(["--out", str(tmp_path), "--sample-rate", "7000", "--anti-alias-cutoff", "10000"])
    assert "needs at least 25000 Hz" in str(refused.value)
    assert not any(tmp_path.iterdir())


def _snr_db(clean, noisy):
    return 10 * math.log10(np.mean(clean ** 2) / np.mean((noisy - clean) ** 2))


def test_sensor_noise_has_the_requested_snr_and_is_reproducible(reference, tmp_path):
    noisy, clean = reference
    for row_noisy, row_clean in zip(_rows(noisy), _rows(clean)):
        a, b = _arrays(noisy, row_noisy), _arrays(clean, row_clean)
        for name, std in (("sensor.acceleration.y", "noise_std_y"),
                          ("sensor.acceleration.z", "noise_std_z")):
            snr = _snr_db(b[name], a[name])
            print(row_noisy["run_id"], row_noisy["defect"], name, f"{snr:.3f} dB")
            assert abs(snr - 20.0) < 0.5, (row_noisy["run_id"], name, snr)
            assert float(row_noisy[std]) > 0 and float(row_clean[std]) == 0
    # Same seed: bit-identical; another seed: other noise, the same SNR.
    for directory, seed in (("again", "5"), ("other", "6")):
        assert make_dataset.main(["--out", str(tmp_path / directory), "--workers", "0",
                                  "--no-progress", *DATASET, "--snr-db", "20",
                                  "--noise-seed", seed]) == 0
    for row, row_clean in zip(_rows(noisy), _rows(clean)):
        first, b = _arrays(noisy, row), _arrays(clean, row_clean)
        again = _arrays(tmp_path / "again", row)
        other = _arrays(tmp_path / "other", row)
        for name in ("sensor.acceleration.y", "sensor.acceleration.z"):
            assert again[name].tobytes() == first[name].tobytes()
            assert not np.array_equal(other[name], first[name])
            assert abs(_snr_db(b[name], other[name]) - 20.0) < 0.5


def _outputs(model_description):
    return [v.name for v in model_description.modelVariables
            if v.causality == "output" and v.type == "Real"]


def test_a_reused_instance_after_fmi2reset_equals_a_fresh_instance(fmu_path, model_description):
    outputs = _outputs(model_description)
    # Contact loss on a rough track with Table 1's rigid support: the warning-once flag and the
    # contact state must be reset too.
    lossy = {"track.source": 3, "track.seed": 1, "shaftSpeed": 250.0}
    defect = {"innerRaceDefect.width": 2e-3, "rollerDefect.width": 1e-3, "rollerDefect.roller": 3,
              **fmu_pool.TRACK, "track.seed": 4}
    reused = fmu_pool.LoadedFMU(fmu_path)
    try:
        first_lossy = reused.simulate(lossy, 0.05, 1e-5, outputs)
        after_lossy = reused.simulate(defect, 0.02, 1e-5, outputs)
        again_lossy = reused.simulate(lossy, 0.05, 1e-5, outputs)
        assert reused.runs == 3 and reused.instantiations == 1
    finally:
        reused.close()
    fresh = fmu_pool.LoadedFMU(fmu_path)
    try:
        fresh_defect = fresh.simulate(defect, 0.02, 1e-5, outputs)
        assert fresh.runs == 1
    finally:
        fresh.close()
    assert first_lossy["wheelRailContactLost"] and again_lossy["wheelRailContactLost"]
    assert again_lossy["contactLostAfterDiscard"] == first_lossy["contactLostAfterDiscard"]
    assert not fresh_defect["wheelRailContactLost"]
    for name in ["time"] + outputs:
        assert after_lossy[name].tobytes() == fresh_defect[name].tobytes(), name
        assert again_lossy[name].tobytes() == first_lossy[name].tobytes(), name
    # And the worker driver steps exactly as fmpy's simulate_fmu does.
    reference = simulate(fmu_path, defect, 0.02, 1e-5, outputs[:4])
    for name in ["time"] + outputs[:4]:
        assert np.asarray(reference[name]).tobytes() == fresh_defect[name].tobytes(), name

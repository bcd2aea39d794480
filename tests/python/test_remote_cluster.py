"""The dataset builder and the speed sweep on a Dask cluster that shares no files with the client.

A `dask scheduler` and two `dask worker` processes are started on their own, each in its own
temporary directory, with no PYTHONPATH. The client side runs make_dataset.py and speed_sweep.py
in subprocesses from a copy of examples/, of the FMU and of the logger shim in another temporary
directory, laid out as in the checkout. So whatever a worker reads comes from the client through
Dask (examples/fmu_pool.py), and the results must equal those of the same commands with
`--workers 0`, bit for bit. Runs are tiny (0.02 s simulated); the cluster is shared by the module.
"""

from __future__ import annotations

import csv
import hashlib
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import time
import zipfile
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest

from test_workbench import check_dataset_json, check_run_metadata

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "examples"
SHIM = ROOT / "target" / "shim" / "liblogger_shim.so"
DASK = Path(sys.executable).with_name("dask")
START_TIMEOUT = 60  # [s] for the scheduler and the workers to come up
RUN_TIMEOUT = 180  # [s] for one client command
LOADED = re.compile(r"^FMU loaded from (\S+)", re.MULTILINE)


def _environment() -> dict:
    """This environment without PYTHONPATH: nothing of the checkout is importable by path."""
    return {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}


def _stop(process: subprocess.Popen):
    """Ends ``process`` and its children (its own process group): TERM, then KILL."""
    for sig, wait in ((signal.SIGTERM, 15), (signal.SIGKILL, 5)):
        if process.poll() is not None:
            return
        try:
            os.killpg(process.pid, sig)
        except ProcessLookupError:
            return
        try:
            process.wait(timeout=wait)
        except subprocess.TimeoutExpired:
            pass


def _sha256(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


@pytest.fixture(scope="module")
def cluster(fmu_path, tmp_path_factory):
    """A scheduler and two single-threaded workers (started before any client), and the client's
    copy of the examples, the FMU and the shim; torn down at the end of the module."""
    if not SHIM.is_file():
        pytest.fail(f"{SHIM} not found: build it with `make shim`", pytrace=False)
    base = tmp_path_factory.mktemp("cluster")
    processes, logs = [], []

    def start(name, *arguments):
        directory = base / name
        directory.mkdir()
        log = open(base / f"{name}.log", "w")
        logs.append(log)
        processes.append(subprocess.Popen([str(DASK), *arguments], cwd=directory,
                                          env=_environment(), stdout=log,
                                          stderr=subprocess.STDOUT, start_new_session=True))
        return directory

    def log_tails():
        return "\n".join(f"--- {p.name}\n{p.read_text()[-2000:]}" for p in base.glob("*.log"))

    try:
        scheduler_file = base / "scheduler.json"
        start("scheduler", "scheduler", "--host", "127.0.0.1", "--port", "0", "--no-dashboard",
              "--scheduler-file", str(scheduler_file))
        deadline = time.monotonic() + START_TIMEOUT
        while not scheduler_file.is_file():
            assert processes[0].poll() is None and time.monotonic() < deadline, log_tails()
            time.sleep(0.1)
        time.sleep(0.2)  # the file is written in one go, but give it a moment
        address = json.loads(scheduler_file.read_text())["address"]
        workers = [start(name, "worker", address, "--nworkers", "1", "--nthreads", "1",
                         "--local-directory", str(base / name), "--no-dashboard", "--name", name)
                   for name in ("worker1", "worker2")]

        from distributed import Client

        with Client(address, timeout=START_TIMEOUT) as client:
            try:
                client.wait_for_workers(2, timeout=START_TIMEOUT)
            except TimeoutError:
                pytest.fail(f"the workers did not come up\n{log_tails()}", pytrace=False)

        # The client's side: examples/, target/fmu and target/shim as in a checkout.
        client_dir = base / "client"
        (client_dir / "examples").mkdir(parents=True)
        for source in EXAMPLES.glob("*.py"):
            shutil.copy2(source, client_dir / "examples")
        fmu = client_dir / "target" / "fmu" / "AxleBoxBearing.fmu"
        shim = client_dir / "target" / "shim" / "liblogger_shim.so"
        for source, copy in ((fmu_path, fmu), (SHIM, shim)):
            copy.parent.mkdir(parents=True)
            shutil.copy2(source, copy)
        yield SimpleNamespace(address=address, workers=workers, client=client_dir, fmu=fmu,
                              log_tails=log_tails)
    finally:
        for process in reversed(processes):
            _stop(process)
        for log in logs:
            log.close()


def _client(cluster, script: str, *arguments) -> subprocess.CompletedProcess:
    """examples/``script`` of the client's copy, run there, without PYTHONPATH."""
    command = [sys.executable, str(cluster.client / "examples" / script), *map(str, arguments)]
    done = subprocess.run(command, cwd=cluster.client, env=_environment(), capture_output=True,
                          text=True, timeout=RUN_TIMEOUT)
    assert done.returncode == 0, f"{done.stdout}\n{done.stderr}\n{cluster.log_tails()}"
    return done


def _assert_loaded_by_the_workers(cluster, stdout: str, fmu: Path) -> list[Path]:
    """Every run loaded the FMU from a worker's own directory, as the copy of ``fmu`` sent to
    it (file name under its sha256), not from the client's files."""
    loaded = [Path(p) for p in LOADED.findall(stdout)]
    assert loaded, stdout
    for path in loaded:
        assert any(path.is_relative_to(w) for w in cluster.workers), (path, cluster.workers)
        assert not path.is_relative_to(cluster.client), path
        assert path.parent.name == _sha256(fmu) and path.read_bytes() == fmu.read_bytes(), path
    return loaded


def _npz(path: Path) -> dict:
    with np.load(path, allow_pickle=False) as data:
        return {k: data[k] for k in data.files}


def test_dataset_on_a_cluster_sharing_no_files_equals_the_sequential_one(cluster):
    options = ["--quick", "--duration", "0.02", "--sample-rate", "100000", "--snr-db", "20",
               "--noise-seed", "5", "--no-progress"]
    remote_dir, local_dir = cluster.client / "remote", cluster.client / "local"
    remote = _client(cluster, "make_dataset.py", "--out", remote_dir, "--scheduler",
                     cluster.address, *options)
    local = _client(cluster, "make_dataset.py", "--out", local_dir, "--workers", "0", *options)
    for done in (remote, local):
        assert "4/4 runs finished (0 before, 4 made now)" in done.stdout, done.stdout
    _assert_loaded_by_the_workers(cluster, remote.stdout, cluster.fmu)
    assert LOADED.findall(local.stdout) == [str(cluster.fmu)]

    check_dataset_json(json.loads((remote_dir / "dataset.json").read_text()))
    with open(remote_dir / "metadata.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    with open(local_dir / "metadata.csv", newline="") as f:
        assert rows == list(csv.DictReader(f))
    assert [r["run_id"] for r in rows] == [f"run{i:05d}" for i in range(4)]
    for row in rows:
        mine, reference = _npz(remote_dir / row["file"]), _npz(local_dir / row["file"])
        metadata = json.loads(str(mine["metadata"]))
        check_run_metadata(metadata, mine)
        assert metadata == json.loads(str(reference["metadata"]))
        for name in ("time", "sensor.acceleration.y", "sensor.acceleration.z"):
            assert mine[name].tobytes() == reference[name].tobytes(), (row["run_id"], name)
            assert len(mine[name]) == 1001


def _sweep_rows(path: Path) -> list[dict]:
    with open(path, newline="") as f:
        return [{k: v for k, v in row.items() if k != "wall_s"} for row in csv.DictReader(f)]


def test_speed_sweep_on_the_same_cluster_and_then_a_rebuilt_fmu(cluster):
    """The sweep on the cluster equals the sequential one; an FMU rebuilt afterwards (new bytes,
    same model) is sent again and loaded from its new digest, with the same results."""
    options = ["--quick", "--speeds", "1200", "--duration", "0.02"]
    remote = _client(cluster, "speed_sweep.py", "--out", cluster.client / "sweep_remote",
                     "--scheduler", cluster.address, *options)
    _client(cluster, "speed_sweep.py", "--out", cluster.client / "sweep_local", "--workers", "0",
            *options)
    _assert_loaded_by_the_workers(cluster, remote.stdout, cluster.fmu)
    reference = _sweep_rows(cluster.client / "sweep_local" / "speed_sweep.csv")
    assert len(reference) == 4 and all(r["status"] == "ok" for r in reference)
    assert _sweep_rows(cluster.client / "sweep_remote" / "speed_sweep.csv") == reference

    rebuilt = cluster.client / "rebuilt" / "AxleBoxBearing.fmu"
    rebuilt.parent.mkdir()
    shutil.copy2(cluster.fmu, rebuilt)
    with zipfile.ZipFile(rebuilt, "a") as archive:
        archive.comment = b"rebuilt"
    assert _sha256(rebuilt) != _sha256(cluster.fmu)
    again = _client(cluster, "speed_sweep.py", "--out", cluster.client / "sweep_rebuilt",
                    "--scheduler", cluster.address, "--fmu", rebuilt, *options)
    _assert_loaded_by_the_workers(cluster, again.stdout, rebuilt)
    assert _sweep_rows(cluster.client / "sweep_rebuilt" / "speed_sweep.csv") == reference


STORE = """
import hashlib, os, sys, time
sys.path.insert(0, sys.argv[1])
import fmu_pool
directory, start = sys.argv[2], float(sys.argv[3])
data = bytes(range(256)) * 8192
digest = hashlib.sha256(data).hexdigest()
while time.time() < start:
    pass
for i in range(40):
    path = fmu_pool.store(os.path.join(directory, str(i)), "AxleBoxBearing.fmu", data, digest)
    assert path.read_bytes() == data
"""


def test_two_processes_storing_the_same_files_at_once(tmp_path):
    """fmu_pool.store from two processes into one directory at the same moment: both succeed,
    every file is whole and no temporary file is left; a damaged file is replaced, and data
    that does not match its digest is refused."""
    start = time.time() + 3  # both have imported fmu_pool by then
    writers = [subprocess.Popen([sys.executable, "-c", STORE, str(EXAMPLES), str(tmp_path),
                                 str(start)], env=_environment()) for _ in range(2)]
    for writer in writers:
        assert writer.wait(timeout=60) == 0
    data = bytes(range(256)) * 8192
    digest = hashlib.sha256(data).hexdigest()
    files = sorted(tmp_path.rglob("*"))
    assert [p for p in files if p.is_file()] == sorted(
        tmp_path / str(i) / digest / "AxleBoxBearing.fmu" for i in range(40))
    assert all(p.read_bytes() == data for p in files if p.is_file())

    import fmu_pool

    damaged = tmp_path / "0" / digest / "AxleBoxBearing.fmu"
    damaged.write_bytes(data[:1000])
    assert fmu_pool.store(tmp_path / "0", "AxleBoxBearing.fmu", data, digest).read_bytes() == data
    with pytest.raises(ValueError, match="sha256"):
        fmu_pool.store(tmp_path / "x", "AxleBoxBearing.fmu", data[1:], digest)

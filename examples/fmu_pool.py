"""Many runs of the AxleBoxBearing FMU, in parallel on Dask, each worker reusing ONE loaded FMU.

Shared by ``speed_sweep.py`` and ``make_dataset.py`` (and their tests), so the Dask set-up, the
FMU reuse and the progress bar exist once.

- ``LoadedFMU`` extracts the FMU once, loads its library, instantiates one ``FMU2Slave`` and
  runs experiments on it one after the other. Each run after the first starts with ``fmi2Reset``
  (back to the state after instantiation), then ``setupExperiment`` → ``enterInitializationMode``
  → start values → ``exitInitializationMode`` → fixed-step ``doStep`` loop. Step n starts at
  ``n * step`` (never accumulated) and lasts ``(n + 1) * step − n * step``: the same points
  fmpy's ``simulate_fmu`` uses, so the results are bit-identical to it.
- ``run`` is the task a Dask worker executes. Each worker process keeps its ``LoadedFMU`` in the
  module-level ``_CACHE``, keyed by FMU file (path, size, mtime), logger-shim file and thread, so
  a worker with one thread (``threads_per_worker=1``, what ``open_client`` starts) holds exactly
  one instance, an instance is never shared between threads, and a new FMU file is loaded afresh
  (the thread's instance of the previous one is freed).
- ``run_all`` submits tasks to a ``dask.distributed`` client (or, with no client, runs them in
  this process one by one on the given files, the reference the tests compare against) and
  yields the results as they complete, with a progress bar on stderr.
- The workers need nothing from the client's file system. With a client, ``run_all`` reads the
  FMU and the logger shim once, with their sha256, and sends them once to each worker
  (``client.scatter(..., broadcast=True)``; a worker that joins later fetches them from a peer);
  every task carries only a reference to them. A worker writes them on first use to
  ``<its local directory>/fmu-cache/<sha256>/<file name>`` (under a temporary name, then
  renamed, so a file there is always whole; a file found there is used only if its sha256
  matches), loads both from there and extracts the FMU into ``fmu-cache`` too, so all of it goes
  when Dask removes the worker's directory. A rebuilt FMU or shim has a new digest, so it is
  written and loaded afresh. Every result names the files its run loaded (``fmu_loaded_from``,
  ``shim_loaded_from``) and the process that made it (``pid``).
- ``open_client`` starts a ``LocalCluster`` or connects to ``tcp://host:port``; in both cases it
  sends this module and ``fmi_logger.py``, which the tasks import by name, to every worker (as
  worker plugins, so a worker that joins later gets them too) and to a scheduler outside this
  process (it unpickles the tasks). So a scheduler and workers started anywhere, in any
  directory, need only this Python environment (numpy, fmpy, dask.distributed).
- The FMI logger is the C-variadic shim of ``fmi_logger.py``, so the FMU's variadic log calls
  are received as C defines them; ``make demo`` builds it.

The FMU logs a notice once, at the first wheel–rail contact loss, and returns fmi2OK (the
physics working: docs/fmi.md, "Status policy"); ``run`` reports ``wheelRailContactLost`` (true
if it was true after any step) and ``contactLostAfterDiscard`` (the same over the kept samples
only: on a generated track the start-up transient can lose the contact although the analysed
part keeps it).
A run that the FMU refuses (fmi2Discard/fmi2Error) comes back with ``status`` "error: ..." (the
exception and the FMU's last log message, if any) and the samples up to that point; the next run's
``fmi2Reset`` recovers the instance.
"""

from __future__ import annotations

import atexit
import hashlib
import os
import shutil
import sys
import tempfile
import threading
import time
import uuid
from contextlib import contextmanager
from ctypes import cast
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
DEFAULT_FMU = ROOT / "target" / "fmu" / "AxleBoxBearing.fmu"

# Track cases: the German low-disturbance spectrum on a primary-suspension-like support. With
# Table 1's rigid support (2.5e9 N/m) the wheelset cannot follow millimetre irregularities and
# loses the wheel-rail contact (docs/model.md §5); examples/paper_cases.py makes the same choice.
TRACK = {"track.source": 2, "supportStiffness": 1e6, "supportDamping": 1e4}

# The logger is the C-variadic shim of fmi_logger.py (a ctypes callback cannot be variadic).
sys.path.insert(0, str(Path(__file__).resolve().parent))
import fmi_logger  # noqa: E402
from fmi_logger import release, shim_logger  # noqa: E402


class LoadedFMU:
    """One extracted FMU with one instance, run again and again (module docstring). ``shim``: the
    logger shim's file (default ``fmi_logger.SHIM_PATH``); ``scratch``: where to make the
    directory the FMU is extracted into (default: the system's temporary directory)."""

    def __init__(self, fmu_path, shim=None, scratch=None):
        from fmpy import extract, read_model_description
        from fmpy.fmi2 import (FMU2Slave, calloc, fmi2CallbackAllocateMemoryTYPE,
                               fmi2CallbackFreeMemoryTYPE, fmi2CallbackFunctions,
                               fmi2CallbackLoggerTYPE, free)

        self.path = str(Path(fmu_path).resolve())
        self.shim = str(fmi_logger.shim_file(shim).resolve())
        self.model_description = read_model_description(self.path, validate=False)
        self.variables = {v.name: v for v in self.model_description.modelVariables}
        self.unzipdir = extract(self.path, tempfile.mkdtemp(prefix="unzipped-", dir=scratch))
        self.messages: list[tuple[int, str]] = []
        address, self._environment = shim_logger(self._log, shim=self.shim)
        self._callbacks = fmi2CallbackFunctions()
        self._callbacks.logger = cast(address, fmi2CallbackLoggerTYPE)
        self._callbacks.componentEnvironment = self._environment
        self._callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        self._callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        self.slave = FMU2Slave(guid=self.model_description.guid, unzipDirectory=self.unzipdir,
                               modelIdentifier=self.model_description.coSimulation.modelIdentifier,
                               instanceName="bearing")
        self.slave.instantiate(callbacks=self._callbacks, loggingOn=False)
        self.runs = 0
        self.instantiations = 1

    def _log(self, environment, instance_name, status, category, message_format, message):
        self.messages.append((int(status), (message or b"").decode("utf-8", "replace")))

    def close(self):
        if self.slave is not None:
            try:
                self.slave.freeInstance()
                self.slave.freeLibrary()
            finally:
                self.slave = None
                release(self._environment)
                shutil.rmtree(self.unzipdir, ignore_errors=True)

    def _set(self, values: dict):
        for name, value in values.items():
            variable = self.variables.get(name)
            if variable is None:
                raise KeyError(f"{name!r} is not a variable of {self.path}")
            vr = [variable.valueReference]
            if variable.type == "Real":
                self.slave.setReal(vr, [float(value)])
            elif variable.type in ("Integer", "Enumeration"):
                self.slave.setInteger(vr, [int(value)])
            elif variable.type == "Boolean":
                self.slave.setBoolean(vr, [bool(value)])
            else:
                self.slave.setString(vr, [str(value)])

    def simulate(self, start_values: dict, stop_time: float, step: float, outputs,
                 discard: float = 0.0) -> dict:
        """One run from t = 0 to ``stop_time`` with communication step ``step``.

        Returns ``time`` and one float64 array per Real output (the samples at t >= ``discard``;
        t = 0 is the state after initialization), ``wheelRailContactLost`` (bool, over the whole
        run), ``contactLostAfterDiscard`` (over the steps ending at t >= ``discard``), ``status``
        ("ok" or "error: ..."), ``wall`` [s] and ``instance_runs`` (how many runs this instance
        has made, this one included).
        """
        from fmpy.fmi1 import FMICallException

        started = time.perf_counter()
        steps = int(round(stop_time / step))
        if steps < 1 or abs(steps * step - stop_time) > 1e-9 * stop_time:
            raise ValueError(f"stop_time {stop_time} is not a whole number of steps {step}")
        vrs = [self.variables[name].valueReference for name in outputs]
        lost_vr = [self.variables["wheelRailContactLost"].valueReference]
        samples = np.full((steps + 1, len(vrs)), np.nan)
        lost_at = np.zeros(steps + 1, dtype=bool)
        s = self.slave
        if self.runs > 0:
            s.reset()
        self.runs += 1
        self.messages.clear()
        status, done = "ok", 0
        try:
            s.setupExperiment(startTime=0.0, stopTime=stop_time)
            s.enterInitializationMode()
            self._set(start_values)
            s.exitInitializationMode()
            samples[0] = s.getReal(vrs)
            lost_at[0] = s.getBoolean(lost_vr)[0]
            for n in range(steps):
                t = n * step
                s.doStep(currentCommunicationPoint=t, communicationStepSize=(n + 1) * step - t)
                samples[n + 1] = s.getReal(vrs)
                lost_at[n + 1] = s.getBoolean(lost_vr)[0]
                done = n + 1
        except FMICallException as error:
            log = f" (log: {self.messages[-1][1]})" if self.messages else ""
            status = f"error at t = {done * step:.6g} s: {error}{log}"
        times = np.arange(steps + 1) * step
        keep = times >= discard - 1e-12
        result = {"time": times[keep]}
        for j, name in enumerate(outputs):
            result[name] = samples[keep, j]
        result.update(wheelRailContactLost=bool(lost_at.any()),
                      contactLostAfterDiscard=bool(lost_at[keep].any()), status=status,
                      instance_runs=self.runs, wall=time.perf_counter() - started)
        return result


# Made once per process: Dask's upload_file re-executes this module on a worker (importlib.reload)
# whenever a client sends it again (open_client). The instances and files of the earlier runs stay
# known, so they are reused, and freed at exit.
_CACHE: dict[tuple, LoadedFMU] = globals().get("_CACHE", {})
_CACHE_LOCK = globals().get("_CACHE_LOCK") or threading.Lock()
_STORED: dict[tuple, tuple[str, str]] = globals().get("_STORED", {})  # (dir, digests) -> paths
_PRIVATE: list[Path] = globals().get("_PRIVATE", [])  # the cache of a process that is no worker
if not globals().get("_CLOSED_AT_EXIT"):
    atexit.register(lambda: _close_all())
    _CLOSED_AT_EXIT = True


def loaded(fmu_path, shim=None, scratch=None) -> LoadedFMU:
    """This thread's ``LoadedFMU`` for ``fmu_path`` and ``shim``, made on first use (module
    docstring) and extracted into ``scratch``."""
    path = Path(fmu_path).resolve()
    stat = path.stat()
    thread = threading.get_ident()
    key = (str(path), stat.st_size, stat.st_mtime_ns, str(fmi_logger.shim_file(shim).resolve()),
           thread)
    with _CACHE_LOCK:
        fmu = _CACHE.get(key)
        # One instance per thread: the one of another FMU file is freed when a new one is made.
        stale = [_CACHE.pop(k) for k in list(_CACHE) if k[-1] == thread and k != key] \
            if fmu is None else []
    for other in stale:
        other.close()
    if fmu is None or fmu.slave is None:
        fmu = LoadedFMU(path, key[3], scratch)
        with _CACHE_LOCK:
            _CACHE[key] = fmu
    return fmu


def _close_all():
    with _CACHE_LOCK:
        for fmu in _CACHE.values():
            fmu.close()
        _CACHE.clear()
    for directory in _PRIVATE:
        shutil.rmtree(directory, ignore_errors=True)


def _sha256(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


def payload(fmu_path, shim=None) -> dict:
    """What a worker needs to run the FMU: the FMU's and the logger shim's file names, bytes and
    sha256 (``shim`` default: ``fmi_logger.SHIM_PATH``)."""
    fmu_path, shim = Path(fmu_path), fmi_logger.shim_file(shim)
    fmu_bytes, shim_bytes = fmu_path.read_bytes(), shim.read_bytes()
    return {"fmu_name": fmu_path.name, "fmu": fmu_bytes, "fmu_sha256": _sha256(fmu_bytes),
            "shim_name": shim.name, "shim": shim_bytes, "shim_sha256": _sha256(shim_bytes)}


def cache_directory() -> Path:
    """Where this process writes what it is sent: ``fmu-cache`` in the Dask worker's local
    directory (removed with the worker), or, in a process that is no worker, a private temporary
    directory removed at exit."""
    try:
        from distributed import get_worker

        return Path(get_worker().local_directory) / "fmu-cache"
    except (ImportError, ValueError):  # ValueError: not inside a Dask worker
        with _CACHE_LOCK:
            if not _PRIVATE:
                _PRIVATE.append(Path(tempfile.mkdtemp(prefix="fmu_pool-")))
        return _PRIVATE[0]


def store(directory: Path, name: str, data: bytes, digest: str) -> Path:
    """``directory/<digest>/<name>`` holding ``data``: kept if already there with that sha256,
    otherwise written to a name of this process and thread and renamed into place, so two
    processes or threads storing at once both end with the whole file."""
    path = Path(directory) / digest / name
    if path.is_file() and _sha256(path.read_bytes()) == digest:
        return path
    if _sha256(data) != digest:
        raise ValueError(f"{name}: the data sent has sha256 {_sha256(data)}, not {digest}")
    path.parent.mkdir(parents=True, exist_ok=True)
    temporary = path.with_name(f".{name}.{os.getpid()}.{threading.get_ident()}.tmp")
    try:
        temporary.write_bytes(data)
        os.replace(temporary, path)
    finally:
        temporary.unlink(missing_ok=True)
    return path


def stored(sent: dict) -> tuple[str, str]:
    """(FMU path, shim path) of a ``payload`` in this process's ``cache_directory``, written on
    first use."""
    directory = cache_directory()
    key = (str(directory), sent["fmu_sha256"], sent["shim_sha256"])
    paths = _STORED.get(key)
    if paths is None:
        paths = (str(store(directory, sent["fmu_name"], sent["fmu"], sent["fmu_sha256"])),
                 str(store(directory, sent["shim_name"], sent["shim"], sent["shim_sha256"])))
        _STORED[key] = paths
    return paths


def run(fmu, start_values: dict, stop_time: float, step: float, outputs, discard: float = 0.0,
        shim=None) -> dict:
    """The task: ``LoadedFMU.simulate`` on this thread's cached instance. ``fmu`` is the FMU's
    path (``shim`` the shim's, default ``fmi_logger.SHIM_PATH``) or a ``payload``, which is
    ``stored`` here and loaded from there. Adds ``pid``, ``fmu_loaded_from`` and
    ``shim_loaded_from``."""
    scratch = None
    if isinstance(fmu, dict):
        # Extracted beside the stored files too: Dask removes a worker's directory when the
        # worker closes, while atexit does not run in its worker processes.
        (fmu, shim), scratch = stored(fmu), cache_directory()
    instance = loaded(fmu, shim, scratch)
    result = instance.simulate(start_values, stop_time, step, tuple(outputs), discard)
    result.update(pid=os.getpid(), fmu_loaded_from=instance.path, shim_loaded_from=instance.shim)
    return result


class Progress:
    """A one-line text progress bar on stderr: done/total, elapsed, estimated time left.

    On a terminal it redraws in place; otherwise (a log file, CI) it prints a line at every
    tenth of the work, so logs stay short.
    """

    def __init__(self, total: int, label: str, stream=None, width: int = 30):
        self.total, self.label, self.width = total, label, width
        self.stream = stream or sys.stderr
        self.done, self.started = 0, time.perf_counter()
        self.tty = hasattr(self.stream, "isatty") and self.stream.isatty()
        self._last_tenth = -1
        self._draw()

    def update(self, n: int = 1):
        self.done += n
        self._draw()

    def _draw(self):
        elapsed = time.perf_counter() - self.started
        fraction = self.done / self.total if self.total else 1.0
        left = elapsed / fraction - elapsed if fraction > 0 else float("nan")
        bar = "#" * int(round(self.width * fraction))
        line = (f"{self.label} [{bar:<{self.width}}] {self.done}/{self.total} "
                f"{elapsed:6.1f} s elapsed, ~{left:6.1f} s left")
        if self.tty:
            self.stream.write("\r" + line + ("\n" if self.done >= self.total else ""))
        else:
            tenth = int(10 * fraction)
            if tenth == self._last_tenth:
                return
            self._last_tenth = tenth
            self.stream.write(line + "\n")
        self.stream.flush()


@contextmanager
def open_client(scheduler: str | None = None, workers: int = 2):
    """A ``dask.distributed.Client``: on a new ``LocalCluster`` of ``workers`` single-threaded
    worker processes, or on the existing cluster at ``scheduler`` (tcp://host:port); either way
    its workers get this module and ``fmi_logger.py`` (module docstring)."""
    from dask.distributed import Client, LocalCluster

    if scheduler:
        with Client(scheduler) as client:
            _send_modules(client, to_scheduler=True)
            yield client
        return
    with LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                      dashboard_address=":0") as cluster, Client(cluster) as client:
        # The scheduler runs in this process, which has the modules; an upload would re-import
        # them here from the scheduler's directory.
        _send_modules(client, to_scheduler=False)
        yield client


def _send_modules(client, to_scheduler: bool):
    """``fmi_logger.py`` and this file (in that order: this one imports it) to every worker,
    including those that join later, and with ``to_scheduler`` to the scheduler, which unpickles
    the tasks and so imports ``fmu_pool``."""
    from distributed.diagnostics.plugin import SchedulerUploadFile, UploadFile

    for path in (Path(fmi_logger.__file__).resolve(), Path(__file__).resolve()):
        if to_scheduler:
            client.register_plugin(SchedulerUploadFile(str(path)),
                                   name=f"fmu_pool-upload-{path.name}-{uuid.uuid4()}")
        # A fixed name: the next client's upload replaces this one instead of piling up.
        client.register_plugin(UploadFile(str(path)), name=f"fmu_pool-upload-{path.name}")


def run_all(client, fmu_path, tasks: dict, label: str = "runs", progress: bool = True,
            shim=None):
    """Runs ``tasks`` ({key: dict of ``run``'s keyword arguments except ``fmu`` and ``shim``})
    and yields ``(key, result)`` as each finishes, advancing a progress bar. ``shim``: the logger
    shim's file (default ``fmi_logger.SHIM_PATH``).

    ``client`` None runs them here, in order, with no Dask, on ``fmu_path`` and ``shim`` as they
    are. With a client, the workers get the FMU's and the shim's bytes (module docstring).
    Closing the generator early cancels what has not started.
    """
    fmu_path = Path(fmu_path).resolve()
    shim = fmi_logger.shim_file(shim).resolve()  # a missing shim is reported here, not per task
    bar = Progress(len(tasks), label) if progress else None
    if client is None:
        for key, task in tasks.items():
            result = run(str(fmu_path), shim=str(shim), **task)
            if bar:
                bar.update()
            yield key, result
        return
    if not tasks:
        return
    from dask.distributed import as_completed

    # Sent once to each worker, not with every task: the tasks refer to it.
    [sent] = client.scatter([payload(fmu_path, shim)], broadcast=True, hash=False)
    futures = {client.submit(run, sent, pure=False, **task): key for key, task in tasks.items()}
    try:
        for future in as_completed(futures):
            result = future.result()
            if bar:
                bar.update()
            yield futures[future], result
    finally:
        client.cancel([f for f in futures if not f.done()])


if __name__ == "__main__":
    import sys as _sys

    print("examples/fmu_pool.py is a module used by the other examples and the tests; it has nothing "
          "to run. Its documentation: python -c 'import fmu_pool; help(fmu_pool)' (from examples/).")
    _sys.exit(0)

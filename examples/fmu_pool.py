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
  module-level ``_CACHE``, keyed by FMU file (path, size, mtime) and thread, so a worker with one
  thread (``threads_per_worker=1``, what ``open_client`` starts) holds exactly one instance and a
  rebuilt FMU is loaded afresh. An instance is never shared between threads.
- ``run_all`` submits tasks to a ``dask.distributed`` client (or, with no client, runs them in
  this process one by one, the reference the tests compare against) and yields the results as
  they complete, with a progress bar on stderr.
- ``open_client`` starts a ``LocalCluster`` or connects to ``tcp://host:port``. Workers of an
  existing cluster get this module and ``fmi_logger.py`` by ``upload_file``, but must see the
  FMU and the logger shim (``target/shim/liblogger_shim.so``) at the same paths (a shared file
  system).
- The FMI logger is the C-variadic shim of ``fmi_logger.py``, so the FMU's variadic log calls
  are received as C defines them; ``make demo`` builds it.

The FMU returns fmi2Warning once, at the first wheel–rail contact loss; fmpy raises only for
statuses above Warning, so a run goes on, and ``run`` reports ``wheelRailContactLost`` (true if it
was true after any step) and ``contactLostAfterDiscard`` (the same over the kept samples only: on a
generated track the start-up transient can lose the contact although the analysed part keeps it).
A run that the FMU refuses (fmi2Discard/fmi2Error) comes back with ``status`` "error: ..." (the
exception and the FMU's last log message, if any) and the samples up to that point; the next run's
``fmi2Reset`` recovers the instance.
"""

from __future__ import annotations

import atexit
import os
import shutil
import sys
import threading
import time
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
from fmi_logger import release, shim_logger  # noqa: E402


class LoadedFMU:
    """One extracted FMU with one instance, run again and again (module docstring)."""

    def __init__(self, fmu_path):
        from fmpy import extract, read_model_description
        from fmpy.fmi2 import (FMU2Slave, calloc, fmi2CallbackAllocateMemoryTYPE,
                               fmi2CallbackFreeMemoryTYPE, fmi2CallbackFunctions,
                               fmi2CallbackLoggerTYPE, free)

        self.path = str(Path(fmu_path).resolve())
        self.model_description = read_model_description(self.path, validate=False)
        self.variables = {v.name: v for v in self.model_description.modelVariables}
        self.unzipdir = extract(self.path)
        self.messages: list[tuple[int, str]] = []
        address, self._environment = shim_logger(self._log)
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


_CACHE: dict[tuple, LoadedFMU] = {}
_CACHE_LOCK = threading.Lock()


def loaded(fmu_path) -> LoadedFMU:
    """This thread's ``LoadedFMU`` for ``fmu_path``, made on first use (module docstring)."""
    path = Path(fmu_path).resolve()
    stat = path.stat()
    key = (str(path), stat.st_size, stat.st_mtime_ns, threading.get_ident())
    with _CACHE_LOCK:
        fmu = _CACHE.get(key)
    if fmu is None or fmu.slave is None:
        fmu = LoadedFMU(path)
        with _CACHE_LOCK:
            _CACHE[key] = fmu
    return fmu


@atexit.register
def _close_all():
    with _CACHE_LOCK:
        for fmu in _CACHE.values():
            fmu.close()
        _CACHE.clear()


def run(fmu_path, start_values: dict, stop_time: float, step: float, outputs,
        discard: float = 0.0) -> dict:
    """The task: ``LoadedFMU.simulate`` on this worker's cached instance; adds ``pid``."""
    result = loaded(fmu_path).simulate(start_values, stop_time, step, tuple(outputs), discard)
    result["pid"] = os.getpid()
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
    worker processes, or on the existing cluster at ``scheduler`` (tcp://host:port)."""
    from dask.distributed import Client, LocalCluster

    if scheduler:
        with Client(scheduler) as client:
            client.upload_file(str(Path(__file__).with_name("fmi_logger.py")))
            client.upload_file(__file__)
            yield client
        return
    # The workers import this module (and the examples) by name.
    examples = str(Path(__file__).resolve().parent)
    path = os.environ.get("PYTHONPATH", "")
    if examples not in path.split(os.pathsep):
        os.environ["PYTHONPATH"] = examples + (os.pathsep + path if path else "")
    with LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                      dashboard_address=":0") as cluster, Client(cluster) as client:
        yield client


def run_all(client, fmu_path, tasks: dict, label: str = "runs", progress: bool = True):
    """Runs ``tasks`` ({key: dict of ``run``'s keyword arguments except ``fmu_path``}) and yields
    ``(key, result)`` as each finishes, advancing a progress bar.

    ``client`` None runs them here, in order, with no Dask. Closing the generator early cancels
    what has not started.
    """
    bar = Progress(len(tasks), label) if progress else None
    fmu_path = str(Path(fmu_path).resolve())
    if client is None:
        for key, task in tasks.items():
            result = run(fmu_path, **task)
            if bar:
                bar.update()
            yield key, result
        return
    from dask.distributed import as_completed

    futures = {client.submit(run, fmu_path, pure=False, **task): key for key, task in tasks.items()}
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

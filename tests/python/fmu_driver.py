"""Low-level driving of the FMU through fmpy's FMU2Slave, shared by the lifecycle tests and the
helper script they run in a separate process (state_continuation.py).

Values are compared bit for bit, so everything here is deterministic: fixed start time, fixed step,
time of step n computed as start + n * h (never accumulated).
"""

from __future__ import annotations

import sys
from ctypes import cast
from pathlib import Path

from fmpy import read_model_description
from fmpy.fmi2 import (
    FMU2Slave,
    calloc,
    free,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
)

STEP = 1e-4


# The logger: examples/fmi_logger.py (the C-variadic shim of tests/c/logger_shim.c and its one
# sink per process), shared with the examples' run pool.
sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "examples"))
from fmi_logger import shim_logger  # noqa: E402


class LogCapture:
    """FMI logger that records (status, category, message) of every call on its instances.

    Keep the LogCapture alive as long as any instance created with its callbacks.
    """

    def __init__(self):
        self.records: list[tuple[int, str, str]] = []
        address, environment = shim_logger(self._log)
        self.callbacks = fmi2CallbackFunctions()
        self.callbacks.logger = cast(address, fmi2CallbackLoggerTYPE)
        self.callbacks.componentEnvironment = environment
        self.callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        self.callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)

    def _log(self, environment, instance_name, status, category, message_format, message):
        def decode(b):
            return b.decode("utf-8", "replace") if b is not None else ""

        if message_format != b"%s":
            message = f"<the FMU logged with the format {decode(message_format)!r}>".encode()
        self.records.append((int(status), decode(category), decode(message)))

    def messages(self) -> list[str]:
        return [message for _, _, message in self.records]


def real_outputs(model_description):
    """(names, value references) of every Real output, in XML order."""
    variables = [
        v for v in model_description.modelVariables if v.causality == "output" and v.type == "Real"
    ]
    return [v.name for v in variables], [v.valueReference for v in variables]


def open_slave(unzipdir, model_description=None, guid=None, log=None, instance_name="bearing",
               logging_on=True):
    """Load and instantiate (with logging on unless told otherwise); the caller initializes."""
    if model_description is None:
        model_description = read_model_description(str(unzipdir), validate=False)
    slave = FMU2Slave(
        guid=guid if guid is not None else model_description.guid,
        unzipDirectory=str(unzipdir),
        modelIdentifier=model_description.coSimulation.modelIdentifier,
        instanceName=instance_name,
    )
    try:
        slave.instantiate(callbacks=log.callbacks if log else None, loggingOn=logging_on)
    except Exception:
        slave.freeLibrary()
        raise
    return slave


def in_initialization_mode(unzipdir, model_description, values, log=None):
    """An instance in Initialization Mode at t = 0 with `values` (name -> value) set, each with
    the setter of its variable's type; returns (slave, value references by name). The caller
    frees it."""
    vr = {v.name: v.valueReference for v in model_description.modelVariables}
    types = {v.name: v.type for v in model_description.modelVariables}
    slave = open_slave(unzipdir, model_description, log=log or LogCapture())
    try:
        slave.setupExperiment(startTime=0.0)
        slave.enterInitializationMode()
        for name, value in values.items():
            setter = {"Real": slave.setReal, "Boolean": slave.setBoolean,
                      "String": slave.setString}.get(types[name], slave.setInteger)
            setter([vr[name]], [value])
    except Exception:
        slave.freeInstance()
        raise
    return slave, vr


def refusal_at_initialization(unzipdir, model_description, values):
    """The message with which fmi2ExitInitializationMode refuses `values` (asserting that it
    does), the instance freed."""
    log = LogCapture()
    slave, _ = in_initialization_mode(unzipdir, model_description, values, log)
    try:
        try:
            slave.exitInitializationMode()
        except Exception:
            return log.messages()[-1]
        raise AssertionError(f"{values} accepted at fmi2ExitInitializationMode")
    finally:
        slave.freeInstance()


def initialize(slave, start=0.0):
    slave.setupExperiment(startTime=start)
    slave.enterInitializationMode()
    slave.exitInitializationMode()


def run_steps(slave, vrs, first_step, count, start=0.0, step=STEP):
    """Do `count` steps, starting at step number `first_step`; outputs after each step."""
    rows = []
    for n in range(first_step, first_step + count):
        slave.doStep(currentCommunicationPoint=start + n * step, communicationStepSize=step)
        rows.append(slave.getReal(vrs))
    return rows


def as_hex(rows) -> list[str]:
    return [" ".join(float(v).hex() for v in row) for row in rows]

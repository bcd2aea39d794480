"""The FMI logger callback for Python drivers of the FMU: a real C-variadic function.

``fmi2CallbackLogger`` is variadic: the FMU calls ``logger(env, instance, status, category,
"%s", message)``. A ctypes callback cannot be variadic, and calling a non-variadic function
through a variadic pointer is undefined behaviour (on some ABIs, e.g. Apple arm64, the variadic
arguments are not where a sixth fixed argument would be). So every Python driver in this
repository gives the FMU the C shim of ``tests/c/logger_shim.c`` (``make shim`` builds
``target/shim/liblogger_shim.so``; ``make demo`` and ``make test`` do). It formats each message
with vsnprintf and passes the finished text to one non-variadic sink per process; the sink
here dispatches by ``componentEnvironment`` to the handler registered for it.

The shim is loaded from ``SHIM_PATH`` (``target/shim`` of the checkout this file sits in) unless
a caller names another file (``shim_logger(..., shim=path)``): a Dask worker, which has no
checkout, loads the copy the client sent it (examples/fmu_pool.py). Each file is loaded once
per process and every loaded copy hands its messages to the same sink.

Not ``fmpy.logging.addLoggerProxy``: its native proxy keeps ONE process-wide pointer to the
Python logger, and fmpy's own default callbacks also go through that proxy. Registering a
short-lived logger there left the default callbacks calling a freed ctypes function once the test
that owned it had finished: a segfault in a later test, depending on test order.
"""

from __future__ import annotations

import itertools
from ctypes import CDLL, CFUNCTYPE, c_char_p, c_int, c_void_p, cast
from pathlib import Path

SHIM_PATH = Path(__file__).resolve().parents[1] / "target" / "shim" / "liblogger_shim.so"


def _dispatch(environment, instance_name, status, category, message_format, message):
    handler = _HANDLERS.get(environment or 0)
    if handler is not None:
        handler(environment, instance_name, status, category, message_format, message)


# Made once per process: Dask's upload_file re-executes this module on a worker (importlib.reload)
# whenever a client sends it again. The loaded shims keep pointing at the first sink, and the
# instances made before keep their environments and handlers.
_SINK_TYPE = globals().get("_SINK_TYPE") or CFUNCTYPE(None, c_void_p, c_char_p, c_int, c_char_p,
                                                       c_char_p, c_char_p)
_SINK = globals().get("_SINK") or _SINK_TYPE(lambda *arguments: _dispatch(*arguments))
_HANDLERS: dict[int, object] = globals().get("_HANDLERS", {})
_SHIMS: dict[str, CDLL] = globals().get("_SHIMS", {})  # resolved path -> the loaded shim
_next_environment = globals().get("_next_environment") or itertools.count(0x4C0600)


def shim_file(path=None) -> Path:
    """``path`` (default ``SHIM_PATH``) if it is a file; otherwise a RuntimeError naming it."""
    if path is None:
        path, built_by = SHIM_PATH, "build it with `make shim` (make demo and make test do)"
    else:
        path, built_by = Path(path), "the FMI logger shim (`make shim` builds it from " \
            "tests/c/logger_shim.c as target/shim/liblogger_shim.so)"
    if not path.is_file():
        raise RuntimeError(f"{path} not found: {built_by}")
    return path


def load_shim(path=None) -> CDLL:
    """The shim library at ``path`` (default ``SHIM_PATH``), loaded once per process, its
    messages going to this module's sink."""
    path = shim_file(path).resolve()
    shim = _SHIMS.get(str(path))
    if shim is None:
        shim = CDLL(str(path))
        shim.logger_shim_set_sink.argtypes = [_SINK_TYPE]
        shim.logger_shim_set_sink(_SINK)
        _SHIMS[str(path)] = shim
    return shim


def shim_logger(handler, environment: int | None = None, shim=None) -> tuple[int, int]:
    """(address of the shim logger, componentEnvironment) for an instance whose log calls go to
    ``handler(environment, instance_name, status, category, format, formatted_message)``; a new
    environment value unless one is given. Keep the instance's environment value unique: the
    handler stays registered for it (``release`` drops it). ``shim``: the shim's file (default
    ``SHIM_PATH``)."""
    library = load_shim(shim)
    if environment is None:
        environment = next(_next_environment)
    _HANDLERS[environment] = handler
    return cast(library.logger_shim, c_void_p).value, environment


def release(environment: int) -> None:
    """Forget the handler of ``environment`` (after fmi2FreeInstance of its instance)."""
    _HANDLERS.pop(environment, None)


if __name__ == "__main__":
    import sys as _sys

    print("examples/fmi_logger.py is a module used by the other examples and the tests; it has nothing "
          "to run. Its documentation: python -c 'import fmi_logger; help(fmi_logger)' (from examples/).")
    _sys.exit(0)

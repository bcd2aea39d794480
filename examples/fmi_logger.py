"""The FMI logger callback for Python drivers of the FMU: a real C-variadic function.

``fmi2CallbackLogger`` is variadic: the FMU calls ``logger(env, instance, status, category,
"%s", message)``. A ctypes callback cannot be variadic, and calling a non-variadic function
through a variadic pointer is undefined behaviour (on some ABIs, e.g. Apple arm64, the variadic
arguments are not where a sixth fixed argument would be). So every Python driver in this
repository gives the FMU the C shim of ``tests/c/logger_shim.c`` (``make shim`` builds
``target/shim/liblogger_shim.so``; ``make demo`` and ``make test`` do). It formats each message
with vsnprintf and passes the finished text to one non-variadic sink per process; the sink
here dispatches by ``componentEnvironment`` to the handler registered for it.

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
_SINK_TYPE = CFUNCTYPE(None, c_void_p, c_char_p, c_int, c_char_p, c_char_p, c_char_p)
_HANDLERS: dict[int, object] = {}
_next_environment = itertools.count(0x4C0600)


def _dispatch(environment, instance_name, status, category, message_format, message):
    handler = _HANDLERS.get(environment or 0)
    if handler is not None:
        handler(environment, instance_name, status, category, message_format, message)


_SINK = _SINK_TYPE(_dispatch)
_SHIM = None


def shim_logger(handler, environment: int | None = None) -> tuple[int, int]:
    """(address of the shim logger, componentEnvironment) for an instance whose log calls go to
    ``handler(environment, instance_name, status, category, format, formatted_message)``; a new
    environment value unless one is given. Keep the instance's environment value unique: the
    handler stays registered for it (``release`` drops it)."""
    global _SHIM
    if _SHIM is None:
        if not SHIM_PATH.is_file():
            raise RuntimeError(f"{SHIM_PATH} not found: build it with `make shim` "
                               "(make demo and make test do)")
        _SHIM = CDLL(str(SHIM_PATH))
        _SHIM.logger_shim_set_sink.argtypes = [_SINK_TYPE]
        _SHIM.logger_shim_set_sink(_SINK)
    if environment is None:
        environment = next(_next_environment)
    _HANDLERS[environment] = handler
    return cast(_SHIM.logger_shim, c_void_p).value, environment


def release(environment: int) -> None:
    """Forget the handler of ``environment`` (after fmi2FreeInstance of its instance)."""
    _HANDLERS.pop(environment, None)


if __name__ == "__main__":
    import sys as _sys

    print("examples/fmi_logger.py is a module used by the other examples and the tests; it has nothing "
          "to run. Its documentation: python -c 'import fmi_logger; help(fmi_logger)' (from examples/).")
    _sys.exit(0)

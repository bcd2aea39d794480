"""The logger callback of the packaged FMU, through raw ctypes: a NULL logger makes
fmi2Instantiate return NULL without crashing; an instance name with printf directives and
10 000 characters is passed back verbatim on every log call, never interpreted; the
componentEnvironment pointer given at instantiation comes back on every log call; and a
message containing % is passed as the argument of a fixed "%s" format.
"""

from __future__ import annotations

import ctypes
from ctypes import CFUNCTYPE, POINTER, byref, c_char_p, c_double, c_int, c_size_t, c_uint, c_void_p

import pytest

LOGGER = CFUNCTYPE(None, c_void_p, c_char_p, c_int, c_char_p, c_char_p, c_char_p)


class Callbacks(ctypes.Structure):
    _fields_ = [("logger", c_void_p), ("allocateMemory", c_void_p), ("freeMemory", c_void_p),
                ("stepFinished", c_void_p), ("componentEnvironment", c_void_p)]


@pytest.fixture(scope="module")
def lib(library_path):
    library = ctypes.CDLL(str(library_path))
    library.fmi2Instantiate.restype = c_void_p
    library.fmi2Instantiate.argtypes = [c_char_p, c_int, c_char_p, c_char_p, POINTER(Callbacks),
                                        c_int, c_int]
    library.fmi2FreeInstance.argtypes = [c_void_p]
    library.fmi2GetReal.argtypes = [c_void_p, POINTER(c_uint), c_size_t, POINTER(c_double)]
    library.fmi2SetDebugLogging.argtypes = [c_void_p, c_int, c_size_t, POINTER(c_char_p)]
    library.fmi2Reset.argtypes = [c_void_p]
    library.fmi2SetupExperiment.argtypes = [c_void_p, c_int, c_double, c_double, c_int, c_double]
    library.fmi2EnterInitializationMode.argtypes = [c_void_p]
    return library


class Recorder:
    def __init__(self):
        self.calls = []
        self.function = LOGGER(self._log)

    def _log(self, environment, name, status, category, message_format, message):
        self.calls.append((environment, name, status, category, message_format, message))


def test_a_null_logger_is_refused_with_null(lib, model_description):
    callbacks = Callbacks(None, None, None, None, None)
    component = lib.fmi2Instantiate(b"x", 1, model_description.guid.encode(), b"file:///tmp",
                                    byref(callbacks), 0, 1)
    assert component is None
    lib.fmi2FreeInstance(None)


def test_name_and_environment_come_back_verbatim_on_every_call(lib, model_description):
    recorder = Recorder()
    environment = 0x5EED_F00D_0000
    callbacks = Callbacks(ctypes.cast(recorder.function, c_void_p).value, None, None, None,
                          environment)
    name = b"%s%n%d" + b"x" * 10_000 + b"%p%%"
    component = lib.fmi2Instantiate(name, 1, model_description.guid.encode(), b"file:///tmp",
                                    byref(callbacks), 0, 1)
    assert component
    try:
        lib.fmi2SetupExperiment(component, 0, 0.0, 0.0, 0, 0.0)
        lib.fmi2EnterInitializationMode(component)
        value = c_double()
        assert lib.fmi2GetReal(component, byref(c_uint(999_999)), 1, byref(value)) == 3
        categories = (c_char_p * 1)(b"%n%s%d")
        assert lib.fmi2Reset(component) == 0
        assert lib.fmi2SetDebugLogging(component, 1, 1, categories) == 3
    finally:
        lib.fmi2FreeInstance(component)
    assert len(recorder.calls) >= 5, recorder.calls
    for env, logged_name, _, _, message_format, _ in recorder.calls:
        assert env == environment
        assert logged_name == name
        assert message_format == b"%s"
    messages = [message.decode() for *_, message in recorder.calls]
    assert any("unknown value reference 999999" in m for m in messages), messages
    assert any('"%n%s%d"' in m for m in messages), messages

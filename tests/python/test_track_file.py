"""A measured track from a file (track.source = file, track.file; docs/model.md §7): the file
track gives the wheel-rail force of the same profile fed through the input trackIrregularity
with input derivatives at 10 µs steps; a bad file is refused at fmi2ExitInitializationMode with
its name, line and reason, and the instance stays usable; a file:// URI names the same file."""

from __future__ import annotations

import math

import numpy as np
import pytest
from fmpy.fmi1 import FMICallException

from fmu_driver import LogCapture, in_initialization_mode

RADIUS = 0.43
SPEED = 300 / 3.6  # m/s
OMEGA = SPEED / RADIUS
STEP = 1e-5
DURATION = 0.1  # 8.3 m of track
FILE = 5  # track.source = file
EXTERNAL = 4
SUSPENSION = {"supportStiffness": 1.2e6, "supportDamping": 1.5e4}

# The profile: 1 mm of 10 m (8.3 Hz at 300 km/h) and 0.05 mm of 2 m (42 Hz). Both are sines, so
# the rail starts at 0 with no acceleration: an external track's equilibrium at t = 0 takes
# the rail's acceleration from the second input derivative, a file track (like a generated
# one) starts with none, and here both are 0.
WAVES = [(1e-3, 10.0), (5e-5, 2.0)]


def z(x):
    return sum(a * np.sin(2 * np.pi * x / w) for a, w in WAVES)


def dz(x):
    return sum(a * 2 * np.pi / w * np.cos(2 * np.pi * x / w) for a, w in WAVES)


def d2z(x):
    return sum(-a * (2 * np.pi / w) ** 2 * np.sin(2 * np.pi * x / w) for a, w in WAVES)


def write_profile(path):
    """The profile at unequal spacing (0.07 m and 0.13 m in turn) from -2 m to 12 m, with a
    header and a comment; returns the points."""
    x = [-2.0]
    while x[-1] < 12.0:
        x.append(x[-1] + (0.07 if len(x) % 2 else 0.13))
    x = np.array(x)
    lines = ["# the test's profile: two sines", "distance [m], irregularity [m]"]
    lines += [f"{float(xk)!r}, {float(zk)!r}" for xk, zk in zip(x, z(x))]
    path.write_text("\n".join(lines) + "\n")
    return x, z(x)


def run(unzipdir, model_description, settings, external=False, steps=round(DURATION / STEP)):
    """wheelRailForce after each step; on an external track the master sends z, V z' and V² z''
    at the FMU's distance output at the start of each step."""
    log = LogCapture()
    slave, vr = in_initialization_mode(unzipdir, model_description,
                                       {"shaftSpeed": OMEGA, **SUSPENSION, **settings}, log)
    ti = vr["trackIrregularity"]

    def send(x):
        slave.setReal([ti], [z(x)])
        slave.setRealInputDerivatives([ti, ti], [1, 2], [SPEED * dz(x), SPEED**2 * d2z(x)])

    try:
        if external:
            send(0.0)
        slave.exitInitializationMode()
        sigma = slave.getReal([vr["track.standardDeviation"]])[0]
        force = []
        for n in range(steps):
            if external:
                send(slave.getReal([vr["distance"]])[0])
            slave.doStep(currentCommunicationPoint=n * STEP, communicationStepSize=STEP)
            force.append(slave.getReal([vr["wheelRailForce"]])[0])
        slave.terminate()
    finally:
        slave.freeInstance()
    return np.array(force), sigma


def test_the_file_track_gives_the_force_of_the_same_profile_fed_as_input(
        unzipdir, model_description, tmp_path):
    path = tmp_path / "profile.csv"
    x, zs = write_profile(path)
    from_file, sigma = run(unzipdir, model_description,
                           {"track.source": FILE, "track.file": str(path)})
    fed, _ = run(unzipdir, model_description, {"track.source": EXTERNAL}, external=True)
    dynamic = (fed.max() - fed.min()) / 2
    # The rail moves the wheel: a dynamic force of some kN on the 30 kN static load.
    assert dynamic > 2000.0, dynamic
    difference = np.abs(from_file - fed).max()
    # The force follows the rail's acceleration V² z'': the file's natural cubic spline on
    # 0.07-0.13 m spacing (C², z'' within O(h²)) against the sines' Taylor polynomials over
    # 0.83 mm steps. Measured: 5.3 N, 0.10 % of the 5.3 kN dynamic force (a C¹ Catmull-Rom-like
    # curve with three-point slopes gave 216 N, 4.1 %). Tolerance 0.5 % of it.
    assert difference < 0.005 * dynamic, (difference, dynamic)
    # A track shifted by one spacing is far outside that tolerance: the check can fail.
    shifted = tmp_path / "shifted.csv"
    shifted.write_text("".join(f"{float(xk) + 0.1!r},{float(zk)!r}\n" for xk, zk in zip(x, zs)))
    off, _ = run(unzipdir, model_description, {"track.source": FILE, "track.file": str(shifted)})
    assert np.abs(off - fed).max() > 0.05 * dynamic
    # The standard deviation over the file's 14 m: that of the points, trapezoidal rule.
    dx = np.diff(x)
    mean = np.sum(dx * (zs[1:] + zs[:-1]) / 2) / (x[-1] - x[0])
    variance = np.sum(dx * ((zs[1:] - mean) ** 2 + (zs[:-1] - mean) ** 2) / 2) / (x[-1] - x[0])
    assert sigma == pytest.approx(math.sqrt(variance), rel=1e-12)


BAD_FILES = [
    # (name, content, the words the refusal must carry after the file's name)
    ("unsorted.csv", "0,0\n1,0\n2,0\n# comment\n12.5,0\n12.0,0\n",
     ', line 6: distance 12.0 m is not above the previous 12.5 m'),
    ("words.csv", "distance,z\n0,0\nabc,0.001\n2,0\n3,0\n",
     ', line 3: distance "abc" is not a number'),
    ("short.csv", "0,0\n1,0\n", ' holds 2 points; at least 4 are needed'),
    ("large.csv", "0,0\n1,0.5\n2,0\n3,0\n",
     ', line 2: irregularity 0.5 m exceeds 0.1 m in magnitude'),
    ("millimetres.csv", "0,0\n1,5\n2,0\n3,0\n",
     ', line 2: irregularity 5 m exceeds 0.1 m in magnitude (the range of the input '
     'trackIrregularity); the file is in metres (millimetres? divide by 1000)'),
    ("missing.csv", None, ' cannot be read: No such file or directory'),
]


@pytest.mark.parametrize("name,content,words", BAD_FILES, ids=[b[0] for b in BAD_FILES])
def test_a_bad_file_is_refused_with_its_name_line_and_reason(unzipdir, model_description,
                                                             tmp_path, name, content, words):
    path = tmp_path / name
    if content is not None:
        path.write_text(content)
    log = LogCapture()
    slave, vr = in_initialization_mode(unzipdir, model_description,
                                       {"track.source": FILE, "track.file": str(path)}, log)
    try:
        with pytest.raises(FMICallException):
            slave.exitInitializationMode()
        message = log.messages()[-1]
        assert f'fmi2ExitInitializationMode: track.file "{path}"{words}' in message, message
        # Nothing crashed: the instance answers in state Error and fmi2Reset brings it back.
        assert slave.getString([vr["track.file"]]) == [str(path).encode()]
        slave.reset()
        slave.setupExperiment(startTime=0.0)
        slave.enterInitializationMode()
        assert slave.getString([vr["track.file"]]) == [b""]
    finally:
        slave.freeInstance()


def test_a_file_source_without_a_file_name_is_refused(unzipdir, model_description):
    log = LogCapture()
    slave, _ = in_initialization_mode(unzipdir, model_description, {"track.source": FILE}, log)
    try:
        with pytest.raises(FMICallException):
            slave.exitInitializationMode()
        assert 'track.file "" names no file: track.source = file needs' in log.messages()[-1]
    finally:
        slave.freeInstance()


def test_a_file_uri_names_the_same_file_and_the_state_keeps_the_name(
        unzipdir, model_description, tmp_path):
    path = tmp_path / "a profile.csv"  # a space: %20 in the URI
    write_profile(path)
    uri = path.as_uri()
    assert "%20" in uri
    by_path, sigma_path = run(unzipdir, model_description,
                              {"track.source": FILE, "track.file": str(path)}, steps=300)
    by_uri, sigma_uri = run(unzipdir, model_description,
                            {"track.source": FILE, "track.file": uri}, steps=300)
    assert by_uri.tobytes() == by_path.tobytes()
    assert sigma_uri == sigma_path > 5e-4  # 0.68 mm over the file's 14 m
    # The name is a parameter like the others: read back, and kept by a serialized FMU state.
    slave, vr = in_initialization_mode(unzipdir, model_description,
                                       {"track.source": FILE, "track.file": uri})
    try:
        slave.exitInitializationMode()
        assert slave.getString([vr["track.file"]]) == [uri.encode()]
        state = slave.getFMUstate()
        blob = slave.serializeFMUstate(state)
        slave.freeFMUstate(state)
    finally:
        slave.freeInstance()
    other, vr = in_initialization_mode(unzipdir, model_description, {})
    try:
        assert other.getString([vr["track.file"]]) == [b""]
        state = other.deSerializeFMUstate(blob)
        other.setFMUstate(state)
        other.freeFMUstate(state)
        assert other.getString([vr["track.file"]]) == [uri.encode()]
        assert other.getInteger([vr["track.source"]]) == [FILE]
    finally:
        other.freeInstance()

"""A quarter-bogie vehicle model in Python, coupled step by step to AxleBoxBearing.fmu.

Coupling design (docs/model.md §4, §5, §8; README "Coupling to a vehicle model"):

- The FMU's support spring-damper IS the primary suspension: supportStiffness = k_p,
  supportDamping = c_p, and its "frame" is the bogie. Python integrates the bogie mass m_g
  (vertical) under gravity, the car-body load W (constant, applied to the bogie) and the
  reaction of the suspension: the bogie receives -supportForce.z.
- Load path car body -> bogie -> primary suspension -> housing: the FMU's carBodyLoad (a force
  pressing the housing down directly) is set to 0, and the load reaches the housing through the
  spring. The FMU's default P0 = carBodyLoad + bearing weight would then be too small, so
  staticWheelLoadOverride = W + m_g g + (m_o + m_r + N_b m_b) g, the true static wheel load
  (64 kN here): the FMU starts in equilibrium with the suspension carrying W + m_g g, the housing
  46.1 mm ((W + m_g g)/k_p) below the unloaded spring's position. The rollers are described relative to the housing,
  so where it sits changes nothing.
- Explicit, master-owned scheme, the same for every importer. Step n, [t_n, t_n + h_n]:
  1. inputs at t_n: frame z_n and velocity v_n; external track: TI at the wheel's distance x_n
     (read from the FMU) and, by the `interpolation` of the scenario,
     - "derivatives": fmi2SetRealInputDerivatives with dz/dt = v_n, d2z/dt2 = dv/dt = a_(n-1),
       dTI/dt = V dTI/dx, d2TI/dt2 = V^2 d2TI/dx2 (the FMU follows each input on its
       second-order Taylor polynomial inside the step);
     - "rates": the rate inputs only (trackIrregularityRate = V dTI/dx; frameVelocity is the
       frame's rate anyway), for importers without input derivatives (libcosim here);
     - "held": no track rate at all: the track is a staircase, its steps of V h dTI/dx meet the
       9e8 N/m wheel-rail contact as force steps (shown in the README, not recommended);
  2. the FMU steps (doStep);
  3. the bogie advances with the mean of the suspension force at t_n and t_(n+1) held over the
     step (exact for a constant acceleration); before the first step only t_1's is known.
  Communication steps may change from step to step; times are kept in integer nanoseconds.
- At t = 0 the master hands over TI(0) and its rate (and derivatives) in initialization mode:
  the FMU starts with the bearing moving with the rail, so a rail already moving at t = 0 does
  not start a wheel bounce.

The default bogie is a realistic one: W = 49.4 kN, m_g = 600 kg, k_p = 1.2e6 N/m,
c_p = 1.5e4 N s/m: static wheel load 64 kN, static deflection 46 mm, bounce frequency 7.1 Hz.
The FMU refuses (fmi2Discard, "ring displacement out of range") a housing more than 0.25 m from
its frame or an inner ring more than 10 mm from the outer ring; neither happens here.

Run: .venv/bin/python examples/cosim_vehicle.py [--fmu path/to/AxleBoxBearing.fmu]
Writes results/cosim_vehicle.png and prints a summary, including the wheel-rail force amplitude
on a 1 mm, 10 m cosine rail at 300 km/h with 1 ms steps for each interpolation against 10 us.
"""

from __future__ import annotations

import math
import shutil
import sys
import tempfile
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
DEFAULT_FMU = ROOT / "target" / "fmu" / "AxleBoxBearing.fmu"
RESULTS = ROOT / "results"
GRAVITY = 9.81  # as in the FMU (src/model/parameters.rs)

TRACK_SOURCE = {"none": 1, "germanLowDisturbance": 2, "germanHighDisturbance": 3, "external": 4}

RECORDED = [
    "supportForce.z",
    "wheelRailForce",
    "trackIrregularityAtWheel",
    "distance",
    "vehicleSpeed",
    "outerRing.displacement.z",
    "innerRing.displacement.z",
    "outerRing.acceleration.z",
]
CONTACT_LOST = "wheelRailContactLost"


@dataclass
class Bogie:
    """Quarter bogie on one axle box's primary suspension."""

    mass: float = 600.0  # m_g: a quarter of a ~2.4 t bogie frame [kg]
    car_body_load: float = 49_400.0  # W on this axle box [N]: a 13 t axle load with the rest
    stiffness: float = 1.2e6  # k_p [N/m]
    damping: float = 1.5e4  # c_p [N s/m]

    @property
    def static_load(self) -> float:
        """W + m_g g: what the suspension carries at rest [N]."""
        return self.car_body_load + self.mass * GRAVITY

    @property
    def static_deflection(self) -> float:
        return self.static_load / self.stiffness

    @property
    def bounce_frequency(self) -> float:
        return math.sqrt(self.stiffness / self.mass) / (2 * math.pi)


INTERPOLATIONS = ("derivatives", "rates", "held")


@dataclass
class Scenario:
    """What to run: the bogie, the track, the FMU parameters and the start."""

    bogie: Bogie = field(default_factory=Bogie)
    track: str = "none"  # a TRACK_SOURCE key
    profile: object = None  # callable distance [m] -> rail height [m], for track = external
    parameters: dict = field(default_factory=dict)  # further FMU parameters by name
    preloaded: bool = True  # FMU starts with the suspension carrying W + m_g g
    initial_offset: float = 0.0  # bogie displacement at t = 0 from where the FMU settled [m]
    interpolation: str = "derivatives"  # one of INTERPOLATIONS (module docstring)


def step_sequence(stop: float, pattern_us=(50, 100)) -> list[int]:
    """Communication steps in ns cycling through `pattern_us` until `stop` [s] (last one cut)."""
    steps, total, k, stop_ns = [], 0, 0, round(stop * 1e9)
    while total < stop_ns:
        h = min(round(pattern_us[k % len(pattern_us)] * 1000), stop_ns - total)
        steps.append(h)
        total += h
        k += 1
    return steps


def random_steps(stop: float, choices_us=(50, 75, 100), seed=7) -> list[int]:
    rng = np.random.default_rng(seed)
    return step_sequence(stop, tuple(rng.choice(choices_us, size=round(stop / 50e-6) + 1)))


def cosine_dip(depth: float, length: float, start: float):
    """Rail profile: a single smooth dip (negative depth = bump) of `length` from `start`."""

    def profile(x: float) -> float:
        s = (x - start) / length
        return -0.5 * depth * (1 - math.cos(2 * math.pi * s)) if 0.0 <= s <= 1.0 else 0.0

    return profile


def cosine_rail(amplitude: float, wavelength: float, phase: float = 0.0):
    """Rail profile a cos(2 pi x / lambda + phase): with phase -pi/2 the rail is rising at x = 0."""

    def profile(x: float) -> float:
        return amplitude * math.cos(2 * math.pi * x / wavelength + phase)

    return profile


def force_amplitude(r, every_s=1e-3, after_s=0.02) -> float:
    """Dynamic wheel-rail force amplitude max |P - mean P| after `after_s`, from the samples on a
    common `every_s` grid (so that runs with different steps are read at the same instants)."""
    t, p = r["time"], r["wheelRailForce"]
    on_grid = (np.abs(t / every_s - np.round(t / every_s)) < 1e-6) & (t >= after_s - 1e-12)
    p = p[on_grid]
    return float(np.max(np.abs(p - np.mean(p))))


def slopes(profile, x: float, dx: float = 1e-3) -> tuple[float, float]:
    """dTI/dx and d2TI/dx2 of a rail profile by central differences (smooth profiles)."""
    ahead, here, behind = profile(x + dx), profile(x), profile(x - dx)
    return (ahead - behind) / (2 * dx), (ahead - 2 * here + behind) / (dx * dx)


class VehicleMaster:
    """The bogie and the coupling scheme; importer independent (see the module docstring)."""

    def __init__(self, scenario: Scenario, speed: float):
        if scenario.interpolation not in INTERPOLATIONS:
            raise ValueError(f"interpolation must be one of {INTERPOLATIONS}, not {scenario.interpolation!r}")
        self.s = scenario
        self.z = scenario.initial_offset  # bogie (= frame) displacement, up [m]
        self.v = 0.0
        self.a = 0.0  # last acceleration (predictor)
        self.force_prev = None  # suspension force on the bogie at t_n [N]
        self.distance = 0.0
        self.speed = speed  # vehicle speed V [m/s], from the FMU after each step

    def fmu_parameters(self, bearing_weight: float) -> dict:
        b = self.s.bogie
        p = {
            "supportStiffness": b.stiffness,
            "supportDamping": b.damping,
            "track.source": TRACK_SOURCE[self.s.track],
        }
        if self.s.preloaded:
            p["staticWheelLoadOverride"] = b.static_load + bearing_weight
        p.update(self.s.parameters)
        return p

    def initial_inputs(self) -> tuple[dict, dict]:
        """Inputs and input derivatives at t = 0, given in initialization mode: the FMU settles
        with the bogie where it is 'at rest' and the bearing moving with the rail."""
        u = {"carBodyLoad": 0.0, "frameDisplacement.z": 0.0, "frameVelocity.z": 0.0}
        u2, d = self._track(u)
        return u2, d

    def inputs(self) -> tuple[dict, dict]:
        """Inputs at t_n and the input derivatives for the step (by name: {order: value})."""
        u = {"frameDisplacement.z": self.z, "frameVelocity.z": self.v}
        d = {}
        if self.s.interpolation == "derivatives":
            d = {"frameDisplacement.z": {1: self.v, 2: self.a}, "frameVelocity.z": {1: self.a}}
        u, track = self._track(u)
        d.update(track)
        return u, d

    def _track(self, u: dict) -> tuple[dict, dict]:
        if self.s.track != "external":
            return u, {}
        x, speed = self.distance, self.speed
        u = dict(u, trackIrregularity=self.s.profile(x))
        slope, curvature = slopes(self.s.profile, x)
        if self.s.interpolation == "rates":
            u["trackIrregularityRate"] = speed * slope
        elif self.s.interpolation == "derivatives":
            return u, {"trackIrregularity": {1: speed * slope, 2: speed * speed * curvature}}
        return u, {}

    def advance(self, h: float, outputs: dict):
        b = self.s.bogie
        force = -outputs["supportForce.z"]  # the bogie receives the opposite of the housing's
        mean = force if self.force_prev is None else 0.5 * (force + self.force_prev)
        a = (mean - b.static_load) / b.mass
        self.z += self.v * h + 0.5 * a * h * h
        self.v += a * h
        self.a, self.force_prev = a, force
        self.distance, self.speed = outputs["distance"], outputs["vehicleSpeed"]


def _variables(model_description):
    return {v.name: v for v in model_description.modelVariables}


def start_value(model_description, parameters: dict, name: str) -> float:
    """A variable's value in `parameters`, else its start value in the XML."""
    return float(parameters.get(name, _variables(model_description)[name].start))


def vehicle_speed(model_description, parameters: dict) -> float:
    """V = shaftSpeed * wheelRadius at t = 0 [m/s]."""
    return start_value(model_description, parameters, "shaftSpeed") * start_value(
        model_description, parameters, "wheelRadius")


def bearing_weight(model_description, parameters: dict) -> float:
    """(m_o + m_r + N_b m_b) g from the XML start values and any overrides."""
    v = _variables(model_description)

    def value(name):
        return float(parameters.get(name, v[name].start))

    mass = value("outerRingMass") + value("innerRingMass") + value("rollerCount") * value("rollerMass")
    return mass * GRAVITY


class FmpyBackend:
    """The FMU through fmpy's FMU2Slave."""

    def __init__(self, fmu_path, log=None):
        from fmpy import extract, read_model_description
        from fmpy.fmi2 import FMU2Slave

        self.md = read_model_description(str(fmu_path), validate=False)
        self.vars = _variables(self.md)
        self._dir = extract(str(fmu_path), unzipdir=tempfile.mkdtemp(prefix="cosim_vehicle_"))
        self.slave = FMU2Slave(
            guid=self.md.guid,
            unzipDirectory=self._dir,
            modelIdentifier=self.md.coSimulation.modelIdentifier,
            instanceName="axlebox",
        )
        self.log = log  # keep the LogCapture alive as long as the instance
        self.slave.instantiate(callbacks=log.callbacks if log else None, loggingOn=log is not None)
        self.statuses = []

    def set(self, values: dict):
        for name, value in values.items():
            var = self.vars[name]
            if var.type == "Real":
                self.slave.setReal([var.valueReference], [float(value)])
            elif var.type in ("Integer", "Enumeration"):
                self.slave.setInteger([var.valueReference], [int(value)])
            elif var.type == "Boolean":
                self.slave.setBoolean([var.valueReference], [bool(value)])
            else:
                raise ValueError(name)

    def get(self, names) -> dict:
        reals = self.slave.getReal([self.vars[n].valueReference for n in names])
        out = dict(zip(names, reals))
        out[CONTACT_LOST] = bool(self.slave.getBoolean([self.vars[CONTACT_LOST].valueReference])[0])
        return out

    def set_derivatives(self, derivatives: dict):
        """fmi2SetRealInputDerivatives for {name: {order: value}}."""
        vrs, orders, values = [], [], []
        for name, by_order in derivatives.items():
            for order, value in by_order.items():
                vrs.append(self.vars[name].valueReference)
                orders.append(order)
                values.append(float(value))
        if vrs:
            self.slave.setRealInputDerivatives(vrs, orders, values)

    def initialize(self, parameters: dict, inputs: dict, derivatives: dict | None = None):
        self.set(parameters)
        self.slave.setupExperiment(startTime=0.0)
        self.slave.enterInitializationMode()
        self.set(inputs)
        self.set_derivatives(derivatives or {})
        self.slave.exitInitializationMode()

    def step(self, t_ns: int, h_ns: int, inputs: dict, derivatives: dict | None = None) -> dict:
        self.set(inputs)
        self.set_derivatives(derivatives or {})
        # fmi2DoStep itself: FMU2Slave.doStep drops the status (a warning would be lost).
        self.statuses.append(int(self.slave.fmi2DoStep(self.slave.component, t_ns * 1e-9, h_ns * 1e-9, 1)))
        return self.get(RECORDED)

    def close(self):
        try:
            self.slave.terminate()
        finally:
            self.slave.freeInstance()
            shutil.rmtree(self._dir, ignore_errors=True)


class LibcosimBackend:
    """The FMU as a slave of libcosim's own execution (fixed communication step only):
    parameters and initialization inputs as initial values, inputs per step through an override
    manipulator (applied when the next step commences), outputs from a last-value observer."""

    def __init__(self, fmu_path, step_ns: int):
        from fmpy import read_model_description
        from libcosimpy.CosimExecution import CosimExecution
        from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
        from libcosimpy.CosimManipulator import CosimManipulator
        from libcosimpy.CosimObserver import CosimObserver
        from libcosimpy.CosimSlave import CosimLocalSlave

        log_output_level(CosimLogLevel.WARNING)
        self.md = read_model_description(str(fmu_path), validate=False)
        self.vars = _variables(self.md)
        self.step_ns = step_ns
        self.execution = CosimExecution.from_step_size(step_size=step_ns)
        self._slave = CosimLocalSlave(fmu_path=str(fmu_path), instance_name="axlebox")
        self.index = self.execution.add_local_slave(local_slave=self._slave)
        self.observer = CosimObserver.create_last_value()
        self.execution.add_observer(observer=self.observer)
        self.manipulator = CosimManipulator.create_override()
        self.execution.add_manipulator(manipulator=self.manipulator)

    def initialize(self, parameters: dict, inputs: dict, derivatives: dict | None = None):
        assert not derivatives, "libcosimpy has no input derivatives: use interpolation='rates'"
        ex = self.execution
        for name, value in {**parameters, **inputs}.items():
            var = self.vars[name]
            if var.type == "Enumeration":
                # libcosimpy 0.0.6 has no Enumeration setter (integer_initial_value refuses one).
                assert int(value) == int(var.start), f"libcosimpy cannot set the Enumeration {name}"
                continue
            if var.type == "Real":
                ok = ex.real_initial_value(self.index, var.valueReference, float(value))
            elif var.type == "Integer":
                ok = ex.integer_initial_value(self.index, var.valueReference, int(value))
            else:
                ok = ex.boolean_initial_value(self.index, var.valueReference, bool(value))
            assert ok, f"libcosim refused the initial value of {name}"

    def step(self, t_ns: int, h_ns: int, inputs: dict, derivatives: dict | None = None) -> dict:
        assert not derivatives, "libcosimpy has no input derivatives: use interpolation='rates'"
        assert h_ns == self.step_ns, "libcosim's fixed-step execution: one step size"
        names = list(inputs)
        vrs = [self.vars[n].valueReference for n in names]
        assert self.manipulator.slave_real_values(self.index, vrs, [float(inputs[n]) for n in names])
        assert self.execution.step(step_count=1), "libcosim step failed"
        assert self.execution.status().current_time == t_ns + h_ns
        reals = self.observer.last_real_values(
            slave_index=self.index, variable_references=[self.vars[n].valueReference for n in RECORDED])
        out = dict(zip(RECORDED, reals))
        out[CONTACT_LOST] = bool(self.observer.last_boolean_values(
            slave_index=self.index, variable_references=[self.vars[CONTACT_LOST].valueReference])[0])
        return out

    def close(self):
        pass


def run(backend, scenario: Scenario, steps_ns) -> dict:
    """Co-simulate over the given communication steps; arrays at t_1 .. t_N (after each step)."""
    master = VehicleMaster(scenario, vehicle_speed(backend.md, scenario.parameters))
    backend.initialize(master.fmu_parameters(bearing_weight(backend.md, scenario.parameters)),
                       *master.initial_inputs())
    rows, t_ns = [], 0
    for h_ns in steps_ns:
        h = h_ns * 1e-9
        u, d = master.inputs()
        out = backend.step(t_ns, h_ns, u, d)
        t_ns += h_ns
        master.advance(h, out)
        rows.append((t_ns * 1e-9, master.z, master.v, u["frameDisplacement.z"],
                     u.get("trackIrregularity", math.nan), out))
    result = {
        "time": np.array([r[0] for r in rows]),
        "bogie.z": np.array([r[1] for r in rows]),
        "bogie.v": np.array([r[2] for r in rows]),
        "input.frameDisplacement.z": np.array([r[3] for r in rows]),
        "input.trackIrregularity": np.array([r[4] for r in rows]),
    }
    for name in RECORDED + [CONTACT_LOST]:
        result[name] = np.array([r[5][name] for r in rows])
    return result


def run_fmpy(fmu_path, scenario: Scenario, steps_ns, log=None) -> dict:
    backend = FmpyBackend(fmu_path, log=log)
    try:
        result = run(backend, scenario, steps_ns)
        result["statuses"] = list(backend.statuses)
        return result
    finally:
        backend.close()


def run_libcosim(fmu_path, scenario: Scenario, step_ns: int, count: int) -> dict:
    backend = LibcosimBackend(fmu_path, step_ns)
    return run(backend, scenario, [step_ns] * count)


def main() -> int:
    import argparse

    parser = argparse.ArgumentParser(
        description="Couple a quarter bogie (Python) to AxleBoxBearing.fmu with 1 ms communication steps.")
    parser.add_argument("--fmu", default=str(DEFAULT_FMU), help="the FMU (default: %(default)s)")
    parser.add_argument("--stop", type=float, default=0.5, help="simulated time [s] (default: %(default)s)")
    parser.add_argument("--step", type=float, default=1e-3,
                        help="communication step [s] (default: %(default)s)")
    args = parser.parse_args()
    fmu = Path(args.fmu)
    if not fmu.is_file():
        print(f"{fmu} not found: build it with `make fmu`", file=sys.stderr)
        return 1
    if not (0 < args.stop <= 10 and 1e-6 <= args.step <= args.stop):
        print(f"--stop must lie in (0, 10] s and --step in [1e-6 s, stop], not {args.stop}, {args.step}",
              file=sys.stderr)
        return 2
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    step_ns = round(args.step * 1e9)
    steps = step_sequence(args.stop, (step_ns / 1000,))
    bogie = Bogie()
    speed = 300 / 3.6  # m/s
    fast = {"shaftSpeed": speed / 0.43}  # wheelRadius 0.43 m
    cases = {
        "1 mm, 10 m cosine rail": Scenario(bogie=bogie, track="external", profile=cosine_rail(1e-3, 10.0),
                                           parameters=fast),
        "germanLowDisturbance": Scenario(bogie=bogie, track="germanLowDisturbance", parameters=fast),
    }
    results = {label: run_fmpy(fmu, sc, steps) for label, sc in cases.items()}
    # The same cosine case with 10 us steps: what the communication step costs.
    reference = run_fmpy(fmu, cases["1 mm, 10 m cosine rail"], step_sequence(args.stop, (10,)))

    fig, axes = plt.subplots(4, 1, figsize=(9, 10), sharex=True)
    for label, r in results.items():
        t = r["time"]
        axes[0].plot(t, (r["bogie.z"]) * 1e3, label=label)
        axes[1].plot(t, -r["supportForce.z"] * 1e-3, label=label)
        axes[2].plot(t, r["wheelRailForce"] * 1e-3, label=label)
        axes[3].plot(t, r["trackIrregularityAtWheel"] * 1e3, label=label)
    axes[2].plot(reference["time"], reference["wheelRailForce"] * 1e-3, lw=0.5, color="k",
                 label="cosine rail, 10 us steps")
    axes[1].axhline(bogie.static_load * 1e-3, color="k", lw=0.6, ls=":")
    axes[0].set_ylabel("bogie z [mm]")
    axes[1].set_ylabel("suspension force\non bogie [kN]")
    axes[2].set_ylabel("wheel-rail force [kN]")
    axes[3].set_ylabel("track at wheel [mm]")
    axes[3].set_xlabel("time [s]")
    for ax in axes:
        ax.grid(True, lw=0.3)
        ax.legend(fontsize=8)
    fig.suptitle(f"Quarter bogie m_g = {bogie.mass:g} kg on k_p = {bogie.stiffness:.3g} N/m, "
                 f"c_p = {bogie.damping:.3g} N s/m, W = {bogie.car_body_load:g} N, 300 km/h "
                 f"(comm. step {args.step * 1e3:g} ms, input derivatives)", fontsize=10)
    fig.tight_layout()
    RESULTS.mkdir(exist_ok=True)
    out = RESULTS / "cosim_vehicle.png"
    fig.savefig(out, dpi=120)

    def amplitude(r):
        keep = r["time"] >= 0.02
        p = r["wheelRailForce"][keep]
        return float(np.max(np.abs(p - p.mean())))

    print(f"bogie: m_g = {bogie.mass} kg, k_p = {bogie.stiffness:.3g} N/m, c_p = {bogie.damping:.3g} N s/m, "
          f"W = {bogie.car_body_load:g} N; static wheel load "
          f"{(bogie.static_load + 889.4 * GRAVITY) * 1e-3:.1f} kN, static deflection "
          f"{bogie.static_deflection * 1e3:.1f} mm, bounce {bogie.bounce_frequency:.2f} Hz")
    print(f"{len(steps)} communication steps of {args.step * 1e3:g} ms over {args.stop} s, input derivatives")
    for label, r in results.items():
        lost = int(np.count_nonzero(r["wheelRailContactLost"]))
        print(f"{label:>22}: bogie z {r['bogie.z'].min() * 1e3:+.3f}..{r['bogie.z'].max() * 1e3:+.3f} mm, "
              f"suspension force {(-r['supportForce.z']).min() * 1e-3:.2f}..{(-r['supportForce.z']).max() * 1e-3:.2f} kN, "
              f"wheel-rail force {r['wheelRailForce'].min() * 1e-3:.2f}..{r['wheelRailForce'].max() * 1e-3:.2f} kN, "
              f"track {r['trackIrregularityAtWheel'].min() * 1e3:+.3f}..{r['trackIrregularityAtWheel'].max() * 1e3:+.3f} mm, "
              f"steps with contact lost: {lost}, warnings: {r['statuses'].count(1)}")
    coarse, fine = amplitude(results["1 mm, 10 m cosine rail"]), amplitude(reference)
    print(f"cosine rail: wheel-rail force amplitude {coarse:.0f} N at {args.step * 1e3:g} ms steps, "
          f"{fine:.0f} N at 10 us steps ({coarse / fine - 1:+.2%})")
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

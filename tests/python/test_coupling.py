"""The FMU coupled to an external vehicle model and track (examples/cosim_vehicle.py).

The quarter bogie m_g rides on the FMU's support, which stands in for the primary suspension
(k_p = 1.2e6 N/m, a 64 kN static wheel load: the housing sits 46 mm below the unloaded spring);
the car-body load W reaches the housing through it (carBodyLoad = 0, staticWheelLoadOverride =
W + m_g g + bearing weight). All runs use the FMU's default 1 us substep and at most 0.6 s of
simulated time.
"""

from __future__ import annotations

import math
import multiprocessing
from concurrent.futures import ProcessPoolExecutor

import numpy as np
import pytest

from cosim_vehicle import (
    Bogie,
    FmpyBackend,
    Scenario,
    VehicleMaster,
    bearing_weight,
    cosine_dip,
    cosine_rail,
    force_amplitude,
    run_fmpy,
    run_libcosim,
    step_sequence,
    vehicle_speed,
)
from fmu_driver import LogCapture

US = 1000  # ns


def smooth_dip():
    """0.3 mm cosine dip over 3 m, from 2 m (flat at the start: the FMU starts at rest)."""
    return cosine_dip(0.3e-3, 3.0, 2.0)


def zero_crossing_frequency(t, x):
    """Frequency from the upward zero crossings of x (linear interpolation between samples)."""
    i = np.nonzero((x[:-1] < 0) & (x[1:] >= 0))[0]
    crossings = t[i] - x[i] * (t[i + 1] - t[i]) / (x[i + 1] - x[i])
    assert len(crossings) >= 3, "too few periods"
    return (len(crossings) - 1) / (crossings[-1] - crossings[0])


def test_static_deflection_after_release_from_the_unloaded_suspension(fmu_path):
    """The FMU starts with the suspension unloaded (P0 = bearing weight, carBodyLoad 0); at t = 0
    the bogie, carrying W, is released: the system must settle at the static deflection
    (W + m_g g)/k_p, and the suspension force must balance W + m_g g. c_p = 3e4 (zeta = 0.27):
    the transient decays as exp(-c_p t/(2 m_g)) ~ 5e-4 by 0.3 s. The FMU starts with the housing
    at the unloaded spring's position and ends 46 mm lower: the rollers, described relative to the
    housing, do not care."""
    bogie = Bogie(damping=3.0e4)
    assert bogie.static_deflection > 0.04
    r = run_fmpy(fmu_path, Scenario(bogie=bogie, preloaded=False), step_sequence(0.3))
    late = r["time"] >= 0.2
    deflection = r["outerRing.displacement.z"] - r["bogie.z"]  # housing above frame = carrying
    mean_deflection = float(np.mean(deflection[late]))
    mean_force = float(np.mean(-r["supportForce.z"][late]))
    expected = bogie.static_deflection
    print(f"static deflection {mean_deflection * 1e3:.5f} mm (expected {expected * 1e3:.5f} mm), "
          f"suspension force {mean_force:.2f} N (expected {bogie.static_load:.2f} N), "
          f"bogie settled at {np.mean(r['bogie.z'][late]) * 1e3:.4f} mm")
    assert abs(mean_deflection - expected) < 0.01 * expected
    assert abs(mean_force - bogie.static_load) < 0.01 * bogie.static_load
    # ... and the rail carries everything: W + m_g g + bearing weight.
    assert abs(np.mean(r["wheelRailForce"][late]) - (bogie.static_load + 889.4 * 9.81)) < 0.01 * 35861
    assert not r["wheelRailContactLost"].any()


def test_bogie_bounce_frequency(fmu_path):
    """Free response of the bogie from a 0.5 mm offset, light damping (c_p = 200 N s/m). The
    wheelset is effectively rigid on the rail at 7.1 Hz: the wheel-rail contact (small-signal
    stiffness ~1.2e9 N/m at 64 kN) and the roller contacts are ~1000 times stiffer than k_p and
    the wheelset-on-rail mode lies near 180 Hz, so the series compliance lowers the bounce
    frequency by about k_p/(2 k_contact) ~ 0.05 %; the coupling's step lag (omega h ~ 0.005) is
    smaller."""
    bogie = Bogie(damping=200.0)
    r = run_fmpy(fmu_path, Scenario(bogie=bogie, initial_offset=0.5e-3), step_sequence(0.6, (100,)))
    measured = zero_crossing_frequency(r["time"], r["bogie.z"] - np.mean(r["bogie.z"]))
    print(f"bounce frequency {measured:.4f} Hz, sqrt(k_p/m_g)/(2 pi) = {bogie.bounce_frequency:.4f} Hz, "
          f"ratio {measured / bogie.bounce_frequency:.5f}")
    assert abs(measured / bogie.bounce_frequency - 1) < 0.03


def test_result_does_not_depend_on_the_communication_step_sequence(fmu_path):
    """Constant 50 us against alternating 50/100 us steps, compared at the shared points (every
    point of the alternating sequence is a multiple of 50 us). Bogie offset 0.5 mm and a
    0.3 mm external dip, inputs with their derivatives (cosim_vehicle's default). Tolerance: the
    coupling error is of order (omega h)^2 for the bogie; the track and the frame enter on their
    second-order polynomials, so no staircase reaches the stiff contacts. Held to 1 %, 2 % and
    5 % (with held inputs, before input derivatives: 0.08 %, 1.4 %, 1.6 % measured)."""
    scenario = Scenario(initial_offset=0.5e-3, track="external", profile=smooth_dip())
    a = run_fmpy(fmu_path, scenario, step_sequence(0.15, (50,)))
    b = run_fmpy(fmu_path, scenario, step_sequence(0.15, (50, 100)))
    index = np.searchsorted(a["time"], b["time"] - 1e-12)
    assert np.allclose(a["time"][index], b["time"], rtol=0, atol=1e-12)
    report = {}
    for name in ("bogie.z", "supportForce.z", "wheelRailForce"):
        x, y = a[name][index], b[name]
        scale = np.ptp(x) if name != "wheelRailForce" else np.mean(x)
        report[name] = float(np.max(np.abs(x - y)) / scale)
    print("max |constant - variable| / scale:", {k: f"{v:.3g}" for k, v in report.items()})
    assert report["bogie.z"] < 0.01
    assert report["supportForce.z"] < 0.02
    assert report["wheelRailForce"] < 0.05


def test_external_track_input_and_contact_loss(fmu_path):
    """track.source = external: trackIrregularityAtWheel is the input; the wheel-rail force
    responds to a small step with the small-signal stiffness 1.5 P0^(1/3)/G (read right after
    the set, before any step: the force is a direct function of the input); a 1 mm dip loses the
    contact: fmi2OK (the physics working, docs/fmi.md "Status policy"), one notice in the log at
    the first loss, and wheelRailContactLost."""
    log = LogCapture()
    fmu = FmpyBackend(fmu_path, log=log)
    try:
        bogie = Bogie()
        scenario = Scenario(bogie=bogie, track="external", profile=lambda x: 0.0, interpolation="held")
        master = VehicleMaster(scenario, vehicle_speed(fmu.md, {}))
        fmu.initialize(master.fmu_parameters(bearing_weight(fmu.md, {})), *master.initial_inputs())
        p0, g = (fmu.slave.getReal([fmu.vars[n].valueReference for n in ("staticWheelLoad", "wheelRailConstant")]))
        assert abs(p0 - (bogie.static_load + 889.4 * 9.81)) < 1e-6 * p0
        before = fmu.get(["wheelRailForce", "trackIrregularityAtWheel"])
        assert before["wheelRailForce"] == pytest.approx(p0, rel=1e-9)
        # At t = 0 a new input re-settles the bearing on it: the wheel still carries P0.
        fmu.set({"trackIrregularity": 1e-6})
        assert fmu.get(["wheelRailForce"])["wheelRailForce"] == pytest.approx(p0, rel=1e-9)
        fmu.set({"trackIrregularity": 0.0})
        t, h = 0, 10 * US
        fmu.step(t, h, {})
        t += h
        before = fmu.get(["wheelRailForce", "trackIrregularityAtWheel"])
        step = 1e-9
        fmu.set({"trackIrregularity": step})
        after = fmu.get(["wheelRailForce", "trackIrregularityAtWheel"])
        assert after["trackIrregularityAtWheel"] == step
        stiffness = (after["wheelRailForce"] - before["wheelRailForce"]) / step
        expected = 1.5 * p0 ** (1 / 3) / g
        print(f"dP/dTI = {stiffness:.6e} N/m, 1.5 P0^(1/3)/G = {expected:.6e} N/m "
              f"(rel. diff {stiffness / expected - 1:.2e})")
        assert abs(stiffness / expected - 1) < 1e-4

        # Steps with a held input (frame held at its static position): the output follows it.
        h = 100 * US
        for value in (0.0, 0.1e-3, -0.05e-3):
            out = fmu.step(t, h, {"trackIrregularity": value})
            t += h
            assert out["trackIrregularityAtWheel"] == value
        assert fmu.statuses == [0, 0, 0, 0]
        log.records.clear()

        for _ in range(20):
            out = fmu.step(t, h, {"trackIrregularity": -1.0e-3})
            t += h
            if len(fmu.statuses) == 5:
                assert out["wheelRailContactLost"]
                assert out["wheelRailForce"] == 0.0
        assert fmu.statuses[4:] == [0] * 20, fmu.statuses
        notices = [m for s, _, m in log.records if "lost contact" in m]
        print("notice:", notices)
        assert len(notices) == 1 and [s for s, _, m in log.records if "lost contact" in m] == [0]
        assert not [m for s, _, m in log.records if s != 0], log.records
    finally:
        fmu.close()


def test_generated_track_is_a_function_of_distance(fmu_path):
    """germanLowDisturbance at two speeds: trackIrregularityAtWheel against distance must agree.
    The slower run (half speed) takes double steps, so its points fall on the same distances
    (to round-off) and the interpolation adds no error of its own."""
    speed = 166.504410640259
    fast = run_fmpy(fmu_path, Scenario(track="germanLowDisturbance"), step_sequence(0.04, (100,)))
    slow = run_fmpy(fmu_path, Scenario(track="germanLowDisturbance", parameters={"shaftSpeed": speed / 2}),
                    step_sequence(0.08, (200,)))
    assert np.ptp(fast["trackIrregularityAtWheel"]) > 1e-4  # the track does vary over 2.9 m
    assert abs(slow["distance"][-1] - fast["distance"][-1]) < 1e-9
    interpolated = np.interp(fast["distance"], slow["distance"], slow["trackIrregularityAtWheel"])
    difference = float(np.max(np.abs(interpolated - fast["trackIrregularityAtWheel"])))
    print(f"max |TI_fast(x) - TI_slow(x)| = {difference:.3e} m over {fast['distance'][-1]:.3f} m")
    assert difference < 1e-9


def test_libcosim_runs_the_same_coupling(fmu_path):
    """The same master (cosim_vehicle.VehicleMaster) drives the FMU inside libcosim's execution
    (initial values, override manipulator, last-value observer), one 100 us step at a time.
    Same scheme, same inputs, same communication points: agreement to 1e-9 of each signal.
    libcosimpy has no input derivatives, so both use the rate inputs. Smooth track: libcosimpy
    0.0.6 has no setter for Enumeration variables (its integer_initial_value refuses
    track.source), so the track source stays at its start value."""
    scenario = Scenario(initial_offset=0.5e-3, interpolation="rates")
    count = 500
    ours = run_fmpy(fmu_path, scenario, [100 * US] * count)
    theirs = run_libcosim(fmu_path, scenario, 100 * US, count)
    report = {}
    for name in ("bogie.z", "supportForce.z", "wheelRailForce", "outerRing.acceleration.z",
                 "innerRing.displacement.z", "distance"):
        scale = np.max(np.abs(ours[name]))
        report[name] = float(np.max(np.abs(ours[name] - theirs[name])) / scale)
    print("max |fmpy - libcosim| / max |signal|:", {k: f"{v:.3g}" for k, v in report.items()})
    assert all(v <= 1e-9 for v in report.values()), report


def _rms_run(args):
    from fmpy import simulate_fmu

    fmu_path, support, track, defect = args
    start = {"track.source": track}
    if support == "primary":
        start.update({"supportStiffness": 1.0e6, "supportDamping": 1.0e4})
    if defect:
        start.update({"outerRaceDefect.width": 3.132e-3, "outerRaceDefect.angularPosition": math.pi / 2})
    r = simulate_fmu(str(fmu_path), stop_time=0.6, output_interval=1e-5, start_values=start,
                     output=["outerRing.acceleration.z", "wheelRailForce", "wheelRailContactLost"],
                     validate=False)
    keep = r["time"] >= 0.05
    rms = float(np.sqrt(np.mean(r["outerRing.acceleration.z"][keep] ** 2)))
    return rms, float(np.max(r["wheelRailForce"])), bool(np.any(r["wheelRailContactLost"]))


def test_track_irregularity_raises_the_vibration(fmu_path):
    """RMS of outerRing.acceleration.z (0.05-0.6 s, 10 us samples), FMU alone, frame at rest,
    smooth track vs germanLowDisturbance, healthy bearing and outer-race defect.

    On the paper's rigid support (Table 1, 2.5e9 N/m) the track raises the RMS strongly for both,
    as the paper's Fig. 15 shows - but by lifting the wheel off the rail and hammering it back
    with forces of many times P0 (docs/model.md §5): that is where the paper's strong coupling comes
    from. On a primary-suspension-like support (1e6 N/m, 1e4 N s/m) the wheel stays on the rail;
    the track still raises the healthy bearing's RMS by more than 10x, but an outer-race defect's
    RMS (~500 m/s2, set by the defect impacts) changes by less than its own variability: the
    coupling is weak. Defect runs are chaotic; over four realisations (roller 1 moved by
    k·1e-9 rad, k = 0..3) the rigid-support ratio track/smooth was 4.1-4.8 and the
    primary-support ratio 0.93-1.10 over this window (0.3 s windows scattered twice as much)."""
    cases = [(fmu_path, support, track, defect)
             for support in ("table1", "primary") for defect in (False, True) for track in (1, 2)]
    # spawn, not fork: libcosim's threads in this process could leave a forked child deadlocked.
    with ProcessPoolExecutor(max_workers=2, mp_context=multiprocessing.get_context("spawn")) as pool:
        runs = dict(zip([c[1:] for c in cases], pool.map(_rms_run, cases)))
    for key, (rms, p_max, lost) in runs.items():
        print(f"{key}: RMS {rms:.4g} m/s2, max P {p_max:.4g} N, contact lost {lost}")
    p0 = 29975.0
    for defect in (False, True):
        smooth, rough = runs[("table1", 1, defect)], runs[("table1", 2, defect)]
        assert rough[0] > 1.3 * smooth[0], defect
        assert rough[2] and rough[1] > 10 * p0 and not smooth[2], defect
    smooth, rough = runs[("primary", 1, False)], runs[("primary", 2, False)]
    assert rough[0] > 10 * smooth[0]
    assert not rough[2]
    smooth, rough = runs[("primary", 1, True)], runs[("primary", 2, True)]
    assert abs(rough[0] / smooth[0] - 1) < 0.2
    assert not rough[2]


# A 1 mm, 10 m cosine rail at 300 km/h (8.3 Hz at the wheel), the realistic bogie: issue 12's case.
RAIL_SPEED = 300 / 3.6  # m/s
RAIL_PARAMETERS = {"shaftSpeed": RAIL_SPEED / 0.43}  # wheelRadius 0.43 m


def rail_run(fmu_path, interpolation, step_us, phase=0.0, stop=0.3):
    scenario = Scenario(track="external", profile=cosine_rail(1e-3, 10.0, phase),
                        parameters=RAIL_PARAMETERS, interpolation=interpolation)
    r = run_fmpy(fmu_path, scenario, step_sequence(stop, (step_us,)))
    assert set(r["statuses"]) == {0} and not r["wheelRailContactLost"].any()
    return r


def test_one_millisecond_steps_with_input_derivatives_rates_or_neither(fmu_path):
    """The usual 1 ms step of vehicle co-simulation against 10 us steps, for each way of handing
    the rail to the FMU (cosim_vehicle's `interpolation`). Inputs held over a step make the rail
    a staircase of V h dTI/dx (up to 52 um per 1 ms step here) into the ~1e9 N/m contact; with
    input derivatives of orders 1 and 2 each input follows its Taylor polynomial; with the rate
    input alone the FMU adds a second derivative estimated from the rate's change over the
    previous step. The amplitude is read on a common 1 ms grid. Required (issue 12): derivatives
    within 2 %, rates within 25 %; held shows the staircase (several times the amplitude)."""
    amplitudes = {}
    for interpolation in ("derivatives", "rates", "held"):
        fine = force_amplitude(rail_run(fmu_path, interpolation, 10))
        coarse = force_amplitude(rail_run(fmu_path, interpolation, 1000))
        amplitudes[interpolation] = (fine, coarse)
        print(f"{interpolation:>11}: wheel-rail force amplitude {fine:8.1f} N at 10 us steps, "
              f"{coarse:8.1f} N at 1 ms ({coarse / fine - 1:+.1%})")
    reference = amplitudes["derivatives"][0]
    fine, coarse = amplitudes["derivatives"]
    assert abs(coarse / fine - 1) < 0.02
    fine, coarse = amplitudes["rates"]
    assert abs(coarse / fine - 1) < 0.25
    # The rail moves the bearing: the forced response is of the order of M A omega^2 (2.4 kN).
    assert 2000 < reference < 8000
    fine, coarse = amplitudes["held"]
    assert coarse > 3 * reference


def test_a_rail_moving_at_the_start_gives_no_transient(fmu_path):
    """sin instead of cos: the rail rises at 52 mm/s at t = 0. The master hands TI(0) and its
    derivatives over in initialization mode, the FMU starts with the bearing moving with the rail
    (and, for the cosine, accelerating with it), so the two runs have the same dynamic wheel-rail
    force amplitude after 20 ms (within 20 %). Without the rail's rate at t = 0 (held), the
    bearing starts at rest on the moving rail and the undamped wheel bounce rings at several
    times that."""
    cosine = force_amplitude(rail_run(fmu_path, "derivatives", 100), every_s=1e-4)
    sine = force_amplitude(rail_run(fmu_path, "derivatives", 100, phase=-math.pi / 2), every_s=1e-4)
    held = force_amplitude(rail_run(fmu_path, "held", 100, phase=-math.pi / 2), every_s=1e-4)
    print(f"wheel-rail force amplitude after 20 ms: cosine start {cosine:.1f} N, sine start "
          f"{sine:.1f} N ({sine / cosine - 1:+.1%}), sine start without the rate {held:.1f} N")
    assert abs(sine / cosine - 1) < 0.2
    assert held > 3 * cosine


def _offset_defect_run(args):
    from bearing_runs import fault_line, simulate, steady_part
    from conftest import FMU_PATH

    frame_z, defect_width = args
    start = {"supportStiffness": 5.0e6, "supportDamping": 1.0e4, "staticWheelLoadOverride": 63_900.0,
             "carBodyLoad": 0.0, "frameDisplacement.z": frame_z, "frameDisplacement.y": 0.0,
             "outerRaceDefect.width": defect_width, "outerRaceDefect.angularPosition": math.pi / 2}
    result = simulate(FMU_PATH, start, 1.1, 1e-5, ("outerRing.acceleration.z", "outerRing.displacement.z",
                                                   "frequency.outerRacePass"))
    signal, fs = steady_part(result, "outerRing.acceleration.z", 0.1)
    expected = float(result["frequency.outerRacePass"][-1])
    line = fault_line(signal, fs, expected)
    return float(np.mean(result["outerRing.displacement.z"])), line.frequency, expected


def test_outer_race_defect_line_does_not_depend_on_where_the_bearing_sits(fmu_path):
    """An outer-race defect (3.132 mm at the load-zone centre) on a 5e6 N/m support with the
    rings at the origin and 11 mm up (the natural static deflection of a 63.9 kN wheel load on
    that spring, issue 12's case): the envelope line of f_o agrees within 0.1 %. (The defect runs
    are chaotic, so the waveforms differ; the line does not.)"""
    # Where the support puts the rings with the frame at 0, then frames that place them at 0
    # and 11 mm.
    from fmpy import simulate_fmu

    rest = simulate_fmu(str(fmu_path), stop_time=1e-5, output_interval=1e-5,
                        start_values={"supportStiffness": 5.0e6, "staticWheelLoadOverride": 63_900.0,
                                      "carBodyLoad": 0.0},
                        output=["outerRing.displacement.z"], validate=False)
    natural = float(rest["outerRing.displacement.z"][0])
    cases = [(0.0 - natural, 3.132e-3), (0.011 - natural, 3.132e-3)]
    with ProcessPoolExecutor(max_workers=2, mp_context=multiprocessing.get_context("spawn")) as pool:
        (z0, line0, expected), (z1, line1, _) = pool.map(_offset_defect_run, cases)
    print(f"rings at {z0 * 1e3:.3f} mm: f_o line {line0:.4f} Hz; at {z1 * 1e3:.3f} mm: {line1:.4f} Hz "
          f"(difference {line1 / line0 - 1:+.4%}); f_o = {expected:.4f} Hz")
    assert abs(z0) < 1e-4 and abs(z1 - 0.011) < 1e-4
    assert abs(line1 / line0 - 1) < 0.001
    assert abs(line0 / expected - 1) < 0.01

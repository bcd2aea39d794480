"""Every instruction-set path gives the same bits (src/dispatch_unsafe.rs).

Each path the processor runs is forced through AXLEBOXBEARING_ISA in its own process (the
choice is made once per process): 20 ms of a healthy run, an outer-defect run and a three-defect
run on a generated track must give bit-identical outputs after every step and bit-identical FMU
states. The instantiation log must name the path in use and why; without a request the path is
the fastest of a timing at instantiation, and a request the processor cannot run, or an unknown
name, falls back to that timed choice with a warning. On a processor with one path only there is
nothing to compare, and the comparison is skipped with a reason.
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

HERE = Path(__file__).resolve().parent


def cpu_flags() -> set[str]:
    for line in Path("/proc/cpuinfo").read_text().splitlines():
        if line.startswith("flags"):
            return set(line.split(":", 1)[1].split())
    return set()


def supported_paths() -> list[str]:
    flags = cpu_flags()
    paths = ["baseline"]
    if "avx2" in flags:
        paths.append("avx2")
    if "avx512f" in flags:
        paths.append("avx512")
    return paths


def run(unzipdir, case: str, isa: str | None) -> tuple[list[str], str, str, str]:
    env = dict(os.environ)
    env.pop("AXLEBOXBEARING_ISA", None)
    if isa is not None:
        env["AXLEBOXBEARING_ISA"] = isa
    out = subprocess.run(
        [sys.executable, str(HERE / "isa_run.py"), str(unzipdir), case],
        capture_output=True, text=True, env=env, check=True, timeout=300,
    ).stdout.splitlines()
    return out[:200], out[200], out[201], out[202]


@pytest.mark.parametrize("case", ["healthy", "outer", "defects-track"])
def test_every_path_gives_the_same_bits(unzipdir, case):
    paths = supported_paths()
    if len(paths) < 2:
        pytest.skip("this processor runs the baseline path only (no AVX2): nothing to compare")
    results = {isa: run(unzipdir, case, isa) for isa in paths}
    reference_rows, reference_state, _, _ = results["baseline"]
    assert len(reference_rows) == 200 and len(reference_state) > 1000
    for isa, (rows, state, logged, warnings) in results.items():
        assert f"the {isa} instruction-set path" in logged, (isa, logged)
        assert warnings == "", (isa, warnings)
        differing = [n for n, (a, b) in enumerate(zip(rows, reference_rows)) if a != b]
        assert not differing, f"{case}: {isa} differs from baseline from step {differing[0]} on"
        assert state == reference_state, f"{case}: the FMU state on {isa} differs from baseline"


def timed_path(logged: str) -> str:
    """The path a timed choice took, after checking the log line names every runnable path with
    its time."""
    assert "the fastest of the paths this processor runs" in logged or \
        "the only path this processor runs" in logged, logged
    for isa in supported_paths():
        if len(supported_paths()) > 1:
            assert f"{isa} " in logged.split("timed per substep at instantiation:")[1], logged
    chosen = logged.split("steps on the ")[1].split(" instruction-set path")[0]
    assert chosen in supported_paths(), logged
    return chosen


def test_without_a_request_the_timed_fastest_path_is_chosen_and_logged(unzipdir):
    _, _, logged, warnings = run(unzipdir, "healthy", None)
    timed_path(logged)
    assert warnings == ""
    # The figures in the log: the chosen one is the smallest.
    if len(supported_paths()) > 1:
        figures = dict(item.strip().split(" ")[:2] for item in
                       logged.split("instantiation:")[1].split("(")[0].split(","))
        chosen = timed_path(logged)
        assert float(figures[chosen]) == min(float(v) for v in figures.values()), logged


def test_an_impossible_request_falls_back_with_a_warning(unzipdir):
    paths = supported_paths()
    _, _, logged, warnings = run(unzipdir, "healthy", "sse9")
    timed_path(logged)
    assert 'AXLEBOXBEARING_ISA="sse9" is none of baseline, avx2, avx512' in warnings
    _, _, logged, _ = run(unzipdir, "healthy", "AVX2 " if "avx2" in paths else "Baseline")
    assert "forced by AXLEBOXBEARING_ISA=" in logged
    if "avx512" not in paths:
        _, _, logged, warnings = run(unzipdir, "healthy", "avx512")
        timed_path(logged)
        assert "cannot run" in warnings

"""End-to-end timing through fmpy (`make bench`): 1 s simulated, output every 10 µs.

Each repetition is a fresh Python subprocess that imports fmpy, records its peak RSS, runs
``fmpy.simulate_fmu`` on the packaged FMU and reports wall time and peak RSS
(``resource.getrusage(RUSAGE_SELF).ru_maxrss``). Two variants: all outputs (fmpy's default) and
one output. Prints medians over the repetitions.
"""

from __future__ import annotations

import json
import statistics
import subprocess
import sys

FMU = sys.argv[1] if len(sys.argv) > 1 else "target/fmu/AxleBoxBearing.fmu"
REPETITIONS = int(sys.argv[2]) if len(sys.argv) > 2 else 3

CHILD = r"""
import json, resource, sys, time
import fmpy
before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
output = None if sys.argv[2] == "all" else [sys.argv[2]]
start = time.perf_counter()
result = fmpy.simulate_fmu(sys.argv[1], stop_time=1.0, output_interval=1e-5, output=output)
wall = time.perf_counter() - start
peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
print(json.dumps({"wall": wall, "peak_kb": peak, "import_kb": before, "rows": len(result),
                  "columns": len(result.dtype.names), "fmpy": fmpy.__version__}))
"""


def main() -> int:
    print(f"== end to end through fmpy: simulate_fmu({FMU!r}, stop_time=1.0, output_interval=1e-5)"
          f", {REPETITIONS} fresh subprocesses each, median [min..max]")
    for variant in ("all", "outerRing.acceleration.z"):
        runs = []
        for _ in range(REPETITIONS):
            out = subprocess.run([sys.executable, "-c", CHILD, FMU, variant], check=True,
                                 capture_output=True, text=True).stdout
            runs.append(json.loads(out.strip().splitlines()[-1]))
        wall = [r["wall"] for r in runs]
        peak = [r["peak_kb"] / 1024 for r in runs]
        base = [r["import_kb"] / 1024 for r in runs]
        r = runs[0]
        print(f"  outputs={variant:<26} {r['rows']} rows x {r['columns']} columns (fmpy {r['fmpy']}):"
              f" wall {statistics.median(wall):.2f} s [{min(wall):.2f}..{max(wall):.2f}],"
              f" peak RSS {statistics.median(peak):.1f} MiB"
              f" (after importing fmpy {statistics.median(base):.1f} MiB)")
    return 0


if __name__ == "__main__":
    sys.exit(main())

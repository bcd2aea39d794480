"""Helper run by test_isa.py in a fresh Python process (not a test itself): the instruction-set
path is chosen once per process, from AXLEBOXBEARING_ISA.

usage: isa_run.py UNZIPDIR CASE     (CASE: healthy | outer | defects-track)

Runs CASE for 20 ms in steps of 0.1 ms and prints, as float.hex, every Real output after every
step, then the serialized FMU state at 20 ms in hex, then the instantiation log line that names
the path.
"""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from fmpy import read_model_description  # noqa: E402
from fmu_driver import LogCapture, as_hex, open_slave, real_outputs, run_steps  # noqa: E402

CASES = {
    "healthy": {},
    "outer": {"outerRaceDefect.width": 3.132e-3},
    "defects-track": {
        "outerRaceDefect.width": 3.132e-3,
        "innerRaceDefect.width": 3.132e-3,
        "rollerDefect.width": 3.132e-3,
        "track.source": 2,
        "supportStiffness": 1e6,
        "supportDamping": 1e4,
    },
}


def main() -> int:
    unzipdir, case = sys.argv[1], sys.argv[2]
    model_description = read_model_description(unzipdir, validate=False)
    variables = {v.name: v for v in model_description.modelVariables}
    _, vrs = real_outputs(model_description)
    log = LogCapture()
    slave = open_slave(unzipdir, model_description, log=log)
    slave.setupExperiment(startTime=0.0)
    slave.enterInitializationMode()
    for name, value in CASES[case].items():
        v = variables[name]
        if v.type == "Real":
            slave.setReal([v.valueReference], [value])
        else:
            slave.setInteger([v.valueReference], [value])
    slave.exitInitializationMode()
    rows = run_steps(slave, vrs, 0, 200)
    state = slave.getFMUstate()
    blob = slave.serializeFMUstate(state)
    slave.freeFMUstate(state)
    print("\n".join(as_hex(rows)))
    print(bytes(blob).hex())
    paths = [m for m in log.messages() if "instruction-set path" in m]
    warnings = [m for status, _, m in log.records if status == 1]
    print(paths[0] if paths else "<no path logged>")
    print(" | ".join(warnings))
    slave.terminate()
    slave.freeInstance()
    return 0


if __name__ == "__main__":
    sys.exit(main())

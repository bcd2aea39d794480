"""Helper run by test_lifecycle.py in a fresh Python process (not a test itself).

usage: state_continuation.py UNZIPDIR STATE_FILE FIRST_STEP COUNT

Instantiates and initializes the FMU, deserializes the state in STATE_FILE, sets it, then does
COUNT steps of fmu_driver.STEP from step number FIRST_STEP and prints each step's Real outputs
as float.hex, one line per step.
"""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from fmpy import read_model_description  # noqa: E402
from fmu_driver import LogCapture, as_hex, initialize, open_slave, real_outputs, run_steps  # noqa: E402


def main() -> int:
    unzipdir, state_file, first_step, count = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4])
    model_description = read_model_description(unzipdir, validate=False)
    _, vrs = real_outputs(model_description)
    # Log messages go to stderr: stdout carries only the numbers.
    log = LogCapture()
    slave = open_slave(unzipdir, model_description, log=log, instance_name="restored")
    initialize(slave)
    state = slave.deSerializeFMUstate(Path(state_file).read_bytes())
    slave.setFMUstate(state)
    slave.freeFMUstate(state)
    rows = run_steps(slave, vrs, first_step, count)
    print("\n".join(as_hex(rows)))
    slave.terminate()
    slave.freeInstance()
    for status, category, message in log.records:
        print(f"[{status} {category}] {message}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())

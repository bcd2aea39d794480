"""Every instruction-set copy of the step is vectorized: read from the built library's machine
code, so it works on a processor that cannot run AVX-512 (src/dispatch_unsafe.rs).

The dispatch compiles the whole substep three times (`advance_avx2`, `advance_avx512` and the
baseline). The bits are the same on every path, so the tests of results cannot see a copy that
the compiler failed to vectorize: that copy is merely slow (it happened: the AVX-512 copy's
contact laws fell back to scalar code and ran 0.8x the baseline). This test disassembles the two
wide copies with `objdump -dl` and attributes each double-precision arithmetic instruction
(add, sub, mul, div, sqrt, min, max) to its source file by the line tables of the release build:

- the contact laws (`model/fastmath.rs`, `model/contact.rs`: δ^(10/9), e^x, damping, traction,
  most of the cost of a right-hand side) hold no scalar arithmetic in either copy, and their
  packed arithmetic has the copy's full width (ymm for AVX2, zmm for AVX-512);
- the AVX-512 copy holds no more scalar arithmetic than the AVX2 copy, within 5 % (the
  measurement chain's 12 states are packed two by two in the AVX2 copy and not in the AVX-512
  one: 24 against 8 scalar operations of ~520).

Standalone: `python tests/python/test_machine_code.py [LIBRARY]` prints the table (for instance
for an older build's library, to see that it fails).
"""

from __future__ import annotations

import re
import shutil
import subprocess
import sys
from collections import Counter
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
LIBRARY = ROOT / "target" / "release" / "libaxle_box_bearing.so"
COPIES = {"avx2": "ymm", "avx512": "zmm"}
CONTACT_LAWS = ("fastmath.rs", "contact.rs")
ARITHMETIC = re.compile(r"\bv(add|sub|mul|div|sqrt|min|max)(sd|pd)\b")
LOCATION = re.compile(r"^(/\S+?):\d+")
SCALAR_SLACK = 1.05


def disassemble(library: Path) -> dict[str, list[tuple[str, str]]]:
    """For each wide copy, its instructions as (source file name, instruction text)."""
    text = subprocess.run(["objdump", "-dl", "--no-show-raw-insn", "-C", str(library)],
                          capture_output=True, text=True, check=True).stdout
    copies: dict[str, list[tuple[str, str]]] = {}
    current, where = None, "?"
    for line in text.splitlines():
        if line.endswith(">:"):
            current = None
            for isa in COPIES:
                if line.endswith(f"dispatch_unsafe::advance_{isa}>:"):
                    current = copies.setdefault(isa, [])
            where = "?"
            continue
        if current is None:
            continue
        match = LOCATION.match(line)
        if match:
            where = Path(match.group(1)).name
        elif "\t" in line:
            current.append((where, line.split("\t", 1)[1]))
    return copies


def census(instructions) -> dict[str, Counter]:
    """Counts of scalar and packed (by register width) arithmetic, overall and in the contact
    laws."""
    counts = {"all": Counter(), "laws": Counter()}
    for where, instruction in instructions:
        match = ARITHMETIC.search(instruction)
        if not match:
            continue
        if match.group(2) == "sd":
            kind = "scalar"
        else:
            kind = next((w for w in ("zmm", "ymm") if f"%{w}" in instruction), "xmm")
        counts["all"][kind] += 1
        if where in CONTACT_LAWS:
            counts["laws"][kind] += 1
    return counts


def problems(library: Path) -> tuple[list[str], dict]:
    copies = disassemble(library)
    found = []
    missing = set(COPIES) - set(copies)
    if missing:
        return [f"{library} has no copy of the step for {sorted(missing)}"], {}
    table = {isa: census(instructions) for isa, instructions in copies.items()}
    for isa, width in COPIES.items():
        laws = table[isa]["laws"]
        if laws["scalar"]:
            found.append(f"{isa}: {laws['scalar']} scalar arithmetic instructions in the contact "
                         f"laws ({', '.join(CONTACT_LAWS)})")
        if laws[width] < 100:
            found.append(f"{isa}: only {laws[width]} {width} arithmetic instructions in the "
                         f"contact laws (packed narrower: {dict(laws)})")
    scalar = {isa: table[isa]["all"]["scalar"] for isa in COPIES}
    if scalar["avx512"] > SCALAR_SLACK * scalar["avx2"]:
        found.append(f"avx512 holds {scalar['avx512']} scalar arithmetic instructions against "
                     f"{scalar['avx2']} in avx2 (more than {SCALAR_SLACK:.2f}x)")
    return found, table


def report(table) -> str:
    lines = [f"{'copy':8} {'part':6} {'scalar':>7} {'xmm':>6} {'ymm':>6} {'zmm':>6}"]
    for isa, parts in table.items():
        for part, c in parts.items():
            lines.append(f"{isa:8} {part:6} {c['scalar']:7} {c['xmm']:6} {c['ymm']:6} {c['zmm']:6}")
    return "\n".join(lines)


def test_every_wide_copy_of_the_step_is_vectorized():
    if shutil.which("objdump") is None:
        pytest.fail("objdump (binutils) not found: it is needed to read the library's code")
    if not LIBRARY.is_file():
        pytest.fail(f"{LIBRARY} not found: run `make fmu`", pytrace=False)
    found, table = problems(LIBRARY)
    print(report(table))
    assert not found, "\n".join(found) + "\n" + report(table)


if __name__ == "__main__":
    library = Path(sys.argv[1]) if len(sys.argv) > 1 else LIBRARY
    found, table = problems(library)
    print(report(table))
    print("\n".join(found) if found else "every wide copy is vectorized")
    sys.exit(1 if found else 0)

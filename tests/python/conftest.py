"""Shared fixtures: the packaged FMU, its model description, and an extracted copy.

The FMU is not built here: run `make fmu` (or `make test`, which does) first.
"""

from __future__ import annotations

import sys
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
FMU_PATH = ROOT / "target" / "fmu" / "AxleBoxBearing.fmu"

# Test helpers (fmu_driver) and the example modules (envelope) are imported by name.
sys.path.insert(0, str(Path(__file__).resolve().parent))
sys.path.insert(0, str(ROOT / "examples"))


@pytest.fixture(scope="session")
def fmu_path() -> Path:
    if not FMU_PATH.is_file():
        pytest.fail(f"{FMU_PATH} not found: build it with `make fmu`", pytrace=False)
    return FMU_PATH


@pytest.fixture(scope="session")
def xml_text(fmu_path) -> str:
    """modelDescription.xml exactly as packaged."""
    with zipfile.ZipFile(fmu_path) as archive:
        return archive.read("modelDescription.xml").decode("utf-8")


@pytest.fixture(scope="session")
def model_description(fmu_path):
    from fmpy import read_model_description

    # Not validated here: test_package.py reports validation problems on their own, and the
    # other tests should still run and say what they find.
    return read_model_description(str(fmu_path), validate=False)


@pytest.fixture(scope="session")
def unzipdir(fmu_path, tmp_path_factory) -> Path:
    directory = tmp_path_factory.mktemp("fmu")
    with zipfile.ZipFile(fmu_path) as archive:
        archive.extractall(directory)
    return directory


@pytest.fixture(scope="session")
def library_path(unzipdir, model_description) -> Path:
    return unzipdir / "binaries" / "linux64" / f"{model_description.coSimulation.modelIdentifier}.so"

"""The archive, the binary and the model description, checked without running the model."""

from __future__ import annotations

import re
import subprocess
import xml.etree.ElementTree as ET
import zipfile
from html.parser import HTMLParser
from pathlib import Path

import pytest

from conftest import ROOT

FMI2_FUNCTIONS = [
    # common to Model Exchange and Co-Simulation (25)
    "fmi2GetTypesPlatform",
    "fmi2GetVersion",
    "fmi2SetDebugLogging",
    "fmi2Instantiate",
    "fmi2FreeInstance",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2GetString",
    "fmi2SetReal",
    "fmi2SetInteger",
    "fmi2SetBoolean",
    "fmi2SetString",
    "fmi2GetFMUstate",
    "fmi2SetFMUstate",
    "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize",
    "fmi2SerializeFMUstate",
    "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative",
    # Co-Simulation only (9)
    "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives",
    "fmi2DoStep",
    "fmi2CancelStep",
    "fmi2GetStatus",
    "fmi2GetRealStatus",
    "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus",
    "fmi2GetStringStatus",
]
assert len(set(FMI2_FUNCTIONS)) == 34

# Libraries every Linux process has anyway; anything else would have to ship inside the FMU.
ALLOWED_NEEDED = re.compile(
    r"^(libc\.so|libm\.so|libgcc_s\.so|ld-linux[-\w]*\.so|libpthread\.so|libdl\.so|librt\.so)"
)
TYPE_ELEMENTS = ("Real", "Integer", "Boolean", "String", "Enumeration")


def scalar_variables(xml_text):
    """(name, value reference, type element, unit) per ScalarVariable; unit via declaredType."""
    root = ET.fromstring(xml_text)
    type_units = {}
    for simple_type in root.iter("SimpleType"):
        for element in simple_type:
            type_units[simple_type.get("name")] = element.get("unit", "")
    variables = []
    for variable in root.find("ModelVariables"):
        element = next(child for child in variable if child.tag in TYPE_ELEMENTS)
        unit = element.get("unit") or type_units.get(element.get("declaredType"), "")
        variables.append((variable.get("name"), variable.get("valueReference"), element.tag, unit))
    return variables


def test_fmpy_validation_reports_no_problem(fmu_path):
    from fmpy.validation import validate_fmu

    problems = validate_fmu(str(fmu_path))
    assert problems == [], "\n".join(problems)


def test_archive_holds_its_entries_and_exactly_the_docs_figures(fmu_path, model_description):
    """The model description, the linux64 library, the win64 DLL when the cross tools built one
    (`make test` always installs them; tests/platforms.sh then requires the DLL), the
    documentation page and the figures."""
    identifier = model_description.coSimulation.modelIdentifier
    with zipfile.ZipFile(fmu_path) as archive:
        names = archive.namelist()
        assert archive.testzip() is None
        dll_entry = f"binaries/win64/{identifier}.dll"
        if dll_entry in names:
            dll = archive.read(dll_entry)
            # A PE file for x86-64: "MZ", then at the PE header offset "PE\0\0" and machine 0x8664.
            assert dll[:2] == b"MZ"
            pe = int.from_bytes(dll[0x3C:0x40], "little")
            assert dll[pe:pe + 4] == b"PE\0\0"
            assert int.from_bytes(dll[pe + 4:pe + 6], "little") == 0x8664
    figures = [f"documentation/{path.name}" for path in sorted((ROOT / "docs").glob("*.png"))]
    assert figures, "docs/*.png of the repository: expected at least docs/paper_outer.png"
    expected = ["modelDescription.xml", f"binaries/linux64/{identifier}.so", "documentation/index.html"]
    if dll_entry in names:
        expected.append(dll_entry)
    assert sorted(names) == sorted(expected + figures)


class ImageSources(HTMLParser):
    """The src attribute of every <img>."""

    def __init__(self):
        super().__init__()
        self.sources = []

    def handle_starttag(self, tag, attrs):
        if tag == "img":
            self.sources.append(dict(attrs).get("src"))


def test_every_image_of_the_documentation_is_in_the_archive(fmu_path):
    with zipfile.ZipFile(fmu_path) as archive:
        names = set(archive.namelist())
        html = archive.read("documentation/index.html").decode("utf-8")
    parser = ImageSources()
    parser.feed(html)
    assert parser.sources, "documentation/index.html shows no figure"
    missing = [src for src in parser.sources if f"documentation/{src}" not in names]
    assert not missing, f"<img src> not in the FMU: {missing}"


def test_library_exports_all_34_fmi2_functions_and_no_others(library_path):
    listing = subprocess.run(
        ["nm", "-D", "--defined-only", str(library_path)], capture_output=True, text=True, check=True
    ).stdout
    exported = {fields[-1] for fields in map(str.split, listing.splitlines()) if fields}
    missing = [name for name in FMI2_FUNCTIONS if name not in exported]
    assert not missing, f"not exported: {missing}"
    extra = sorted(name for name in exported if name.startswith("fmi2") and name not in FMI2_FUNCTIONS)
    assert not extra, f"unexpected fmi2 symbols: {extra}"


def test_library_needs_only_the_system_libraries(library_path):
    dynamic = subprocess.run(
        ["readelf", "-d", str(library_path)], capture_output=True, text=True, check=True
    ).stdout
    needed = re.findall(r"\(NEEDED\)\s+Shared library: \[([^\]]+)\]", dynamic)
    assert needed, "readelf found no NEEDED entries"
    foreign = [name for name in needed if not ALLOWED_NEEDED.match(name)]
    assert not foreign, f"links libraries an importer may not have: {foreign}"


def test_packaged_model_description_is_the_checked_source(xml_text):
    """The archive carries modelDescription/modelDescription.xml byte for byte: the file build.rs
    read (and refused on duplicate value references or names) is the one importers see."""
    source = Path(__file__).resolve().parents[2] / "modelDescription" / "modelDescription.xml"
    assert xml_text == source.read_text(encoding="utf-8")


def test_the_packaged_library_carries_no_debug_information_and_links_it(library_path):
    """The FMU's Linux library is stripped of its debug information (a sixth of the size), which
    stays beside the packaged copy for gdb and valgrind, named in its .gnu_debuglink."""
    sections = subprocess.run(["readelf", "-S", "-W", str(library_path)], capture_output=True,
                              text=True, check=True).stdout
    assert ".debug_info" not in sections and ".debug_line" not in sections, sections
    assert ".gnu_debuglink" in sections and ".symtab" in sections, sections
    root = Path(__file__).resolve().parents[2]
    beside = root / "target" / "fmu" / "linux64" / "AxleBoxBearing.so.debug"
    debug = subprocess.run(["readelf", "-S", "-W", str(beside)], capture_output=True, text=True,
                           check=True).stdout
    assert ".debug_info" in debug, debug
    print(f"{library_path.stat().st_size} bytes packaged, {beside.stat().st_size} of debug info")


def test_the_same_sources_give_the_same_fmu_bytes(fmu_path, tmp_path):
    """Packaging again from the same sources gives the same bytes: no time stamp in the DLL's
    header or export table, none in the zip, the libraries stripped the same way."""
    root = Path(__file__).resolve().parents[2]
    again = tmp_path / "again.fmu"
    done = subprocess.run(["make", "-s", "-C", str(root), "fmu", f"FMU={again}"],
                          capture_output=True, text=True, timeout=900)
    assert done.returncode == 0, done.stdout + done.stderr
    assert again.read_bytes() == fmu_path.read_bytes(), "the FMU differs when packaged again"
    with zipfile.ZipFile(fmu_path) as archive:
        names = archive.namelist()
        for info in archive.infolist():
            assert info.date_time == (1980, 1, 1, 0, 0, 0), info
    if "binaries/win64/AxleBoxBearing.dll" in names:
        with zipfile.ZipFile(fmu_path) as archive:
            dll = archive.read("binaries/win64/AxleBoxBearing.dll")
        pe = int.from_bytes(dll[0x3C:0x40], "little")
        assert dll[pe:pe + 4] == b"PE\0\0"
        assert int.from_bytes(dll[pe + 8:pe + 12], "little") == 0, "PE header time stamp"


def test_guid_is_compiled_into_the_library(library_path, model_description):
    found = model_description.guid.encode("ascii") in library_path.read_bytes()
    assert found, f"GUID {model_description.guid} of the XML is not in {library_path.name}"


class VariableTable(HTMLParser):
    """Rows of <table class="variables"> as lists of cell texts (header row included)."""

    def __init__(self):
        super().__init__()
        self.rows, self._in_table, self._cell = [], False, None

    def handle_starttag(self, tag, attrs):
        if tag == "table" and ("class", "variables") in attrs:
            self._in_table = True
        elif self._in_table and tag == "tr":
            self.rows.append([])
        elif self._in_table and tag in ("td", "th"):
            self._cell = []

    def handle_endtag(self, tag):
        if tag == "table":
            self._in_table = False
        elif self._in_table and tag in ("td", "th") and self._cell is not None:
            self.rows[-1].append("".join(self._cell).strip())
            self._cell = None

    def handle_data(self, data):
        if self._cell is not None:
            self._cell.append(data)


def test_documentation_lists_every_variable_with_its_unit(fmu_path, xml_text, model_description):
    with zipfile.ZipFile(fmu_path) as archive:
        html = archive.read("documentation/index.html").decode("utf-8")
    for text in (model_description.modelName, model_description.guid, "simulate_fmu"):
        assert text in html
    table = VariableTable()
    table.feed(html)
    header, rows = table.rows[0], table.rows[1:]
    name_column, unit_column = header.index("Name"), header.index("Unit")
    documented = {row[name_column]: row[unit_column] for row in rows}
    variables = scalar_variables(xml_text)
    assert len(rows) == len(variables) == len(documented)
    for name, _, _, unit in variables:
        assert name in documented, f"{name} missing from the documentation"
        assert documented[name] == unit, f"{name}: documented unit {documented[name]!r}, XML {unit!r}"


@pytest.mark.parametrize("script", sorted(p.name for p in (Path(__file__).resolve().parents[2] / "examples").glob("*.py")))
def test_every_example_answers_help_and_writes_nothing(script, tmp_path):
    """`--help` of every script under examples/ exits 0 within 10 s, prints its usage (or says it
    is a module) and leaves results/ untouched; run from a scratch directory whose results/ is
    watched too."""
    import subprocess
    import sys

    root = Path(__file__).resolve().parents[2]
    results = root / "results"
    before = sorted((p.name, p.stat().st_mtime_ns) for p in results.glob("*")) if results.exists() else []
    done = subprocess.run([sys.executable, str(root / "examples" / script), "--help"], cwd=tmp_path,
                          capture_output=True, text=True, timeout=10)
    assert done.returncode == 0, done.stderr
    assert "usage" in done.stdout.lower() or "module" in done.stdout.lower(), done.stdout
    after = sorted((p.name, p.stat().st_mtime_ns) for p in results.glob("*")) if results.exists() else []
    assert after == before
    assert not (tmp_path / "results").exists()

"""The packaged FMU against the repository's docs/INTERFACE.md and docs/FMI-NOTES.md, as an importer reads
it: variable names, causality, variability, units and display units, defaults, archive layout, exports."""

from __future__ import annotations

import ctypes
import math
import re
import zipfile
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

DOCS_INTERFACE = Path(__file__).resolve().parents[2] / "docs" / "INTERFACE.md"

# docs/INTERFACE.md, transcribed (test_transcription_is_docs_interface_md keeps the two equal):
# (name, type, unit or None for dimensionless)
INPUTS = [
    ("ship.roll", "rad"), ("ship.pitch", "rad"), ("ship.rollRate", "rad/s"), ("ship.pitchRate", "rad/s"),
    ("ship.rollAccel", "rad/s2"), ("ship.pitchAccel", "rad/s2"),
    ("ship.accelX", "m/s2"), ("ship.accelY", "m/s2"), ("ship.accelZ", "m/s2"),
    ("wind.speed", "m/s"), ("wind.direction", "rad"), ("rotor.thrust", "N"),
]
# (name, type, unit, variability, default)
PARAMETERS = [
    ("deck.friction", "Real", None, "tunable", 0.5),
    ("deck.frictionEfficiency", "Real", None, "tunable", 0.6998216),
    ("aircraft.heading", "Real", "rad", "tunable", 0.0),
    ("aircraft.mass", "Real", "kg", "fixed", 5805.98),
    ("rotor.state", "Integer", None, "tunable", 1),
    ("rotor.bladeAzimuth", "Real", "rad", "tunable", 0.0),
    ("tailWheel.locked", "Boolean", None, "tunable", True),
    ("spot.x", "Real", "m", "fixed", 0.0), ("spot.y", "Real", "m", "fixed", 0.0),
    ("spot.z", "Real", "m", "fixed", 0.0),
    ("ship.differentiateAngles", "Boolean", None, "fixed", False),
    ("output.limits", "Boolean", None, "tunable", True),
    ("securing.lashed", "Boolean", None, "tunable", False),
    ("model.mode", "Integer", None, "fixed", 1),
    ("dynamic.stepSize", "Real", "s", "fixed", 0.002),
    ("landing.sinkRate", "Real", "m/s", "fixed", 0.0),
    ("deck.edgeForward", "Real", "m", "fixed", 10.0), ("deck.edgeAft", "Real", "m", "fixed", 12.0),
    ("deck.edgePort", "Real", "m", "fixed", 7.0), ("deck.edgeStarboard", "Real", "m", "fixed", 7.0),
    ("slide.criterion", "Integer", None, "tunable", 1),
]
OUTPUTS = (
    [(f"gear.{w}.{q}", "Real", "N") for q in ("normalForce", "sideForce", "dragForce")
     for w in ("right", "left", "tail")]
    + [(f"helo.{a}", "Real", "rad") for a in ("roll", "pitch", "yaw")]
    + [(f"helo.{a}", "Real", "m") for a in ("x", "y", "z")]
    + [("slide.active", "Boolean", None), ("slide.margin", "Real", None), ("liftoff.active", "Boolean", None),
       ("liftoff.wheel", "Integer", None), ("liftoff.margin", "Real", None),
       ("limit.slideRoll", "Real", "rad"), ("limit.liftoffRoll", "Real", "rad"),
       ("limit.valid", "Boolean", None), ("status", "Integer", None)]
    + [(f"gear.{w}.slipping", "Boolean", None) for w in ("right", "left", "tail")]
    + [(f"lashing.{x}.tension", "Real", "N") for x in ("fwd_port", "fwd_stbd", "aft_port", "aft_stbd")]
    + [("securing.margin", "Real", None)]
    + [(f"helo.{a}", "Real", "m/s") for a in ("vx", "vy", "vz")]
    + [("slide.distance", "Real", "m")]
    + [("deck.edgeMargin", "Real", "m")]
)
# INTERFACE.md / FMI-NOTES.md: display unit and factor (display value = factor x SI value) per SI unit.
DISPLAY = {
    "rad": ("deg", 57.29577951308232), "rad/s": ("deg/s", 57.29577951308232),
    "rad/s2": ("deg/s2", 57.29577951308232), "m/s": ("kn", 1.9438444924406046),
    "N": ("lbf", 0.22480894309971047), "m/s2": ("gn", 0.10197162129779283),
}
# The 34 FMI 2.0 common and Co-Simulation functions (FMI-NOTES.md: all must be exported).
FMI2_FUNCTIONS = """GetTypesPlatform GetVersion SetDebugLogging Instantiate FreeInstance SetupExperiment
EnterInitializationMode ExitInitializationMode Terminate Reset GetReal GetInteger GetBoolean GetString SetReal
SetInteger SetBoolean SetString GetFMUstate SetFMUstate FreeFMUstate SerializedFMUstateSize SerializeFMUstate
DeSerializeFMUstate GetDirectionalDerivative SetRealInputDerivatives GetRealOutputDerivatives DoStep CancelStep
GetStatus GetRealStatus GetIntegerStatus GetBooleanStatus GetStringStatus""".split()


def raw_variables(fmu_path) -> dict:
    """name -> attributes of each ScalarVariable as written (fmpy fills in FMI's defaults, e.g. `initial`)."""
    root = ET.fromstring(zipfile.ZipFile(fmu_path).read("modelDescription.xml"))
    return {sv.get("name"): sv.attrib for sv in root.iter("ScalarVariable")}


def unit_of(v):
    return v.unit or (v.declaredType.unit if v.declaredType else None)


def dimensionless(u):
    return u in (None, "", "1")


def test_model_description_header(model_description):
    md = model_description
    assert md.fmiVersion == "2.0"
    assert md.coSimulation is not None and md.coSimulation.modelIdentifier == "helideck"
    assert md.modelExchange is None or md.modelExchange.modelIdentifier == "helideck"
    assert re.fullmatch(r"[0-9a-fA-F]{8}-[0-9a-fA-F]{4}-[0-9a-fA-F]{4}-[0-9a-fA-F]{4}-[0-9a-fA-F]{12}", md.guid), md.guid
    cs = md.coSimulation
    assert cs.canHandleVariableCommunicationStepSize and cs.canGetAndSetFMUstate and cs.canSerializeFMUstate
    assert md.defaultExperiment is not None and math.isclose(float(md.defaultExperiment.stepSize), 1 / 3, rel_tol=1e-12)


@pytest.mark.parametrize("name, unit", INPUTS)
def test_input(variables, fmu_path, name, unit):
    v = variables.get(name)
    assert v is not None, f"no input {name}"
    assert (v.type, v.causality, v.variability) == ("Real", "input", "continuous"), (v.type, v.causality, v.variability)
    assert "initial" not in raw_variables(fmu_path)[name], f"{name}: inputs carry no initial attribute (FMI-NOTES.md)"
    assert float(v.start) == 0.0 and unit_of(v) == unit, (v.start, unit_of(v))


@pytest.mark.parametrize("name, type_, unit, variability, default", PARAMETERS)
def test_parameter(variables, name, type_, unit, variability, default):
    v = variables.get(name)
    assert v is not None, f"no parameter {name}"
    assert (v.type, v.causality, v.variability, v.initial) == (type_, "parameter", variability, "exact")
    start = {"Real": float, "Integer": int, "Boolean": lambda s: str(s).lower() == "true"}[type_](v.start)
    # INTERFACE.md gives Real defaults to the digits shown (aircraft.mass 5805.98 kg is 12,800 lbf / g rounded)
    ok = math.isclose(start, default, abs_tol=0.005) if type_ == "Real" else start == default
    assert ok, f"{name} start {v.start}, INTERFACE.md says {default}"
    assert (dimensionless(unit_of(v)) if unit is None else unit_of(v) == unit), f"{name} unit {unit_of(v)}"


@pytest.mark.parametrize("name, type_, unit", OUTPUTS)
def test_output(variables, model_description, name, type_, unit):
    v = variables.get(name)
    assert v is not None, f"no output {name}"
    want_var = "continuous" if type_ == "Real" else "discrete"
    assert (v.type, v.causality, v.variability) == (type_, "output", want_var)
    assert v.initial in (None, "calculated") and v.start is None, (v.initial, v.start)
    assert (dimensionless(unit_of(v)) if unit is None else unit_of(v) == unit), f"{name} unit {unit_of(v)}"
    assert v in [u.variable for u in model_description.outputs], f"{name} missing from ModelStructure/Outputs"


def test_units_declare_the_contract_display_units(model_description, variables):
    units = {u.name: u for u in model_description.unitDefinitions}
    used = {unit_of(v) for v in variables.values()} - {None, "", "1"}
    for name in sorted(used):
        assert name in units, f"unit {name} used but not declared in UnitDefinitions"
        if name in DISPLAY:
            dname, factor = DISPLAY[name]
            found = {d.name: d for d in units[name].displayUnits}
            assert dname in found, f"unit {name}: no display unit {dname} (has {sorted(found)})"
            assert math.isclose(found[dname].factor, factor, rel_tol=1e-12), (name, found[dname].factor)


def test_archive_layout(fmu_path):
    names = set(zipfile.ZipFile(fmu_path).namelist())
    for need in ("modelDescription.xml", "binaries/linux64/helideck.so", "documentation/index.html"):
        assert need in names, f"{need} missing from the FMU ({sorted(names)})"
    assert any(n.startswith("resources/") and n.endswith(".toml") for n in names), "no aircraft file in resources/"


def test_binary_exports_every_fmi2_function(unzipdir):
    lib = ctypes.CDLL(str(Path(unzipdir, "binaries", "linux64", "helideck.so")))
    missing = [f for f in FMI2_FUNCTIONS if not hasattr(lib, "fmi2" + f)]
    assert len(FMI2_FUNCTIONS) == 34 and missing == [], f"not exported: {missing}"



def interface_table(heading: str) -> list[tuple[str, str]]:
    """docs/INTERFACE.md's table under the line starting `heading`: (name, second column) per variable, the
    first column split at commas."""
    rows, inside = [], False
    for line in DOCS_INTERFACE.read_text().splitlines():
        if line.startswith(heading):
            inside = True
        elif inside and line.startswith("|"):
            cells = [c.strip() for c in line.strip("|").split("|")]
            if cells[0] != "name" and not cells[0].startswith("---"):
                rows += [(n.strip(), cells[1]) for n in cells[0].split(",")]
        elif inside and rows:
            break
    assert rows, f"{DOCS_INTERFACE}: no table under {heading!r}"
    return rows


def test_transcription_is_docs_interface_md():
    """The lists above say what docs/INTERFACE.md says: same names in the same order, same units."""
    unit = lambda u: None if u in ("1", "-", "Boolean", "Integer") else u  # noqa: E731
    assert [(n, unit(u)) for n, u in interface_table("Inputs (")] == INPUTS
    assert [(n, unit(u)) for n, u in interface_table("Outputs (")] == [(n, u) for n, _, u in OUTPUTS]
    documented = [(n, tu.split(",")[0].strip(), unit(tu.split(",")[1].strip()) if "," in tu else None)
                  for n, tu in interface_table("Parameters (")]
    assert documented == [(n, t, u) for n, t, u, _, _ in PARAMETERS]

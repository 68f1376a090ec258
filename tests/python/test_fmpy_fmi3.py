"""fmpy 0.3.32 and the FMI 3.0 FMUs (`helideck package` writes target/fmu/helideck-fmi3.fmu and
shipmotion-fmi3.fmu beside the FMI 2.0 ones): `fmpy validate` clean (the FMI 3.0 XSD and fmpy's rules), the
capability flags each model declares, the variables those of the FMI 2.0 FMU (FMI 3.0's type names, the
independent `time` besides), and whole runs through `simulate_fmu` whose outputs equal the FMI 2.0 FMU's bit
for bit.

The runs need the binaries' FMI 3.0 face: they skip, naming the missing symbol, while the packaged binary does
not export `fmi3InstantiateCoSimulation` (checked with ctypes); everything else fails when an artefact is
missing, as everywhere in tests/python.
"""

from __future__ import annotations

import ctypes
import math
import subprocess
import sys
import zipfile

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.validation import validate_fmu

import helideck_fmu as h

FMU_DIR = h.FMU_PATH.parent
#: model identifier -> (FMI 2.0 FMU, FMI 3.0 FMU)
FMUS = {
    "helideck": (h.FMU_PATH, h.FMU_PATH.with_name(h.FMU_PATH.stem + "-fmi3.fmu")),
    "shipmotion": (FMU_DIR / "shipmotion.fmu", FMU_DIR / "shipmotion-fmi3.fmu"),
}
#: The capability flags each model declares (src/models/*/fmu: CAPABILITIES_FMI3; the same three FMU-level
#: flags as FMI 2.0).
CAPABILITIES = {
    "helideck": dict(hasEventMode=True, mightReturnEarlyFromDoStep=True, canReturnEarlyAfterIntermediateUpdate=True,
                     providesIntermediateUpdate=True),
    "shipmotion": dict(hasEventMode=True, mightReturnEarlyFromDoStep=False,
                       canReturnEarlyAfterIntermediateUpdate=False, providesIntermediateUpdate=False),
}
#: FMI 2.0's type names and FMI 3.0's.
TYPES = {"Real": "Float64", "Integer": "Int32", "Boolean": "Boolean"}
#: The independent variable's value reference (src/fmi/fmi3/description.rs TIME_VALUE_REFERENCE).
TIME_VR = 1000
#: The symbol whose absence skips the runs.
FMI3_SYMBOL = "fmi3InstantiateCoSimulation"


def paths(model: str):
    fmu2, fmu3 = FMUS[model]
    missing = [str(p) for p in (fmu2, fmu3) if not p.is_file()]
    if missing:
        pytest.fail(f"missing {', '.join(missing)}: run `cargo run --release -- package`", pytrace=False)
    return fmu2, fmu3


@pytest.fixture(params=sorted(FMUS), scope="module")
def model(request) -> str:
    return request.param


def test_fmpy_validate_finds_no_problem_in_either_fmi3_fmu(model):
    _, fmu3 = paths(model)
    problems = validate_fmu(str(fmu3))
    assert problems == [], f"fmpy validate {fmu3.name}: " + "\n".join(problems)
    run = subprocess.run([sys.executable, "-m", "fmpy.cli", "validate", str(fmu3)], capture_output=True, text=True)
    assert run.returncode == 0, f"`fmpy validate {fmu3}` exited {run.returncode}: {run.stdout}{run.stderr}"


def test_the_fmi3_fmu_declares_fmi3_co_simulation_with_its_models_capabilities(model):
    fmu2, fmu3 = paths(model)
    md2, md3 = read_model_description(str(fmu2)), read_model_description(str(fmu3))
    assert md3.fmiVersion == "3.0"
    assert md3.coSimulation is not None and md3.modelExchange is None and md3.scheduledExecution is None
    assert md3.instantiationToken == md2.guid, "the instantiationToken is the FMI 2.0 GUID"
    assert (md3.modelName, md3.description, md3.version) == (md2.modelName, md2.description, md2.version)
    cs2, cs3 = md2.coSimulation, md3.coSimulation
    assert cs3.modelIdentifier == cs2.modelIdentifier == model
    for flag in ("canHandleVariableCommunicationStepSize", "canGetAndSetFMUstate", "canSerializeFMUstate"):
        assert getattr(cs3, flag) is True and getattr(cs2, flag) is True, flag
    for flag, value in CAPABILITIES[model].items():
        assert getattr(cs3, flag) is value, f"{model}: {flag}"
    assert cs3.providesEvaluateDiscreteStates is False
    names = zipfile.ZipFile(fmu3).namelist()
    assert f"binaries/x86_64-linux/{model}.so" in names and not any(n.startswith("binaries/linux64") for n in names)
    assert zipfile.ZipFile(fmu3).read(f"binaries/x86_64-linux/{model}.so") == \
        zipfile.ZipFile(fmu2).read(f"binaries/linux64/{model}.so"), "the same binary"
    assert "documentation/index.html" in names
    assert zipfile.ZipFile(fmu3).read("documentation/fmi2.html") == \
        zipfile.ZipFile(fmu2).read("documentation/index.html"), "the FMI 2.0 documentation, unchanged"
    for n in zipfile.ZipFile(fmu2).namelist():
        if n.startswith("resources/"):
            assert zipfile.ZipFile(fmu3).read(n) == zipfile.ZipFile(fmu2).read(n), n


def same_value(a, b) -> bool:
    if a == b:
        return True
    try:
        return float(a) == float(b)
    except (TypeError, ValueError):
        return False


def test_the_fmi3_variables_are_the_fmi2_ones(model):
    fmu2, fmu3 = paths(model)
    md2, md3 = read_model_description(str(fmu2)), read_model_description(str(fmu3))
    vars3 = {v.name: v for v in md3.modelVariables}
    for v2 in md2.modelVariables:
        v3 = vars3.pop(v2.name, None)
        assert v3 is not None, f"{v2.name} has no FMI 3.0 twin"
        assert v3.type == TYPES[v2.type], v2.name
        for key in ("valueReference", "causality", "variability", "initial"):
            assert getattr(v3, key) == getattr(v2, key), f"{v2.name}: {key}"
        # FMI 3.0 names the unit through declaredType (a Float64Type of TypeDefinitions)
        declared = v3.declaredType
        for key in ("unit", "displayUnit"):
            assert (getattr(declared, key) if declared else None) == getattr(v2, key), f"{v2.name}: {key}"
        for key in ("start", "min", "max"):
            assert same_value(getattr(v3, key), getattr(v2, key)), f"{v2.name}: {key}"
        assert v3.description.replace("fmi3", "fmi2") == v2.description, v2.name
    assert list(vars3) == ["time"], f"FMI 3.0 has only time besides: {list(vars3)}"
    time = vars3["time"]
    assert (time.type, time.causality, time.variability, time.valueReference) == \
        ("Float64", "independent", "continuous", TIME_VR)
    assert [u.variable.name for u in md3.outputs] == [u.variable.name for u in md2.outputs]
    assert [u.variable.name for u in md3.initialUnknowns] == [u.variable.name for u in md2.initialUnknowns]
    assert [(u.name, [d.name for d in u.displayUnits]) for u in md3.unitDefinitions] == \
        [(u.name, [d.name for d in u.displayUnits]) for u in md2.unitDefinitions]


# -------------------------------------------------------------------------------------------------
# Runs: need the FMI 3.0 face in the binary


def exports_fmi3(fmu3, tmp_path) -> bool:
    """Whether the FMU's Linux binary exports fmi3InstantiateCoSimulation (loaded with ctypes from a copy)."""
    with zipfile.ZipFile(fmu3) as z:
        so = next(n for n in z.namelist() if n.startswith("binaries/x86_64-linux/"))
        path = tmp_path / so.rsplit("/", 1)[1]
        path.write_bytes(z.read(so))
    return hasattr(ctypes.CDLL(str(path)), FMI3_SYMBOL)


@pytest.fixture
def fmi3_face(model, tmp_path):
    _, fmu3 = paths(model)
    if not exports_fmi3(fmu3, tmp_path):
        pytest.skip(f"{fmu3.name}'s binary does not export {FMI3_SYMBOL} yet (the FMI 3.0 face is not merged)")


def equal_runs(res2, res3, what: str) -> None:
    assert res2.dtype.names == res3.dtype.names, what
    assert len(res2) == len(res3), f"{what}: {len(res2)} rows through FMI 2.0, {len(res3)} through FMI 3.0"
    for name in res2.dtype.names:
        a, b = np.asarray(res2[name]), np.asarray(res3[name])
        assert np.array_equal(a, b), f"{what}: {name} differs at rows {np.flatnonzero(a != b)[:5]}"


@pytest.mark.parametrize("early_return_allowed", [False, True])
def test_the_quasi_steady_roll_ramp_through_fmi3_equals_fmi2_bit_for_bit(model, fmi3_face, early_return_allowed):
    """helideck: 0 to 36 deg of roll at 1 deg/s in 0.1 s steps, quasi-steady (the default mode), both onsets
    inside it; events fall on communication points, so an early return is never taken and allowing it changes
    nothing. shipmotion: 30 s of its default record."""
    fmu2, fmu3 = paths(model)
    md2 = read_model_description(str(fmu2))
    outputs = [v.name for v in md2.modelVariables if v.causality == "output"]
    if model == "helideck":
        rate, stop = math.radians(1.0), 36.0
        signal = np.array([(0.0, 0.0), (stop, rate * stop)], dtype=[("time", np.double), ("ship.roll", np.double)])
        run = dict(stop_time=stop, output_interval=0.1, input=signal, output=outputs)
    else:
        run = dict(stop_time=30.0, output_interval=0.1, output=outputs)
    res2 = simulate_fmu(str(fmu2), fmi_type="CoSimulation", **run)
    res3 = simulate_fmu(str(fmu3), fmi_type="CoSimulation", early_return_allowed=early_return_allowed, **run)
    equal_runs(res2, res3, f"{model}, earlyReturnAllowed={early_return_allowed}")
    if model == "helideck":
        assert res3["slide.active"].any() and res3["liftoff.active"].any(), "both onsets inside the ramp"

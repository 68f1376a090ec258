"""The misuse table of docs/FMU.md ("FMU behaviour under misuse", issue 4) from Python, through fmpy's FMU2Slave
and its raw ctypes functions: each refusal is fmi2Error with a logged message naming what was wrong, nothing
refused is stored, the process survives and the instance recovers as FMI 2.0 allows after fmi2Error."""

from __future__ import annotations

import math
import shutil
from ctypes import byref, c_double, c_int, c_size_t, c_uint, create_string_buffer
from pathlib import Path

import pytest
from fmpy import extract
from fmpy.fmi2 import FMU2Slave, fmi2LastSuccessfulTime, fmi2Terminated

import helideck_fmu as h
from slave import FMI2_ERROR, FMI2_WARNING, Slave, refused

H = 0.1


def recover(s: Slave):
    """FMI 2.0 after fmi2Error: fmi2Reset, then a fresh initialization; the instance works again."""
    s.fmu.reset()
    s.initialize()
    s.step(H)
    h.assert_level_static(s.get, "after fmi2Error and fmi2Reset")


def test_illegal_call_sequence(slave):
    s = slave(init=False)
    s.fmu.setupExperiment(startTime=0.0)
    refused(s, lambda: s.fmu.doStep(0.0, H), "illegal call sequence")
    s.fmu.reset()
    s.initialize()
    refused(s, lambda: s.fmu.setupExperiment(startTime=0.0), "illegal call sequence")
    recover(s)


def test_null_arrays_with_a_count(slave):
    s = slave()
    refused(s, lambda: s.fmu.fmi2GetReal(s.fmu.component, None, 1, None))
    recover(s)
    values = (c_double * 1)()
    assert s.fmu.fmi2GetReal(s.fmu.component, None, 0, values) == 0, "nvr = 0 must be fmi2OK"


def test_unknown_value_reference(slave, variables):
    unknown = 1 + max(v.valueReference for v in variables.values())
    s = slave()
    refused(s, lambda: s.fmu.getReal([unknown]), str(unknown))
    recover(s)


def test_value_reference_of_another_type(slave, variables):
    s = slave()
    vr = variables["rotor.state"].valueReference
    if any(v.valueReference == vr and v.type == "Real" for v in variables.values()):
        pytest.fail("value references overlap between types: the test needs a reference unique to an Integer")
    refused(s, lambda: s.fmu.getReal([vr]), "rotor.state")
    recover(s)


@pytest.mark.parametrize("name, value", [("gear.right.normalForce", 1.0), ("aircraft.mass", 4000.0),
                                         ("spot.x", 1.0)])
def test_set_on_an_output_or_a_fixed_parameter_after_initialization(slave, name, value):
    s = slave()
    s.step(H)
    before = s.get(name)
    refused(s, lambda: s.set(name, value), name)
    assert s.get(name) == before, f"{name} changed to {s.get(name)} though refused"
    recover(s)


@pytest.mark.parametrize("name, value", [("wind.speed", -1.0), ("aircraft.heading", math.nan),
                                         ("rotor.bladeAzimuth", math.inf)])
def test_more_refused_values(slave, name, value):
    s = slave()
    before = s.get(name)
    refused(s, lambda: s.set(name, value), name)
    assert s.get(name) == before
    recover(s)


def test_mass_not_positive_refused_before_initialization(slave):
    s = slave(init=False)
    refused(s, lambda: s.set("aircraft.mass", 0.0), "aircraft.mass")
    s.fmu.reset()
    s.initialize()
    assert abs(s.get("aircraft.mass") * 9.80665 - h.WEIGHT_N) <= 1.0


def test_several_values_one_refused_stores_none(slave, variables):
    s = slave()
    vrs = [variables[n].valueReference for n in ("ship.roll", "wind.speed")]
    refused(s, lambda: s.fmu.setReal(vrs, [0.2, -5.0]), "wind.speed")
    assert s.get("ship.roll") == 0.0, "ship.roll was stored from a refused multi-value fmi2SetReal"
    recover(s)


@pytest.mark.parametrize("t, step", [(0.0, 0.0), (0.0, -H), (0.0, math.nan), (math.inf, H)],
                         ids=["h=0", "h<0", "h=nan", "t=inf"])
def test_bad_step_size_or_time(slave, t, step):
    s = slave()
    refused(s, lambda: s.fmu.doStep(t, step))
    recover(s)


def test_step_must_continue_the_last_one_but_ulps_of_drift_pass(slave):
    s = slave()
    s.step(H)  # now at 0.1
    drift = math.nextafter(math.nextafter(H, 1.0), 1.0)  # 2 ulps past
    s.fmu.doStep(drift, H)
    refused(s, lambda: s.fmu.doStep(5.0, H), "0.2")  # names the expected point
    recover(s)


def test_step_after_terminate(slave):
    s = slave()
    s.step(H)
    s.fmu.terminate()
    refused(s, lambda: s.fmu.doStep(H, H), "illegal call sequence")
    s.fmu.reset()
    s.initialize()


@pytest.mark.parametrize("inputs, status", [
    ({"ship.roll": math.radians(89.0)}, h.TIPPING),
    ({"wind.speed": 200.0, "wind.direction": h.PORT_BEAM, "ship.roll": math.radians(10.0)}, None),
    ({"rotor.thrust": 2.0 * h.WEIGHT_N}, h.AIRBORNE),
], ids=["roll-89deg", "wind-200mps", "thrust-2W"])
def test_extreme_but_valid_inputs_give_finite_outputs(slave, inputs, status):
    s = slave()
    s.step(H, **inputs)
    s.step(1e9)  # a very long step is still a step
    out = s.outputs()
    assert all(math.isfinite(v) for v in out.values()), out
    assert all(out[n] >= 0.0 for n in h.NORMALS)
    if status is not None:
        assert out["status"] == status, out["status"]
    else:
        assert out["status"] in (h.SLIDING, h.TIPPING, h.AIRBORNE), out["status"]


def instantiate_in(model_description, folder, guid=None) -> list[str]:
    """Tries to instantiate from `folder`; asserts that it failed and returns the logged errors."""
    s = Slave.__new__(Slave)
    md = _GuidOverride(model_description, guid) if guid else model_description
    with pytest.raises(Exception, match="instantiate"):  # fmpy raises when fmi2Instantiate returns NULL
        Slave.__init__(s, md, str(folder))
    return [m for st, _c, m in s.messages if st >= FMI2_ERROR]


class _GuidOverride:
    """A model description whose GUID is replaced, everything else delegated."""

    def __init__(self, md, guid):
        self._md, self.guid = md, guid

    def __getattr__(self, name):
        return getattr(self._md, name)


def test_instantiate_with_a_wrong_guid_fails_with_a_reason(model_description, unzipdir):
    errors = instantiate_in(model_description, unzipdir, guid="00000000-0000-0000-0000-000000000000")
    assert any("guid" in m.lower() for m in errors), errors


@pytest.mark.parametrize("damage", ["missing", "malformed"])
def test_instantiate_with_bad_resources_fails_with_a_reason(model_description, fmu_path, tmp_path, damage):
    folder = Path(extract(fmu_path, unzipdir=str(tmp_path / "fmu")))
    data = next((folder / "resources").glob("*.toml"))
    if damage == "missing":
        data.unlink()
        errors = instantiate_in(model_description, folder)
        assert any(data.name in m for m in errors), errors
    else:
        text = data.read_text()
        assert "kz" in text
        data.write_text(text.replace("kz", "kz_misspelt", 1))
        errors = instantiate_in(model_description, folder)
        assert any(data.name in m or "kz" in m for m in errors), errors
    shutil.rmtree(folder)


def test_serialize_with_the_wrong_size(slave):
    s = slave()
    state = s.fmu.getFMUstate()
    size = c_size_t()
    s.fmu.fmi2SerializedFMUstateSize(s.fmu.component, state, byref(size))
    buf = create_string_buffer(size.value + 1)
    refused(s, lambda: s.fmu.fmi2SerializeFMUstate(s.fmu.component, state, buf, size.value + 1))
    s.fmu.setFMUstate(state)
    s.fmu.freeFMUstate(state)
    s.step(H)


def test_functions_not_provided(slave, variables):
    s = slave()
    vr = (c_uint * 1)(variables["ship.roll"].valueReference)
    out = (c_uint * 1)(variables["gear.right.normalForce"].valueReference)
    order = (c_int * 1)(1)
    val = (c_double * 1)(1.0)
    res = (c_double * 1)()
    for call in (lambda: s.fmu.fmi2GetDirectionalDerivative(s.fmu.component, out, 1, vr, 1, val, res),
                 lambda: s.fmu.fmi2SetRealInputDerivatives(s.fmu.component, vr, 1, order, val),
                 lambda: s.fmu.fmi2GetRealOutputDerivatives(s.fmu.component, out, 1, order, res)):
        refused(s, call, "not provided")
        s.fmu.reset()
        s.initialize()
    # fmi2CancelStep is legal only while an asynchronous step is in progress, which never happens here:
    # after a completed step FMI 2.0 calls it an illegal call sequence, which is what it must answer.
    s.step(H)
    refused(s, lambda: s.fmu.fmi2CancelStep(s.fmu.component), "fmi2CancelStep")
    recover(s)


def test_status_queries(slave):
    s = slave()
    s.step(H)
    s.step(2 * H)
    assert math.isclose(s.fmu.getRealStatus(fmi2LastSuccessfulTime), 3 * H, rel_tol=1e-12)
    assert s.fmu.getBooleanStatus(fmi2Terminated) == 0


def test_unknown_log_category_is_a_warning(slave):
    s = slave()
    status = s.fmu.fmi2SetDebugLogging(s.fmu.component, 1, 1, (c_char_p_array := _cats(["noSuchCategory"])))
    assert status == FMI2_WARNING, status
    assert c_char_p_array is not None
    s.step(H)


def _cats(names):
    from ctypes import c_char_p

    arr = (c_char_p * len(names))()
    arr[:] = [n.encode() for n in names]
    return arr

"""The docs/GUIDE.md table "bad input and failures", FMU rows (issue 9), through fmpy's FMU2Slave: values outside
a variable's declared min/max are refused at fmi2Set* like NaN (fmi2Error, a logged message naming the
variable, the value and the bound, the previous value kept); a mass at or above the gear's stability limit is
refused naming the limit, and one past a quarter of it is accepted with a logged warning; extreme values
inside the bounds give finite outputs that agree with the status."""

from __future__ import annotations

import math

import pytest

import helideck_fmu as h
from slave import FMI2_WARNING, Slave, refused

H = 1.0 / 3.0
G = 9.80665


def declared(variables, name):
    v = variables[name]
    return float(v.min), float(v.max)


# name, a value past the declared range (what a user's unit mistake gives)
ABSURD = [
    ("wind.speed", 1e300),
    ("wind.speed", 201.0),
    ("ship.roll", math.radians(91.0)),
    ("ship.pitch", -2.0),
    ("ship.rollRate", 5.0),
    ("ship.pitchAccel", -100.0),
    ("ship.accelY", 1e6),
    ("ship.accelZ", 1e300),
    ("wind.direction", 1e9),
    ("rotor.thrust", 1e9),
    ("deck.friction", 50.0),
    ("aircraft.heading", 100.0),
    ("spot.x", 1e4),
]


@pytest.mark.parametrize("name, value", ABSURD, ids=[f"{n}={v:g}" for n, v in ABSURD])
def test_value_outside_declared_range_refused_like_nan(slave, variables, name, value):
    lo, hi = declared(variables, name)
    assert not (lo <= value <= hi), "the test value must lie outside the declared range"
    if variables[name].variability == "fixed":  # settable up to fmi2ExitInitializationMode only
        s = slave(init=False)
        s.fmu.setupExperiment(startTime=0.0)
        s.fmu.enterInitializationMode()
    else:
        s = slave()
    before = s.get(name)
    msgs = refused(s, lambda: s.set(name, value), name, "declared range")
    shown = repr(hi)[:-2] if repr(hi).endswith(".0") else repr(hi)  # Rust's shortest round-trip text
    assert any(shown in m for m in msgs), f"the bound {shown} is not named: {msgs}"
    assert s.get(name) == before, f"{name} changed to {s.get(name)} though refused"


def test_every_bounded_input_has_its_range_in_the_description(variables):
    """Each declared range is documented where a user reads it (the variable's description)."""
    bounded = [v for v in variables.values() if v.causality in ("input", "parameter") and v.max is not None
               and v.type == "Real"]
    assert len(bounded) >= 18
    for v in bounded:
        assert "range" in (v.description or ""), f"{v.name}: description does not state the range"


def test_mass_typed_in_newtons_refused_naming_the_limit(slave):
    """56,937 "kg" (the SH-2F's weight in N) is past the gear's stability limit: refused at the set."""
    s = slave(init=False)
    s.fmu.setupExperiment(startTime=0.0)
    s.fmu.enterInitializationMode()
    before = s.get("aircraft.mass")
    msgs = refused(s, lambda: s.set("aircraft.mass", h.WEIGHT_N), "aircraft.mass", "stability limit", "56937")
    assert any("35364" in m for m in msgs), f"the limit (35,364 kg for the SH-2F) is not named: {msgs}"
    assert s.get("aircraft.mass") == before
    s.fmu.reset()  # FMI 2.0 after fmi2Error
    s.initialize()
    s.step(H)
    assert abs(sum(s.get(n) for n in h.NORMALS) - h.WEIGHT_N) <= 1e-6 * h.WEIGHT_N, "runs at the kept mass"


def test_heavy_but_stable_mass_accepted_with_a_logged_warning(slave):
    """40 % of the stability limit: accepted, a warning logged, and the answers stay physical."""
    mass = 0.4 * 35364.8
    s = slave(init=False, **{"aircraft.mass": mass})
    s.initialize()
    warnings = [m for st, _c, m in s.messages if st == FMI2_WARNING]
    assert any("aircraft.mass" in m and "small-rotation" in m for m in warnings), warnings
    s.step(H)
    total = sum(s.get(n) for n in h.NORMALS)
    assert abs(total - mass * G) <= 1e-6 * mass * G, "wheel loads carry the heavier weight on a level deck"
    assert s.get("status") == 0


def test_wind_at_the_bound_is_airborne_and_no_output_reads_secure(slave):
    """200 m/s (the bound, kept from the earlier robustness promise): finite, status 3, margins not secure."""
    s = slave()
    s.step(H, **{"wind.speed": 200.0, "wind.direction": h.PORT_BEAM})
    out = s.outputs()
    assert all(math.isfinite(out[n]) for n in h.REAL_OUTPUTS)
    assert out["status"] == 3
    assert out["slide.margin"] <= 0 and out["slide.active"]
    assert out["liftoff.margin"] <= 0 and out["liftoff.active"]
    assert all(out[n] == 0.0 for n in h.NORMALS), "no wheel carries load while airborne"
    for lim in ("limit.slideRoll", "limit.liftoffRoll"):
        assert abs(out[lim]) < math.radians(59.0), f"{lim} = {math.degrees(out[lim])} deg reads 'never' while airborne"


def test_thrust_above_weight_is_airborne(slave):
    s = slave()
    s.step(H, **{"rotor.thrust": 1.5 * h.WEIGHT_N})
    out = s.outputs()
    assert out["status"] == 3 and out["slide.margin"] <= 0
    assert all(math.isfinite(out[n]) for n in h.REAL_OUTPUTS)


def test_roll_at_ninety_degrees_is_finite(slave):
    s = slave()
    s.step(H, **{"ship.roll": math.pi / 2})
    out = s.outputs()
    assert all(math.isfinite(out[n]) for n in h.REAL_OUTPUTS)
    assert out["status"] >= 1, "on a deck at 90 deg the helicopter is not secure"

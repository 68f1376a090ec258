"""ecospy 0.7.2 (ecos, a C++ co-simulation engine; needs Debian's libtbb12): the packaged FMU in an
EcosSimulationStructure, inputs by set_real, one step at a time, outputs by get_real / get_bool / get_integer."""

from __future__ import annotations

import math

import pytest
from ecospy import EcosSimulation, EcosSimulationStructure

import helideck_fmu as h

STEP = 0.01
RAMP_INCREMENT = math.radians(0.02)
RAMP_END = math.radians(36.0)
M = "helo"  # instance name; ecos addresses variables as "helo::name"


class Ecos:
    def __init__(self, fmu_path: str, variables):
        self.types = {n: v.type for n, v in variables.items()}
        self.structure = EcosSimulationStructure()
        self.structure.add_model(M, fmu_path)
        self.sim = EcosSimulation(structure=self.structure, step_size=STEP)
        self.sim.init()

    def set_real(self, name, value):
        self.sim.set_real(f"{M}::{name}", value)

    def get(self, name):
        kind = self.types[name]
        ident = f"{M}::{name}"
        if kind == "Boolean":
            return self.sim.get_bool(ident)
        if kind == "Integer":
            return self.sim.get_integer(ident)
        return self.sim.get_real(ident)

    def close(self):
        self.sim.terminate()
        self.sim.free()
        self.structure.free()


@pytest.fixture
def ecos(fmu_path, variables):
    made = []

    def make():
        e = Ecos(fmu_path, variables)
        made.append(e)
        return e

    yield make
    for e in made:
        e.close()


def test_ecos_level_deck_static_loads(ecos):
    e = ecos()
    t = e.sim.step(10)
    assert abs(t - 10 * STEP) < 1e-12, f"ecos time after 10 steps: {t}"
    h.assert_level_static(e.get, "ecos, 10 steps")


def ramp(e: Ecos, wind_speed=0.0, wind_dir=h.PORT_BEAM) -> h.Ramp:
    r = h.Ramp([], [], [], [], [], [], [], [])
    e.set_real("wind.speed", wind_speed)
    e.set_real("wind.direction", wind_dir)
    k = 0
    while k * RAMP_INCREMENT <= RAMP_END:
        e.set_real("ship.roll", k * RAMP_INCREMENT)
        e.sim.step(1)
        r.roll.append(e.get("ship.roll"))
        r.slide.append(e.get("slide.active"))
        r.liftoff.append(e.get("liftoff.active"))
        r.status.append(e.get("status"))
        r.wheel.append(e.get("liftoff.wheel"))
        r.normals.append(tuple(e.get(n) for n in h.NORMALS))
        r.limit_slide.append(e.get("limit.slideRoll"))
        r.limit_liftoff.append(e.get("limit.liftoffRoll"))
        k += 1
    return r


@pytest.fixture(scope="module")
def calm_onsets(fmu_path, variables, oracle):
    e = Ecos(fmu_path, variables)
    try:
        return h.assert_ramp_physics(ramp(e), oracle(), "ecos, calm")
    finally:
        e.close()


def test_ecos_roll_ramp_slides_before_liftoff_at_the_command_line_thresholds(calm_onsets):
    assert calm_onsets[0] < calm_onsets[1]


def test_ecos_port_beam_wind_lowers_the_slide_roll(ecos, oracle, calm_onsets):
    wind = 30 * h.KNOT
    slide, _ = h.assert_ramp_physics(ramp(ecos(), wind, h.PORT_BEAM),
                                     oracle(wind_speed_mps=wind, wind_dir_rad=h.PORT_BEAM),
                                     "ecos, 30 kt port beam")
    assert slide < calm_onsets[0] - math.radians(0.5)


def test_ecos_parameter_set_wet_deck(fmu_path, oracle):
    """A parameter set applied at init (deck.friction 0.3, wet deck): the slide roll falls to the command
    line's wet-deck figure and a 15-deg roll, safe on a worn deck, slides."""
    structure = EcosSimulationStructure()
    structure.add_model(M, fmu_path)
    assert structure.add_parameter_set("wet", {f"{M}::deck.friction": 0.3})
    sim = EcosSimulation(structure=structure, step_size=STEP)
    try:
        assert sim.init(parameter_set="wet")
        sim.set_real(f"{M}::ship.roll", math.radians(15.0))
        sim.step(1)
        assert sim.get_real(f"{M}::deck.friction") == 0.3
        wet = oracle(friction=0.3).slide_roll
        assert wet < oracle().slide_roll
        assert abs(sim.get_real(f"{M}::limit.slideRoll") - wet) <= h.LIMIT_TOL_RAD
        assert wet < math.radians(15.0) and sim.get_bool(f"{M}::slide.active")
        assert sim.get_integer(f"{M}::status") == h.SLIDING
    finally:
        sim.terminate()
        sim.free()
        structure.free()

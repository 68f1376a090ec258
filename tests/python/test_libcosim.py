"""libcosimpy 0.0.6 (Open Simulation Platform's libcosim, the maritime co-simulation engine): the packaged
FMU as a local slave, inputs through the override manipulator, outputs through the last-value observer."""

from __future__ import annotations

import math

import pytest
from libcosimpy.CosimEnums import CosimVariableCausality
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
from libcosimpy.CosimManipulator import CosimManipulator
from libcosimpy.CosimObserver import CosimObserver
from libcosimpy.CosimSlave import CosimLocalSlave
from libcosimpy._internal import get_last_error_message

import helideck_fmu as h

STEP_NS = 10_000_000  # 0.01 s, integer nanoseconds as libcosim wants
RAMP_INCREMENT = math.radians(0.02)
RAMP_END = math.radians(36.0)


class Cosim:
    """One execution holding one helideck slave; name-based access through libcosim's own variable list."""

    def __init__(self, fmu_path: str, step_ns: int = STEP_NS):
        log_output_level(CosimLogLevel.WARNING)
        self.execution = CosimExecution.from_step_size(step_size=step_ns)
        self.local_slave = CosimLocalSlave(fmu_path=fmu_path, instance_name="helideck")
        self.index = self.execution.add_local_slave(local_slave=self.local_slave)
        assert self.index >= 0, f"libcosim refused the FMU: {get_last_error_message()}"
        self.observer = CosimObserver.create_last_value()
        assert self.execution.add_observer(observer=self.observer)
        self.manipulator = CosimManipulator.create_override()
        assert self.execution.add_manipulator(manipulator=self.manipulator)
        self.vars = {v.name.decode(): v for v in self.execution.slave_variables(self.index)}

    def vr(self, name: str) -> int:
        assert name in self.vars, f"libcosim lists no variable {name!r}"
        return self.vars[name].reference

    def set_real(self, **values):
        names = [n.replace("__", ".") for n in values]
        ok = self.manipulator.slave_real_values(self.index, [self.vr(n) for n in names], list(values.values()))
        assert ok, f"override of {names} refused: {get_last_error_message()}"

    def step(self, n: int = 1):
        assert self.execution.step(step_count=n), f"libcosim step failed: {get_last_error_message()}"

    def real(self, name):
        return self.observer.last_real_values(self.index, [self.vr(name)])[0]

    def get(self, name):
        kind = self.vars[name].type  # 0 real, 1 integer, 3 boolean (CosimVariableType)
        vr = [self.vr(name)]
        if kind == 1:
            return self.observer.last_integer_values(self.index, vr)[0]
        if kind == 3:
            return bool(self.observer.last_boolean_values(self.index, vr)[0])
        return self.observer.last_real_values(self.index, vr)[0]


def test_libcosim_lists_the_contract_variables(fmu_path):
    c = Cosim(fmu_path)
    for n in ("ship.roll", "wind.speed", "wind.direction", "rotor.thrust"):
        assert CosimVariableCausality(c.vars[n].causality) == CosimVariableCausality.INPUT, n
    for n in h.REAL_OUTPUTS + h.BOOL_OUTPUTS + h.INT_OUTPUTS:
        assert CosimVariableCausality(c.vars[n].causality) == CosimVariableCausality.OUTPUT, n


def test_libcosim_level_deck_static_loads(fmu_path):
    c = Cosim(fmu_path)
    assert c.execution.simulate_until(target_time=1_000_000_000), get_last_error_message()
    assert c.execution.status().current_time == 1_000_000_000
    h.assert_level_static(c.get, "libcosim simulate_until(1 s)")


def ramp(c: Cosim, **wind) -> h.Ramp:
    r = h.Ramp([], [], [], [], [], [], [], [])
    if wind:
        c.set_real(**wind)
    k = 0
    while k * RAMP_INCREMENT <= RAMP_END:
        c.set_real(ship__roll=k * RAMP_INCREMENT)
        c.step()
        r.roll.append(c.real("ship.roll"))  # what the FMU held over the step, read back
        r.slide.append(c.get("slide.active"))
        r.liftoff.append(c.get("liftoff.active"))
        r.status.append(c.get("status"))
        r.wheel.append(c.get("liftoff.wheel"))
        r.normals.append(tuple(c.observer.last_real_values(c.index, [c.vr(n) for n in h.NORMALS])))
        r.limit_slide.append(c.real("limit.slideRoll"))
        r.limit_liftoff.append(c.real("limit.liftoffRoll"))
        k += 1
    return r


@pytest.fixture(scope="module")
def calm_onsets(fmu_path, oracle):
    return h.assert_ramp_physics(ramp(Cosim(fmu_path)), oracle(), "libcosim, calm")


def test_libcosim_roll_ramp_slides_before_liftoff_at_the_command_line_thresholds(calm_onsets):
    assert calm_onsets[0] < calm_onsets[1]


def test_libcosim_port_beam_wind_lowers_the_slide_roll(fmu_path, oracle, calm_onsets):
    wind = 30 * h.KNOT
    c = Cosim(fmu_path)
    slide, _ = h.assert_ramp_physics(ramp(c, wind__speed=wind, wind__direction=h.PORT_BEAM),
                                     oracle(wind_speed_mps=wind, wind_dir_rad=h.PORT_BEAM),
                                     "libcosim, 30 kt port beam")
    assert c.real("wind.speed") == wind
    assert slide < calm_onsets[0] - math.radians(0.5)


def test_libcosim_two_instances_with_their_own_friction(fmu_path, oracle):
    """Two helideck slaves in one execution, deck.friction set as initial values (wet 0.3, dry 0.7), the same
    15-deg deck: the wet one slides, the dry one holds, each limit at its own command-line figure."""
    log_output_level(CosimLogLevel.WARNING)
    execution = CosimExecution.from_step_size(step_size=STEP_NS)
    slaves = {f: CosimLocalSlave(fmu_path=fmu_path, instance_name=f"helo_{f}") for f in (0.3, 0.7)}
    index = {f: execution.add_local_slave(local_slave=s) for f, s in slaves.items()}
    assert sorted(index.values()) == [0, 1], get_last_error_message()
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer=observer)
    override = CosimManipulator.create_override()
    execution.add_manipulator(manipulator=override)
    vr = {v.name.decode(): v.reference for v in execution.slave_variables(index[0.3])}
    for f, i in index.items():
        assert execution.real_initial_value(i, vr["deck.friction"], f), get_last_error_message()
        assert override.slave_real_values(i, [vr["ship.roll"]], [math.radians(15.0)])
    assert execution.step(step_count=3), get_last_error_message()
    got = {}
    for f, i in index.items():
        friction, limit = observer.last_real_values(i, [vr["deck.friction"], vr["limit.slideRoll"]])
        sliding = observer.last_boolean_values(i, [vr["slide.active"]])[0]
        assert friction == f
        expected = oracle(friction=f).slide_roll
        assert abs(limit - expected) <= h.LIMIT_TOL_RAD, (f, math.degrees(limit), math.degrees(expected))
        got[f] = (limit, bool(sliding))
    assert got[0.3][0] < math.radians(15.0) < got[0.7][0]
    assert got[0.3][1] and not got[0.7][1], got

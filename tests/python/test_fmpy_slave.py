"""fmpy 0.3.32, call by call (FMU2Slave): Initialization Mode values, step semantics, FMU state
save/restore and serialization into a fresh instance, and misuse (refused values leave a usable instance)."""

from __future__ import annotations

import math

import pytest
from fmpy.fmi1 import FMICallException

import helideck_fmu as h
from slave import Slave

FMI2_ERROR = 3
H = 1.0 / 3.0  # the DefaultExperiment step


@pytest.fixture
def new_slave(model_description, unzipdir):
    made = []

    def make(**start):
        s = Slave(model_description, unzipdir, instance_name=f"helideck{len(made)}", **start)
        made.append(s)
        return s

    yield make
    for s in made:
        s.free()


def motion(k: int) -> dict:
    """A deterministic, non-trivial input history: rolling and pitching deck, quartering wind."""
    t = k * H
    return {
        "ship.roll": math.radians(12.0) * math.sin(0.6 * t),
        "ship.pitch": math.radians(3.0) * math.sin(0.9 * t + 0.4),
        "ship.accelY": 0.4 * math.sin(0.6 * t + 1.0),
        "wind.speed": 12.0 + 2.0 * math.sin(0.3 * t),
        "wind.direction": math.radians(60.0),
    }


def test_outputs_in_initialization_mode_then_only_at_steps(new_slave):
    s = new_slave()
    s.fmu.setupExperiment(startTime=0.0)
    s.fmu.enterInitializationMode()
    h.assert_level_static(s.get, "fmpy FMU2Slave, Initialization Mode")
    # In Initialization Mode outputs follow the inputs on demand.
    s.set("ship.roll", math.radians(10.0))
    assert s.get("gear.right.normalForce") > s.get("gear.left.normalForce"), \
        "Initialization Mode outputs did not follow ship.roll = +10 deg (starboard down loads the right wheel)"
    s.fmu.exitInitializationMode()
    s.step(H)
    starboard = s.outputs()
    # After initialization a set between steps does not change the outputs until the next step.
    s.set("ship.roll", math.radians(-10.0))
    assert s.outputs() == starboard, "outputs changed on fmi2SetReal, before any fmi2DoStep"
    s.step(H)
    port = s.outputs()
    # Mirror image: -10 deg loads the left wheel exactly as +10 deg loads the right one.
    for a, b in (("gear.right.normalForce", "gear.left.normalForce"), ("gear.left.normalForce", "gear.right.normalForce")):
        assert abs(port[a] - starboard[b]) <= 1e-6 * h.WEIGHT_N, f"{a} at -10 deg != {b} at +10 deg"
    assert abs(port["gear.tail.normalForce"] - starboard["gear.tail.normalForce"]) <= 1e-6 * h.WEIGHT_N
    assert port["gear.left.normalForce"] > port["gear.right.normalForce"]


def run(s: Slave, k0: int, n: int) -> list[dict]:
    """Steps k0 .. k0+n-1 of the motion history, returning the outputs after each."""
    out = []
    for k in range(k0, k0 + n):
        s.step(H, **motion(k))
        out.append(s.outputs())
    return out


@pytest.mark.parametrize("differentiate", [False, True], ids=["rates-as-inputs", "differentiateAngles"])
def test_get_set_fmu_state_reproduces_outputs_exactly(new_slave, differentiate):
    s = new_slave(**{"ship.differentiateAngles": differentiate}).initialize()
    run(s, 0, 5)
    saved_at, saved_outputs = s.time, s.outputs()
    state = s.fmu.getFMUstate()
    first = run(s, 5, 10)
    s.fmu.setFMUstate(state)
    s.time = saved_at
    assert s.outputs() == saved_outputs, "outputs right after fmi2SetFMUstate differ from those at the save"
    again = run(s, 5, 10)
    assert again == first, "re-running the same steps from a restored state gave different outputs"
    s.fmu.freeFMUstate(state)
    assert all(math.isfinite(v) for row in first for v in row.values())


@pytest.mark.parametrize("differentiate", [False, True], ids=["rates-as-inputs", "differentiateAngles"])
def test_serialized_state_restores_exactly_in_a_fresh_instance(new_slave, differentiate):
    start = {"ship.differentiateAngles": differentiate}
    a = new_slave(**start).initialize()
    run(a, 0, 5)
    saved_at = a.time
    state = a.fmu.getFMUstate()
    blob = a.fmu.serializeFMUstate(state)
    assert blob == a.fmu.serializeFMUstate(state), "serializing the same state twice gave different bytes"
    a.fmu.freeFMUstate(state)
    expected = run(a, 5, 10)

    b = new_slave(**start).initialize()
    restored = b.fmu.deSerializeFMUstate(blob)
    b.fmu.setFMUstate(restored)
    b.fmu.freeFMUstate(restored)
    b.time = saved_at
    assert run(b, 5, 10) == expected, "a fresh instance restored from the bytes diverged from the original"


def test_damaged_serialized_state_is_refused(new_slave):
    s = new_slave().initialize()
    run(s, 0, 3)
    state = s.fmu.getFMUstate()
    blob = s.fmu.serializeFMUstate(state)
    before = s.outputs()
    flipped = bytearray(blob)
    flipped[len(blob) // 2] ^= 0x5A
    for name, bad in (("truncated", blob[:-1]), ("one byte flipped", bytes(flipped)), ("one byte", b"\0")):
        with pytest.raises(FMICallException) as e:
            s.fmu.deSerializeFMUstate(bad)
        assert e.value.status == FMI2_ERROR, f"{name} state bytes: status {e.value.status}"
        assert s.errors(), f"{name} state bytes refused without a logged message"
        # after fmi2Error FMI 2.0 allows restoring a state: the saved one brings the instance back
        s.fmu.setFMUstate(state)
        assert s.outputs() == before
    s.fmu.freeFMUstate(state)
    s.step(H)  # and it steps on


def reference_outputs(new_slave, steps: int, roll: float) -> dict:
    ref = new_slave().initialize()
    for _ in range(steps):
        ref.step(H, **{"ship.roll": roll})
    return ref.outputs()


@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf], ids=["nan", "inf", "-inf"])
@pytest.mark.parametrize("name", ["ship.roll", "wind.speed"])
def test_non_finite_input_is_refused_and_state_restores(new_slave, name, bad):
    roll = math.radians(5.0)
    s = new_slave().initialize()
    s.step(H, **{"ship.roll": roll})
    held = s.outputs()
    state = s.fmu.getFMUstate()
    with pytest.raises(FMICallException) as e:
        s.set(name, bad)
    assert e.value.status == FMI2_ERROR, f"{name} = {bad}: status {e.value.status}, expected fmi2Error"
    assert any(name in m for m in s.errors()), f"no logged error naming {name}: {s.messages}"
    assert s.outputs() == held, "outputs changed after a refused input"
    # FMI 2.0: after fmi2Error restore a saved state (or reset, or free). The refused value is not stored.
    s.fmu.setFMUstate(state)
    s.fmu.freeFMUstate(state)
    assert s.get("ship.roll") == roll and math.isfinite(s.get(name))
    s.step(H, **{"ship.roll": roll})
    assert s.outputs() == reference_outputs(new_slave, 2, roll), "restored instance diverged from a clean one"


@pytest.mark.parametrize("name, bad", [("deck.friction", -0.1), ("deck.frictionEfficiency", 0.0),
                                       ("deck.frictionEfficiency", 1.5), ("rotor.state", 7)])
def test_out_of_range_parameter_is_refused_and_reset_recovers(new_slave, name, bad):
    s = new_slave().initialize()
    s.step(H)
    default = s.get(name)
    with pytest.raises(FMICallException) as e:
        s.set(name, bad)
    assert e.value.status == FMI2_ERROR, f"{name} = {bad}: status {e.value.status}, expected fmi2Error"
    assert any(name in m for m in s.errors()), f"no logged error naming {name}: {s.messages}"
    s.fmu.reset()
    s.initialize()
    assert s.get(name) == default, f"{name} after fmi2Reset is {s.get(name)}, default {default}"
    s.step(H)
    h.assert_level_static(s.get, f"fmpy FMU2Slave after refusing {name} = {bad} and fmi2Reset")


def test_differentiate_angles_matches_rates_given_as_inputs(new_slave):
    """ship.differentiateAngles (INTERFACE.md): rate = backward difference of the angle over the previous
    step, 0 on the first step; accel = backward difference of the rate, 0 on the first two steps.
    An instance given those rates and accelerations as inputs must give the same outputs."""
    derived = new_slave(**{"ship.differentiateAngles": True}).initialize()
    given = new_slave().initialize()
    ignored = new_slave().initialize()  # same angles, rates left at 0: must differ, or the test proves nothing
    prev = {"roll": None, "pitch": None}
    rate = {"roll": 0.0, "pitch": 0.0}
    differs = False
    for k in range(12):
        t = k * H
        angles = {"roll": math.radians(15.0) * math.sin(1.1 * t), "pitch": math.radians(4.0) * math.sin(0.8 * t)}
        inputs = {"ship.roll": angles["roll"], "ship.pitch": angles["pitch"]}
        derived.step(H, **inputs)
        ignored.step(H, **inputs)
        full = dict(inputs)
        for ax in ("roll", "pitch"):
            new_rate = 0.0 if prev[ax] is None else (angles[ax] - prev[ax]) / H
            accel = 0.0 if k < 2 else (new_rate - rate[ax]) / H
            full[f"ship.{ax}Rate"], full[f"ship.{ax}Accel"] = new_rate, accel
            prev[ax], rate[ax] = angles[ax], new_rate
        given.step(H, **full)
        a, b = derived.outputs(), given.outputs()
        for n in h.NORMALS + h.SIDES + ("helo.roll", "helo.pitch"):
            assert abs(a[n] - b[n]) <= 1e-9 * max(1.0, abs(b[n])), f"step {k}: {n} derived {a[n]} given {b[n]}"
        differs |= any(abs(a[n] - ignored.outputs()[n]) > 1e-6 for n in h.NORMALS)
    assert differs, "the rates made no difference to the loads: the comparison cannot detect a wrong derivation"


def test_thrust_above_weight_is_airborne_with_unloaded_wheels(new_slave):
    """rotor.thrust along the shaft beyond the weight lifts the helicopter: status airborne, no wheel load,
    every output finite."""
    s = new_slave().initialize()
    s.step(H, **{"rotor.thrust": 1.2 * h.WEIGHT_N})
    out = s.outputs()
    assert out["status"] == h.AIRBORNE, f"status {out['status']} with thrust 1.2 W"
    assert all(out[n] == 0.0 for n in h.NORMALS + h.SIDES + h.DRAGS), {n: out[n] for n in h.NORMALS}
    assert all(math.isfinite(v) for v in out.values())
    s.step(H, **{"rotor.thrust": 0.5 * h.WEIGHT_N})
    out = s.outputs()
    total = sum(out[n] for n in h.NORMALS)
    assert out["status"] == h.SECURE and abs(total - 0.5 * h.WEIGHT_N) <= 1.0, (out["status"], total)


def test_instances_stepped_in_parallel_threads_match_one_alone(new_slave):
    """ctypes releases the GIL during each FMI call, so these instances really step at the same time."""
    from concurrent.futures import ThreadPoolExecutor

    alone = run(new_slave().initialize(), 0, 40)
    slaves = [new_slave().initialize() for _ in range(4)]
    with ThreadPoolExecutor(max_workers=4) as pool:
        results = list(pool.map(lambda s: run(s, 0, 40), slaves))
    for i, r in enumerate(results):
        assert r == alone, f"instance {i} run in a thread diverged from one run alone"


def test_output_limits_switch(new_slave, oracle):
    """output.limits (tunable): false gives limit.valid false and limit.* 0 from the next step; true brings
    the limit angles back, equal to the command line's for the condition."""
    s = new_slave().initialize()
    s.step(H)
    assert s.get("limit.valid")
    on = (s.get("limit.slideRoll"), s.get("limit.liftoffRoll"))
    s.set("output.limits", False)
    s.step(H)
    assert not s.get("limit.valid") and s.get("limit.slideRoll") == 0.0 and s.get("limit.liftoffRoll") == 0.0
    h.assert_level_static(s.get, "fmpy FMU2Slave, output.limits false")
    s.set("output.limits", True)
    s.step(H)
    assert s.get("limit.valid") and (s.get("limit.slideRoll"), s.get("limit.liftoffRoll")) == on
    calm = oracle()
    assert abs(on[0] - calm.slide_roll) <= h.LIMIT_TOL_RAD and abs(on[1] - calm.liftoff_roll) <= h.LIMIT_TOL_RAD

"""FMI 3.0 events through fmpy (docs/FMU.md "FMI 3.0"): the dynamic mode's early return at the instant the
helicopter starts to slide, the Event Mode round trip, and the same ramp call by call with FMU3Slave, against
the FMI 2.0 FMU of the same build stepped finely.

The deck rolls starboard down at 1 deg/s on a wet deck (friction 0.3); the SH-2F starts to slide near 11.8 s
(tests/events.rs, MODEL.md section 9).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import helideck_fmu as h

FMI3 = h.REPO / "target" / "fmu" / "helideck-fmi3.fmu"
RATE = math.radians(1.0)
START = {"model.mode": 2, "deck.friction": 0.3}


@pytest.fixture(scope="module")
def fmi3_path() -> str:
    h.require_artefacts()
    assert FMI3.is_file(), f"{FMI3} is missing: run `cargo run --release -- package`"
    return str(FMI3)


def ramp_signal(stop: float) -> np.ndarray:
    t = np.array([0.0, stop])
    return np.array(list(zip(t, RATE * t, [RATE, RATE])),
                    dtype=[("time", float), ("ship.roll", float), ("ship.rollRate", float)])


def off_grid(times, grid: float) -> list[float]:
    return [float(x) for x in times if abs(x / grid - round(x / grid)) > 1e-6]


def fine_onset(fmu_path: str, unzipdir: str, until: float, grid: float = 0.1, h_fine: float = 1e-4) -> float:
    """The FMI 2.0 FMU stepped at `h_fine` with the roll a `grid`-s master holds (its value at the last grid
    point): the end of the first step whose slide.active is true."""
    from fmpy import read_model_description
    from fmpy.fmi2 import FMU2Slave

    md = read_model_description(fmu_path)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir, modelIdentifier=md.coSimulation.modelIdentifier,
                    instanceName="fine")
    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0)
    fmu.setInteger([vr["model.mode"]], [2])
    fmu.setReal([vr["deck.friction"]], [0.3])
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    k = 0
    try:
        while k * h_fine < until:
            t = k * h_fine
            held = math.floor(t / grid + 1e-9) * grid
            fmu.setReal([vr["ship.roll"], vr["ship.rollRate"]], [RATE * held, RATE])
            fmu.doStep(currentCommunicationPoint=t, communicationStepSize=(k + 1) * h_fine - t)
            k += 1
            if fmu.getBoolean([vr["slide.active"]])[0]:
                return k * h_fine
    finally:
        fmu.terminate()
        fmu.freeInstance()
    raise AssertionError(f"no slide within {until} s")


def test_simulate_fmu_with_early_return_stops_at_the_slide_onset(fmi3_path, fmu_path, unzipdir):
    from fmpy import simulate_fmu

    res = simulate_fmu(fmi3_path, stop_time=14.0, output_interval=0.1, start_values=START, input=ramp_signal(14.0),
                       early_return_allowed=True, output=["slide.active", "status", "ship.roll"])
    events = off_grid(res["time"], 0.1)
    assert len(events) == 1, f"one early return in 14 s (the slide onset), got {events}"
    onset = events[0]
    first = res["time"][np.argmax(res["slide.active"])]
    assert first == onset, f"slide.active first true at {first} s, the early return at {onset} s"
    assert res["status"][np.argmax(res["slide.active"])] == h.STATUS["sliding"]
    # before the onset every sample is not sliding; the sample at it is (reported once: one off-grid time)
    assert not res["slide.active"][res["time"] < onset].any()
    fine = fine_onset(fmu_path, unzipdir, 14.0)
    print(f"early return at {onset:.7f} s; the 1e-4-s FMI 2 run sees the slide at the end of ({fine - 1e-4:.4f}, {fine:.4f}] s")
    assert fine - 1e-4 - 1e-5 < onset <= fine + 1e-5


def test_simulate_fmu_with_event_mode_only_flags_the_event_at_the_step_end(fmi3_path):
    from fmpy import simulate_fmu

    res = simulate_fmu(fmi3_path, stop_time=14.0, output_interval=0.1, start_values=START, input=ramp_signal(14.0),
                       use_event_mode=True, output=["slide.active", "status"])
    assert off_grid(res["time"], 0.1) == [], "no early return when it is not allowed"
    # on the grid: the step holding the onset (the roll held at its start) ends at 11.9 or, when the first
    # slip stops again within it, at the next step that slides
    onset = res["time"][np.argmax(res["slide.active"])]
    assert res["slide.active"].any() and 11.8 < onset < 12.05, onset


def test_fmu3slave_call_by_call_returns_early_then_handles_the_event(fmi3_path, tmp_path):
    from fmpy import extract, read_model_description
    from fmpy.fmi3 import FMU3Slave

    md = read_model_description(fmi3_path)
    assert md.fmiVersion == "3.0"
    cs = md.coSimulation
    assert cs.mightReturnEarlyFromDoStep and cs.hasEventMode
    vr = {v.name: v.valueReference for v in md.modelVariables}
    fmu = FMU3Slave(guid=md.guid, unzipDirectory=extract(fmi3_path, unzipdir=str(tmp_path)),
                    modelIdentifier=cs.modelIdentifier, instanceName="ramp")
    fmu.instantiate(eventModeUsed=True, earlyReturnAllowed=True)
    fmu.setInt32([vr["model.mode"]], [2])
    fmu.setFloat64([vr["deck.friction"]], [0.3])
    fmu.enterInitializationMode(startTime=0.0)
    fmu.exitInitializationMode()
    # eventModeUsed: Initialization ends in Event Mode
    need, terminate, *_ = fmu.updateDiscreteStates()
    assert not need and not terminate
    fmu.enterStepMode()
    t, returns = 0.0, []
    while t < 14.0 - 1e-9:
        nxt = (math.floor(t / 0.1 + 1e-9) + 1) * 0.1
        fmu.setFloat64([vr["ship.roll"], vr["ship.rollRate"]], [RATE * t, RATE])
        event, terminate, early, last = fmu.doStep(currentCommunicationPoint=t, communicationStepSize=nxt - t)
        assert not terminate
        if early:
            assert t < last < nxt and event, (t, last, nxt, event)
            returns.append(last)
            t = last
        else:
            assert last == pytest.approx(nxt, abs=1e-12)
            t = nxt
        if event:
            fmu.enterEventMode()
            need, terminate, _, _, next_defined, _ = fmu.updateDiscreteStates()
            assert not need and not terminate and not next_defined
            fmu.enterStepMode()
            assert fmu.getBoolean([vr["slide.active"]])[0]
    assert len(returns) == 1 and 11.7 < returns[0] < 12.0, returns
    fmu.terminate()
    fmu.freeInstance()


def test_the_intermediate_update_callback_sees_every_internal_step_and_can_end_the_step(fmi3_path, tmp_path):
    """fmpy's FMU3Slave with an intermediateUpdate callback: called at the end of each of the 50 internal
    steps of a 0.1-s step (2 ms, the SH-2F's dynamic.stepSize), intermediateStepFinished and canReturnEarly
    true; asking for an early return at 0.0437 s into a step ends the step there."""
    from fmpy import extract, read_model_description
    from fmpy.fmi3 import FMU3Slave

    md = read_model_description(fmi3_path)
    assert md.coSimulation.providesIntermediateUpdate and md.coSimulation.canReturnEarlyAfterIntermediateUpdate
    vr = {v.name: v.valueReference for v in md.modelVariables}
    calls = []
    ask = {"at": None}

    def update(env, time, set_requested, get_allowed, step_finished, can_return_early, early_requested, early_time):
        calls.append((time, bool(step_finished), bool(can_return_early), bool(set_requested), bool(get_allowed)))
        if ask["at"] is not None and time >= ask["at"] - 0.03:
            early_requested[0] = True
            early_time[0] = ask["at"]
            ask["at"] = None

    fmu = FMU3Slave(guid=md.guid, unzipDirectory=extract(fmi3_path, unzipdir=str(tmp_path)),
                    modelIdentifier=md.coSimulation.modelIdentifier, instanceName="intermediate")
    fmu.instantiate(earlyReturnAllowed=True, intermediateUpdate=update)
    fmu.setInt32([vr["model.mode"]], [2])
    fmu.enterInitializationMode(startTime=0.0)
    fmu.exitInitializationMode()
    _, _, early, last = fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.1)
    assert not early and last == pytest.approx(0.1, abs=1e-15)
    assert len(calls) == 50, len(calls)
    assert [c[1:] for c in calls] == [(True, True, False, False)] * 50
    assert all(abs(c[0] - 0.002 * (k + 1)) < 1e-12 for k, c in enumerate(calls)), calls[:3]
    calls.clear()
    ask["at"] = 0.1437
    _, _, early, last = fmu.doStep(currentCommunicationPoint=0.1, communicationStepSize=0.1)
    assert early and last == pytest.approx(0.1437, abs=1e-12), (early, last)
    assert max(c[0] for c in calls) <= 0.1437 + 1e-12
    fmu.terminate()
    fmu.freeInstance()

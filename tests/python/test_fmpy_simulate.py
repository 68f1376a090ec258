"""fmpy 0.3.32, whole runs: `fmpy validate` and `simulate_fmu` with an input signal (a deck-roll ramp)."""

from __future__ import annotations

import math
import subprocess
import sys

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.validation import validate_fmu

import helideck_fmu as h

#: Ramp: 0 to 36 deg of starboard-down roll at 1 deg/s, one communication step per 0.02 deg. 36 deg is
#: past the worn-deck lift-off (about 30.5 deg), so both onsets fall inside it.
RAMP_RATE = math.radians(1.0)
RAMP_STEP = 0.02
RAMP_END = 36.0


def test_fmpy_validate_finds_no_problem(fmu_path):
    problems = validate_fmu(fmu_path)
    assert problems == [], "fmpy validate: " + "\n".join(problems)
    # The same through the command line users run (exit 1 on problems).
    run = subprocess.run([sys.executable, "-m", "fmpy.cli", "validate", fmu_path], capture_output=True, text=True)
    assert run.returncode == 0, f"`fmpy validate` exited {run.returncode}: {run.stdout}{run.stderr}"


def test_simulate_level_deck_static_loads(fmu_path):
    """No input signal: level, still deck, calm air. Checked at the start (Initialization Mode values) and
    after a second of 1/3-s steps (the DefaultExperiment step)."""
    res = simulate_fmu(fmu_path, fmi_type="CoSimulation", stop_time=1.0, output_interval=1.0 / 3.0,
                       output=list(h.REAL_OUTPUTS + h.BOOL_OUTPUTS + h.INT_OUTPUTS))
    assert len(res) == 4, f"expected rows at t = 0, 1/3, 2/3, 1; got times {res['time']}"
    for row in (res[0], res[-1]):
        h.assert_level_static(lambda n, row=row: row[n], f"fmpy simulate_fmu t={row['time']:.3f}")


def ramp_run(fmu_path, wind_speed_mps=0.0, wind_dir_rad=h.PORT_BEAM) -> h.Ramp:
    """Drives the roll ramp as an fmpy input signal; the wind as constant input signals."""
    stop = math.radians(RAMP_END) / RAMP_RATE
    t = np.array([0.0, stop])
    signal = np.array(list(zip(t, RAMP_RATE * t, [wind_speed_mps] * 2, [wind_dir_rad] * 2)),
                      dtype=[("time", np.double), ("ship.roll", np.double), ("wind.speed", np.double),
                             ("wind.direction", np.double)])
    out = ["ship.roll", *h.NORMALS, "slide.active", "liftoff.active", "status", "liftoff.wheel",
           "limit.slideRoll", "limit.liftoffRoll", "limit.valid"]
    res = simulate_fmu(fmu_path, fmi_type="CoSimulation", stop_time=stop, output_interval=RAMP_STEP,
                       input=signal, output=out)
    assert res["limit.valid"].all(), "limit.valid false with output.limits at its default (true)"
    res = res[1:]  # row 0 is the Initialization Mode sample (roll 0), before the first step
    return h.Ramp(
        roll=list(res["ship.roll"]), slide=list(res["slide.active"]), liftoff=list(res["liftoff.active"]),
        status=list(res["status"]), wheel=list(res["liftoff.wheel"]),
        normals=list(zip(*(res[n] for n in h.NORMALS))),
        limit_slide=list(res["limit.slideRoll"]), limit_liftoff=list(res["limit.liftoffRoll"]))


@pytest.fixture(scope="module")
def calm_onsets(fmu_path, oracle):
    ramp = ramp_run(fmu_path)
    # the recorded ship.roll is the input the step held: the ramp value at the step's start
    assert abs(ramp.roll[-1] - math.radians(RAMP_END) + RAMP_RATE * RAMP_STEP) < 1e-9
    return h.assert_ramp_physics(ramp, oracle(), "fmpy simulate_fmu, calm")


def test_simulate_roll_ramp_slides_before_liftoff_at_the_command_line_thresholds(calm_onsets):
    slide, liftoff = calm_onsets
    assert slide < liftoff


def test_simulate_port_beam_wind_lowers_the_slide_roll(fmu_path, oracle, calm_onsets):
    """30 kt from the port beam pushes the helicopter to starboard: starboard-down sliding comes earlier."""
    wind = 30 * h.KNOT
    slide, liftoff = h.assert_ramp_physics(ramp_run(fmu_path, wind, h.PORT_BEAM),
                                           oracle(wind_speed_mps=wind, wind_dir_rad=h.PORT_BEAM),
                                           "fmpy simulate_fmu, 30 kt port beam")
    assert slide < calm_onsets[0] - math.radians(0.5), (
        f"slide roll {math.degrees(slide):.3f} deg with 30 kt port-beam wind, "
        f"{math.degrees(calm_onsets[0]):.3f} deg calm")
    assert liftoff < calm_onsets[1], "port-beam wind should also bring starboard-down lift-off earlier"

"""The dynamic mode (model.mode = 2, MODEL.md section 9) in the three masters: fmpy (its FMU2Slave, call by
call), libcosim (libcosimpy, initial value + override manipulator) and ecos (ecospy, parameter set). Each
runs the same 90-s sea-state-6 record from `helideck motion` on a wet deck (friction 0.3) and must show
physics, not just run: the normal loads carry about the weight on average, slide.distance grows only while
a tyre slips, the c.g. velocity integrates to its displacement, and the three masters agree with each other.
"""

from __future__ import annotations

import csv
import math
import subprocess

import numpy as np
import pytest
from ecospy import EcosSimulation, EcosSimulationStructure
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
from libcosimpy.CosimManipulator import CosimManipulator
from libcosimpy.CosimObserver import CosimObserver
from libcosimpy.CosimSlave import CosimLocalSlave
from libcosimpy._internal import get_last_error_message

import helideck_fmu as h

DT = 0.1  # communication step, s (libcosim: 100,000,000 ns exactly)
DURATION = 90.0
FRICTION = 0.3
INPUTS = ("ship.roll", "ship.pitch", "ship.rollRate", "ship.pitchRate", "ship.rollAccel", "ship.pitchAccel",
          "ship.accelX", "ship.accelY", "ship.accelZ")
OUTPUTS = (*h.NORMALS, "helo.x", "helo.y", "helo.vx", "helo.vy", "slide.distance")
FLAGS = ("slide.active", "gear.right.slipping", "gear.left.slipping", "gear.tail.slipping")


@pytest.fixture(scope="module")
def record(tmp_path_factory):
    """Sea state 6, beam seas, seed 3, resampled at DT (inputs held over each step)."""
    path = tmp_path_factory.mktemp("dyn") / "ss6.csv"
    subprocess.run([str(h.BIN_PATH), "motion", "--sea-state", "6", "--duration", str(DURATION + 1), "--seed", "3",
                    "--out", str(path)], check=True, capture_output=True)
    with open(path, newline="") as f:
        rows = [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)]
    t = np.array([r["time"] for r in rows])
    steps = int(round(DURATION / DT))
    out = []
    for k in range(steps):
        tk = k * DT
        out.append({n: float(np.interp(tk, t, [r[n] for r in rows])) for n in INPUTS})
    return out


def check_physics(run: dict[str, list], who: str):
    w = h.WEIGHT_N
    normals = np.sum([run[n] for n in h.NORMALS], axis=0)
    assert abs(normals.mean() - w) < 0.05 * w, f"{who}: mean normal load {normals.mean():.0f} N, weight {w:.0f} N"
    dist = np.array(run["slide.distance"])
    slipping = np.any([run[n] for n in FLAGS], axis=0)
    grows = np.diff(dist) > 1e-4
    # slide.distance is the net distance from the start: it can only grow by more than a tenth of a mm over a
    # step in which some tyre slipped (at its end, or at its start: the flag is sampled at communication points)
    either = slipping[1:] | slipping[:-1]
    assert not np.any(grows & ~either), f"{who}: slide.distance grew on {np.sum(grows & ~either)} steps with no tyre slipping"
    assert dist[-1] > 0.05, f"{who}: a wet deck in sea state 6 slides the helicopter ({dist[-1]:.3f} m)"
    # the velocity integrates to the displacement (trapezoid over the samples), within 5 % of the path
    y = np.array(run["helo.y"])
    vy = np.array(run["helo.vy"])
    integrated = y[0] + np.concatenate([[0.0], np.cumsum(0.5 * DT * (vy[1:] + vy[:-1]))])
    path = np.sum(np.abs(np.diff(y)))
    assert np.max(np.abs(integrated - y)) < 0.05 * path + 1e-3, f"{who}: helo.vy does not integrate to helo.y"


def fmpy_run(model_description, unzipdir, record) -> dict[str, list]:
    from slave import Slave

    s = Slave(model_description, unzipdir, instance_name="dyn-fmpy",
              **{"model.mode": 2, "deck.friction": FRICTION})
    s.initialize(**record[0])
    run = {n: [] for n in OUTPUTS + FLAGS}
    for sample in record:
        s.step(DT, **sample)
        for n in OUTPUTS + FLAGS:
            run[n].append(s.get(n))
    s.free()
    return run


def libcosim_run(fmu_path, record) -> dict[str, list]:
    log_output_level(CosimLogLevel.WARNING)
    ex = CosimExecution.from_step_size(step_size=int(round(DT * 1e9)))
    idx = ex.add_local_slave(local_slave=CosimLocalSlave(fmu_path=fmu_path, instance_name="helo"))
    assert idx >= 0, get_last_error_message()
    obs = CosimObserver.create_last_value()
    ex.add_observer(observer=obs)
    man = CosimManipulator.create_override()
    ex.add_manipulator(manipulator=man)
    vars_ = {v.name.decode(): v for v in ex.slave_variables(idx)}
    vr = {n: v.reference for n, v in vars_.items()}
    assert ex.integer_initial_value(idx, vr["model.mode"], 2), get_last_error_message()
    assert ex.real_initial_value(idx, vr["deck.friction"], FRICTION), get_last_error_message()
    run = {n: [] for n in OUTPUTS + FLAGS}
    for sample in record:
        assert man.slave_real_values(idx, [vr[n] for n in INPUTS], [sample[n] for n in INPUTS])
        assert ex.step(step_count=1), get_last_error_message()
        reals = obs.last_real_values(idx, [vr[n] for n in OUTPUTS])
        bools = obs.last_boolean_values(idx, [vr[n] for n in FLAGS])
        for n, x in zip(OUTPUTS, reals):
            run[n].append(x)
        for n, x in zip(FLAGS, bools):
            run[n].append(bool(x))
    return run


def ecos_run(fmu_path, record) -> dict[str, list]:
    st = EcosSimulationStructure()
    st.add_model("helo", fmu_path)
    assert st.add_parameter_set("dyn", {"helo::model.mode": 2, "helo::deck.friction": FRICTION})
    sim = EcosSimulation(structure=st, step_size=DT)
    run = {n: [] for n in OUTPUTS + FLAGS}
    try:
        assert sim.init(parameter_set="dyn")
        assert sim.get_integer("helo::model.mode") == 2
        for sample in record:
            for n in INPUTS:
                sim.set_real(f"helo::{n}", sample[n])
            sim.step(1)
            for n in OUTPUTS:
                run[n].append(sim.get_real(f"helo::{n}"))
            for n in FLAGS:
                run[n].append(sim.get_bool(f"helo::{n}"))
    finally:
        sim.terminate()
        sim.free()
        st.free()
    return run


@pytest.fixture(scope="module")
def runs(fmu_path, model_description, unzipdir, record):
    return {
        "fmpy": fmpy_run(model_description, unzipdir, record),
        "libcosim": libcosim_run(fmu_path, record),
        "ecos": ecos_run(fmu_path, record),
    }


@pytest.mark.parametrize("master", ["fmpy", "libcosim", "ecos"])
def test_dynamic_mode_in_each_master_shows_physics(runs, master):
    check_physics(runs[master], master)


def test_the_three_masters_agree_on_the_dynamic_run(runs):
    """Inputs set before each step and held over it, outputs read after it: the masters may differ in when
    they read, never in what the FMU computes. The runs must agree to round-off."""
    ref = runs["fmpy"]
    for master in ("libcosim", "ecos"):
        for n in OUTPUTS:
            a, b = np.array(ref[n]), np.array(runs[master][n])
            scale = max(1.0, float(np.max(np.abs(a))))
            assert np.max(np.abs(a - b)) <= 1e-9 * scale, f"{master} {n}: differs from fmpy by {np.max(np.abs(a - b))}"
        for n in FLAGS:
            assert list(ref[n]) == list(runs[master][n]), f"{master} {n}"

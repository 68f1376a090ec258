"""`helideck simulate` and the FMU are two callers of one stepping core: on the same motion record the
command's CSV and the FMU driven call by call through fmpy must agree on every output, bit for bit, with
ship.differentiateAngles off and on (the angle history lives in the core, not in the FMU layer), in the
quasi-steady mode and in the dynamic mode (`simulate --mode dynamic` against model.mode = 2: the motion
carried from step to step must be the same, internal steps and all).

The record is a `helideck motion` sea-state-6 run with the wind as file columns (SI), so that no unit
conversion stands between the two. The FMU steps as the command does: inputs of sample k held over
fmi2DoStep(t_k, t_{k+1} - t_k), outputs read after the step.
"""

from __future__ import annotations

import csv
import math
import subprocess

import pytest

import helideck_fmu as h
from slave import Slave


def _run(args):
    run = subprocess.run([str(h.BIN_PATH), *args], capture_output=True, text=True, timeout=300,
                         stdin=subprocess.DEVNULL)
    assert run.returncode == 0, f"helideck {' '.join(args)} exited {run.returncode}: {run.stderr}"
    return run.stdout


def _read(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]


@pytest.fixture(scope="module")
def record(tmp_path_factory, fmu_path):
    """A 90-s sea-state-6 record, quartering seas, with a gusting wind column added (SI)."""
    d = tmp_path_factory.mktemp("simulate_equals_fmu")
    motion = d / "motion.csv"
    _run(["motion", "--sea-state", "6", "--duration", "90", "--heading-to-waves", "60", "--seed", "11",
          "--out", str(motion)])
    header, rows = _read(motion)
    header = header + ["wind.speed", "wind.direction"]
    for k, row in enumerate(rows):
        t = float(row[0])
        row += [repr(12.0 + 6.0 * math.sin(0.3 * t)), repr(1.2 + 0.2 * math.cos(0.1 * t + k % 3))]
    with open(motion, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header)
        w.writerows(rows)
    return motion, header, rows


@pytest.mark.parametrize("mode", [1, 2], ids=["quasi-steady", "dynamic"])
@pytest.mark.parametrize("differentiate", [False, True], ids=["given-rates", "differentiateAngles"])
def test_simulate_csv_equals_the_fmu_stepped_by_fmpy_bit_for_bit(record, model_description, unzipdir, tmp_path,
                                                                  differentiate, mode):
    motion, in_header, in_rows = record
    out = tmp_path / "run.csv"
    args = ["simulate", "--motion", str(motion), "--out", str(out), "--friction", "0.45"]
    if differentiate:
        args.append("--differentiate-angles")
    if mode == 2:
        args += ["--mode", "dynamic"]
    _run(args)
    header, rows = _read(out)
    outputs = [v for v in model_description.modelVariables if v.causality == "output"]
    assert header[0] == "time"
    assert header[1:1 + len(outputs)] == [v.name for v in outputs], "CSV columns: the FMU's outputs in order"
    assert len(rows) == len(in_rows)

    times = [float(r[0]) for r in in_rows]
    slave = Slave(model_description, unzipdir, **{"deck.friction": 0.45, "ship.differentiateAngles": differentiate,
                                                  "model.mode": mode})
    try:
        slave.fmu.setupExperiment(startTime=times[0])
        for k, v in slave._start.items():
            slave.set(k, v)
        slave.fmu.enterInitializationMode()
        slave.fmu.exitInitializationMode()
        mismatches = []
        slid = 0
        for k, row in enumerate(in_rows):
            for name, text in zip(in_header[1:], row[1:]):
                slave.set(name, float(text))
            hk = times[k + 1] - times[k] if k + 1 < len(times) else times[k] - times[k - 1]
            slave.fmu.doStep(currentCommunicationPoint=times[k], communicationStepSize=hk)
            got = rows[k]
            assert float(got[0]) == times[k]
            for i, v in enumerate(outputs, start=1):
                fmu_value = slave.get(v.name)
                csv_value = float(got[i]) if v.type == "Real" else int(got[i])
                if v.type == "Boolean":
                    fmu_value = int(fmu_value)
                if fmu_value != csv_value:
                    mismatches.append((times[k], v.name, csv_value, fmu_value))
            slid += int(got[header.index("slide.active")])
        assert not mismatches, f"{len(mismatches)} values differ, first: {mismatches[:5]}"
    finally:
        slave.free()
    # the record is not a trivial one: the loads move and the limit angles are computed
    loads = [float(r[header.index("gear.right.normalForce")]) for r in rows]
    assert max(loads) - min(loads) > 0.05 * h.WEIGHT_N, "the sea state moves the wheel loads"
    assert all(int(r[header.index("limit.valid")]) == 1 for r in rows)
    distance = [float(r[header.index("slide.distance")]) for r in rows]
    if mode == 2:
        # the dynamic run moves: the c.g. sways on the gear, a tyre slips partly, and slide.distance (the tyre
        # patches' travel) records that slip only: millimetres, while the c.g. sways by centimetres
        slips = sum(int(r[i]) for r in rows for i, n in enumerate(header) if n.endswith(".slipping"))
        sway = [float(r[header.index("helo.y")]) for r in rows]
        assert slips > 0 and 0.0 < max(distance) < 0.05, (max(distance), slips)
        assert max(sway) - min(sway) > 0.01, "the c.g. sways on the gear"
    else:
        assert max(distance) == 0.0
    if differentiate:
        # the derived rates differ from the record's analytic ones but follow them
        rate_col = header.index("ship.rollRate")
        given = [float(r[in_header.index("ship.rollRate")]) for r in in_rows]
        derived = [float(r[rate_col]) for r in rows]
        assert derived[0] == 0.0 and derived[5] != given[5]
        scale = max(abs(g) for g in given)
        assert max(abs(a - b) for a, b in zip(derived[2:], given[2:])) < 0.35 * scale

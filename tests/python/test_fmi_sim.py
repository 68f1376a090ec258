"""fmi-sim (crates.io, the pure-Rust FMI 2.0 / 3.0 simulator: an importer independent of this project's code)
runs all four FMUs from the command line: each FMI 3.0 FMU's outputs equal its FMI 2.0 twin's line for line,
fmi-sim's outputs equal fmpy's for the same inputs, and fmi-sim's early return in the dynamic mode falls where
fmpy's does.

tests/run_all.sh installs it (`cargo install --locked fmi-sim --version 0.7.0 --root target/tools/fmi-sim`,
with libclang-dev for its bindgen) and exports HELIDECK_FMI_SIM. Nothing here skips.
"""

from __future__ import annotations

import csv
import math
import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

import helideck_fmu as h

FMU = h.REPO / "target" / "fmu"
RATE = math.radians(1.0)


@pytest.fixture(scope="module")
def fmi_sim() -> str:
    path = Path(os.environ.get("HELIDECK_FMI_SIM", h.REPO / "target" / "tools" / "fmi-sim" / "bin" / "fmi-sim"))
    if not path.is_file():
        pytest.fail(f"{path} not found: cargo install --locked fmi-sim --version 0.7.0 --root target/tools/fmi-sim "
                    "(tests/run_all.sh does it; apt-get install libclang-dev first)", pytrace=False)
    for name in ("helideck", "helideck-fmi3", "shipmotion", "shipmotion-fmi3"):
        if not (FMU / f"{name}.fmu").is_file():
            pytest.fail(f"{FMU / name}.fmu is missing: run `cargo run --release -- package`", pytrace=False)
    return str(path)


def ramp_csv(tmp_path: Path, stop: float) -> Path:
    path = tmp_path / "ramp.csv"
    path.write_text(f"time,ship.roll,ship.rollRate\n0,0,{RATE!r}\n{stop},{RATE * stop!r},{RATE!r}\n")
    return path


def run(fmi_sim: str, fmu: str, out: Path, stop: float, inputs: Path | None = None, *extra: str) -> list[dict]:
    cmd = [fmi_sim, "--model", str(FMU / f"{fmu}.fmu")]
    if inputs is not None:
        cmd += ["-i", str(inputs)]
    cmd += ["-o", str(out), "co-simulation", "-s", "0", "-f", str(stop), "--output-interval", "0.1", "-n", "0", *extra]
    done = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    assert done.returncode == 0 and out.is_file(), f"{' '.join(cmd)}:\n{done.stderr[-3000:]}"
    with out.open() as f:
        return list(csv.DictReader(f))


def value(text: str) -> float:
    """A CSV cell as a number (fmi-sim writes Booleans as true / false)."""
    return {"true": 1.0, "false": 0.0}[text] if text in ("true", "false") else float(text)


def test_each_fmi3_fmu_gives_its_fmi2_twins_outputs_in_fmi_sim(fmi_sim, tmp_path):
    ramp = ramp_csv(tmp_path, 30.0)
    for model, inputs in (("helideck", ramp), ("shipmotion", None)):
        two = run(fmi_sim, model, tmp_path / f"{model}.csv", 30.0, inputs)
        three = run(fmi_sim, f"{model}-fmi3", tmp_path / f"{model}-fmi3.csv", 30.0, inputs)
        assert len(two) == 301 and two == three, f"{model}: fmi-sim's FMI 3.0 run against its FMI 2.0 run"
    # and the runs mean something: the ramp slides the helicopter, the ship moves
    helo = run(fmi_sim, "helideck-fmi3", tmp_path / "again.csv", 30.0, ramp)
    onset = next(float(r["time"]) for r in helo if r["slide.active"] == "true")
    assert 15.0 < onset < 25.0, onset
    ship = run(fmi_sim, "shipmotion-fmi3", tmp_path / "ship.csv", 30.0)
    assert max(abs(float(r["ship.roll"])) for r in ship) > math.radians(1.0)


def test_fmi_sim_and_fmpy_give_the_same_outputs(fmi_sim, tmp_path):
    from fmpy import simulate_fmu

    ramp = ramp_csv(tmp_path, 30.0)
    t = np.array([0.0, 30.0])
    signal = np.array(list(zip(t, RATE * t, [RATE, RATE])),
                      dtype=[("time", float), ("ship.roll", float), ("ship.rollRate", float)])
    for model, inputs, fmpy_input in (("helideck-fmi3", ramp, signal), ("shipmotion-fmi3", None, None)):
        sim = run(fmi_sim, model, tmp_path / f"{model}.csv", 30.0, inputs)
        names = [k for k in sim[0] if k != "time"]
        res = simulate_fmu(str(FMU / f"{model}.fmu"), stop_time=30.0, output_interval=0.1, input=fmpy_input,
                           output=names)
        assert len(res) == len(sim), model
        worst = 0.0
        for row, rec in zip(sim, res):
            assert float(row["time"]) == pytest.approx(rec["time"], abs=1e-12)
            for n in names:
                a, b = value(row[n]), float(rec[n])
                worst = max(worst, abs(a - b) / max(abs(a), abs(b), 1e-300) if a != b else 0.0)
        print(f"{model}: fmi-sim against fmpy, worst relative difference {worst:.3e} over {len(names)} outputs")
        assert worst <= 1e-12, (model, worst)


def test_fmi_sim_returns_early_at_the_slide_onset_where_fmpy_does(fmi_sim, tmp_path):
    from fmpy import simulate_fmu

    sim = run(fmi_sim, "helideck-fmi3", tmp_path / "events.csv", 14.0, ramp_csv(tmp_path, 14.0),
              "--init-values", "model.mode=2", "--init-values", "deck.friction=0.3", "--early-return-allowed")
    off = [float(r["time"]) for r in sim if abs(float(r["time"]) * 10 - round(float(r["time"]) * 10)) > 1e-6]
    assert len(off) == 1, off
    t = np.array([0.0, 14.0])
    signal = np.array(list(zip(t, RATE * t, [RATE, RATE])),
                      dtype=[("time", float), ("ship.roll", float), ("ship.rollRate", float)])
    res = simulate_fmu(str(FMU / "helideck-fmi3.fmu"), stop_time=14.0, output_interval=0.1, input=signal,
                       start_values={"model.mode": 2, "deck.friction": 0.3}, early_return_allowed=True,
                       output=["slide.active"])
    onset = res["time"][np.argmax(res["slide.active"])]
    print(f"fmi-sim early return at {off[0]!r} s, fmpy's at {onset!r} s")
    assert 11.85 < off[0] < 11.95 and abs(off[0] - onset) <= 1e-9

"""An FMU per aircraft under fmpy 0.3.32: `helideck package --aircraft FILE` for the shipped SH-60B and NH90
files (packaged once per session by the release binary), `fmpy validate` clean for each, and fmpy runs at a
few deck rolls checked against physics: the normal forces carry W cos(roll), the downhill main wheel carries
more, and lashed, the lashing tensions and tyre forces balance the weight (INTERFACE.md "Variables of an
aircraft file").
"""

from __future__ import annotations

import math
import subprocess
import tomllib

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.validation import validate_fmu

import helideck_fmu as h

AIRCRAFT = ("sh60b", "nh90")
G = 9.80665
ROLLS_DEG = (0.0, 6.0, 12.0)


@pytest.fixture(scope="session")
def aircraft_fmus(tmp_path_factory):
    """name -> path of the FMU `helideck package --aircraft src/models/helideck/data/<name>.toml` writes."""
    h.require_artefacts()
    out = tmp_path_factory.mktemp("aircraft_fmus")
    paths = {}
    for name in AIRCRAFT:
        path = out / f"{name}.fmu"
        cmd = [str(h.BIN_PATH), "package", "--aircraft", str(h.REPO / "src" / "models" / "helideck" / "data" / f"{name}.toml"),
               "--out", str(path)]
        run = subprocess.run(cmd, capture_output=True, text=True, timeout=120, stdin=subprocess.DEVNULL)
        assert run.returncode == 0, f"{' '.join(cmd)} exited {run.returncode}: {run.stderr}"
        paths[name] = str(path)
    return paths


def data(name: str) -> dict:
    with open(h.REPO / "src" / "models" / "helideck" / "data" / f"{name}.toml", "rb") as f:
        return tomllib.load(f)


def weight_n(fmu: str) -> float:
    md = read_model_description(fmu)
    mass = next(v for v in md.modelVariables if v.name == "aircraft.mass")
    return float(mass.start) * G


def run(fmu: str, roll_deg: float, **start) -> np.void:
    """One 1/3-s step at a held roll, limit search off; the row after the step."""
    res = simulate_fmu(fmu, fmi_type="CoSimulation", stop_time=1.0 / 3.0, output_interval=1.0 / 3.0,
                       start_values={"ship.roll": math.radians(roll_deg), "output.limits": False, **start},
                       output=[v.name for v in read_model_description(fmu).modelVariables
                               if v.causality == "output"])
    return res[-1]


@pytest.mark.parametrize("name", AIRCRAFT)
def test_fmpy_validate_finds_no_problem_in_the_fmu_of(name, aircraft_fmus):
    problems = validate_fmu(aircraft_fmus[name])
    assert problems == [], f"fmpy validate {name}: " + "\n".join(problems)


@pytest.mark.parametrize("name", AIRCRAFT)
def test_its_variables_are_named_after_the_file(name, aircraft_fmus):
    md = read_model_description(aircraft_fmus[name])
    names = {v.name for v in md.modelVariables}
    f = data(name)
    for g in f["gear"]:
        for field in ("normalForce", "sideForce", "dragForce", "slipping"):
            assert f"gear.{g['name']}.{field}" in names
    for lashing in f["lashing"]:
        assert f"lashing.{lashing['name']}.tension" in names
    assert {"securing.lashed", "securing.margin"} <= names
    assert len({v.valueReference for v in md.modelVariables}) == len(md.modelVariables)
    assert md.guid != read_model_description(str(h.FMU_PATH)).guid, "another aircraft file, another GUID"


@pytest.mark.parametrize("name", AIRCRAFT)
def test_normal_forces_carry_w_cos_roll_and_the_downhill_main_carries_more(name, aircraft_fmus):
    fmu = aircraft_fmus[name]
    w = weight_n(fmu)
    gears = [g["name"] for g in data(name)["gear"]]
    for roll in ROLLS_DEG:
        row = run(fmu, roll)
        total = sum(row[f"gear.{g}.normalForce"] for g in gears)
        want = w * math.cos(math.radians(roll))
        assert abs(total - want) <= 0.01 * want, f"{name} at {roll} deg: normal forces {total} N, W cos = {want} N"
        right, left = row["gear.right.normalForce"], row["gear.left.normalForce"]
        if roll == 0.0:
            assert abs(right - left) <= 1e-6 * w, f"{name}: level deck, right {right} N, left {left} N"
        else:
            assert right > left, f"{name} at {roll} deg (starboard down): right {right} N, left {left} N"
        for g in gears:
            assert bool(row[f"gear.{g}.slipping"]) == bool(row["slide.active"])
        assert row["securing.margin"] == 1.0, f"{name}: not lashed, securing.margin {row['securing.margin']}"
        assert all(row[f"lashing.{x['name']}.tension"] == 0.0 for x in data(name)["lashing"])


def lashing_pull(f: dict, row: np.void, tension: float, lashing: dict) -> np.ndarray:
    """The force of one lashing on the helicopter, H axes: T toward its deck point from where its fitting
    is now (the c.g. h above the deck origin, moved by helo.x/y/z and turned by helo.roll/pitch/yaw)."""
    h_cg = -f["gear"][0]["position"]["value"][2]
    a = np.array(lashing["aircraft_point"]["value"])
    r = np.array([row["helo.roll"], row["helo.pitch"], row["helo.yaw"]])
    u = np.array([row["helo.x"], row["helo.y"], row["helo.z"]])
    fitting = np.array([0.0, 0.0, h_cg]) + u + a + np.cross(r, a)
    d = np.array(lashing["deck_point"]["value"]) - fitting
    return tension * d / np.linalg.norm(d)


@pytest.mark.parametrize("name", AIRCRAFT)
def test_lashed_the_tensions_balance_the_weight_with_the_tyres(name, aircraft_fmus):
    fmu = aircraft_fmus[name]
    w = weight_n(fmu)
    f = data(name)
    gears = [g["name"] for g in f["gear"]]
    for roll in (0.0, 15.0):
        row = run(fmu, roll, **{"securing.lashed": True})
        t = {x["name"]: row[f"lashing.{x['name']}.tension"] for x in f["lashing"]}
        assert all(v >= 0.0 for v in t.values()), f"{name}: tension only, {t}"
        assert any(v > 0.0 for v in t.values()), f"{name}: lashed, a lashing pulls: {t}"
        # force balance in H axes (heading 0: deck axes): tyres + lashings + weight = 0 (calm, no deck motion)
        tyres = sum(np.array([row[f"gear.{g}.dragForce"], row[f"gear.{g}.sideForce"], row[f"gear.{g}.normalForce"]])
                    for g in gears)
        lashings = sum(lashing_pull(f, row, t[x["name"]], x) for x in f["lashing"])
        phi = math.radians(roll)
        weight = w * np.array([0.0, -math.sin(phi), -math.cos(phi)])
        residual = tyres + lashings + weight
        assert np.linalg.norm(residual) <= 0.01 * w, (
            f"{name} at {roll} deg lashed: tyres {tyres} + lashings {lashings} + weight {weight} = {residual} N")
        margin = row["securing.margin"]
        assert 0.0 < margin < 1.0, f"{name} at {roll} deg lashed: securing.margin {margin}"
        worst = max(t[x["name"]] / x["breaking_load"]["value"] for x in f["lashing"])
        assert abs(margin - (1.0 - worst)) <= 1e-9, f"{name}: securing.margin {margin}, 1 - max T/tb = {1 - worst}"
        if roll == 0.0:
            assert abs(t["fwd_port"] - t["fwd_stbd"]) <= 1e-6 * w and abs(t["aft_port"] - t["aft_stbd"]) <= 1e-6 * w
        else:
            # starboard side down: the helicopter leans on the port lashings, which hold it from sliding to starboard
            assert t["fwd_port"] + t["aft_port"] > t["fwd_stbd"] + t["aft_stbd"], f"{name}: {t}"

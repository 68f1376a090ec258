"""Shared helpers for the importer tests: where the artefacts are, the contract's reference figures,
the `helideck thresholds` oracle, and the physical checks every importer's run must pass.

Units: SI everywhere (the FMU's), degrees only where the command line prints them.
"""

from __future__ import annotations

import json
import math
import os
import subprocess
from dataclasses import dataclass
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]

#: Packaged FMU (INTERFACE.md: `helideck package` writes it). HELIDECK_FMU overrides, for a copy elsewhere.
FMU_PATH = Path(os.environ.get("HELIDECK_FMU", REPO / "target" / "fmu" / "helideck.fmu"))
#: Release command-line binary (`cargo build --release`). HELIDECK_BIN overrides.
BIN_PATH = Path(os.environ.get("HELIDECK_BIN", REPO / "target" / "release" / "helideck"))

#: Gross weight of the default SH-2F: 12,800 lbf = 56,937.24 N (MODEL.md section 6, reference analysis).
#: INTERFACE.md rounds the aircraft.mass default to 5,805.98 kg (56,937.21 N at g = 9.80665): the 1 N
#: tolerance of the force balance covers that rounding.
WEIGHT_N = 56937.24
#: Share of the weight on the tail wheel on a level deck, a / wb (MODEL.md section 6, reference data).
TAIL_SHARE = 0.2065
#: One knot in m/s (international nautical mile, 1852 m).
KNOT = 1852.0 / 3600.0
#: Port-beam wind: comes from 90 deg toward port (MODEL.md section 2).
PORT_BEAM = math.pi / 2
#: The FMU's limit.* against `helideck thresholds --side both` for the same condition: MODEL.md section 5
#: makes the limit angles independent of history (a seed may only speed up finding the 0.01-deg cell, then a
#: fixed bisection), so the seeded FMU and the unseeded command must agree to rounding, not to a cell.
LIMIT_TOL_RAD = 1e-9

#: The FMU's gear outputs, (right, left, tail) (INTERFACE.md).
WHEELS = ("right", "left", "tail")
NORMALS = tuple(f"gear.{w}.normalForce" for w in WHEELS)
SIDES = tuple(f"gear.{w}.sideForce" for w in WHEELS)
DRAGS = tuple(f"gear.{w}.dragForce" for w in WHEELS)
REAL_OUTPUTS = NORMALS + SIDES + DRAGS + (
    "helo.roll", "helo.pitch", "helo.yaw", "helo.x", "helo.y", "helo.z",
    "slide.margin", "liftoff.margin", "limit.slideRoll", "limit.liftoffRoll",
)
BOOL_OUTPUTS = ("slide.active", "liftoff.active", "limit.valid")
INT_OUTPUTS = ("liftoff.wheel", "status")

#: The model description the FMU ships (the one source of its variables).
MODEL_DESCRIPTION = REPO / "modelDescription" / "modelDescription.xml"


def codes(variable: str) -> dict[str, int]:
    """`name -> code` of a coded Integer variable (`status`, `model.mode`, `rotor.state`, `slide.criterion`),
    read from its description in modelDescription.xml, which lists them as "<code> <name>" items
    ("0 secure, 1 sliding, ..."). The rule, shared with tests/codes.rs (which holds the XML to the model's
    enums): drop every parenthesised part, split on commas and semicolons, and in each item take a number
    at its start or after ": ", and the words after it up to a colon.
    """
    import re
    import xml.etree.ElementTree as ET

    root = ET.parse(MODEL_DESCRIPTION).getroot()
    var = next(v for v in root.iter("ScalarVariable") if v.get("name") == variable)
    text, depth = "", 0
    for ch in var.get("description", ""):
        depth += ch == "("
        if depth == 0:
            text += ch
        depth -= ch == ")" and depth > 0
    found = {}
    for item in re.split(r"[,;]", text):
        m = re.match(r"^(?:.*?: )?(\d+) ([^:]+)", item.strip())
        if m:
            found[m.group(2).strip()] = int(m.group(1))
    assert found, f"{variable}: no codes in its description"
    return found


#: Status codes (the model's `Status`, through modelDescription.xml).
STATUS = codes("status")
SECURE, SLIDING, TIPPING, AIRBORNE = (STATUS[n] for n in ("secure", "sliding", "tipping", "airborne"))
TIPPED_OVER, OFF_DECK = STATUS["tipped over"], STATUS["off the deck"]
#: model.mode and rotor.state codes (the model's `ModeKind`, `RotorState`).
MODE = codes("model.mode")
ROTOR = codes("rotor.state")


def require_artefacts() -> None:
    """Fails (never skips) with what to run when the FMU or the binary is missing."""
    missing = [p for p in (FMU_PATH, BIN_PATH) if not p.is_file()]
    if missing:
        import pytest

        pytest.fail(
            "missing build artefact(s): " + ", ".join(str(p) for p in missing)
            + "; run `cargo build --release && cargo run --release -- package` (or `bash tests/run_all.sh`)",
            pytrace=False,
        )


# ---------------------------------------------------------------------------------------------
# The command-line oracle


@dataclass(frozen=True)
class Thresholds:
    """`helideck thresholds --json` for one condition, in radians (None: not reached within 60 deg)."""

    slide_roll: float | None
    liftoff_roll: float | None
    raw: dict


def thresholds(*, wind_speed_mps: float = 0.0, wind_dir_rad: float = PORT_BEAM, side: str = "both",
               friction: float | None = None) -> Thresholds:
    """Runs the release binary for the condition the FMU sees (level deck, no acceleration).

    `side="both"` gives the signed angle of smaller magnitude, which is what the FMU's limit.* report.
    """
    cmd = [str(BIN_PATH), "thresholds", "--json", "--side", side,
           "--wind-speed-kt", repr(wind_speed_mps / KNOT), "--wind-dir-deg", repr(math.degrees(wind_dir_rad))]
    if friction is not None:
        cmd += ["--friction", repr(friction)]
    run = subprocess.run(cmd, capture_output=True, text=True, timeout=120, stdin=subprocess.DEVNULL)
    assert run.returncode == 0, f"{' '.join(cmd)} exited {run.returncode}: {run.stderr}"
    data = json.loads(run.stdout)

    def roll(key):
        point = data.get(key)
        return None if point is None else math.radians(point["ship_roll_deg"])

    return Thresholds(roll("slide"), roll("liftoff"), data)


# ---------------------------------------------------------------------------------------------
# Physical checks, shared by every importer


def assert_level_static(get, who: str) -> None:
    """Level, still deck in calm air, default parameters: `get(name)` reads one output.

    Left = right by symmetry; the tail carries a/wb of the weight; the normal forces add up to the weight
    (no wind, so no rotor lift); no side or drag force; secure, full margins.
    """
    right, left, tail = (get(n) for n in NORMALS)
    total = right + left + tail
    assert abs(total - WEIGHT_N) <= 1.0, f"{who}: normal forces sum to {total} N, weight is {WEIGHT_N} N"
    assert abs(left - right) <= 1e-6 * WEIGHT_N, f"{who}: left {left} N != right {right} N on a level deck"
    assert abs(tail / total - TAIL_SHARE) <= 5e-4, f"{who}: tail share {tail / total:.5f}, expected {TAIL_SHARE}"
    for n in SIDES + DRAGS:
        assert abs(get(n)) <= 1e-6 * WEIGHT_N, f"{who}: {n} = {get(n)} N on a level calm deck"
    assert abs(get("slide.margin") - 1.0) <= 1e-9, f"{who}: slide.margin {get('slide.margin')} != 1"
    assert abs(get("liftoff.margin") - 1.0) <= 1e-9, f"{who}: liftoff.margin {get('liftoff.margin')} != 1"
    assert not get("slide.active") and not get("liftoff.active"), f"{who}: active criterion on a level deck"
    assert get("status") == SECURE, f"{who}: status {get('status')} on a level deck"


@dataclass
class Ramp:
    """One row per communication step of a roll ramp: the ship.roll held over the step and the outputs
    after it (the equilibrium for that roll)."""

    roll: list
    slide: list
    liftoff: list
    status: list
    wheel: list
    normals: list  # (right, left, tail) per row
    limit_slide: list
    limit_liftoff: list


def first(flags) -> int | None:
    return next((i for i, f in enumerate(flags) if f), None)


def assert_ramp_physics(r: Ramp, oracle: Thresholds, who: str) -> tuple[float, float]:
    """A starboard-down roll ramp (worn deck): sliding starts before lift-off, each where the command line
    says (within one ramp increment), the limit outputs agree with the command line and do not depend on
    the present roll, the loads shift to the right wheel and the left wheel is the one that lifts.

    Returns (roll at first slide, roll at first lift-off), rad.
    """
    assert len(r.roll) > 10, f"{who}: ramp has {len(r.roll)} rows"
    assert all(b > a for a, b in zip(r.roll, r.roll[1:])), f"{who}: ship.roll read back is not increasing"
    i_s, i_l = first(r.slide), first(r.liftoff)
    assert i_s is not None, f"{who}: never slid up to roll {math.degrees(r.roll[-1]):.2f} deg"
    assert i_l is not None, f"{who}: no wheel lifted up to roll {math.degrees(r.roll[-1]):.2f} deg"
    assert i_s > 0 and i_l > 0, f"{who}: criterion already met at the first row"
    assert i_s < i_l, (f"{who}: lift-off at {math.degrees(r.roll[i_l]):.3f} deg came before sliding at "
                       f"{math.degrees(r.roll[i_s]):.3f} deg")
    assert oracle.slide_roll is not None and oracle.liftoff_roll is not None, f"{who}: oracle {oracle.raw}"
    eps = 1e-7  # rad: the command's root is interpolated inside a 0.0025-deg interval; the ramp step is 0.02 deg
    for name, i, thr in (("slide", i_s, oracle.slide_roll), ("lift-off", i_l, oracle.liftoff_roll)):
        lo, hi = r.roll[i - 1], r.roll[i]
        assert lo - eps < thr <= hi + eps, (
            f"{who}: {name} began between {math.degrees(lo):.4f} and {math.degrees(hi):.4f} deg; "
            f"`helideck thresholds` says {math.degrees(thr):.4f} deg")
    # Limit angles: with every other input held the answer is one number, whatever the present roll.
    for name, series, thr in (("limit.slideRoll", r.limit_slide, oracle.slide_roll),
                              ("limit.liftoffRoll", r.limit_liftoff, oracle.liftoff_roll)):
        spread = max(series) - min(series)
        assert spread <= 1e-9, f"{who}: {name} varies by {math.degrees(spread):.2e} deg along the ramp"
        assert abs(series[0] - thr) <= LIMIT_TOL_RAD, (
            f"{who}: {name} = {math.degrees(series[0]):.4f} deg, `helideck thresholds` "
            f"{math.degrees(thr):.4f} deg")
    # Criteria stay met once met on a monotonic ramp; the status follows (sliding, then tipping).
    assert all(r.slide[i_s:]), f"{who}: slide.active dropped again after onset"
    assert all(r.liftoff[i_l:]), f"{who}: liftoff.active dropped again after onset"
    assert all(s == SECURE for s in r.status[:i_s]), f"{who}: status before sliding {set(r.status[:i_s])}"
    assert all(s == SLIDING for s in r.status[i_s:i_l]), f"{who}: status while sliding {set(r.status[i_s:i_l])}"
    assert all(s == TIPPING for s in r.status[i_l:]), f"{who}: status after lift-off {set(r.status[i_l:])}"
    assert all(w == 0 for w in r.wheel[:i_l]) and r.wheel[i_l] == 2, (
        f"{who}: liftoff.wheel {r.wheel[i_l]} at onset, expected 2 (left: starboard side down)")
    # Starboard side down: the load moves from the left wheel to the right one until the left one lifts
    # (the right load itself need not rise in wind: rotor lift grows with roll and unloads both).
    shift = [n[0] - n[1] for n in r.normals[:i_l]]
    lefts = [n[1] for n in r.normals[:i_l]]
    assert all(b > a for a, b in zip(shift, shift[1:])), f"{who}: right-minus-left load not rising with roll"
    assert all(b < a for a, b in zip(lefts, lefts[1:])), f"{who}: left wheel load not falling with roll"
    assert all(n[1] == 0.0 for n in r.normals[i_l:]), f"{who}: lifted left wheel reports a load"
    for row in r.normals:
        assert all(math.isfinite(x) and x >= 0.0 for x in row), f"{who}: wheel loads {row}"
    return r.roll[i_s], r.roll[i_l]

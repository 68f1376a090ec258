"""The FMI 3.0 FMUs through their C ABI (tests/wine/harness3.c), on linux64 natively and on win64 under wine:
the quasi-steady run equals the FMI 2.0 harness's run of the same build line for line (the two faces of one
core), the win64 DLL gives the linux64 outputs, the early returns of the dynamic mode are the same on both,
and FMI 3.0's own misuse rows answer fmi3Error (or NULL) with a logged reason.

Needs what `bash build/win64.sh` makes (target/fmu/helideck-fmi3.fmu and shipmotion-fmi3.fmu with
binaries/x86_64-windows) and the apt packages of tests/run_all.sh. Nothing here skips.
"""

from __future__ import annotations

import math
import re
import subprocess
import zipfile
from pathlib import Path

import pytest

import helideck_fmu as h
from test_win64 import REL_TOL, WINE_DIR, need, parsed, wine_binary, wine_env, z_path

FMU3 = h.REPO / "target" / "fmu" / "helideck-fmi3.fmu"
SHIP3 = h.REPO / "target" / "fmu" / "shipmotion-fmi3.fmu"


def token(fmu: Path) -> str:
    xml = zipfile.ZipFile(fmu).read("modelDescription.xml").decode()
    return re.search(r'instantiationToken="([^"]+)"', xml).group(1)


def unzip(fmu: Path, work: Path, identifier: str, mingw: str) -> Path:
    names = set(zipfile.ZipFile(fmu).namelist())
    for binary in (f"binaries/x86_64-linux/{identifier}.so", f"binaries/x86_64-windows/{identifier}.dll"):
        if binary not in names:
            pytest.fail(f"{fmu} has no {binary}: run `cargo run --release -- package` and `bash build/win64.sh`",
                        pytrace=False)
    unzipped = work / f"{identifier} fmi3"  # a space in the path
    zipfile.ZipFile(fmu).extractall(unzipped)
    dll_dir = unzipped / "binaries" / "x86_64-windows"
    subprocess.run([mingw, "-shared", "-O1", "-Wall", "-Werror", "-o", str(dll_dir / "bcryptprimitives.dll"),
                    str(WINE_DIR / "bcryptprimitives.c"), "-ladvapi32"], check=True)
    return unzipped


@pytest.fixture(scope="module")
def built(tmp_path_factory) -> dict:
    h.require_artefacts()
    work = tmp_path_factory.mktemp("fmi3")
    gcc = need("gcc", "gcc")
    mingw = need("x86_64-w64-mingw32-gcc", "gcc-mingw-w64-x86-64")
    for source, exe in (("harness3.c", "harness3"), ("harness.c", "harness")):
        subprocess.run([gcc, "-O1", "-Wall", "-Wextra", "-Werror", "-o", str(work / exe), str(WINE_DIR / source),
                        "-ldl"], check=True)
    subprocess.run([mingw, "-O1", "-Wall", "-Wextra", "-Werror", "-o", str(work / "harness3.exe"),
                    str(WINE_DIR / "harness3.c")], check=True)
    return {"work": work, "helideck": unzip(FMU3, work, "helideck", mingw),
            "shipmotion": unzip(SHIP3, work, "shipmotion", mingw)}


def linux(built, model: str, mode: str) -> list[list[str]]:
    u = built[model]
    so = u / "binaries" / "x86_64-linux" / f"{model}.so"
    run = subprocess.run([str(built["work"] / "harness3"), str(so), str(u / "resources") + "/",
                          token(FMU3 if model == "helideck" else SHIP3), mode],
                         capture_output=True, text=True, timeout=300)
    assert run.returncode == 0, run.stderr[-3000:]
    return parsed(run.stdout)


def wine(built, model: str, mode: str) -> list[list[str]]:
    u = built[model]
    dll = z_path(u / "binaries" / "x86_64-windows" / f"{model}.dll")
    run = subprocess.run([wine_binary(), str(built["work"] / "harness3.exe"), dll, z_path(u / "resources") + "\\",
                          token(FMU3 if model == "helideck" else SHIP3), mode],
                         capture_output=True, text=True, timeout=600, env=wine_env())
    assert run.returncode == 0, run.stderr[-3000:]
    return parsed(run.stdout)


def fmi2_run(built, mode: str) -> list[list[str]]:
    """harness.c's run of the FMI 2.0 face of the same binary (the FMI 3.0 FMU's .so)."""
    u = built["helideck"]
    so = u / "binaries" / "x86_64-linux" / "helideck.so"
    guid = re.search(r'guid="([^"]+)"', zipfile.ZipFile(h.FMU_PATH).read("modelDescription.xml").decode()).group(1)
    # the FMI 2.0 face reads the same resources folder, as a URI
    run = subprocess.run([str(built["work"] / "harness"), str(so), (u / "resources").resolve().as_uri(), guid, mode],
                         capture_output=True, text=True, timeout=300)
    assert run.returncode == 0, run.stderr[-3000:]
    return parsed(run.stdout)


def worst_relative(a: list[list[str]], b: list[list[str]]) -> float:
    assert [r[0] for r in a] == [r[0] for r in b]
    worst = 0.0
    for ra, rb in zip(a, b):
        assert len(ra) == len(rb), (ra, rb)
        for x, y in zip(ra[1:], rb[1:]):
            if any(c in x + y for c in ".e"):
                fx, fy = float(x), float(y)
                assert math.isfinite(fx) and math.isfinite(fy), (ra, rb)
                if fx != fy:
                    worst = max(worst, abs(fx - fy) / max(abs(fx), abs(fy)))
            else:
                assert x == y, (ra, rb)
    return worst


def test_the_fmi3_face_gives_the_fmi2_faces_outputs_bit_for_bit(built):
    three, two = linux(built, "helideck", "run"), fmi2_run(built, "run")
    assert three[-1] == ["done"] and len([r for r in three if r[0] == "ramp"]) == 400
    assert three == two, "the quasi-steady run through fmi3DoStep against fmi2DoStep, line for line"


def test_the_fmi3_dll_under_wine_gives_the_linux64_outputs(built):
    a, b = linux(built, "helideck", "run"), wine(built, "helideck", "run")
    assert worst_relative(a, b) <= REL_TOL


def test_the_early_returns_are_the_same_on_both_platforms_and_fall_at_the_slide_onset(built):
    a, b = linux(built, "helideck", "events"), wine(built, "helideck", "events")
    early_a = [r for r in a if r[0] == "early"]
    early_b = [r for r in b if r[0] == "early"]
    assert len(early_a) == len(early_b) >= 1, (early_a, early_b)
    onset = float(early_a[0][1])
    # the 1 deg/s ramp on a wet deck, the roll held at its value at each step's start, starts to slide at
    # 11.9034 s (test_fmi3_events.py's fmpy run and its 1e-4-s FMI 2.0 reference); status 1, slide.active
    assert 11.85 < onset < 11.95 and early_a[0][2:] == ["1", "1", "0"], early_a[0]
    assert abs(onset * 10 - round(onset * 10)) > 1e-6, "an early return inside a step, not at a grid point"
    for ra, rb in zip(early_a, early_b):
        assert abs(float(ra[1]) - float(rb[1])) <= 1e-9 * float(ra[1]) and ra[2:] == rb[2:]
    assert worst_relative(a, b) <= REL_TOL


def test_the_shipmotion_fmi3_fmu_gives_its_fmi2_records(built):
    a, b = linux(built, "shipmotion", "ship-run"), wine(built, "shipmotion", "ship-run")
    assert a[-1] == ["done"] and len([r for r in a if r[0] == "ship"]) == 600
    assert worst_relative(a, b) <= REL_TOL


#: FMI 3.0's own misuse rows: -1 = the instantiation function gave NULL; 3 = fmi3Error.
MISUSE = {
    "model_exchange": (-1, "Model Exchange"),
    "scheduled_execution": (-1, "Scheduled Execution"),
    "wrong_token": (-1, "instantiationToken"),
    "step_before_initialization": (3, "fmi3DoStep"),
    "float32_get": (3, "Float64"),
    "array_length": (3, "nValues"),
    "event_mode_not_used": (3, "eventModeUsed"),
    "null_out_pointer": (3, "NULL"),
}


@pytest.mark.parametrize("platform", ["linux64", "win64"])
def test_the_fmi3_misuse_rows_are_refused_with_a_reason(built, platform):
    out = (linux if platform == "linux64" else wine)(built, "helideck", "misuse")
    rows = {r[1]: (int(r[2]), " ".join(r[3:])) for r in out if r[0] == "misuse"}
    assert set(rows) == set(MISUSE)
    for name, (status, words) in MISUSE.items():
        got, message = rows[name]
        assert got == status, (name, got, message)
        assert words.lower() in message.lower(), (name, message)

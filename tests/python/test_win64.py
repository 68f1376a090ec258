"""The two-platform FMU (binaries/linux64 and binaries/win64), and its win64 binary under wine.

Needs what `bash build/win64.sh` makes (target/fmu/helideck.fmu with binaries/win64/helideck.dll) and the
apt packages of tests/run_all.sh (gcc-mingw-w64-x86-64, wine64, binutils). Nothing here skips: a missing
piece fails with the command that provides it.

The same C harness (tests/wine/harness.c) drives the linux64 .so natively (dlopen) and the win64 DLL under
wine (LoadLibraryEx with LOAD_WITH_ALTERED_SEARCH_PATH from a Z:\\ path, a file:///Z:/ resource URI) through
one call sequence; every output of every step must agree to 1e-9 relative. The test-only
bcryptprimitives.dll shim (tests/wine/bcryptprimitives.c) is put beside the DLL in an unzipped copy, never
in the FMU.
"""

from __future__ import annotations

import math
import os
import re
import shutil
import subprocess
import zipfile
from pathlib import Path

import pytest

import helideck_fmu as h

WINE_DIR = h.REPO / "tests" / "wine"
#: Relative tolerance of linux64 against win64 (the issue's figure: the two differ by libm at most).
REL_TOL = 1e-9
#: Where the measured figures are written (the run_all log and docs/GUIDE.md's Platforms section quote them).
REPORT = h.REPO / "target" / "win64" / "wine_report.txt"
#: DLLs that every Windows 10 or newer has (system DLLs and the api-ms-win-* API sets); a mingw runtime
#: DLL (libgcc_s_seh-1.dll, libwinpthread-1.dll, libstdc++-6.dll) would have to be shipped beside ours.
SYSTEM_DLLS = {"kernel32.dll", "ntdll.dll", "advapi32.dll", "bcryptprimitives.dll", "msvcrt.dll",
               "ucrtbase.dll", "ws2_32.dll", "userenv.dll", "bcrypt.dll", "user32.dll", "shell32.dll",
               "ole32.dll", "oleaut32.dll", "secur32.dll", "crypt32.dll"}


def need(tool: str, package: str) -> str:
    path = shutil.which(tool)
    if path is None:
        pytest.fail(f"{tool} not found: apt-get install {package} (tests/run_all.sh installs it)", pytrace=False)
    return path


def wine_binary() -> str:
    for candidate in ("wine64", "/usr/lib/wine/wine64", "wine"):
        path = shutil.which(candidate)
        if path:
            return path
    pytest.fail("wine64 not found: apt-get install wine64 (tests/run_all.sh installs it)", pytrace=False)


def wine_env() -> dict:
    env = dict(os.environ)
    env.pop("DISPLAY", None)
    env.update(
        # its own prefix under target/, kept between runs (creating one takes a while)
        WINEPREFIX=str(h.REPO / "target" / "wine-prefix"),
        WINEDEBUG="-all",
        # no Mono or Gecko installer prompts: the harness needs neither
        WINEDLLOVERRIDES="mscoree,mshtml=",
        WINEARCH="win64",
    )
    return env


def z_path(p: Path) -> str:
    """The Windows path wine gives a Linux path: drive Z: is the Linux root."""
    return "Z:" + str(p.resolve()).replace("/", "\\")


@pytest.fixture(scope="module")
def fmu2() -> Path:
    h.require_artefacts()
    names = set(zipfile.ZipFile(h.FMU_PATH).namelist())
    if "binaries/win64/helideck.dll" not in names:
        pytest.fail(f"{h.FMU_PATH} has no binaries/win64/helideck.dll: run `bash build/win64.sh`", pytrace=False)
    return h.FMU_PATH


@pytest.fixture(scope="module")
def guid(fmu2) -> str:
    xml = zipfile.ZipFile(fmu2).read("modelDescription.xml").decode()
    return re.search(r'guid="([^"]+)"', xml).group(1)


@pytest.fixture(scope="module")
def built(fmu2, tmp_path_factory) -> dict:
    """The FMU unzipped (with the shim beside the DLL) and both harnesses built."""
    work = tmp_path_factory.mktemp("win64")
    unzipped = work / "helideck fmu"  # a space, so that the URI carries a percent escape
    zipfile.ZipFile(fmu2).extractall(unzipped)
    gcc = need("gcc", "gcc")
    mingw = need("x86_64-w64-mingw32-gcc", "gcc-mingw-w64-x86-64")
    harness = WINE_DIR / "harness.c"
    subprocess.run([gcc, "-O1", "-Wall", "-Wextra", "-Werror", "-o", str(work / "harness"), str(harness), "-ldl"],
                   check=True)
    subprocess.run([mingw, "-O1", "-Wall", "-Wextra", "-Werror", "-o", str(work / "harness.exe"), str(harness)],
                   check=True)
    dll_dir = unzipped / "binaries" / "win64"
    subprocess.run([mingw, "-shared", "-O1", "-Wall", "-Werror", "-o", str(dll_dir / "bcryptprimitives.dll"),
                    str(WINE_DIR / "bcryptprimitives.c"), "-ladvapi32"], check=True)
    return {"work": work, "unzipped": unzipped}


def run_linux(built, guid, mode) -> subprocess.CompletedProcess:
    so = built["unzipped"] / "binaries" / "linux64" / "helideck.so"
    uri = (built["unzipped"] / "resources").resolve().as_uri()
    return subprocess.run([str(built["work"] / "harness"), str(so), uri, guid, mode],
                          capture_output=True, text=True, timeout=300)


def run_wine(built, guid, mode) -> subprocess.CompletedProcess:
    dll = z_path(built["unzipped"] / "binaries" / "win64" / "helideck.dll")
    uri = "file:///" + z_path(built["unzipped"] / "resources").replace("\\", "/").replace(" ", "%20")
    return subprocess.run([wine_binary(), str(built["work"] / "harness.exe"), dll, uri, guid, mode],
                          capture_output=True, text=True, timeout=600, env=wine_env())


def parsed(out: str) -> list[list[str]]:
    return [line.split() for line in out.splitlines() if line.strip()]


def worst_of_column_scale(a: list[list[str]], b: list[list[str]], columns: range) -> float:
    """The largest |linux - win| over the rows of two harness outputs, each relative to its column's
    largest magnitude over the run (values that are 1e-17 noise about zero are not relative errors);
    every value must be finite."""
    rows = [(ra, rb) for ra, rb in zip(a, b) if len(ra) > max(columns)]
    scale = {k: max(abs(float(ra[k])) for ra, _ in rows) for k in columns}
    worst = 0.0
    for ra, rb in rows:
        for k in columns:
            x, y = float(ra[k]), float(rb[k])
            assert math.isfinite(x) and math.isfinite(y), (ra, rb)
            if scale[k] > 0:
                worst = max(worst, abs(x - y) / scale[k])
    return worst


def test_the_harness_value_references_are_the_model_descriptions(fmu2):
    """tests/wine/harness.c names its value references by number: they must be modelDescription.xml's."""
    from fmpy import read_model_description

    vr = {v.name: v.valueReference for v in read_model_description(str(fmu2)).modelVariables}
    src = (WINE_DIR / "harness.c").read_text()
    array = lambda name: [int(x) for x in re.search(name + r"\[\] = \{([^}]*)\}", src).group(1).split(",")]  # noqa: E731
    assert array("REAL_OUT") == [vr[n] for n in h.REAL_OUTPUTS]
    assert array("BOOL_OUT") == [vr[n] for n in h.BOOL_OUTPUTS]
    assert array("INT_OUT") == [vr[n] for n in h.INT_OUTPUTS]
    enum = dict(re.findall(r"(\w+) = (\d+)", re.search(r"enum \{ ROLL[^}]*\}", src).group(0)))
    names = {"ROLL": "ship.roll", "ROLL_RATE": "ship.rollRate", "WIND_SPEED": "wind.speed",
             "WIND_DIRECTION": "wind.direction", "FRICTION": "deck.friction", "ROTOR_STATE": "rotor.state",
             "MODEL_MODE": "model.mode"}
    assert {k: int(v) for k, v in enum.items()} == {k: vr[n] for k, n in names.items()}
    assert array("DYN_OUT") == [vr[n] for n in ("helo.vx", "helo.vy", "helo.vz", "slide.distance")]


def test_the_fmu_ships_both_platforms_and_passes_fmpy_validate(fmu2):
    from fmpy.validation import validate_fmu

    names = set(zipfile.ZipFile(fmu2).namelist())
    assert {"binaries/linux64/helideck.so", "binaries/win64/helideck.dll"} <= names, sorted(names)
    assert not any("bcryptprimitives" in n for n in names), "the wine shim must never be in the FMU"
    html = zipfile.ZipFile(fmu2).read("documentation/index.html").decode()
    assert "<code>binaries/linux64</code>" in html and "<code>binaries/win64</code>" in html
    problems = validate_fmu(str(fmu2))
    assert problems == [], problems
    from fmpy import read_model_description

    assert read_model_description(str(fmu2)).coSimulation.modelIdentifier == "helideck"


def test_package_without_win64_ships_linux64_and_says_how_to_add_win64(tmp_path):
    h.require_artefacts()
    out = tmp_path / "linux64-only.fmu"
    r = subprocess.run([str(h.BIN_PATH), "package", "--out", str(out)], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert "build/win64.sh" in r.stdout, r.stdout
    names = zipfile.ZipFile(out).namelist()
    assert "binaries/linux64/helideck.so" in names and not any(n.startswith("binaries/win64") for n in names)


def test_package_refuses_a_win64_file_that_is_not_a_windows_x86_64_dll(tmp_path):
    h.require_artefacts()
    so = h.BIN_PATH.parent / "libhelideck_fmu.so"
    out = tmp_path / "refused.fmu"
    r = subprocess.run([str(h.BIN_PATH), "package", "--win64", str(so), "--out", str(out)],
                       capture_output=True, text=True)
    assert r.returncode == 2, (r.returncode, r.stderr)
    assert f"--win64 {so}" in r.stderr and "not a Windows PE file" in r.stderr, r.stderr
    assert not out.exists()
    missing = tmp_path / "no such.dll"
    r = subprocess.run([str(h.BIN_PATH), "package", "--win64", str(missing), "--out", str(out)],
                       capture_output=True, text=True)
    assert r.returncode == 2 and str(missing) in r.stderr, r.stderr


def test_the_dll_imports_system_dlls_only(fmu2, tmp_path):
    objdump = need("objdump", "binutils")
    dll = tmp_path / "helideck.dll"
    dll.write_bytes(zipfile.ZipFile(fmu2).read("binaries/win64/helideck.dll"))
    dump = subprocess.run([objdump, "-p", str(dll)], capture_output=True, text=True, check=True).stdout
    assert "pei-x86-64" in dump, dump[:400]
    imports = sorted({m.lower() for m in re.findall(r"DLL Name: (\S+)", dump)})
    foreign = [d for d in imports if d not in SYSTEM_DLLS and not d.startswith("api-ms-win-")]
    assert imports and foreign == [], f"imports {imports}: not system DLLs: {foreign}"
    exports = set(re.findall(r"\]\s+(fmi2\w+)", dump))
    assert len(exports) == 34, sorted(exports)
    REPORT.parent.mkdir(parents=True, exist_ok=True)
    with REPORT.open("a") as f:
        f.write(f"helideck.dll: {dll.stat().st_size} bytes; imports {', '.join(imports)}\n")


def test_the_win64_binary_under_wine_gives_the_linux64_outputs(built, guid):
    linux = run_linux(built, guid, "run")
    assert linux.returncode == 0, linux.stderr[-2000:]
    wine = run_wine(built, guid, "run")
    assert wine.returncode == 0, wine.stderr[-3000:]
    # the DLL resolved the Windows URI to a Windows path
    assert re.search(r"from Z:\\.*helideck fmu\\resources\\sh2f\.toml", wine.stderr), wine.stderr[-2000:]
    a, b = parsed(linux.stdout), parsed(wine.stdout)
    assert [r[0] for r in a] == [r[0] for r in b]
    assert a[-1] == ["done"] and len([r for r in a if r[0] == "ramp"]) == 400
    worst, where, values = 0.0, None, 0
    for ra, rb in zip(a, b):
        assert len(ra) == len(rb), (ra, rb)
        for k, (x, y) in enumerate(zip(ra[1:], rb[1:]), start=1):
            if "." in x or "e" in x or "." in y or "e" in y:
                fx, fy = float(x), float(y)
                assert math.isfinite(fx) and math.isfinite(fy), (ra, rb)
                rel = abs(fx - fy) / max(abs(fx), abs(fy), 1e-300) if fx != fy else 0.0
                if rel > worst:
                    worst, where = rel, (ra[0], ra[1], k)
                values += 1
            else:
                assert x == y, (ra, rb)
    assert worst <= REL_TOL, f"worst relative difference {worst:.3e} at {where}"

    # the run means something: on the ramp in 30 kt from the port beam it slides, then a wheel lifts
    # (README: slide from 17.17 deg, lift-off from 27.09 deg ship roll), and the restored and deserialized
    # states repeat the steps after t = 20 s exactly
    ramp = {r[1]: r for r in a if r[0] == "ramp"}
    slide_col, liftoff_col = 1 + 19 + 1, 1 + 19 + 2
    first = lambda col: min(float(t) for t, r in ramp.items() if r[col] == "1")  # noqa: E731
    assert 17.0 < first(slide_col) < 17.5 and 26.5 < first(liftoff_col) < 27.5
    for label in ("restored", "deserialized"):
        rows = [r for r in a if r[0] == label]
        assert len(rows) == 30 and all(r[1:] == ramp[r[1]][1:] for r in rows), label
    REPORT.parent.mkdir(parents=True, exist_ok=True)
    with REPORT.open("a") as f:
        f.write(f"wine vs linux64: {values} real outputs over {len(a)} lines, worst relative difference "
                f"{worst:.3e}{'' if where is None else f' at {where}'}\n")


def test_the_win64_binary_in_the_dynamic_mode_gives_the_linux64_motion(built, guid):
    """The same ramp with model.mode = 2: the helicopter's motion (tyres, slide, the dynamic FMU state)
    through the DLL under wine equals the linux64 binary's to 1e-9 of each column's scale."""
    linux = run_linux(built, guid, "dynamic-run")
    assert linux.returncode == 0, linux.stderr[-2000:]
    wine = run_wine(built, guid, "dynamic-run")
    assert wine.returncode == 0, wine.stderr[-3000:]
    a, b = parsed(linux.stdout), parsed(wine.stdout)
    assert [r[:2] for r in a] == [r[:2] for r in b] and a[-1] == ["done"]
    rows = [(ra, rb) for ra, rb in zip(a, b) if len(ra) > 2]
    n_real = len(h.REAL_OUTPUTS) + 4  # helo.vx, helo.vy, helo.vz, slide.distance after the others
    assert all(ra[2 + n_real:] == rb[2 + n_real:] for ra, rb in rows), "flags and integers differ"
    worst = worst_of_column_scale(a, b, range(2, 2 + n_real))
    assert worst <= REL_TOL, f"worst difference {worst:.3e} of the column's scale"
    # the motion means something: the slide starts where the quasi-steady criterion says (17.17 deg on
    # this 1 deg/s ramp, README), and from then the patches' travel only grows
    ramp = [r for r in a if r[0] == "ramp"]
    slide_col = 2 + n_real
    first = next(float(r[1]) for r in ramp if r[slide_col] == "1")
    assert 16.5 < first < 18.5, first
    distance = [float(r[2 + n_real - 1]) for r in ramp]
    # it slides until a wheel passes the starboard deck edge, 7 m from the spot by default (status 5, the state
    # frozen): the patches' travel then stays at about 7 m less the main wheels' half-track
    assert distance[int(first / 0.1) - 10] < 0.05 and 4.0 < distance[-1] < 7.0, (distance[:5], distance[-1])
    assert all(d1 >= d0 for d0, d1 in zip(distance, distance[1:]))
    for label in ("restored", "deserialized"):
        repeat = [r for r in a if r[0] == label]
        by_t = {r[1]: r for r in ramp}
        assert len(repeat) == 30 and all(r[2:] == by_t[r[1]][2:] for r in repeat), label
    with REPORT.open("a") as f:
        f.write(f"dynamic mode, wine vs linux64: {len(rows) * n_real} real outputs, worst difference "
                f"{worst:.3e} of the column's scale\n")


#: docs/FMU.md misuse table rows the harness exercises: status (fmi2Error = 3; -1 = fmi2Instantiate gave NULL)
#: and a word the logged message must hold.
MISUSE = {
    "null_instance": (3, ""),
    "step_in_initialization": (3, "illegal call sequence"),
    "setup_after_initialization": (3, "illegal call sequence"),
    "nan_input": (3, "ship.roll"),
    "negative_wind_speed": (3, "wind.speed"),
    "unknown_value_reference": (3, "999"),
    "wrong_type": (3, "rotor.state"),
    "set_output": (3, "gear.right.normalForce"),
    "null_array": (3, "NULL"),
    "rotor_state_4": (3, "rotor.state"),
    "zero_step": (3, "fmi2DoStep"),
    "discontinuous_t": (3, "fmi2DoStep"),
    "step_after_terminate": (3, "illegal call sequence"),
    "deserialize_junk": (3, "fmi2DeSerializeFMUstate"),
    "wrong_guid": (-1, "GUID"),
    "model_exchange": (-1, "Model Exchange"),
    "http_resources": (-1, "scheme"),
    "null_resources": (-1, "fmuResourceLocation"),
}


def misuse_rows(out: str) -> dict:
    rows = {}
    for line in out.splitlines():
        parts = line.split(" ", 3)
        if parts[0] == "misuse":
            rows[parts[1]] = (int(parts[2]) if parts[1] != "nan_input_kept" else float(parts[2]),
                              parts[3] if len(parts) > 3 else "")
    return rows


def test_the_misuse_rows_answer_the_same_through_the_dll(built, guid):
    linux = run_linux(built, guid, "misuse")
    wine = run_wine(built, guid, "misuse")
    assert linux.returncode == 0, linux.stderr[-2000:]
    assert wine.returncode == 0, wine.stderr[-2000:]
    for platform, out in (("linux64", linux.stdout), ("win64", wine.stdout)):
        rows = misuse_rows(out)
        assert set(rows) == set(MISUSE) | {"nan_input_kept"}, (platform, sorted(rows))
        for name, (status, word) in MISUSE.items():
            got, message = rows[name]
            assert got == status, f"{platform} {name}: status {got}, want {status} ({message})"
            assert word in message, f"{platform} {name}: {message!r} does not name {word!r}"
        assert rows["nan_input_kept"][0] == pytest.approx(math.radians(20.0), rel=1e-15), platform
    # the NULL-instance message goes to stderr on both
    assert "NULL" in linux.stderr and "NULL" in wine.stderr


# ---------------------------------------------------------------------------------------------
# The shipmotion FMU: the same two platforms, the same harness (its ship-run and ship-misuse scenarios).

SHIP_FMU = h.REPO / "target" / "fmu" / "shipmotion.fmu"
SHIP_SSP = h.REPO / "target" / "ssp" / "helideck-frigate.ssp"


@pytest.fixture(scope="module")
def ship_fmu() -> Path:
    if not SHIP_FMU.is_file() or "binaries/win64/shipmotion.dll" not in zipfile.ZipFile(SHIP_FMU).namelist():
        pytest.fail(f"{SHIP_FMU} has no binaries/win64/shipmotion.dll: run `bash build/win64.sh`", pytrace=False)
    return SHIP_FMU


@pytest.fixture(scope="module")
def ship_built(ship_fmu, built, tmp_path_factory) -> dict:
    """The shipmotion FMU unzipped, with the shim beside its DLL; the harnesses are `built`'s."""
    work = tmp_path_factory.mktemp("ship-win64")
    unzipped = work / "shipmotion fmu"
    zipfile.ZipFile(ship_fmu).extractall(unzipped)
    shutil.copy(built["unzipped"] / "binaries" / "win64" / "bcryptprimitives.dll", unzipped / "binaries" / "win64")
    xml = zipfile.ZipFile(ship_fmu).read("modelDescription.xml").decode()
    return {"work": built["work"], "unzipped": unzipped, "guid": re.search(r'guid="([^"]+)"', xml).group(1)}


def run_ship(ship_built, platform, mode) -> subprocess.CompletedProcess:
    u, work, guid = ship_built["unzipped"], ship_built["work"], ship_built["guid"]
    # shipmotion reads no resources; the location is given as importers give it (the folder need not exist)
    if platform == "linux64":
        return subprocess.run([str(work / "harness"), str(u / "binaries" / "linux64" / "shipmotion.so"),
                               (u / "resources").resolve().as_uri(), guid, mode],
                              capture_output=True, text=True, timeout=300)
    uri = "file:///" + z_path(u / "resources").replace("\\", "/").replace(" ", "%20")
    return subprocess.run([wine_binary(), str(work / "harness.exe"), z_path(u / "binaries" / "win64" / "shipmotion.dll"),
                           uri, guid, mode], capture_output=True, text=True, timeout=600, env=wine_env())


def test_the_harness_ship_value_references_are_shipmotion_xmls(ship_fmu):
    from fmpy import read_model_description

    vr = {v.name: v.valueReference for v in read_model_description(str(ship_fmu)).modelVariables}
    src = (WINE_DIR / "harness.c").read_text()
    out = [int(x) for x in re.search(r"SHIP_OUT\[\] = \{([^}]*)\}", src).group(1).split(",")]
    assert out == [v.valueReference for v in read_model_description(str(ship_fmu)).modelVariables
                   if v.causality == "output"]
    enum = dict(re.findall(r"(\w+) = (\d+)", re.search(r"enum \{ SEA_STATE[^}]*\}", src).group(0)))
    names = {"SEA_STATE": "sea.state", "SEA_SEED": "sea.seed", "HEADING_TO_WAVES": "ship.headingToWaves",
             "SHIP_SPEED": "ship.speed", "WIND_TRUE_SPEED": "wind.trueSpeed"}
    assert {k: int(v) for k, v in enum.items()} == {k: vr[n] for k, n in names.items()}


def test_the_shipmotion_fmu_ships_both_platforms_its_documentation_and_passes_fmpy_validate(ship_fmu, tmp_path):
    from fmpy import read_model_description
    from fmpy.validation import validate_fmu

    z = zipfile.ZipFile(ship_fmu)
    names = set(z.namelist())
    assert {"binaries/linux64/shipmotion.so", "binaries/win64/shipmotion.dll", "documentation/index.html"} <= names
    assert not any("bcryptprimitives" in n for n in names), "the wine shim must never be in the FMU"
    assert validate_fmu(str(ship_fmu)) == []
    html = z.read("documentation/index.html").decode()
    md = read_model_description(str(ship_fmu))
    # the page lists every variable of the model description, and says what it models and on what
    for v in md.modelVariables:
        assert f"<code>{v.name}</code>" in html, v.name
    assert "Bretschneider" in html and "<code>binaries/win64</code>" in html and md.guid in html
    assert "not a shipmotion FMU state" in html, "the page carries the shipmotion misuse rows"
    assert "rotor.state" not in html, "helideck's misuse rows are not the ship's"
    # the DLL imports system DLLs only and exports the 34 functions
    dll = tmp_path / "shipmotion.dll"
    dll.write_bytes(z.read("binaries/win64/shipmotion.dll"))
    dump = subprocess.run([need("objdump", "binutils"), "-p", str(dll)], capture_output=True, text=True,
                          check=True).stdout
    imports = sorted({m.lower() for m in re.findall(r"DLL Name: (\S+)", dump)})
    assert [d for d in imports if d not in SYSTEM_DLLS and not d.startswith("api-ms-win-")] == [], imports
    assert len(set(re.findall(r"\]\s+(fmi2\w+)", dump))) == 34
    # the system carries the two-platform FMUs byte for byte
    with zipfile.ZipFile(SHIP_SSP) as ssp:
        assert ssp.read("resources/shipmotion.fmu") == ship_fmu.read_bytes()
        assert ssp.read("resources/helideck.fmu") == h.FMU_PATH.read_bytes()
    REPORT.parent.mkdir(parents=True, exist_ok=True)
    with REPORT.open("a") as f:
        f.write(f"shipmotion.dll: {dll.stat().st_size} bytes; imports {', '.join(imports)}\n")


def test_the_shipmotion_dll_under_wine_gives_the_linux64_records(ship_built):
    linux, wine = run_ship(ship_built, "linux64", "ship-run"), run_ship(ship_built, "win64", "ship-run")
    assert linux.returncode == 0, linux.stderr[-2000:]
    assert wine.returncode == 0, wine.stderr[-3000:]
    a, b = parsed(linux.stdout), parsed(wine.stdout)
    assert [r[:2] for r in a] == [r[:2] for r in b] and a[-1] == ["done"]
    rows = {label: [r for r in a if r[0] == label] for label in ("ship", "restored", "deserialized")}
    assert len(rows["ship"]) == 600 and len(rows["restored"]) == len(rows["deserialized"]) == 20
    # each column against its own scale over the run
    n_out = len(rows["ship"][0]) - 2
    worst = worst_of_column_scale(a, b, range(2, 2 + n_out))
    assert worst <= REL_TOL, f"worst difference {worst:.3e} of the column's scale"
    # the record means something: a sea state 6 quartering sea rolls and pitches the deck by degrees
    roll, pitch = (max(abs(float(r[k])) for r in rows["ship"]) for k in (2, 3))
    assert math.radians(2) < roll < math.radians(30) and math.radians(0.5) < pitch < math.radians(10)
    # restored and deserialized states repeat the steps after t = 30 s exactly (the second instance had
    # another seaway: the state carries the first one's)
    ship = {r[1]: r[2:] for r in rows["ship"]}
    for label in ("restored", "deserialized"):
        assert all(r[2:] == ship[r[1]] for r in rows[label]), label
    with REPORT.open("a") as f:
        f.write(f"shipmotion wine vs linux64: {sum(len(r) > 2 for r in a) * n_out} real outputs, worst difference "
                f"{worst:.3e} of the column's scale\n")


SHIP_MISUSE = {
    "step_before_initialization": (3, "illegal call sequence"),
    "sea_state_9": (3, "sea.state = 9"),
    "sea_state_1_without_overrides": (3, "sea.significantWaveHeight must be > 0"),
    "nan_true_wind": (3, "wind.trueSpeed = NaN"),
    "fixed_after_initialization": (3, "only before fmi2ExitInitializationMode"),
    "unknown_value_reference": (3, "999"),
    "set_output": (3, "ship.roll"),
    "start_beyond_time_range": (3, "time range"),
    "deserialize_junk": (3, "not a shipmotion FMU state"),
    "wrong_guid": (-1, "GUID"),
    "model_exchange": (-1, "Model Exchange"),
}


def test_the_shipmotion_misuse_rows_answer_the_same_through_the_dll(ship_built):
    for platform in ("linux64", "win64"):
        done = run_ship(ship_built, platform, "ship-misuse")
        assert done.returncode == 0, (platform, done.stderr[-2000:])
        rows = misuse_rows(done.stdout)
        assert set(rows) == set(SHIP_MISUSE), (platform, sorted(rows))
        for name, (status, word) in SHIP_MISUSE.items():
            got, message = rows[name]
            assert got == status and word in message, f"{platform} {name}: status {got} ({message})"

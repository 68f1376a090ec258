"""The system target/ssp/helideck-frigate.ssp (INTERFACE.md "Second FMU and the system") in the three masters:
its SystemStructure.ssd valid against the SSP 1.0 schema (fmpy ships the XSDs), then 60 s of the ship+helo
system in libcosim (`CosimExecution.from_ssp_file`), ecos (`EcosSimulation(ssp_path=...)`) and fmpy
(`fmpy.ssp.simulation.simulate_ssp`), compared with each other and with `helideck motion` + `helideck simulate`
for the same seed.

What the masters share and where they differ (each difference asserted, not only tolerated):

- Time. libcosim counts integer nanoseconds; fmpy and ecos add 0.1 s in doubles (0.9999999999999999 after
  ten steps, 0.5 ns off after 30 min). The ship FMU reads a step's end on the microsecond grid
  (src/models/shipmotion/fmu.rs), so the three sample the ship at the same times: its outputs agree bit for bit.
- Coupling. All three step both FMUs, then pass the outputs on (Jacobi): the helo's step ending at t holds
  the ship's outputs at t - h. Its outputs then agree bit for bit across the masters, too, but for one
  step: fmpy's simulate_ssp starts every connection at 0.0 instead of passing on the ship's outputs after
  initialization, so its helo's first step holds a level, still deck in calm air.
- fmpy's simulate_ssp applies no parameter bindings of the SSD itself (only a `parameter_set` argument with
  names `<instance>.<variable>`): the test passes it the SSD's own set, prefixed. libcosim and ecos apply the
  binding (ecos by the set's name, `init(parameter_set="seaState5Beam")`).
- `helideck simulate` runs the same record at `helideck motion`'s 1/3 s: its row at t = n s (whole seconds,
  where both grids meet) holds the inputs the system's helo held over its step ending at n + 0.1 s; the
  quasi-steady outputs agree bit for bit (limit.* to 1e-9 rad: the seeded limit search, LIMIT_TOL_RAD).
"""

from __future__ import annotations

import csv
import math
import subprocess
import zipfile
from pathlib import Path

import pytest

import helideck_fmu as h

SSP_PATH = h.REPO / "target" / "ssp" / "helideck-frigate.ssp"
STEP = 0.1
STEPS = 600  # 60 s
SHIP_OUT = ("ship.roll", "ship.pitch", "ship.rollRate", "ship.pitchRate", "ship.rollAccel", "ship.pitchAccel",
            "ship.accelX", "ship.accelY", "ship.accelZ", "wind.speed", "wind.direction")
HELO_REAL = h.NORMALS + h.SIDES + h.DRAGS + ("helo.roll", "helo.pitch", "helo.yaw", "slide.margin", "liftoff.margin")
HELO_LIMITS = ("limit.slideRoll", "limit.liftoffRoll")
HELO_FLAGS = ("slide.active", "liftoff.active")
HELO_INTS = ("status", "liftoff.wheel")
NS = {"ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
      "ssc": "http://ssp-standard.org/SSP1/SystemStructureCommon",
      "ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues",
      "oms": "https://raw.githubusercontent.com/OpenModelica/OMSimulator/master/schema/oms.xsd"}
#: OMSimulator's names (ComRef): no hyphen, no dot
IDENTIFIER = r"[A-Za-z][A-Za-z0-9_]*"


def packaged(path, how: str) -> str:
    """The packaged system at `path`, or the test fails saying how to make it."""
    if not path.is_file():
        pytest.fail(f"missing {path}: run {how}", pytrace=False)
    return str(path)


@pytest.fixture(scope="module")
def ssp() -> str:
    return packaged(SSP_PATH, "`cargo run --release -- package`")


@pytest.fixture(scope="module")
def ssd(ssp):
    from lxml import etree

    with zipfile.ZipFile(ssp) as z:
        return etree.fromstring(z.read("SystemStructure.ssd"))


def test_system_structure_is_valid_ssp_1_0_and_connects_every_ship_output_to_the_helo_input_of_its_name(ssd, ssp):
    import fmpy
    from fmpy import read_model_description
    from lxml import etree

    schema_dir = Path(fmpy.__file__).parent / "ssp" / "schema"
    schema = etree.XMLSchema(etree.parse(str(schema_dir / "SystemStructureDescription.xsd")))
    assert schema.validate(ssd), schema.error_log

    components = {c.get("name"): c.get("source") for c in ssd.findall("ssd:System/ssd:Elements/ssd:Component", NS)}
    assert components == {"ship": "resources/shipmotion.fmu", "helo": "resources/helideck.fmu"}
    with zipfile.ZipFile(ssp) as z:
        assert set(components.values()) <= set(z.namelist())
    ship_md = read_model_description(str(h.REPO / "target" / "fmu" / "shipmotion.fmu"))
    helo_md = read_model_description(str(h.REPO / "target" / "fmu" / "helideck.fmu"))
    outputs = [v.name for v in ship_md.modelVariables if v.causality == "output"]
    inputs = {v.name for v in helo_md.modelVariables if v.causality == "input"}
    assert set(outputs) == set(SHIP_OUT) and set(outputs) <= inputs
    connections = {(c.get("startElement"), c.get("startConnector"), c.get("endElement"), c.get("endConnector"))
                   for c in ssd.findall("ssd:System/ssd:Connections/ssd:Connection", NS)}
    assert connections == {("ship", n, "helo", n) for n in outputs}
    units = {u.get("name") for u in ssd.findall("ssd:Units/ssc:Unit", NS)}
    assert {"rad", "rad/s", "rad/s2", "m/s", "m/s2", "N"} <= units
    experiment = ssd.find("ssd:DefaultExperiment", NS)
    assert float(experiment.get("startTime")) == 0.0
    step = experiment.find(".//{http://opensimulationplatform.com/SSP/OSPAnnotations}FixedStepAlgorithm")
    assert float(step.get("baseStepSize")) == STEP
    params = parameter_values(ssd)
    assert params["sea.state"] == 5 and params["ship.headingToWaves"] == math.pi / 2, "sea state 5, beam seas"


def assert_omsimulator_can_name_and_step(ssd, name):
    """What OMSimulator needs beyond SSP 1.0 (issue 20): the SSD and its system named by identifiers, and its
    own fixed-step master annotation on the system, at the step the other masters take (the OSP one)."""
    import re

    assert ssd.get("name") == name and re.fullmatch(IDENTIFIER, name), ssd.get("name")
    (system,) = ssd.findall("ssd:System", NS)
    assert re.fullmatch(IDENTIFIER, system.get("name")), system.get("name")
    # SSP 1.0: a system's Annotations come last in ssd:System (the schema validation checks the order too)
    assert etree_local(list(system)[-1].tag) == "Annotations"
    (annotation,) = system.findall("ssd:Annotations/ssc:Annotation[@type='org.openmodelica']", NS)
    (master,) = annotation.findall("oms:Annotations/oms:SimulationInformation/oms:FixedStepMaster", NS)
    assert master.get("description") == "oms-ma"
    osp = ssd.find("ssd:DefaultExperiment//osp:FixedStepAlgorithm",
                   {**NS, "osp": "http://opensimulationplatform.com/SSP/OSPAnnotations"})
    assert float(master.get("stepSize")) == float(osp.get("baseStepSize")) == STEP


def test_system_structure_names_identifiers_and_carries_omsimulators_fixed_step_master(ssd):
    assert_omsimulator_can_name_and_step(ssd, "helideck_frigate")


def test_shipmotion_fmu_validates_clean_in_fmpy_and_lists_helidecks_input_names_as_outputs():
    from fmpy import read_model_description
    from fmpy.validation import validate_fmu

    ship = str(h.REPO / "target" / "fmu" / "shipmotion.fmu")
    assert validate_fmu(ship) == []
    md = read_model_description(ship)
    assert md.coSimulation.modelIdentifier == "shipmotion" and md.defaultExperiment.stepSize == "0.1"
    units = {v.name: v.unit for v in md.modelVariables}
    helo = {v.name: v.unit for v in read_model_description(str(h.REPO / "target" / "fmu" / "helideck.fmu")).modelVariables}
    for name in SHIP_OUT:
        assert units[name] == helo[name], name


def parameter_values(ssd) -> dict:
    """The ship's parameter set in the SSD: name -> value."""
    out = {}
    for p in ssd.findall("ssd:System/ssd:Elements/ssd:Component[@name='ship']//ssv:Parameter", NS):
        (value,) = list(p)
        kind = etree_local(value.tag)
        out[p.get("name")] = int(value.get("value")) if kind == "Integer" else float(value.get("value"))
    return out


def etree_local(tag: str) -> str:
    return tag.rsplit("}", 1)[-1]


# ---------------------------------------------------------------------------------------------
# The three masters: 600 steps of 0.1 s; for each step k = 1..600, the values after it.


def run_fmpy(ssp, ssd) -> dict:
    from fmpy.ssp.ssd import Parameter, ParameterSet
    from fmpy.ssp.simulation import simulate_ssp

    ps = ParameterSet(name="seaState5Beam")
    ps.parameters = [Parameter(name=f"ship.{n}", type="Integer" if isinstance(v, int) else "Real", value=v)
                     for n, v in parameter_values(ssd).items()]
    r = simulate_ssp(ssp, stop_time=STEPS * STEP, step_size=STEP, parameter_set=ps)
    assert len(r) >= STEPS
    out = {f"ship.{n}": [float(x) for x in r[f"ship.{n}"][:STEPS]] for n in SHIP_OUT}
    for n in HELO_REAL + HELO_LIMITS:
        out[f"helo.{n}"] = [float(x) for x in r[f"helo.{n}"][:STEPS]]
    for n in HELO_FLAGS:
        out[f"helo.{n}"] = [bool(x) for x in r[f"helo.{n}"][:STEPS]]
    for n in HELO_INTS:
        out[f"helo.{n}"] = [int(x) for x in r[f"helo.{n}"][:STEPS]]
    return out


def run_libcosim(ssp) -> dict:
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy._internal import get_last_error_message

    log_output_level(CosimLogLevel.WARNING)
    ex = CosimExecution.from_ssp_file(ssp_path=ssp)  # the step from the SSD's OSP annotation
    assert ex is not None, get_last_error_message()
    obs = CosimObserver.create_last_value()
    assert ex.add_observer(observer=obs)
    idx = {n: ex.slave_index_from_instance_name(n) for n in ("ship", "helo")}
    refs = {n: {v.name.decode(): v.reference for v in ex.slave_variables(i)} for n, i in idx.items()}
    out = {k: [] for k in keys()}
    for k in range(1, STEPS + 1):
        assert ex.step(step_count=1), get_last_error_message()
        if k == 1:
            assert ex.status().current_time == 100_000_000, "a 0.1 s step from the SSD's DefaultExperiment"
        ship = obs.last_real_values(idx["ship"], [refs["ship"][n] for n in SHIP_OUT])
        helo = obs.last_real_values(idx["helo"], [refs["helo"][n] for n in HELO_REAL + HELO_LIMITS])
        flags = obs.last_boolean_values(idx["helo"], [refs["helo"][n] for n in HELO_FLAGS])
        ints = obs.last_integer_values(idx["helo"], [refs["helo"][n] for n in HELO_INTS])
        for n, x in zip(SHIP_OUT, ship):
            out[f"ship.{n}"].append(x)
        for n, x in zip(HELO_REAL + HELO_LIMITS, helo):
            out[f"helo.{n}"].append(x)
        for n, x in zip(HELO_FLAGS, flags):
            out[f"helo.{n}"].append(bool(x))
        for n, x in zip(HELO_INTS, ints):
            out[f"helo.{n}"].append(int(x))
    assert obs.last_integer_values(idx["ship"], [refs["ship"]["sea.state"]]) == [5]
    return out


def run_ecos(ssp) -> dict:
    from ecospy import EcosSimulation

    sim = EcosSimulation(ssp_path=ssp, step_size=STEP)
    try:
        sim.init(parameter_set="seaState5Beam")
        out = {k: [] for k in keys()}
        for _ in range(STEPS):
            sim.step(1)
            for n in SHIP_OUT:
                out[f"ship.{n}"].append(sim.get_real(f"ship::{n}"))
            for n in HELO_REAL + HELO_LIMITS:
                out[f"helo.{n}"].append(sim.get_real(f"helo::{n}"))
            for n in HELO_FLAGS:
                out[f"helo.{n}"].append(bool(sim.get_bool(f"helo::{n}")))
            for n in HELO_INTS:
                out[f"helo.{n}"].append(int(sim.get_integer(f"helo::{n}")))
        assert sim.get_integer("ship::sea.state") == 5
        return out
    finally:
        sim.terminate()
        sim.free()


def keys():
    return [f"ship.{n}" for n in SHIP_OUT] + [f"helo.{n}" for n in HELO_REAL + HELO_LIMITS + HELO_FLAGS + HELO_INTS]


@pytest.fixture(scope="module")
def runs(ssp, ssd) -> dict:
    return {"libcosim": run_libcosim(ssp), "ecos": run_ecos(ssp), "fmpy": run_fmpy(ssp, ssd)}


def test_the_three_masters_run_the_system_for_60_s_with_a_moving_deck_and_physical_loads(runs):
    for master, r in runs.items():
        roll = r["ship.ship.roll"]
        assert max(abs(x) for x in roll) > math.radians(2.0), f"{master}: sea state 5 beam seas roll the deck"
        assert r["ship.wind.speed"][0] == 7.7166667 and r["ship.wind.direction"][0] == 0.0, master
        for k in range(STEPS):
            total = sum(r[f"helo.{n}"][k] for n in h.NORMALS)
            # the gear carries the weight scaled by the deck's vertical acceleration (within 60 s of sea state 5
            # the deck stays within +-0.3 g): a physical answer, not a copy
            assert 0.6 * h.WEIGHT_N < total < 1.4 * h.WEIGHT_N, f"{master}: step {k + 1}: {total} N"


def test_the_three_masters_agree_bit_for_bit(runs):
    reference = runs["libcosim"]
    for master in ("ecos", "fmpy"):
        r = runs[master]
        for key in keys():
            diffs = [k for k in range(STEPS) if r[key][k] != reference[key][k]]
            # fmpy's simulate_ssp starts every connection at 0.0 rather than at the ship's initial outputs
            # (libcosim and ecos pass those on after initialization): its helo's first step holds a level,
            # still deck in calm air. From the second step on the three agree.
            allowed = [0] if master == "fmpy" and key.startswith("helo.") else []
            assert [k for k in diffs if k not in allowed] == [], (
                f"{master} vs libcosim: {key} differs at steps {diffs[:5]}: "
                f"{[r[key][k] for k in diffs[:3]]} vs {[reference[key][k] for k in diffs[:3]]}")
    fmpy = runs["fmpy"]
    assert fmpy["helo.gear.right.normalForce"][0] == fmpy["helo.gear.left.normalForce"][0], "level deck, calm air"


@pytest.fixture(scope="module")
def command_line(tmp_path_factory):
    """`helideck motion` (seed 1, sea state 5, beam seas: the parameter set) and `helideck simulate` of it,
    with the relative wind the ship FMU outputs (calm air, 15 kt ship: 7.7166667 m/s from ahead) added to the
    record as the wind.speed / wind.direction input columns."""
    d = tmp_path_factory.mktemp("system_cli")
    motion, record, run = d / "motion.csv", d / "record.csv", d / "run.csv"
    subprocess.run([str(h.BIN_PATH), "motion", "--sea-state", "5", "--heading-to-waves", "90", "--seed", "1",
                    "--duration", "61", "--out", str(motion)], check=True, capture_output=True)
    with open(motion) as f, open(record, "w", newline="") as g:
        rows = list(csv.reader(f))
        w = csv.writer(g)
        w.writerow(rows[0] + ["wind.speed", "wind.direction"])
        for row in rows[1:]:
            w.writerow(row + ["7.7166667", "0"])
    subprocess.run([str(h.BIN_PATH), "simulate", "--motion", str(record), "--out", str(run)], check=True,
                   capture_output=True)
    with open(motion) as f:
        m = list(csv.DictReader(f))
    with open(run) as f:
        s = list(csv.DictReader(f))
    return m, s


def test_the_system_equals_helideck_motion_and_simulate_for_the_same_seed(runs, command_line):
    motion, simulate = command_line
    r = runs["libcosim"]
    for n in range(1, 60):
        # the ship at t = n s: after step 10 n; helideck motion's row 3 n
        row = motion[3 * n]
        assert float(row["time"]) == n
        for name in SHIP_OUT[:9]:
            assert r[f"ship.{name}"][10 * n - 1] == float(row[name]), f"{name} at {n} s"
        # the helo's step ending at n + 0.1 s held the ship's outputs at n s: `simulate`'s row at n s
        srow = simulate[3 * n]
        assert float(srow["time"]) == n
        k = 10 * n  # index of step 10 n + 1
        for name in h.NORMALS + h.SIDES + h.DRAGS + ("slide.margin", "liftoff.margin", "helo.roll"):
            assert r[f"helo.{name}"][k] == float(srow[name]), f"{name} at {n} s + 0.1 s"
        for name in HELO_LIMITS:
            assert abs(r[f"helo.{name}"][k] - float(srow[name])) <= h.LIMIT_TOL_RAD, f"{name} at {n} s"
        for name in HELO_FLAGS:
            assert r[f"helo.{name}"][k] == (srow[name] in ("1", "true", "True")), f"{name} at {n} s"


# ---------------------------------------------------------------------------------------------
# The system section of docs/FMU.md and the operability example, as users run them.

SYSTEM_DOC = h.REPO / "docs" / "FMU.md"
SYSTEM_SECTION = "## The system: the ship and the helicopter in one co-simulation"


def system_snippets() -> list[str]:
    import re

    text = SYSTEM_DOC.read_text()
    assert f"\n{SYSTEM_SECTION}\n" in text, f"{SYSTEM_DOC} has no section {SYSTEM_SECTION!r}"
    body = text.split(f"\n{SYSTEM_SECTION}\n", 1)[1].split("\n## ", 1)[0]
    return re.findall(r"```python\n(.*?)```", body, flags=re.S)


@pytest.mark.parametrize("index, master", [(0, "libcosim"), (1, "ecos"), (2, "fmpy")])
def test_docs_system_snippet_runs_and_gives_the_masters_common_answer(ssp, runs, index, master, tmp_path):
    import sys

    code = system_snippets()[index].replace('"target/ssp/helideck-frigate.ssp"', repr(ssp))
    script = tmp_path / f"system_{master}.py"
    script.write_text(code)
    done = subprocess.run([sys.executable, str(script)], cwd=h.REPO, capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, f"docs/FMU.md {master} snippet:\n{done.stdout}\n{done.stderr}"
    line = [x for x in done.stdout.splitlines() if "slide margin after 60 s" in x][-1]
    printed = float(line.rsplit(" ", 1)[-1])
    assert printed == runs[master]["helo.slide.margin"][STEPS - 1], done.stdout


def run_operability(ssp, tmp_path, *options):
    import sys

    out, figure = tmp_path / "operability.csv", tmp_path / "operability.png"
    done = subprocess.run([sys.executable, str(h.REPO / "examples" / "ssp_operability" / "operability.py"),
                           "--ssp", ssp, "--sea-states", "6", "--headings", "90", "180", "--duration", "60",
                           "--workers", "1", "--out", str(out), "--figure", str(figure), *options],
                          cwd=tmp_path, capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stdout + done.stderr
    with open(out) as f:
        rows = {float(r["heading_to_waves_deg"]): r for r in csv.DictReader(f)}
    assert set(rows) == {90.0, 180.0} and all(int(r["steps"]) == 600 for r in rows.values())
    assert figure.stat().st_size > 10_000
    return rows


def test_operability_example_runs_two_dynamic_co_simulations_on_a_local_cluster(ssp, tmp_path):
    # a wet deck (friction 0.3) in sea state 6: abeam the helicopter slides, in head seas nothing moves
    rows = run_operability(ssp, tmp_path, "--friction", "0.3")
    beam, head = rows[90.0], rows[180.0]
    assert beam["mode"] == head["mode"] == "dynamic"
    # beam seas roll the deck, head seas hardly: more roll, less slide margin abeam
    assert float(beam["max_abs_roll_deg"]) > 5 * float(head["max_abs_roll_deg"])
    assert float(beam["min_slide_margin"]) < float(head["min_slide_margin"])
    # the distance is the tyre patches' travel: metres per hour abeam, none with no slide
    assert float(beam["slide_events_per_h"]) > 0 and float(beam["slide_m_per_h"]) > 1.0
    assert float(head["slide_events_per_h"]) == 0 and float(head["slide_m_per_h"]) < 1e-3
    # at most the largest speed the deck could give it, over the fraction of time at risk
    assert float(beam["slide_m_per_h"]) < 3600 * 2.0 * float(beam["fraction_at_risk"])
    assert beam["tipped_over_s"] == head["tipped_over_s"] == "", "a 0.3 deck slides, the SH-2F does not tip"


def test_operability_example_quasi_steady_counts_events_without_a_distance(ssp, tmp_path):
    rows = run_operability(ssp, tmp_path, "--mode", "quasi-steady", "--friction", "0.3")
    beam, head = rows[90.0], rows[180.0]
    assert beam["mode"] == "quasi-steady" and beam["slide_m_per_h"] == head["slide_m_per_h"] == ""
    assert float(beam["slide_events_per_h"]) > 0 and float(head["slide_events_per_h"]) == 0


def test_operability_example_refuses_a_friction_outside_the_fmus_range(ssp, tmp_path):
    import sys

    done = subprocess.run([sys.executable, str(h.REPO / "examples" / "ssp_operability" / "operability.py"),
                           "--ssp", ssp, "--friction", "5"], cwd=tmp_path, capture_output=True, text=True,
                          timeout=120)
    assert done.returncode == 2 and "--friction 5" in done.stderr, done.stderr
    assert not (tmp_path / "operability.csv").exists()


# ---------------------------------------------------------------------------------------------
# A system for an aircraft of one's own: `helideck package --aircraft src/models/helideck/data/nh90.toml` also writes
# target/ssp/nh90-frigate.ssp, its helo the NH90's FMU (its gear and lashing names as connectors).

NH90_SSP = h.REPO / "target" / "ssp" / "nh90-frigate.ssp"


@pytest.fixture(scope="module")
def nh90_ssp() -> str:
    return packaged(NH90_SSP, "`cargo run --release -- package --aircraft src/models/helideck/data/nh90.toml` "
                              "(after the shipmotion build)")


def test_an_aircraft_files_system_lists_its_gear_and_lashings_and_fmpy_runs_it_with_physical_loads(nh90_ssp):
    import tomllib

    import fmpy
    from fmpy.ssp.ssd import Parameter, ParameterSet
    from fmpy.ssp.simulation import simulate_ssp
    from lxml import etree

    with zipfile.ZipFile(nh90_ssp) as z:
        ssd = etree.fromstring(z.read("SystemStructure.ssd"))
        names = set(z.namelist())
    schema_dir = Path(fmpy.__file__).parent / "ssp" / "schema"
    schema = etree.XMLSchema(etree.parse(str(schema_dir / "SystemStructureDescription.xsd")))
    assert schema.validate(ssd), schema.error_log
    assert_omsimulator_can_name_and_step(ssd, "nh90_frigate")
    components = {c.get("name"): c.get("source") for c in ssd.findall("ssd:System/ssd:Elements/ssd:Component", NS)}
    assert components == {"ship": "resources/shipmotion.fmu", "helo": "resources/nh90.fmu"}
    assert set(components.values()) <= names
    with open(h.REPO / "src" / "models" / "helideck" / "data" / "nh90.toml", "rb") as f:
        nh90 = tomllib.load(f)
    gears = [g["name"] for g in nh90["gear"]]
    lashings = [x["name"] for x in nh90["lashing"]]
    helo = {c.get("name") for c in ssd.findall("ssd:System/ssd:Elements/ssd:Component[@name='helo']//ssd:Connector", NS)}
    normals = tuple(f"gear.{g}.normalForce" for g in gears)
    assert set(normals) <= helo and {f"lashing.{x}.tension" for x in lashings} <= helo
    assert "gear.tail.normalForce" not in helo, "no SH-2F connector in the NH90's system"
    connections = {c.get("endConnector") for c in ssd.findall("ssd:System/ssd:Connections/ssd:Connection", NS)}
    assert connections == set(SHIP_OUT)

    ps = ParameterSet(name="seaState5Beam")
    ps.parameters = [Parameter(name=f"ship.{n}", type="Integer" if isinstance(v, int) else "Real", value=v)
                     for n, v in parameter_values(ssd).items()]
    steps = 100  # 10 s
    r = simulate_ssp(nh90_ssp, stop_time=steps * STEP, step_size=STEP, parameter_set=ps)
    assert len(r) >= steps
    weight = nh90["mass"]["weight"]["value"]
    assert nh90["mass"]["weight"]["unit"] == "N"
    totals = [sum(float(r[f"helo.{n}"][k]) for n in normals) for k in range(steps)]
    # fmpy's first step holds a level, still deck in calm air (see the module's note): the gear carries the weight
    assert abs(totals[0] - weight) <= 1e-6 * weight, f"level deck: normal loads sum to {totals[0]} N, W = {weight} N"
    left, right = float(r["helo.gear.left.normalForce"][0]), float(r["helo.gear.right.normalForce"][0])
    assert abs(left - right) <= 1e-6 * weight, "level deck: the mains share alike"
    # then the deck moves (sea state 5 abeam): the load follows the deck's vertical acceleration (within +-0.3 g)
    assert max(abs(float(x)) for x in r["ship.ship.roll"][:steps]) > math.radians(1.0)
    assert all(0.6 * weight < t < 1.4 * weight for t in totals), (min(totals), max(totals))

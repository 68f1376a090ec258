"""The examples a user starts from actually run against the packaged FMU, with physical results:
examples/fmpy_motion.py (fmpy from a `helideck motion` CSV, with a plot) and examples/dask_sweep/sweep.py
(a sweep on a dask.distributed LocalCluster)."""

import csv
import subprocess
import sys

from helideck_fmu import BIN_PATH, FMU_PATH, REPO, require_artefacts

MOTION = REPO / "examples" / "motion_ss5_beam_seed9.csv"


def run(args, cwd):
    proc = subprocess.run([sys.executable, *map(str, args)], cwd=cwd, capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, f"{args[0]} failed ({proc.returncode}):\n{proc.stdout}\n{proc.stderr}"
    return proc.stdout


def rows(path):
    with open(path) as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


def test_fmpy_motion_example_runs_the_committed_record_and_plots(tmp_path):
    require_artefacts()
    calm = tmp_path / "calm.csv"
    windy = tmp_path / "windy.csv"
    png = tmp_path / "windy.png"
    run([REPO / "examples" / "fmpy_motion.py", MOTION, "--fmu", FMU_PATH, "--out", calm], REPO)
    run([REPO / "examples" / "fmpy_motion.py", MOTION, "--fmu", FMU_PATH, "--wind-speed-kt", 20, "--wind-dir-deg", 60,
         "--out", windy, "--plot", png], REPO)
    assert png.stat().st_size > 10_000, "the plot is written"
    c, w = rows(calm), rows(windy)
    assert len(c) == len(w) > 500
    for r in c + w:
        total = sum(float(r[f"gear.{k}.normalForce"]) for k in ("right", "left", "tail"))
        assert 0.0 <= total < 2 * 56937.24
    # a 20 kt wind from 60 deg off the port bow pushes the helicopter toward starboard: less slide margin
    assert min(float(r["slide.margin"]) for r in w) < min(float(r["slide.margin"]) for r in c)


def test_dask_sweep_example_runs_on_a_local_cluster(tmp_path):
    require_artefacts()
    out = tmp_path / "sweep.csv"
    run([REPO / "examples" / "dask_sweep" / "sweep.py", "--fmu", FMU_PATH, "--helideck", BIN_PATH,
         "--sea-states", 5, "--headings", 90, "--winds", "0@0", "30@90", "--duration", 120, "--workers", 1,
         "--out", out], tmp_path)
    r = rows(out)
    assert len(r) == 2, r
    calm, windy = sorted(r, key=lambda x: float(x["min_slide_margin"]), reverse=True)
    assert int(calm["steps"]) > 300 and float(calm["max_abs_ship_roll_deg"]) > 0.5
    # the same deck motion with a 30 kt port-beam wind leaves less roll before sliding
    assert float(windy["min_allowed_slide_roll_deg"]) < float(calm["min_allowed_slide_roll_deg"])

#!/usr/bin/env python3
"""Sea states x headings to the waves x winds: the helideck FMU run by fmpy on a Dask cluster.

    python examples/dask_sweep/sweep.py                          # LocalCluster on this machine
    python examples/dask_sweep/sweep.py --scheduler tcp://head:8786 --sea-states 3 4 5 6 7 \
        --headings 0 30 60 90 120 150 180 --winds 0@0 20@0 20@60 40@90 --duration 3600

For every (sea state, heading to the waves) the client generates a deck-motion record with
``helideck motion`` (seeded, so the same sweep gives the same records); for every wind it runs that record
through the FMU (target/fmu/helideck.fmu, ``helideck package``) with fmpy on a Dask worker and keeps a
summary: time at risk, first slide and lift-off, minimum margins, events per hour, the smallest allowed roll.
One row per case goes to a CSV. The FMU file and the motion records travel to the workers through Dask
(no shared file system needed); the workers need Python with fmpy and numpy only, not helideck or Rust.

Requirements: fmpy 0.3.32, numpy, dask[distributed] (see README.md beside this file).
"""

import argparse
import csv
import hashlib
import math
import os
import shlex
import subprocess
import sys
import tempfile
import time

import numpy as np

ROTOR_CODES = {"turning": 1, "stopped": 2, "folded": 3}
OUTPUTS = ["slide.active", "slide.margin", "liftoff.active", "liftoff.margin", "limit.slideRoll", "limit.liftoffRoll", "status"]

# ---------------------------------------------------------------------------------------------------
# On the workers.

_EXTRACTED = {}  # FMU sha256 -> (unzipped directory, model description), once per worker process


def _fmu_on_worker(fmu_bytes):
    """Writes and unzips the FMU once per worker process; later tasks reuse it."""
    from fmpy import extract, read_model_description

    key = hashlib.sha256(fmu_bytes).hexdigest()
    if key not in _EXTRACTED:
        d = tempfile.mkdtemp(prefix="helideck-fmu-")
        path = os.path.join(d, "helideck.fmu")
        with open(path, "wb") as f:
            f.write(fmu_bytes)
        unzipped = extract(path, unzipdir=os.path.join(d, "unzipped"))
        _EXTRACTED[key] = (unzipped, read_model_description(unzipped))
    return _EXTRACTED[key]


def display_factor(md, unit, display):
    """The FMU's own conversion: display value = factor x SI value, as its UnitDefinitions declare it."""
    for u in md.unitDefinitions:
        if u.name == unit:
            for d in u.displayUnits:
                if d.name == display:
                    return float(d.factor)
    raise ValueError(f"the FMU declares no display unit {display!r} of {unit!r}")


def _rising_edges(flags):
    f = np.asarray(flags, dtype=bool)
    return int(np.count_nonzero(f[1:] & ~f[:-1]) + (1 if len(f) and f[0] else 0))


def run_case(fmu_bytes, motion, case):
    """One case: the motion record (structured array: time + FMU inputs, SI) with a constant wind through
    the FMU. Returns the case's summary row (a dict)."""
    from fmpy import simulate_fmu

    unzipped, md = _fmu_on_worker(fmu_bytes)
    inputs = {v.name: float(v.start or 0.0) for v in md.modelVariables if v.causality == "input"}
    extra = [n for n in sorted(inputs) if n not in motion.dtype.names]
    signals = np.zeros(len(motion), dtype=motion.dtype.descr + [(n, np.float64) for n in extra])
    for n in motion.dtype.names:
        signals[n] = motion[n]
    for n in extra:
        signals[n] = inputs[n]
    signals["wind.speed"] = case["wind_speed_kt"] / display_factor(md, "m/s", "kn")
    signals["wind.direction"] = case["wind_dir_deg"] / display_factor(md, "rad", "deg")

    t = signals["time"]
    dt = float(t[1] - t[0])
    t0 = time.perf_counter()
    result = simulate_fmu(
        unzipped,
        fmi_type="CoSimulation",
        start_time=float(t[0]),
        stop_time=float(t[-1]) + dt,  # one step per motion row; output k + 1 answers row k (INTERFACE.md)
        output_interval=dt,
        input=signals,
        output=OUTPUTS,
        start_values={
            "deck.friction": case["friction"],
            "aircraft.heading": math.radians(case["aircraft_heading_deg"]),
            "rotor.state": ROTOR_CODES[case["rotor"]],
        },
        model_description=md,
    )
    wall = time.perf_counter() - t0
    res = result[1 : len(signals) + 1]
    hours = len(res) * dt / 3600.0
    risk = res["status"] > 0
    first = lambda flag: float(t[np.argmax(res[flag])]) if np.any(res[flag]) else ""
    return dict(
        case,
        steps=len(res),
        max_abs_ship_roll_deg=round(float(np.degrees(np.max(np.abs(signals["ship.roll"])))), 3),
        time_at_risk_s=round(float(np.count_nonzero(risk) * dt), 3),
        fraction_at_risk=round(float(np.mean(risk)), 5),
        first_slide_s=first("slide.active"),
        first_liftoff_s=first("liftoff.active"),
        min_slide_margin=round(float(np.min(res["slide.margin"])), 4),
        min_liftoff_margin=round(float(np.min(res["liftoff.margin"])), 4),
        slide_events_per_h=round(_rising_edges(res["slide.active"]) / hours, 2),
        liftoff_events_per_h=round(_rising_edges(res["liftoff.active"]) / hours, 2),
        min_allowed_slide_roll_deg=round(float(np.degrees(np.min(np.abs(res["limit.slideRoll"])))), 3),
        min_allowed_liftoff_roll_deg=round(float(np.degrees(np.min(np.abs(res["limit.liftoffRoll"])))), 3),
        fmu_wall_s=round(wall, 3),
    )


# ---------------------------------------------------------------------------------------------------
# On the client.


def read_motion(path):
    """A ``helideck motion`` CSV as a structured array, on its exact 1/3-s grid."""
    with open(path) as f:
        lines = [l.strip() for l in f if l.strip() and not l.startswith("#")]
    names = [h.strip() for h in lines[0].split(",")]
    data = np.array([tuple(float(c) for c in l.split(",")) for l in lines[1:]], dtype=[(n, np.float64) for n in names])
    t = data["time"]
    dt = float(np.median(np.diff(t)))
    grid = t[0] + dt * np.arange(len(t))
    if np.max(np.abs(t - grid)) < 1e-4 * dt:
        data["time"] = grid
    return data


def make_motion(helideck, sea_state, heading, duration, seed, folder):
    path = os.path.join(folder, f"motion_ss{sea_state}_h{heading:g}_s{seed}.csv")
    cmd = shlex.split(helideck) + [
        "motion",
        "--sea-state", str(sea_state),
        "--heading-to-waves", str(heading),
        "--duration", str(duration),
        "--seed", str(seed),
        "--out", path,
    ]
    done = subprocess.run(cmd, capture_output=True, text=True)
    if done.returncode != 0:
        sys.exit(f"{' '.join(cmd)} failed:\n{done.stderr}")
    return read_motion(path)


def parse_wind(text):
    """'SPEED@DIR' in kt and deg (where it comes from, + toward port)."""
    try:
        speed, direction = text.split("@")
        speed, direction = float(speed), float(direction)
    except ValueError:
        raise argparse.ArgumentTypeError(f"wind '{text}': expected SPEED_KT@DIR_DEG, e.g. 20@60")
    if not (math.isfinite(speed) and speed >= 0 and math.isfinite(direction)):
        raise argparse.ArgumentTypeError(f"wind '{text}': speed must be >= 0, both finite")
    return speed, direction


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--fmu", default="target/fmu/helideck.fmu", help="the packaged FMU [%(default)s]")
    p.add_argument("--helideck", default="cargo run --release --quiet --", help="command that runs helideck [%(default)s]")
    p.add_argument("--sea-states", type=int, nargs="+", default=[4, 5, 6], help="sea states (NATO table) [4 5 6]")
    p.add_argument("--headings", type=float, nargs="+", default=[90, 135, 180], help="ship heading to the waves, deg (180 head seas, 90 beam seas from port) [90 135 180]")
    p.add_argument("--winds", type=parse_wind, nargs="+", default=[(0.0, 0.0), (20.0, 60.0), (35.0, 90.0)], help="winds over the deck, SPEED_KT@DIR_DEG [0@0 20@60 35@90]")
    p.add_argument("--friction", type=float, default=0.5, help="deck.friction [0.5]")
    p.add_argument("--rotor", choices=sorted(ROTOR_CODES), default="turning", help="rotor.state [turning]")
    p.add_argument("--aircraft-heading-deg", type=float, default=0.0, help="helicopter on deck, + nose to port [0]")
    p.add_argument("--duration", type=float, default=1800.0, help="record length per sea state and heading, s [1800]")
    p.add_argument("--seed", type=int, default=1, help="motion seed [1]")
    p.add_argument("--scheduler", help="address of a running Dask scheduler (tcp://host:8786); default: a LocalCluster here")
    p.add_argument("--workers", type=int, default=os.cpu_count() or 1, help="LocalCluster worker processes [cores]")
    p.add_argument("--out", default="sweep_results.csv", help="one summary row per case [%(default)s]")
    args = p.parse_args(argv)
    if not os.path.isfile(args.fmu):
        p.error(f"--fmu {args.fmu}: no such file (build it with `cargo run --release -- package`)")
    if not (math.isfinite(args.duration) and args.duration > 0):
        p.error(f"--duration {args.duration}: must be > 0")

    from dask.distributed import Client, LocalCluster

    with open(args.fmu, "rb") as f:
        fmu_bytes = f.read()
    with tempfile.TemporaryDirectory(prefix="helideck-motion-") as folder:
        motions = {}
        for ss in args.sea_states:
            for h in args.headings:
                motions[(ss, h)] = make_motion(args.helideck, ss, h, args.duration, args.seed, folder)
        print(f"{len(motions)} motion records of {args.duration:g} s generated")

        cluster = None if args.scheduler else LocalCluster(n_workers=args.workers, threads_per_worker=1, processes=True)
        with Client(args.scheduler or cluster) as client:
            print(f"Dask: {client}  dashboard {client.dashboard_link}")
            fmu_f = client.scatter(fmu_bytes, broadcast=True)
            motion_f = {k: client.scatter(m) for k, m in motions.items()}
            futures = []
            for (ss, h), m in motion_f.items():
                for speed, direction in args.winds:
                    case = dict(
                        sea_state=ss,
                        heading_to_waves_deg=h,
                        wind_speed_kt=speed,
                        wind_dir_deg=direction,
                        friction=args.friction,
                        rotor=args.rotor,
                        aircraft_heading_deg=args.aircraft_heading_deg,
                        duration_s=args.duration,
                        seed=args.seed,
                    )
                    futures.append(client.submit(run_case, fmu_f, m, case, pure=False))
            t0 = time.perf_counter()
            rows = client.gather(futures)
            wall = time.perf_counter() - t0
        if cluster is not None:
            cluster.close()

    rows.sort(key=lambda r: (r["sea_state"], r["heading_to_waves_deg"], r["wind_speed_kt"], r["wind_dir_deg"]))
    with open(args.out, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    steps = sum(r["steps"] for r in rows)
    print(f"{len(rows)} cases, {steps} FMU steps in {wall:.1f} s wall ({steps / wall:,.0f} steps/s); results: {args.out}")
    print(f"{'SS':>3} {'waves':>6} {'wind':>9} {'at risk':>8} {'slides/h':>9} {'lifts/h':>8} {'min slide margin':>17}")
    for r in rows:
        print(
            f"{r['sea_state']:>3} {r['heading_to_waves_deg']:>6g} {r['wind_speed_kt']:>4g}@{r['wind_dir_deg']:<4g}"
            f" {100 * r['fraction_at_risk']:>7.2f}% {r['slide_events_per_h']:>9.1f} {r['liftoff_events_per_h']:>8.1f}"
            f" {r['min_slide_margin']:>17.3f}"
        )


if __name__ == "__main__":
    main()

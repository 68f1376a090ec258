#!/usr/bin/env python3
"""Operability of the ship+helicopter system: slide and lift-off events per hour over sea states x headings.

    python examples/ssp_operability/operability.py                      # LocalCluster on this machine
    python examples/ssp_operability/operability.py --scheduler tcp://head:8786 --sea-states 3 4 5 6 7

Every task is one co-simulation of the SSP system target/ssp/helideck-frigate.ssp (`helideck package`:
the shipmotion FMU connected to the helideck FMU, docs/INTERFACE.md "Second FMU and the system") with fmpy's
SSP master (`fmpy.ssp.simulation.simulate_ssp`, a 0.1 s step), its ship parameters set to one sea state and
one heading to the waves (the SSD's own parameter set `seaState5Beam` with those two changed). Each task
counts the slide and lift-off events (rising edges of slide.active and liftoff.active) and scales them to
one hour. The SSP file travels to the workers through Dask (no shared file system needed); the workers need
Python with fmpy and numpy only, not helideck or Rust. The results go to a CSV and to a polar operability
chart: heading to the waves round the circle (180 head seas at the top, beam seas from port at the left),
sea state outward, colour the events per hour.

Requirements: fmpy 0.3.32, numpy, matplotlib, dask[distributed] (pinned in tests/python/requirements.txt).
"""

import argparse
import csv
import hashlib
import math
import os
import tempfile
import time
import zipfile

import numpy as np

STEP = 0.1
_SSP = {}  # sha256 -> path of the SSP written on this worker


def _ssp_on_worker(ssp_bytes):
    key = hashlib.sha256(ssp_bytes).hexdigest()
    if key not in _SSP:
        d = tempfile.mkdtemp(prefix="helideck-ssp-")
        path = os.path.join(d, "helideck-frigate.ssp")
        with open(path, "wb") as f:
            f.write(ssp_bytes)
        _SSP[key] = path
    return _SSP[key]


def ship_parameters(ssp_path):
    """The SSD's parameter set bound to `ship`: name -> value (ints for Integer parameters)."""
    from lxml import etree

    ns = {"ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
          "ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues"}
    with zipfile.ZipFile(ssp_path) as z:
        root = etree.fromstring(z.read("SystemStructure.ssd"))
    out = {}
    for p in root.findall("ssd:System/ssd:Elements/ssd:Component[@name='ship']//ssv:Parameter", ns):
        (value,) = list(p)
        integer = value.tag.endswith("}Integer")
        out[p.get("name")] = int(value.get("value")) if integer else float(value.get("value"))
    return out


def _rising_edges(flags):
    f = np.asarray(flags, dtype=bool)
    return int(np.count_nonzero(f[1:] & ~f[:-1]) + (1 if len(f) and f[0] else 0))


def run_case(ssp_bytes, case):
    """One co-simulation of the system for `case` (sea state, heading deg, duration s, seed)."""
    from fmpy.ssp.simulation import simulate_ssp
    from fmpy.ssp.ssd import Parameter, ParameterSet

    path = _ssp_on_worker(ssp_bytes)
    values = ship_parameters(path)
    values.update({"sea.state": case["sea_state"], "sea.seed": case["seed"],
                   "ship.headingToWaves": math.radians(case["heading_to_waves_deg"])})
    ps = ParameterSet(name="operability")
    ps.parameters = [Parameter(name=f"ship.{n}", type="Integer" if isinstance(v, int) else "Real", value=v)
                     for n, v in values.items()]
    t0 = time.perf_counter()
    r = simulate_ssp(path, stop_time=case["duration_s"], step_size=STEP, parameter_set=ps)
    steps = int(round(case["duration_s"] / STEP))
    r = r[:steps]
    hours = steps * STEP / 3600.0
    slide, lift = r["helo.slide.active"], r["helo.liftoff.active"]
    return dict(case,
                steps=steps,
                wall_s=round(time.perf_counter() - t0, 2),
                max_abs_roll_deg=float(np.degrees(np.max(np.abs(r["ship.ship.roll"])))),
                fraction_at_risk=float(np.mean(np.asarray(slide, bool) | np.asarray(lift, bool))),
                slide_events_per_h=_rising_edges(slide) / hours,
                liftoff_events_per_h=_rising_edges(lift) / hours,
                min_slide_margin=float(np.min(r["helo.slide.margin"])))


def polar_chart(rows, sea_states, headings, path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    width = math.radians(360.0 / len(headings))
    theta_edges = np.radians(np.array(headings, float)) - width / 2
    theta_edges = np.append(theta_edges, theta_edges[-1] + width)
    r_edges = np.arange(len(sea_states) + 1, dtype=float)
    fig, axes = plt.subplots(1, 2, subplot_kw={"projection": "polar"}, figsize=(12, 6.2))
    for ax, key, title in zip(axes, ("slide_events_per_h", "liftoff_events_per_h"),
                              ("slide events per hour", "wheel lift-off events per hour")):
        grid = np.zeros((len(sea_states), len(headings)))
        for row in rows:
            i, j = sea_states.index(row["sea_state"]), headings.index(row["heading_to_waves_deg"])
            grid[i, j] = row[key]
        mesh = ax.pcolormesh(theta_edges, r_edges, grid, cmap="magma_r", vmin=0, vmax=max(1.0, grid.max()),
                             shading="flat")
        # the ship's bow up: head seas (180) at the top, following seas (0) at the bottom, waves from port at the left
        ax.set_theta_zero_location("S")
        ax.set_theta_direction(-1)
        ax.set_rticks(r_edges[:-1] + 0.5)
        ax.set_yticklabels([f"SS{s}" for s in sea_states])
        ax.set_xticks(np.radians(headings))
        ax.set_xticklabels([f"{h:g}" for h in headings])
        ax.set_title(title, pad=18)
        ax.grid(color="0.6", lw=0.4)
        fig.colorbar(mesh, ax=ax, shrink=0.7, pad=0.1)
    fig.suptitle("helideck-frigate.ssp: SH-2F on a frigate's deck, 15 kt, calm air; angle = heading to the waves "
                 "(0 following, 90 beam from port, 180 head), radius = sea state", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--ssp", default="target/ssp/helideck-frigate.ssp", help="the packaged system [%(default)s]")
    p.add_argument("--sea-states", type=int, nargs="+", default=[3, 4, 5, 6], help="sea states [3 4 5 6]")
    p.add_argument("--headings", type=float, nargs="+", default=[float(h) for h in range(0, 360, 30)],
                   help="headings to the waves, deg [0 30 ... 330]")
    p.add_argument("--duration", type=float, default=1800.0, help="co-simulated time per case, s [1800]")
    p.add_argument("--seed", type=int, default=1, help="sea.seed [1]")
    p.add_argument("--scheduler", help="address of a running Dask scheduler (tcp://host:8786); default: a LocalCluster here")
    p.add_argument("--workers", type=int, default=os.cpu_count() or 1, help="LocalCluster worker processes [cores]")
    p.add_argument("--out", default="operability.csv", help="one row per case [%(default)s]")
    p.add_argument("--figure", default="operability.png", help="the polar operability chart (PNG) [%(default)s]")
    args = p.parse_args(argv)
    if not os.path.isfile(args.ssp):
        p.error(f"--ssp {args.ssp}: no such file (build it with `cargo run --release -- package`)")
    if not (math.isfinite(args.duration) and args.duration >= STEP):
        p.error(f"--duration {args.duration}: must be >= {STEP}")

    from dask.distributed import Client, LocalCluster

    with open(args.ssp, "rb") as f:
        ssp_bytes = f.read()
    cluster = None if args.scheduler else LocalCluster(n_workers=args.workers, threads_per_worker=1, processes=True)
    with Client(args.scheduler or cluster) as client:
        print(f"Dask: {client}  dashboard {client.dashboard_link}")
        ssp_f = client.scatter(ssp_bytes, broadcast=True)
        futures = [client.submit(run_case, ssp_f, dict(sea_state=ss, heading_to_waves_deg=h,
                                                       duration_s=args.duration, seed=args.seed), pure=False)
                   for ss in args.sea_states for h in args.headings]
        t0 = time.perf_counter()
        rows = client.gather(futures)
        wall = time.perf_counter() - t0
    if cluster is not None:
        cluster.close()
    rows.sort(key=lambda r: (r["sea_state"], r["heading_to_waves_deg"]))
    with open(args.out, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    polar_chart(rows, list(args.sea_states), list(args.headings), args.figure)
    print(f"{len(rows)} co-simulations of {args.duration:g} s in {wall:.1f} s wall; {args.out}, {args.figure}")
    print(f"{'SS':>3} {'waves':>6} {'max roll':>9} {'slides/h':>9} {'lifts/h':>8} {'min slide margin':>17}")
    for r in rows:
        print(f"{r['sea_state']:>3} {r['heading_to_waves_deg']:>6g} {r['max_abs_roll_deg']:>8.2f}d"
              f" {r['slide_events_per_h']:>9.1f} {r['liftoff_events_per_h']:>8.1f} {r['min_slide_margin']:>17.3f}")


if __name__ == "__main__":
    main()

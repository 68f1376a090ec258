#!/usr/bin/env python3
"""Operability of the ship+helicopter system: slide and lift-off events and slide distance per hour over sea states x headings.

    python examples/ssp_operability/operability.py                      # LocalCluster on this machine
    python examples/ssp_operability/operability.py --scheduler tcp://head:8786 --sea-states 3 4 5 6 7
    python examples/ssp_operability/operability.py --mode quasi-steady --friction 0.3   # verdicts only, wet deck

Every task is one co-simulation of the SSP system target/ssp/helideck-frigate.ssp (`helideck package`:
the shipmotion FMU connected to the helideck FMU, docs/INTERFACE.md "Second FMU and the system") with fmpy's
SSP master (`fmpy.ssp.simulation.simulate_ssp`, a 0.1 s step), its ship parameters set to one sea state and
one heading to the waves (the SSD's own parameter set `seaState5Beam` with those two changed) and the
helicopter's to the chosen mode and deck friction.

- `--mode dynamic` (the default; helo `model.mode = 2`, MODEL.md section 9): the helicopter moves over the
  deck. A slide event is a rising edge of slide.active (gross sliding in any direction: every tyre able to
  hold in the direction it moves slipping), a lift-off event one of liftoff.active (a wheel off the deck);
  the slide distance is how far its tyre patches travelled over the deck (slide.distance at the end). A
  tip-over (status 4) or a wheel past a deck edge (status 5, off the deck) ends the count: the cell is
  marked (X tipped over, O off the deck) and the time is written to the CSV.
- `--mode quasi-steady` (helo `model.mode = 1`): the verdicts of MODEL.md sections 4-5 at each step, events
  only (nothing moves, so no distance).

Each count is scaled to one hour. The SSP file travels to the workers through Dask (no shared file system
needed); the workers need Python with fmpy and numpy only, not helideck or Rust. The results go to a CSV and
to a polar operability chart: heading to the waves round the circle (180 head seas at the top, beam seas
from port at the left), sea state outward, colour the events (or metres) per hour.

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
MODES = {"quasi-steady": 1, "dynamic": 2}  # helo model.mode
TIPPED_OVER = 4  # helo status
OFF_DECK = 5  # helo status: a wheel past a deck edge (latched, like the tip-over)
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
    """One co-simulation of the system for `case` (sea state, heading deg, duration s, seed, mode, friction)."""
    from fmpy.ssp.simulation import simulate_ssp
    from fmpy.ssp.ssd import Parameter, ParameterSet

    path = _ssp_on_worker(ssp_bytes)
    values = ship_parameters(path)
    values.update({"sea.state": case["sea_state"], "sea.seed": case["seed"],
                   "ship.headingToWaves": math.radians(case["heading_to_waves_deg"])})
    ps = ParameterSet(name="operability")
    ps.parameters = [Parameter(name=f"ship.{n}", type="Integer" if isinstance(v, int) else "Real", value=v)
                     for n, v in values.items()]
    ps.parameters += [Parameter(name="helo.model.mode", type="Integer", value=MODES[case["mode"]]),
                      Parameter(name="helo.deck.friction", type="Real", value=case["friction"])]
    t0 = time.perf_counter()
    r = simulate_ssp(path, stop_time=case["duration_s"], step_size=STEP, parameter_set=ps)
    steps = int(round(case["duration_s"] / STEP))
    r = r[:steps]
    status = np.asarray(r["helo.status"])
    tipped = np.flatnonzero(status == TIPPED_OVER)
    off = np.flatnonzero(status == OFF_DECK)
    # after a tip-over or a wheel off the deck the helicopter's outputs hold (latched): count only up to it
    ends = [int(x[0]) for x in (tipped, off) if len(x)]
    counted = min(ends) + 1 if ends else steps
    hours = steps * STEP / 3600.0
    slide, lift = r["helo.slide.active"][:counted], r["helo.liftoff.active"][:counted]
    dynamic = case["mode"] == "dynamic"
    return dict(case,
                steps=steps,
                wall_s=round(time.perf_counter() - t0, 2),
                max_abs_roll_deg=float(np.degrees(np.max(np.abs(r["ship.ship.roll"])))),
                fraction_at_risk=float(np.mean(np.asarray(slide, bool) | np.asarray(lift, bool))),
                slide_events_per_h=_rising_edges(slide) / hours,
                liftoff_events_per_h=_rising_edges(lift) / hours,
                slide_m_per_h=float(r["helo.slide.distance"][counted - 1]) / hours if dynamic else "",
                tipped_over_s=round(float(r["time"][tipped[0]]) + STEP, 6) if len(tipped) else "",  # the row is the step's start
                off_deck_s=round(float(r["time"][off[0]]) + STEP, 6) if len(off) else "",
                min_slide_margin=float(np.min(r["helo.slide.margin"][:counted])))


PANELS = [("slide_events_per_h", "slide events per hour"),
          ("liftoff_events_per_h", "wheel lift-off events per hour"),
          ("slide_m_per_h", "slide distance, metres per hour")]


def polar_chart(rows, sea_states, headings, path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    dynamic = rows[0]["mode"] == "dynamic"
    panels = PANELS if dynamic else PANELS[:2]
    width = math.radians(360.0 / len(headings))
    theta_edges = np.radians(np.array(headings, float)) - width / 2
    theta_edges = np.append(theta_edges, theta_edges[-1] + width)
    r_edges = np.arange(len(sea_states) + 1, dtype=float)
    fig, axes = plt.subplots(1, len(panels), subplot_kw={"projection": "polar"}, figsize=(6 * len(panels), 6.4))
    for ax, (key, title) in zip(axes, panels):
        grid = np.zeros((len(sea_states), len(headings)))
        for row in rows:
            i, j = sea_states.index(row["sea_state"]), headings.index(row["heading_to_waves_deg"])
            grid[i, j] = row[key]
            mark = "O" if row.get("off_deck_s", "") != "" else "X" if row["tipped_over_s"] != "" else ""
            if mark:
                ax.text(theta_edges[j] + width / 2, i + 0.5, mark, ha="center", va="center", color="tab:blue",
                        fontsize=13, fontweight="bold")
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
    r0 = rows[0]
    what = ("dynamic mode (X: tipped over, O: off the deck)" if dynamic else "quasi-steady verdicts")
    fig.suptitle(f"helideck-frigate.ssp: SH-2F on a frigate's deck, 15 kt, calm air, deck friction {r0['friction']:g}, "
                 f"{what}, {r0['duration_s']:g} s per cell, seed {r0['seed']}\n"
                 "angle = heading to the waves (0 following, 90 beam from port, 180 head), radius = sea state",
                 fontsize=10)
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
    p.add_argument("--mode", choices=list(MODES), default="dynamic",
                   help="the helicopter's model.mode: dynamic (events and slide distance) or quasi-steady "
                        "(verdicts only) [%(default)s]")
    p.add_argument("--friction", type=float, default=0.5, help="helo deck.friction, 0 to 2 [0.5: worn deck]")
    p.add_argument("--scheduler", help="address of a running Dask scheduler (tcp://host:8786); default: a LocalCluster here")
    p.add_argument("--workers", type=int, default=os.cpu_count() or 1, help="LocalCluster worker processes [cores]")
    p.add_argument("--out", default="operability.csv", help="one row per case [%(default)s]")
    p.add_argument("--figure", default="operability.png", help="the polar operability chart (PNG) [%(default)s]")
    args = p.parse_args(argv)
    if not os.path.isfile(args.ssp):
        p.error(f"--ssp {args.ssp}: no such file (build it with `cargo run --release -- package`)")
    if not (math.isfinite(args.duration) and args.duration >= STEP):
        p.error(f"--duration {args.duration}: must be >= {STEP}")
    if not (math.isfinite(args.friction) and 0.0 <= args.friction <= 2.0):
        p.error(f"--friction {args.friction}: must be within 0 to 2 (the FMU's declared range of deck.friction)")

    from dask.distributed import Client, LocalCluster

    with open(args.ssp, "rb") as f:
        ssp_bytes = f.read()
    cluster = None if args.scheduler else LocalCluster(n_workers=args.workers, threads_per_worker=1, processes=True)
    with Client(args.scheduler or cluster) as client:
        print(f"Dask: {client}  dashboard {client.dashboard_link}")
        ssp_f = client.scatter(ssp_bytes, broadcast=True)
        futures = [client.submit(run_case, ssp_f, dict(sea_state=ss, heading_to_waves_deg=h,
                                                       duration_s=args.duration, seed=args.seed,
                                                       mode=args.mode, friction=args.friction), pure=False)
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
    dynamic = args.mode == "dynamic"
    print(f"{'SS':>3} {'waves':>6} {'max roll':>9} {'slides/h':>9} {'lifts/h':>8}"
          + (f" {'slide m/h':>10} {'tipped':>7} {'off deck':>8}" if dynamic else "") + f" {'min slide margin':>17}")
    for r in rows:
        extra = ""
        if dynamic:
            tip = f"{r['tipped_over_s']:.1f}s" if r["tipped_over_s"] != "" else "-"
            off = f"{r['off_deck_s']:.1f}s" if r["off_deck_s"] != "" else "-"
            extra = f" {r['slide_m_per_h']:>10.3f} {tip:>7} {off:>8}"
        print(f"{r['sea_state']:>3} {r['heading_to_waves_deg']:>6g} {r['max_abs_roll_deg']:>8.2f}d"
              f" {r['slide_events_per_h']:>9.1f} {r['liftoff_events_per_h']:>8.1f}{extra} {r['min_slide_margin']:>17.3f}")

if __name__ == "__main__":
    main()

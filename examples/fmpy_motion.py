#!/usr/bin/env python3
"""Drive the helideck FMU with fmpy from a deck-motion CSV and plot the result.

    cargo run --release -- package                      # writes target/fmu/helideck.fmu
    cargo run --release -- motion --sea-state 5 --duration 600 --seed 9 --out motion.csv
    python examples/fmpy_motion.py motion.csv --wind-speed-kt 20 --wind-dir-deg 60 --plot run.png

Requirements: fmpy 0.3.32, numpy, matplotlib (``pip install fmpy==0.3.32 matplotlib``).

The motion CSV has a ``time`` column (s) and columns named after FMU inputs in SI units (INTERFACE.md),
as ``helideck motion`` writes them: ship.roll, ship.pitch (rad), ship.rollRate, ship.pitchRate (rad/s),
ship.rollAccel, ship.pitchAccel (rad/s2), ship.accelX/Y/Z (m/s2, deck axes, gravity excluded). Columns
it lacks stay at the FMU's start value 0; wind.speed and wind.direction come from the options unless the
file has them. Any other column is refused by name. Lines starting with ``#`` are skipped.

Timing (INTERFACE.md): inputs set before fmi2DoStep(t, h) hold over the step and the outputs after it
are the equilibrium for them; fmpy records those outputs at t + h. So output sample k + 1 belongs to
motion row k, and the plot and CSV put each output at the time of the motion row it answers.
"""

import argparse
import math
import sys

import numpy as np

from fmpy import read_model_description, simulate_fmu

ROTOR_CODES = {"turning": 1, "stopped": 2, "folded": 3}

OUTPUTS = [
    "gear.right.normalForce",
    "gear.left.normalForce",
    "gear.tail.normalForce",
    "helo.roll",
    "slide.active",
    "slide.margin",
    "liftoff.active",
    "liftoff.wheel",
    "liftoff.margin",
    "limit.slideRoll",
    "limit.liftoffRoll",
    "limit.valid",
    "status",
]


def read_motion(path, input_names):
    """The motion record as a numpy structured array (time + FMU inputs), refusing unknown columns."""
    with open(path) as f:
        lines = [(n + 1, l.strip()) for n, l in enumerate(f) if l.strip() and not l.lstrip().startswith("#")]
    if not lines:
        sys.exit(f"{path}: no header line")
    header = [h.strip() for h in lines[0][1].split(",")]
    if header[0] != "time":
        sys.exit(f"{path}: the first column must be 'time', not '{header[0]}'")
    for name in header[1:]:
        if name not in input_names:
            sys.exit(f"{path}: column '{name}' is not an input of the FMU (inputs: {', '.join(sorted(input_names))})")
    rows = []
    for n, line in lines[1:]:
        cells = line.split(",")
        if len(cells) != len(header):
            sys.exit(f"{path}: line {n}: {len(cells)} fields, the header has {len(header)}")
        try:
            row = tuple(float(c) for c in cells)
        except ValueError:
            sys.exit(f"{path}: line {n}: not a number")
        if not all(math.isfinite(v) for v in row):
            sys.exit(f"{path}: line {n}: a value is not finite")
        rows.append(row)
    if len(rows) < 2:
        sys.exit(f"{path}: need at least two rows")
    data = np.array(rows, dtype=[(h, np.float64) for h in header])
    dt = np.diff(data["time"])
    if np.any(dt <= 0):
        sys.exit(f"{path}: time must increase")
    return data


def with_constant_inputs(motion, inputs, speed_mps, direction_rad):
    """Adds the inputs the record lacks as constant columns: wind.speed / wind.direction from the options,
    any other at its start value (0), so that every input is set explicitly."""
    names = list(motion.dtype.names)
    extra = [n for n in sorted(inputs) if n not in names]
    if not extra:
        return motion
    out = np.zeros(len(motion), dtype=motion.dtype.descr + [(n, np.float64) for n in extra])
    for n in names:
        out[n] = motion[n]
    for n in extra:
        out[n] = inputs[n]
    if "wind.speed" in extra:
        out["wind.speed"] = speed_mps
    if "wind.direction" in extra:
        out["wind.direction"] = direction_rad
    return out


def display_factor(md, unit, display):
    """The FMU's own conversion: display value = factor x SI value, as its UnitDefinitions declare it."""
    for u in md.unitDefinitions:
        if u.name == unit:
            for d in u.displayUnits:
                if d.name == display:
                    return float(d.factor)
    sys.exit(f"the FMU declares no display unit {display!r} of {unit!r}")


def rising_edges(flags):
    f = np.asarray(flags, dtype=bool)
    return int(np.count_nonzero(f[1:] & ~f[:-1]) + (1 if len(f) and f[0] else 0))


def run(args):
    md = read_model_description(args.fmu)
    inputs = {v.name: float(v.start or 0.0) for v in md.modelVariables if v.causality == "input"}
    motion = read_motion(args.motion, set(inputs))
    kn_per_mps = display_factor(md, "m/s", "kn")
    deg_per_rad = display_factor(md, "rad", "deg")
    signals = with_constant_inputs(motion, inputs, args.wind_speed_kt / kn_per_mps, args.wind_dir_deg / deg_per_rad)

    t = signals["time"]
    dt = float(np.median(np.diff(t)))
    # a uniform record written with rounded times (0.333333 ...) is put on its exact grid, so that fmpy's
    # linear input interpolation lands on the samples themselves
    grid = t[0] + dt * np.arange(len(t))
    if np.max(np.abs(t - grid)) < 1e-4 * dt:
        signals["time"] = grid
    start, stop = float(signals["time"][0]), float(signals["time"][-1]) + dt

    start_values = {
        "deck.friction": args.friction,
        "aircraft.heading": math.radians(args.heading_deg),
        "rotor.state": ROTOR_CODES[args.rotor],
    }
    result = simulate_fmu(
        args.fmu,
        fmi_type="CoSimulation",
        start_time=start,
        stop_time=stop,
        output_interval=dt,
        input=signals,
        output=OUTPUTS,
        start_values=start_values,
        model_description=md,
    )
    # sample k + 1 answers motion row k (see the module docstring); sample 0 is the initialisation
    res = result[1 : len(signals) + 1]
    if len(res) != len(signals):
        sys.exit(f"fmpy returned {len(result)} samples for {len(signals)} motion rows")
    return md, motion, signals, res


def summary(signals, res, dt):
    t = signals["time"]
    at_risk = res["status"] > 0
    hours = len(t) * dt / 3600.0
    slide_t = t[res["slide.active"].astype(bool)]
    lift_t = t[res["liftoff.active"].astype(bool)]
    print(f"{len(t)} steps of {dt:.4f} s ({len(t) * dt:.0f} s of deck motion)")
    print(f"largest |ship roll| {np.degrees(np.max(np.abs(signals['ship.roll']))):.2f} deg")
    print(f"first slide    : {f'{slide_t[0]:.2f} s' if len(slide_t) else 'none'}")
    print(f"first lift-off : {f'{lift_t[0]:.2f} s' if len(lift_t) else 'none'}")
    print(f"time at risk   : {np.count_nonzero(at_risk) * dt:.1f} s ({100.0 * np.mean(at_risk):.2f} %)")
    print(f"minimum margins: slide {np.min(res['slide.margin']):.3f}, lift-off {np.min(res['liftoff.margin']):.3f}")
    print(
        f"events per hour: slide {rising_edges(res['slide.active']) / hours:.1f}, "
        f"lift-off {rising_edges(res['liftoff.active']) / hours:.1f}"
    )


def write_csv(path, signals, res):
    names = [n for n in res.dtype.names if n != "time"]
    with open(path, "w") as f:
        f.write("time," + ",".join(names) + "\n")
        for k in range(len(res)):
            f.write(f"{signals['time'][k]:.6f}," + ",".join(f"{float(res[n][k]):.9g}" for n in names) + "\n")


def plot(path, md, signals, res, title):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t = signals["time"]
    fig, ax = plt.subplots(3, 1, figsize=(12, 9), sharex=True, constrained_layout=True)
    fig.suptitle(title)

    roll = np.degrees(signals["ship.roll"]) if "ship.roll" in signals.dtype.names else np.zeros(len(t))
    ax[0].plot(t, roll, color="black", lw=1.2, label="ship roll")
    if np.all(res["limit.valid"]):
        # limit.* is the signed roll of smaller magnitude on either side: drawn as a +/- corridor, the roll
        # amplitude allowed at that instant
        for name, colour, label in [
            ("limit.slideRoll", "#0072B2", "allowed before sliding (either side)"),
            ("limit.liftoffRoll", "#D55E00", "allowed before a wheel lifts (either side)"),
        ]:
            m = np.degrees(np.abs(res[name]))
            ax[0].plot(t, m, color=colour, lw=1, ls="--", label=label)
            ax[0].plot(t, -m, color=colour, lw=1, ls="--")
    ax[0].set_ylabel("ship roll, deg (+ starboard down)")
    ax[0].axhline(0, color="grey", lw=0.5)

    for name, colour, label in [
        ("gear.right.normalForce", "#0072B2", "right main"),
        ("gear.left.normalForce", "#D55E00", "left main"),
        ("gear.tail.normalForce", "#009E73", "tail"),
    ]:
        ax[1].plot(t, res[name] * display_factor(md, "N", "lbf"), color=colour, lw=1, label=label)
    ax[1].set_ylabel("wheel load, lbf")
    ax[1].set_ylim(bottom=0)

    ax[2].plot(t, res["slide.margin"], color="#0072B2", lw=1, label="slide margin")
    ax[2].plot(t, res["liftoff.margin"], color="#D55E00", lw=1, label="lift-off margin")
    ax[2].axhline(0, color="black", lw=0.8)
    ax[2].set_ylim(max(-1.0, float(np.min([res["slide.margin"], res["liftoff.margin"]])) - 0.05), 1.05)
    ax[2].set_ylabel("margin (1 level and calm, 0 at the limit)")
    ax[2].set_xlabel("time, s")

    # shade the steps at which the helicopter slides (blue) or a wheel is off (vermilion)
    for a in ax:
        for flag, colour in [("slide.active", "#0072B2"), ("liftoff.active", "#D55E00")]:
            on = res[flag].astype(bool)
            if np.any(on):
                a.fill_between(t, 0, 1, where=on, color=colour, alpha=0.15, transform=a.get_xaxis_transform(), step="mid")
        a.grid(alpha=0.3)
        a.legend(loc="upper right", fontsize=9)
    fig.savefig(path, dpi=110)
    print(f"plot: {path}")


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("motion", help="deck-motion CSV: time + FMU input columns, SI units")
    p.add_argument("--fmu", default="target/fmu/helideck.fmu", help="the packaged FMU [%(default)s]")
    p.add_argument("--wind-speed-kt", type=float, default=0.0, help="relative wind over the deck, kt [0]")
    p.add_argument("--wind-dir-deg", type=float, default=90.0, help="where the wind comes from, deg off the bow, + toward port [90]")
    p.add_argument("--friction", type=float, default=0.5, help="deck.friction [0.5]")
    p.add_argument("--heading-deg", type=float, default=0.0, help="aircraft.heading in deg, + nose to port [0]")
    p.add_argument("--rotor", choices=sorted(ROTOR_CODES), default="turning", help="rotor.state [turning]")
    p.add_argument("--out", help="write every recorded output as CSV")
    p.add_argument("--plot", help="write a PNG of ship roll, wheel loads and margins")
    args = p.parse_args(argv)
    if not (math.isfinite(args.wind_speed_kt) and args.wind_speed_kt >= 0):
        p.error(f"--wind-speed-kt {args.wind_speed_kt}: must be finite and >= 0")
    if not (math.isfinite(args.friction) and args.friction >= 0):
        p.error(f"--friction {args.friction}: must be finite and >= 0")

    md, motion, signals, res = run(args)
    dt = float(signals["time"][1] - signals["time"][0])
    summary(signals, res, dt)
    if args.out:
        write_csv(args.out, signals, res)
        print(f"outputs: {args.out}")
    if args.plot:
        title = (
            f"{md.modelName}: {args.motion}, wind {args.wind_speed_kt:g} kt from {args.wind_dir_deg:g} deg, "
            f"friction {args.friction:g}, rotor {args.rotor}, heading {args.heading_deg:g} deg"
        )
        plot(args.plot, md, signals, res, title)


if __name__ == "__main__":
    main()

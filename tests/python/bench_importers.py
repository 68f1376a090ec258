"""Per-step cost of the packaged FMU under each importer (a benchmark, not a test: pytest does not collect
it, and nothing here asserts a time). Prints a markdown table for tests/records/BENCHMARKS.md.

    .venv/bin/python tests/python/bench_importers.py [--steps N] [--repeats R]

Each figure is the median over R runs of (time of N steps) / N, wall and process CPU, on a level deck with constant inputs,
once with output.limits true (the default: both limit angles searched every step, seeded by the previous
step) and once false. What one "step" includes differs by importer, as a user meets it:
- fmpy simulate_fmu: the whole Python loop (input application, doStep, recording the outputs).
- fmpy doStep: FMU2Slave.doStep alone, one ctypes call per step, no get/set.
- fmpy setReal + doStep, rolling deck: as above after setting ship.roll (10 deg amplitude, 10 s period).
- libcosim: CosimExecution.step(N), one C call for N steps; libcosim's last-value observer reads every
  variable after each step.
- ecos: EcosSimulation.step(N), one C call for N steps.
"""

from __future__ import annotations

import argparse
import math
import platform
import statistics
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

import helideck_fmu as h  # noqa: E402


def median_per_step(fn, steps: int, repeats: int) -> tuple[float, float]:
    """(median wall time, median process CPU time) per step, s. CPU time is the steadier figure on a
    shared machine; it counts every thread of the process (libcosim and ecos may use workers)."""
    wall, cpu = [], []
    for _ in range(repeats):
        t0, c0 = time.perf_counter(), time.process_time()
        fn(steps)
        wall.append((time.perf_counter() - t0) / steps)
        cpu.append((time.process_time() - c0) / steps)
    return statistics.median(wall), statistics.median(cpu)


def fmpy_simulate(limits: bool):
    from fmpy import simulate_fmu

    def run(n):
        simulate_fmu(str(h.FMU_PATH), fmi_type="CoSimulation", stop_time=n * 0.01, output_interval=0.01,
                     start_values={"output.limits": limits}, output=["gear.right.normalForce"])
    return run


def fmpy_dostep(limits: bool):
    from fmpy import extract, read_model_description

    from slave import Slave

    md = read_model_description(str(h.FMU_PATH))
    s = Slave(md, extract(str(h.FMU_PATH)), **{"output.limits": limits}).initialize()
    state = {"t": 0.0}

    def run(n):
        do = s.fmu.fmi2DoStep
        c = s.fmu.component
        t = state["t"]
        for _ in range(n):
            do(c, t, 0.01, 1)
            t += 0.01
        state["t"] = t
    return run


def fmpy_dostep_moving(limits: bool):
    """doStep after a setReal of ship.roll each step: a 10-deg, 10-s roll, so the limit search's seed
    moves (the limit angles depend on the roll rate only through the inputs, which stay 0 here)."""
    from ctypes import c_double, c_uint

    from fmpy import extract, read_model_description

    from slave import Slave

    md = read_model_description(str(h.FMU_PATH))
    s = Slave(md, extract(str(h.FMU_PATH)), **{"output.limits": limits}).initialize()
    vr = (c_uint * 1)(s.var("ship.roll").valueReference)
    state = {"t": 0.0}

    def run(n):
        do, set_real, c = s.fmu.fmi2DoStep, s.fmu.fmi2SetReal, s.fmu.component
        t = state["t"]
        val = (c_double * 1)()
        for _ in range(n):
            val[0] = 0.1745 * math.sin(0.628 * t)
            set_real(c, vr, 1, val)
            do(c, t, 0.01, 1)
            t += 0.01
        state["t"] = t
    return run


def libcosim(limits: bool):
    from test_libcosim import Cosim

    c = Cosim(str(h.FMU_PATH))
    vr = c.vr("output.limits")
    assert c.execution.boolean_initial_value(c.index, vr, limits)

    def run(n):
        c.step(n)
    run.keep = c
    return run


def ecos(limits: bool):
    from fmpy import read_model_description

    from test_ecos import Ecos

    md = read_model_description(str(h.FMU_PATH))
    e = Ecos(str(h.FMU_PATH), {v.name: v for v in md.modelVariables})
    e.sim.set_bool("helo::output.limits", limits)

    def run(n):
        e.sim.step(n)
    run.keep = e
    return run


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps", type=int, default=3000)
    ap.add_argument("--repeats", type=int, default=7)
    a = ap.parse_args()
    h.require_artefacts = lambda: None
    print(f"machine: {platform.machine()}, {platform.python_implementation()} {platform.python_version()}, "
          f"{Path('/proc/cpuinfo').read_text().split('model name')[1].split(':')[1].splitlines()[0].strip()}")
    print(f"FMU: {h.FMU_PATH}; {a.steps} steps of 0.01 s per run, median of {a.repeats} runs\n")
    print("| importer | per step, limits on: wall / CPU | per step, limits off: wall / CPU |")
    print("|---|---|---|")
    for name, make in (("fmpy simulate_fmu", fmpy_simulate), ("fmpy FMU2Slave.doStep", fmpy_dostep),
                       ("fmpy setReal(ship.roll) + doStep, rolling deck", fmpy_dostep_moving),
                       ("libcosim (libcosimpy) step(N)", libcosim), ("ecos (ecospy) step(N)", ecos)):
        cells = []
        for limits in (True, False):
            fn = make(limits)
            fn(min(100, a.steps))  # warm up (first-step search is unseeded)
            cells.append(median_per_step(fn, a.steps, a.repeats))
        print(f"| {name} | " + " | ".join(f"{w * 1e6:.2f} / {c * 1e6:.2f} us" for w, c in cells) + " |")
        sys.stdout.flush()
        assert all(math.isfinite(x) for cell in cells for x in cell)


if __name__ == "__main__":
    main()

#!/bin/sh
# Synthetic deck motion for a sea state, then a time-history run of the helicopter on deck through the
# model: every FMU output as CSV, a PNG (deck roll, wheel loads, margins, slide / lift-off events) and
# a summary (first slide, first lift-off, time at risk, minimum margins, events per hour).
#
#   sh examples/motion_then_simulate.sh            # from the repository root
#   HELIDECK=helideck sh examples/motion_then_simulate.sh   # with an installed binary
#
# examples/motion_ss5_beam_seed9.csv is a 3-minute record from the first command's generator
# (`helideck motion --sea-state 5 --duration 180 --seed 9`): sea state 5 (Hs 3.25 m, Tp 9.7 s), beam seas
# from port, frigate at 15 kt, landing spot 45 m aft and 5 m above the motion centre. Its columns are
# `time` and the FMU inputs ship.* in SI units, so it also drives the FMU directly (e.g. fmpy's `input`).
set -eu
HELIDECK=${HELIDECK:-"cargo run --release --quiet --"}
OUT=${OUT:-target/examples}
mkdir -p "$OUT"

# 1. Half an hour of deck motion: sea state 5, waves from the port beam, seed 9 (same seed, same file).
$HELIDECK motion --sea-state 5 --duration 1800 --heading-to-waves 90 --seed 9 --out "$OUT/ss5_beam.csv"

# 2. That record through the model: worn deck (friction 0.5), rotor turning, 20 kt of wind from 60 deg
#    (port bow), limit angles every step.
$HELIDECK simulate --motion "$OUT/ss5_beam.csv" --wind-speed-kt 20 --wind-dir-deg 60 --friction 0.5 \
    --out "$OUT/ss5_beam_run.csv" --plot "$OUT/ss5_beam_run.png"

# 3. The same from the committed 3-minute example, on a wet deck: sliding comes sooner and more often.
$HELIDECK simulate --motion examples/motion_ss5_beam_seed9.csv --wind-speed-kt 20 --wind-dir-deg 60 --friction 0.3 \
    --plot "$OUT/example_wet.png"

# Other seas: --hs/--tp for a measured spectrum, --heading-to-waves 180 for head seas, --spreading cos2
# for a short-crested sea, --speed-kt for another ship speed, --ship FILE for another ship
# (`helideck motion --print-ship > myship.toml` writes the default to edit).

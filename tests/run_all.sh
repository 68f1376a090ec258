#!/usr/bin/env bash
# The whole test suite, from a bare Debian 12 machine with the Rust toolchain and Python 3.11:
#   bash tests/run_all.sh
# Phases: apt packages, Python venv (.venv, pinned), tools (fmi-sim from crates.io), release build, lint (cargo fmt --check, clippy with
# warnings as errors), FMU packaging, win64 cross build and packaging of both platforms (build/win64.sh),
# the unit tests on win64 under wine, cargo test, valgrind memcheck of the ABI tests (tests/memcheck.sh,
# when present), pytest over tests/python (fmpy, libcosimpy, ecospy), standalone (the committed HEAD cloned
# into an empty temporary folder passes cargo test and runs `helideck report` there). Fails on the first
# failing phase; prints how long each phase took. Re-running reuses the venv
# (reinstalled only when tests/python/requirements.txt changes) and cargo's incremental target/.
# CI (.ci/run) execs this same script.
set -euo pipefail

cd "$(dirname "${BASH_SOURCE[0]}")/.."
ROOT=$PWD
VENV=$ROOT/.venv
REQ=$ROOT/tests/python/requirements.txt
# apt: libtbb12 for ecospy's libecosc.so; valgrind for tests/memcheck.sh; pkg-config, libfontconfig1-dev
# and fonts-dejavu-core for plotters (font-kit links fontconfig; charts need a font); binutils for the
# objdump check of the FMU's glibc needs; python3-venv in case python3 is Debian's own; the win64 binary
# (build/win64.sh, tests/python/test_win64.py): rustc-web, cargo-web and rust-web-src (Rust 1.96 with the
# standard library's source for -Z build-std), gcc-mingw-w64-x86-64 (linker, and the C harness of tests/wine),
# wine64 (runs it), gcc (the same harness natively); libclang-dev for fmi-sim's bindgen (the independent
# FMI simulator of tests/python/test_fmi_sim.py, cargo-installed below).
APT_PACKAGES=(libtbb12 valgrind pkg-config libfontconfig1-dev fonts-dejavu-core binutils python3-venv
    rustc-web cargo-web rust-web-src gcc-mingw-w64-x86-64 wine64 gcc libclang-dev)
# fmi-sim (crates.io, the pure-Rust FMI 2.0 / 3.0 simulator), pinned, installed under target/tools
FMI_SIM_VERSION=0.7.0
FMI_SIM_ROOT=$ROOT/target/tools/fmi-sim

PHASES=()
CURRENT=""
T0=$EPOCHREALTIME
PHASE_T0=$T0

section() {
    finish_phase
    CURRENT=$1
    PHASE_T0=$EPOCHREALTIME
    printf '\n==================== %s ====================\n' "$1"
}
finish_phase() {
    if [[ -n $CURRENT ]]; then
        PHASES+=("$(awk -v n="$CURRENT" -v a="$PHASE_T0" -v b="$EPOCHREALTIME" 'BEGIN { printf "%-12s %8.1f s", n, b - a }')")
        CURRENT=""
    fi
}
summary() {
    local rc=$?
    local failed=$CURRENT
    finish_phase
    printf '\n==================== summary ====================\n'
    printf '%s\n' "${PHASES[@]}"
    awk -v a="$T0" -v b="$EPOCHREALTIME" 'BEGIN { printf "%-12s %8.1f s\n", "total", b - a }'
    if [[ $rc -eq 0 ]]; then
        echo "run_all: all phases passed"
    else
        echo "run_all: FAILED in phase '${failed:-setup}' (exit $rc)"
    fi
}
trap summary EXIT

section "machine"
uname -srm
echo "cores: $(nproc)"
ldd --version | sed -n 1p  # sed reads to the end: no SIGPIPE under pipefail
cargo --version
rustc --version

section "apt"
missing=()
for p in "${APT_PACKAGES[@]}"; do
    [[ $(dpkg-query -W -f='${Status}' "$p" 2>/dev/null) == "install ok installed" ]] || missing+=("$p")
done
if [[ ${CI:-} == true || ${#missing[@]} -gt 0 ]]; then
    SUDO=()
    if [[ $(id -u) -ne 0 ]]; then
        command -v sudo >/dev/null || { echo "not root and no sudo: install ${missing[*]} by hand"; exit 1; }
        SUDO=(sudo -n)
    fi
    export DEBIAN_FRONTEND=noninteractive
    "${SUDO[@]}" apt-get update -q
    "${SUDO[@]}" apt-get install -y -q --no-install-recommends "${APT_PACKAGES[@]}"
else
    echo "all present: ${APT_PACKAGES[*]}"
fi

section "venv"
PY=${PYTHON:-python3}
"$PY" -c 'import sys; assert sys.version_info[:2] >= (3, 11), sys.version; print("python", sys.version.split()[0])'
if ! "$VENV/bin/python" -c 'import sys' 2>/dev/null; then
    rm -rf "$VENV"
    "$PY" -m venv "$VENV"
fi
want=$(sha256sum "$REQ" | cut -d' ' -f1)
if [[ $(cat "$VENV/.requirements.sha256" 2>/dev/null) != "$want" ]]; then
    PIP_NO_INPUT=1 "$VENV/bin/python" -m pip install --disable-pip-version-check -q -r "$REQ"
    echo "$want" >"$VENV/.requirements.sha256"
else
    echo "reusing $VENV (requirements unchanged)"
fi
"$VENV/bin/python" -c 'import fmpy, libcosimpy.CosimExecution, ecospy, pytest; print("fmpy", fmpy.__version__, "| pytest", pytest.__version__)'

section "tools"
# fmi-sim, an importer independent of this project's code, from crates.io (reinstalled only when missing)
# (fmi-sim 0.7.0 prints its version through its error path and exits non-zero: read it, not its status)
fmi_sim_version() { "$FMI_SIM_ROOT/bin/fmi-sim" --version 2>&1 | head -1 || true; }
if [[ -x $FMI_SIM_ROOT/bin/fmi-sim ]] && [[ $(fmi_sim_version) == *"fmi-sim $FMI_SIM_VERSION"* ]]; then
    echo "reusing $FMI_SIM_ROOT/bin/fmi-sim"
else
    cargo install --locked fmi-sim --version "$FMI_SIM_VERSION" --root "$FMI_SIM_ROOT"
fi
fmi_sim_version
export HELIDECK_FMI_SIM=$FMI_SIM_ROOT/bin/fmi-sim

section "build"
# the command line and both FMU binaries (the workspace members src/fmus/*), in one target folder
cargo build --release --locked

section "lint"
cargo fmt --check
cargo clippy --release --all-targets --locked -- -D warnings

section "package"
# helideck.fmu, shipmotion.fmu and the system target/ssp/helideck-frigate.ssp
cargo run --release --locked -- package
for f in target/fmu/helideck.fmu target/fmu/helideck-fmi3.fmu target/fmu/shipmotion.fmu target/fmu/shipmotion-fmi3.fmu target/ssp/helideck-frigate.ssp; do
    test -s "$f" || { echo "cargo run --release -- package wrote no $f"; exit 1; }
done
ls -l target/fmu/*.fmu target/ssp/helideck-frigate.ssp
# an FMU per shipped aircraft file (tests/python/test_fmpy_aircraft.py packages its own copies too)
for aircraft in sh60b nh90; do
    cargo run --release --locked -- package --aircraft "src/models/helideck/data/$aircraft.toml"
    for f in "target/fmu/$aircraft.fmu" "target/ssp/$aircraft-frigate.ssp"; do
        test -s "$f" || { echo "package --aircraft wrote no $f"; exit 1; }
    done
done

section "win64"
# cross-builds binaries/win64/shipmotion.dll and helideck.dll (prints how long) and packages both FMUs with
# both platforms, and the SSP system of the two
bash build/win64.sh
python3 -m zipfile -l target/fmu/helideck.fmu | grep -E 'binaries/(linux64|win64)/'
python3 -m zipfile -l target/fmu/shipmotion.fmu | grep -E 'binaries/(linux64|win64)/'
for f in helideck-fmi3 shipmotion-fmi3; do
    python3 -m zipfile -l "target/fmu/$f.fmu" | grep -E 'binaries/x86_64-(linux|windows)/'
done

section "win64 tests"
# the library's unit tests (resource-URI forms with their Windows expectations, model, FMI layer) built for
# x86_64-pc-windows-gnu and run under wine64; the DLL itself is tested by tests/python/test_win64.py
bash build/win64.sh --test

section "cargo test"
cargo test --release --locked

section "memcheck"
if [[ -f tests/memcheck.sh ]]; then
    bash tests/memcheck.sh
else
    echo "tests/memcheck.sh not present: nothing to check"
fi

section "pytest"
set +e
"$VENV/bin/python" -m pytest tests/python -ra -p no:cacheprovider
rc=$?
set -e
if [[ $rc -eq 5 ]]; then
    echo "pytest collected no tests: that is a failure"
    exit 1
fi
[[ $rc -eq 0 ]] || exit "$rc"

section "standalone"
# A clone with nothing beside it (no ../shared, no .venv, no target/) must pass the Rust part of this test
# command and run `helideck report` with its built-in reference data. It tests the committed HEAD: commit
# first. CARGO_TARGET_DIR reuses this checkout's compiled dependencies (the crate itself recompiles, and its
# unhashed outputs, target/release/helideck and lib*_fmu.so, are then the clone's build of HEAD).
ALONE=$(mktemp -d "${TMPDIR:-/tmp}/helideck-standalone.XXXXXX")
git clone -q --no-local "$ROOT" "$ALONE/helideck"
git -C "$ALONE/helideck" log -1 --format='cloned %h %s'
[[ -z $(git -C "$ROOT" status --porcelain --untracked-files=no) ]] || echo "note: uncommitted changes here are not in the clone"
(cd "$ALONE/helideck" && CARGO_TARGET_DIR=$ROOT/target cargo test --release --locked)
(cd "$ALONE/helideck" && CARGO_TARGET_DIR=$ROOT/target cargo run --release --locked -- report --out-dir "$ALONE/report")
test -s "$ALONE/report/report.md" || { echo "helideck report in the clone wrote no report.md"; exit 1; }
figures=$(find "$ALONE/report" -name '*.png' -size +10k | wc -l)
[[ $figures -ge 6 ]] || { echo "helideck report in the clone wrote $figures figures, not 6"; exit 1; }
stated=$(grep -m1 'cells within every tolerance' "$ALONE/report/report.md")
recorded=$(grep -m1 'cells within every tolerance' "$ALONE/helideck/tests/records/CALIBRATION.md")
echo "report in the clone: $stated (calibration record: $recorded)"
[[ $stated == "$recorded" ]] || { echo "the clone's report and the calibration record disagree"; exit 1; }
ls -A "$ALONE"
rm -rf "$ALONE"

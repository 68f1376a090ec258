#!/usr/bin/env bash
# The FMUs' C-ABI test suites under valgrind memcheck: tests/fmi_abi.rs and tests/fmi3_abi.rs (helideck's
# cdylib loaded with dlopen and driven through both faces, FMI 2.0's 34 functions and FMI 3.0's, misuse
# included) and tests/shipmotion_fmu.rs (the shipmotion
# binary, the same generic layer: records, misuse, states, foreign pointers). Fails on any memory error or
# any definitely-lost byte. Needs Debian's `valgrind`. Run from anywhere: `bash tests/memcheck.sh`.
#
# Options by environment: MEMCHECK_PROFILE=debug checks the debug build (reports with line numbers,
# about 18 minutes on a 2-core machine); the default checks the optimised build `cargo test --release`
# makes, reusing the release library that packaging builds. Extra arguments go to the test binary
# (a test-name filter, for example).
set -euo pipefail
cd "$(dirname "$0")/.."

if ! command -v valgrind >/dev/null 2>&1; then
    echo "memcheck: valgrind is not installed (Debian: apt-get install valgrind)" >&2
    exit 2
fi

profile_flag=(--release)
if [[ "${MEMCHECK_PROFILE:-release}" == "debug" ]]; then
    profile_flag=()
fi

status=0
for suite in fmi_abi fmi3_abi shipmotion_fmu; do
    # Build the test binary and the cdylib beside it, and find the binary cargo made.
    build_log=$(cargo test "${profile_flag[@]}" --test "$suite" --no-run 2>&1) || { echo "$build_log" >&2; exit 1; }
    bin=$(printf '%s\n' "$build_log" | sed -n "s/.*Executable tests\/$suite\.rs (\(.*\))\$/\1/p" | tail -n 1)
    if [[ -z "$bin" || ! -x "$bin" ]]; then
        echo "memcheck: could not find the $suite test binary in cargo's output:" >&2
        echo "$build_log" >&2
        exit 1
    fi
    echo "memcheck: valgrind $(valgrind --version | sed 's/valgrind-//') on $bin"
    # --test-threads=2: the threads test still runs its threads; valgrind serialises them anyway.
    valgrind \
        --error-exitcode=1 \
        --leak-check=full \
        --errors-for-leak-kinds=definite \
        --show-leak-kinds=definite \
        --track-origins=yes \
        --quiet \
        "$bin" --test-threads=2 "$@" || status=$?
done
if [[ $status -eq 0 ]]; then
    echo "memcheck: no memory errors, no definitely-lost bytes"
fi
exit $status

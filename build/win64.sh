#!/usr/bin/env bash
# The FMUs with a win64 binary beside linux64, built on Debian 12 (x86_64):
#   bash build/win64.sh            # cross-builds shipmotion.dll and helideck.dll, then packages
#                                  # target/fmu/helideck.fmu and target/fmu/shipmotion.fmu with both platforms,
#                                  # their FMI 3.0 twins *-fmi3.fmu with the same DLLs (binaries/x86_64-windows)
#                                  # and target/ssp/helideck-frigate.ssp of the two
#   bash build/win64.sh --dll-only # cross-builds the two DLLs only
#   bash build/win64.sh --test     # cross-builds the library's unit tests and runs them under wine64 (the
#                                  # resource-URI forms with their Windows expectations, the model, the FMI layer)
# Toolchain (FMI-NOTES.md "A win64 binary from this Linux machine"): Debian's rustc-web / cargo-web (Rust 1.96,
# in /usr/bin) with the standard library's source (rust-web-src), which `-Z build-std` compiles for the
# x86_64-pc-windows-gnu target, and mingw-w64's gcc as the linker:
#   apt-get install --no-install-recommends rustc-web cargo-web rust-web-src gcc-mingw-w64-x86-64
# Only the libraries are built, without default features: the FMUs need none of the tools crates (clap,
# plotters, rayon, ...). Cargo's output is target/win64/x86_64-pc-windows-gnu/release/<model>.dll (its own
# target folder keeps it apart from the native build: another compiler, another fingerprint): the workspace
# members src/fmus/<model> (packages <model>-fmu) in one cargo call, which writes <model>_fmu.dll; the FMU
# gets target/win64/<model>.dll, that DLL stripped of its symbol table, checked for its 34 FMI 2.0 and 75 FMI 3.0 exports.
set -euo pipefail

cd "$(dirname "${BASH_SOURCE[0]}")/.."
TRIPLE=x86_64-pc-windows-gnu
TARGET_DIR=${HELIDECK_WIN64_TARGET_DIR:-$PWD/target/win64}
# what an FMU ships: the DLL without its COFF symbol table (the exports stay), about a third smaller
DLL=$TARGET_DIR/helideck.dll
SHIP_DLL=$TARGET_DIR/shipmotion.dll
CARGO=${HELIDECK_WIN64_CARGO:-/usr/bin/cargo}
RUSTC=${HELIDECK_WIN64_RUSTC:-/usr/bin/rustc}
LINKER=x86_64-w64-mingw32-gcc

missing=()
[[ -x $CARGO ]] || missing+=(cargo-web)
[[ -x $RUSTC ]] || missing+=(rustc-web)
command -v "$LINKER" >/dev/null || missing+=(gcc-mingw-w64-x86-64)
if [[ -x $RUSTC ]] && [[ ! -d "$("$RUSTC" --print sysroot)/lib/rustlib/src/rust/library" ]]; then
    missing+=(rust-web-src)
fi
if [[ ${#missing[@]} -gt 0 ]]; then
    echo "build/win64.sh: the win64 cross toolchain is missing: apt-get install --no-install-recommends ${missing[*]}" >&2
    exit 1
fi

# RUSTC: /usr/bin/cargo would otherwise run the rustup rustc found first on PATH, which has no Windows std.
# RUSTC_BOOTSTRAP: -Z build-std is unstable; Debian's stable compiler accepts it this way.
CROSS_ENV=(RUSTC="$RUSTC" RUSTC_BOOTSTRAP=1 CARGO_TARGET_X86_64_PC_WINDOWS_GNU_LINKER="$LINKER")

if [[ ${1:-} == --test ]]; then
    WINE=$(command -v wine64 || command -v /usr/lib/wine/wine64 || true)
    [[ -n $WINE ]] || { echo "build/win64.sh --test: wine64 is missing: apt-get install wine64" >&2; exit 1; }
    log=$(mktemp)
    trap 'rm -f "$log"' EXIT
    t0=$EPOCHREALTIME
    env "${CROSS_ENV[@]}" "$CARGO" test --release --locked --lib --no-default-features --no-run \
        -Z build-std=std,panic_unwind,test --target "$TRIPLE" --target-dir "$TARGET_DIR" 2>&1 | tee "$log"
    awk -v a="$t0" -v b="$EPOCHREALTIME" 'BEGIN { printf "win64 unit-test cross build: %.1f s\n", b - a }'
    exe=$(sed -n 's/^ *Executable unittests src\/lib.rs (\(.*\))$/\1/p' "$log" | tail -n 1)
    [[ -f $exe ]] || { echo "build/win64.sh --test: cargo named no unit-test executable" >&2; exit 1; }
    # a folder of its own with the test-only ProcessPrng shim beside the program (tests/wine/bcryptprimitives.c)
    run_dir=$TARGET_DIR/wine-tests
    mkdir -p "$run_dir"
    cp "$exe" "$run_dir/helideck-lib-tests.exe"
    "$LINKER" -shared -O1 -o "$run_dir/bcryptprimitives.dll" tests/wine/bcryptprimitives.c -ladvapi32
    env -u DISPLAY WINEPREFIX="${WINEPREFIX:-$PWD/target/wine-prefix}" WINEDEBUG=-all WINEARCH=win64 \
        WINEDLLOVERRIDES="mscoree,mshtml=" "$WINE" "$run_dir/helideck-lib-tests.exe"
    exit
fi

# Both members in one cross build, without default features (the library without the tools)
t0=$EPOCHREALTIME
env "${CROSS_ENV[@]}" "$CARGO" build --release --locked -p helideck-fmu -p shipmotion-fmu --lib --no-default-features \
    -Z build-std=std,panic_unwind --target "$TRIPLE" --target-dir "$TARGET_DIR"
t1=$EPOCHREALTIME

# ship_dll MODEL: strips MODEL's DLL into $TARGET_DIR/MODEL.dll and checks that it exports the 34 FMI 2.0
# functions and the 75 of FMI 3.0 (one binary, both faces)
ship_dll() {
    local model=$1
    local built=$TARGET_DIR/$TRIPLE/release/${model}_fmu.dll out=$TARGET_DIR/$model.dll
    test -s "$built" || { echo "build/win64.sh: cargo wrote no $built" >&2; exit 1; }
    x86_64-w64-mingw32-strip -o "$out" "$built"
    local table fmi2 fmi3
    table=$(x86_64-w64-mingw32-objdump -p "$out")
    fmi2=$(grep -cE '\]\s+fmi2[A-Za-z0-9]+$' <<<"$table" || true)
    fmi3=$(grep -cE '\]\s+fmi3[A-Za-z0-9]+$' <<<"$table" || true)
    if [[ $fmi2 != 34 || $fmi3 != 75 ]]; then
        echo "build/win64.sh: $out exports $fmi2 FMI 2.0 functions (not 34) and $fmi3 FMI 3.0 ones (not 75)" >&2
        exit 1
    fi
    awk -v f="$out" -v s="$(stat -c %s "$out")" 'BEGIN { printf "%s, %d bytes, 34 fmi2 and 75 fmi3 exports\n", f, s }'
}

awk -v a="$t0" -v b="$t1" 'BEGIN { printf "win64 cross build: %.1f s\n", b - a }'
ship_dll shipmotion
ship_dll helideck

if [[ ${1:-} == --dll-only ]]; then
    exit 0
fi
cargo run --release --locked -- package --win64 "$DLL" --ship-win64 "$SHIP_DLL"

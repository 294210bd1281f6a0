#!/usr/bin/env bash
# The core + CLI test suite under sanitizers (docs/reliability.md "Sanitizers"):
#   scripts/sanitize.sh address [ctest options...]   ASan + UBSan: unit tests, then validation tests
#   scripts/sanitize.sh thread  [ctest options...]   TSan: the tests of the threaded parts (engine thread,
#                                                    TBB assembly, parallel contact)
# Extra options go to ctest (e.g. -R campbell). Both builds use clang-14 without the GUI (RAILFLEX_GUI=OFF).
# The address build is build-fuzz, the same one scripts/fuzz.sh uses (ASan + UBSan with libFuzzer's
# coverage instrumentation, which changes nothing but speed), so the two share one compilation.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
kind="${1:-}"
[ $# -gt 0 ] && shift
common=(-G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O2 -g"
        "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O2 -g" -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14
        -DRAILFLEX_GUI=OFF -DRAILFLEX_BENCH=OFF)
case "$kind" in
  address)
    build="${RAILFLEX_FUZZ_BUILD:-$root/build-fuzz}"
    config=(-DRAILFLEX_FUZZ=ON)
    ;;
  thread)
    build="$root/build-tsan"
    config=(-DRAILFLEX_SANITIZER=thread)
    ;;
  *)
    echo "usage: scripts/sanitize.sh {address|thread} [ctest options...]" >&2
    exit 2
    ;;
esac
export CCACHE_BASEDIR="$root"
[ -f "$build/build.ninja" ] || cmake -S "$root" -B "$build" "${common[@]}" "${config[@]}"
nice -n 5 ninja -C "$build" -j "${RAILFLEX_JOBS:-2}"
export LSAN_OPTIONS="suppressions=$root/tests/lsan.supp"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1"
[ -f "$root/tests/tsan.supp" ] && TSAN_OPTIONS+=":suppressions=$root/tests/tsan.supp"
cd "$build"
status=0
if [ "$kind" = address ]; then
  nice -n 5 ctest -L unit -LE long --output-on-failure -j 1 "$@" || status=1
  nice -n 5 ctest -L validation -LE long --output-on-failure -j 1 "$@" || status=1
else
  nice -n 5 ctest -L unit -LE long -R "${RAILFLEX_TSAN_TESTS:-Engine|Run|Thread|Parallel|Assembl|Campbell|Cancel}" \
    --output-on-failure -j 1 "$@" || status=1
fi
exit $status

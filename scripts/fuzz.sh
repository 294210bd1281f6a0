#!/usr/bin/env bash
# Fuzzing campaign of one reader (docs/reliability.md "Fuzzing"):
#   scripts/fuzz.sh TARGET MINUTES [libFuzzer options...]
#   scripts/fuzz.sh list
# Builds build-fuzz (clang-14, libFuzzer + ASan + UBSan, RAILFLEX_FUZZ=ON, no GUI) when needed and runs
# build-fuzz/bin/fuzz_TARGET for MINUTES on one core, starting from tests/fuzz/corpus/TARGET (the seeds,
# read only) and build-fuzz/fuzz-corpus/TARGET (what earlier campaigns found; new inputs go there).
# A crash leaves build-fuzz/fuzz-findings/TARGET/crash-* (or leak-, timeout-, oom-); replay it with
#   build-fuzz/bin/fuzz_TARGET FILE
# and, once fixed, copy it into tests/fuzz/corpus/TARGET/ so that the default suite replays it.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${RAILFLEX_FUZZ_BUILD:-$root/build-fuzz}"
targets() { ls "$root/tests/fuzz" | sed -n 's/^fuzz_\(.*\)\.cpp$/\1/p'; }
if [ "${1:-}" = "list" ]; then targets; exit 0; fi
if [ $# -lt 2 ]; then
  echo "usage: scripts/fuzz.sh TARGET MINUTES [libFuzzer options...]   (targets: $(targets | tr '\n' ' '))" >&2
  exit 2
fi
target="$1"
minutes="$2"
shift 2
if ! targets | grep -qx "$target"; then
  echo "fuzz.sh: no target '$target'; targets: $(targets | tr '\n' ' ')" >&2
  exit 2
fi
export CCACHE_BASEDIR="$root"
if [ ! -f "$build/build.ninja" ]; then
  cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O2 -g" "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O2 -g" \
    -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 \
    -DRAILFLEX_GUI=OFF -DRAILFLEX_BENCH=OFF -DRAILFLEX_FUZZ=ON
fi
# RAILFLEX_FUZZ_NO_BUILD=1 runs the program as it is (when another ninja works in the same build folder).
[ -n "${RAILFLEX_FUZZ_NO_BUILD:-}" ] || nice -n 5 ninja -C "$build" -j "${RAILFLEX_JOBS:-2}" "fuzz_$target"
corpus="$build/fuzz-corpus/$target"
findings="$build/fuzz-findings/$target"
mkdir -p "$corpus" "$findings"
seeds=("$root/tests/fuzz/corpus/$target")
# The benchmark profiles of ../shared are seeds too where they exist (they stay out of the repository).
case "$target" in
  profile_simpack | profile_miniprof) [ -d "$root/../shared/profiles" ] && seeds+=("$root/../shared/profiles") ;;
esac
# Leaks inside third-party libraries are not ours (tests/lsan.supp); a run of the limits below is a finding:
# more than 10 s for one input, more than 2 GiB resident, or a single allocation above 1 GiB.
export LSAN_OPTIONS="suppressions=$root/tests/lsan.supp"
export ASAN_OPTIONS="${ASAN_OPTIONS:-allocator_may_return_null=0:detect_leaks=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
cd "$findings"
exec nice -n 5 "$build/bin/fuzz_$target" "$corpus" "${seeds[@]}" -max_total_time=$((minutes * 60)) -timeout=10 \
  -rss_limit_mb=2048 -malloc_limit_mb=1024 -max_len=65536 -print_final_stats=1 "$@"

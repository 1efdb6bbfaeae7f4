#!/usr/bin/env bash
# Exploratory fuzzing, apart from the gate: every fuzz target (or the ones named) runs for a wall-time
# budget from a random seed on its committed corpus plus what earlier runs of this command found,
# keeps the new inputs, and saves any crash, leak, hang or OOM as a reproducer.
#
#   bash deploy/fuzz.sh [--minutes M] [--parallel P] [--seed S] [--no-build] [TARGET...]
#
#   --minutes M    wall time per target (default 10)
#   --parallel P   targets run at once (default 1; each uses one core)
#   --seed S       libFuzzer's -seed (default 0: a new random seed each run, printed in the log)
#   --no-build     run the fuzz binaries already in BUILD/bin/fuzz as they are
#
# Builds the sanitizer build first if needed (build-sanitize/, or SANITIZE_BUILD_DIR; clang with
# -DNAOLOOP_FUZZ=ON). Per target, in BUILD/fuzz-work/<target>/: corpus/ (new inputs, kept across runs),
# artifacts/ (reproducers), fuzz.log. Prints one line of figures per target; exits 1 if any target
# found something. A finding becomes a regression seed: fix it, then copy the reproducer into
# tests/fuzz/corpus/<target>/ under a name that says what it holds (ctest -L fuzz replays it and the
# gate, tests/fuzz/run_fuzz.sh, starts from it).
set -uo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${SANITIZE_BUILD_DIR:-$here/build-sanitize}
minutes=10
parallel=1
seed=0
build=1
targets=()
usage() { sed -n '2,/^set -uo/p' "${BASH_SOURCE[0]}" | grep '^#' | sed 's/^# \{0,1\}//'; }
while [ $# -gt 0 ]; do
  case "$1" in
    --minutes) minutes=${2:-}; shift 2 ;;
    --parallel) parallel=${2:-}; shift 2 ;;
    --seed) seed=${2:-}; shift 2 ;;
    --no-build) build=0; shift ;;
    -h | --help) usage; exit 0 ;;
    -*) echo "fuzz: unknown option $1" >&2; usage >&2; exit 2 ;;
    *) targets+=("$1"); shift ;;
  esac
done
# check_whole FLAG VALUE MIN: a whole number of at least MIN, or exit 2 naming the flag.
check_whole() {
  if ! [[ "$2" =~ ^[0-9]+$ ]] || [ "${#2}" -gt 9 ] || [ "$2" -lt "$3" ]; then
    echo "fuzz: $1 must be a whole number from $3 to 999999999, got '$2'" >&2
    exit 2
  fi
}
check_whole --minutes "$minutes" 1
check_whole --parallel "$parallel" 1
check_whole --seed "$seed" 0
corpus_root=$here/tests/fuzz/corpus
if [ ${#targets[@]} = 0 ]; then
  for dir in "$corpus_root"/*/; do targets+=("$(basename "$dir")"); done
fi
for target in "${targets[@]}"; do
  if [ ! -d "$corpus_root/$target" ]; then
    echo "fuzz: no fuzz target '$target' (targets: $(ls "$corpus_root" | tr '\n' ' '))" >&2
    exit 2
  fi
done

if [ $build = 1 ]; then
  if [ ! -f "$build_dir/CMakeCache.txt" ]; then
    cmake -S "$here" -B "$build_dir" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=clang++ -DNAOLOOP_FUZZ=ON >/dev/null
  fi
  echo "fuzz: building the fuzz targets in $build_dir"
  cmake --build "$build_dir" -j "$(nproc)" --target naoloop_fuzz_targets >/dev/null || exit 1
fi
for target in "${targets[@]}"; do
  if [ ! -x "$build_dir/bin/fuzz/$target" ]; then
    echo "fuzz: $build_dir/bin/fuzz/$target is not built" >&2
    exit 2
  fi
done

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$here/tests/fuzz/lsan.supp:print_suppressions=0}

# explore TARGET: one target's run; writes its line of figures to its work folder.
explore() {
  local target=$1 work=$build_dir/fuzz-work/$1
  mkdir -p "$work/corpus" "$work/artifacts"
  local before
  before=$(find "$work/artifacts" -type f | wc -l)
  "$build_dir/bin/fuzz/$target" -seed="$seed" -max_total_time=$((minutes * 60)) -rss_limit_mb=2048 -timeout=60 \
    -max_len=65536 -print_final_stats=1 -artifact_prefix="$work/artifacts/" "$work/corpus" "$corpus_root/$target" \
    >"$work/fuzz.log" 2>&1
  local rc=$?
  local executions per_second used_seed corpus crashes
  executions=$(sed -n 's/^stat::number_of_executed_units: *//p' "$work/fuzz.log" | tail -1)
  per_second=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$work/fuzz.log" | tail -1)
  used_seed=$(sed -n 's/.*Seed: \([0-9]*\).*/\1/p' "$work/fuzz.log" | head -1)
  corpus=$(find "$work/corpus" -type f | wc -l)
  crashes=$(($(find "$work/artifacts" -type f | wc -l) - before))
  local result=ok
  if [ $rc != 0 ] || [ $crashes != 0 ]; then result="FOUND (exit $rc): $work/artifacts/"; fi
  printf '%-28s %6s %10s %8s %12s %8s %7s %s\n' "$target" "${minutes}m" "${executions:-?}" "${per_second:-?}" \
    "${used_seed:-?}" "$corpus" "$crashes" "$result" >"$work/figures.txt"
  cat "$work/figures.txt"
}

echo "fuzz: ${#targets[@]} target(s), $minutes min each, $parallel at a time, in $build_dir/fuzz-work/"
printf '%-28s %6s %10s %8s %12s %8s %7s %s\n' target time executions exec/s seed kept crashes result
running=0
for target in "${targets[@]}"; do
  explore "$target" &
  running=$((running + 1))
  if [ $running -ge "$parallel" ]; then
    wait -n
    running=$((running - 1))
  fi
done
wait
echo "fuzz: all targets, in order:"
found=0
for target in "${targets[@]}"; do
  cat "$build_dir/fuzz-work/$target/figures.txt"
  grep -q ' ok$' "$build_dir/fuzz-work/$target/figures.txt" || found=1
done
exit $found

#!/usr/bin/env bash
# The gate's fuzzing: every target explores a fixed number of inputs from a fixed seed, starting from
# its committed corpus and nothing else, and prints one line of figures per target; exits 1 if any
# target found a crash, a leak, a hang or an OOM.
#
#   bash tests/fuzz/run_fuzz.sh BUILD_DIR [TARGET...]
#
# BUILD_DIR holds bin/fuzz/ (a -DNAOLOOP_FUZZ=ON build). The number of inputs per target is in
# tests/fuzz/gate_runs.txt. What decides the verdict is the same on every machine: libFuzzer's
# -seed=1 and -runs=N instead of a wall-time limit, the committed seeds given in sorted order
# (-seed_inputs; a corpus directory would be read in the filesystem's order), no corpus carried over
# from an earlier run (new inputs stay in memory), -reload=0, and no address randomisation (below). So the same commit gives the same
# executions, new inputs, coverage and verdict on every run; only the seconds differ. (The replay of
# the committed seeds alone is ctest -L fuzz.) Longer, random exploration that keeps what it finds is
# deploy/fuzz.sh. Crash reproducers go to BUILD_DIR/fuzz-gate/<target>/.
set -uo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
build_dir=${1:?usage: run_fuzz.sh BUILD_DIR [TARGET...]}
shift
targets=("$@")
if [ ${#targets[@]} = 0 ]; then
  for dir in "$here"/corpus/*/; do targets+=("$(basename "$dir")"); done
fi

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$here/lsan.supp:print_suppressions=0}

# Without address-space randomisation: libFuzzer files the operands of comparisons it saw (the
# values it later splices into inputs) in a table indexed by the comparing instruction's address, so
# with ASLR each run collides differently and mutates differently (seen: new inputs and coverage
# varied from run to run of the same commit).
no_aslr=()
if setarch "$(uname -m)" -R true 2>/dev/null; then
  no_aslr=(setarch "$(uname -m)" -R)
else
  echo "fuzz: WARNING: setarch -R is refused here; with address randomisation the figures (not the bounds) may vary" >&2
fi

# gate_runs TARGET: the target's number of inputs (a line "TARGET RUNS" of gate_runs.txt).
gate_runs() {
  local runs
  runs=$(awk -v t="$1" '$1 == t { print $2 }' "$here/gate_runs.txt")
  if ! [[ "$runs" =~ ^[1-9][0-9]*$ ]]; then
    echo "fuzz: $here/gate_runs.txt gives no number of inputs for $1" >&2
    exit 2
  fi
  echo "$runs"
}

# final_stat LOG NAME: a figure of libFuzzer's -print_final_stats.
final_stat() { sed -n "s/^stat::$2: *//p" "$1" | tail -1; }

# last_coverage LOG: "cov ft" of the last status line.
last_coverage() {
  grep -E '^#[0-9]+' "$1" | tail -1 | sed -n 's/.* cov: \([0-9]*\) ft: \([0-9]*\).*/\1 \2/p'
}

failed=()
printf '%-28s %8s %6s %5s %6s %6s %7s %5s %s\n' target inputs seeds new cov ft crashes s result
for target in "${targets[@]}"; do
  binary=$build_dir/bin/fuzz/$target
  work=$build_dir/fuzz-gate/$target
  rm -rf "$work"
  mkdir -p "$work/artifacts"
  log=$work/fuzz.log
  runs=$(gate_runs "$target") || exit 2
  # libFuzzer reads the list as it is: no newline at its end (it would be part of the last name).
  printf '%s' "$(find "$here/corpus/$target" -type f | LC_ALL=C sort | paste -sd, -)" >"$work/seeds.txt"
  seeds=$(find "$here/corpus/$target" -type f | wc -l)
  start=$SECONDS
  "${no_aslr[@]}" "$binary" -seed=1 -runs="$runs" -reload=0 -seed_inputs=@"$work/seeds.txt" -rss_limit_mb=2048 -timeout=60 \
    -max_len=65536 -print_final_stats=1 -artifact_prefix="$work/artifacts/" >"$log" 2>&1
  rc=$?
  seconds=$((SECONDS - start))
  executions=$(final_stat "$log" number_of_executed_units)
  new=$(final_stat "$log" new_units_added)
  read -r cov ft <<<"$(last_coverage "$log")"
  crashes=$(find "$work/artifacts" -type f | wc -l)
  loaded=$(sed -n 's/^INFO: seed corpus: files: \([0-9]*\).*/\1/p' "$log" | head -1)
  if [ "${loaded:-0}" != "$seeds" ]; then
    result="FAILED (libFuzzer read ${loaded:-no} of the $seeds seeds; see $log)"
    failed+=("$target")
  elif [ $rc = 0 ] && [ "$crashes" = 0 ]; then
    result=ok
  else
    result="FAILED (exit $rc; see $log)"
    failed+=("$target")
  fi
  printf '%-28s %8s %6s %5s %6s %6s %7s %5s %s\n' "$target" "${executions:-?}" "$seeds" "${new:-?}" "${cov:-?}" \
    "${ft:-?}" "$crashes" "$seconds" "$result"
done
if [ ${#failed[@]} != 0 ]; then
  echo "fuzz: ${#failed[@]} target(s) failed: ${failed[*]}" >&2
  for target in "${failed[@]}"; do
    echo "--- $target ---" >&2
    grep -m1 -A30 -E '^==[0-9]+==ERROR|runtime error|^==[0-9]+== ERROR|deadly signal|timeout' \
      "$build_dir/fuzz-gate/$target/fuzz.log" >&2
    echo "reproduce: $build_dir/bin/fuzz/$target $build_dir/fuzz-gate/$target/artifacts/*" >&2
  done
  exit 1
fi

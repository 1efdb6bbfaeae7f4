#!/usr/bin/env bash
# Runs every fuzz target for a bounded time on a copy of its committed seed corpus and prints one
# line of figures per target; exits 1 if any target found a crash, a leak, a hang or an OOM.
#
#   bash tests/fuzz/run_fuzz.sh BUILD_DIR [SECONDS_PER_TARGET] [TARGET...]
#
# BUILD_DIR holds bin/fuzz/ (a -DNAOLOOP_FUZZ=ON build). New inputs and crash reproducers go to
# BUILD_DIR/fuzz-work/<target>/ (the committed corpus is never written).
set -uo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
build_dir=${1:?usage: run_fuzz.sh BUILD_DIR [SECONDS] [TARGET...]}
seconds=${2:-15}
shift $(( $# >= 2 ? 2 : $# ))
targets=("$@")
if [ ${#targets[@]} = 0 ]; then
  for dir in "$here"/corpus/*/; do targets+=("$(basename "$dir")"); done
fi

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$here/lsan.supp:print_suppressions=0}

failed=()
printf '%-28s %10s %8s %8s %s\n' target executions corpus crashes result
for target in "${targets[@]}"; do
  binary=$build_dir/bin/fuzz/$target
  work=$build_dir/fuzz-work/$target
  mkdir -p "$work/corpus" "$work/artifacts"
  log=$work/fuzz.log
  "$binary" -max_total_time="$seconds" -rss_limit_mb=2048 -timeout=10 -max_len=65536 -print_final_stats=1 \
    -artifact_prefix="$work/artifacts/" "$work/corpus" "$here/corpus/$target" >"$log" 2>&1
  rc=$?
  executions=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  corpus=$(find "$work/corpus" "$here/corpus/$target" -type f | wc -l)
  crashes=$(find "$work/artifacts" -type f | wc -l)
  if [ $rc = 0 ] && [ "$crashes" = 0 ]; then
    result=ok
  else
    result="FAILED (exit $rc; see $log)"
    failed+=("$target")
  fi
  printf '%-28s %10s %8s %8s %s\n' "$target" "${executions:-?}" "$corpus" "$crashes" "$result"
done
if [ ${#failed[@]} != 0 ]; then
  echo "fuzz: ${#failed[@]} target(s) failed: ${failed[*]}" >&2
  for target in "${failed[@]}"; do
    echo "--- $target ---" >&2
    grep -m1 -A30 -E '^==[0-9]+==ERROR|runtime error|^==[0-9]+== ERROR|deadly signal|timeout' \
      "$build_dir/fuzz-work/$target/fuzz.log" >&2
  done
  exit 1
fi

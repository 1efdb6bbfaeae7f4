#!/usr/bin/env bash
# Checks that every C++ source of the project follows .clang-format (ctest runs it as format_check).
#   bash deploy/check-format.sh          report files that differ (exit 1 if any)
#   bash deploy/check-format.sh --fix    reformat them in place
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$here"
clang_format=${CLANG_FORMAT:-clang-format}
if ! command -v "$clang_format" >/dev/null; then
  echo "check-format: $clang_format not found (bash deploy/setup.sh deps installs it)" >&2
  exit 2
fi
mapfile -t files < <(find common services tests -type f \( -name '*.cpp' -o -name '*.h' \) \
  -not -path '*/node_modules/*' | sort)
if [ "${1:-}" = --fix ]; then
  "$clang_format" -i "${files[@]}"
  echo "check-format: formatted ${#files[@]} files"
  exit 0
fi
# One clang-format for every file (one process per file took minutes on a loaded machine): with
# --dry-run --Werror it names each line to change as "<file>:<line>:<col>: error: ...".
report=$("$clang_format" --dry-run --Werror "${files[@]}" 2>&1 >/dev/null || true)
mapfile -t bad < <(printf '%s\n' "$report" | grep -oE '^[^:]+:[0-9]+:[0-9]+: error' | cut -d: -f1 | sort -u)
if [ -n "$report" ] && [ ${#bad[@]} -eq 0 ]; then
  echo "check-format: $clang_format failed: $report" >&2
  exit 2
fi
if [ ${#bad[@]} -gt 0 ]; then
  echo "check-format: ${#bad[@]} of ${#files[@]} files differ from .clang-format (fix: bash deploy/check-format.sh --fix):" >&2
  printf '  %s\n' "${bad[@]}" >&2
  exit 1
fi
echo "check-format: ${#files[@]} files follow .clang-format"

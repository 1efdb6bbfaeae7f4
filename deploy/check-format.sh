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
bad=()
for f in "${files[@]}"; do
  if ! "$clang_format" --dry-run --Werror "$f" >/dev/null 2>&1; then bad+=("$f"); fi
done
if [ ${#bad[@]} -gt 0 ]; then
  echo "check-format: ${#bad[@]} of ${#files[@]} files differ from .clang-format (fix: bash deploy/check-format.sh --fix):" >&2
  printf '  %s\n' "${bad[@]}" >&2
  exit 1
fi
echo "check-format: ${#files[@]} files follow .clang-format"

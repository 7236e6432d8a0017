#!/usr/bin/env bash
# Checks that every tracked C++ file (.h, .cc) follows .clang-format: clang-format --dry-run
# --Werror, exit 1 listing the files that would change.  Formats nothing.
set -euo pipefail
cd "$(dirname "$0")/.."
clang_format=${CLANG_FORMAT:-clang-format}
command -v "$clang_format" > /dev/null || { echo "check_format: $clang_format not found"; exit 2; }
failed=()
while IFS= read -r -d '' f; do
  "$clang_format" --dry-run --Werror --style=file "$f" 2> /dev/null || failed+=("$f")
done < <(git ls-files -z -- '*.h' '*.cc')
if [ ${#failed[@]} -gt 0 ]; then
  printf 'check_format: not formatted: %s\n' "${failed[@]}"
  echo "check_format: ${#failed[@]} file(s); see: $clang_format --dry-run --style=file FILE"
  exit 1
fi
echo "check_format: all tracked .h/.cc files follow .clang-format"

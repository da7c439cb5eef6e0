#!/usr/bin/env bash
# Every C++ file of the tree is formatted as .clang-format says (clang-format 14, Debian
# bookworm). To fix: clang-format -i FILE (or the list this prints).
set -euo pipefail
cd "${HEXAPOD_SOURCE_DIR:-$(dirname "$0")/..}"
if ! git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  echo "not a git checkout: nothing to check"
  exit 0
fi
command -v clang-format >/dev/null || { echo "FAIL: clang-format is not installed (scripts/install-deps.sh)"; exit 1; }
report=$(git ls-files -z '*.cpp' '*.h' | xargs -0 clang-format --dry-run -Werror 2>&1 || true)
bad=$(printf '%s\n' "$report" | sed -n 's/^\([^:]*\):[0-9]*:[0-9]*: error: code should be clang-formatted.*/\1/p' | sort -u)
if [ -n "$bad" ]; then
  echo "FAIL: $(echo "$bad" | wc -l) files not formatted (clang-format -i $(echo $bad))"
  exit 1
fi
printf '%s\n' "$report" | grep -q "error" && { echo "FAIL: clang-format: $report" | head -5; exit 1; }
echo "PASS: $(git ls-files '*.cpp' '*.h' | wc -l) files formatted"

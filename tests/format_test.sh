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
bad=()
while IFS= read -r f; do
  clang-format --dry-run -Werror "$f" >/dev/null 2>&1 || bad+=("$f")
done < <(git ls-files '*.cpp' '*.h')
if [ ${#bad[@]} -gt 0 ]; then
  echo "FAIL: ${#bad[@]} files not formatted (clang-format -i ${bad[*]})"
  exit 1
fi
echo "PASS: $(git ls-files '*.cpp' '*.h' | wc -l) files formatted"

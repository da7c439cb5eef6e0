#!/usr/bin/env bash
# The tree points nowhere outside itself: no issue numbers, no paths of a development machine,
# no notes that live outside the repository, in any tracked text file (CHANGELOG.md may name
# what it likes). Run from anywhere in the checkout.
set -euo pipefail
cd "${HEXAPOD_SOURCE_DIR:-$(dirname "$0")/..}"
if ! git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  echo "not a git checkout: nothing to check"
  exit 0
fi
pattern='\b[Ii]ssues? [0-9]+\b|/work/|DESIGN-NOTES|STYLE\.md|\.\./shared'
hits=$(git grep -n -I -E "$pattern" -- ':!*.lcmlog' ':!CHANGELOG.md' ':!tests/tree_hygiene_test.sh' || true)
if [ -n "$hits" ]; then
  echo "FAIL: references outside the repository:"
  echo "$hits"
  exit 1
fi
echo "PASS: $(git ls-files | wc -l) tracked files point nowhere outside the tree"

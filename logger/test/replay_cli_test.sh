#!/usr/bin/env bash
# Tests `hexapod-log replay` as a command on the golden logs: exit 0 and the speed-up line
# for each; a changed gait parameter (a copy of the config) exits 1 with the first
# divergence, so does the touch-down wait turned off; --write writes a log that replays; bad
# flags fail.
set -euo pipefail
bin=${HEXAPOD_BIN:?}
src=${HEXAPOD_SOURCE_DIR:?}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

for log in "$src"/tests/data/*.lcmlog; do
  out=$("$bin/hexapod-log" replay "$log") || fail "$log: exit $? $out"
  echo "$out"
  grep -q " 0 diverged" <<<"$out" || fail "$log: $out"
  grep -qE "x real time" <<<"$out" || fail "no speed-up line"
done

sed 's/^foot_height = .*/foot_height = 0.0200/' "$src/config/tigerbug.toml" >"$work/changed.toml"
grep -q "foot_height = 0.0200" "$work/changed.toml" || fail "config edit did not apply"
set +e
out=$("$bin/hexapod-log" --config "$work/changed.toml" replay "$src/tests/data/walk_straight.lcmlog")
rc=$?
set -e
echo "$out"
[ "$rc" -eq 1 ] || fail "changed foot height: exit $rc, expected 1"
grep -qE "first divergence: tick [0-9]+: position_leg[1-6]_(hip|knee|ankle): logged .* recomputed" <<<"$out" ||
  fail "no divergence report: $out"

"$bin/hexapod-log" --config "$work/changed.toml" replay "$src/tests/data/walk_straight.lcmlog" \
  --write "$work/rewritten.lcmlog" >/dev/null || true
"$bin/hexapod-log" --config "$work/changed.toml" replay "$work/rewritten.lcmlog" >/dev/null ||
  fail "the rewritten log does not replay with the config it was written with"

# The golden walk waited for touch-downs: replayed as if the controller had not (the paper's
# fixed timing), it diverges at the first wait; with the recorded settings it does not.
set +e
out=$("$bin/hexapod-log" replay "$src/tests/data/walk_straight.lcmlog" --touchdown-timeout 0)
rc=$?
set -e
[ "$rc" -eq 1 ] || fail "touch-down wait off: exit $rc, expected 1: $out"
"$bin/hexapod-log" replay "$src/tests/data/walk_straight.lcmlog" --touchdown-timeout 0.2 \
  --touchdown-tolerance 0.001 >/dev/null || fail "explicit default touch-down settings diverge"

# paper_flags was recorded with non-default flags: it replays with none (the settings are in
# its HEXAPOD_GAIT_CONFIG), and a flag given here overrides the log's value.
out=$("$bin/hexapod-log" replay "$src/tests/data/paper_flags.lcmlog") || fail "paper_flags: $out"
grep -q "settings: from the log's HEXAPOD_GAIT_CONFIG" <<<"$out" || fail "settings not from the log: $out"
if "$bin/hexapod-log" replay "$src/tests/data/paper_flags.lcmlog" --recentre >/dev/null; then
  fail "--recentre did not override the log's recentre = false"
fi

if "$bin/hexapod-log" replay "$src/tests/data/turn.lcmlog" --tolerance -1 2>/dev/null; then
  fail "negative tolerance accepted"
fi
if "$bin/hexapod-log" replay "$work/missing.lcmlog" 2>/dev/null; then fail "missing log accepted"; fi
echo "replay_cli_test: all passed"

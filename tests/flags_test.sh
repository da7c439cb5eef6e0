#!/usr/bin/env bash
# Tests bus/flags.h on the real programs: every floating-point flag of every program (read
# from its --help) refuses nan, inf and -inf with a non-zero exit and an error naming the
# flag, before the program starts doing anything.
set -euo pipefail
bin=${HEXAPOD_BIN:?}
src=${HEXAPOD_SOURCE_DIR:?}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

log="$src/tests/data/walk_straight.lcmlog"
# Each program, with the subcommand and arguments it needs to reach its flags.
commands=(
  "hexapod-gait"
  "hexapod-sim"
  "hexapod-servo"
  "hexapod-servo-emu"
  "hexapod-teleop"
  "hexapod-view"
  "hexapod-pose-cmd"
  "hexapod-launch sim"
  "hexapod-twin-compare"
  "hexapod-mission-report $log"
  "hexapod-gait-offline"
  "hexapod-kin fk 1 0 0 0"
  "hexapod-kin ik 1 0.2 0 -0.1"
  "hexapod-log record"
  "hexapod-log replay $log"
  "hexapod-log export $log"
  "hexapod-log plot $log"
  "hexapod-sweep"
)

checked=0
failures=0
for entry in "${commands[@]}"; do
  read -r -a cmd <<<"$entry"
  flags=$("$bin/${cmd[0]}" "${cmd[@]:1}" --help | grep -oE '^ +(-[a-zA-Z],)?--[a-z0-9-]+ FLOAT' |
          grep -oE -- '--[a-z0-9-]+' || true)
  for flag in $flags; do
    for value in nan inf -inf; do
      rc=0
      timeout 10 "$bin/${cmd[0]}" "${cmd[@]:1}" "$flag" "$value" >"$work/out" 2>&1 || rc=$?
      checked=$((checked + 1))
      if [ "$rc" -eq 0 ] || [ "$rc" -eq 124 ] || ! grep -q -- "$flag" "$work/out"; then
        echo "FAIL: ${cmd[*]} $flag $value: exit $rc: $(head -c 200 "$work/out")"
        failures=$((failures + 1))
      fi
    done
  done
done
echo "checked $checked (flag, value) pairs, $failures accepted"
# The list above must reach the flags: a program whose --help lost its FLOAT options would
# otherwise pass by checking nothing.
[ "$checked" -ge 100 ] || { echo "FAIL: only $checked pairs checked"; exit 1; }
[ "$failures" -eq 0 ]

#!/usr/bin/env bash
# Prints the latency of the command path on loopback, run by hand (figures, not a test):
#   teleop command published -> joint command published -> goal on the (emulated) servo bus
# It runs teleop (script), hexapod-gait (wall clock, 50 Hz) and hexapod-servo on the bus
# emulator inside a private network namespace, records the bus, and measures from the log:
#   a) teleop utime (its publish time) -> utime of the first joint command naming that seq
#   b) joint command utime -> utime of the first hardware joint state whose cmd_tick is that
#      command's: the driver wrote it with a Sync Write and read the servos back (an upper
#      bound of "written to the bus").
# With KEY (hexapod-key new --out KEY), teleop, controller and driver sign and verify.
# Usage: launch/measure_latency.sh [SECONDS [KEY]]   (needs a build in build/)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
if [ -z "${HEXAPOD_IN_NETNS:-}" ]; then
  export HEXAPOD_IN_NETNS=1
  exec "$root/tools/netns-run" "$0" "$@"
fi
secs=${1:-20}
auth=()
[ -n "${2:-}" ] && auth=(--key "$(cd "$(dirname "$2")" && pwd)/$(basename "$2")")
bin="$root/build/bin"
work=$(mktemp -d)
trap 'kill $(jobs -p) 2>/dev/null || true; wait 2>/dev/null || true; rm -rf "$work"' EXIT
printf '0 stand\n1 walk vx=0.03\n600 end\n' >"$work/walk.txt"
"$bin/hexapod-servo-emu" --link "$work/tty" >/dev/null 2>&1 &
"$bin/hexapod-log" record --dir "$work" --file l.lcmlog -q &
logger=$!
"$bin/hexapod-servo" --port "$work/tty" --ramp-time 1 --quiet "${auth[@]}" &
"$bin/hexapod-gait" --auto-stand "${auth[@]}" >/dev/null 2>&1 &
"$bin/hexapod-teleop" --script "$work/walk.txt" --quiet "${auth[@]}" >/dev/null 2>&1 &
sleep "$secs"
kill -INT $(jobs -p | grep -v "^$logger$") 2>/dev/null || true
sleep 1
kill -INT "$logger"; wait "$logger" || true

"$bin/hexapod-log" export "$work/l.lcmlog" --channel HEXAPOD_TELEOP --format csv >"$work/teleop.csv"
"$bin/hexapod-log" export "$work/l.lcmlog" --channel HEXAPOD_JOINT_CMD --format csv >"$work/cmd.csv"
"$bin/hexapod-log" export "$work/l.lcmlog" --channel HEXAPOD_JOINT_STATE --format csv >"$work/state.csv"
col() { head -1 "$1" | tr ',' '\n' | grep -nx "$2" | cut -d: -f1; }
percentiles() {  # stdin: one number (ms) per line
  sort -g | awk '{ v[NR] = $1 } END { if (NR == 0) { print "no samples"; exit }
    printf "median %.2f ms, p99 %.2f ms, max %.2f ms (%d samples)\n", v[int((NR + 1) / 2)], v[int(NR * 0.99 + 0.999)], v[NR], NR }'
}
echo "a) teleop published -> joint command published:"
awk -F, -v ts="$(col "$work/teleop.csv" seq)" -v tu="$(col "$work/teleop.csv" utime)" \
    -v cs="$(col "$work/cmd.csv" teleop_seq)" -v cu="$(col "$work/cmd.csv" utime)" '
  FNR == 1 { next }
  FILENAME == ARGV[1] { pub[$ts] = $tu; next }
  ($cs in pub) && !($cs in seen) { seen[$cs] = 1; printf "%.3f\n", ($cu - pub[$cs]) / 1000 }' \
  "$work/teleop.csv" "$work/cmd.csv" | percentiles
echo "b) joint command published -> goal written and read back by the servo driver:"
awk -F, -v ct="$(col "$work/cmd.csv" tick)" -v cu="$(col "$work/cmd.csv" utime)" \
    -v src="$(col "$work/state.csv" source)" -v st="$(col "$work/state.csv" cmd_tick)" -v su="$(col "$work/state.csv" utime)" '
  FNR == 1 { next }
  FILENAME == ARGV[1] { sent[$ct] = $cu; next }
  $src == 2 && ($st in sent) && !($st in seen) { seen[$st] = 1; printf "%.3f\n", ($su - sent[$st]) / 1000 }' \
  "$work/cmd.csv" "$work/state.csv" | percentiles

#!/usr/bin/env bash
# fuzz_stack.sh [--clock wall|lockstep] [--count N] [--rate HZ] [--keep DIR]: the whole stack
# under hostile input.
#
# Starts the simulator, the controller (walking, from a scripted teleop), the servo driver on
# the emulated bus, a teleop that follows the simulator's clock, the viewer (on a private
# Xvfb), the twin comparer and the logger. --clock wall (default): the controller on its own
# timer, driven by a wall-clock teleop, with a second, sim-clock teleop beside it; --clock
# lockstep: simulator and controller in lockstep, driven by the sim-clock teleop (the main
# job's set-up). Then hexapod-bus-fuzz floods every channel
# that one of them subscribes to, first with the boundary sweep (every 4-byte window at each
# int32 boundary, every truncation), then with N random mutations of every kind. Afterwards
# every process must still be running, stop cleanly on SIGINT, and the controller must have
# published only finite joint commands within the limits; the log tools must read the
# recorded log (hostile messages and all) without crashing.
#
# CI runs it with a short count (ctest: fuzz_stack_test); the benchmark is --count 1000000.
# Run inside a private network namespace (tools/netns-run; ctest does this itself).
set -euo pipefail
count=20000
rate=20000
keep=""
clock=wall
while [ $# -gt 0 ]; do
  case "$1" in
    --clock) clock=$2; shift ;;
    --count) count=$2; shift ;;
    --rate) rate=$2; shift ;;
    --keep) keep=$2; shift ;;
    *) echo "usage: fuzz_stack.sh [--clock wall|lockstep] [--count N] [--rate HZ] [--keep DIR]" >&2; exit 2 ;;
  esac
  shift
done
bin=${HEXAPOD_BIN:-$(cd "$(dirname "$0")/../.." && pwd)/build/bin}
src=${HEXAPOD_SOURCE_DIR:-$(cd "$(dirname "$0")/../.." && pwd)}
work=$(mktemp -d)
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill -KILL "$p" 2>/dev/null || true; done
  wait 2>/dev/null || true
  if [ -n "$keep" ]; then mkdir -p "$keep" && cp -r "$work"/. "$keep"/; fi
  rm -rf "$work"
}
trap cleanup EXIT
fail() { echo "FAIL: $*"; exit 1; }

# The processes under test, by name.
declare -A pid
start() {  # start NAME COMMAND...: runs it in the background, output in $work/NAME.log
  local name=$1; shift
  "$@" >"$work/$name.log" 2>&1 &
  pid[$name]=$!
  pids+=($!)
}

printf "0 stand\n2 walk vx=0.02\n100000 end\n" >"$work/walk.txt"
Xvfb -displayfd 3 -screen 0 640x480x24 -nolisten tcp 3>"$work/display" >"$work/xvfb.log" 2>&1 &
pids+=($!)
for _ in $(seq 50); do [ -s "$work/display" ] && break; sleep 0.1; done
[ -s "$work/display" ] || fail "Xvfb did not start"

start emu "$bin/hexapod-servo-emu" --link "$work/tty" --spread 100
start logger "$bin/hexapod-log" record --dir "$work" --file fuzz.lcmlog --quiet
case "$clock" in
  wall)
    start sim "$bin/hexapod-sim" --speed 1 --summary "$work/sim.json"
    start gait "$bin/hexapod-gait"
    start teleop "$bin/hexapod-teleop" --script "$work/walk.txt" --sender teleop-under-fuzz
    start sim_clock_teleop "$bin/hexapod-teleop" --script "$work/walk.txt" --sim-clock \
      --sender teleop-sim-clock ;;
  lockstep)
    start gait "$bin/hexapod-gait" --lockstep
    sleep 0.5  # subscribed before the simulator's first state
    start sim "$bin/hexapod-sim" --lockstep --speed 1 --summary "$work/sim.json"
    start teleop "$bin/hexapod-teleop" --script "$work/walk.txt" --sim-clock \
      --sender teleop-under-fuzz ;;
  *) fail "--clock wall or lockstep, not $clock" ;;
esac
for _ in $(seq 50); do [ -e "$work/tty" ] && break; sleep 0.1; done
start servo "$bin/hexapod-servo" --port "$work/tty" --ramp-time 1
start twin "$bin/hexapod-twin-compare" --report-every 3600 --json "$work/twin.json"
# In a sanitizer build the viewer's leak check is off, as in hexapod_view_test: Mesa's llvmpipe
# (dlclosed before the check, so its frames show as unknown) and SDL's D-Bus connection keep
# about 1 MB that they never free. With the driver kept loaded (LD_PRELOAD) every reported
# allocation is inside swrast_dri.so or libdbus-1.so; the viewer's own code is leak-checked by
# its unit tests.
DISPLAY=":$(cat "$work/display")" ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0" \
  start viewer "$bin/hexapod-view" --width 320 --height 240 --fps 20
sleep 4  # standing up, walking, servo ramp done

channels=(HEXAPOD_TELEOP HEXAPOD_JOINT_STATE HEXAPOD_IMU HEXAPOD_JOINT_CMD HEXAPOD_SIM_TRUTH
          HEXAPOD_GAIT_STATUS)
total=0
bad=0
for ch in "${channels[@]}"; do
  for mode in sweep mixed; do
    rc=0
    "$bin/hexapod-bus-fuzz" --channel "$ch" --mode "$mode" --count "$count" --rate "$rate" \
      --sender teleop-under-fuzz --settle 0.5 --json "$work/$ch.$mode.json" \
      >"$work/fuzz.$ch.$mode.log" 2>&1 || rc=$?
    [ "$rc" -le 1 ] || fail "hexapod-bus-fuzz failed on $ch: $(cat "$work/fuzz.$ch.$mode.log")"
    [ "$rc" -eq 0 ] || bad=$((bad + 1))
    sent=$(grep -o '"sent":[0-9]*' "$work/$ch.$mode.json" | cut -d: -f2)
    total=$((total + sent))
    printf "%-20s %-5s sent %8d  %s\n" "$ch" "$mode" "$sent" \
      "$(grep -o '"joint_commands":{[^}]*}' "$work/$ch.$mode.json")"
  done
  for name in "${!pid[@]}"; do
    kill -0 "${pid[$name]}" 2>/dev/null || fail "$name died during the flood of $ch ($(tail -3 "$work/$name.log"))"
  done
done

# Each process stops cleanly: exit 0 on SIGINT, not a signal. The logger last.
crashes=0
for name in viewer twin servo sim_clock_teleop teleop gait sim emu logger; do
  [ -n "${pid[$name]:-}" ] || continue
  kill -INT "${pid[$name]}" 2>/dev/null || true
  rc=0
  wait "${pid[$name]}" || rc=$?
  if [ "$rc" -ne 0 ]; then
    echo "FAIL: $name exited with $rc after the flood: $(tail -3 "$work/$name.log")"
    crashes=$((crashes + 1))
  fi
done

# The controller's rejects by reason, from its last status (the final report of the last
# channel flooded), the simulator's and the servo driver's counters.
echo "controller rejects: $(grep -o '"controller_rejects":{[^}]*}' "$work/HEXAPOD_GAIT_STATUS.mixed.json" || echo none)"
echo "servo driver: $(grep -o '"servo_driver":{[^}]*}' "$work/HEXAPOD_GAIT_STATUS.mixed.json" || echo none)"
echo "simulator: $(tr -d '\n ' <"$work/sim.json" | grep -o '"commands":{[^}]*}')"

# The log tools read the recorded log, hostile messages included: an exit code, never a signal.
log="$work/fuzz.lcmlog"
tool_fail=0
run_tool() {  # run_tool OKCODES NAME ARGS...: OKCODES like "0 1 3"
  local ok=$1 name=$2; shift 2
  local rc=0
  "$@" >"$work/tool.$name.out" 2>&1 || rc=$?
  if ! [[ " $ok " == *" $rc "* ]]; then
    echo "FAIL: $name exited with $rc on the fuzzed log: $(tail -2 "$work/tool.$name.out")"
    tool_fail=$((tool_fail + 1))
  fi
}
run_tool "0" summary "$bin/hexapod-log" summary "$log"
for ch in "${channels[@]}" HEXAPOD_SERVO_STATUS; do
  run_tool "0" "export_$ch" "$bin/hexapod-log" export "$log" --channel "$ch" --format csv
  run_tool "0" "export_json_$ch" "$bin/hexapod-log" export "$log" --channel "$ch" --format jsonl
done
run_tool "0" plot "$bin/hexapod-log" plot "$log" --out "$work/plots"
run_tool "0 1 3" replay "$bin/hexapod-log" replay "$log"
run_tool "0" mission_report "$bin/hexapod-mission-report" "$log"

echo "sent $total hostile messages over ${#channels[@]} channels; $crashes processes failed to stop cleanly; $bad floods saw a bad joint command; $tool_fail log tools failed"
[ "$crashes" -eq 0 ] && [ "$bad" -eq 0 ] && [ "$tool_fail" -eq 0 ] || exit 1
echo "PASS"

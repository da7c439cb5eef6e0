#!/usr/bin/env bash
# End to end, the runtime swap: while the controller (wall clock) walks the simulator, the
# servo driver starts on the emulated bus and takes over bumplessly; the simulator stops
# and the controller does not notice; the simulator comes back and the servo driver stops.
# Across all of it the controller's ticks are unbroken and no commanded step exceeds the
# servo's one-tick travel. While both backends run, their divergence is measured.
source "$(dirname "$0")/lib.sh"
cfg="$src/config/tigerbug.toml"
printf "0 stand\n1 walk vx=0.03\n60 end\n" >"$work/walk.txt"   # teleop keeps publishing until killed

"$bin/hexapod-servo-emu" --link "$work/tty" --state-file "$work/emu.json" --spread 100 >"$work/emu.log" 2>&1 &
"$bin/hexapod-log" record --dir "$work" --file swap.lcmlog >"$work/logger.log" 2>&1 &
logger=$!
"$bin/hexapod-sim" --speed 1 >"$work/sim1.log" 2>&1 &
sim=$!
"$bin/hexapod-gait" >"$work/gait.log" 2>&1 &
gait=$!
"$bin/hexapod-teleop" --script "$work/walk.txt" >"$work/teleop.log" 2>&1 &
teleop=$!
sleep 5                                                  # walking the simulator
"$bin/hexapod-servo" --port "$work/tty" --ramp-time 1 >"$work/servo.log" 2>&1 &
servo=$!
sleep 1.5                                                # the takeover ramp (1 s) is done
"$bin/hexapod-twin-compare" --duration 3 --report-every 10 --json "$work/twin.json" >"$work/twin.log" 2>&1 &
twin=$!
sleep 3                                                  # both backends
wait "$twin" || true
kill -INT "$sim"; wait "$sim" || true                   # hardware only
sleep 3
"$bin/hexapod-sim" --speed 1 >"$work/sim2.log" 2>&1 &   # the simulator comes back
sim=$!
sleep 2
kill -INT "$servo"; wait "$servo" || true               # simulator only again
sleep 2
kill -0 "$gait" || fail "the controller died"
kill -INT "$teleop" "$gait" "$sim"
wait "$teleop" "$gait" "$sim" || true
kill -INT "$logger"; wait "$logger" || true

cat "$work/twin.log"
grep -E "ramp|track|start" "$work/servo.log" | head -5 || true
check_joint_cmds "$work/swap.lcmlog" "$(max_joint_step)" || fail "controller ticks broken or a step too large"
"$bin/hexapod-log" export "$work/swap.lcmlog" --channel HEXAPOD_SERVO_STATUS --format jsonl >"$work/servo_status.jsonl"
grep -q '"state":"ramping"' "$work/servo_status.jsonl" || fail "the servo driver never ramped"
grep -q '"state":"tracking"' "$work/servo_status.jsonl" || fail "the servo driver never tracked the controller"
"$bin/hexapod-log" export "$work/swap.lcmlog" --channel HEXAPOD_JOINT_STATE --format csv >"$work/states.csv"
hw=$(awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "source") s = i; next } $s == 2 { n++ } END { print n + 0 }' "$work/states.csv")
[ "$hw" -gt 50 ] || fail "only $hw hardware joint states"
# The measured comparison (simulator interpolated at the hardware's sample instants); the
# pairing by command tick is printed beside it.
grep -h "commands:" "$work/sim1.log" || true
samples=$(sed -n 's/^twin measured: \([0-9]*\) samples.*/\1/p' "$work/twin.log" | tail -1)
[ "${samples:-0}" -gt 20 ] || fail "twin comparer measured only ${samples:-0} hardware samples"
echo "PASS: swap with unbroken ticks; $hw hardware states; twin: $(tr -d '\n ' <"$work/twin.json" | cut -c1-120)"

#!/usr/bin/env bash
# End to end, a leg lost on the servo bus: the servo emulator on a pty, the servo driver with
# --fault-action report (the launch profiles' setting: a lost servo is reported and the
# others keep following commands), the controller and a teleop script walking forward.
# Mid-walk the emulator mutes leg 3's three servos. The controller must mark leg 3 failed
# ("servos not answering"), switch to the five-leg gait five-3, and every joint command it
# publishes from start to end must be finite, inside the description's joint limits and no
# more than the servo's one-tick travel from the previous one.
source "$(dirname "$0")/lib.sh"
cfg="$src/config/tigerbug.toml"
leg=3
printf "0 stand\n4 walk vx=0.04\n60 end\n" >"$work/walk.txt"  # teleop keeps publishing until killed

"$bin/hexapod-servo-emu" --link "$work/tty" --control "$work/ctl" >"$work/emu.log" 2>&1 &
for _ in $(seq 200); do [ -e "$work/tty" ] && [ -p "$work/ctl" ] && break; sleep 0.05; done
[ -e "$work/tty" ] || fail "no emulator pty: $(cat "$work/emu.log")"
exec 3>"$work/ctl"  # held open: the emulator reads one command per line
"$bin/hexapod-log" record -q --dir "$work" --file five.lcmlog \
  --channels 'HEXAPOD_(JOINT_CMD|GAIT_STATUS|SERVO_STATUS)' >"$work/logger.log" 2>&1 &
logger=$!
# --reply-margin-us: on a loaded machine the emulator answers late (as in servo_process_test);
# starved long enough, every servo is lost and the driver starts up again, and then
# --allow-missing lets it go on without the muted leg instead of waiting for it.
"$bin/hexapod-servo" --port "$work/tty" --ramp-time 0.5 --fault-action report \
  --reply-margin-us 20000 --allow-missing >"$work/servo.log" 2>&1 &
servo=$!
"$bin/hexapod-gait" >"$work/gait.log" 2>&1 &
gait=$!
"$bin/hexapod-teleop" --script "$work/walk.txt" >"$work/teleop.log" 2>&1 &
teleop=$!
sleep 8                                      # up (2 s rise, feet re-placed), then walking
echo "mute $leg" >&3
sleep 5                                      # lost, detected, five-leg gait, walking on
kill -0 "$gait" || fail "the controller died: $(tail -5 "$work/gait.log")"
kill -0 "$servo" || fail "the servo driver died: $(tail -5 "$work/servo.log")"
kill -INT "$teleop" "$gait" "$servo"
wait "$teleop" "$gait" "$servo" || true
kill -INT "$logger"; wait "$logger" || true
exec 3>&-

"$bin/hexapod-log" export "$work/five.lcmlog" --channel HEXAPOD_GAIT_STATUS --format csv >"$work/status.csv"
# The status from the mute on: walking on the full gait first, then leg 3 failed, five-3.
read -r walked failed five reason < <(awk -F, -v l="leg$leg" '
  NR == 1 { for (i = 1; i <= NF; i++) { if ($i == "gait_name") g = i; if ($i == "walking") w = i
            if ($i == "leg_failed_" l) f = i; if ($i == "leg_failure_" l) r = i }; next }
  $w == "true" && $g == "pair" && !failed { walked++ }
  $f == "true" { failed++; why = $r }
  $f == "true" && $g == "five-'$leg'" && $w == "true" { five++ }
  END { gsub(/ /, "_", why); printf "%d %d %d %s\n", walked, failed, five, why == "" ? "-" : why }' "$work/status.csv")
echo "status: walked on six for $walked ticks, leg $leg failed for $failed, walking five-$leg for $five ($reason)"
[ "$walked" -gt 50 ] || fail "the robot never walked on six legs before the mute"
[ "$failed" -gt 50 ] || fail "the controller never marked leg $leg failed: $(grep -i leg "$work/gait.log" | tail -3)"
[ "$five" -gt 50 ] || fail "the controller never walked the five-leg gait five-$leg"
case "$reason" in *answer*) ;; *) fail "leg $leg failed for another reason: $reason" ;; esac

# Every joint command: finite, inside the limits, at most one tick's travel from the last.
lo=$(sed -n 's/^min *= *\[\(.*\)\].*/\1/p' "$cfg" | tr -d ' ')
hi=$(sed -n 's/^max *= *\[\(.*\)\].*/\1/p' "$cfg" | tr -d ' ')
"$bin/hexapod-log" export "$work/five.lcmlog" --channel HEXAPOD_JOINT_CMD --format csv |
  awk -F, -v lo="$lo" -v hi="$hi" '
    BEGIN { split(lo, mn, ","); split(hi, mx, ",") }
    NR == 1 { for (i = 1; i <= NF; i++) if ($i == "position_leg1_hip") p = i; next }
    {
      n++
      for (j = 0; j < 18; j++) {
        q = $(p + j)
        if (q !~ /^-?[0-9.]+(e[-+]?[0-9]+)?$/ || q + 0 < mn[j % 3 + 1] - 1e-9 || q + 0 > mx[j % 3 + 1] + 1e-9) {
          printf "command %d: joint %d = %s outside [%s, %s]\n", n, j, q, mn[j % 3 + 1], mx[j % 3 + 1]; bad = 1
        }
      }
    }
    END { printf "%d joint commands checked against the limits\n", n; exit bad || n < 300 }' ||
  fail "a joint command was not finite or outside the limits"
check_joint_cmds "$work/five.lcmlog" "$(max_joint_step)" || fail "controller ticks broken or a step too large"
# The driver reported the lost servos and went on following the controller.
"$bin/hexapod-log" export "$work/five.lcmlog" --channel HEXAPOD_SERVO_STATUS --format jsonl | tail -1 >"$work/servo_status.json"
grep -q '"state":"tracking"' "$work/servo_status.json" || {
  "$bin/hexapod-log" export "$work/five.lcmlog" --channel HEXAPOD_SERVO_STATUS --format jsonl |
    grep -o '"state":"[a-z_]*"' | uniq -c
  tail -n 20 "$work/servo.log"
  fail "the servo driver stopped tracking: $(cut -c1-200 "$work/servo_status.json")"
}
for id in 7 8 9; do
  grep -q "servo $id (leg$leg\.[a-z]*) lost" "$work/servo.log" || fail "the driver did not report servo $id lost: $(cat "$work/servo.log")"
done
echo "PASS: leg $leg muted, marked failed ($reason), walked on in five-$leg; every command finite and in limits"

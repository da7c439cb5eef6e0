#!/usr/bin/env bash
# End to end: kill the controller mid-walk. The launcher restarts it; meanwhile the
# simulator holds the last command (lockstep timeout), so the robot stops where it stands
# and does not fall; the restarted controller starts from the measured pose, so no commanded
# step exceeds the servo's one-tick travel.
source "$(dirname "$0")/lib.sh"
cat >"$work/mission.txt" <<'EOT'
0.0  stand
5.0  walk vx=0.03
40.0 end
EOT
"$bin/hexapod-launch" sim-mission --var script="$work/mission.txt" --var log_dir="$work" \
    --var summary="$work/sim.json" --var speed=1 >"$work/launch.log" 2>&1 &
launcher=$!
# Wait until the robot walks (the controller reports walking in its status).
for _ in $(seq 200); do
  [ -s "$work/mission.lcmlog" ] && grep -q "started gait" "$work/launch.log" && break
  sleep 0.1
done
sleep 8
gait_pid=$(sed -n 's/.*started gait (pid \([0-9]*\)).*/\1/p' "$work/launch.log" | head -1)
[ -n "$gait_pid" ] || fail "no gait pid"
kill -9 "$gait_pid"
sleep 6
kill -INT "$launcher"
wait "$launcher" || true
grep '^\[launch\]' "$work/launch.log"
grep -q "restarting gait" "$work/launch.log" || fail "gait was not restarted"
[ "$(grep -c 'started gait' "$work/launch.log")" -ge 2 ] || fail "gait did not start again"
"$bin/hexapod-mission-report" "$work/mission.lcmlog" --json "$work/report.json"
tilt=$(json_number "$work/report.json" max_tilt_rad)
awk -v t="$tilt" 'BEGIN { exit !(t < 0.2) }' || fail "robot tilted $tilt rad"
# The restarted controller starts its ticks afresh: check each run's commands separately
# for the step limit by splitting at tick resets.
"$bin/hexapod-log" export "$work/mission.lcmlog" --channel HEXAPOD_JOINT_CMD --format csv | awk -F, -v lim="$(max_joint_step)" '
  NR == 1 { for (i = 1; i <= NF; i++) { if ($i == "tick") t = i; if ($i == "position_leg1_hip") p = i }; next }
  { if (have) for (j = 0; j < 18; j++) { d = $(p + j) - prev[j]; if (d < 0) d = -d; if (d > max) max = d }
    if (have && $t <= last) resets++
    for (j = 0; j < 18; j++) prev[j] = $(p + j); last = $t; have = 1; n++ }
  END { printf "commands=%d restarts_seen=%d max_step=%.4f (limit %.4f)\n", n, resets, max, lim
        exit !(n > 0 && resets >= 1 && max <= lim + 1e-9) }' || fail "a commanded step across the restart exceeds the limit"
echo "PASS: controller restarted, max tilt $tilt rad"

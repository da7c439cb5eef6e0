#!/usr/bin/env bash
# End to end: the sim-mission profile (simulator, controller, scripted teleop, logger as
# real processes) stands the robot up and walks it forward for 10 s: the body moves 1.5 V per
# pair-gait cycle (V = 0.04 m, 3 swings a cycle, counted from the logged gait status) within
# 15%, the log is complete and replays bit-exactly.
source "$(dirname "$0")/lib.sh"
cat >"$work/mission.txt" <<'EOT'
0.0  stand
5.0  walk vx=0.04
15.0 neutral        # about 10 cycles (0.66 s each plus the touch-down waits)
16.5 end
EOT
"$bin/hexapod-launch" sim-mission --var script="$work/mission.txt" --var log_dir="$work" \
    --var summary="$work/sim.json" >"$work/launch.log" 2>&1 || { cat "$work/launch.log"; fail "launch failed"; }
grep '^\[launch\]' "$work/launch.log"
"$bin/hexapod-mission-report" "$work/mission.lcmlog" --json "$work/report.json"
distance=$(json_number "$work/report.json" distance_m)
swings=$(json_number "$work/report.json" walking_swings)
expected=$(awk -v s="$swings" 'BEGIN { print s / 3 * 1.5 * 0.04 }')
awk -v s="$swings" 'BEGIN { exit !(s >= 24) }' || fail "only $swings swings walked"
awk -v d="$distance" -v e="$expected" 'BEGIN { exit !(d > 0.85 * e && d < 1.15 * e) }' ||
  fail "walked $distance m in $swings swings, expected $expected m +-15%"
check_joint_cmds "$work/mission.lcmlog" "$(max_joint_step)" || fail "joint commands not continuous"
"$bin/hexapod-log" replay "$work/mission.lcmlog" || fail "replay diverged"
echo "PASS: walked $distance m in $swings swings (expected $expected m)"

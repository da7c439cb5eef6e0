#!/usr/bin/env bash
# End to end: Ctrl-C (SIGINT) to the launcher stops every process within a few seconds,
# publishers before the logger, and leaves a readable log.
source "$(dirname "$0")/lib.sh"
printf '0 stand\n5 walk vx=0.04\n60 end\n' >"$work/mission.txt"
"$bin/hexapod-launch" sim-mission --var script="$work/mission.txt" --var log_dir="$work" \
    --var summary="$work/sim.json" --var speed=1 >"$work/launch.log" 2>&1 &
launcher=$!
sleep 6
start=$(date +%s.%N)
kill -INT "$launcher"
wait "$launcher" || fail "launcher exited non-zero"
elapsed=$(awk -v s="$start" -v e="$(date +%s.%N)" 'BEGIN { printf "%.2f", e - s }')
grep '^\[launch\]' "$work/launch.log"
awk -v e="$elapsed" 'BEGIN { exit !(e < 5) }' || fail "stopping took $elapsed s"
order=$(sed -n 's/^\[launch\] stopping //p' "$work/launch.log" | tr '\n' ' ')
[ "$order" = "progress teleop gait sim logger " ] || fail "stop order: $order"
"$bin/hexapod-log" summary "$work/mission.lcmlog" >"$work/summary.txt" || fail "log unreadable"
grep -q HEXAPOD_JOINT_CMD "$work/summary.txt" || fail "no joint commands in the log"
check_joint_cmds "$work/mission.lcmlog" "$(max_joint_step)" || fail "joint commands not continuous"
echo "PASS: stopped in $elapsed s, order: $order"

#!/usr/bin/env bash
# End to end, a shared LAN (issue 15), all on one multicast group and port:
#  1. two robots, a and b, each a launched sim-mission: a's script walks, b's only stands;
#     a walks and b does not, and each log holds its own robot's channels only;
#  2. signed commands (--key): the mission walks and its log replays bit-exactly; with
#     intruders beside it (an unsigned teleop, a teleop under another key, an unsigned joint
#     commander and the first run's signed joint commands played back) the controller and
#     the simulator refuse them by reason, the robot walks only as its own teleop says, and
#     the log still replays bit-exactly;
#  3. two controllers on one simulator: it follows one, never the other, and both
#     controllers' status shows the conflict.
source "$(dirname "$0")/lib.sh"
count_in() { grep -a -o "$2" "$1" | wc -l; }  # count_in FILE TEXT (also in a binary log)

# --- 1. Two robots -------------------------------------------------------------------------
printf "0 stand\n2 walk vx=0.04\n6 neutral\n7 end\n" >"$work/walk.txt"
printf "0 stand\n7 end\n" >"$work/stand.txt"
mkdir -p "$work/a" "$work/b"
"$bin/hexapod-launch" sim-mission --robot a --var script="$work/walk.txt" --var log_dir="$work/a" \
    --var summary="$work/a.json" >"$work/launch_a.log" 2>&1 &
launch_a=$!
"$bin/hexapod-launch" sim-mission --robot b --var script="$work/stand.txt" --var log_dir="$work/b" \
    --var summary="$work/b.json" >"$work/launch_b.log" 2>&1 &
launch_b=$!
wait "$launch_a" || { cat "$work/launch_a.log"; fail "robot a's launch failed"; }
wait "$launch_b" || { cat "$work/launch_b.log"; fail "robot b's launch failed"; }
da=$(json_number "$work/a.json" distance_m)
db=$(json_number "$work/b.json" distance_m)
echo "robot a walked $da m, robot b $db m"
awk -v d="$da" 'BEGIN { exit !(d > 0.1) }' || fail "robot a walked only $da m"
awk -v d="$db" 'BEGIN { exit !(d < 0.02) }' || fail "robot b moved $db m: it heard robot a's teleop"
"$bin/hexapod-log" summary "$work/a/mission.lcmlog" >"$work/a_summary.txt"
grep -q "^a/HEXAPOD_JOINT_CMD " "$work/a_summary.txt" || { cat "$work/a_summary.txt"; fail "a's log has no a/HEXAPOD_JOINT_CMD"; }
grep -q "^b/\|^HEXAPOD_JOINT_CMD " "$work/a_summary.txt" && fail "a's log holds another robot's channels"

[ "$(count_in "$work/b/mission.lcmlog" "a/HEXAPOD_")" -eq 0 ] || fail "b's log holds robot a's messages"

# --- 2. Signed commands ---------------------------------------------------------------------
"$bin/hexapod-key" new --out "$work/robot.key" >/dev/null
"$bin/hexapod-key" new --out "$work/other.key" >/dev/null
mkdir -p "$work/s1" "$work/s2"
"$bin/hexapod-launch" sim-mission --key "$work/robot.key" --var script="$work/walk.txt" \
    --var log_dir="$work/s1" --var summary="$work/s1.json" >"$work/launch_s1.log" 2>&1 ||
  { cat "$work/launch_s1.log"; fail "the signed mission failed"; }
d1=$(json_number "$work/s1.json" distance_m)
awk -v d="$d1" 'BEGIN { exit !(d > 0.1) }' || fail "signed: walked only $d1 m"
"$bin/hexapod-log" replay "$work/s1/mission.lcmlog" >"$work/replay_s1.txt" || { cat "$work/replay_s1.txt"; fail "the signed log does not replay"; }
"$bin/hexapod-log" replay --key "$work/robot.key" "$work/s1/mission.lcmlog" >/dev/null || fail "replay --key diverged"

# The second run at real time, with intruders publishing beside it.
printf "0 stand\n0.5 walk vy=0.04\n30 end\n" >"$work/sideways.txt"
"$bin/hexapod-launch" sim-mission --key "$work/robot.key" --var script="$work/walk.txt" --var speed=1 \
    --var log_dir="$work/s2" --var summary="$work/s2.json" >"$work/launch_s2.log" 2>&1 &
launch_s2=$!
sleep 1
"$bin/hexapod-teleop" --script "$work/sideways.txt" --sender unsigned >"$work/intruder1.log" 2>&1 &
i1=$!
"$bin/hexapod-teleop" --script "$work/sideways.txt" --sender otherkey --key "$work/other.key" >"$work/intruder2.log" 2>&1 &
i2=$!
"$bin/hexapod-pose-cmd" home --hold 30 >"$work/intruder3.log" 2>&1 &
i3=$!
sleep 2  # the first run's commands, signed more than the 2 s window ago
lcm-logplayer -e '^HEXAPOD_JOINT_CMD$' "$work/s1/mission.lcmlog" >/dev/null 2>&1 &
i4=$!
wait "$launch_s2" || { cat "$work/launch_s2.log"; fail "the signed mission with intruders failed"; }
kill "$i1" "$i2" "$i3" "$i4" 2>/dev/null || true
wait "$i1" "$i2" "$i3" "$i4" 2>/dev/null || true
d2=$(json_number "$work/s2.json" distance_m)
echo "signed: walked $d1 m alone, $d2 m among intruders"
awk -v d="$d2" 'BEGIN { exit !(d > 0.1) }' || fail "among intruders: walked only $d2 m"
cat "$work/s2.json" | tr -d '\n ' | grep -o '"commands_refused":{[^}]*}' || true
unsigned_cmds=$(json_number "$work/s2.json" auth_unsigned)
[ "${unsigned_cmds:-0}" -gt 10 ] || fail "the simulator did not refuse the unsigned joint commands (${unsigned_cmds:-0})"
played=$(tr -d '\n ' <"$work/s2.json" | grep -o '"auth_\(stale\|replayed\|out_of_order\|old_epoch\)":[0-9]*' | awk -F: '{ n += $2 } END { print n + 0 }')
[ "$played" -gt 10 ] || fail "the simulator did not refuse the played-back signed commands ($played)"
"$bin/hexapod-log" export "$work/s2/mission.lcmlog" --channel HEXAPOD_GAIT_STATUS --format jsonl | tail -1 >"$work/s2_status.json"
grep -q '"teleop_auth_unsigned"' "$work/s2_status.json" || { cat "$work/s2_status.json"; fail "the controller did not count unsigned teleop"; }
grep -q '"teleop_auth_wrong_key"' "$work/s2_status.json" || fail "the controller did not count teleop under another key"
# Only the signed teleop moved it: forward, not sideways.
"$bin/hexapod-log" export "$work/s2/mission.lcmlog" --channel HEXAPOD_SIM_TRUTH --format csv >"$work/truth.csv"
side=$(awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "position_1") y = i; next }
                NR == 2 { y0 = $y } { last = $y } END { d = last - y0; if (d < 0) d = -d; print d }' "$work/truth.csv")
awk -v s="$side" 'BEGIN { exit !(s < 0.02) }' || fail "the robot moved $side m sideways: it obeyed an intruder"
"$bin/hexapod-log" replay "$work/s2/mission.lcmlog" >"$work/replay_s2.txt" || { cat "$work/replay_s2.txt"; fail "the log with refused teleop does not replay"; }
grep "refused" "$work/replay_s2.txt" || fail "replay did not apply the recorded refusals"

# --- 3. Two controllers on one simulator ----------------------------------------------------
mkdir -p "$work/c"
"$bin/hexapod-log" record -q --dir "$work/c" --file two.lcmlog --channels 'HEXAPOD_GAIT_STATUS' &
logger=$!
"$bin/hexapod-sim" --speed 1 --duration 5 --quiet --summary "$work/c.json" &
sim=$!
"$bin/hexapod-gait" --controller-id a1 >"$work/gait1.log" 2>&1 &
g1=$!
sleep 1
"$bin/hexapod-gait" --controller-id b2 >"$work/gait2.log" 2>&1 &
g2=$!
wait "$sim" || fail "the simulator failed"
kill -INT "$g1" "$g2"; wait "$g1" "$g2" || true
kill -INT "$logger"; wait "$logger" || true
other=$(json_number "$work/c.json" other_controller)
takeovers=$(json_number "$work/c.json" controller_takeovers)
echo "two controllers: refused ${other:-0} commands of the other, $takeovers takeovers"
[ "${other:-0}" -gt 100 ] || fail "the simulator did not refuse the second controller (${other:-0})"
[ "$takeovers" = 0 ] || fail "the simulator changed controllers $takeovers times"
"$bin/hexapod-log" export "$work/c/two.lcmlog" --channel HEXAPOD_GAIT_STATUS --format csv >"$work/status.csv"
awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) { if ($i == "controller_id") c = i; if ($i == "other_controller_id") o = i }; next }
         $o != 0 { seen[$c] = 1 } END { n = 0; for (k in seen) n++; exit !(n == 2) }' "$work/status.csv" ||
  fail "not both controllers' status shows the other"
echo "PASS: robots a and b apart; signed commands refused by reason and replayed; one controller followed of two"

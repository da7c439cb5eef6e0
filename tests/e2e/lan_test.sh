#!/usr/bin/env bash
# End to end, a shared LAN, all on one multicast group and port:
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
"$bin/hexapod-log" replay --robot a "$work/a/mission.lcmlog" >"$work/replay_a.txt" || { cat "$work/replay_a.txt"; fail "robot a's log does not replay"; }
"$bin/hexapod-log" export "$work/a/mission.lcmlog" --channel a/HEXAPOD_JOINT_CMD --format csv >"$work/a_cmds.csv"
[ "$(wc -l <"$work/a_cmds.csv")" -gt 100 ] || fail "export of a/HEXAPOD_JOINT_CMD"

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
side=$(awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "position_y") y = i; next }
                NR == 2 { y0 = $y } { last = $y } END { d = last - y0; if (d < 0) d = -d; print d }' "$work/truth.csv")
awk -v s="$side" 'BEGIN { exit !(s < 0.02) }' || fail "the robot moved $side m sideways: it obeyed an intruder"
"$bin/hexapod-log" replay "$work/s2/mission.lcmlog" >"$work/replay_s2.txt" || { cat "$work/replay_s2.txt"; fail "the log with refused teleop does not replay"; }
grep "refused" "$work/replay_s2.txt" || fail "replay did not apply the recorded refusals"

# Signed messages with bits flipped, truncated, boundary values (hexapod-bus-fuzz --key): to
# the controller on HEXAPOD_TELEOP and to the simulator on HEXAPOD_JOINT_CMD.
"$bin/hexapod-sim" --key "$work/robot.key" --speed 1 --duration 4 --quiet --summary "$work/f.json" &
sim=$!
"$bin/hexapod-gait" --key "$work/robot.key" >"$work/gait_f.log" 2>&1 &
gait=$!
"$bin/hexapod-teleop" --script "$work/sideways.txt" --sender unsigned >"$work/intruder5.log" 2>&1 &
i5=$!                                       # and only unsigned teleop: the robot must not walk
sleep 0.5
"$bin/hexapod-bus-fuzz" --channel HEXAPOD_TELEOP --key "$work/robot.key" --count 3000 --rate 3000 \
    --settle 0.5 --json "$work/fuzz_teleop.json" >/dev/null || fail "fuzzing signed teleop"
"$bin/hexapod-bus-fuzz" --channel HEXAPOD_JOINT_CMD --key "$work/robot.key" --count 3000 --rate 3000 \
    --settle 0.2 --json "$work/fuzz_cmd.json" >/dev/null || fail "fuzzing signed joint commands"
wait "$sim" || fail "the simulator failed under fuzzed signed commands"
kill -INT "$gait"; wait "$gait" || fail "the controller failed under fuzzed signed teleop"
kill "$i5"; wait "$i5" || true
df=$(json_number "$work/f.json" distance_m)
awk -v d="$df" 'BEGIN { exit !(d < 0.01) }' || fail "the robot moved $df m on unsigned teleop"
grep -o '"controller_rejects":{[^}]*}' "$work/fuzz_teleop.json"
bad_teleop=$(grep -o '"teleop_auth_bad_tag":[0-9]*' "$work/fuzz_teleop.json" | cut -d: -f2)
[ "${bad_teleop:-0}" -gt 100 ] || fail "the controller did not refuse forged teleop (${bad_teleop:-0})"
bad_cmds=$(json_number "$work/f.json" auth_bad_tag)
echo "forged: $bad_teleop teleop refused by the controller, $bad_cmds joint commands by the simulator; moved $df m on unsigned teleop"
[ "${bad_cmds:-0}" -gt 100 ] || fail "the simulator did not refuse forged joint commands (${bad_cmds:-0})"
# Signed traffic decodes in export, and the key is nowhere in the logs.
"$bin/hexapod-log" export "$work/s1/mission.lcmlog" --channel HEXAPOD_TELEOP --format jsonl >"$work/teleop.jsonl"
head -1 "$work/teleop.jsonl" >"$work/teleop1.json"
grep -q '"auth_key_id":[1-9-]' "$work/teleop1.json" || { cat "$work/teleop1.json"; fail "export shows no signature on teleop"; }
key_hex=$(awk '{ print $NF }' "$work/robot.key")  # "hexapod-key 1 HEX"
[ ${#key_hex} -eq 64 ] || fail "cannot read the key file"
for log in "$work/s1/mission.lcmlog" "$work/s2/mission.lcmlog"; do
  od -An -tx1 -v "$log" | tr -d ' \n' | grep -qi "$key_hex" && fail "the key is in $log"
  grep -a -q -i "$key_hex" "$log" && fail "the key (hex) is in $log"
done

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

# --- 4. Two controllers on the servo driver: the goals on the emulator's bus never alternate --
# The first controller holds the rest pose; the second would stand the robot up.
"$bin/hexapod-servo-emu" --link "$work/tty" --state-file "$work/emu.json" >"$work/emu.log" 2>&1 &
emu=$!
while [ ! -e "$work/tty" ]; do sleep 0.05; done
"$bin/hexapod-log" record -q --dir "$work/c" --file servo.lcmlog --channels 'HEXAPOD_(SERVO_STATUS|JOINT_CMD)' &
logger=$!
"$bin/hexapod-servo" --port "$work/tty" --ramp-time 0.5 >"$work/servo.log" 2>&1 &
servo=$!
"$bin/hexapod-gait" --controller-id a1 --no-auto-stand >"$work/gait3.log" 2>&1 &
g1=$!
sleep 2.5                                   # the driver ramps to the first controller's pose
"$bin/hexapod-gait" --controller-id b2 --auto-stand >"$work/gait4.log" 2>&1 &
g2=$!
: >"$work/goals.txt"
for _ in $(seq 30); do                      # 3 s: leg 1's knee goal, ten times a second
  sed -n 's/.*"goal_position":\([0-9]*\),"hardware_error":0,"id":2,.*/\1/p' "$work/emu.json" >>"$work/goals.txt"
  sleep 0.1
done
kill -INT "$g1" "$g2" "$servo"; wait "$g1" "$g2" "$servo" || true
kill -INT "$logger"; wait "$logger" || true
kill "$emu"; wait "$emu" || true
goals=$(sort -u "$work/goals.txt" | tr '\n' ' ')
echo "servo 2's goals while both controllers ran: $goals"
[ "$(wc -l <"$work/goals.txt")" -ge 20 ] || fail "too few emulator samples"
[ "$(sort -u "$work/goals.txt" | wc -l)" -eq 1 ] || fail "the goals changed while both controllers ran: $goals"
# ... although the second commanded another pose: leg 1's knee, each controller's last command.
"$bin/hexapod-log" export "$work/c/servo.lcmlog" --channel HEXAPOD_JOINT_CMD --format csv >"$work/cmds.csv"
knees=$(awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) { if ($i == "controller_id") c = i; if ($i == "position_leg1_knee") k = i }; next }
                 { last[$c] = $k } END { printf "%.3f %.3f", last[161], last[178] }' "$work/cmds.csv")
echo "leg 1 knee, last command of each controller: $knees rad"
awk -v a="${knees% *}" -v b="${knees#* }" 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(d > 0.1) }' ||
  fail "the second controller did not command another pose ($knees): the test shows nothing"
"$bin/hexapod-log" export "$work/c/servo.lcmlog" --channel HEXAPOD_SERVO_STATUS --format jsonl | tail -1 >"$work/servo_status.json"
grep -q '"controller_id":161,' "$work/servo_status.json" || { cat "$work/servo_status.json"; fail "the driver does not follow the first controller"; }
grep -q '"controller_takeovers":0' "$work/servo_status.json" || fail "the driver changed controllers"
grep -q '"other_controller"' "$work/servo_status.json" || fail "the driver's status does not count the other controller"
echo "PASS: robots a and b apart; signed commands refused by reason and replayed; one controller followed of two, on the simulator and on the servos"

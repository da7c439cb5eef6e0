#!/usr/bin/env bash
# Records the golden logs of tests/data/ from the real processes, hexapod-sim --lockstep and
# hexapod-gait --lockstep (defaults, config/tigerbug.toml) and hexapod-teleop --script
# logger/golden/NAME.txt --sim-clock, with `hexapod-log record` (native writer); wall_clock
# runs all three on their own clocks. Checks that each log replays.
# Run it on purpose only (it overwrites tests/data/*.lcmlog):
#
#   logger/record_golden.sh [BUILD_DIR] [NAME...]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=$(cd "${1:-$root/build}" && pwd)
shift || true
if [ -z "${HEXAPOD_IN_NETNS:-}" ]; then
  export HEXAPOD_IN_NETNS=1
  exec "$root/tools/netns-run" "$0" "$build" "$@"
fi
names=("$@")
[ ${#names[@]} -gt 0 ] || names=(walk_straight turn body_manipulation direction_change deadman wall_clock paper_flags levelling adaptive)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for name in "${names[@]}"; do
  tail=0
  [ "$name" = deadman ] && tail=1.5
  # Controller flags: defaults, except one log made with the paper's own settings.
  gait_flags=()
  [ "$name" = paper_flags ] && gait_flags=(--ik-mode open --no-recentre --touchdown-timeout 0)
  [ "$name" = levelling ] && gait_flags=(--level level)
  [ "$name" = adaptive ] && gait_flags=(--footing adaptive)
  # The simulator's ground: flat, except the adaptive footing's step.
  sim_flags=()
  [ "$name" = adaptive ] && sim_flags=(--terrain "$root/logger/golden/adaptive.toml")
  # Only what replay needs, except one log that keeps more for the plots.
  # (HEXAPOD_GAIT_CONFIG: the controller's settings, which replay takes from the log.)
  channels='HEXAPOD_(TELEOP|JOINT_CMD|JOINT_STATE|GAIT_CONFIG)'
  [ "$name" = walk_straight ] && channels='HEXAPOD_(TELEOP|JOINT_CMD|JOINT_STATE|GAIT_CONFIG|GAIT_STATUS|SIM_TRUTH|IMU)'
  # Levelling reads the IMU: replay feeds it.
  [ "$name" = levelling ] && channels='HEXAPOD_(TELEOP|JOINT_CMD|JOINT_STATE|GAIT_CONFIG|IMU)'
  # Wall clock: the status shows the controller's first ticks (replay's start-up).
  [ "$name" = wall_clock ] && channels='HEXAPOD_(TELEOP|JOINT_CMD|JOINT_STATE|GAIT_CONFIG|GAIT_STATUS)'
  "$build/bin/hexapod-log" record -q --writer native --dir "$work" --file "$name.lcmlog" --channels "$channels" &
  rec=$!
  while [ ! -e "$work/$name.lcmlog" ]; do sleep 0.02; done
  end=$(awk '$2 == "end" { print $1 }' "$root/logger/golden/$name.txt")
  duration=$(awk -v e="$end" -v t="$tail" 'BEGIN { print e + t + 0.1 }')
  if [ "$name" = wall_clock ]; then
    # All on their own clocks (the controller's timer, the simulator in real time, the
    # teleop's script on the wall clock). The simulator starts first so that the controller
    # sees a measured pose within its start-up window and starts standing, as on the robot;
    # the teleop last, so that the controller receives the script's opening neutral command.
    "$build/bin/hexapod-sim" --quiet --start home --duration "$(awk -v d="$duration" 'BEGIN { print d + 0.6 }')" &
    sim=$!
    sleep 0.05
    "$build/bin/hexapod-gait" "${gait_flags[@]}" 2>"$work/gait.err" &
    gait=$!
    sleep 0.3
    "$build/bin/hexapod-teleop" --script "$root/logger/golden/$name.txt" --rate 25 \
      --sender golden-script --quiet &
    driver=$!
    wait "$sim"
  else
    "$build/bin/hexapod-teleop" --script "$root/logger/golden/$name.txt" --sim-clock --rate 25 \
      --sender golden-script --quiet &
    driver=$!
    "$build/bin/hexapod-gait" --lockstep "${gait_flags[@]}" 2>"$work/gait.err" &
    gait=$!
    sleep 0.5
    "$build/bin/hexapod-sim" --lockstep --quiet --start home --duration "$duration" "${sim_flags[@]}"
  fi
  wait "$driver"
  # Lockstep: the controller's answer to the simulator's last state. The teleop has ended,
  # so the controller first waits for it (GaitShell::kTeleopWaitUs, 50 ms), then answers.
  [ "$name" = wall_clock ] || sleep 0.3
  kill -TERM "$gait"
  wait "$gait"
  kill -INT "$rec"
  wait "$rec"
  cp "$work/$name.lcmlog" "$root/tests/data/$name.lcmlog"
  "$build/bin/hexapod-log" summary "$root/tests/data/$name.lcmlog"
  "$build/bin/hexapod-log" replay "$root/tests/data/$name.lcmlog"
done

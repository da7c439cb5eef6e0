# Shared helpers of the end-to-end tests (sourced). They run the real processes inside the
# private network namespace that ctest gives every script test.
set -euo pipefail
bin=${HEXAPOD_BIN:?}
src=${HEXAPOD_SOURCE_DIR:?}
work=$(mktemp -d)
cleanup() {
  local pids
  pids=$(jobs -p) || true
  [ -n "$pids" ] && kill $pids 2>/dev/null || true
  wait 2>/dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT
[ -n "${HEXAPOD_KEEP_WORK:-}" ] && trap - EXIT
fail() { echo "FAIL: $*"; exit 1; }

# check_joint_cmds LOG MAX_STEP: every HEXAPOD_JOINT_CMD tick follows the previous one by
# exactly one, and no joint moves more than MAX_STEP radians between consecutive commands.
# Prints "ticks=N max_step=X".
check_joint_cmds() {
  "$bin/hexapod-log" export "$1" --channel HEXAPOD_JOINT_CMD --format csv | awk -F, -v lim="$2" '
    NR == 1 { for (i = 1; i <= NF; i++) { if ($i == "tick") t = i; if ($i == "position_leg1_hip") p = i }; next }
    {
      n++
      if (have) {
        if ($t != last_tick + 1) { printf "tick %d follows %d\n", $t, last_tick; bad = 1 }
        for (j = 0; j < 18; j++) { d = $(p + j) - prev[j]; if (d < 0) d = -d; if (d > max) max = d }
      }
      for (j = 0; j < 18; j++) prev[j] = $(p + j)
      last_tick = $t; have = 1
    }
    END {
      printf "ticks=%d max_step=%.4f\n", n, max
      if (bad || n == 0 || max > lim + 1e-9) exit 1
    }'
}

# The servo's one-tick travel at the controller's rate (RobotDescription::MaxJointStepRad).
# servo.no_load_speed / gait.control_rate of the shipped description.
max_joint_step() {
  awk '/^no_load_speed/ { s = $3 } /^control_rate/ { r = $3 } END { printf "%.6f\n", s / r }' \
    "$src/config/tigerbug.toml"
}

json_number() {  # json_number FILE KEY: a top-level number from a JSON file
  sed -n "s/.*\"$2\": *\(-\?[0-9.e+-]*\).*/\1/p" "$1" | head -1
}

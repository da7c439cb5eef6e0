#!/usr/bin/env bash
# make_pictures.sh: makes the pictures of viewer/README.md with hexapod-view --screenshot.
#
#   viewer/make_pictures.sh --sim       from the ODE simulator driven by the gait controller:
#                                       hexapod-sim --lockstep --speed 1 --start rest,
#                                       hexapod-gait --lockstep, and a command script played on
#                                       HEXAPOD_TELEOP (hexapod-teleop --sim-clock) that
#                                       stands the robot up, puts the body into each pose of
#                                       Figs. 5-7 (Eq. 3 body rates) and walks (pair gait)
#   viewer/make_pictures.sh --preview   from the kinematics alone (hexapod-view --preview), no bus
#
# Options:
#   --bin DIR        the built executables (default: build/bin of this checkout)
#   --out DIR        where the PNGs go (default: viewer/pictures)
#   --settle S       (--sim) seconds the viewer listens before each picture (default 1.5)
#   --hold S         (--sim) sim seconds each pose is held for its picture (default 8)
#
# --sim writes the script it played (pictures_script.txt) and when each picture was taken
# (pictures_sim.log, script time) into --out.
#
# Everything that opens the bus runs inside tools/netns-run (a private network namespace), so
# the simulator's traffic never reaches a real network or robot. Without $DISPLAY the viewer
# gets a private Xvfb server (xvfb-run).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)

mode=""
bin="$root/build/bin"
out="$here/pictures"
settle=""
hold=8
while [ $# -gt 0 ]; do
  case "$1" in
    --sim) mode=sim ;;
    --preview) mode=preview ;;
    --bin) bin=$(cd "$2" && pwd); shift ;;
    --out) mkdir -p "$2"; out=$(cd "$2" && pwd); shift ;;
    --hold) hold="$2"; shift ;;
    --settle) settle="$2"; shift ;;
    -h|--help) sed -n '2,23p' "$0"; exit 0 ;;
    *) echo "make_pictures.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
  shift
done
if [ -z "$settle" ]; then
  if [ "$mode" = sim ]; then settle=1.5; else settle=0; fi
fi
if [ -z "$mode" ]; then
  echo "make_pictures.sh: say --sim or --preview (see --help)" >&2
  exit 2
fi
mkdir -p "$out"

# A display for the viewer (its screenshots render off-screen, any screen size will do).
if [ -z "${DISPLAY:-}" ] && [ -z "${MAKE_PICTURES_IN_XVFB:-}" ]; then
  export MAKE_PICTURES_IN_XVFB=1
  exec xvfb-run -a -s "-screen 0 1024x768x24 -nolisten tcp" "$0" "--$mode" --bin "$bin" \
    --out "$out" --settle "$settle" --hold "$hold"
fi

view="$bin/hexapod-view"
[ -x "$view" ] || { echo "make_pictures.sh: $view not built (ninja -C build hexapod-view)" >&2; exit 2; }

# name   view           size      overlay  what (the README's caption)
pictures=(
  "home      three-quarter  640x400  no   standing in the home pose, the 3/4 view of Fig. 2"
  "home_top  top            480x300  no   home pose from above"
  "home_side side           480x300  no   home pose from the right side"
  "home_front front         480x300  no   home pose from ahead (leg 1 towards the viewer)"
  "up        side           480x300  no   body up (Fig. 5)"
  "down      side           480x300  no   body down (Fig. 5)"
  "ccw       top            480x300  no   body turned counter-clockwise (Fig. 5)"
  "cw        top            480x300  no   body turned clockwise (Fig. 5)"
  "forward   side           480x300  no   body tilted forward (Fig. 6)"
  "backward  side           480x300  no   body tilted backward (Fig. 6)"
  "left      front          480x300  no   body tilted left (Fig. 6)"
  "right     front          480x300  no   body tilted right (Fig. 6)"
  "combo     three-quarter  480x300  no   up, clockwise and tilted forward together (Fig. 7)"
  "walking   three-quarter  800x500  yes  walking (pair gait)"
)

# shoot NAME VIEW WxH OVERLAY [extra viewer flags...]
shoot() {
  local name=$1 v=$2 size=$3 overlay=$4
  shift 4
  local flags=(--view "$v" --width "${size%x*}" --height "${size#*x}" --no-help --require-robot)
  if [ "$overlay" = yes ]; then flags+=(--font-size 11); else flags+=(--no-overlay); fi
  case "$v" in three-quarter) flags+=(--distance 0.8) ;; *) flags+=(--distance 0.75) ;; esac
  "$view" "${flags[@]}" --screenshot "$out/$name.png" "$@"
}

pose_of() {  # picture name -> preview pose name
  case "$1" in home_*) echo home ;; *) echo "$1" ;; esac
}

if [ "$mode" = preview ]; then
  for p in "${pictures[@]}"; do
    read -r name v size overlay _ <<<"$p"
    shoot "$name" "$v" "$size" "$overlay" --preview "$(pose_of "$name")" --after 0
  done
  echo "make_pictures.sh: kinematic previews written to $out"
  exit 0
fi

# --sim: inside a private network namespace from here on.
if [ -z "${HEXAPOD_IN_NETNS:-}" ]; then
  export HEXAPOD_IN_NETNS=1
  exec "$root/tools/netns-run" "$0" --sim --bin "$bin" --out "$out" --settle "$settle" \
    --hold "$hold"
fi
for exe in hexapod-sim hexapod-gait hexapod-teleop; do
  [ -x "$bin/$exe" ] || { echo "make_pictures.sh: $bin/$exe not built" >&2; exit 2; }
done

# The body rates of each pose (teleop_cmd_t.body_angular_rate / body_velocity, Eq. 3), held
# for 2 s of sim time (100 controller ticks), so the offset is 2 s x the rate:
#   up/down 3 cm, yaw 0.3 rad, tilt 0.2 rad, and Fig. 7: up 2 cm, clockwise 0.2 rad,
#   forward 0.15 rad. +pitch lowers the front, +roll lowers the right side, +yaw is CCW.
declare -A rates=(
  [up]="z=0.015" [down]="z=-0.015"
  [ccw]="yaw=0.15" [cw]="yaw=-0.15"
  [forward]="pitch=0.1" [backward]="pitch=-0.1"
  [left]="roll=-0.1" [right]="roll=0.1"
  [combo]="z=0.01 yaw=-0.1 pitch=0.075"
)
negate() {  # "z=0.015 yaw=-0.1" -> "z=-0.015 yaw=0.1"
  local r out=""
  for r in $1; do
    case "${r#*=}" in -*) out+=" ${r%%=*}=${r#*=-}" ;; *) out+=" ${r%%=*}=-${r#*=}" ;; esac
  done
  echo "${out# }"
}

# The command script (teleop/command_script.h) and, per picture, the sim time from which it
# may be taken and the sim time by which it must be done (the pose is held in between).
script="$out/pictures_script.txt"
declare -A shot_from shot_until
{
  echo "# Played by make_pictures.sh --sim with hexapod-teleop --sim-clock. Generated."
  echo "0.0 stand                          # from rest: raise the body, re-place the feet"
  t=8  # stand-up takes about 4 s
  for p in "${pictures[@]}"; do
    read -r name _ <<<"$p"
    case "$name" in
      home*)  # the four home pictures one after the other in one long hold
        shot_from[$name]=$t; shot_until[$name]=$((t + 2 * hold)) ;;
      walking) ;;
      *)
        [ "$t" -lt $((8 + 2 * hold)) ] && t=$((8 + 2 * hold))
        echo "$t body ${rates[$name]}      # $name"
        echo "$((t + 2)) neutral"
        shot_from[$name]=$((t + 3)); shot_until[$name]=$((t + 2 + hold))
        echo "$((t + 2 + hold)) body $(negate "${rates[$name]}")   # back to neutral"
        echo "$((t + 4 + hold)) neutral"
        t=$((t + 5 + hold)) ;;
    esac
  done
  echo "$t walk vx=0.04                  # pair gait, the paper's stride"
  shot_from[walking]=$((t + 3)); shot_until[walking]=$((t + 3 + hold))
  echo "$((t + 3 + hold)) neutral"
  echo "$((t + 5 + hold)) end"
} >"$script"

log="$out/pictures_sim.log"
: >"$log"
play_log=$(mktemp)
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done
  wait 2>/dev/null || true
  rm -f "$play_log"
}
trap cleanup EXIT

# The controller and the teleop first, so they hear the simulator's first (rest) state; the
# simulator waits for the controller's answer every tick (lockstep), paced at real time.
"$bin/hexapod-gait" --lockstep &
pids+=($!)
sleep 1
# The driver: hexapod-teleop plays the script on the simulator's clock and reports the
# script time (--report) for the screenshots below.
"$bin/hexapod-teleop" --script "$script" --sim-clock --sender pictures --quiet --report 0.5 \
  >"$play_log" &
play_pid=$!
pids+=($play_pid)
sleep 1  # both listen before the simulator's first state: script time 0 is its tick 0
"$bin/hexapod-sim" --lockstep --speed 1 --start rest --quiet &
pids+=($!)

sim_t() {  # the latest script time the teleop has reported
  tail -n 1 "$play_log" 2>/dev/null | sed -n 's/^t=\([0-9.]*\)$/\1/p'
}
wait_for() {  # wait until the script time reaches $1
  while :; do
    local now; now=$(sim_t)
    if [ -n "$now" ] && awk "BEGIN { exit !($now >= $1) }"; then return; fi
    kill -0 "$play_pid" 2>/dev/null || { echo "make_pictures.sh: the teleop stopped" >&2; exit 1; }
    sleep 0.2
  done
}

for p in "${pictures[@]}"; do
  read -r name v size overlay _ <<<"$p"
  wait_for "${shot_from[$name]}"
  ghost=(--no-ghost)
  [ "$name" = walking ] && ghost=()
  shoot "$name" "$v" "$size" "$overlay" --after "$settle" "${ghost[@]}"
  now=$(sim_t)
  echo "$name: shot between t=${shot_from[$name]} and t=$now (pose held until ${shot_until[$name]})" |
    tee -a "$log"
  if awk "BEGIN { exit !($now > ${shot_until[$name]}) }"; then
    echo "make_pictures.sh: $name took longer than the hold; give a larger --hold" >&2
    exit 1
  fi
done
wait "$play_pid" || true  # it exits at the script's end
echo "make_pictures.sh: pictures from the simulator written to $out (poses: $log)"

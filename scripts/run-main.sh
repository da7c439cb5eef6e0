#!/usr/bin/env bash
# The main job: installs, builds, and runs the simulated TigerBug, all inside a private
# network namespace (tools/netns-run), then prints a summary and the paths of the log and
# its plots.
#
#   scripts/run-main.sh             scripted mission (missions/demo.txt) unless a gamepad is
#                                   plugged in, in which case you drive it live (Ctrl-C ends)
#   scripts/run-main.sh --mission [FILE]   always the scripted mission (FILE: another script)
#   scripts/run-main.sh --gamepad   always live from the gamepad
#   ... --terrain FILE              on that terrain (missions/terrain/*.toml), e.g.
#   scripts/run-main.sh --mission missions/terrain/step.txt --terrain missions/terrain/step.toml
#   ... --footing adaptive          feet put down where their loads find the ground
#   ... --level level               body held level from the IMU
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"

mode=auto
script="$root/missions/demo.txt"
terrain=""
footing=blind
level=off
args=("$@")
usage="usage: scripts/run-main.sh [--mission [FILE] | --gamepad] [--terrain FILE] [--footing blind|adaptive] [--level off|level]"
while [ $# -gt 0 ]; do
  case "$1" in
    --mission) mode=mission
      if [ -n "${2:-}" ] && [ "${2#--}" = "$2" ]; then script=$(realpath "$2"); shift; fi ;;
    --gamepad) mode=gamepad ;;
    --terrain) [ -n "${2:-}" ] || { echo "$usage" >&2; exit 2; }
      terrain=$(realpath "$2"); shift ;;
    --footing) case "${2:-}" in blind|adaptive) footing=$2; shift ;; *) echo "$usage" >&2; exit 2 ;; esac ;;
    --level) case "${2:-}" in off|level) level=$2; shift ;; *) echo "$usage" >&2; exit 2 ;; esac ;;
    *) echo "$usage" >&2; exit 2 ;;
  esac
  shift
done

if [ -z "${HEXAPOD_IN_NETNS:-}" ]; then
  bash scripts/install-deps.sh
  cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build build -j "$(nproc)"
  export HEXAPOD_IN_NETNS=1
  exec tools/netns-run "$0" "${args[@]}"
fi

bin="$root/build/bin"
if [ "$mode" = auto ]; then
  if SDL_VIDEODRIVER=dummy "$bin/hexapod-teleop" --list-devices 2>/dev/null | grep -q " game controller"; then
    mode=gamepad
  else
    mode=mission
  fi
fi

out="$root/out/run-$(date +%Y%m%d-%H%M%S)"
mkdir -p "$out"
echo "main job: $mode run, output in $out"
if [ "$mode" = gamepad ]; then
  echo "driving live: see teleop/README.md for the controls; Ctrl-C ends the run"
  "$bin/hexapod-launch" sim --var log_dir="$out" --var terrain="$terrain" \
    --var footing="$footing" --var level="$level" 2>&1 | tee "$out/launch.log" || true
  log=$(ls -t "$out"/*.lcmlog | head -1)
else
  # The whole launch output goes to launch.log, its progress lines also to the terminal.
  if ! "$bin/hexapod-launch" sim-mission --var script="$script" --var log_dir="$out" --var terrain="$terrain" \
      --var footing="$footing" --var level="$level" --var summary="$out/sim-summary.json" 2>&1 | tee "$out/launch.log" |
    { grep --line-buffered '^\[progress\] t ' | sed -u 's/^\[progress\] /  /' || true; }; then
    tail -40 "$out/launch.log"; echo "main job: the launch failed (log above, all of it in $out/launch.log)"; exit 1
  fi
  grep '^\[launch\]' "$out/launch.log" | sed 's/^/  /'
  log="$out/mission.lcmlog"
fi

echo
"$bin/hexapod-mission-report" "$log" --json "$out/report.json"
"$bin/hexapod-log" summary "$log" >"$out/log-summary.txt"
"$bin/hexapod-log" plot "$log" --out "$out/plots" >/dev/null
echo
echo "log:      $log"
echo "summary:  $out/log-summary.txt, $out/report.json, $out/sim-summary.json"
echo "plots:    $(ls "$out"/plots/*.png | tr '\n' ' ')"
echo "replay:   $bin/hexapod-log replay $log"

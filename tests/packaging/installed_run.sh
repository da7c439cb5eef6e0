#!/usr/bin/env bash
# The second half of package_test.sh, run from the extracted packages with the source and
# build trees hidden: hexapod-launch sim-mission with a short script, the mission report, the
# replay, the systemd unit's command line, hexapod-spy, the URDF, and a program of one's own
# built against hexapod-dev that hears the installed controller. Every program must find its
# data in ROOT/usr/share/hexapod.
#   installed_run.sh ROOT WORK
set -euo pipefail
root=$1
work=$2
bin="$root/usr/bin"
share="$root/usr/share/hexapod"
fail() { echo "FAIL: $*"; exit 1; }
cd "$work"
mkdir run
pids=()
trap 'for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done' EXIT

# The default mission script is the installed one.
"$bin/hexapod-launch" sim-mission --dry-run >run/dry-run.txt
grep -q -- "--script $share/missions/demo.txt" run/dry-run.txt ||
  fail "sim-mission's default script is not $share/missions/demo.txt"

cat >run/mission.txt <<'EOT'
0.0 stand
3.0 walk vx=0.04
7.0 neutral
8.0 end
EOT
"$bin/hexapod-launch" sim-mission --var script="$work/run/mission.txt" --var log_dir="$work/run" \
  --var summary="$work/run/sim.json" >run/launch.log 2>&1 || { cat run/launch.log; fail "launch failed"; }
grep '^\[launch\]' run/launch.log
"$bin/hexapod-mission-report" run/mission.lcmlog --json run/report.json
swings=$(sed -n 's/.*"walking_swings": *\([0-9]*\).*/\1/p' run/report.json)
[ "${swings:-0}" -ge 6 ] || fail "only ${swings:-0} swings walked"
"$bin/hexapod-log" replay run/mission.lcmlog || fail "replay diverged"
# The controller read the installed robot description.
"$bin/hexapod-log" export run/mission.lcmlog --channel HEXAPOD_GAIT_CONFIG --format csv \
  >run/config.csv
grep -qF "$share/config/tigerbug.toml" run/config.csv || fail "the controller did not read $share/config/tigerbug.toml"

# The systemd unit's command line, with its default settings, starts the robot profile.
unit="$root/usr/lib/systemd/system/hexapod-robot.service"
start=$(sed -n 's/^ExecStart=//p' "$unit")
env $(sed -n 's/^Environment=//p' "$unit") sh -c "$bin/$start --dry-run" >run/unit.txt ||
  fail "the unit's ExecStart fails: $start"
grep -q "hexapod-servo --port /dev/ttyUSB0" run/unit.txt || fail "the unit does not start the servo driver"

# hexapod-spy finds the installed types jar (lcm-spy prints "Found N LCM types").
timeout 30 xvfb-run -a "$bin/hexapod-spy" >run/spy.log 2>&1 &
spy=$!
for _ in $(seq 100); do grep -q "LCM types" run/spy.log && break; sleep 0.2; done
kill "$spy" 2>/dev/null || true
wait "$spy" 2>/dev/null || true
grep -q "Found [1-9][0-9]* LCM types" run/spy.log || { cat run/spy.log; fail "hexapod-spy found no types"; }

"$bin/hexapod-kin" urdf >run/tigerbug.urdf
grep -q '<joint name="leg6_ankle" type="revolute">' run/tigerbug.urdf || fail "no URDF"

# A program of one's own: find_package(hexapod) from the installed prefix, then it hears the
# installed controller's settings on the bus.
cmake -S user_project -B user_build -DCMAKE_PREFIX_PATH="$root/usr" -DCMAKE_BUILD_TYPE=Release \
  >run/user_cmake.log 2>&1 || { cat run/user_cmake.log; fail "find_package(hexapod) failed"; }
cmake --build user_build >run/user_build.log 2>&1 || { cat run/user_build.log; fail "the user program did not build"; }
"$bin/hexapod-gait" >run/gait.log 2>&1 &
pids+=($!)
user_build/hexapod_listen 10 >run/listen.txt || { cat run/gait.log; fail "the user program heard no controller"; }
cat run/listen.txt
grep -qxF "description $share/config/tigerbug.toml" run/listen.txt || fail "unexpected description"
echo "installed copy: mission walked $swings swings, replay exact, user program heard the controller"

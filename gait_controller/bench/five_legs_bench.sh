#!/usr/bin/env bash
# Five-leg benchmark, by hand (not in CI): builds five_legs_bench and prints, for each intact
# gait and for five legs with each leg failed, speed (m/s and % of the intact pair gait),
# lowest ground-truth static margin and largest tilt, as a Markdown table
# (gait_controller/README.md quotes it). About 3 s of one core.
#   gait_controller/bench/five_legs_bench.sh [BUILD_DIR] [ROBOT_TOML]
set -euo pipefail
build=${1:-build}
cmake --build "$build" --target five_legs_bench >/dev/null
"$build/bin/five_legs_bench" ${2:+"$2"} 2> >(grep -v '^$' | grep -v 'LCP internal error' >&2)

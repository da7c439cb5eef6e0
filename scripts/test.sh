#!/usr/bin/env bash
# The test command: installs the Debian packages, builds, and runs every test, all inside a
# private network namespace (tools/netns-run) so no test traffic can reach a real network.
#
#   scripts/test.sh              Release build in build/, all tests
#   scripts/test.sh --sanitize   the same with ASan+UBSan in build-asan/
#   extra arguments after -- go to ctest (e.g. -- -R kinematics)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"

args=("$@")  # kept for the re-run inside the namespace (the loop below consumes them)
build=build
cmake_args=(-DCMAKE_BUILD_TYPE=Release)
ctest_args=()
while [ $# -gt 0 ]; do
  case "$1" in
    --sanitize) build=build-asan; cmake_args=(-DCMAKE_BUILD_TYPE=RelWithDebInfo -DHEXAPOD_SANITIZE=ON -DHEXAPOD_BUILD_BENCHMARKS=OFF) ;;
    --) shift; ctest_args=("$@"); break ;;
    *) echo "usage: scripts/test.sh [--sanitize] [-- ctest args]" >&2; exit 2 ;;
  esac
  shift
done

if [ -z "${HEXAPOD_IN_NETNS:-}" ]; then
  bash scripts/install-deps.sh
  cmake -S . -B "$build" -G Ninja "${cmake_args[@]}"
  cmake --build "$build" -j "$(nproc)"
  # Re-run this script inside the private namespace; the tests that open LCM add one more
  # namespace of their own each (see cmake/HexapodTesting.cmake).
  export HEXAPOD_IN_NETNS=1
  exec tools/netns-run "$0" "${args[@]}"
fi

export ASAN_OPTIONS=detect_leaks=1:abort_on_error=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
ctest --test-dir "$build" --output-on-failure -j "$(nproc)" "${ctest_args[@]}"

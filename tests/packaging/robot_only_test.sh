#!/usr/bin/env bash
# Tests that a robot-only build (-DHEXAPOD_BUILD_SIM=OFF -DHEXAPOD_BUILD_STATION=OFF
# -DHEXAPOD_BUILD_JAVA=OFF) needs neither SDL2, OpenGL, ODE nor Java: it is configured with
# those packages made unfindable (pkg-config sees only lcm, libserial, libsodium and what they require;
# CMake may not look for SDL2, OpenGL or Java at all), tests and benchmarks included, and its
# build graph names none of them but has the robot's programs.
#   robot_only_test.sh CMAKE   (HEXAPOD_SOURCE_DIR from ctest)
set -euo pipefail
cmake=${1:?usage: robot_only_test.sh CMAKE}
src=${HEXAPOD_SOURCE_DIR:?}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

# pkg-config's view: lcm, libserial and libsodium, and the modules they require, nothing else.
mkdir "$work/pc"
todo=(lcm libserial libsodium)
while [ "${#todo[@]}" -gt 0 ]; do
  m=${todo[0]}
  todo=("${todo[@]:1}")
  [ -e "$work/pc/$m.pc" ] && continue
  ln -s "$(pkg-config --variable=pcfiledir "$m")/$m.pc" "$work/pc/$m.pc"
  for r in $(pkg-config --print-requires --print-requires-private "$m" | awk '{ print $1 }'); do
    todo+=("$r")
  done
done
echo "pkg-config sees: $(ls "$work/pc" | tr '\n' ' ')"

PKG_CONFIG_LIBDIR="$work/pc" PKG_CONFIG_PATH="" "$cmake" -S "$src" -B "$work/build" -G Ninja \
  -DHEXAPOD_BUILD_SIM=OFF -DHEXAPOD_BUILD_STATION=OFF -DHEXAPOD_BUILD_JAVA=OFF \
  -DCMAKE_DISABLE_FIND_PACKAGE_SDL2=ON -DCMAKE_DISABLE_FIND_PACKAGE_OpenGL=ON \
  -DCMAKE_DISABLE_FIND_PACKAGE_Java=ON >"$work/configure.log" 2>&1 ||
  { cat "$work/configure.log"; fail "the robot-only configure failed"; }

graph="$work/build/build.ninja"
if grep -nE -- '-lSDL2|libSDL2|SDL2/|include/SDL2|libGL|libGLU|libOpenGL|libode|javac|\.jar\b' "$graph" | head; then
  fail "the robot-only build graph names SDL2, OpenGL, ODE or Java (above)"
fi
for t in hexapod-gait hexapod-servo hexapod-log hexapod-launch hexapod-kin urdf_test; do
  grep -q "^build [^:]*/$t:" "$graph" || grep -q "^build $t:" "$graph" || fail "no target $t"
done
for t in hexapod-sim hexapod-teleop hexapod-view hexapod-spy; do
  if grep -q "bin/$t\b" "$graph"; then fail "a robot-only build has $t"; fi
done
tests=$(cd "$work/build" && ctest -N | sed -n 's/^Total Tests: //p')
echo "PASS: robot-only configure without SDL2, OpenGL, ODE, Java; $tests tests in its build"

#!/usr/bin/env bash
# Tests the Debian packages (cmake/HexapodPackaging.cmake): cpack builds them from this build
# tree; each holds the programs it should and no other (no benchmark, no test tool); the
# robot's packages need no SDL2, OpenGL, ODE or Java; apt accepts their dependencies; no file
# in them names the source or build tree. Then all of them are extracted into a fresh root and
# installed_run.sh runs from its usr/bin with the source and build trees hidden (empty folders
# mounted over them): a short scripted mission, its report and replay, and a program of one's
# own built with find_package(hexapod) against the installed hexapod-dev.
#   package_test.sh CPACK   (HEXAPOD_BIN, HEXAPOD_SOURCE_DIR from ctest)
set -euo pipefail
cpack=${1:?usage: package_test.sh CPACK}
src=$(cd "${HEXAPOD_SOURCE_DIR:?}" && pwd -P)
build=$(cd "${HEXAPOD_BIN:?}/.." && pwd -P)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
case "$(cd "$work" && pwd -P)/" in "$src"/* | "$build"/*) fail "$work lies inside a tree it must hide" ;; esac
seconds() { awk -v a="$1" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }'; }

t0=$(date +%s.%N)
"$cpack" -G DEB --config "$build/CPackConfig.cmake" -B "$work/debs" >"$work/cpack.log" 2>&1 ||
  { cat "$work/cpack.log"; fail "cpack failed"; }
echo "cpack: $(seconds "$t0") s"
debs=("$work"/debs/*.deb)
for d in "${debs[@]}"; do
  printf '%-40s %8s bytes  Depends: %s\n' "$(basename "$d")" "$(stat -c %s "$d")" "$(dpkg-deb -f "$d" Depends)"
done
[ "$(for d in "${debs[@]}"; do dpkg-deb -f "$d" Package; done | sort | tr '\n' ' ')" = \
  "hexapod-common hexapod-dev hexapod-robot hexapod-sim hexapod-station " ] || fail "not the five packages"

# Each package's programs, exactly.
for d in "${debs[@]}"; do dpkg-deb -c "$d" | awk '{ print $6 }' >"$d.files"; done
programs() { sed -n 's|^\./usr/bin/\(..*\)|\1|p' "$work"/debs/"$1"_*.deb.files | sort | tr '\n' ' '; }
expect_programs() {
  [ "$(programs "$1")" = "$2" ] || fail "$1 holds the programs '$(programs "$1")', expected '$2'"
}
expect_programs hexapod-common "hexapod-key hexapod-kin hexapod-launch hexapod-log hexapod-mission-report "
expect_programs hexapod-robot "hexapod-gait hexapod-gait-offline hexapod-servo hexapod-servo-emu hexapod-twin-compare "
expect_programs hexapod-sim "hexapod-sim hexapod-sweep "
expect_programs hexapod-station "hexapod-spy hexapod-teleop hexapod-view "
expect_programs hexapod-dev ""
grep -q '^\./usr/lib/systemd/system/hexapod-robot.service$' "$work"/debs/hexapod-robot_*.deb.files ||
  fail "hexapod-robot has no systemd unit"

# A robot computer gets no simulator, graphics or Java libraries.
for p in hexapod-common hexapod-robot; do
  deps=$(dpkg-deb -f "$work"/debs/"$p"_*.deb Depends)
  if grep -qiE 'sdl|libgl|opengl|libode|java|jre' <<<"$deps"; then fail "$p depends on $deps"; fi
done

# Every dependency is a package apt knows (a simulation: nothing is installed).
apt-get -s -o Debug::NoLocking=1 install "${debs[@]}" >"$work/apt.log" 2>&1 ||
  { cat "$work/apt.log"; fail "apt-get refuses the packages' dependencies"; }
grep '^Inst hexapod-' "$work/apt.log"

# No path of this machine's trees inside any file of any package.
root="$work/root"
for d in "${debs[@]}"; do dpkg-deb -x "$d" "$root"; done
if grep -rlaF -e "$src" -e "$build" "$root"; then fail "the files above name the source or build tree"; fi

# The installed copy, run with the trees hidden.
cp "$(dirname "$0")/installed_run.sh" "$work/"
cp -r "$(dirname "$0")/user_project" "$work/"
t1=$(date +%s.%N)
cd "$work"  # not a working folder inside the trees either
unshare -m --propagation private bash -c '
  for dir in "$@"; do
    if [ -d "$dir" ]; then mount -t tmpfs -o ro tmpfs "$dir" || exit 1; fi
    if [ -n "$(ls -A "$dir" 2>/dev/null)" ]; then echo "FAIL: $dir is not hidden"; exit 1; fi
  done
  exec env -u HEXAPOD_SOURCE_DIR -u HEXAPOD_BIN -u LD_LIBRARY_PATH PATH=/usr/bin:/bin \
    bash "'"$work"'/installed_run.sh" "'"$root"'" "'"$work"'"' hide "$build" "$src"
echo "installed run: $(seconds "$t1") s"
echo "PASS: packages built, extracted and run without the source tree"

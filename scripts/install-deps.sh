#!/usr/bin/env bash
# Installs exactly the Debian (bookworm) packages the build, the tools and the tests need.
# Idempotent: packages already present are left alone and apt is not even asked.
# Run as root (or with sudo) on a fresh Debian bookworm machine.
set -euo pipefail

packages=(
  # toolchain (clang-format: format_test checks the tree against .clang-format)
  build-essential cmake ninja-build pkg-config git clang-format
  # message bus: headers, lcm-gen/lcm-logger, and lcm.jar for lcm-spy
  liblcm-dev liblcm-bin liblcm-java default-jdk-headless libjchart2d-java
  # maths, physics, input
  libeigen3-dev libode-dev libsdl2-dev
  # config files, command lines, JSON, serial ports
  libtomlplusplus-dev libcli11-dev nlohmann-json3-dev libserial-dev libsodium-dev
  # tests and benchmarks (orocos-kdl: the benchmark's comparison and the URDF's FK in
  # urdf_test; urdfdom: check_urdf and the URDF parser there)
  libgtest-dev libgmock-dev librapidcheck-dev libbenchmark-dev liborocos-kdl-dev
  liburdfdom-dev liburdfdom-tools
  # plots, private network namespaces for the tests, the viewer's off-screen X server
  gnuplot-nox iproute2 util-linux procps xvfb xauth libgl-dev libglu1-mesa-dev
  # the viewer's overlay text and PNG screenshots
  libsdl2-ttf-dev fonts-dejavu-core libpng-dev
  # hexapod-sweep's Slurm test: a single-node cluster on localhost (munge comes with them)
  slurmctld slurmd slurm-client
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ "${#missing[@]}" -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"

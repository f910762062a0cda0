#!/usr/bin/env bash
# catsim set-up on Debian 12: installs what is missing, builds, then
#   tools/setup.sh run   runs the default scenario
#   tools/setup.sh test  runs the whole test suite
# Extra arguments after `run` go to catsim-host (e.g. --rtf 1, speed:=5).
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(build-essential cmake ninja-build pkg-config
  iceoryx libiceoryx-posh-dev libiceoryx-hoofs-dev libiceoryx-introspection-dev libacl1-dev
  libbullet-dev libeigen3-dev libboost-dev libboost-filesystem-dev catch2 libyaml-cpp-dev
  libbz2-dev liblz4-dev libssl-dev libcairo2-dev libpng-dev libfontconfig-dev fonts-dejavu-core libmuparserx-dev
  libmimalloc-dev libembree-dev libegl-dev libopengl-dev libgl1-mesa-dri libegl-mesa0 nlohmann-json3-dev
  libroscpp-dev libtopic-tools-dev libgeometry-msgs-dev libstd-msgs-dev ros-core python3-geometry-msgs python3-std-msgs
  python3-yaml python3-rosbag python3-std-msgs python3-geometry-msgs python3-sensor-msgs python3-nav-msgs python3-rosgraph-msgs python3-tf2-msgs python3-visualization-msgs
  pybind11-dev python3-dev python3-numpy
  cyclonedds-dev libfastcdr-dev)  # ROS 2 on the wire (catsim::ros2); Fast-CDR: the tests hold its bytes to it

# only the test suite needs these: a one-node Slurm cluster for the sweep's job-array test,
# Debian's Chromium for the viewer's browser tests, pytest for the Python package's,
# Fast-DDS and fastddsgen for the other ROS 2 vendor
[ "${1:-run}" = test ] && packages+=(slurm-wlm munge chromium python3-pytest libfastrtps-dev fastddsgen)
# Node.js and npm build the viewer's page (a machine may have them from elsewhere)
command -v node >/dev/null && command -v npm >/dev/null || packages+=(nodejs npm)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "== installing: ${missing[*]}"
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -qq
  # services (munge, slurm) must not start on their own: a policy-rc.d that refuses, for the install
  policy_made=
  if [ ! -e /usr/sbin/policy-rc.d ]; then
    printf '#!/bin/sh\nexit 101\n' | "${sudo_cmd[@]}" tee /usr/sbin/policy-rc.d >/dev/null
    "${sudo_cmd[@]}" chmod +x /usr/sbin/policy-rc.d
    policy_made=1
  fi
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get -o DPkg::Lock::Timeout=600 install -y -qq \
    --no-install-recommends "${missing[@]}" >/dev/null
  [ -z "$policy_made" ] || "${sudo_cmd[@]}" rm -f /usr/sbin/policy-rc.d
fi

# the viewer's page and its tests: the npm packages package-lock.json pins
web=tools/catsim-view/web
if [ ! -e $web/node_modules/.package-lock.json ] || [ $web/package-lock.json -nt $web/node_modules/.package-lock.json ]; then
  echo "== npm packages for the viewer's page ($web)"
  (cd $web && npm ci --no-audit --no-fund --loglevel=error >/dev/null)
fi

echo "== building (build/)"
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build build -j "$(nproc)"

what=${1:-run}
shift || true
case "$what" in
  run) exec build/bin/catsim-host configs/default.yaml "$@" ;;
  test) cd build && exec ctest -j2 --output-on-failure "$@" ;;
  build) ;;
  *) echo "usage: tools/setup.sh run|test|build" >&2; exit 2 ;;
esac

#!/usr/bin/env bash
# Installs catsim to a fresh prefix, builds sdk/examples/speed_limiter against
# the installed SDK with find_package(catsim), and runs it in the installed host
# (which must find the installed stepvel plugin by itself).
set -euo pipefail
build=$1 src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" >/dev/null
cmake -S "$src/sdk/examples/speed_limiter" -B "$work/example" -DCMAKE_PREFIX_PATH="$work/prefix" >/dev/null
cmake --build "$work/example" >/dev/null
test -f "$work/example/plugins/speed_limiter/libcatsim_speed_limiter.so"
unset CATSIM_PLUGIN_PATH
export CATSIM_PLUGIN_PATH="$work/example/plugins"
out=$("$work/prefix/bin/catsim-host" "$src/sdk/examples/speed_limiter/scenario.yaml" --stats --quiet)
echo "$out"
# the installed host found the installed stepvel and the example's library
grep -q "car.stepvel .* 41 " <<<"$out" || { echo "FAIL: stepvel did not run 41 times"; exit 1; }
grep -q "car.speed_limiter .* 2000 " <<<"$out" || { echo "FAIL: speed_limiter did not run every tick"; exit 1; }
grep -q "^/car/cmd_vel  *41$" <<<"$out" || { echo "FAIL: the example did not pass 41 commands on"; exit 1; }
grep -q "^/car/limited  *41$" <<<"$out" || { echo "FAIL: the example did not publish /car/limited"; exit 1; }
# the installed host describes the installed plugin
"$work/prefix/bin/catsim-host" --describe stepvel | grep -q "constVel (double) default 0.0 \[m/s\]"
echo "out-of-tree example: 1 passed, 0 failed"

#!/usr/bin/env bash
# What a third party does with an installed catsim:
#  1. install catsim to a fresh prefix;
#  2. build sdk/examples/speed_limiter against it (find_package(catsim)) and run its
#     fixture test, which loads the installed physics_bullet beside the example;
#  3. install the example into catsim's prefix with its own `cmake --install`;
#  4. run a scenario with the installed host and no CATSIM_PLUGIN_PATH: it finds the
#     example, the installed stepvel and the installed recorder;
#  5. read the recorded bag with a program built against the installed catsim::bag;
#  6. build a controller in a process of its own against the installed client face;
#  7. build sdk/examples/embed_cruise against the installed embedding face (catsim::host)
#     and run a scenario inside it, driving the car from its own loop.
set -euo pipefail
build=$1 src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
unset CATSIM_PLUGIN_PATH
prefix="$work/prefix"
cmake --install "$build" --prefix "$prefix" >/dev/null

cmake -S "$src/sdk/examples/speed_limiter" -B "$work/example" -DCMAKE_PREFIX_PATH="$prefix" >/dev/null
cmake --build "$work/example" >/dev/null
test -f "$work/example/plugins/speed_limiter/libcatsim_speed_limiter.so"
ctest --test-dir "$work/example" --output-on-failure
installed=$(cmake --install "$work/example" --prefix "$prefix")
echo "$installed"
grep -q "catsim/plugins/speed_limiter/libcatsim_speed_limiter.so" <<<"$installed" ||
  { echo "FAIL: cmake --install of the example installed no plugin library"; exit 1; }

out=$(cd "$work" && "$prefix/bin/catsim-host" "$src/sdk/examples/speed_limiter/scenario.yaml" --stats --quiet \
  --record "$work/run.bag")
echo "$out"
# the installed host found the installed example, stepvel and recorder by itself
grep -q "car.stepvel .* 41 " <<<"$out" || { echo "FAIL: stepvel did not run 41 times"; exit 1; }
grep -q "car.speed_limiter .* 2000 " <<<"$out" || { echo "FAIL: speed_limiter did not run every tick"; exit 1; }
grep -q "^/car/cmd_vel  *41$" <<<"$out" || { echo "FAIL: the example did not pass 41 commands on"; exit 1; }
grep -q "^/car/limited  *41$" <<<"$out" || { echo "FAIL: the example did not publish /car/limited"; exit 1; }
# the installed host describes the installed plugins
"$prefix/bin/catsim-host" --describe stepvel | grep -q "constVel (double) default 0.0 \[m/s\]"
"$prefix/bin/catsim-host" --describe speed_limiter | grep -q "max_speed (double) default 5.0 \[m/s\]"

cmake -S "$src/sdk/examples/bag_summary" -B "$work/summary" -DCMAKE_PREFIX_PATH="$prefix" >/dev/null
cmake --build "$work/summary" >/dev/null
summary=$("$work/summary/bag_summary" "$work/run.bag")
echo "$summary"
grep -q "^/car/cmd_vel 41 .*linear.x=4 " <<<"$summary" || { echo "FAIL: the bag does not hold 41 commands at 4 m/s"; exit 1; }
grep -q "^/car/cmd_raw 41 .*linear.x=9 " <<<"$summary" || { echo "FAIL: the bag does not hold stepvel's 9 m/s"; exit 1; }
# a controller in a process of its own, built against the installed client face
cmake -S "$src/sdk/examples/external_velocity" -B "$work/external" -DCMAKE_PREFIX_PATH="$prefix" >/dev/null
cmake --build "$work/external" >/dev/null
test -x "$work/external/external_velocity" || { echo "FAIL: external_velocity did not build against the install"; exit 1; }
"$work/external/external_velocity" 2>/dev/null && { echo "FAIL: external_velocity ran without a robot"; exit 1; }
# a scenario run inside a program of its own, built against the installed embedding face
cmake -S "$src/sdk/examples/embed_cruise" -B "$work/embed" -DCMAKE_PREFIX_PATH="$prefix" >/dev/null
cmake --build "$work/embed" >/dev/null
cruise=$(CATSIM_PLUGIN_PATH= "$work/embed/embed_cruise" 8 20) || { echo "FAIL: embed_cruise: $cruise"; exit 1; }
echo "$cruise" | tail -3
grep -q "^ended: duration at 20.00 s" <<<"$cruise" || { echo "FAIL: the embedded run did not end at its duration"; exit 1; }
# the installed Python package: a catsim.Host from it, and the installed host running a Python
# controller (the plugin finds the installed package beside it, no PYTHONPATH)
site="$prefix/lib/python3/dist-packages"
test -f "$site/catsim/__init__.py" || { echo "FAIL: cmake --install put no Python package in $site"; exit 1; }
py=$(cd "$work" && CATSIM_PLUGIN_PATH= PYTHONPATH="$site" /usr/bin/python3 -c '
import catsim, sys
print(catsim.__file__)
with catsim.Host(sys.argv[1], args={"controller": "python", "out": "pyrun"}, quiet=True, broker=False) as h:
    v = h.subscribe("/ego/vel"); h.step(2000); print("ego at", round(v.latest().linear.x, 2))
' "$prefix/share/catsim/configs/paper_velocity_control.yaml") || { echo "FAIL: the installed package: $py"; exit 1; }
echo "$py"
grep -q "^$site/catsim/__init__.py" <<<"$py" || { echo "FAIL: catsim was not imported from the install"; exit 1; }
(cd "$work" && CATSIM_PLUGIN_PATH= PYTHONPATH= "$prefix/bin/catsim-host" "$prefix/share/catsim/configs/paper_velocity_control.yaml" \
  controller:=python out:=hostrun --duration 5 --quiet) || { echo "FAIL: the installed host ran no Python controller"; exit 1; }
test -s "$work/hostrun/paper.bag" || { echo "FAIL: the installed host's Python run wrote no bag"; exit 1; }
# the installed host's /world/description names its world file relative to the install, not by this machine's folders
"$prefix/bin/catsim-bag" export "$work/hostrun/paper.bag" --csv "$work/description" /world/description >/dev/null
grep -q ",empty,share/catsim/data/worlds/empty.yaml," "$work/description/world-description.csv" ||
  { echo "FAIL: /world/description does not name share/catsim/data/worlds/empty.yaml:"; head -c 300 "$work/description/world-description.csv"; exit 1; }
! grep -q "$prefix" "$work/description/world-description.csv" || { echo "FAIL: /world/description names the prefix"; exit 1; }
echo "out-of-tree: 9 passed, 0 failed"

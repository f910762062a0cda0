#!/usr/bin/env bash
# bench_ros2: the cost of a lock-step period with the ego's controller outside the host. The
# paper's experiment on a 30 s stop-and-go profile (600 periods of 50 ms), run three ways in one
# run of this script: the velocity_control plugin in the host (the baseline), a ROS 2 node
# (the Fast-DDS stand-in of tests/sdk/ros2) through ros2_bridge, a roscpp node (the stand-in of
# tests/plugins/ros1_bridge) through ros1_bridge; each at --rtf max in lock step. Prints wall
# time, real-time factor, and each bridge's wall time a period beyond the plugin's. In a
# network namespace with only loopback (as the tests run), so nothing else on the wire.
#   bench_ros2 [--quick]      (--quick: 5 s of profile, a check that it runs)
set -euo pipefail
src="@PROJECT_SOURCE_DIR@" bin="@CMAKE_RUNTIME_OUTPUT_DIRECTORY@"
fastdds="$bin/fastdds_node" rosnode="$bin/catsim_test_velocity_node"
source "@PROJECT_SOURCE_DIR@/tests/support/netns.sh"
seconds=30
[ "${1:-}" = --quick ] && seconds=5
w=$(mktemp -d)
pids=()
trap 'for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done; rm -rf "$w"' EXIT
export CATSIM_PLUGIN_PATH=${CATSIM_PLUGIN_PATH:-@CATSIM_PLUGIN_BUILD_DIR@}
/usr/bin/python3 "$src/tests/support/stop_and_go.py" "$w/profile.csv" "$seconds"
periods=$((seconds * 20))
# the host's own figure: "sim time S s in W s wall"
wall() { sed -n 's/^sim time [0-9.]* s in \([0-9.]*\) s wall.*/\1/p' "$1"; }
run() {  # $1: name, then the host's arguments
  local name=$1
  shift
  "$bin/catsim-host" "$@" profile:="$w/profile.csv" out:="$w/$name" --rtf max --no-broker --stats >"$w/$name.txt" 2>&1 ||
    { cat "$w/$name.txt"; exit 1; }
}

run plugin "$src/configs/paper_velocity_control.yaml"

"$fastdds" control 2.5 >"$w/ros2_node.txt" 2>&1 &
pids+=($!)
run ros2 "$src/configs/paper_velocity_control_ros2.yaml" lockstep:=true peers:=127.0.0.1

ros1=skipped
if command -v roscore >/dev/null && [ -x "$rosnode" ]; then
  export PATH=/usr/bin:$PATH ROS_HOME=$w/home ROS_LOG_DIR=$w/log ROS_HOSTNAME=127.0.0.1
  port=$(/usr/bin/python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1",0)); print(s.getsockname()[1])')
  export ROS_MASTER_URI=http://127.0.0.1:$port
  roscore -p "$port" </dev/null >"$w/roscore.log" 2>&1 &
  pids+=($!)
  for i in $(seq 100); do rostopic list >/dev/null 2>&1 && break; sleep 0.2; done
  run ros1 "$src/configs/paper_velocity_control_ros.yaml" lockstep:=true &
  host=$!
  for i in $(seq 100); do [ "$(rosparam get /use_sim_time 2>/dev/null)" = true ] && break; sleep 0.1; done
  "$rosnode" 2.5 __name:=bench_node </dev/null >"$w/ros1_node.log" 2>&1 &
  pids+=($!)
  wait $host
  ros1=done
fi

/usr/bin/python3 - "$periods" "$seconds" "$(wall "$w/plugin.txt")" "$(wall "$w/ros2.txt")" \
  "$([ $ros1 = done ] && wall "$w/ros1.txt" || echo nan)" <<'PY'
import math, sys
periods, sim = int(sys.argv[1]), float(sys.argv[2])
plugin, ros2, ros1 = (float(x) for x in sys.argv[3:6])
print(f"bench_ros2: the paper's experiment, {sim:g} s of sim time, {periods} lock-step periods of 50 ms, --rtf max")
print(f"{'controller':<34}{'wall s':>9}{'rtf':>9}{'ms a period beyond the plugin':>32}")
print(f"{'velocity_control plugin (baseline)':<34}{plugin:>9.3f}{sim / plugin:>9.1f}{'-':>32}")
for name, t in (("ROS 2 node, Fast-DDS (ros2_bridge)", ros2), ("ROS 1 node, roscpp (ros1_bridge)", ros1)):
    if math.isnan(t):
        print(f"{name:<34}{'(no ROS 1 here)':>9}")
        continue
    print(f"{name:<34}{t:>9.3f}{sim / t:>9.1f}{(t - plugin) / periods * 1e3:>32.2f}")
if not math.isnan(ros1):
    print(f"ROS 2 bridge's period overhead / ROS 1 bridge's: {(ros2 - plugin) / (ros1 - plugin):.2f}")
PY

#!/usr/bin/env bash
# ros1_bridge against real ROS 1 (Debian's ros-core and roscpp), started here:
#  1. a roscpp node (velocity_node, the tutorial's law) drives the ego through the bridge in
#     lock step: the run matches the velocity_control plugin's within a stated tolerance;
#  2. rostopic echo and rostopic hz see the bridged topics with their types and rates;
#  3. faults: no master at start is one line before the run.
#   tests/plugins/ros1_bridge/ros_bridge.sh BIN_DIR SOURCE_DIR NODE
set -euo pipefail
bin=$1 src=$2 node=$3
export PATH=/usr/bin:$PATH
unset PYTHONHOME PYTHONPATH
w=$(mktemp -d /tmp/catsim_ros.XXXXXX)
export ROS_HOME=$w/home ROS_LOG_DIR=$w/log ROS_HOSTNAME=127.0.0.1
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done
  pkill -f "rosmaster.*$port" 2>/dev/null || true
  pkill -f "rosout.*__master:=http://127.0.0.1:$port" 2>/dev/null || true
  sleep 0.3
  [ -n "${KEEP:-}" ] || rm -rf "$w"
}
trap cleanup EXIT
port=$(/usr/bin/python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1",0)); print(s.getsockname()[1])')
export ROS_MASTER_URI=http://127.0.0.1:$port
fail() { echo "ros_bridge: FAIL: $*"; exit 1; }

# a short stop-and-go profile: 40 s
/usr/bin/python3 - "$w/profile.csv" <<'PY'
import sys, math
with open(sys.argv[1], "w") as f:
    f.write("Time,speed\n")
    for i in range(401):
        t = i * 0.1
        v = max(0.0, 4.0 * math.sin(math.pi * t / 20.0)) if t < 40 else 0.0
        f.write(f"{t:.1f},{v:.3f}\n")
PY

# 3a. no master: one line, before the run
set +e
out=$("$bin/catsim-host" "$src/configs/paper_velocity_control_ros.yaml" profile:="$w/profile.csv" out:="$w/nomaster" --quiet 2>&1)
rc=$?
set -e
[ $rc -ne 0 ] || fail "the host ran without a ROS master"
[ "$(wc -l <<<"$out")" = 1 ] || fail "no master: more than one line: $out"
grep -q "no ROS master answers at $ROS_MASTER_URI" <<<"$out" || fail "no master: $out"

roscore -p "$port" </dev/null >"$w/roscore.log" 2>&1 &
pids+=($!)
for i in $(seq 100); do rostopic list >/dev/null 2>&1 && break; sleep 0.2; done
rostopic list >/dev/null 2>&1 || fail "roscore did not start"

# the reference: the same experiment with the plugin
"$bin/catsim-host" "$src/configs/paper_velocity_control.yaml" profile:="$w/profile.csv" out:="$w/plugin" --quiet >/dev/null

# 1. the node in lock step (--rtf max: the host waits for it each period)
"$node" 2.5 __name:=velocity_node </dev/null >"$w/node.log" 2>&1 &
nodepid=$!
pids+=($nodepid)
"$bin/catsim-host" "$src/configs/paper_velocity_control_ros.yaml" profile:="$w/profile.csv" out:="$w/ros" lockstep:=true \
  --quiet >"$w/ros_host.log" 2>&1 || { cat "$w/ros_host.log"; fail "the lock-step run failed"; }
/usr/bin/python3 - "$w/plugin/paper.bag" "$w/ros/paper.bag" <<'PY' || fail "the ROS run does not match the plugin's"
import sys, rosbag, bisect
def series(path, topic, field):
    out = []
    for _, m, t in rosbag.Bag(path).read_messages(topics=[topic]):
        out.append((t.to_sec(), eval("m." + field)))
    return out
def at(s, t):
    i = bisect.bisect_right([x[0] for x in s], t) - 1
    return s[max(i, 0)][1]
# the bang-bang law turns a period's latency into a switch one period later: the
# tolerance is on the mean difference over the run, and on the largest for the headway
for topic, field, mean_tol, max_tol in [("/ego/vel", "linear.x", 0.15, 1.5), ("/ego/lead_dist", "data", 0.5, 2.0)]:
    a, b = series(sys.argv[1], topic, field), series(sys.argv[2], topic, field)
    assert a and b, topic
    diffs = [abs(at(b, t) - v) for t, v in a if t > 1.0]
    mean, big = sum(diffs) / len(diffs), max(diffs)
    print(f"ros_bridge: {topic} {field}: difference to the plugin's run: mean {mean:.4f} (tolerance {mean_tol}), "
          f"largest {big:.4f} (tolerance {max_tol})")
    assert mean <= mean_tol and big <= max_tol, topic
hits = list(rosbag.Bag(sys.argv[2]).read_messages(topics=["/ego/collisions"]))
assert not hits, "collision"
PY

# 2. rostopic sees the bridged topics, their types and rates (a real-time run in the background)
"$bin/catsim-host" "$src/configs/paper_velocity_control_ros.yaml" profile:="$w/profile.csv" out:="$w/live" --rtf 1 \
  --duration 15 --quiet >"$w/live.log" 2>&1 &
live=$!
pids+=($live)
sleep 3
echo_out=$(timeout 20 rostopic echo -n 1 /ego/vel 2>&1) || fail "rostopic echo /ego/vel: $echo_out"
grep -q "linear:" <<<"$echo_out" || fail "rostopic echo /ego/vel printed: $echo_out"
type=$(rostopic type /ego/front_laser_points)
[ "$type" = sensor_msgs/LaserScan ] || fail "rostopic type /ego/front_laser_points: $type"
hz=$(timeout 8 rostopic hz /ego/front_laser_points -w 20 2>&1 || true)
rate=$(grep -o "average rate: [0-9.]*" <<<"$hz" | tail -1 | awk '{print $3}')
[ -n "$rate" ] || fail "rostopic hz printed: $hz"
/usr/bin/python3 -c "import sys; r=float('$rate'); sys.exit(0 if 25 <= r <= 35 else 1)" || fail "laser at $rate Hz, not ~30"
echo "ros_bridge: rostopic hz /ego/front_laser_points: $rate Hz (the laser's 30 Hz)"
wait $live || fail "the live run failed: $(cat "$w/live.log")"

echo "ros_bridge: all passed"

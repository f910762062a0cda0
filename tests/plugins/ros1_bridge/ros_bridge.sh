#!/usr/bin/env bash
# ros1_bridge against real ROS 1 (Debian's ros-core and roscpp), started here:
#  1. a roscpp node (velocity_node, the tutorial's law on a ROS timer), started after the host
#     as a user would, drives the ego through the bridge in lock step: the run is exactly the
#     velocity_control plugin's; `rosbag record` on the ROS side captures what catsim records;
#  2. rostopic echo and rostopic hz see the bridged topics with their types and rates;
#  3. faults: no master at start is one line before the run, or waited for; a node publishing the wrong type
#     is one warning naming it; the node killed mid-run in lock step stops the run with one
#     line naming the topic and the node, the bag kept; the master killed mid-run is one
#     warning and the run goes on, exactly as before.
# Every host is --isolated (an iceoryx of its own), so this test takes no lock.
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
fail() {
  echo "ros_bridge: FAIL: $*"
  exit 1
}
host() { "$bin/catsim-host" --isolated "$@"; }
ros_host() { host "$src/configs/paper_velocity_control_ros.yaml" profile:="$w/profile.csv" "$@"; }
# a node as a user starts one: after the host (which sets /use_sim_time), under its own name
start_node() {
  for i in $(seq 100); do
    [ "$(rosparam get /use_sim_time 2>/dev/null)" = true ] && break
    sleep 0.1
  done
  "$node" 2.5 __name:="$1" </dev/null >"$w/$1.log" 2>&1 &
  nodepid=$!
  pids+=($nodepid)
}
# the run against the plugin's: every /ego/vel, /ego/odom, /ego/lead_dist, /ego/rel_vel message
# the same (time and bytes), and every command; the plugin's first command, at the first tick,
# comes before the node's first (a ROS timer on /clock first fires one period in)
exact() {
  /usr/bin/python3 - "$w/plugin/paper.bag" "$1" <<'PY'
import sys, rosbag
def msgs(path, topic):
    return [(t.to_nsec(), raw[1]) for _, raw, t in rosbag.Bag(path).read_messages(topics=[topic], raw=True)]
for topic in ["/ego/vel", "/ego/odom", "/ego/lead_dist", "/ego/rel_vel", "/ego/cmd_vel"]:
    a, b = msgs(sys.argv[1], topic), msgs(sys.argv[2], topic)
    if topic == "/ego/cmd_vel":
        a = a[1:]
    first = next((x[0] / 1e9 for x, y in zip(a, b) if x != y), None)
    assert a == b, f"{topic}: {len(a)} and {len(b)} messages, first difference at {first} s"
    print(f"ros_bridge: {topic}: {len(b)} messages, each the plugin's (time and bytes)")
PY
}

# a short stop-and-go profile: 40 s
/usr/bin/python3 "$src/tests/support/stop_and_go.py" "$w/profile.csv" 40

# 3a. no master: one line, before the run
set +e
out=$(ros_host out:="$w/nomaster" --quiet 2>&1)
rc=$?
set -e
[ $rc -ne 0 ] || fail "the host ran without a ROS master"
[ "$(wc -l <<<"$out")" = 1 ] || fail "no master: more than one line: $out"
grep -q "no ROS master answers at $ROS_MASTER_URI" <<<"$out" || fail "no master: $out"

# 3b. wait_for_master: a host started before its master waits for it
host "$src/tests/plugins/ros1_bridge/wait_for_master.yaml" --quiet >"$w/wait.log" 2>&1 &
waiting=$!
sleep 1.5
kill -0 $waiting 2>/dev/null || fail "wait_for_master: the host did not wait: $(cat "$w/wait.log")"
roscore -p "$port" </dev/null >"$w/roscore.log" 2>&1 &
pids+=($!)
wait $waiting || fail "wait_for_master: the host failed once the master came: $(cat "$w/wait.log")"
echo "ros_bridge: no master at start: one line, or (wait_for_master) the host waits for it"
for i in $(seq 100); do
  rostopic list >/dev/null 2>&1 && break
  sleep 0.2
done
rostopic list >/dev/null 2>&1 || fail "roscore did not start"

# 3e. every bridge parameter is checked before roscpp is touched: one line each, exit 1 (not
#     roscpp's abort or trap); a master that takes the connection and never answers is given up
#     within its time limit
/usr/bin/python3 - "$w/mute.port" <<'PY' &
import socket, sys, time
s = socket.socket(); s.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1); s.bind(("127.0.0.1", 0)); s.listen(16)
open(sys.argv[1], "w").write(str(s.getsockname()[1]))
held = []
end = time.time() + 120
while time.time() < end:
    s.settimeout(1)
    try:
        held.append(s.accept()[0])   # taken, never answered
    except socket.timeout:
        pass
PY
pids+=($!)
for i in $(seq 50); do [ -s "$w/mute.port" ] && break; sleep 0.1; done
mute=$(cat "$w/mute.port")
bad_param() {
  printf 'vehicles: [{robot: ego}, {robot: leader, X: 30}]\nplugins:\n  - plugin: physics_bullet\n  - {plugin: stepvel, robot: leader}\n  - {plugin: ros1_bridge, params: {%s}}\n' "$1" >"$w/bad.yaml"
  set +e
  out=$(timeout 30 "$bin/catsim-host" --isolated "$w/bad.yaml" --duration 1 --quiet 2>&1)
  rc=$?
  set -e
  [ $rc = 1 ] || fail "$1: exit $rc: $out"
  [ "$(wc -l <<<"$out")" = 1 ] || fail "$1: more than one line: $out"
  grep -qF "$2" <<<"$out" || fail "$1: $out"
}
bad_param "to_ros: /clock /nope" "to_ros: /nope is not a channel of this scenario"
bad_param "to_ros: /clock /ego/vel, from_ros: /nope" "from_ros: /nope is not a channel of this scenario"
bad_param "to_ros: /clock /ego/vel, from_ros: /leader/cmd_vel" "from_ros: advertise(/leader/cmd_vel): leader.stepvel"
bad_param "to_ros: /clock /ego/vel, from_ros: /clock" "from_ros: advertise(/clock): the host publishes it itself"
bad_param "to_ros: /clock /ego/vel, master_uri: notauri" "master_uri: 'notauri' is not a ROS master URI (http://HOST:PORT"
bad_param "to_ros: /clock /ego/vel, master_uri: 'http://127.0.0.1'" "is not a ROS master URI"
bad_param "to_ros: /clock /ego/vel, master_uri: 'http://127.0.0.1:99999'" "is not a ROS master URI"
bad_param "to_ros: /clock /ego/vel, node_name: 'two words'" "node_name: 'two words' is not a ROS node name"
bad_param "to_ros: /clock /ego/vel, node_name: ''" "is not a ROS node name"
t0=$(date +%s)
bad_param "to_ros: /clock /ego/vel, master_uri: 'http://127.0.0.1:$mute'" "no ROS master answers at http://127.0.0.1:$mute within 2 s"
[ $(($(date +%s) - t0)) -le 10 ] || fail "a master that never answers held the host $(($(date +%s) - t0)) s"
echo "ros_bridge: bad parameters and a master that never answers: one line each, before roscpp"

# the reference: the same experiment with the plugin
host "$src/configs/paper_velocity_control.yaml" profile:="$w/profile.csv" out:="$w/plugin" --quiet >/dev/null

# 1. lock step, in a user's order: `rosbag record` waiting, the host, then the node (the
#    recorder that `rosbag record` runs: Debian's Python 3.11 wrapper fails on SIGINT)
/usr/lib/rosbag/record -O "$w/rosside.bag" /ego/vel /ego/lead_dist /ego/rel_vel /ego/cmd_vel __name:=recorder \
  </dev/null >"$w/rosbag.log" 2>&1 &
rb=$!
pids+=($rb)
for i in $(seq 100); do
  rostopic info /ego/vel 2>/dev/null | grep -q /recorder && break
  sleep 0.1
done
ros_host out:="$w/ros" lockstep:=true --quiet >"$w/ros_host.log" 2>&1 &
hostpid=$!
start_node velocity_node
wait $hostpid || {
  cat "$w/ros_host.log"
  fail "the lock-step run failed"
}
exact "$w/ros/paper.bag" || fail "the lock-step run is not the plugin's"
# the run's end puts /use_sim_time back: unset, as it was before the first host set it
if rosparam get /use_sim_time >/dev/null 2>&1; then fail "/use_sim_time is still set after the run"; fi
echo "ros_bridge: /use_sim_time unset again when the run ends"
kill -INT $rb
wait $rb || true
[ -f "$w/rosside.bag" ] || fail "rosbag record wrote no bag: $(cat "$w/rosbag.log")"
/usr/bin/python3 - "$w/ros/paper.bag" "$w/rosside.bag" <<'PY' || fail "rosbag record on the ROS side differs from catsim's recording"
import sys, rosbag
for topic in ["/ego/vel", "/ego/lead_dist", "/ego/rel_vel", "/ego/cmd_vel"]:
    a = [raw[1] for _, raw, _ in rosbag.Bag(sys.argv[1]).read_messages(topics=[topic], raw=True)]
    b = [raw[1] for _, raw, _ in rosbag.Bag(sys.argv[2]).read_messages(topics=[topic], raw=True)]
    assert a == b, f"{topic}: catsim recorded {len(a)} messages, rosbag record {len(b)}"
    print(f"ros_bridge: rosbag record {topic}: the same {len(b)} messages as catsim's recorder")
PY

# 1b. rospy nodes in lock step, in the two ways rospy users write a controller (a rospy.Timer,
#     a loop over rospy.Rate), started after the host as a user would, and a timer node started
#     before the host: each drives the whole run, a command every period
pynode="$src/tests/plugins/ros1_bridge/velocity_node.py"
kill $nodepid 2>/dev/null || true  # section 1's roscpp node: one controller at a time
wait $nodepid 2>/dev/null || true
for how in timer:after rate:after timer:before; do
  mode=${how%%:*} when=${how##*:}
  if [ "$when" = before ]; then
    rosparam set /use_sim_time true  # as a user does before starting a node on sim time
    /usr/bin/python3 "$pynode" "$mode" __name:="py_$mode" </dev/null >"$w/py_$mode.log" 2>&1 &
    nodepid=$!
    pids+=($nodepid)
    sleep 1
  fi
  ros_host out:="$w/py_${mode}_$when" lockstep:=true --quiet >"$w/py_host.log" 2>&1 &
  hostpid=$!
  if [ "$when" = after ]; then
    for i in $(seq 100); do
      [ "$(rosparam get /use_sim_time 2>/dev/null)" = true ] && break
      sleep 0.1
    done
    /usr/bin/python3 "$pynode" "$mode" __name:="py_$mode" </dev/null >"$w/py_$mode.log" 2>&1 &
    nodepid=$!
    pids+=($nodepid)
  fi
  wait $hostpid || fail "rospy ($mode, started $when the host) in lock step: $(tail -2 "$w/py_host.log") $(tail -3 "$w/py_$mode.log")"
  kill $nodepid 2>/dev/null || true
  wait $nodepid 2>/dev/null || true
  /usr/bin/python3 - "$w/py_${mode}_$when/paper.bag" "$w/plugin/paper.bag" <<'PY' || fail "rospy ($mode, $when): the bag"
import sys, rosbag
got = rosbag.Bag(sys.argv[1]).get_message_count(topic_filters=["/ego/cmd_vel"])
ref = rosbag.Bag(sys.argv[2]).get_message_count(topic_filters=["/ego/cmd_vel"])
assert abs(got - ref) <= 1, f"{got} commands, the plugin's run {ref}"
speeds = [m.linear.x for _, m, _ in rosbag.Bag(sys.argv[1]).read_messages(topics=["/ego/cmd_vel"])]
assert max(speeds) > 2.5, f"the ego never drove: {max(speeds)}"
PY
  echo "ros_bridge: rospy ($mode, started $when the host) drives the ego in lock step: a command every period"
done
[ "$(rosparam get /use_sim_time 2>/dev/null)" = true ] || fail "/use_sim_time the user set is not kept after the run"
rosparam delete /use_sim_time

# 2. rostopic sees the bridged topics, their types and rates (a real-time run in the
#    background); 3b. meanwhile a node publishes the wrong type on /ego/cmd_vel
ros_host out:="$w/live" --rtf 1 --duration 15 --quiet --record "$w/live_all.bag" >"$w/live.log" 2>&1 &
live=$!
pids+=($live)
sleep 3
rostopic pub -r 10 /ego/cmd_vel std_msgs/Float64 "data: 1.0" __name:=wrong_type </dev/null >"$w/wrong.log" 2>&1 &
wrong=$!
pids+=($wrong)
echo_out=$(timeout 20 rostopic echo -n 1 /ego/vel 2>&1) || fail "rostopic echo /ego/vel: $echo_out"
grep -q "linear:" <<<"$echo_out" || fail "rostopic echo /ego/vel printed: $echo_out"
# to_ros defaults to every channel of the run: rosbag record -a on the ROS side is the run
# (but what ROS brings in is not published back)
topics=$(rostopic list 2>&1)
for t in /clock /ego/vel /ego/odom /ego/cmd_vel_safe /ego/collisions /ego/lead_angle /world/state /world/description \
  /leader/cmd_vel /leader/vel; do
  grep -qx "$t" <<<"$topics" || fail "to_ros all: $t is not on ROS: $topics"
done
if rostopic info /ego/cmd_vel 2>&1 | sed -n '/Publishers:/,/Subscribers:/p' | grep -q catsim; then
  fail "to_ros all: the bridge publishes /ego/cmd_vel back on ROS: $(rostopic info /ego/cmd_vel 2>&1)"
fi
echo "ros_bridge: to_ros all by default: $(wc -l <<<"$topics") topics on ROS, /ego/cmd_vel not published back"
type=$(rostopic type /ego/front_laser_points)
[ "$type" = sensor_msgs/LaserScan ] || fail "rostopic type /ego/front_laser_points: $type"
hz=$(timeout 8 rostopic hz /ego/front_laser_points -w 20 2>&1 || true)
rate=$(grep -o "average rate: [0-9.]*" <<<"$hz" | tail -1 | awk '{print $3}')
[ -n "$rate" ] || fail "rostopic hz printed: $hz"
/usr/bin/python3 -c "import sys; r=float('$rate'); sys.exit(0 if 25 <= r <= 35 else 1)" || fail "laser at $rate Hz, not ~30"
echo "ros_bridge: rostopic hz /ego/front_laser_points: $rate Hz (the laser's 30 Hz)"
kill $wrong 2>/dev/null || true
wait $live || fail "the live run failed: $(cat "$w/live.log")"
# --record on the ROS scenario: every topic, beside the scenario's own recording
"$bin/catsim-bag" info "$w/live_all.bag" | grep -q "/world/state" || fail "--record: $("$bin/catsim-bag" info "$w/live_all.bag" 2>&1 | head -5)"
[ -f "$w/live/paper.bag" ] || fail "--record: the scenario's own recording is missing"
echo "ros_bridge: --record on the ROS scenario records every topic beside the scenario's own bag"
n=$(grep -c "publishes std_msgs/Float64" "$w/live.log" || true)
[ "$n" = 1 ] || fail "wrong type: $n warnings: $(cat "$w/live.log")"
grep -q "/ego/cmd_vel: /wrong_type publishes std_msgs/Float64; catsim's channel carries geometry_msgs/Twist" \
  "$w/live.log" || fail "wrong type: $(cat "$w/live.log")"
echo "ros_bridge: a node publishing the wrong type: one warning naming it"

# 3c. the node killed mid-run in lock step: one line naming the topic and the node, the bag kept
kill $nodepid 2>/dev/null || true
wait $nodepid 2>/dev/null || true
ros_host out:="$w/killed" lockstep:=true --rtf 8 >"$w/killed.log" 2>&1 &
hostpid=$!
start_node node_killed
sleep 2.5
kill -9 $nodepid
set +e
wait $hostpid
rc=$?
set -e
[ $rc = 1 ] || fail "node killed: exit $rc: $(cat "$w/killed.log")"
last=$(tail -1 "$w/killed.log")
grep -q "ros1_bridge.*lockstep: no message on /ego/cmd_vel (last from /node_killed) from ROS within 5 s" <<<"$last" ||
  fail "node killed: $last"
/usr/bin/python3 - "$w/killed/paper.bag" <<'PY' || fail "node killed: the bag"
import sys, rosbag
n = rosbag.Bag(sys.argv[1]).get_message_count(topic_filters=["/ego/vel"])
assert 40 <= n < 801, n   # more than the first seconds, less than the whole run
print(f"ros_bridge: node killed mid-run: exit 1, one line, the bag holds the run's first {n / 20:.1f} s")
PY

# 3d. the master killed mid-run: one warning, the node keeps its links, the run is exact
ros_host out:="$w/master_killed" lockstep:=true --rtf 8 >"$w/master.log" 2>&1 &
hostpid=$!
start_node node_master
sleep 2.5
pkill -f "rosmaster.*$port" || true
wait $hostpid || fail "master killed: the run failed: $(cat "$w/master.log")"
n=$(grep -c "the ROS master at $ROS_MASTER_URI stopped answering; connected nodes go on" "$w/master.log" || true)
[ "$n" = 1 ] || fail "master killed: $(cat "$w/master.log")"
exact "$w/master_killed/paper.bag" || fail "master killed: the run is not the plugin's"
echo "ros_bridge: the master killed mid-run: one warning, the run completes as before"

echo "ros_bridge: all passed"

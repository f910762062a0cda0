#!/usr/bin/env bash
# The paper's experiment with the ego's controller a ROS 2 node of the other vendor (a Fast-DDS
# program on fastddsgen's types for ROS 2's IDL running the tutorial's law on sim time), through
# configs/paper_velocity_control_ros2.yaml, in a network namespace with only loopback:
#  1. lock step: the run's bag is the velocity_control plugin's, message for message in time and
#     bytes (the plugin's first command aside: a timer on /clock first fires one period in);
#  2. free-running at 4x real time: it follows as the plugin does (median headway within 1.5 m of
#     the plugin's, no contact), and
#     ros_discovery_info names the node /catsim with the gids of the endpoints the node matched;
#     a publisher of another type on /ego/cmd_vel gets one warning;
#  3. the node killed mid-run in lock step: one line, and the bag up to there.
#   paper_ros2.sh SOURCE_DIR BIN_DIR FASTDDS_NODE
set -euo pipefail
src=$1 bin=$2 fastdds=$3
source "$(dirname "$0")/../../support/netns.sh"
w=$(mktemp -d)
pids=()
trap 'for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done; rm -rf "$w"' EXIT
fail() { echo "paper_ros2: FAIL: $*"; for f in "$w"/*.txt; do echo "--- $f"; tail -20 "$f"; done; exit 1; }
ros2_host() {
  "$bin/catsim-host" "$src/configs/paper_velocity_control_ros2.yaml" profile:="$w/profile.csv" peers:=127.0.0.1 \
    --no-broker "$@"
}

# a short stop-and-go profile: 40 s
/usr/bin/python3 "$src/tests/support/stop_and_go.py" "$w/profile.csv" 40
"$bin/catsim-host" "$src/configs/paper_velocity_control.yaml" profile:="$w/profile.csv" out:="$w/plugin" --quiet \
  --no-broker >/dev/null || fail "the plugin's run"

# 1. lock step, the node started after the host (as a user would)
ros2_host out:="$w/lock" lockstep:=true >"$w/lock_host.txt" 2>&1 &
host=$!
sleep 0.5
"$fastdds" control 2.5 >"$w/lock_node.txt" 2>&1 &
node=$!
pids+=($node)
wait $host || fail "the lock-step run"
wait $node || fail "the node"
grep -q "ros2_bridge: ROS 2 domain 0, peers 127.0.0.1: 22 topics to ROS 2, 1 from ROS 2, in lock step" \
  "$w/lock_host.txt" || fail "the bridge did not say it runs in lock step"
/usr/bin/python3 - "$w/plugin/paper.bag" "$w/lock/paper.bag" <<'PY' || fail "the lock-step run is not the plugin's"
import sys, rosbag
def msgs(path, topic):
    return [(t.to_nsec(), raw[1]) for _, raw, t in rosbag.Bag(path).read_messages(topics=[topic], raw=True)]
for topic in ["/ego/vel", "/ego/odom", "/ego/lead_dist", "/ego/rel_vel", "/ego/cmd_vel"]:
    a, b = msgs(sys.argv[1], topic), msgs(sys.argv[2], topic)
    if topic == "/ego/cmd_vel":
        a = a[1:]
    first = next((x[0] / 1e9 for x, y in zip(a, b) if x != y), None)
    assert len(b) > 700 and a == b, f"{topic}: {len(a)} and {len(b)} messages, first difference at {first} s"
    print(f"paper_ros2: lock step: {topic}: {len(b)} messages, each the plugin's (time and bytes)")
PY

# 2. free-running at 4x real time, with a reader of ros_discovery_info and a node that publishes
#    another type on /ego/cmd_vel
ros2_host out:="$w/free" --rtf 4 >"$w/free_host.txt" 2>&1 &
host=$!
"$fastdds" control 2.5 >"$w/free_node.txt" 2>&1 &
node=$!
pids+=($node)
"$fastdds" graph 20 >"$w/graph.txt" 2>&1 &
graph=$!
pids+=($graph)
"$fastdds" wrong 3 >"$w/wrong.txt" 2>&1 &
wrong=$!
pids+=($wrong)
wait $host || fail "the free-running run"
wait $graph || fail "no ros_discovery_info"
wait $node || fail "the node"
wait $wrong || true
/usr/bin/python3 - "$w/free/paper.bag" "$w/plugin/paper.bag" <<'PY' || fail "free-running, the node did not follow the leader"
import sys, statistics, rosbag
def run(path):
    b = rosbag.Bag(path)
    h = [m.data for _, m, t in b.read_messages(topics=["/ego/lead_dist"]) if t.to_sec() > 5]
    cmds = sum(1 for _ in b.read_messages(topics=["/ego/cmd_vel"]))
    hits = [m.data for _, m, _ in b.read_messages(topics=["/ego/collisions", "/leader/collisions"])]
    return statistics.median(h), min(h), hits, cmds
med, near, hits, cmds = run(sys.argv[1])
pmed, pnear, _, _ = run(sys.argv[2])
# the plugin's headway on this profile: median 21.9 m, nearest 5 m (the obstacle stopper's)
assert abs(med - pmed) < 1.5 and near > pnear - 1 and not hits and cmds > 500, (med, pmed, near, pnear, hits, cmds)
print(f"paper_ros2: free-running: {cmds} commands from the node, median headway {med:.1f} m (the plugin's "
      f"{pmed:.1f} m), nearest {near:.1f} m, no contact")
PY
# the bridge's node: 1 reader (/ego/cmd_vel), 22 writers; the node matched 5 of them (vel,
# rel_vel, lead_dist, clock, cmd_vel): those gids are the GUIDs of what it matched
grep -q "^node /catsim: 1 readers, 22 writers, 5 of 23 gids matched here$" "$w/graph.txt" ||
  fail "ros_discovery_info: $(cat "$w/graph.txt")"
echo "paper_ros2: ros_discovery_info: $(cat "$w/graph.txt")"
n=$(grep -c "/ego/cmd_vel: a ROS 2 node publishes std_msgs::msg::dds_::String_ on it; catsim's channel carries geometry_msgs::msg::dds_::Twist_" "$w/free_host.txt" || true)
[ "$n" = 1 ] || fail "a publisher of another type: $n warnings, not 1"
echo "paper_ros2: a publisher of std_msgs/String on /ego/cmd_vel: one warning"

# 3. the node killed mid-run in lock step: one line naming the topic, the bag up to there
ros2_host out:="$w/killed" lockstep:=true --quiet >"$w/killed_host.txt" 2>&1 &
host=$!
"$fastdds" control -2.5 >"$w/killed_node.txt" 2>&1 &
node=$!
sleep 2
kill -9 $node
wait $node 2>/dev/null || true
set +e
wait $host
rc=$?
set -e
[ $rc -ne 0 ] || fail "the run went on without its controller"
[ "$(wc -l <"$w/killed_host.txt")" = 1 ] || fail "more than one line: $(cat "$w/killed_host.txt")"
grep -q "lockstep: no message on /ego/cmd_vel from ROS 2 within 5 s of wall time (period at [0-9.]* s of sim time; did the node stop?)" \
  "$w/killed_host.txt" || fail "the line: $(cat "$w/killed_host.txt")"
/usr/bin/python3 - "$w/killed/paper.bag" <<'PY' || fail "the bag up to the node's end"
import sys, rosbag
b = rosbag.Bag(sys.argv[1])
n = sum(1 for _ in b.read_messages(topics=["/ego/cmd_vel"]))
assert n > 10 and b.get_end_time() > 1, (n, b.get_end_time())
print(f"paper_ros2: node killed in lock step: one line, the bag up to {b.get_end_time():.2f} s ({n} commands)")
PY
echo "paper_ros2: 5 passed, 0 failed"

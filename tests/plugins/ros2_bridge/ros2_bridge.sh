#!/usr/bin/env bash
# ros2_bridge with ROS 2 nodes of the other vendor (a Fast-DDS program on fastddsgen's types for
# ROS 2's IDL), in a network namespace of its own with only loopback: a node reads the ego's
# odometry the bridge sends (rt/ego/odom, ROS 2's layout) and drives the ego at 3 m/s through
# /ego/cmd_vel (the run's bag has the node's commands and the car reaches the speed); another
# listens as ROS 2 nodes do, best effort for the laser's scans and /clock, reliable for /tf, and
# decodes 180 ranges, the odom -> base_link transform and the sim time; a third decodes a message
# of every one of a run's 22 bridged topics (every type). No peer at all: one line
# (free-running: the run goes on). Bad input: a peer that is not an address, a domain out of
# range, an unknown topic, a bad node name or distro: one line each.
#   ros2_bridge.sh BIN_DIR FASTDDS_NODE
set -euo pipefail
bin=$1 fastdds=$2
source "$(dirname "$0")/../../support/netns.sh"
w=$(mktemp -d)
trap 'rm -rf "$w"' EXIT
fail() { echo "FAIL: $*"; for f in "$w"/*.txt; do echo "--- $f"; tail -20 "$f"; done; exit 1; }

scenario() {  # $1: the bridge's params beside from_ros2
  cat >"$w/s.yaml" <<YAML
step: 0.01
vehicles:
  - {robot: ego, laser_sensor: true}
plugins:
  - {plugin: physics_kinematic, params: {world: empty}}
  - {plugin: ros2_bridge, params: {from_ros2: /ego/cmd_vel, $1}}
record: {file: run.bag, topics: /ego/cmd_vel /ego/vel}
YAML
}

scenario "peers: 127.0.0.1"
"$fastdds" read 5 >"$w/node_read.txt" 2>&1 &
reader=$!
"$fastdds" drive 120 >"$w/node_drive.txt" 2>&1 &
driver=$!
"$fastdds" listen 20 >"$w/node_listen.txt" 2>&1 &
listener=$!
"$bin/catsim-host" "$w/s.yaml" --rtf 1 --duration 8 --no-broker >"$w/host.txt" 2>&1 || fail "the host"
wait "$reader" || fail "the ROS 2 node read no 5 odometries"
wait "$driver" || fail "the ROS 2 node's commands"
wait "$listener" || fail "the listening node did not get 20 scans, /tf and /clock messages"
grep -q "^scans [0-9]*: 180 ranges, frame ego/" "$w/node_listen.txt" || fail "the scans were not the front laser's"
grep -q "^tf [0-9]*: ego/odom -> ego/base_link$" "$w/node_listen.txt" || fail "/tf was not the ego's odometry frame"
grep -q "^clock [0-9]*: [0-9]* s [0-9]* ns$" "$w/node_listen.txt" || fail "/clock"
grep -q "frame=ego/odom child=ego/base_link" "$w/node_read.txt" || fail "the node decoded other frames"
grep -q "ros2_bridge: ROS 2 domain 0, peers 127.0.0.1: .* topics to ROS 2, 1 from ROS 2" "$w/host.txt" ||
  fail "the bridge did not say what it bridges"
"$bin/catsim-bag" export "$w/run.bag" --csv "$w/csv" >/dev/null || fail "export"
grep -q ",3.0,0.0,0.0,0.0,0.0,0.0" "$w/csv/ego-cmd_vel.csv" || fail "the bag has no command of 3 m/s from the node"
# the car reaches the node's speed (and brakes once the node stops, after its drive's cmd_timeout)
top=$(/usr/bin/python3 -c "import csv, sys; print(max(float(r['linear.x']) for r in csv.DictReader(open(sys.argv[1]))))" \
  "$w/csv/ego-vel.csv")
/usr/bin/python3 -c "import sys; sys.exit(0 if float(sys.argv[1]) > 2.9 else 1)" "$top" || fail "the ego reached $top m/s, not 3"

# bad input: one line each, before anything runs
for bad in "peers: 'x;<y'|peers: 'x' is not an IPv4 address" "domain_id: 300|domain_id" \
           "to_ros2: /nope|to_ros2: /nope is not a channel of this scenario" \
           "on_timeout: never|on_timeout" \
           "node_name: 'my node'|node_name: 'my node' is not a ROS node name" \
           "ros_distro: foxy|ros_distro"; do
  extra=${bad%%|*} want=${bad#*|}
  scenario "$extra"
  if "$bin/catsim-host" "$w/s.yaml" --duration 0.1 --no-broker >"$w/bad.txt" 2>&1; then fail "accepted $extra"; fi
  grep -qF "$want" "$w/bad.txt" || fail "no line naming $want"
  [ "$(wc -l <"$w/bad.txt")" -eq 1 ] || fail "more than one line for $extra"
done
# every bridged topic, decoded by the other vendor with ROS 2's layout (types written from ROS 2's
# definitions: tests/sdk/ros2/odometry.idl): the ego drives into the parked leader, so even the
# collisions carry a message
cat >"$w/every.yaml" <<YAML
step: 0.01
vehicles:
  - {robot: leader, X: 12, Y: 0}
  - {robot: ego, X: 0, Y: 0, laser_sensor: true}
plugins:
  - {plugin: physics_bullet, params: {world: empty}}
  - {plugin: stepvel, robot: ego, params: {constVel: 5}}
  - {plugin: stepvel, robot: leader, params: {constVel: 0}}
  - {plugin: ros2_bridge, params: {from_ros2: "", peers: 127.0.0.1}}
YAML
"$fastdds" every 9 >"$w/every.txt" 2>&1 &
every=$!
sleep 0.5
"$bin/catsim-host" "$w/every.yaml" --rtf 1 --duration 6 --no-broker >"$w/every_host.txt" 2>&1 || fail "every: the host"
wait "$every" || fail "every: a bridged topic the Fast-DDS node decoded no message of"
grep -q "ros2_bridge: ROS 2 domain 0, peers 127.0.0.1: 22 topics to ROS 2, 0 from ROS 2" "$w/every_host.txt" ||
  fail "every: not 22 topics"
[ "$(grep -c ": [1-9][0-9]* messages; " "$w/every.txt")" = 22 ] || fail "every: not 22 topics decoded"
for want in "^/ego/front_laser_points: .*frame ego/front_laser_link, 180 ranges, range_max 180$" \
    "^/ego/odom: .*frame ego/odom child ego/base_link x [0-9.]* covariance" \
    "^/ego/collisions: .*'t=[0-9.]* ego hit leader impulse=" "^/ego/path: .*frame ego/odom, [1-9][0-9]* poses$" \
    "^/tf: .*ego/odom->ego/base_link" "^/tf_static: .*ego/base_link->ego/front_laser_link" "^/clock: [0-9]* messages; [56] s [0-9]* ns$" \
    "^/world/state: .*leader at x [0-9.]* ego at x" "^/world/markers: .*the first ns 'world' type 1 frame world" \
    "^/world/description: .*world 'empty', 1 models, vehicles leader ego, wheelbase 2.600" \
    "^/ego/lead_dist: [0-9]* messages; [0-9.]*$" "^/leader/steering: .*torque.z"; do
  grep -q "$want" "$w/every.txt" || fail "every: no line like $want"
done
echo "ros2_bridge: every bridged topic (22, 11 ROS 2 types and catsim's world) decoded by Fast-DDS"

# no peer at all: free-running, one line and the run goes on; in lock step, one line and no run
scenario "peers: 127.0.0.1, attach_timeout: 0.5"
"$bin/catsim-host" "$w/s.yaml" --rtf 1 --duration 2 --no-broker --quiet >"$w/alone.txt" 2>&1 || fail "alone: the run stopped"
[ "$(wc -l <"$w/alone.txt")" -eq 1 ] || fail "alone: not one line"
grep -q "ros2_bridge: no ROS 2 participant found in domain 0, peers 127.0.0.1 within 0.5 s of wall time (attach_timeout); the run goes on" \
  "$w/alone.txt" || fail "alone: the line"
scenario "peers: 127.0.0.1, attach_timeout: 0.5, lockstep: true"
if "$bin/catsim-host" "$w/s.yaml" --duration 2 --no-broker --quiet >"$w/alone.txt" 2>&1; then fail "lock step ran alone"; fi
[ "$(wc -l <"$w/alone.txt")" -eq 1 ] || fail "alone in lock step: not one line"
grep -q "lockstep: no ROS 2 node publishes /ego/cmd_vel (waited 0.5 s of wall time; attach_timeout)" "$w/alone.txt" ||
  fail "alone in lock step: the line"
cat "$w/node_listen.txt"
echo "ros2_bridge: 6 passed, 0 failed"

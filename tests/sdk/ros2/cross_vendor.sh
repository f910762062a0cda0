#!/usr/bin/env bash
# catsim's ROS 2 participant (Cyclone DDS) and a Fast-DDS program (ROS 2's default middleware)
# exchange nav_msgs/msg/Odometry on rt/ego/odom both ways, in a network namespace of their own
# with only loopback (no multicast: discovery by unicast peers), and each decodes the other's
# values exactly.
#   cross_vendor.sh CATSIM_ODOMETRY FASTDDS_NODE
set -euo pipefail
catsim=$1 fastdds=$2
source "$(dirname "$0")/../../support/netns.sh"
w=$(mktemp -d)
trap 'rm -rf "$w"' EXIT
fail() { echo "FAIL: $*"; for f in "$w"/*.txt; do echo "--- $f"; cat "$f"; done; exit 1; }

"$fastdds" read 5 >"$w/fastdds_read.txt" 2>&1 &
reader=$!
sleep 0.3
"$catsim" write 5 >"$w/catsim_write.txt" 2>&1 || fail "catsim's writer"
wait "$reader" || fail "Fast-DDS read no 5 odometries from catsim"
grep -q "^x=6 sec=4 nsec=500 frame=ego/odom child=ego/base_link cov35=0.25$" "$w/fastdds_read.txt" ||
  fail "Fast-DDS decoded other values"

"$catsim" read 5 >"$w/catsim_read.txt" 2>&1 &
reader=$!
sleep 0.3
"$fastdds" write 5 >"$w/fastdds_write.txt" 2>&1 || fail "the Fast-DDS writer"
wait "$reader" || fail "catsim read no 5 odometries from Fast-DDS"
grep -q "^x=10 sec=4 frame=ego/odom child=ego/base_link cov35=0.5$" "$w/catsim_read.txt" || fail "catsim decoded other values"
grep -q "malformed 0$" "$w/catsim_read.txt" || fail "catsim found malformed messages"
echo "cross-vendor: 2 passed, 0 failed"

# Sourced first by a test script whose processes must meet only on loopback (DDS, ROS): re-runs
# the script in a network namespace of its own, where loopback is the only interface (and has
# no multicast), and brings loopback up.
#   source "$(dirname "$0")/.../support/netns.sh"
if [ "${CATSIM_IN_NETNS:-}" != 1 ]; then
  exec unshare --net env CATSIM_IN_NETNS=1 bash "$0" "$@"
fi
ip link set lo up

name: ros2_bridge
kind: bridge
library: catsim_ros2_bridge
phase: pre_step
priority: early
subscribes_all: 16
publishes_any: {topics: 16, max_size: 65536}
doc: "Connects catsim channels to ROS 2 nodes over DDS (Eclipse Cyclone DDS, as rmw_cyclonedds does), with no ROS 2 installed: ROS 2's topic and type names, layout (Header without seq, builtin_interfaces Time) and CDR, each type's REP-2011 hash. Free-running: the nodes run on /clock with use_sim_time:=true."
params:
  to_ros2: {type: string, default: all, doc: "catsim channels published to ROS 2: all (every channel of the run but the host's /catsim/ ones and the from_ros2 topics, as ros2 bag record -a would see the run), or a space-separated list"}
  from_ros2: {type: string, default: "/ego/cmd_vel", doc: "ROS 2 topics published into catsim (each a channel of the scenario: its type is the channel's; up to 16 topics, messages up to 64 KiB)"}
  domain_id: {type: int, default: -1, range: [-1, 232], doc: "the ROS 2 domain (-1: $ROS_DOMAIN_ID, else 0)"}
  peers: {type: string, default: "", doc: "unicast peers for a network without multicast (space-separated IPv4 addresses, e.g. 127.0.0.1 for nodes on this machine; \"\": $ROS_STATIC_PEERS, ';'-separated, else multicast discovery)"}
  interface: {type: string, default: "", doc: "the IPv4 address of the network interface to use (\"\": 127.0.0.1 when every peer is on this machine, else Cyclone's choice)"}

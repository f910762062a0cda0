name: ros2_bridge
kind: bridge
library: catsim_ros2_bridge
phase: pre_step
priority: early
subscribes_all: 16
publishes_any: {topics: 16, max_size: 65536}
doc: "Connects catsim channels to ROS 2 nodes over DDS (Eclipse Cyclone DDS, as rmw_cyclonedds does), with no ROS 2 installed: ROS 2's topic and type names, layout (Header without seq, builtin_interfaces Time) and CDR, each type's REP-2011 hash. The nodes run on /clock with use_sim_time:=true; with lockstep: true the host waits each period for the from_ros2 topics."
params:
  to_ros2: {type: string, default: all, doc: "catsim channels published to ROS 2: all (every channel of the run but the host's /catsim/ ones and the from_ros2 topics, as ros2 bag record -a would see the run), or a space-separated list"}
  from_ros2: {type: string, default: "/ego/cmd_vel", doc: "ROS 2 topics published into catsim (each a channel of the scenario: its type is the channel's; up to 16 topics, messages up to 64 KiB)"}
  domain_id: {type: int, default: -1, range: [-1, 232], doc: "the ROS 2 domain (-1: $ROS_DOMAIN_ID, else 0)"}
  peers: {type: string, default: "", doc: "unicast peers for a network without multicast (space-separated IPv4 addresses, e.g. 127.0.0.1 for nodes on this machine; \"\": $ROS_STATIC_PEERS, ';'-separated, else multicast discovery)"}
  interface: {type: string, default: "", doc: "the IPv4 address of the network interface to use (\"\": 127.0.0.1 when every peer is on this machine, else Cyclone's choice)"}
  node_name: {type: string, default: catsim, doc: "the bridge's ROS 2 node (in ros_discovery_info: `ros2 node list` shows /catsim)"}
  ros_distro: {type: string, default: jazzy, choices: [jazzy, humble], doc: "the ROS 2 graph's gids in ros_discovery_info: jazzy (Iron and later: 16 bytes) or humble (24)"}
  lockstep: {type: bool, default: false, doc: "each period (lockstep_rate) the period's messages reach the nodes, then /clock, then the host waits until every from_ros2 topic has brought a message"}
  lockstep_rate: {type: double, default: 20.0, unit: Hz, range: [0.1, 10000], doc: "the ROS 2 controller's rate"}
  lockstep_timeout: {type: double, default: 5.0, unit: s, range: [0.001, 3600], doc: "wall time to wait in a period for the from_ros2 topics (then on_timeout)"}
  attach_timeout: {type: double, default: 30.0, unit: s, range: [0.001, 3600], doc: "lockstep: wall time to wait before the first tick for a ROS 2 node on every from_ros2 topic, with its readers of the bridged topics matched; free-running: after this long with no ROS 2 participant at all, one line says so (the run goes on)"}
  on_timeout: {type: string, default: stop, choices: [stop, continue], doc: "lockstep: a period without the from_ros2 messages stops the run with one line, or warns and goes on without them until they come again"}

# The paper's experiment with the ego's controller a ROS 2 node (Humble, Jazzy): your node,
# unchanged, on /ego/vel, /ego/rel_vel, /ego/lead_dist in and /ego/cmd_vel out, through
# ros2_bridge (ROS 2 on the wire over Cyclone DDS; no ROS 2 needed on catsim's side).
#
#   build/bin/catsim-host configs/paper_velocity_control_ros2.yaml --rtf 1
#   ros2 run your_package your_node --ros-args -p use_sim_time:=true
#
# lockstep:=true makes the host wait each 50 ms for the node's command (then --rtf max works
# too, and results do not depend on machine load). On a network without multicast (a
# machine's loopback): peers:=127.0.0.1 here, and ROS_STATIC_PEERS=127.0.0.1 for the node.
doc: "the tutorial's car-following experiment, the ego's controller a ROS 2 node"
args:
  lockstep: {default: false, choices: [true, false], doc: "wait each period for the node's /ego/cmd_vel"}
  peers: {default: "", doc: "unicast peers (IPv4 addresses, space-separated; \"\": $ROS_STATIC_PEERS, else multicast discovery)"}
  out: {default: $(cwd)/runs/paper_velocity_control_ros2, doc: "where the bag, the CSVs and the figure go"}
  profile: {default: $(dirname)/../data/leader_speed.csv, doc: "the leader's speed profile"}
include:
  - file: paper_velocity_control.yaml
    args: {controller: ros2, lockstep: $(arg lockstep), peers: $(arg peers), out: $(arg out), profile: $(arg profile)}

# The paper's experiment with the ego's controller from ROS 1: your node, unchanged, on
# /ego/vel, /ego/rel_vel, /ego/lead_dist in and /ego/cmd_vel out, through ros1_bridge.
#
#   roscore &                                                        # a ROS master
#   build/bin/catsim-host configs/paper_velocity_control_ros.yaml --rtf 1
#   rosrun your_package your_node                                    # or any roscpp/rospy node
#
# lockstep:=true makes the host wait each 50 ms for the node's command (then --rtf max works
# too, and results do not depend on machine load).
doc: "the tutorial's car-following experiment, the ego's controller a ROS 1 node"
args:
  lockstep: {default: false, choices: [true, false], doc: "wait each period for the node's /ego/cmd_vel"}
  out: {default: $(cwd)/runs/paper_velocity_control_ros, doc: "where the bag, the CSVs and the figure go"}
  profile: {default: $(dirname)/../data/leader_speed.csv, doc: "the leader's speed profile"}
include:
  - file: paper_velocity_control.yaml
    args: {controller: ros, lockstep: $(arg lockstep), out: $(arg out), profile: $(arg profile)}

# The CAT Vehicle tutorial's experiment, in one command: a leader driven by a recorded
# stop-and-go speed profile, an ego car 30 m behind following it with the tutorial's
# velocity controller on its front laser's headway; recorded, exported and plotted.
#
#   build/bin/catsim-host configs/paper_velocity_control.yaml            # r:=2.5, 10 ms step
#   build/bin/catsim-host configs/paper_velocity_control.yaml r:=4 out:=runs/r4
#   build/bin/catsim-host configs/paper_velocity_control.yaml controller:=python   # the law in Python
doc: "the tutorial's car-following experiment: leader from data/leader_speed.csv, ego with the velocity controller"
args:
  r: {default: 2.5, doc: "the controller's r (m/s): it follows a leader up to r / (1 - 0.5) = 2 r"}
  profile: {default: $(dirname)/../data/leader_speed.csv, doc: "the leader's speed profile: a CSV with Time and speed"}
  out: {default: $(cwd)/runs/paper_velocity_control, doc: "where the bag, the CSVs and the figure go"}
  outputs: {default: all, choices: [all, bag, none], doc: "all: the bag, the CSVs and the figure; bag: the bag alone; none: nothing written (a sweep's runs)"}
  vehicle_model: {default: bullet, choices: [bullet, kinematic], doc: "bullet: the rigid-body car (suspension, tyres, slip); kinematic: the same drive on a point mass with bicycle steering, for traffic-scale runs and learning (steps up to 0.1 s; no slip, suspension or pitch)"}
  step: {default: 0.01, range: [1.0e-6, 1], doc: "physics step, s (the CAT Vehicle's empty world: 10 ms)"}
  gap: {default: 30.0, range: [-1.0e6, 1.0e6], doc: "the leader's start, m ahead of the ego"}
  controller: {default: velocity_control, choices: [velocity_control, python, external, ros, ros2], doc: "velocity_control (the plugin); python: the same law in Python (python_module, class python_class: the same bag, byte for byte); external: a program of its own in lock step (sdk/examples/external_velocity: external_velocity ego 2.5); ros: a ROS 1 node through ros1_bridge (configs/paper_velocity_control_ros.yaml); ros2: a ROS 2 node through ros2_bridge (configs/paper_velocity_control_ros2.yaml)"}
  python_module: {default: $(dirname)/../sdk/examples/python/tutorial_law.py, doc: "controller python: the controller's module (a .py file or a module name)"}
  python_class: {default: TutorialLaw, doc: "controller python: its class (step(self, ctx); see the module's docstring)"}
  lockstep: {default: false, choices: [true, false], doc: "controller ros or ros2: the host waits each 50 ms period for the node's /ego/cmd_vel"}
  peers: {default: "", doc: "controller ros2: unicast peers (IPv4 addresses; \"\": $ROS_STATIC_PEERS, else multicast discovery)"}
  obstaclestopper: {default: true, choices: [true, false], doc: "the CAT Vehicle's safety layer on the ego: the tutorial's law alone drives into a leader that stops (with h < 30 m and the leader at rest it commands r)"}
step: $(arg step)
duration: 3600          # an upper bound: the run ends when the profile does
vehicles:
  - {robot: leader, X: $(arg gap), Y: 0, yaw: 0}
  - {robot: ego, X: 0, Y: 0, yaw: 0, laser_sensor: true, obstaclestopper: $(arg obstaclestopper)}
plugins:
  - plugin: physics_$(arg vehicle_model)
    params: {world: empty}
  - plugin: velinjector
    robot: leader
    params: {csvfile: $(arg profile), time_col: Time, vel_col: speed, at_end: stop, finish_run: true}
  - plugin: velocity_control
    robot: ego
    params: {r: $(arg r)}
    if: $(eval controller == "velocity_control")
  - plugin: python
    robot: ego
    params: {module: $(arg python_module), class: $(arg python_class), rate: 20, r: $(arg r)}
    if: $(eval controller == "python")
  - plugin: external_sync
    robot: ego
    if: $(eval controller == "external")
  - plugin: ros1_bridge
    params: {lockstep: $(arg lockstep)}
    if: $(eval controller == "ros")
  - plugin: ros2_bridge
    params: {lockstep: $(arg lockstep), peers: "$(arg peers)"}
    if: $(eval controller == "ros2")
record:
  if: $(eval outputs != "none")
  file: $(arg out)/paper.bag
  # what the tutorial's rosbag record -a kept that the figures and a controller's author use,
  # and the world and its cars (what catsim-view draws when it opens the bag), and the
  # transform tree (what RViz's and Foxglove's 3-D panels place them by)
  topics: >-
    /leader/cmd_vel /leader/vel /leader/odom /ego/cmd_vel /ego/cmd_vel_safe /ego/vel /ego/odom
    /ego/lead_dist /ego/lead_angle /ego/rel_vel /ego/front_laser_points /ego/collisions /leader/collisions
    /world/description /world/state /tf /tf_static
  csv: '$(eval outputs == "all" ? out // "/csv" : "")'
  csv_topics: >-
    $(eval outputs == "all" ? "/leader/cmd_vel /leader/vel /leader/odom /ego/cmd_vel /ego/cmd_vel_safe /ego/vel
    /ego/odom /ego/lead_dist /ego/rel_vel" : "all")
plot:
  if: $(eval outputs == "all")
  file: $(arg out)/paper.png
  title: "car following with the tutorial's controller (r = $(arg r) m/s)"
  height: 900
  series: "/leader/vel:linear.x /ego/vel:linear.x /ego/cmd_vel:linear.x /ego/cmd_vel_safe:linear.x | /ego/lead_dist:data | /ego/rel_vel:linear.z"

name: gap_truth
kind: sensor
library: catsim_gap_truth
phase: post_step
rate_param: updateRate
doc: "Ground-truth headways from /world/state instead of a laser: for every car, the bumper-to-bumper gap to the car ahead (along the ring road, or in its lane on a straight road) on ~/lead_dist and d(gap)/dt on ~/rel_vel, the topics the distance estimator publishes."
params:
  updateRate: {type: double, default: 30.0, unit: Hz, range: [0.1, 100000], doc: "as the laser's scans"}
  lane_half_width: {type: double, default: 2.5, unit: m, range: [0.1, 100], doc: "off the ring: a car counts as ahead within this of the own car's axis"}
  empty_value: {type: double, default: 250.0, unit: m, range: [0, 1.0e6], doc: "lead_dist with no car ahead"}
subscribes:
  - {topic: /world/state, type: gazebo_msgs/ModelStates, max_size: 256, max_size_per_vehicle: 192, queue: 1, doc: "every car's pose and velocity"}
  - {topic: /world/description, type: catsim_msgs/WorldDescription, max_size: 60000, max_size_per_vehicle: 256, queue: 1, doc: "the ring and the cars' lengths"}
publishes:
  - {topic: ~/lead_dist, type: std_msgs/Float64, per_vehicle: true, doc: "gap to the car ahead (m), bumper to bumper"}
  - {topic: ~/rel_vel, type: geometry_msgs/Twist, per_vehicle: true, doc: "linear.z = leader's speed along the road - own (m/s)"}

name: path_follower
kind: controller
library: catsim_path_follower
phase: pre_step
priority: last
rate_param: updateRate
per_vehicle: {switch: path_follower}
interposes: {topic: ~/cmd_vel, with: ~/cmd_vel_steered}
doc: "Lateral control by pure pursuit: keeps the car on the world's centre line (the ring road's circle, or a straight line), taking the speed from whatever commands ~/cmd_vel and adding the steering angle; the drive reads ~/cmd_vel_steered."
params:
  path: {type: string, default: auto, choices: [auto, ring, line], doc: "auto: the ring when the world has one, else a line along x"}
  line_y: {type: double, default: 0.0, unit: m, doc: "line: its y"}
  line_from_start: {type: bool, default: true, doc: "line: the line the car starts on (then line_y is ignored)"}
  direction: {type: string, default: ccw, choices: [ccw, cw], doc: "ring: counter-clockwise (as the ring scenarios place cars) or clockwise"}
  lookahead_min: {type: double, default: 4.0, unit: m, range: [0.5, 100], doc: "the pursuit point is at least this far ahead"}
  lookahead_time: {type: double, default: 0.8, unit: s, range: [0, 10], doc: "... and as far as the car drives in this time"}
  updateRate: {type: double, default: 20.0, unit: Hz, range: [0.1, 10000], doc: "steering updates per second"}
vehicle_params:
  path_follower: {type: bool, default: false, doc: "pure-pursuit steering along the world's centre line"}
subscribes:
  - {topic: ~/cmd_vel, type: geometry_msgs/Twist, queue: 8, doc: "the speed command (its angular.z is replaced)"}
  - {topic: ~/odom, type: nav_msgs/Odometry, queue: 4, doc: "where the car is"}
  - {topic: /world/description, type: catsim_msgs/WorldDescription, max_size: 60000, max_size_per_vehicle: 256, queue: 1, doc: "the ring's radius, the car's wheelbase"}
publishes:
  - {topic: ~/cmd_vel_steered, type: geometry_msgs/Twist, doc: "the speed command with the pursuit's steering angle"}

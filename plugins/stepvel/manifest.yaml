name: stepvel
kind: injector
library: catsim_stepvel
phase: pre_step
priority: normal
rate_param: updateRate
doc: "Drives a car with a constant speed and steering angle on ~/cmd_vel (the CAT Vehicle's stepvel)."
params:
  constVel: {type: double, default: 0.0, unit: m/s, range: [-40, 40], doc: "speed set-point, linear.x"}
  strAngle: {type: double, default: 0.0, unit: rad, range: [-0.5297, 0.5297], doc: "steering angle, angular.z"}
  updateRate: {type: double, default: 20.0, unit: Hz, range: [0.001, 100000], doc: "how often the command is sent"}
  startTime: {type: double, default: 0.0, unit: s, range: [0, 1.0e9], doc: "sim time before which zero is sent"}
publishes:
  - {topic: ~/cmd_vel, type: geometry_msgs/Twist, doc: "linear.x = speed set-point (m/s), angular.z = steering angle (rad)"}

name: idm
kind: controller
library: catsim_idm
phase: pre_step
rate_param: updateRate
per_vehicle: {switch: idm}
doc: "A human driver, the Intelligent Driver Model: a = a_max [1 - (v/v0)^delta - (s*/s)^2], s* = s0 + max(0, v T - v dv / (2 sqrt(a_max b))), dv = v_lead - v; noise from the seed; the acceleration becomes a speed command."
params:
  v0: {type: double, default: 30.0, unit: m/s, range: [0.1, 100], doc: "desired speed"}
  T: {type: double, default: 1.0, unit: s, range: [0, 10], doc: "time headway"}
  a_max: {type: double, default: 1.0, unit: m/s^2, range: [0.01, 10], doc: "maximum acceleration"}
  b: {type: double, default: 1.5, unit: m/s^2, range: [0.01, 10], doc: "comfortable deceleration"}
  delta: {type: double, default: 4.0, unit: 1, range: [0.1, 20], doc: "acceleration exponent"}
  s0: {type: double, default: 2.0, unit: m, range: [0, 100], doc: "jam distance"}
  noise: {type: double, default: 0.0, unit: m/s^2, range: [0, 10], doc: "standard deviation of Gaussian acceleration noise (a human's: 0.2), from the instance's seed"}
  updateRate: {type: double, default: 10.0, unit: Hz, range: [0.1, 10000], doc: "the control step (0.1 s, as the ring-road literature runs it)"}
  active_from: {type: double, default: 0.0, unit: s, range: [0, 1.0e9], doc: "sim time from which it drives the car (before: it publishes nothing)"}
  active_until: {type: double, default: 0.0, unit: s, range: [0, 1.0e9], doc: "sim time from which it stops driving the car (0: never): a warm-up hands over to another controller"}
  drive_tau: {type: double, default: 0.5, unit: s, range: [0.001, 100], doc: "the drive's time constant (physics_bullet tau): the command v + a tau accelerates the car at a"}
  free_gap: {type: double, default: 250.0, unit: m, range: [1, 1.0e6], doc: "gaps at or beyond this (or none) count as a free road"}
vehicle_params:
  idm: {type: bool, default: false, doc: "an IDM driver drives this car"}
subscribes:
  - {topic: ~/lead_dist, type: std_msgs/Float64, queue: 4, doc: "gap s to the car ahead (m): the distance estimator, or gap_truth"}
  - {topic: ~/rel_vel, type: geometry_msgs/Twist, queue: 4, doc: "linear.z = d(gap)/dt = v_lead - v"}
  - {topic: ~/vel, type: geometry_msgs/Twist, queue: 4, doc: "own speed, linear.x"}
publishes:
  - {topic: ~/cmd_vel, type: geometry_msgs/Twist, doc: "linear.x = the speed command (m/s); angular.z = 0 (a path follower adds steering)"}

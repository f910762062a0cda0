name: pi_saturation
kind: controller
library: catsim_pi_saturation
phase: pre_step
rate_param: updateRate
per_vehicle: {switch: pi_saturation}
doc: "The wave-damping PI controller with saturation (Stern et al. 2018): the mean of its own speed as target, a catch-up term on the gap, and a saturation that hands over to the leader's speed when close."
params:
  window: {type: double, default: 38.0, unit: s, range: [0.1, 10000], doc: "U is the running mean of own speed over this window (about one lap)"}
  g_l: {type: double, default: 7.0, unit: m, range: [0, 1000], doc: "gap below which there is no catch-up"}
  g_u: {type: double, default: 30.0, unit: m, range: [0, 1000], doc: "gap above which the catch-up is full"}
  v_catch: {type: double, default: 1.0, unit: m/s, range: [0, 100], doc: "the full catch-up speed"}
  gamma: {type: double, default: 2.0, unit: m, range: [0.01, 1000], doc: "width of the saturation band"}
  accel_limit: {type: double, default: 1.0, unit: m/s^2, range: [0.01, 100], doc: "the command rises at most this fast"}
  decel_limit: {type: double, default: 3.0, unit: m/s^2, range: [0.01, 100], doc: "the command falls at most this fast"}
  updateRate: {type: double, default: 10.0, unit: Hz, range: [0.1, 10000], doc: "the control step (0.1 s, as the ring-road literature runs it)"}
  active_from: {type: double, default: 0.0, unit: s, range: [0, 1.0e9], doc: "sim time from which it drives the car (before: it publishes nothing)"}
  active_until: {type: double, default: 0.0, unit: s, range: [0, 1.0e9], doc: "sim time from which it stops driving the car (0: never): a warm-up hands over to another controller"}
  drive_tau: {type: double, default: 0.5, unit: s, range: [0.001, 100], doc: "the drive's time constant (physics_bullet tau): the command v + a tau accelerates the car at a"}
  free_gap: {type: double, default: 250.0, unit: m, range: [1, 1.0e6], doc: "gaps at or beyond this (or none) count as a free road"}
vehicle_params:
  pi_saturation: {type: bool, default: false, doc: "the PI controller with saturation drives this car"}
subscribes:
  - {topic: ~/lead_dist, type: std_msgs/Float64, queue: 4, doc: "gap s to the car ahead (m): the distance estimator, or gap_truth"}
  - {topic: ~/rel_vel, type: geometry_msgs/Twist, queue: 4, doc: "linear.z = d(gap)/dt = v_lead - v"}
  - {topic: ~/vel, type: geometry_msgs/Twist, queue: 4, doc: "own speed, linear.x"}
publishes:
  - {topic: ~/cmd_vel, type: geometry_msgs/Twist, doc: "linear.x = the speed command (m/s); angular.z = 0 (a path follower adds steering)"}

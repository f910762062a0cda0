name: follower_stopper
kind: controller
library: catsim_follower_stopper
phase: pre_step
rate_param: updateRate
per_vehicle: {switch: follower_stopper}
doc: "The wave-damping FollowerStopper (Stern et al. 2018): the desired speed r away from the leader, the leader's speed v* = min(max(v_lead, 0), r) in the band between dx2 and dx3, down to 0 below dx1; dx_k = dx0_k + dv-^2 / (2 d_k)."
params:
  r: {type: double, default: 6.0, unit: m/s, range: [0, 100], doc: "desired speed"}
  dx0_1: {type: double, default: 4.5, unit: m, range: [0, 1000]}
  dx0_2: {type: double, default: 5.25, unit: m, range: [0, 1000]}
  dx0_3: {type: double, default: 6.0, unit: m, range: [0, 1000]}
  d_1: {type: double, default: 1.5, unit: m/s^2, range: [0.01, 100]}
  d_2: {type: double, default: 1.0, unit: m/s^2, range: [0.01, 100]}
  d_3: {type: double, default: 0.5, unit: m/s^2, range: [0.01, 100]}
  accel_limit: {type: double, default: 1.0, unit: m/s^2, range: [0.01, 100], doc: "the command rises at most this fast (the literature's +-1 m/s^2)"}
  decel_limit: {type: double, default: 3.0, unit: m/s^2, range: [0.01, 100], doc: "the command falls at most this fast"}
  updateRate: {type: double, default: 10.0, unit: Hz, range: [0.1, 10000], doc: "the control step (0.1 s, as the ring-road literature runs it)"}
  active_from: {type: double, default: 0.0, unit: s, range: [0, 1.0e9], doc: "sim time from which it drives the car (before: it publishes nothing)"}
  active_until: {type: double, default: 0.0, unit: s, range: [0, 1.0e9], doc: "sim time from which it stops driving the car (0: never): a warm-up hands over to another controller"}
  drive_tau: {type: double, default: 0.5, unit: s, range: [0.001, 100], doc: "the drive's time constant (physics_bullet tau): the command v + a tau accelerates the car at a"}
  free_gap: {type: double, default: 250.0, unit: m, range: [1, 1.0e6], doc: "gaps at or beyond this (or none) count as a free road"}
vehicle_params:
  follower_stopper: {type: bool, default: false, doc: "FollowerStopper drives this car"}
subscribes:
  - {topic: ~/lead_dist, type: std_msgs/Float64, queue: 4, doc: "gap s to the car ahead (m): the distance estimator, or gap_truth"}
  - {topic: ~/rel_vel, type: geometry_msgs/Twist, queue: 4, doc: "linear.z = d(gap)/dt = v_lead - v"}
  - {topic: ~/vel, type: geometry_msgs/Twist, queue: 4, doc: "own speed, linear.x"}
publishes:
  - {topic: ~/cmd_vel, type: geometry_msgs/Twist, doc: "linear.x = the speed command (m/s); angular.z = 0 (a path follower adds steering)"}

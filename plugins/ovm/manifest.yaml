name: ovm
kind: controller
library: catsim_ovm
phase: pre_step
rate_param: updateRate
per_vehicle: {switch: ovm}
doc: "A human driver, the Optimal Velocity Model: a = alpha (V(s) - v) + beta (v_lead - v), V(s) = v_max/2 (1 - cos(pi (s - h_st)/(h_go - h_st))) between h_st and h_go, 0 below, v_max above; noise from the seed."
params:
  alpha: {type: double, default: 1.0, unit: 1/s, range: [0, 100], doc: "gain toward the optimal velocity"}
  beta: {type: double, default: 1.0, unit: 1/s, range: [0, 100], doc: "gain toward the leader's speed"}
  h_st: {type: double, default: 2.0, unit: m, range: [0, 1000], doc: "stop gap: below it V = 0"}
  h_go: {type: double, default: 15.0, unit: m, range: [0, 1000], doc: "go gap: above it V = v_max"}
  v_max: {type: double, default: 30.0, unit: m/s, range: [0, 100], doc: "top of the optimal velocity"}
  noise: {type: double, default: 0.0, unit: m/s^2, range: [0, 10], doc: "standard deviation of Gaussian acceleration noise, from the instance's seed"}
  updateRate: {type: double, default: 10.0, unit: Hz, range: [0.1, 10000], doc: "the control step (0.1 s, as the ring-road literature runs it)"}
  active_from: {type: double, default: 0.0, unit: s, range: [0, 1.0e9], doc: "sim time from which it drives the car (before: it publishes nothing)"}
  active_until: {type: double, default: 0.0, unit: s, range: [0, 1.0e9], doc: "sim time from which it stops driving the car (0: never): a warm-up hands over to another controller"}
  drive_tau: {type: double, default: 0.5, unit: s, range: [0.001, 100], doc: "the drive's time constant (physics_bullet tau): the command v + a tau accelerates the car at a"}
  free_gap: {type: double, default: 250.0, unit: m, range: [1, 1.0e6], doc: "gaps at or beyond this (or none) count as a free road"}
vehicle_params:
  ovm: {type: bool, default: false, doc: "an OVM driver drives this car"}
subscribes:
  - {topic: ~/lead_dist, type: std_msgs/Float64, queue: 4, doc: "gap s to the car ahead (m): the distance estimator, or gap_truth"}
  - {topic: ~/rel_vel, type: geometry_msgs/Twist, queue: 4, doc: "linear.z = d(gap)/dt = v_lead - v"}
  - {topic: ~/vel, type: geometry_msgs/Twist, queue: 4, doc: "own speed, linear.x"}
publishes:
  - {topic: ~/cmd_vel, type: geometry_msgs/Twist, doc: "linear.x = the speed command (m/s); angular.z = 0 (a path follower adds steering)"}

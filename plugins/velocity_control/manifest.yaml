name: velocity_control
kind: controller
library: catsim_velocity_control
phase: pre_step
rate_param: updateRate
doc: "The CAT Vehicle tutorial's car-following law: v_lead = v + rel_vel; v_cmd = r + gain v_lead above the headway threshold, r - gain v_lead below it, r at it."
params:
  r: {type: double, default: 20.0, unit: m/s, range: [-40, 40], doc: "the law's constant (the tutorial's experiment uses 2.5); its speed of equilibrium is r / (1 - gain)"}
  gain: {type: double, default: 0.5, unit: 1, range: [0, 10], doc: "the factor on v_lead"}
  headway: {type: double, default: 30.0, unit: m, range: [0, 1000], doc: "the threshold on lead_dist"}
  updateRate: {type: double, default: 20.0, unit: Hz, range: [0.1, 10000], doc: "the law's step (0.05 s, as the tutorial ran it)"}
  min_cmd: {type: double, default: -40.0, unit: m/s, range: [-40, 40], doc: "commands below are clipped (the law commands reverse when v_lead > r / gain close behind)"}
  max_cmd: {type: double, default: 40.0, unit: m/s, range: [-40, 40], doc: "commands above are clipped"}
subscribes:
  - {topic: ~/vel, type: geometry_msgs/Twist, queue: 4, doc: "own speed, linear.x"}
  - {topic: ~/rel_vel, type: geometry_msgs/Twist, queue: 4, doc: "linear.z = d(lead_dist)/dt"}
  - {topic: ~/lead_dist, type: std_msgs/Float64, queue: 4, doc: "headway h (m)"}
publishes:
  - {topic: ~/cmd_vel, type: geometry_msgs/Twist, doc: "linear.x = v_cmd"}

name: obstaclestopper
kind: controller
library: catsim_obstaclestopper
phase: pre_step
priority: late
per_vehicle: {switch: obstaclestopper}
interposes: {topic: ~/cmd_vel, with: ~/cmd_vel_safe}
doc: "A safety filter between a car's command source and its drive (the vehicle's obstaclestopper: true): passes ~/cmd_vel on as ~/cmd_vel_safe, never faster than the 3-second rule allows counted from a 5 m stop, (lead_dist - 5 m) / 3 s, so it comes to rest 5 m short of a standing obstacle. The drive then reads ~/cmd_vel_safe."
params:
  time_headway: {type: double, default: 3.0, unit: s, range: [0, 60], doc: "the forward speed is capped at (lead_dist - stop_distance) / time_headway"}
  stop_distance: {type: double, default: 5.0, unit: m, range: [0, 1000], doc: "where the car comes to rest behind a standing obstacle; closer: no forward speed at all (reversing passes)"}
  stale_after: {type: double, default: 1.0, unit: s, range: [0.01, 3600], doc: "with no lead_dist for this long, commands pass unchanged (and it says so once)"}
vehicle_params:
  obstaclestopper: {type: bool, default: false, doc: "the obstacle stopper between the car's commands and its drive (needs lead_dist: laser_sensor: true)"}
subscribes:
  - {topic: ~/cmd_vel, type: geometry_msgs/Twist, queue: 8, doc: "the command source's command"}
  - {topic: ~/lead_dist, type: std_msgs/Float64, queue: 4, doc: "headway (m), from the distance estimator"}
  - {topic: ~/vel, type: geometry_msgs/Twist, queue: 4, doc: "own speed, linear.x"}
publishes:
  - {topic: ~/cmd_vel_safe, type: geometry_msgs/Twist, doc: "the command as the drive gets it"}

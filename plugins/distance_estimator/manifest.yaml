name: distance_estimator
kind: sensor
library: catsim_distance_estimator
phase: post_step
priority: late
per_vehicle: {switch: laser_sensor}
runs_on: ~/front_laser_points
doc: "Headway to the vehicle ahead from the front laser: lead_dist, lead_angle and rel_vel (d lead_dist/dt), on every scan."
params:
  mode: {type: string, default: cone, choices: [cone, catvehicle], doc: "cone: the nearest return within half_angle of straight ahead, an unbiased average; catvehicle: the original (whole scan, 100 m when empty, 64/63 average, warm-up zeros)"}
  half_angle: {type: double, default: 0.1745, unit: rad, range: [0.001, 3.1416], doc: "cone mode: returns within this angle of the sensor's x axis count"}
  window: {type: int, default: 10, range: [1, 1000], doc: "cone mode: rel_vel is the mean of the last `window` differences"}
  max_rel_speed: {type: double, default: 60, unit: m/s, range: [1, 1000], doc: "cone mode: a jump faster than this (a new object in the cone) restarts the average"}
  empty_value: {type: double, default: 0, unit: m, range: [0, 1.0e6], doc: "cone mode: lead_dist with nothing in the cone (0: the scan's range_max)"}
vehicle_params:
  laser_sensor: {type: bool, default: false, doc: "the CAT Vehicle's front laser and lead-distance estimator"}
subscribes:
  - {topic: ~/front_laser_points, type: sensor_msgs/LaserScan, max_size: 64300, queue: 4, doc: "the scan"}
publishes:
  - {topic: ~/lead_dist, type: std_msgs/Float64, doc: "distance to the nearest return ahead (m)"}
  - {topic: ~/lead_angle, type: std_msgs/Float64, doc: "its bearing in the sensor frame (rad)"}
  - {topic: ~/rel_vel, type: geometry_msgs/Twist, doc: "linear.z = d(lead_dist)/dt on sim time, > 0 opening"}

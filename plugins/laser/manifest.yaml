name: laser
kind: sensor
library: catsim_laser
phase: post_step
priority: normal
rate_param: updateRate
per_vehicle: {switch: laser_sensor}
doc: "A planar laser on each vehicle whose laser_sensor is true (defaults: the CAT Vehicle's front SICK LMS291), ray-cast against the shared scene."
params:
  updateRate: {type: double, default: 30, unit: Hz, range: [0.1, 1000], doc: "scans per second of sim time"}
  samples: {type: int, default: 180, range: [1, 16000], doc: "rays per scan (a LaserScan holds at most 16000)"}
  angle_min: {type: double, default: -1.57, unit: rad, range: [-3.1416, 3.1416], doc: "first ray, from the sensor's x axis (counter-clockwise positive)"}
  angle_max: {type: double, default: 1.57, unit: rad, range: [-3.1416, 3.1416], doc: "last ray"}
  range_min: {type: double, default: 1.5, unit: m, range: [0, 1000], doc: "nothing nearer is seen"}
  range_max: {type: double, default: 180, unit: m, range: [0.1, 1000], doc: "beyond it a ray reports +inf (REP 117)"}
  resolution: {type: double, default: 0.05, unit: m, range: [0, 10], doc: "ranges are rounded to this step (0: as cast)"}
  noise_stddev: {type: double, default: 0, unit: m, range: [0, 10], doc: "Gaussian range noise, drawn from the run's seed"}
  x: {type: double, default: 2.466, unit: m, range: [-100, 100], doc: "mount on base_link"}
  y: {type: double, default: 0, unit: m, range: [-100, 100]}
  z: {type: double, default: 0.927, unit: m, range: [-100, 100]}
  roll: {type: double, default: 0, unit: rad, range: [-7, 7]}
  pitch: {type: double, default: 0, unit: rad, range: [-7, 7]}
  yaw: {type: double, default: 0, unit: rad, range: [-7, 7]}
  frame: {type: string, default: front_laser_link, doc: "header.frame_id is <robot>/<frame>"}
vehicle_params:
  laser_sensor: {type: bool, default: false, doc: "the CAT Vehicle's front laser and lead-distance estimator"}
publishes:
  - {topic: ~/front_laser_points, type: sensor_msgs/LaserScan, max_size: 64300, doc: "the scan, at updateRate"}
subscribes:
  - {topic: /world/description, type: catsim_msgs/WorldDescription, max_size: 60000, max_size_per_vehicle: 256, queue: 1, shared: true, doc: "the static world (the shared scene)"}
  - {topic: /world/state, type: gazebo_msgs/ModelStates, max_size: 256, max_size_per_vehicle: 192, queue: 1, shared: true, doc: "where every car is (the shared scene)"}

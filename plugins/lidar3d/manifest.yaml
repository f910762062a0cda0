name: lidar3d
kind: sensor
library: catsim_lidar3d
phase: post_step
priority: normal
per_vehicle: {switch: velodyne_points}
doc: "A 3-D lidar on each vehicle whose velodyne_points is true: a spinning 16-ring VLP-16 (PointCloud2 with x y z intensity ring) or the CAT Vehicle's block laser (PointCloud), ray-cast against the shared scene."
params:
  preset: {type: string, default: vlp16, choices: [vlp16, catvehicle_block, custom], doc: "vlp16: 16 rings -15..15 deg, 360 deg at 0.2 deg, 10 Hz, 0.9-100 m, on /<robot>/velodyne_points; catvehicle_block: 100 x 20 rays over +-0.4 x -0.0349..0.326 rad, 5 Hz, 1-50 m, PointCloud on /<robot>/lidar_points; custom: the settings below"}
  format: {type: string, default: auto, choices: [auto, pointcloud, pointcloud2], doc: "auto: the preset's; pointcloud2 makes the block laser publish a PointCloud2 (with ring) on its topic"}
  rate: {type: double, default: 0, unit: Hz, range: [0, 1000], doc: "scans per second (0: the preset's)"}
  horizontal_samples: {type: int, default: 0, range: [0, 8192], doc: "columns (0: the preset's)"}
  vertical_samples: {type: int, default: 0, range: [0, 256], doc: "rows / rings (0: the preset's)"}
  h_min: {type: double, default: 0, unit: rad, range: [-3.1416, 3.1416], doc: "custom: first column"}
  h_max: {type: double, default: 0, unit: rad, range: [-3.1416, 3.1416], doc: "custom: last column (h_min = h_max = 0: a full turn)"}
  v_min: {type: double, default: -0.2618, unit: rad, range: [-1.5708, 1.5708], doc: "custom: lowest row"}
  v_max: {type: double, default: 0.2618, unit: rad, range: [-1.5708, 1.5708], doc: "custom: highest row"}
  range_min: {type: double, default: 0, unit: m, range: [0, 1000], doc: "0: the preset's"}
  range_max: {type: double, default: 0, unit: m, range: [0, 1000], doc: "0: the preset's"}
  x: {type: double, default: -0.75, unit: m, range: [-100, 100], doc: "mount on base_link (the CAT Vehicle's)"}
  y: {type: double, default: 0, unit: m, range: [-100, 100]}
  z: {type: double, default: 2.185, unit: m, range: [-100, 100]}
  roll: {type: double, default: 0, unit: rad, range: [-7, 7]}
  pitch: {type: double, default: 0, unit: rad, range: [-7, 7]}
  yaw: {type: double, default: 0, unit: rad, range: [-7, 7]}
  frame: {type: string, default: velodyne, doc: "header.frame_id is <robot>/<frame>"}
vehicle_params:
  velodyne_points: {type: bool, default: false, doc: "the CAT Vehicle's 3-D lidar"}
publishes:
  - {topic: ~/velodyne_points, type: sensor_msgs/PointCloud2, max_size: 1040000, doc: "organised rings x columns, x y z intensity (float32) ring (uint16), NaN where a ray returned nothing"}
  - {topic: ~/lidar_points, type: sensor_msgs/PointCloud, max_size: 1040000, doc: "the returns, with an intensity channel (the block laser)"}
subscribes:
  - {topic: /world/description, type: catsim_msgs/WorldDescription, max_size: 60000, max_size_per_vehicle: 256, queue: 1, shared: true, doc: "the static world (the shared scene)"}
  - {topic: /world/state, type: gazebo_msgs/ModelStates, max_size: 256, max_size_per_vehicle: 192, queue: 1, shared: true, doc: "where every car is"}

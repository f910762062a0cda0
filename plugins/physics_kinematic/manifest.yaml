name: physics_kinematic
kind: physics
library: catsim_physics_kinematic
phase: step
priority: normal
doc: "The CAT Vehicle as a kinematic car, for traffic-scale runs and learning: the Bullet car's drive (speed lag, acceleration, braking and power limits, resistance, cmd_vel timeout, compat) on a point mass, kinematic bicycle steering (its wheelbase, lock, Ackermann), on the flat ground of the same worlds; contacts by body overlap, reported and not resolved; steps up to 0.1 s. The same topics, types and frames as physics_bullet."
params:
  world: {type: path, default: empty, doc: "a world in data/worlds (empty, neighborhood, ring), or a world file (relative to the scenario's folder); objects stand on the flat ground (no terrain meshes)"}
  circumference: {type: double, default: 0, unit: m, range: [0, 100000], doc: "ring road length (0: the world file's)"}
  compat: {type: string, default: none, choices: [none, catvehicle], doc: "catvehicle: the original's speed gain, no limits, hold-last-command"}
  cmd_timeout: {type: double, default: 0.5, unit: s, range: [0, 1.0e6], doc: "brake to a stop when the last cmd_vel is older (0: never)"}
  max_accel: {type: double, default: 3.0, unit: m/s^2, range: [0.1, 20], doc: "acceleration limit of the speed loop"}
  max_decel: {type: double, default: 6.0, unit: m/s^2, range: [0.1, 20], doc: "braking limit of the speed loop"}
  tau: {type: double, default: 0.5, unit: s, range: [0.01, 10], doc: "time constant of the speed loop"}
  max_power: {type: double, default: 125000, unit: W, range: [1000, 1.0e7], doc: "drive power at the wheels"}
  steer_rate: {type: double, default: 0, unit: rad/s, range: [0, 100], doc: "steering rate limit (0: set at once, as the CAT Vehicle)"}
  vehicle_topics: {type: bool, default: true, doc: "per-vehicle topics (off for hundreds of cars: the broker has 512 ports)"}
  state_rate: {type: double, default: 0, unit: Hz, range: [0, 1.0e6], doc: "rate of /world/state (0: every tick)"}
vehicle_params:
  X: {type: double, default: 0, unit: m, range: [-1.0e6, 1.0e6], doc: "spawn position"}
  Y: {type: double, default: 0, unit: m, range: [-1.0e6, 1.0e6]}
  Z: {type: double, default: 0, unit: m, range: [-100, 1.0e4], doc: "height of base_link above the ground (the kinematic car stands on the ground: ignored)"}
  roll: {type: double, default: 0, unit: rad, range: [-7, 7], doc: "(ignored: the car stands on the ground)"}
  pitch: {type: double, default: 0, unit: rad, range: [-7, 7], doc: "(ignored)"}
  yaw: {type: double, default: 0, unit: rad, range: [-7, 7]}
  updateRate: {type: double, default: 20, unit: Hz, range: [0.001, 1.0e6], doc: "rate of vel, odom, steering"}
  speed: {type: double, default: 0, unit: m/s, range: [-60, 60], doc: "forward speed at spawn"}
  cmd_speed: {type: double, default: 0, unit: m/s, range: [-60, 60], doc: "standing speed set-point until a cmd_vel arrives"}
  cmd_steer: {type: double, default: 0, unit: rad, range: [-0.5297, 0.5297], doc: "standing steering angle until a cmd_vel arrives"}
  laser_sensor: {type: bool, default: false, doc: "CAT Vehicle sensor switch (read by the laser plugin)"}
  velodyne_points: {type: bool, default: false, doc: "CAT Vehicle sensor switch"}
  camera_left: {type: bool, default: false, doc: "CAT Vehicle sensor switch"}
  camera_right: {type: bool, default: false, doc: "CAT Vehicle sensor switch"}
  triclops: {type: bool, default: false, doc: "CAT Vehicle sensor switch"}
  obstaclestopper: {type: bool, default: false, doc: "CAT Vehicle switch"}
publishes:
  - {topic: ~/vel, type: geometry_msgs/Twist, per_vehicle: true, switch: vehicle_topics, doc: "body-frame velocity"}
  - {topic: ~/odom, type: nav_msgs/Odometry, per_vehicle: true, switch: vehicle_topics, doc: "frame <robot>/odom, child <robot>/base_link"}
  - {topic: ~/steering, type: geometry_msgs/Wrench, per_vehicle: true, switch: vehicle_topics, doc: "torque.z = mean front steering angle"}
  - {topic: ~/path, type: nav_msgs/Path, max_size: 65000, per_vehicle: true, switch: vehicle_topics, doc: "a pose every metre (the last 400)"}
  - {topic: ~/collisions, type: std_msgs/String, max_size: 1024, per_vehicle: true, switch: vehicle_topics, doc: "one line per contact that began"}
  - {topic: /world/description, type: catsim_msgs/WorldDescription, max_size: 60000, max_size_per_vehicle: 256, history: 1, doc: "the static world and every car's shape, once"}
  - {topic: /world/state, type: gazebo_msgs/ModelStates, max_size: 256, max_size_per_vehicle: 192, doc: "every car's pose and twist, world frame"}
  - {topic: /tf, type: tf2_msgs/TFMessage, max_size: 64, max_size_per_vehicle: 224, doc: "every car's <robot>/odom -> <robot>/base_link at its updateRate (its odometry's), one message a tick"}
  - {topic: /world/markers, type: visualization_msgs/MarkerArray, max_size: 262144, history: 1, doc: "latched: the static world for RViz and Foxglove (frame world): the ground, the ring road, every object"}
  - {topic: /tf_static, type: tf2_msgs/TFMessage, max_size: 64, max_size_per_vehicle: 1200, history: 1, doc: "latched: world -> <robot>/odom (the odometry is in world coordinates) and <robot>/base_link -> each sensor frame at its mount"}
subscribes:
  - {topic: ~/cmd_vel, type: geometry_msgs/Twist, per_vehicle: true, switch: vehicle_topics, queue: 8, doc: "linear.x = speed set-point, angular.z = steering angle"}

# The CAT Vehicle's empty world: one car on a ground plane, driven by stepvel.
doc: "one car on the empty world"
args:
  robot: {default: catvehicle}
  # the CAT Vehicle's spawn launch arguments, with the same meaning
  X: {default: 0.0, doc: "m"}
  Y: {default: 0.0, doc: "m"}
  Z: {default: 0.0, doc: "height of base_link above the ground, m"}
  roll: {default: 0.0, doc: "rad"}
  pitch: {default: 0.0, doc: "rad"}
  yaw: {default: 0.0, doc: "rad"}
  updateRate: {default: 20, range: [0.1, 10000], doc: "Hz of ~/vel, ~/odom, ~/steering"}
  laser_sensor: {default: false, choices: [true, false], doc: "front laser and lead-distance estimator"}
  velodyne_points: {default: false, choices: [true, false], doc: "3-D lidar"}
  camera_left: {default: false, choices: [true, false], doc: "left camera"}
  camera_right: {default: false, choices: [true, false], doc: "right camera"}
  triclops: {default: false, choices: [true, false], doc: "front camera"}
  obstaclestopper: {default: false, choices: [true, false], doc: "the safety layer between cmd_vel and the car"}
  speed: {default: 3.0, range: [-60, 60], doc: "m/s"}
  steer: {default: 0.0, range: [-0.5297, 0.5297], doc: "rad"}
  vehicle_model: {default: bullet, choices: [bullet, kinematic], doc: "bullet: the rigid-body car (suspension, tyres, slip); kinematic: the same drive on a point mass with bicycle steering, for traffic-scale runs and learning (steps up to 0.1 s; no slip, suspension or pitch)"}
  step: {default: 0.01, range: [1.0e-6, 1], doc: "physics step, s (the CAT Vehicle's empty world: 10 ms)"}
step: $(arg step)
duration: 30
vehicles:
  - {robot: $(arg robot), X: $(arg X), Y: $(arg Y), Z: $(arg Z), roll: $(arg roll), pitch: $(arg pitch), yaw: $(arg yaw),
     updateRate: $(arg updateRate), laser_sensor: $(arg laser_sensor), velodyne_points: $(arg velodyne_points),
     camera_left: $(arg camera_left), camera_right: $(arg camera_right), triclops: $(arg triclops),
     obstaclestopper: $(arg obstaclestopper)}
plugins:
  - plugin: physics_$(arg vehicle_model)
    params: {world: empty}
  - plugin: stepvel
    robot: $(arg robot)
    params: {constVel: $(arg speed), strAngle: $(arg steer)}

# The CAT Vehicle neighbourhood launch: its world at a 1 ms step, one car
# driven by stepvel (roslaunch catvehicle catvehicle_neighborhood.launch, then
# rosrun catvehicle stepvel).
doc: "catvehicle in the neighbourhood, driven at a constant speed"
args:
  robot: {default: catvehicle}
  X: {default: 0.0}
  Y: {default: 0.0}
  yaw: {default: 0.0}
  speed: {default: 3.0, range: [-60, 60], doc: "stepvel constVel, m/s"}
  steer: {default: 0.0, range: [-0.5297, 0.5297], doc: "stepvel strAngle, rad"}
  laser_sensor: {default: false, choices: [true, false], doc: "front laser and lead-distance estimator"}
  velodyne_points: {default: false, choices: [true, false], doc: "3-D lidar"}
  camera_left: {default: false, choices: [true, false], doc: "left camera"}
  camera_right: {default: false, choices: [true, false], doc: "right camera"}
  triclops: {default: false, choices: [true, false], doc: "front camera"}
step: 0.001
duration: 30
vehicles:
  - {robot: $(arg robot), X: $(arg X), Y: $(arg Y), yaw: $(arg yaw), updateRate: 20, laser_sensor: $(arg laser_sensor),
     velodyne_points: $(arg velodyne_points), camera_left: $(arg camera_left), camera_right: $(arg camera_right),
     triclops: $(arg triclops)}
plugins:
  - plugin: physics_bullet
    params: {world: neighborhood}
  - plugin: stepvel
    robot: $(arg robot)
    params: {constVel: $(arg speed), strAngle: $(arg steer), updateRate: 20}

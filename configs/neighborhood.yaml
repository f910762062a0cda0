# The CAT Vehicle neighbourhood launch: its world at a 1 ms step, one car
# driven by stepvel (roslaunch catvehicle catvehicle_neighborhood.launch, then
# rosrun catvehicle stepvel).
doc: "catvehicle in the neighbourhood, driven at a constant speed"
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
  driver: {default: stepvel, choices: [stepvel, none], doc: "stepvel drives the car; none: nothing does (drive it yourself: catsim-topic pub /catvehicle/cmd_vel ...)"}
  speed: {default: 3.0, range: [-60, 60], doc: "stepvel constVel, m/s"}
  steer: {default: 0.0, range: [-0.5297, 0.5297], doc: "stepvel strAngle, rad"}
  laser_sensor: {default: false, choices: [true, false], doc: "front laser and lead-distance estimator"}
  velodyne_points: {default: false, choices: [true, false], doc: "3-D lidar"}
  camera_left: {default: false, choices: [true, false], doc: "left camera"}
  camera_right: {default: false, choices: [true, false], doc: "right camera"}
  triclops: {default: false, choices: [true, false], doc: "front camera"}
  obstaclestopper: {default: false, choices: [true, false], doc: "the safety layer between cmd_vel and the car"}
step: 0.001
duration: 30
vehicles:
  - {robot: $(arg robot), X: $(arg X), Y: $(arg Y), Z: $(arg Z), roll: $(arg roll), pitch: $(arg pitch), yaw: $(arg yaw),
     updateRate: $(arg updateRate), laser_sensor: $(arg laser_sensor), velodyne_points: $(arg velodyne_points),
     camera_left: $(arg camera_left), camera_right: $(arg camera_right), triclops: $(arg triclops),
     obstaclestopper: $(arg obstaclestopper)}
plugins:
  - plugin: physics_bullet
    params: {world: neighborhood}
  - plugin: stepvel
    robot: $(arg robot)
    params: {constVel: $(arg speed), strAngle: $(arg steer), updateRate: 20}
    if: $(eval driver == "stepvel")

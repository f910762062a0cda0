# Every spawn argument of a vehicle, as the CAT Vehicle's spawn launch file takes them.
doc: "two cars showing every spawn field"
step: 0.001
duration: 10
vehicles:
  - robot: ego                 # unique name: topics live under /ego/
    X: 0.0                     # m
    Y: 0.0
    Z: 0.0                     # height of base_link above the ground
    roll: 0.0                  # rad
    pitch: 0.0
    yaw: 0.0
    updateRate: 20             # Hz of /ego/vel, /ego/odom, /ego/steering
    speed: 0.0                 # m/s at spawn
    cmd_speed: 0.0             # standing command until a cmd_vel arrives
    cmd_steer: 0.0
    laser_sensor: false        # the CAT Vehicle's sensor switches (read by sensor plugins)
    velodyne_points: false
    camera_left: false
    camera_right: false
    triclops: false
    obstaclestopper: false
    topics: true               # false: no per-vehicle topics (it still appears on /world/state)
  - {robot: leader, X: 30.0, Y: 0.0, yaw: 0.0, speed: 5.0, cmd_speed: 5.0, updateRate: 50}
plugins:
  - plugin: physics_bullet
    params: {world: empty, cmd_timeout: 0.5}
  - plugin: stepvel
    robot: ego
    params: {constVel: 4.0, strAngle: 0.1}

# The CAT Vehicle's empty world: one car on a ground plane, driven by stepvel.
doc: "one car on the empty world"
args:
  robot: {default: catvehicle}
  speed: {default: 3.0, range: [-60, 60], doc: "m/s"}
  steer: {default: 0.0, range: [-0.5297, 0.5297], doc: "rad"}
  step: {default: 0.01, range: [1.0e-6, 1], doc: "physics step, s (the CAT Vehicle's empty world: 10 ms)"}
step: $(arg step)
duration: 30
vehicles:
  - {robot: $(arg robot), X: 0, Y: 0, yaw: 0}
plugins:
  - plugin: physics_bullet
    params: {world: empty}
  - plugin: stepvel
    robot: $(arg robot)
    params: {constVel: $(arg speed), strAngle: $(arg steer)}

# The CAT Vehicle's empty world: one car on a ground plane, driven by stepvel.
doc: "one car on the empty world"
args:
  robot: {default: catvehicle}
  speed: {default: 3.0, range: [-60, 60], doc: "m/s"}
  steer: {default: 0.0, range: [-0.5297, 0.5297], doc: "rad"}
  vehicle_model: {default: bullet, choices: [bullet, kinematic], doc: "bullet: the rigid-body car (suspension, tyres, slip); kinematic: the same drive on a point mass with bicycle steering, for traffic-scale runs and learning (steps up to 0.1 s; no slip, suspension or pitch)"}
  step: {default: 0.01, range: [1.0e-6, 1], doc: "physics step, s (the CAT Vehicle's empty world: 10 ms)"}
step: $(arg step)
duration: 30
vehicles:
  - {robot: $(arg robot), X: 0, Y: 0, yaw: 0}
plugins:
  - plugin: physics_$(arg vehicle_model)
    params: {world: empty}
  - plugin: stepvel
    robot: $(arg robot)
    params: {constVel: $(arg speed), strAngle: $(arg steer)}

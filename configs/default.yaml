# The default scenario: one car, driven by stepvel. (Until the physics plugin
# lands, this exercises the kernel: scheduling, channels, /clock.)
doc: "catvehicle driven at a constant speed"
args:
  robot: {default: catvehicle, doc: "the car's name (its topic namespace)"}
  speed: {default: 3.0, doc: "speed set-point, m/s"}
  steer: {default: 0.0, doc: "steering angle, rad"}
step: 0.001
duration: 10
seed: 0
plugins:
  - plugin: stepvel
    robot: $(arg robot)
    params: {constVel: $(arg speed), strAngle: $(arg steer), updateRate: 20}

# The default scenario: the CAT Vehicle in the neighbourhood, driven by stepvel.
doc: "catvehicle driven at a constant speed through the neighbourhood"
args:
  robot: {default: catvehicle, doc: "the car's name (its topic namespace)"}
  speed: {default: 3.0, doc: "speed set-point, m/s"}
  steer: {default: 0.0, doc: "steering angle, rad"}
duration: 10
include:
  - file: neighborhood.yaml
    args: {robot: $(arg robot), speed: $(arg speed), steer: $(arg steer)}

# stepvel asks for 9 m/s; the example plugin lets 4 through.
duration: 2
plugins:
  - plugin: stepvel
    robot: car
    params: {constVel: 9.0}
    remap: {~/cmd_vel: /car/cmd_raw}
  - plugin: speed_limiter
    robot: car
    params: {max_speed: 4.0}
    remap: {~/cmd_in: /car/cmd_raw}

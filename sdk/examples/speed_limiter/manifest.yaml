name: speed_limiter
kind: controller
library: catsim_speed_limiter
phase: pre_step
priority: late
doc: "Example plugin: passes ~/cmd_in through to ~/cmd_vel with linear.x clamped to max_speed."
params:
  max_speed: {type: double, default: 5.0, unit: m/s, range: [0, 100], doc: "largest speed let through"}
subscribes:
  - {topic: ~/cmd_in, type: geometry_msgs/Twist}
publishes:
  - {topic: ~/cmd_vel, type: geometry_msgs/Twist}
  - {topic: ~/limited, type: std_msgs/Bool, doc: "true while the command is being clamped"}

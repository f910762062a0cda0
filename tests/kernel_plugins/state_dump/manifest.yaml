name: state_dump
kind: recorder
library: catsim_state_dump
phase: post_step
doc: "Test plugin: writes every /world/state message (sim time + ROS 1 bytes, hex) to a file at shutdown."
params:
  file: {type: string, doc: "output file (required)"}
subscribes:
  - {topic: /world/state, type: gazebo_msgs/ModelStates, max_size: 4096, queue: 16}

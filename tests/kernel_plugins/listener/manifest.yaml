name: listener
kind: controller
library: catsim_listener
phase: post_step
runs_on: ~/in
doc: "Test plugin: runs only when ~/in has news (runs_on) and logs every call with what it took from ~/in and from the shared subscription /shared."
params:
  file: {type: string, doc: "where to write the log (required)"}
subscribes:
  - {topic: ~/in, type: std_msgs/UInt32, queue: 64}
  - {topic: /shared, type: std_msgs/UInt32, queue: 64, shared: true}

name: probe
kind: recorder
library: catsim_probe
phase: post_step
doc: "Test plugin: logs every message of ~/in (and /clock) with the tick it was seen in; writes the log at shutdown."
params:
  file: {type: string, doc: "where to write the log (required)"}
  forward: {type: bool, default: false, doc: "republish each value + 1000 on ~/out"}
publishes:
  - {topic: ~/out, type: std_msgs/UInt32}
subscribes:
  - {topic: ~/in, type: std_msgs/UInt32, queue: 64}
  - {topic: /clock, type: rosgraph_msgs/Clock, queue: 4}

name: external_sync
kind: controller
library: catsim_external_sync
phase: pre_step
rate_param: updateRate
doc: "Lock step with a controller in a process of its own (catsim::client::Controller): each period it publishes a tick on ~/external/tick and waits until the controller says done on ~/external/done, so the controller's commands of that period reach the drive in the same tick, whatever the machine's load."
params:
  updateRate: {type: double, default: 20.0, unit: Hz, range: [0.1, 10000], doc: "the controller's periods (the tutorial's law: 20 Hz)"}
  timeout: {type: double, default: 2.0, unit: s, range: [0.001, 3600], doc: "wall time to wait for done in a period"}
  attach_timeout: {type: double, default: 30.0, unit: s, range: [0.001, 3600], doc: "wall time to wait for the controller's first done (while it starts)"}
  on_timeout: {type: string, default: stop, choices: [stop, continue], doc: "stop: the run ends with one line naming the controller; continue: warn once and go on without waiting until it answers again"}
publishes:
  - {topic: ~/external/tick, type: std_msgs/UInt32, history: 1, doc: "the period's number, stamped with its sim time"}
  - {topic: ~/cmd_vel, type: geometry_msgs/Twist, external: true, doc: "published by the controller's process, not by this plugin: declared here so the scenario has the channel (the drive, a recorder, the obstacle stopper use it)"}
subscribes:
  - {topic: ~/external/done, type: std_msgs/UInt32, queue: 16, external: true, doc: "the controller's answer: the number of the period it finished"}

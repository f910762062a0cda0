name: counter
kind: controller
library: catsim_counter
phase: pre_step
rate_param: rate
doc: "Test plugin: publishes 0, 1, 2, ... on ~/count; can fail on purpose."
params:
  rate: {type: double, default: 100.0, unit: Hz, range: [0.001, 1.0e6], doc: "publish rate"}
  start: {type: int, default: 0, range: [0, 1000000], doc: "first value"}
  throw_at: {type: int, default: -1, doc: "throw from preStep when the count reaches this (-1: never)"}
  label: {type: string, default: "", doc: "free text, echoed in the log"}
publishes:
  - {topic: ~/count, type: std_msgs/UInt32}

name: slow
kind: controller
library: catsim_slow
phase: pre_step
doc: "Test plugin: takes its time to configure, and leaves a mark when it is shut down."
params:
  configure_s: {type: double, default: 0, unit: s, range: [0, 600], doc: "wall time configure sleeps"}
  stop_check: {type: int, default: 0, range: [0, 2], doc: "0: sleeps through a stop; 1: returns early once the run is stopping (Context::stopping); 2: throws then"}
  mark: {type: string, default: "", doc: "a file shutdown appends its name to"}

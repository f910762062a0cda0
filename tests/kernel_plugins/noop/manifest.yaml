name: noop
kind: controller
library: catsim_noop
phase: pre_step
doc: "Test plugin: does nothing, for the scheduler benchmark."

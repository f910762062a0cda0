name: corrupt
kind: controller
library: catsim_corrupt
phase: pre_step
doc: "Test plugin: its library file is not a shared object."

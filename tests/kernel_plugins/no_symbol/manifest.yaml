name: no_symbol
kind: controller
library: catsim_no_symbol
phase: pre_step
doc: "Test plugin: a library without the entry symbol."

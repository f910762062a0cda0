name: bad_api
kind: controller
library: catsim_bad_api
phase: pre_step
doc: "Test plugin: claims plugin API 99.0."

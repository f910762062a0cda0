name: wrong_phase
kind: sensor
library: catsim_noop_as_sensor
phase: post_step
doc: "Test plugin: declares post_step but its class only has preStep."

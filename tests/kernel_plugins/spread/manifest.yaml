name: spread
kind: controller
library: catsim_spread
phase: pre_step
doc: "Test plugin: a loop of n indices on the host's threads (Context::parallelFor) every tick; counts each index's calls and the threads that ran them, writes them at shutdown."
params:
  file: {type: string, doc: "where to write the counts (required)"}
  n: {type: int, default: 4096, range: [0, 1000000], doc: "indices a tick"}
  work: {type: int, default: 200, range: [0, 1000000], doc: "a spin of this many steps per index (so a block takes long enough for every thread to join)"}
  nested: {type: bool, default: false, doc: "each index runs a loop of 4 inside (serial: it is inside a spread loop)"}
  throw_at: {type: int, default: -1, range: [-1, 1000000], doc: "the index whose call throws, at the 3rd tick (-1: none)"}

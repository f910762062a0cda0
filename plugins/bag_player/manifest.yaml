name: bag_player
kind: injector
library: catsim_bag_player
phase: pre_step
priority: first
scenario_key: play
publishes_any: {topics: 8, max_size: 65000}
doc: "Replays a bag's messages in lock step: each at the tick its record time reaches (scenario key play:)."
params:
  file: {type: path, doc: "the bag to play; relative to the scenario's folder"}
  topics: {type: string, default: all, doc: "all, or a space-separated list of topics to replay"}
  offset: {type: double, default: 0, unit: s, range: [-1.0e9, 1.0e9], doc: "added to every record time"}

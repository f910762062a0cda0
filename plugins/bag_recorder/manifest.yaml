name: bag_recorder
kind: recorder
library: catsim_bag_recorder
phase: post_step
priority: last
scenario_key: record
option: {flag: --record, param: file, doc: "record every topic in lock step into FILE (beside the scenario's own recording)"}
subscribes_all: 16
parallel_shutdown: true   # closing the bag and writing the CSVs beside the others' shutdowns
doc: "Records channels to a ROS 1 bag in lock step, stamped with sim time (scenario key record:, or catsim-host --record FILE)."
params:
  file: {type: path, output: file, doc: "the bag to write (FILE.active while recording); relative to the scenario's folder"}
  topics: {type: string, default: all, doc: "all, or a space-separated list of topics"}
  compression: {type: string, default: none, choices: [none, bz2, lz4], doc: "chunk compression"}
  chunk_size: {type: double, default: 768, unit: KiB, range: [1, 1048576], doc: "uncompressed chunk size"}
  chunk_duration: {type: double, default: 1, unit: s, range: [0, 3600], doc: "sim time a chunk may span (0: by size alone): a killed run loses at most this much"}
  split_size: {type: double, default: 0, unit: MiB, range: [0, 1.0e6], doc: "start a new bag past this size (0: never)"}
  split_duration: {type: double, default: 0, unit: s, range: [0, 1.0e9], doc: "start a new bag after this much sim time (0: never)"}
  csv: {type: path, default: "", output: folder, doc: "a folder: when the run ends, one CSV per topic there, as bagpy writes them (/ego/vel -> ego-vel.csv); relative to the scenario's folder"}
  csv_style: {type: string, default: bagpy, choices: [bagpy, flat], doc: "bagpy: exactly bagpy 0.5's message_by_topic (a top-level numeric array split into name_0..N, every other array one column of its Python text, CRLF); flat: every number its own column (pose.covariance_0, poses_2.pose.position.x)"}
  csv_topics: {type: string, default: all, doc: "the recorded topics that get a CSV: all, or a space-separated list"}

name: traffic_metrics
kind: recorder
library: catsim_traffic_metrics
phase: post_step
priority: last
rate_param: sample_rate
scenario_key: metrics
doc: "The measures of the stop-and-go wave literature, from /world/state (scenario key metrics:): speed spread, hard braking, minimum gap, collisions, a fuel proxy, the jam's speed; printed and written as JSON when the run ends, with the space-time diagram of every car's speed."
params:
  file: {type: path, default: "", output: file, doc: "summary.json: the measures, machine-readable (\"\": none)"}
  figure: {type: path, default: "", output: file, extensions: [.png, .svg, .pdf], doc: "the space-time diagram: .png, .svg or .pdf (\"\": none)"}
  warmup: {type: double, default: 0.0, unit: s, range: [0, 1.0e9], doc: "the measures count from here (the wave forms, then a controller engages)"}
  sample_rate: {type: double, default: 10.0, unit: Hz, range: [0.1, 1000], doc: "samples of every car per second"}
  hard_brake: {type: double, default: 2.0, unit: m/s^2, range: [0.1, 20], doc: "a deceleration beyond this starts a hard-braking event"}
  title: {type: string, default: "", doc: "the figure's title (default: what the run measured)"}
  mass: {type: double, default: 1885.0, unit: kg, range: [1, 100000], doc: "fuel proxy: the car's mass"}
  cda: {type: double, default: 0.84, unit: m^2, range: [0, 100], doc: "fuel proxy: drag area"}
  crr: {type: double, default: 0.015, unit: 1, range: [0, 1], doc: "fuel proxy: rolling resistance"}
subscribes:
  - {topic: /world/state, type: gazebo_msgs/ModelStates, max_size: 256, max_size_per_vehicle: 192, queue: 1, doc: "every car's pose and velocity"}
  - {topic: /world/description, type: catsim_msgs/WorldDescription, max_size: 60000, max_size_per_vehicle: 256, queue: 1, doc: "the ring, the cars' lengths"}
  - {topic: ~/collisions, type: std_msgs/String, max_size: 1024, per_vehicle: true, queue: 16, doc: "each car's contacts"}

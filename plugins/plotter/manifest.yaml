name: plotter
kind: recorder
library: catsim_plotter
phase: post_step
parallel_shutdown: true   # drawing the figure beside the others' shutdowns
priority: last
scenario_key: plot
subscribes_all: 16
doc: "Draws time series of a run when it ends (scenario key plot:), e.g. the speed and headway figure."
params:
  file: {type: path, output: file, extensions: [.png, .svg, .pdf], doc: "the figure: .png, .svg or .pdf; relative to the scenario's folder"}
  series: {type: string, doc: "space-separated /topic:field; a | starts a panel below, e.g. \"/ego/vel:linear.x /leader/vel:linear.x | /ego/lead_dist:data\""}
  title: {type: string, default: "", doc: "figure title"}
  width: {type: int, default: 1000, range: [200, 10000], unit: px}
  height: {type: int, default: 600, range: [150, 10000], unit: px}

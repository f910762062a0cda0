name: python
kind: controller
library: catsim_python
phase: pre_step
rate_param: rate
per_vehicle: {switch: python_controller}
# a Python controller opens its channels in configure(ctx), so they are not listed here
publishes_any: {topics: 16, max_size: 65536}
subscribes_any: {topics: 64, queue: 16}
free_params: true
doc: "A controller written in Python: the class `class` of `module` (a .py file or a module name), its configure(ctx) once, its step(ctx) at `rate`, its shutdown(ctx) at the end, in lock step with the run like any controller. Any other parameter reaches it through ctx.param(name, default)."
params:
  module: {type: string, doc: "a .py file (relative to the working directory) or a module name on Python's path"}
  class: {type: string, doc: "the class in the module: step(self, ctx), and optionally configure(self, ctx) and shutdown(self, ctx)"}
  rate: {type: double, default: 20.0, unit: Hz, range: [0.1, 10000], doc: "how often step(ctx) runs (20 Hz: the tutorial's law)"}
vehicle_params:
  python_controller: {type: bool, default: false, doc: "a Python controller (the scenario's template entry of plugin python) drives this car"}

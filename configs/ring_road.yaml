# The ring-road experiment (Sugiyama et al. 2008; Stern et al. 2018): n cars on a circle,
# human drivers with noise, a stop-and-go wave that forms by itself; after a warm-up one car
# (car0) hands over to a wave-damping controller.
#
#   build/bin/catsim-host configs/ring_road.yaml                                # 22 IDM cars, no AV
#   build/bin/catsim-host configs/ring_road.yaml av_controller:=follower_stopper
#   build/bin/catsim-host configs/ring_road.yaml av_controller:=pi_saturation human_model:=ovm
#   build/bin/catsim-host configs/ring_road.yaml sensing:=laser step:=0.001     # every car on its laser
#   build/bin/catsim-host configs/ring_road.yaml vehicle_model:=kinematic step:=0.1   # the fast car
#   build/bin/catsim-host configs/ring_road.yaml av_controller:=python        # a learned policy, in Python
#                                         # (sdk/examples/python/ring_policy.py; policy:=runs/ars/policy.npz)
doc: "n cars on a ring road, human drivers with noise, one wave-damping AV after a warm-up"
args:
  n_vehicles: {default: 22, range: [2, 2000], doc: "cars on the ring (a ring of one car has no leader)"}
  circumference: {default: 260, range: [20, 100000], doc: "the ring's length along its centre line, m"}
  av_controller: {default: none, choices: [none, follower_stopper, pi_saturation, python, external], doc: "car0 after the warm-up (python: the class python_class of python_module; external: whoever publishes /car0/cmd_vel from outside the scenario, a catsim.Host's caller as catsim.gym does)"}
  python_module: {default: $(dirname)/../sdk/examples/python/ring_policy.py, doc: "av_controller python: the controller's module (a .py file or a module name)"}
  python_class: {default: LinearPolicy, doc: "av_controller python: its class"}
  policy: {default: $(dirname)/../data/ring_policy.npz, doc: "av_controller python: a file the controller reads (ring_policy.py: a linear policy saved by sdk/examples/python/ars_ring.py; the default is the one its default run trained)"}
  outputs: {default: true, choices: [true, false], doc: "write the bag, summary.json and the figure (false: nothing written, for learning)"}
  human_model: {default: idm, choices: [idm, ovm], doc: "the human drivers"}
  noise: {default: 0.2, range: [0, 10], doc: "the humans' acceleration noise, m/s^2 (standard deviation)"}
  lidar: {default: false, choices: [true, false], doc: "car0's 3-D lidar (velodyne_points: its point cloud in catsim-view)"}
  sensing: {default: ground_truth, choices: [ground_truth, laser], doc: "gaps from /world/state (ground_truth) or from each car's laser (laser)"}
  warmup: {default: 200, range: [0, 1.0e9], doc: "s before the AV engages and the measures start (from uniform spacing at rest, the wave has formed by about 190 s)"}
  duration: {default: 600, range: [0.01, 1.0e9], doc: "s of sim time"}
  av_speed: {default: 3.5, range: [0, 30], doc: "follower_stopper: its desired speed r, m/s (about the mean speed of the wave, 3.4 m/s on the default ring; at 4 and more it catches up with the jam)"}
  pi_catch: {default: 0.5, range: [0, 30], doc: "pi_saturation: its catch-up speed v_catch, m/s (the literature's 1 m/s is for a flow near 7 m/s; on the default ring, at 3.4 m/s, it drives the AV into the jam)"}
  vehicle_model: {default: bullet, choices: [bullet, kinematic], doc: "bullet: the rigid-body car (suspension, tyres, slip); kinematic: the same drive on a point mass with bicycle steering, for traffic-scale runs and learning (steps up to 0.1 s; no slip, suspension or pitch)"}
  step: {default: 0.01, range: [1.0e-6, 1], doc: "physics step, s"}
  seed: {default: 1, range: [0, 9.0e15], doc: "the humans' noise"}
  out: {default: $(cwd)/runs/ring_road, doc: "where the bag, summary.json and the space-time figure go"}
  record_topics: {default: /world/description /world/state /car0/cmd_vel /car0/vel /car0/lead_dist /car0/rel_vel /car1/vel /car1/lead_dist, doc: "what ring_road.bag keeps: a list, or all (every car's every topic)"}
step: $(arg step)
duration: $(arg duration)
seed: $(arg seed)
vehicles:
  # evenly spaced, counter-clockwise, at rest; car0 is the one that may become an AV
  - repeat: $(arg n_vehicles)
    robot: car$(index)
    X: $(eval circumference / (2 * pi) * cos(2 * pi * index / n_vehicles))
    Y: $(eval circumference / (2 * pi) * sin(2 * pi * index / n_vehicles))
    yaw: '$(eval 2 * pi * index / n_vehicles + pi / 2 - (4 * index > 3 * n_vehicles ? 2 * pi : 0))'
    idm: $(eval human_model == "idm")
    ovm: $(eval human_model == "ovm")
    follower_stopper: $(eval index == 0 && av_controller == "follower_stopper")
    pi_saturation: $(eval index == 0 && av_controller == "pi_saturation")
    laser_sensor: $(eval sensing == "laser")
    velodyne_points: $(eval index == 0 && lidar)
    path_follower: true
plugins:
  - plugin: physics_$(arg vehicle_model)
    params: {world: ring, circumference: $(arg circumference)}
  - plugin: gap_truth
    if: $(eval sensing == "ground_truth")
  # the humans: every car's human model, with noise; OVM with a top speed the ring's curve
  # allows (v_max 10 m/s, beta 0.5: its textbook v_max of 30 m/s makes 25 m/s bursts that leave
  # a 41 m radius, and it collides) ...
  - plugin: idm
    params: {noise: $(arg noise)}
    if: $(eval human_model == "idm")
  - plugin: ovm
    params: {noise: $(arg noise), v_max: 10, beta: 0.5}
    if: $(eval human_model == "ovm")
  # ... and car0's human hands over to the AV at the end of the warm-up
  - plugin: idm
    robot: car0
    params: {noise: $(arg noise), active_until: $(arg warmup)}
    if: $(eval av_controller != "none" && human_model == "idm")
  - plugin: ovm
    robot: car0
    params: {noise: $(arg noise), v_max: 10, beta: 0.5, active_until: $(arg warmup)}
    if: $(eval av_controller != "none" && human_model == "ovm")
  - plugin: follower_stopper
    params: {active_from: $(arg warmup), r: $(arg av_speed)}
    if: $(eval av_controller == "follower_stopper")
  - plugin: pi_saturation
    params: {active_from: $(arg warmup), v_catch: $(arg pi_catch)}
    if: $(eval av_controller == "pi_saturation")
  - plugin: python
    robot: car0
    params: {module: $(arg python_module), class: $(arg python_class), rate: 10, active_from: $(arg warmup), policy: $(arg policy), circumference: $(arg circumference)}
    if: $(eval av_controller == "python")
record:
  file: $(arg out)/ring_road.bag
  topics: $(arg record_topics)
  if: $(arg outputs)
metrics:
  file: $(arg out)/summary.json
  figure: $(arg out)/space_time.png
  warmup: $(arg warmup)
  if: $(arg outputs)

name: ros1_bridge
kind: bridge
library: catsim_ros1_bridge
phase: pre_step
priority: early
subscribes_all: 16
publishes_any: {topics: 16, max_size: 65536}
doc: "Connects catsim channels to a ROS 1 master (roscpp): the mapped channels to ROS and ROS topics into catsim, in their ROS 1 serialisation (no per-type code), and /clock for nodes with use_sim_time. With lockstep: true the host waits each period for the mapped ROS inputs."
params:
  to_ros: {type: string, default: all, doc: "catsim channels published on ROS: all (every channel of the run but the host's /catsim/ ones and the from_ros topics, so rosbag record -a on the ROS side is the run), or a space-separated list (/clock: sim time, for use_sim_time)"}
  from_ros: {type: string, default: "/ego/cmd_vel", doc: "ROS topics published into catsim (each must be a catsim channel: its type is the channel's; up to 16 topics, messages up to 64 KiB)"}
  master_uri: {type: string, default: "", doc: "the ROS master (\"\": $ROS_MASTER_URI, else http://localhost:11311)"}
  node_name: {type: string, default: catsim, doc: "the bridge's ROS node name"}
  wait_for_master: {type: double, default: 0.0, unit: s, range: [0, 3600], doc: "wall time to wait for the master at start (0: not running is an error at once)"}
  use_sim_time: {type: bool, default: true, doc: "set /use_sim_time on the master, so nodes follow /clock"}
  lockstep: {type: bool, default: false, doc: "each period (lockstep_rate) the host waits until every from_ros topic has brought a message"}
  lockstep_rate: {type: double, default: 20.0, unit: Hz, range: [0.1, 10000], doc: "the ROS controller's rate"}
  lockstep_timeout: {type: double, default: 5.0, unit: s, range: [0.001, 3600], doc: "wall time to wait in a period for the from_ros topics (then on_timeout)"}
  attach_timeout: {type: double, default: 30.0, unit: s, range: [0.001, 3600], doc: "lockstep: wall time to wait before the first tick for every ROS node on a bridged topic to connect (a from_ros publisher at least)"}
  on_timeout: {type: string, default: stop, choices: [stop, continue], doc: "lockstep: a period without the from_ros messages stops the run with one line, or warns and goes on without them until they come again"}
  on_master_lost: {type: string, default: continue, choices: [continue, stop], doc: "a master that stops answering mid-run (checked once a second): warn and go on (nodes keep their links), or stop the run"}
  queue_size: {type: int, default: 100, range: [1, 100000], doc: "roscpp's queue per bridged topic and link (a slow subscriber loses the oldest beyond it)"}

name: velinjector
kind: injector
library: catsim_velinjector
phase: pre_step
priority: early
doc: "Drives a car from a speed profile on ~/cmd_vel: a CSV file (the CAT Vehicle's velinjector, on sim time, every row sent), or a sine or chirp for system identification."
params:
  profile: {type: string, default: csv, choices: [csv, sine, chirp], doc: "csv: the rows of csvfile; sine and chirp: mean + amplitude sin(...)"}
  csvfile: {type: path, default: "", doc: "the CSV file (profile csv): a header row naming the columns, then one row per set-point"}
  time_col: {type: string, default: Time, doc: "the column of times (s); row i is sent at start_time + (Time_i - Time_0), or at Time_i with time_base absolute"}
  time_base: {type: string, default: relative, choices: [relative, absolute], doc: "relative: the first row at start_time; absolute: each row at its own time (sim seconds, a bagpy CSV of a run), the first not before start_time"}
  vel_col: {type: string, default: speed, doc: "the column of speeds (m/s)"}
  str_angle: {type: double, default: 0.0, unit: rad, range: [-0.5297, 0.5297], doc: "a constant steering angle, angular.z"}
  at_end: {type: string, default: hold, choices: [hold, stop, loop], doc: "after the last row: hold its speed, stop (0 m/s), or loop (start again one row interval later)"}
  finish_run: {type: bool, default: false, doc: "end the run when the profile has ended (its last row sent): the experiment lasts as long as its profile"}
  wait_for_execute: {type: bool, default: false, doc: "send 0 m/s and hold the profile's clock until true arrives on /execute, and while it is false (the tutorial's rosparam set /execute true; here catsim-topic pub /execute std_msgs/Bool '{data: true}')"}
  start_time: {type: double, default: 0.0, unit: s, range: [0, 1.0e9], doc: "sim time at which the profile starts (0 m/s before)"}
  updateRate: {type: double, default: 20.0, unit: Hz, range: [0.1, 100000], doc: "how often the held command is sent again between rows (the drive brakes after its cmd_timeout without one); sine and chirp are sampled at this rate"}
  mean: {type: double, default: 5.0, unit: m/s, range: [-40, 40], doc: "sine, chirp: the mean speed"}
  amplitude: {type: double, default: 2.0, unit: m/s, range: [0, 40], doc: "sine, chirp: the amplitude"}
  frequency: {type: double, default: 0.1, unit: Hz, range: [0, 100], doc: "sine: the frequency; chirp: the frequency at the start"}
  frequency_end: {type: double, default: 1.0, unit: Hz, range: [0, 100], doc: "chirp: the frequency at the end (linear sweep)"}
  length: {type: double, default: 60.0, unit: s, range: [0.001, 1.0e9], doc: "sine, chirp: how long the profile lasts (then at_end applies)"}
publishes:
  - {topic: ~/cmd_vel, type: geometry_msgs/Twist, doc: "linear.x = the profile's speed (m/s), angular.z = str_angle"}
subscribes:
  - {topic: /execute, type: std_msgs/Bool, queue: 8, switch: wait_for_execute, doc: "true: play; false: pause"}

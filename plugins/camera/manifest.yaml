name: camera
kind: sensor
library: catsim_camera
phase: post_step
priority: normal
per_vehicle:
  switches:
    camera_left:
      params: {preset: camera_left}
      remap: {~/image: ~/camera_left/image_raw_left, ~/camera_info: ~/camera_left/camera_info, ~/depth: ~/camera_left/depth/image_raw}
    camera_right:
      params: {preset: camera_right}
      remap: {~/image: ~/camera_right/image_raw_right, ~/camera_info: ~/camera_right/camera_info, ~/depth: ~/camera_right/depth/image_raw}
    triclops:
      params: {preset: triclops}
      remap: {~/image: ~/triclops/triclops/left/image, ~/camera_info: ~/triclops/triclops/left/camera_info, ~/depth: ~/triclops/triclops/left/depth}
doc: "An RGB camera (and optional depth) on a vehicle, rendered from the shared scene with OpenGL offscreen (EGL surfaceless: Mesa on the CPU, a GPU where there is one). Presets: the CAT Vehicle's side cameras and front triclops."
params:
  preset: {type: string, default: custom, choices: [camera_left, camera_right, triclops, custom], doc: "camera_left / camera_right: 800 x 800, 80 deg, 30 Hz, side mounts; triclops: 1280 x 960, 80 deg, 16 Hz, forward; custom: the settings below"}
  width: {type: int, default: 0, range: [0, 4096], doc: "pixels (0: the preset's; custom: 640)"}
  height: {type: int, default: 0, range: [0, 4096], doc: "pixels (0: the preset's; custom: 480)"}
  hfov: {type: double, default: 0, unit: rad, range: [0, 3.0], doc: "horizontal field of view (0: the preset's; custom: 1.3963)"}
  rate: {type: double, default: 0, unit: Hz, range: [0, 1000], doc: "frames per second of sim time (0: the preset's; custom: 30)"}
  clip_near: {type: double, default: 0.02, unit: m, range: [0.001, 10]}
  clip_far: {type: double, default: 300, unit: m, range: [1, 100000]}
  depth: {type: bool, default: false, doc: "also publish a 32FC1 depth image (m along the optical axis, NaN where nothing is)"}
  noise_stddev: {type: double, default: 0, range: [0, 1], doc: "Gaussian pixel noise (0..1 of full scale), from the run's seed"}
  x: {type: double, default: 0, unit: m, range: [-100, 100], doc: "custom: mount on base_link (the camera looks along its x)"}
  y: {type: double, default: 0, unit: m, range: [-100, 100]}
  z: {type: double, default: 1.5, unit: m, range: [-100, 100]}
  roll: {type: double, default: 0, unit: rad, range: [-7, 7]}
  pitch: {type: double, default: 0, unit: rad, range: [-7, 7]}
  yaw: {type: double, default: 0, unit: rad, range: [-7, 7]}
vehicle_params:
  camera_left: {type: bool, default: false, doc: "the CAT Vehicle's left camera"}
  camera_right: {type: bool, default: false, doc: "the CAT Vehicle's right camera"}
  triclops: {type: bool, default: false, doc: "the CAT Vehicle's front camera"}
publishes:
  - {topic: ~/image, type: sensor_msgs/Image, max_size: 3690000, doc: "rgb8"}
  - {topic: ~/camera_info, type: sensor_msgs/CameraInfo, max_size: 1024, doc: "pinhole intrinsics of the image"}
  - {topic: ~/depth, type: sensor_msgs/Image, max_size: 4920000, switch: depth, doc: "32FC1, m"}
subscribes:
  - {topic: /world/description, type: catsim_msgs/WorldDescription, max_size: 60000, max_size_per_vehicle: 256, queue: 1, shared: true, doc: "the static world (the shared scene)"}
  - {topic: /world/state, type: gazebo_msgs/ModelStates, max_size: 256, max_size_per_vehicle: 192, queue: 1, shared: true, doc: "where every car is"}

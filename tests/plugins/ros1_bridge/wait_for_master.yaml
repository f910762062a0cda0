# ros1_bridge waits for a master that starts after the host (wait_for_master)
duration: 1
vehicles:
  - {robot: ego, X: 0, Y: 0, yaw: 0}
plugins:
  - plugin: physics_bullet
    params: {world: empty}
  - plugin: ros1_bridge
    params: {to_ros: /clock /ego/vel, from_ros: "", wait_for_master: 30}

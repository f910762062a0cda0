# Laid out like the CAT Vehicle's neighborhood world: three houses, three
# jersey barriers and asphalt patches. The road along the x axis (|y| < 4 m)
# is clear, so a car driven straight from the origin passes the houses.
name: neighborhood
ground: {size: 400, friction: 1.0}
objects:
  # houses: 10 m x 8 m, 6 m high
  - {name: house_1, box: [10, 8, 6], at: [20, 16, 3], yaw: 0.0, friction: 0.6}
  - {name: house_2, box: [10, 8, 6], at: [48, -17, 3], yaw: 0.3, friction: 0.6}
  - {name: house_3, box: [12, 9, 6], at: [80, 18, 3], yaw: -0.2, friction: 0.6}
  # jersey barriers: 3 m long, 0.6 m wide, 0.81 m high (a trapezoid, approximated by its mesh)
  - name: barrier_1
    at: [110, 6, 0]
    yaw: 1.5708
    friction: 0.7
    mesh:
      vertices: [[-1.5, -0.3, 0], [1.5, -0.3, 0], [1.5, 0.3, 0], [-1.5, 0.3, 0],
                 [-1.5, -0.08, 0.81], [1.5, -0.08, 0.81], [1.5, 0.08, 0.81], [-1.5, 0.08, 0.81]]
      triangles: [[0, 1, 5], [0, 5, 4], [1, 2, 6], [1, 6, 5], [2, 3, 7], [2, 7, 6], [3, 0, 4], [3, 4, 7],
                  [4, 5, 6], [4, 6, 7], [0, 2, 1], [0, 3, 2]]
  - {name: barrier_2, box: [3.0, 0.6, 0.81], at: [113.5, 6, 0.405], friction: 0.7}
  - {name: barrier_3, box: [3.0, 0.6, 0.81], at: [117, 6, 0.405], friction: 0.7}
  # asphalt: drawn on the ground, no collision
  - {name: asphalt_road, patch: [240, 8], at: [60, 0, 0]}
  - {name: asphalt_drive_1, patch: [6, 12], at: [20, 8, 0]}
  - {name: asphalt_drive_2, patch: [6, 12], at: [80, 9, 0]}
  - {name: cistern, cylinder: [1.5, 3.0], at: [60, 12, 1.5]}

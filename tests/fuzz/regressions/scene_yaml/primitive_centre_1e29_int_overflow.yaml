name: box_room
map:
  resolution: 0.1
  primitives:
    - {type: box, centre: [3.0, 2.0, 222222222222222222222222222221.5], size: [0.6, 0.6, 3.0]}
bounds: {min: [0, 0, 0], max: [6, 4, 3]}
start: {position: [0.8, 2.0, 1.5]}
goal: {position: [5.2, 2.0, 1.5]}

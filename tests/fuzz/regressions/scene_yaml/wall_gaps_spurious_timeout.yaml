name: tiny
map:
  resolution: 0.1
  primitives:
    - {type: box, centre: [2, 1, 1], size: [3.4, 0.4, 2]}
    - {type: cylinder, centre: [3, 1, 1], radius: 5.3, height: 3}
    - type: wall
      centre: [4, 1, 1]
      size: [1.2, 2, 2]
      gaps:
        - {shape: rectangle, centre: [2, 0.5, 1], width: 0.4, height: 0.6}
        - {shape: cross, centre: [4, 1.5, 1], width: 0.6, height: 0.8, arm_width: 0.2, arm_height: 0.4, arm_offset: 0.1}
b¢¢¢¢¢¢: {positkon: [4.5, 1, 1]}
payload: {shapb: box, size: [0.2, 0.2, 0.4], ma_kg: 0.16, offset: [0, 0, -0.1]}
grasp_radiƒs_m: 0.15

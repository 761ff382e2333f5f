fleetsim_world: 1
name: lab
description: 'Lab, 12 x 10 m: two rows of benches, cabinets and shelves against the walls, a robot arm
  base, carts, instruments and crates.'
walls:
- points:
  - [0.0, 0.0]
  - [12.0, 0.0]
  - [12.0, 10.0]
  - [0.0, 10.0]
  thickness: 0.2
  closed: true
  height_m: 2.0
  name: outer
obstacles:
- type: box
  center: [3.0, 3.4]
  size: [2.4, 0.8]
  yaw: 0.0
  kind: table
  height_m: 0.9
- type: box
  center: [6.8, 3.4]
  size: [2.4, 0.8]
  yaw: 0.0
  kind: table
  height_m: 0.9
- type: box
  center: [3.0, 6.4]
  size: [2.4, 0.8]
  yaw: 0.0
  kind: table
  height_m: 0.9
- type: box
  center: [6.8, 6.4]
  size: [2.4, 0.8]
  yaw: 0.0
  kind: table
  height_m: 0.9
- type: box
  center: [11.52, 7.6]
  size: [0.7, 1.6]
  yaw: 0.0
  kind: cabinet
  height_m: 1.9
- type: box
  center: [1.6, 9.62]
  size: [3.0, 0.5]
  yaw: 0.0
  kind: cabinet
  height_m: 1.9
- type: box
  center: [7.0, 9.62]
  size: [2.0, 0.5]
  yaw: 0.0
  kind: cabinet
  height_m: 1.9
- type: box
  center: [0.38, 5.0]
  size: [0.5, 2.0]
  yaw: 0.0
  kind: shelf
  height_m: 1.9
- type: box
  center: [9.2, 0.53]
  size: [2.0, 0.8]
  yaw: 0.0
  kind: table
  height_m: 0.9
- type: box
  center: [4.6, 0.38]
  size: [1.0, 0.5]
  yaw: 0.0
  kind: cabinet
  height_m: 1.9
- type: box
  center: [10.0, 4.2]
  size: [0.7, 0.7]
  yaw: 0.0
  kind: machine
  height_m: 1.2
- type: box
  center: [9.452, 2.278]
  size: [0.629, 0.364]
  yaw: -1.584
  kind: box
  height_m: 0.8
- type: box
  center: [2.076, 1.411]
  size: [0.366, 0.469]
  yaw: -1.7833
  kind: box
  height_m: 0.8
- type: box
  center: [1.399, 8.051]
  size: [0.472, 0.411]
  yaw: 0.0
  kind: box
  height_m: 0.8
- type: box
  center: [6.647, 1.516]
  size: [0.645, 0.503]
  yaw: 0.7682
  kind: box
  height_m: 0.8
- type: box
  center: [11.589, 2.352]
  size: [0.45, 0.585]
  yaw: 0.0
  kind: box
  height_m: 0.8
- type: box
  center: [9.606, 8.269]
  size: [0.476, 0.655]
  yaw: -2.6967
  kind: box
  height_m: 0.8
- type: box
  center: [9.973, 6.21]
  size: [0.387, 0.649]
  yaw: 0.0
  kind: box
  height_m: 0.8
- type: box
  center: [11.62, 4.493]
  size: [0.482, 0.527]
  yaw: 0.0
  kind: box
  height_m: 0.8
- type: box
  center: [7.549, 8.147]
  size: [0.724, 0.366]
  yaw: 0.0
  kind: box
  height_m: 0.8
- type: box
  center: [3.408, 8.045]
  size: [0.68, 0.443]
  yaw: 0.0
  kind: box
  height_m: 0.8
- type: box
  center: [11.601, 0.414]
  size: [0.554, 0.483]
  yaw: 0.0
  kind: box
  height_m: 0.8
- type: box
  center: [11.639, 9.649]
  size: [0.398, 0.488]
  yaw: 1.4877
  kind: box
  height_m: 0.8
- type: box
  center: [0.441, 2.331]
  size: [0.649, 0.568]
  yaw: 0.0
  kind: box
  height_m: 0.8
rooms:
- name: lab
  theme: lab
  region:
  - [0.4, 0.4]
  - [11.6, 0.4]
  - [11.6, 9.6]
  - [0.4, 9.6]
spawns:
- pose: [3.0, 0.8, -0.4202]
  room: lab
- pose: [3.0, 2.0, -0.1316]
  room: lab
- pose: [4.2, 2.0, -2.1379]
  room: lab
- pose: [5.4, 2.0, 1.4739]
  room: lab
- pose: [7.8, 2.0, -2.4274]
  room: lab
- pose: [9.0, 5.6, -0.6834]
  room: lab
- pose: [9.0, 6.8, 0.1052]
  room: lab
- pose: [5.4, 8.0, -0.4359]
  room: lab

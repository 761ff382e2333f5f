# fleetsim generate --theme corridor --seed 3 --out benchmarks/studies/worlds/gen_corridor_3.yaml
# A generated corridor, a theme CLS-POINTS never trained on, whose walls pin the EKF in one direction only (the eval runs of the pose-noise weights).
fleetsim_world: 1
name: gen_corridor_3
description: 'Generated corridor world: seed 3, attempt 0, 20 x 15 m, room for 4 robots.'
walls:
- points:
  - [0.0, 5.11]
  - [14.0, 5.11]
  - [14.0, 0.0]
  - [20.0, 0.0]
  - [20.0, 15.0]
  - [14.0, 15.0]
  - [14.0, 7.644]
  - [0.0, 7.644]
  thickness: 0.2
  closed: true
  height_m: 2.0
  name: outer
obstacles:
- type: box
  center: [17.494, 7.075]
  size: [1.566, 1.236]
  yaw: 0.0
  kind: machine
  height_m: 1.5
- type: polygon
  points:
  - [16.803, 4.673]
  - [16.099, 4.673]
  - [16.099, 4.063]
  - [15.666, 4.063]
  - [15.666, 3.376]
  - [17.236, 3.376]
  - [17.236, 4.063]
  - [16.803, 4.063]
  kind: machine
  height_m: 1.5
- type: polygon
  points:
  - [17.376, 10.655]
  - [16.94, 11.41]
  - [16.071, 11.41]
  - [15.635, 10.655]
  - [16.071, 9.899]
  - [16.94, 9.899]
  kind: machine
  height_m: 1.5
- type: polygon
  points:
  - [19.892, 10.092]
  - [19.892, 10.857]
  - [19.203, 10.857]
  - [19.203, 11.269]
  - [18.794, 11.269]
  - [18.794, 9.68]
  - [19.203, 9.68]
  - [19.203, 10.092]
  kind: machine
  height_m: 1.5
- type: polygon
  points:
  - [16.56, 1.769]
  - [16.56, 0.12]
  - [17.25, 0.12]
  - [17.25, 1.238]
  - [17.883, 1.238]
  - [17.883, 1.769]
  kind: machine
  height_m: 1.5
- type: box
  center: [16.264, 14.625]
  size: [0.914, 0.489]
  yaw: 0.0
  kind: cabinet
  height_m: 1.9
- type: box
  center: [19.521, 3.457]
  size: [0.376, 0.525]
  yaw: 1.4366
  kind: box
  height_m: 0.8
rooms:
- name: corridor
  theme: corridor
  region:
  - [0.4, 5.51]
  - [13.6, 5.51]
  - [13.6, 7.244]
  - [0.4, 7.244]
- name: end_room
  theme: machine_room
  region:
  - [14.4, 0.4]
  - [19.6, 0.4]
  - [19.6, 14.6]
  - [14.4, 14.6]
spawns:
- pose: [15.8, 2.1, 2.8409]
  room: end_room
- pose: [18.2, 4.5, -0.7144]
  room: end_room
- pose: [14.6, 5.7, 0.8159]
  room: end_room
- pose: [17.0, 5.7, 3.044]
  room: end_room
- pose: [18.2, 5.7, 0.211]
  room: end_room
- pose: [15.8, 6.9, -1.4365]
  room: end_room
- pose: [15.8, 9.3, 1.0891]
  room: end_room
- pose: [17.0, 9.3, 2.778]
  room: end_room
- pose: [18.2, 9.3, 1.061]
  room: end_room
- pose: [18.2, 11.7, 2.9048]
  room: end_room
- pose: [18.2, 12.9, -0.2699]
  room: end_room
- pose: [18.2, 14.1, -2.8413]
  room: end_room

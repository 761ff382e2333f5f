# fleetsim generate --theme storage --seed 7 --out benchmarks/studies/worlds/gen_storage_7.yaml
# A generated room of the storage theme, which CLS-POINTS never trained on (the detection study).
fleetsim_world: 1
name: gen_storage_7
description: 'Generated storage world: seed 7, attempt 0, 20 x 15 m, room for 4 robots.'
walls:
- points:
  - [0.0, 0.0]
  - [20.0, 0.0]
  - [20.0, 15.0]
  - [0.0, 15.0]
  thickness: 0.2
  closed: true
  height_m: 2.0
  name: outer
obstacles:
- type: box
  center: [19.592, 4.338]
  size: [0.555, 3.294]
  yaw: 0.0
  kind: shelf
  height_m: 2.0
- type: box
  center: [0.417, 1.217]
  size: [0.575, 2.1]
  yaw: 0.0
  kind: shelf
  height_m: 2.0
- type: box
  center: [6.709, 14.623]
  size: [3.094, 0.494]
  yaw: 0.0
  kind: shelf
  height_m: 2.0
- type: box
  center: [15.032, 14.57]
  size: [2.607, 0.599]
  yaw: 0.0
  kind: shelf
  height_m: 2.0
- type: box
  center: [17.205, 0.377]
  size: [2.53, 0.493]
  yaw: 0.0
  kind: shelf
  height_m: 2.0
- type: box
  center: [0.349, 10.049]
  size: [0.438, 1.524]
  yaw: 0.0
  kind: shelf
  height_m: 2.0
- type: box
  center: [19.67, 11.646]
  size: [0.401, 2.239]
  yaw: 0.0
  kind: shelf
  height_m: 2.0
- type: box
  center: [4.84, 0.427]
  size: [1.693, 0.594]
  yaw: 0.0
  kind: shelf
  height_m: 2.0
- type: box
  center: [12.871, 0.417]
  size: [2.101, 0.575]
  yaw: 0.0
  kind: shelf
  height_m: 2.0
- type: box
  center: [0.398, 5.748]
  size: [0.537, 2.681]
  yaw: 0.0
  kind: shelf
  height_m: 2.0
- type: box
  center: [8.647, 0.344]
  size: [3.121, 0.427]
  yaw: 0.0
  kind: shelf
  height_m: 2.0
- type: box
  center: [10.693, 14.633]
  size: [2.254, 0.474]
  yaw: 0.0
  kind: shelf
  height_m: 2.0
- type: box
  center: [2.449, 14.657]
  size: [1.766, 0.426]
  yaw: 0.0
  kind: shelf
  height_m: 2.0
- type: box
  center: [10.332, 9.418]
  size: [4.325, 0.785]
  yaw: 0.0
  kind: shelf
  height_m: 2.0
- type: box
  center: [16.945, 5.565]
  size: [0.9, 4.759]
  yaw: 0.0
  kind: shelf
  height_m: 2.0
- type: box
  center: [3.553, 5.269]
  size: [0.948, 3.705]
  yaw: 0.0
  kind: shelf
  height_m: 2.0
- type: box
  center: [12.349, 6.091]
  size: [2.545, 0.933]
  yaw: 0.0
  kind: shelf
  height_m: 2.0
- type: box
  center: [6.048, 8.124]
  size: [0.705, 4.011]
  yaw: 0.0
  kind: shelf
  height_m: 2.0
- type: box
  center: [13.463, 12.088]
  size: [4.534, 0.693]
  yaw: 0.0
  kind: shelf
  height_m: 2.0
- type: box
  center: [11.441, 2.774]
  size: [4.636, 0.74]
  yaw: 0.0
  kind: shelf
  height_m: 2.0
- type: box
  center: [4.416, 12.239]
  size: [3.169, 0.825]
  yaw: 0.0
  kind: shelf
  height_m: 2.0
- type: box
  center: [6.788, 4.374]
  size: [0.451, 0.403]
  yaw: 0.0
  kind: box
  height_m: 0.8
- type: box
  center: [8.768, 11.866]
  size: [0.567, 0.52]
  yaw: 0.0
  kind: box
  height_m: 0.8
- type: box
  center: [16.009, 9.681]
  size: [0.886, 0.887]
  yaw: -1.6833
  kind: box
  height_m: 0.8
- type: box
  center: [2.855, 9.193]
  size: [0.886, 0.86]
  yaw: 0.1659
  kind: box
  height_m: 0.8
- type: box
  center: [9.356, 6.76]
  size: [0.676, 0.533]
  yaw: 0.0
  kind: box
  height_m: 0.8
- type: box
  center: [6.291, 2.464]
  size: [0.979, 0.707]
  yaw: -0.3554
  kind: box
  height_m: 0.8
- type: box
  center: [17.206, 12.559]
  size: [0.521, 0.528]
  yaw: 0.0
  kind: box
  height_m: 0.8
- type: box
  center: [19.358, 7.684]
  size: [0.588, 0.818]
  yaw: -2.3568
  kind: box
  height_m: 0.8
- type: box
  center: [8.776, 4.665]
  size: [0.631, 0.526]
  yaw: 0.0
  kind: box
  height_m: 0.8
- type: box
  center: [0.364, 12.661]
  size: [0.488, 0.55]
  yaw: 0.0
  kind: box
  height_m: 0.8
rooms:
- name: storage
  theme: storage
  region:
  - [0.4, 0.4]
  - [19.6, 0.4]
  - [19.6, 14.6]
  - [0.4, 14.6]
spawns:
- pose: [1.6, 3.3, 2.5351]
  room: storage
- pose: [7.6, 3.3, 2.833]
  room: storage
- pose: [13.6, 4.5, 2.856]
  room: storage
- pose: [14.8, 4.5, 0.7902]
  room: storage
- pose: [1.6, 5.7, 0.7228]
  room: storage
- pose: [7.6, 6.9, 3.1187]
  room: storage
- pose: [4.0, 9.3, -0.5405]
  room: storage
- pose: [11.2, 10.5, 1.7338]
  room: storage
- pose: [13.6, 10.5, -2.6385]
  room: storage
- pose: [18.4, 10.5, -1.6435]
  room: storage
- pose: [4.0, 14.1, 0.0239]
  room: storage
- pose: [12.4, 14.1, 1.4842]
  room: storage

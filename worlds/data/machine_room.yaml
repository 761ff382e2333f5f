fleetsim_world: 1
name: machine_room
description: 'Machine room (thesis sec. 6.3, MR), 18 x 14 m: nine machines (boxes, convex and non-convex
  polygons), four columns, cabinets and loose boxes.'
walls:
- points:
  - [0.0, 0.0]
  - [18.0, 0.0]
  - [18.0, 14.0]
  - [0.0, 14.0]
  thickness: 0.2
  closed: true
  height_m: 2.0
  name: outer
obstacles:
- type: polygon
  points:
  - [1.2, 1.2]
  - [4.4, 1.2]
  - [4.4, 2.19]
  - [2.48, 2.19]
  - [2.48, 3.4]
  - [1.2, 3.4]
  kind: machine
  height_m: 1.5
  name: lathe_1
- type: box
  center: [9.0, 1.6]
  size: [4.4, 0.7]
  yaw: 0.0
  kind: conveyor
  height_m: 1.5
  name: conveyor_1
- type: polygon
  points:
  - [16.1, 1.2]
  - [16.1, 4.0]
  - [13.9, 4.0]
  - [13.9, 2.8]
  - [15.0, 2.8]
  - [15.0, 2.4]
  - [13.9, 2.4]
  - [13.9, 1.2]
  kind: machine
  height_m: 1.5
  name: press_1
- type: polygon
  points:
  - [1.7, 7.0]
  - [2.155, 6.2]
  - [3.845, 6.2]
  - [4.3, 7.0]
  - [3.845, 7.8]
  - [2.155, 7.8]
  kind: machine
  height_m: 1.5
  name: mill_1
- type: polygon
  points:
  - [9.6, 8.0]
  - [8.4, 8.0]
  - [8.4, 6.9]
  - [7.5, 6.9]
  - [7.5, 6.0]
  - [10.5, 6.0]
  - [10.5, 6.9]
  - [9.6, 6.9]
  kind: machine
  height_m: 1.5
  name: assembly_1
- type: box
  center: [15.2, 7.0]
  size: [2.4, 1.6]
  yaw: 0.0
  kind: machine
  height_m: 1.5
  name: cnc_1
- type: polygon
  points:
  - [1.87, 10.7]
  - [4.13, 10.7]
  - [4.4, 10.97]
  - [4.4, 12.23]
  - [4.13, 12.5]
  - [1.87, 12.5]
  - [1.6, 12.23]
  - [1.6, 10.97]
  kind: machine
  height_m: 1.5
  name: welder_1
- type: polygon
  points:
  - [10.5, 12.6]
  - [7.5, 12.6]
  - [7.5, 11.6]
  - [9.15, 11.6]
  - [9.15, 10.6]
  - [10.5, 10.6]
  kind: machine
  height_m: 1.5
  name: lathe_2
- type: box
  center: [15.0, 11.8]
  size: [2.2, 1.6]
  yaw: 0.0
  kind: machine
  height_m: 1.5
  name: oven_1
- type: circle
  center: [6.0, 4.7]
  radius: 0.25
  kind: column
  height_m: 3.0
- type: circle
  center: [12.0, 4.7]
  radius: 0.25
  kind: column
  height_m: 3.0
- type: circle
  center: [6.0, 9.3]
  radius: 0.25
  kind: column
  height_m: 3.0
- type: circle
  center: [12.0, 9.3]
  radius: 0.25
  kind: column
  height_m: 3.0
- type: circle
  center: [12.8, 2.2]
  radius: 0.3
  kind: box
  height_m: 0.9
  name: barrel
- type: circle
  center: [5.2, 12.9]
  radius: 0.3
  kind: box
  height_m: 0.9
  name: barrel
- type: box
  center: [0.38, 4.8]
  size: [0.5, 1.2]
  yaw: 0.0
  kind: cabinet
  height_m: 1.9
- type: box
  center: [0.38, 9.4]
  size: [0.5, 1.0]
  yaw: 0.0
  kind: cabinet
  height_m: 1.9
- type: box
  center: [17.62, 9.4]
  size: [0.5, 1.2]
  yaw: 0.0
  kind: cabinet
  height_m: 1.9
- type: box
  center: [6.0, 13.62]
  size: [1.2, 0.5]
  yaw: 0.0
  kind: cabinet
  height_m: 1.9
- type: box
  center: [12.0, 13.62]
  size: [1.6, 0.5]
  yaw: 0.0
  kind: cabinet
  height_m: 1.9
- type: box
  center: [15.5, 0.38]
  size: [1.0, 0.5]
  yaw: 0.0
  kind: cabinet
  height_m: 1.9
- type: box
  center: [12.6, 7.0]
  size: [0.7, 1.6]
  yaw: 0.0
  kind: table
  height_m: 0.9
- type: box
  center: [15.701, 9.628]
  size: [0.624, 0.713]
  yaw: 0.0
  kind: box
  height_m: 0.8
- type: box
  center: [9.739, 4.074]
  size: [0.706, 0.574]
  yaw: 2.3058
  kind: box
  height_m: 0.8
- type: box
  center: [12.223, 11.102]
  size: [0.418, 0.515]
  yaw: -0.1444
  kind: box
  height_m: 0.8
- type: box
  center: [17.609, 12.34]
  size: [0.574, 0.794]
  yaw: 0.0
  kind: box
  height_m: 0.8
- type: box
  center: [6.03, 7.444]
  size: [0.403, 0.642]
  yaw: 0.0
  kind: box
  height_m: 0.8
- type: box
  center: [17.506, 3.363]
  size: [0.617, 0.685]
  yaw: 0.0
  kind: box
  height_m: 0.8
- type: box
  center: [7.678, 4.117]
  size: [0.705, 0.458]
  yaw: 0.0
  kind: box
  height_m: 0.8
- type: box
  center: [13.603, 9.072]
  size: [0.699, 0.501]
  yaw: 0.0
  kind: box
  height_m: 0.8
- type: box
  center: [3.414, 9.247]
  size: [0.765, 0.554]
  yaw: -1.855
  kind: box
  height_m: 0.8
- type: box
  center: [3.977, 4.796]
  size: [0.741, 0.554]
  yaw: 0.0
  kind: box
  height_m: 0.8
rooms:
- name: machine_room
  theme: machine_room
  region:
  - [0.4, 0.4]
  - [17.6, 0.4]
  - [17.6, 13.6]
  - [0.4, 13.6]
spawns:
- pose: [12.6, 1.0, -1.2366]
  room: machine_room
- pose: [11.4, 3.4, -0.2922]
  room: machine_room
- pose: [1.8, 9.4, -2.2994]
  room: machine_room
- pose: [7.8, 9.4, -0.6088]
  room: machine_room
- pose: [9.0, 9.4, -1.8632]
  room: machine_room
- pose: [6.6, 10.6, -1.4934]
  room: machine_room
- pose: [7.8, 10.6, 1.5731]
  room: machine_room
- pose: [6.6, 11.8, -1.3797]
  room: machine_room

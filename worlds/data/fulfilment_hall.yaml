fleetsim_world: 1
name: fulfilment_hall
description: 'Fulfilment hall, 100 x 60 m, for fleets of hundreds of robots: rows of racks (0.1 m posts,
  2.7 m bays, pallets) along 3 m aisles with cross aisles, building columns, a dock along the bottom wall
  with levellers, two conveyors and staging pallets, and twelve charging bays at its left end.'
walls:
- points:
  - [0.0, 0.0]
  - [100.0, 0.0]
  - [100.0, 60.0]
  - [0.0, 60.0]
  thickness: 0.2
  closed: true
  height_m: 2.0
  name: outer
obstacles:
- type: circle
  center: [10.0, 10.0]
  radius: 0.3
  kind: column
  height_m: 6.0
- type: circle
  center: [10.0, 35.0]
  radius: 0.3
  kind: column
  height_m: 6.0
- type: circle
  center: [30.0, 10.0]
  radius: 0.3
  kind: column
  height_m: 6.0
- type: circle
  center: [30.0, 35.0]
  radius: 0.3
  kind: column
  height_m: 6.0
- type: circle
  center: [50.0, 10.0]
  radius: 0.3
  kind: column
  height_m: 6.0
- type: circle
  center: [50.0, 35.0]
  radius: 0.3
  kind: column
  height_m: 6.0
- type: circle
  center: [70.0, 10.0]
  radius: 0.3
  kind: column
  height_m: 6.0
- type: circle
  center: [70.0, 35.0]
  radius: 0.3
  kind: column
  height_m: 6.0
- type: circle
  center: [90.0, 10.0]
  radius: 0.3
  kind: column
  height_m: 6.0
- type: circle
  center: [90.0, 35.0]
  radius: 0.3
  kind: column
  height_m: 6.0
- type: box
  center: [36.0, 0.73]
  size: [2.2, 1.2]
  yaw: 0.0
  kind: machine
  height_m: 0.4
  name: dock_leveller
- type: box
  center: [42.0, 0.73]
  size: [2.2, 1.2]
  yaw: 0.0
  kind: machine
  height_m: 0.4
  name: dock_leveller
- type: box
  center: [48.0, 0.73]
  size: [2.2, 1.2]
  yaw: 0.0
  kind: machine
  height_m: 0.4
  name: dock_leveller
- type: box
  center: [54.0, 0.73]
  size: [2.2, 1.2]
  yaw: 0.0
  kind: machine
  height_m: 0.4
  name: dock_leveller
- type: box
  center: [60.0, 0.73]
  size: [2.2, 1.2]
  yaw: 0.0
  kind: machine
  height_m: 0.4
  name: dock_leveller
- type: box
  center: [66.0, 0.73]
  size: [2.2, 1.2]
  yaw: 0.0
  kind: machine
  height_m: 0.4
  name: dock_leveller
- type: box
  center: [72.0, 0.73]
  size: [2.2, 1.2]
  yaw: 0.0
  kind: machine
  height_m: 0.4
  name: dock_leveller
- type: box
  center: [78.0, 0.73]
  size: [2.2, 1.2]
  yaw: 0.0
  kind: machine
  height_m: 0.4
  name: dock_leveller
- type: box
  center: [84.0, 0.73]
  size: [2.2, 1.2]
  yaw: 0.0
  kind: machine
  height_m: 0.4
  name: dock_leveller
- type: box
  center: [90.0, 0.73]
  size: [2.2, 1.2]
  yaw: 0.0
  kind: machine
  height_m: 0.4
  name: dock_leveller
- type: box
  center: [2.0, 0.28]
  size: [0.5, 0.3]
  yaw: 0.0
  kind: machine
  height_m: 0.5
  name: charger
- type: box
  center: [4.0, 0.28]
  size: [0.5, 0.3]
  yaw: 0.0
  kind: machine
  height_m: 0.5
  name: charger
- type: box
  center: [6.0, 0.28]
  size: [0.5, 0.3]
  yaw: 0.0
  kind: machine
  height_m: 0.5
  name: charger
- type: box
  center: [8.0, 0.28]
  size: [0.5, 0.3]
  yaw: 0.0
  kind: machine
  height_m: 0.5
  name: charger
- type: box
  center: [10.0, 0.28]
  size: [0.5, 0.3]
  yaw: 0.0
  kind: machine
  height_m: 0.5
  name: charger
- type: box
  center: [12.0, 0.28]
  size: [0.5, 0.3]
  yaw: 0.0
  kind: machine
  height_m: 0.5
  name: charger
- type: box
  center: [14.0, 0.28]
  size: [0.5, 0.3]
  yaw: 0.0
  kind: machine
  height_m: 0.5
  name: charger
- type: box
  center: [16.0, 0.28]
  size: [0.5, 0.3]
  yaw: 0.0
  kind: machine
  height_m: 0.5
  name: charger
- type: box
  center: [18.0, 0.28]
  size: [0.5, 0.3]
  yaw: 0.0
  kind: machine
  height_m: 0.5
  name: charger
- type: box
  center: [20.0, 0.28]
  size: [0.5, 0.3]
  yaw: 0.0
  kind: machine
  height_m: 0.5
  name: charger
- type: box
  center: [22.0, 0.28]
  size: [0.5, 0.3]
  yaw: 0.0
  kind: machine
  height_m: 0.5
  name: charger
- type: box
  center: [24.0, 0.28]
  size: [0.5, 0.3]
  yaw: 0.0
  kind: machine
  height_m: 0.5
  name: charger
- type: box
  center: [30.0, 5.0]
  size: [0.8, 5.0]
  yaw: 0.0
  kind: conveyor
  height_m: 0.9
  name: conveyor
- type: box
  center: [70.0, 5.0]
  size: [0.8, 5.0]
  yaw: 0.0
  kind: conveyor
  height_m: 0.9
  name: conveyor
- type: box
  center: [60.639, 5.205]
  size: [1.164, 1.116]
  yaw: 0.0
  kind: pallet
  height_m: 1.2
- type: box
  center: [46.368, 4.758]
  size: [1.177, 1.032]
  yaw: 0.0
  kind: pallet
  height_m: 1.2
- type: box
  center: [81.957, 5.826]
  size: [0.893, 0.822]
  yaw: 0.0
  kind: pallet
  height_m: 1.2
- type: box
  center: [38.454, 4.481]
  size: [0.837, 0.868]
  yaw: 0.0
  kind: pallet
  height_m: 1.2
- type: box
  center: [35.838, 4.915]
  size: [0.809, 0.923]
  yaw: 0.0
  kind: pallet
  height_m: 1.2
- type: box
  center: [97.763, 5.088]
  size: [0.924, 1.143]
  yaw: 0.0
  kind: pallet
  height_m: 1.2
- type: box
  center: [86.572, 5.199]
  size: [0.968, 0.968]
  yaw: 0.0
  kind: pallet
  height_m: 1.2
- type: box
  center: [89.469, 5.752]
  size: [1.013, 0.874]
  yaw: 0.0
  kind: pallet
  height_m: 1.2
- type: box
  center: [55.119, 4.521]
  size: [0.914, 0.835]
  yaw: 0.0
  kind: pallet
  height_m: 1.2
- type: box
  center: [42.115, 4.738]
  size: [0.999, 0.825]
  yaw: 0.0
  kind: pallet
  height_m: 1.2
- type: box
  center: [38.123, 7.443]
  size: [0.913, 0.958]
  yaw: 0.0
  kind: pallet
  height_m: 1.2
- type: box
  center: [74.181, 4.92]
  size: [1.056, 0.9]
  yaw: 0.0
  kind: pallet
  height_m: 1.2
- type: box
  center: [78.411, 5.646]
  size: [0.802, 1.069]
  yaw: 0.0
  kind: pallet
  height_m: 1.2
- type: box
  center: [92.75, 5.65]
  size: [1.115, 0.877]
  yaw: 0.0
  kind: pallet
  height_m: 1.2
- type: box
  center: [64.473, 4.901]
  size: [0.912, 1.061]
  yaw: 0.0
  kind: pallet
  height_m: 1.2
- type: box
  center: [49.359, 4.911]
  size: [1.056, 1.147]
  yaw: 0.0
  kind: pallet
  height_m: 1.2
- type: box
  center: [52.449, 5.643]
  size: [1.088, 1.13]
  yaw: 0.0
  kind: pallet
  height_m: 1.2
- type: box
  center: [42.694, 7.435]
  size: [0.818, 0.972]
  yaw: 0.0
  kind: pallet
  height_m: 1.2
- type: box
  center: [67.472, 5.3]
  size: [0.918, 0.965]
  yaw: 0.0
  kind: pallet
  height_m: 1.2
- type: box
  center: [57.582, 4.554]
  size: [0.857, 1.023]
  yaw: 0.0
  kind: pallet
  height_m: 1.2
- type: box
  center: [57.814, 7.436]
  size: [0.885, 1.047]
  yaw: 0.0
  kind: pallet
  height_m: 1.2
- type: box
  center: [73.415, 7.525]
  size: [1.145, 0.839]
  yaw: 0.0
  kind: pallet
  height_m: 1.2
- type: box
  center: [93.641, 3.117]
  size: [0.894, 1.075]
  yaw: 0.0
  kind: pallet
  height_m: 1.2
- type: box
  center: [3.55, 59.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [6.18, 59.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [8.81, 59.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [11.44, 59.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [14.07, 59.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [16.7, 59.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [19.33, 59.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [3.55, 58.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [6.18, 58.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [8.81, 58.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [11.44, 58.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [14.07, 58.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [16.7, 58.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [19.33, 58.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [4.865, 59.32]
  size: [2.374, 0.814]
  yaw: 0.0
  kind: pallet
  height_m: 0.618
- type: box
  center: [7.495, 59.32]
  size: [2.335, 0.764]
  yaw: 0.0
  kind: pallet
  height_m: 0.461
- type: box
  center: [10.125, 59.32]
  size: [2.347, 0.78]
  yaw: 0.0
  kind: pallet
  height_m: 0.471
- type: box
  center: [12.755, 59.32]
  size: [2.34, 0.765]
  yaw: 0.0
  kind: pallet
  height_m: 0.738
- type: box
  center: [15.385, 59.32]
  size: [2.413, 0.784]
  yaw: 0.0
  kind: pallet
  height_m: 0.679
- type: box
  center: [18.015, 59.32]
  size: [2.383, 0.805]
  yaw: 0.0
  kind: pallet
  height_m: 0.694
- type: box
  center: [22.83, 59.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [25.46, 59.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [28.09, 59.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [30.72, 59.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [33.35, 59.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [35.98, 59.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [38.61, 59.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [22.83, 58.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [25.46, 58.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [28.09, 58.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [30.72, 58.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [33.35, 58.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [35.98, 58.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [38.61, 58.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [24.145, 59.32]
  size: [2.374, 0.774]
  yaw: 0.0
  kind: pallet
  height_m: 0.54
- type: box
  center: [26.775, 59.32]
  size: [2.399, 0.792]
  yaw: 0.0
  kind: pallet
  height_m: 0.429
- type: box
  center: [32.035, 59.32]
  size: [2.332, 0.81]
  yaw: 0.0
  kind: pallet
  height_m: 0.924
- type: box
  center: [34.665, 59.32]
  size: [2.357, 0.79]
  yaw: 0.0
  kind: pallet
  height_m: 0.222
- type: box
  center: [42.11, 59.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [44.74, 59.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [47.37, 59.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [50.0, 59.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [52.63, 59.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [55.26, 59.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [57.89, 59.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [42.11, 58.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [44.74, 58.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [47.37, 58.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [50.0, 58.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [52.63, 58.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [55.26, 58.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [57.89, 58.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [43.425, 59.32]
  size: [2.395, 0.755]
  yaw: 0.0
  kind: pallet
  height_m: 0.581
- type: box
  center: [46.055, 59.32]
  size: [2.349, 0.791]
  yaw: 0.0
  kind: pallet
  height_m: 0.923
- type: box
  center: [48.685, 59.32]
  size: [2.379, 0.751]
  yaw: 0.0
  kind: pallet
  height_m: 1.303
- type: box
  center: [51.315, 59.32]
  size: [2.404, 0.801]
  yaw: 0.0
  kind: pallet
  height_m: 1.275
- type: box
  center: [53.945, 59.32]
  size: [2.381, 0.793]
  yaw: 0.0
  kind: pallet
  height_m: 1.268
- type: box
  center: [56.575, 59.32]
  size: [2.367, 0.808]
  yaw: 0.0
  kind: pallet
  height_m: 0.575
- type: box
  center: [61.39, 59.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [64.02, 59.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [66.65, 59.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [69.28, 59.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [71.91, 59.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [74.54, 59.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [77.17, 59.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [61.39, 58.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [64.02, 58.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [66.65, 58.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [69.28, 58.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [71.91, 58.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [74.54, 58.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [77.17, 58.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [70.595, 59.32]
  size: [2.345, 0.805]
  yaw: 0.0
  kind: pallet
  height_m: 1.168
- type: box
  center: [73.225, 59.32]
  size: [2.355, 0.765]
  yaw: 0.0
  kind: pallet
  height_m: 0.455
- type: box
  center: [75.855, 59.32]
  size: [2.348, 0.809]
  yaw: 0.0
  kind: pallet
  height_m: 0.304
- type: box
  center: [80.67, 59.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [83.3, 59.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [85.93, 59.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [88.56, 59.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [91.19, 59.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [93.82, 59.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [96.45, 59.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [80.67, 58.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [83.3, 58.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [85.93, 58.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [88.56, 58.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [91.19, 58.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [93.82, 58.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [96.45, 58.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [81.985, 59.32]
  size: [2.387, 0.804]
  yaw: 0.0
  kind: pallet
  height_m: 0.741
- type: box
  center: [84.615, 59.32]
  size: [2.383, 0.775]
  yaw: 0.0
  kind: pallet
  height_m: 1.11
- type: box
  center: [89.875, 59.32]
  size: [2.377, 0.809]
  yaw: 0.0
  kind: pallet
  height_m: 1.125
- type: box
  center: [95.135, 59.32]
  size: [2.411, 0.779]
  yaw: 0.0
  kind: pallet
  height_m: 1.367
- type: box
  center: [3.55, 55.72]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [6.18, 55.72]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [8.81, 55.72]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [11.44, 55.72]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [14.07, 55.72]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [16.7, 55.72]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [19.33, 55.72]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [3.55, 54.67]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [6.18, 54.67]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [8.81, 54.67]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [11.44, 54.67]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [14.07, 54.67]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [16.7, 54.67]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [19.33, 54.67]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [3.55, 53.62]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [6.18, 53.62]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [8.81, 53.62]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [11.44, 53.62]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [14.07, 53.62]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [16.7, 53.62]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [19.33, 53.62]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [4.865, 55.195]
  size: [2.41, 0.815]
  yaw: 0.0
  kind: pallet
  height_m: 0.79
- type: box
  center: [7.495, 55.195]
  size: [2.425, 0.828]
  yaw: 0.0
  kind: pallet
  height_m: 1.348
- type: box
  center: [12.755, 55.195]
  size: [2.33, 0.844]
  yaw: 0.0
  kind: pallet
  height_m: 1.354
- type: box
  center: [15.385, 55.195]
  size: [2.345, 0.849]
  yaw: 0.0
  kind: pallet
  height_m: 0.888
- type: box
  center: [18.015, 55.195]
  size: [2.392, 0.826]
  yaw: 0.0
  kind: pallet
  height_m: 1.115
- type: box
  center: [7.495, 54.145]
  size: [2.386, 0.842]
  yaw: 0.0
  kind: pallet
  height_m: 0.478
- type: box
  center: [12.755, 54.145]
  size: [2.364, 0.86]
  yaw: 0.0
  kind: pallet
  height_m: 1.175
- type: box
  center: [18.015, 54.145]
  size: [2.389, 0.824]
  yaw: 0.0
  kind: pallet
  height_m: 1.189
- type: box
  center: [22.83, 55.72]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [25.46, 55.72]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [28.09, 55.72]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [30.72, 55.72]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [33.35, 55.72]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [35.98, 55.72]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [38.61, 55.72]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [22.83, 54.67]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [25.46, 54.67]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [28.09, 54.67]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [30.72, 54.67]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [33.35, 54.67]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [35.98, 54.67]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [38.61, 54.67]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [22.83, 53.62]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [25.46, 53.62]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [28.09, 53.62]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [30.72, 53.62]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [33.35, 53.62]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [35.98, 53.62]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [38.61, 53.62]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [26.775, 55.195]
  size: [2.367, 0.806]
  yaw: 0.0
  kind: pallet
  height_m: 0.919
- type: box
  center: [29.405, 55.195]
  size: [2.359, 0.864]
  yaw: 0.0
  kind: pallet
  height_m: 0.218
- type: box
  center: [34.665, 55.195]
  size: [2.331, 0.822]
  yaw: 0.0
  kind: pallet
  height_m: 1.05
- type: box
  center: [37.295, 55.195]
  size: [2.365, 0.822]
  yaw: 0.0
  kind: pallet
  height_m: 0.698
- type: box
  center: [29.405, 54.145]
  size: [2.403, 0.851]
  yaw: 0.0
  kind: pallet
  height_m: 0.637
- type: box
  center: [37.295, 54.145]
  size: [2.418, 0.847]
  yaw: 0.0
  kind: pallet
  height_m: 0.597
- type: box
  center: [42.11, 55.72]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [44.74, 55.72]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [47.37, 55.72]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [50.0, 55.72]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [52.63, 55.72]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [55.26, 55.72]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [57.89, 55.72]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [42.11, 54.67]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [44.74, 54.67]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [47.37, 54.67]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [50.0, 54.67]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [52.63, 54.67]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [55.26, 54.67]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [57.89, 54.67]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [42.11, 53.62]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [44.74, 53.62]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [47.37, 53.62]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [50.0, 53.62]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [52.63, 53.62]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [55.26, 53.62]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [57.89, 53.62]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [43.425, 55.195]
  size: [2.423, 0.842]
  yaw: 0.0
  kind: pallet
  height_m: 0.764
- type: box
  center: [51.315, 55.195]
  size: [2.397, 0.857]
  yaw: 0.0
  kind: pallet
  height_m: 0.331
- type: box
  center: [53.945, 55.195]
  size: [2.354, 0.861]
  yaw: 0.0
  kind: pallet
  height_m: 0.806
- type: box
  center: [56.575, 55.195]
  size: [2.381, 0.868]
  yaw: 0.0
  kind: pallet
  height_m: 1.199
- type: box
  center: [43.425, 54.145]
  size: [2.345, 0.831]
  yaw: 0.0
  kind: pallet
  height_m: 1.044
- type: box
  center: [48.685, 54.145]
  size: [2.394, 0.845]
  yaw: 0.0
  kind: pallet
  height_m: 0.593
- type: box
  center: [53.945, 54.145]
  size: [2.389, 0.855]
  yaw: 0.0
  kind: pallet
  height_m: 0.967
- type: box
  center: [61.39, 55.72]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [64.02, 55.72]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [66.65, 55.72]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [69.28, 55.72]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [71.91, 55.72]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [74.54, 55.72]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [77.17, 55.72]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [61.39, 54.67]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [64.02, 54.67]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [66.65, 54.67]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [69.28, 54.67]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [71.91, 54.67]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [74.54, 54.67]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [77.17, 54.67]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [61.39, 53.62]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [64.02, 53.62]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [66.65, 53.62]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [69.28, 53.62]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [71.91, 53.62]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [74.54, 53.62]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [77.17, 53.62]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [62.705, 55.195]
  size: [2.386, 0.863]
  yaw: 0.0
  kind: pallet
  height_m: 0.646
- type: box
  center: [70.595, 55.195]
  size: [2.363, 0.863]
  yaw: 0.0
  kind: pallet
  height_m: 1.377
- type: box
  center: [62.705, 54.145]
  size: [2.365, 0.839]
  yaw: 0.0
  kind: pallet
  height_m: 1.278
- type: box
  center: [65.335, 54.145]
  size: [2.372, 0.833]
  yaw: 0.0
  kind: pallet
  height_m: 0.451
- type: box
  center: [67.965, 54.145]
  size: [2.428, 0.846]
  yaw: 0.0
  kind: pallet
  height_m: 0.314
- type: box
  center: [70.595, 54.145]
  size: [2.355, 0.812]
  yaw: 0.0
  kind: pallet
  height_m: 0.449
- type: box
  center: [73.225, 54.145]
  size: [2.406, 0.837]
  yaw: 0.0
  kind: pallet
  height_m: 0.243
- type: box
  center: [80.67, 55.72]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [83.3, 55.72]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [85.93, 55.72]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [88.56, 55.72]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [91.19, 55.72]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [93.82, 55.72]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [96.45, 55.72]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [80.67, 54.67]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [83.3, 54.67]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [85.93, 54.67]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [88.56, 54.67]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [91.19, 54.67]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [93.82, 54.67]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [96.45, 54.67]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [80.67, 53.62]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [83.3, 53.62]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [85.93, 53.62]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [88.56, 53.62]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [91.19, 53.62]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [93.82, 53.62]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [96.45, 53.62]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [84.615, 55.195]
  size: [2.33, 0.843]
  yaw: 0.0
  kind: pallet
  height_m: 1.267
- type: box
  center: [87.245, 55.195]
  size: [2.424, 0.863]
  yaw: 0.0
  kind: pallet
  height_m: 0.677
- type: box
  center: [81.985, 54.145]
  size: [2.368, 0.831]
  yaw: 0.0
  kind: pallet
  height_m: 0.37
- type: box
  center: [84.615, 54.145]
  size: [2.425, 0.839]
  yaw: 0.0
  kind: pallet
  height_m: 0.826
- type: box
  center: [89.875, 54.145]
  size: [2.334, 0.834]
  yaw: 0.0
  kind: pallet
  height_m: 0.935
- type: box
  center: [3.55, 50.52]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [6.18, 50.52]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [8.81, 50.52]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [11.44, 50.52]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [14.07, 50.52]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [16.7, 50.52]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [19.33, 50.52]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [3.55, 49.47]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [6.18, 49.47]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [8.81, 49.47]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [11.44, 49.47]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [14.07, 49.47]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [16.7, 49.47]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [19.33, 49.47]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [3.55, 48.42]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [6.18, 48.42]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [8.81, 48.42]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [11.44, 48.42]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [14.07, 48.42]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [16.7, 48.42]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [19.33, 48.42]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [4.865, 49.995]
  size: [2.403, 0.836]
  yaw: 0.0
  kind: pallet
  height_m: 0.635
- type: box
  center: [10.125, 49.995]
  size: [2.367, 0.849]
  yaw: 0.0
  kind: pallet
  height_m: 0.906
- type: box
  center: [12.755, 49.995]
  size: [2.415, 0.834]
  yaw: 0.0
  kind: pallet
  height_m: 1.271
- type: box
  center: [15.385, 49.995]
  size: [2.337, 0.856]
  yaw: 0.0
  kind: pallet
  height_m: 0.647
- type: box
  center: [7.495, 48.945]
  size: [2.371, 0.811]
  yaw: 0.0
  kind: pallet
  height_m: 1.391
- type: box
  center: [18.015, 48.945]
  size: [2.386, 0.833]
  yaw: 0.0
  kind: pallet
  height_m: 1.366
- type: box
  center: [22.83, 50.52]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [25.46, 50.52]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [28.09, 50.52]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [30.72, 50.52]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [33.35, 50.52]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [35.98, 50.52]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [38.61, 50.52]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [22.83, 49.47]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [25.46, 49.47]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [28.09, 49.47]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [30.72, 49.47]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [33.35, 49.47]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [35.98, 49.47]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [38.61, 49.47]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [22.83, 48.42]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [25.46, 48.42]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [28.09, 48.42]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [30.72, 48.42]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [33.35, 48.42]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [35.98, 48.42]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [38.61, 48.42]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [24.145, 49.995]
  size: [2.355, 0.815]
  yaw: 0.0
  kind: pallet
  height_m: 1.123
- type: box
  center: [26.775, 49.995]
  size: [2.411, 0.86]
  yaw: 0.0
  kind: pallet
  height_m: 0.885
- type: box
  center: [29.405, 49.995]
  size: [2.334, 0.835]
  yaw: 0.0
  kind: pallet
  height_m: 1.117
- type: box
  center: [37.295, 49.995]
  size: [2.344, 0.806]
  yaw: 0.0
  kind: pallet
  height_m: 0.473
- type: box
  center: [24.145, 48.945]
  size: [2.364, 0.853]
  yaw: 0.0
  kind: pallet
  height_m: 0.529
- type: box
  center: [26.775, 48.945]
  size: [2.424, 0.842]
  yaw: 0.0
  kind: pallet
  height_m: 0.375
- type: box
  center: [29.405, 48.945]
  size: [2.387, 0.809]
  yaw: 0.0
  kind: pallet
  height_m: 0.784
- type: box
  center: [34.665, 48.945]
  size: [2.374, 0.82]
  yaw: 0.0
  kind: pallet
  height_m: 0.432
- type: box
  center: [37.295, 48.945]
  size: [2.382, 0.841]
  yaw: 0.0
  kind: pallet
  height_m: 0.501
- type: box
  center: [42.11, 50.52]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [44.74, 50.52]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [47.37, 50.52]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [50.0, 50.52]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [52.63, 50.52]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [55.26, 50.52]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [57.89, 50.52]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [42.11, 49.47]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [44.74, 49.47]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [47.37, 49.47]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [50.0, 49.47]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [52.63, 49.47]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [55.26, 49.47]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [57.89, 49.47]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [42.11, 48.42]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [44.74, 48.42]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [47.37, 48.42]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [50.0, 48.42]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [52.63, 48.42]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [55.26, 48.42]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [57.89, 48.42]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [46.055, 49.995]
  size: [2.331, 0.866]
  yaw: 0.0
  kind: pallet
  height_m: 1.204
- type: box
  center: [56.575, 49.995]
  size: [2.401, 0.864]
  yaw: 0.0
  kind: pallet
  height_m: 1.268
- type: box
  center: [46.055, 48.945]
  size: [2.408, 0.801]
  yaw: 0.0
  kind: pallet
  height_m: 0.456
- type: box
  center: [48.685, 48.945]
  size: [2.36, 0.869]
  yaw: 0.0
  kind: pallet
  height_m: 1.192
- type: box
  center: [51.315, 48.945]
  size: [2.4, 0.836]
  yaw: 0.0
  kind: pallet
  height_m: 1.236
- type: box
  center: [53.945, 48.945]
  size: [2.423, 0.812]
  yaw: 0.0
  kind: pallet
  height_m: 1.266
- type: box
  center: [56.575, 48.945]
  size: [2.423, 0.808]
  yaw: 0.0
  kind: pallet
  height_m: 0.237
- type: box
  center: [61.39, 50.52]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [64.02, 50.52]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [66.65, 50.52]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [69.28, 50.52]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [71.91, 50.52]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [74.54, 50.52]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [77.17, 50.52]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [61.39, 49.47]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [64.02, 49.47]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [66.65, 49.47]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [69.28, 49.47]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [71.91, 49.47]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [74.54, 49.47]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [77.17, 49.47]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [61.39, 48.42]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [64.02, 48.42]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [66.65, 48.42]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [69.28, 48.42]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [71.91, 48.42]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [74.54, 48.42]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [77.17, 48.42]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [62.705, 49.995]
  size: [2.41, 0.845]
  yaw: 0.0
  kind: pallet
  height_m: 1.397
- type: box
  center: [65.335, 49.995]
  size: [2.386, 0.867]
  yaw: 0.0
  kind: pallet
  height_m: 0.712
- type: box
  center: [65.335, 48.945]
  size: [2.378, 0.868]
  yaw: 0.0
  kind: pallet
  height_m: 0.382
- type: box
  center: [67.965, 48.945]
  size: [2.34, 0.865]
  yaw: 0.0
  kind: pallet
  height_m: 0.786
- type: box
  center: [70.595, 48.945]
  size: [2.378, 0.817]
  yaw: 0.0
  kind: pallet
  height_m: 1.032
- type: box
  center: [73.225, 48.945]
  size: [2.391, 0.806]
  yaw: 0.0
  kind: pallet
  height_m: 1.08
- type: box
  center: [75.855, 48.945]
  size: [2.363, 0.836]
  yaw: 0.0
  kind: pallet
  height_m: 0.52
- type: box
  center: [80.67, 50.52]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [83.3, 50.52]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [85.93, 50.52]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [88.56, 50.52]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [91.19, 50.52]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [93.82, 50.52]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [96.45, 50.52]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [80.67, 49.47]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [83.3, 49.47]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [85.93, 49.47]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [88.56, 49.47]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [91.19, 49.47]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [93.82, 49.47]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [96.45, 49.47]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [80.67, 48.42]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [83.3, 48.42]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [85.93, 48.42]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [88.56, 48.42]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [91.19, 48.42]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [93.82, 48.42]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [96.45, 48.42]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [81.985, 49.995]
  size: [2.363, 0.814]
  yaw: 0.0
  kind: pallet
  height_m: 1.312
- type: box
  center: [84.615, 49.995]
  size: [2.4, 0.81]
  yaw: 0.0
  kind: pallet
  height_m: 0.826
- type: box
  center: [87.245, 49.995]
  size: [2.408, 0.842]
  yaw: 0.0
  kind: pallet
  height_m: 1.233
- type: box
  center: [92.505, 49.995]
  size: [2.42, 0.83]
  yaw: 0.0
  kind: pallet
  height_m: 0.467
- type: box
  center: [95.135, 49.995]
  size: [2.41, 0.802]
  yaw: 0.0
  kind: pallet
  height_m: 0.35
- type: box
  center: [81.985, 48.945]
  size: [2.408, 0.851]
  yaw: 0.0
  kind: pallet
  height_m: 1.369
- type: box
  center: [84.615, 48.945]
  size: [2.374, 0.839]
  yaw: 0.0
  kind: pallet
  height_m: 1.285
- type: box
  center: [95.135, 48.945]
  size: [2.401, 0.821]
  yaw: 0.0
  kind: pallet
  height_m: 0.568
- type: box
  center: [3.55, 45.32]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [6.18, 45.32]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [8.81, 45.32]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [11.44, 45.32]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [14.07, 45.32]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [16.7, 45.32]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [19.33, 45.32]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [3.55, 44.27]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [6.18, 44.27]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [8.81, 44.27]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [11.44, 44.27]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [14.07, 44.27]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [16.7, 44.27]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [19.33, 44.27]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [3.55, 43.22]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [6.18, 43.22]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [8.81, 43.22]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [11.44, 43.22]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [14.07, 43.22]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [16.7, 43.22]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [19.33, 43.22]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [10.125, 44.795]
  size: [2.34, 0.853]
  yaw: 0.0
  kind: pallet
  height_m: 0.598
- type: box
  center: [12.755, 44.795]
  size: [2.425, 0.853]
  yaw: 0.0
  kind: pallet
  height_m: 1.053
- type: box
  center: [15.385, 44.795]
  size: [2.341, 0.814]
  yaw: 0.0
  kind: pallet
  height_m: 0.905
- type: box
  center: [18.015, 44.795]
  size: [2.34, 0.857]
  yaw: 0.0
  kind: pallet
  height_m: 0.886
- type: box
  center: [4.865, 43.745]
  size: [2.366, 0.856]
  yaw: 0.0
  kind: pallet
  height_m: 0.395
- type: box
  center: [10.125, 43.745]
  size: [2.371, 0.807]
  yaw: 0.0
  kind: pallet
  height_m: 1.388
- type: box
  center: [15.385, 43.745]
  size: [2.337, 0.82]
  yaw: 0.0
  kind: pallet
  height_m: 1.115
- type: box
  center: [18.015, 43.745]
  size: [2.427, 0.864]
  yaw: 0.0
  kind: pallet
  height_m: 0.538
- type: box
  center: [22.83, 45.32]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [25.46, 45.32]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [28.09, 45.32]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [30.72, 45.32]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [33.35, 45.32]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [35.98, 45.32]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [38.61, 45.32]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [22.83, 44.27]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [25.46, 44.27]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [28.09, 44.27]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [30.72, 44.27]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [33.35, 44.27]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [35.98, 44.27]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [38.61, 44.27]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [22.83, 43.22]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [25.46, 43.22]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [28.09, 43.22]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [30.72, 43.22]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [33.35, 43.22]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [35.98, 43.22]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [38.61, 43.22]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [24.145, 44.795]
  size: [2.332, 0.86]
  yaw: 0.0
  kind: pallet
  height_m: 0.34
- type: box
  center: [29.405, 44.795]
  size: [2.384, 0.808]
  yaw: 0.0
  kind: pallet
  height_m: 0.704
- type: box
  center: [34.665, 44.795]
  size: [2.331, 0.821]
  yaw: 0.0
  kind: pallet
  height_m: 0.573
- type: box
  center: [37.295, 44.795]
  size: [2.392, 0.847]
  yaw: 0.0
  kind: pallet
  height_m: 0.685
- type: box
  center: [26.775, 43.745]
  size: [2.422, 0.833]
  yaw: 0.0
  kind: pallet
  height_m: 1.353
- type: box
  center: [29.405, 43.745]
  size: [2.35, 0.846]
  yaw: 0.0
  kind: pallet
  height_m: 0.586
- type: box
  center: [32.035, 43.745]
  size: [2.39, 0.848]
  yaw: 0.0
  kind: pallet
  height_m: 1.393
- type: box
  center: [34.665, 43.745]
  size: [2.391, 0.814]
  yaw: 0.0
  kind: pallet
  height_m: 1.095
- type: box
  center: [42.11, 45.32]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [44.74, 45.32]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [47.37, 45.32]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [50.0, 45.32]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [52.63, 45.32]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [55.26, 45.32]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [57.89, 45.32]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [42.11, 44.27]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [44.74, 44.27]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [47.37, 44.27]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [50.0, 44.27]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [52.63, 44.27]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [55.26, 44.27]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [57.89, 44.27]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [42.11, 43.22]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [44.74, 43.22]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [47.37, 43.22]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [50.0, 43.22]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [52.63, 43.22]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [55.26, 43.22]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [57.89, 43.22]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [43.425, 44.795]
  size: [2.409, 0.83]
  yaw: 0.0
  kind: pallet
  height_m: 1.194
- type: box
  center: [51.315, 44.795]
  size: [2.418, 0.817]
  yaw: 0.0
  kind: pallet
  height_m: 0.94
- type: box
  center: [53.945, 44.795]
  size: [2.404, 0.831]
  yaw: 0.0
  kind: pallet
  height_m: 1.133
- type: box
  center: [48.685, 43.745]
  size: [2.332, 0.854]
  yaw: 0.0
  kind: pallet
  height_m: 1.157
- type: box
  center: [51.315, 43.745]
  size: [2.405, 0.848]
  yaw: 0.0
  kind: pallet
  height_m: 0.792
- type: box
  center: [56.575, 43.745]
  size: [2.421, 0.819]
  yaw: 0.0
  kind: pallet
  height_m: 0.98
- type: box
  center: [61.39, 45.32]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [64.02, 45.32]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [66.65, 45.32]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [69.28, 45.32]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [71.91, 45.32]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [74.54, 45.32]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [77.17, 45.32]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [61.39, 44.27]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [64.02, 44.27]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [66.65, 44.27]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [69.28, 44.27]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [71.91, 44.27]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [74.54, 44.27]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [77.17, 44.27]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [61.39, 43.22]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [64.02, 43.22]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [66.65, 43.22]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [69.28, 43.22]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [71.91, 43.22]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [74.54, 43.22]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [77.17, 43.22]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [62.705, 44.795]
  size: [2.354, 0.827]
  yaw: 0.0
  kind: pallet
  height_m: 0.785
- type: box
  center: [65.335, 44.795]
  size: [2.369, 0.812]
  yaw: 0.0
  kind: pallet
  height_m: 0.397
- type: box
  center: [70.595, 44.795]
  size: [2.391, 0.836]
  yaw: 0.0
  kind: pallet
  height_m: 0.361
- type: box
  center: [62.705, 43.745]
  size: [2.376, 0.83]
  yaw: 0.0
  kind: pallet
  height_m: 1.364
- type: box
  center: [65.335, 43.745]
  size: [2.397, 0.802]
  yaw: 0.0
  kind: pallet
  height_m: 0.473
- type: box
  center: [67.965, 43.745]
  size: [2.383, 0.86]
  yaw: 0.0
  kind: pallet
  height_m: 0.843
- type: box
  center: [75.855, 43.745]
  size: [2.41, 0.865]
  yaw: 0.0
  kind: pallet
  height_m: 1.255
- type: box
  center: [80.67, 45.32]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [83.3, 45.32]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [85.93, 45.32]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [88.56, 45.32]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [91.19, 45.32]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [93.82, 45.32]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [96.45, 45.32]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [80.67, 44.27]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [83.3, 44.27]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [85.93, 44.27]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [88.56, 44.27]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [91.19, 44.27]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [93.82, 44.27]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [96.45, 44.27]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [80.67, 43.22]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [83.3, 43.22]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [85.93, 43.22]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [88.56, 43.22]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [91.19, 43.22]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [93.82, 43.22]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [96.45, 43.22]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [87.245, 44.795]
  size: [2.397, 0.825]
  yaw: 0.0
  kind: pallet
  height_m: 1.263
- type: box
  center: [92.505, 44.795]
  size: [2.343, 0.804]
  yaw: 0.0
  kind: pallet
  height_m: 0.2
- type: box
  center: [95.135, 44.795]
  size: [2.349, 0.817]
  yaw: 0.0
  kind: pallet
  height_m: 1.389
- type: box
  center: [81.985, 43.745]
  size: [2.364, 0.868]
  yaw: 0.0
  kind: pallet
  height_m: 0.365
- type: box
  center: [84.615, 43.745]
  size: [2.391, 0.856]
  yaw: 0.0
  kind: pallet
  height_m: 0.549
- type: box
  center: [87.245, 43.745]
  size: [2.353, 0.808]
  yaw: 0.0
  kind: pallet
  height_m: 0.314
- type: box
  center: [89.875, 43.745]
  size: [2.403, 0.822]
  yaw: 0.0
  kind: pallet
  height_m: 0.367
- type: box
  center: [95.135, 43.745]
  size: [2.341, 0.831]
  yaw: 0.0
  kind: pallet
  height_m: 1.261
- type: box
  center: [3.55, 40.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [6.18, 40.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [8.81, 40.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [11.44, 40.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [14.07, 40.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [16.7, 40.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [19.33, 40.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [3.55, 39.07]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [6.18, 39.07]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [8.81, 39.07]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [11.44, 39.07]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [14.07, 39.07]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [16.7, 39.07]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [19.33, 39.07]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [3.55, 38.02]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [6.18, 38.02]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [8.81, 38.02]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [11.44, 38.02]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [14.07, 38.02]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [16.7, 38.02]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [19.33, 38.02]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [4.865, 39.595]
  size: [2.424, 0.867]
  yaw: 0.0
  kind: pallet
  height_m: 1.089
- type: box
  center: [10.125, 39.595]
  size: [2.385, 0.857]
  yaw: 0.0
  kind: pallet
  height_m: 0.675
- type: box
  center: [12.755, 39.595]
  size: [2.43, 0.804]
  yaw: 0.0
  kind: pallet
  height_m: 0.363
- type: box
  center: [15.385, 39.595]
  size: [2.406, 0.848]
  yaw: 0.0
  kind: pallet
  height_m: 1.378
- type: box
  center: [4.865, 38.545]
  size: [2.384, 0.838]
  yaw: 0.0
  kind: pallet
  height_m: 0.878
- type: box
  center: [7.495, 38.545]
  size: [2.395, 0.841]
  yaw: 0.0
  kind: pallet
  height_m: 0.725
- type: box
  center: [10.125, 38.545]
  size: [2.377, 0.859]
  yaw: 0.0
  kind: pallet
  height_m: 0.926
- type: box
  center: [12.755, 38.545]
  size: [2.429, 0.804]
  yaw: 0.0
  kind: pallet
  height_m: 1.271
- type: box
  center: [15.385, 38.545]
  size: [2.403, 0.843]
  yaw: 0.0
  kind: pallet
  height_m: 0.38
- type: box
  center: [22.83, 40.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [25.46, 40.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [28.09, 40.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [30.72, 40.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [33.35, 40.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [35.98, 40.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [38.61, 40.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [22.83, 39.07]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [25.46, 39.07]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [28.09, 39.07]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [30.72, 39.07]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [33.35, 39.07]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [35.98, 39.07]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [38.61, 39.07]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [22.83, 38.02]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [25.46, 38.02]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [28.09, 38.02]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [30.72, 38.02]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [33.35, 38.02]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [35.98, 38.02]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [38.61, 38.02]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [37.295, 39.595]
  size: [2.386, 0.8]
  yaw: 0.0
  kind: pallet
  height_m: 0.967
- type: box
  center: [29.405, 38.545]
  size: [2.401, 0.867]
  yaw: 0.0
  kind: pallet
  height_m: 0.529
- type: box
  center: [32.035, 38.545]
  size: [2.331, 0.828]
  yaw: 0.0
  kind: pallet
  height_m: 1.392
- type: box
  center: [34.665, 38.545]
  size: [2.399, 0.823]
  yaw: 0.0
  kind: pallet
  height_m: 0.566
- type: box
  center: [37.295, 38.545]
  size: [2.395, 0.869]
  yaw: 0.0
  kind: pallet
  height_m: 0.245
- type: box
  center: [42.11, 40.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [44.74, 40.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [47.37, 40.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [50.0, 40.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [52.63, 40.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [55.26, 40.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [57.89, 40.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [42.11, 39.07]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [44.74, 39.07]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [47.37, 39.07]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [50.0, 39.07]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [52.63, 39.07]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [55.26, 39.07]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [57.89, 39.07]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [42.11, 38.02]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [44.74, 38.02]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [47.37, 38.02]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [50.0, 38.02]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [52.63, 38.02]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [55.26, 38.02]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [57.89, 38.02]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [51.315, 39.595]
  size: [2.409, 0.863]
  yaw: 0.0
  kind: pallet
  height_m: 1.267
- type: box
  center: [56.575, 39.595]
  size: [2.342, 0.836]
  yaw: 0.0
  kind: pallet
  height_m: 1.388
- type: box
  center: [48.685, 38.545]
  size: [2.383, 0.831]
  yaw: 0.0
  kind: pallet
  height_m: 0.335
- type: box
  center: [51.315, 38.545]
  size: [2.395, 0.845]
  yaw: 0.0
  kind: pallet
  height_m: 0.257
- type: box
  center: [53.945, 38.545]
  size: [2.387, 0.851]
  yaw: 0.0
  kind: pallet
  height_m: 0.779
- type: box
  center: [61.39, 40.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [64.02, 40.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [66.65, 40.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [69.28, 40.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [71.91, 40.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [74.54, 40.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [77.17, 40.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [61.39, 39.07]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [64.02, 39.07]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [66.65, 39.07]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [69.28, 39.07]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [71.91, 39.07]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [74.54, 39.07]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [77.17, 39.07]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [61.39, 38.02]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [64.02, 38.02]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [66.65, 38.02]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [69.28, 38.02]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [71.91, 38.02]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [74.54, 38.02]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [77.17, 38.02]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [62.705, 39.595]
  size: [2.396, 0.815]
  yaw: 0.0
  kind: pallet
  height_m: 0.792
- type: box
  center: [65.335, 39.595]
  size: [2.364, 0.856]
  yaw: 0.0
  kind: pallet
  height_m: 0.965
- type: box
  center: [70.595, 39.595]
  size: [2.363, 0.841]
  yaw: 0.0
  kind: pallet
  height_m: 1.173
- type: box
  center: [67.965, 38.545]
  size: [2.382, 0.866]
  yaw: 0.0
  kind: pallet
  height_m: 0.572
- type: box
  center: [80.67, 40.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [83.3, 40.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [85.93, 40.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [88.56, 40.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [91.19, 40.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [93.82, 40.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [96.45, 40.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [80.67, 39.07]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [83.3, 39.07]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [85.93, 39.07]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [88.56, 39.07]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [91.19, 39.07]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [93.82, 39.07]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [96.45, 39.07]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [80.67, 38.02]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [83.3, 38.02]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [85.93, 38.02]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [88.56, 38.02]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [91.19, 38.02]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [93.82, 38.02]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [96.45, 38.02]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [81.985, 39.595]
  size: [2.393, 0.843]
  yaw: 0.0
  kind: pallet
  height_m: 1.132
- type: box
  center: [89.875, 39.595]
  size: [2.425, 0.822]
  yaw: 0.0
  kind: pallet
  height_m: 0.915
- type: box
  center: [92.505, 39.595]
  size: [2.407, 0.869]
  yaw: 0.0
  kind: pallet
  height_m: 0.93
- type: box
  center: [81.985, 38.545]
  size: [2.405, 0.817]
  yaw: 0.0
  kind: pallet
  height_m: 0.41
- type: box
  center: [87.245, 38.545]
  size: [2.418, 0.811]
  yaw: 0.0
  kind: pallet
  height_m: 0.596
- type: box
  center: [89.875, 38.545]
  size: [2.4, 0.833]
  yaw: 0.0
  kind: pallet
  height_m: 1.293
- type: box
  center: [3.55, 34.92]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [6.18, 34.92]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [8.81, 34.92]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [11.44, 34.92]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [14.07, 34.92]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [16.7, 34.92]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [19.33, 34.92]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [3.55, 33.87]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [6.18, 33.87]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [8.81, 33.87]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [11.44, 33.87]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [14.07, 33.87]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [16.7, 33.87]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [19.33, 33.87]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [3.55, 32.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [6.18, 32.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [8.81, 32.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [11.44, 32.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [14.07, 32.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [16.7, 32.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [19.33, 32.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [4.865, 34.395]
  size: [2.345, 0.824]
  yaw: 0.0
  kind: pallet
  height_m: 1.045
- type: box
  center: [10.125, 34.395]
  size: [2.406, 0.814]
  yaw: 0.0
  kind: pallet
  height_m: 1.377
- type: box
  center: [12.755, 34.395]
  size: [2.412, 0.87]
  yaw: 0.0
  kind: pallet
  height_m: 0.674
- type: box
  center: [15.385, 34.395]
  size: [2.406, 0.821]
  yaw: 0.0
  kind: pallet
  height_m: 0.32
- type: box
  center: [18.015, 34.395]
  size: [2.395, 0.864]
  yaw: 0.0
  kind: pallet
  height_m: 0.735
- type: box
  center: [4.865, 33.345]
  size: [2.382, 0.854]
  yaw: 0.0
  kind: pallet
  height_m: 0.445
- type: box
  center: [7.495, 33.345]
  size: [2.393, 0.805]
  yaw: 0.0
  kind: pallet
  height_m: 0.834
- type: box
  center: [10.125, 33.345]
  size: [2.386, 0.826]
  yaw: 0.0
  kind: pallet
  height_m: 0.809
- type: box
  center: [15.385, 33.345]
  size: [2.375, 0.848]
  yaw: 0.0
  kind: pallet
  height_m: 0.677
- type: box
  center: [22.83, 34.92]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [25.46, 34.92]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [28.09, 34.92]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [30.72, 34.92]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [33.35, 34.92]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [35.98, 34.92]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [38.61, 34.92]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [22.83, 33.87]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [25.46, 33.87]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [28.09, 33.87]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [30.72, 33.87]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [33.35, 33.87]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [35.98, 33.87]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [38.61, 33.87]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [22.83, 32.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [25.46, 32.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [28.09, 32.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [30.72, 32.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [33.35, 32.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [35.98, 32.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [38.61, 32.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [26.775, 34.395]
  size: [2.408, 0.831]
  yaw: 0.0
  kind: pallet
  height_m: 0.84
- type: box
  center: [29.405, 34.395]
  size: [2.391, 0.844]
  yaw: 0.0
  kind: pallet
  height_m: 0.736
- type: box
  center: [32.035, 34.395]
  size: [2.413, 0.862]
  yaw: 0.0
  kind: pallet
  height_m: 0.266
- type: box
  center: [34.665, 34.395]
  size: [2.398, 0.838]
  yaw: 0.0
  kind: pallet
  height_m: 0.691
- type: box
  center: [37.295, 34.395]
  size: [2.399, 0.865]
  yaw: 0.0
  kind: pallet
  height_m: 1.28
- type: box
  center: [24.145, 33.345]
  size: [2.427, 0.848]
  yaw: 0.0
  kind: pallet
  height_m: 1.221
- type: box
  center: [26.775, 33.345]
  size: [2.422, 0.846]
  yaw: 0.0
  kind: pallet
  height_m: 0.712
- type: box
  center: [29.405, 33.345]
  size: [2.423, 0.811]
  yaw: 0.0
  kind: pallet
  height_m: 1.183
- type: box
  center: [32.035, 33.345]
  size: [2.34, 0.843]
  yaw: 0.0
  kind: pallet
  height_m: 1.143
- type: box
  center: [34.665, 33.345]
  size: [2.418, 0.855]
  yaw: 0.0
  kind: pallet
  height_m: 0.891
- type: box
  center: [37.295, 33.345]
  size: [2.346, 0.866]
  yaw: 0.0
  kind: pallet
  height_m: 1.22
- type: box
  center: [42.11, 34.92]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [44.74, 34.92]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [47.37, 34.92]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [50.0, 34.92]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [52.63, 34.92]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [55.26, 34.92]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [57.89, 34.92]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [42.11, 33.87]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [44.74, 33.87]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [47.37, 33.87]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [50.0, 33.87]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [52.63, 33.87]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [55.26, 33.87]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [57.89, 33.87]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [42.11, 32.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [44.74, 32.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [47.37, 32.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [50.0, 32.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [52.63, 32.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [55.26, 32.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [57.89, 32.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [46.055, 34.395]
  size: [2.336, 0.846]
  yaw: 0.0
  kind: pallet
  height_m: 1.342
- type: box
  center: [51.315, 34.395]
  size: [2.408, 0.807]
  yaw: 0.0
  kind: pallet
  height_m: 1.25
- type: box
  center: [53.945, 34.395]
  size: [2.415, 0.82]
  yaw: 0.0
  kind: pallet
  height_m: 1.232
- type: box
  center: [56.575, 34.395]
  size: [2.368, 0.827]
  yaw: 0.0
  kind: pallet
  height_m: 1.385
- type: box
  center: [43.425, 33.345]
  size: [2.38, 0.809]
  yaw: 0.0
  kind: pallet
  height_m: 1.25
- type: box
  center: [46.055, 33.345]
  size: [2.4, 0.832]
  yaw: 0.0
  kind: pallet
  height_m: 0.532
- type: box
  center: [48.685, 33.345]
  size: [2.354, 0.822]
  yaw: 0.0
  kind: pallet
  height_m: 1.002
- type: box
  center: [51.315, 33.345]
  size: [2.363, 0.82]
  yaw: 0.0
  kind: pallet
  height_m: 1.201
- type: box
  center: [56.575, 33.345]
  size: [2.354, 0.846]
  yaw: 0.0
  kind: pallet
  height_m: 0.988
- type: box
  center: [61.39, 34.92]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [64.02, 34.92]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [66.65, 34.92]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [69.28, 34.92]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [71.91, 34.92]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [74.54, 34.92]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [77.17, 34.92]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [61.39, 33.87]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [64.02, 33.87]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [66.65, 33.87]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [69.28, 33.87]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [71.91, 33.87]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [74.54, 33.87]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [77.17, 33.87]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [61.39, 32.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [64.02, 32.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [66.65, 32.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [69.28, 32.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [71.91, 32.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [74.54, 32.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [77.17, 32.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [65.335, 34.395]
  size: [2.391, 0.808]
  yaw: 0.0
  kind: pallet
  height_m: 0.478
- type: box
  center: [70.595, 34.395]
  size: [2.427, 0.844]
  yaw: 0.0
  kind: pallet
  height_m: 0.589
- type: box
  center: [62.705, 33.345]
  size: [2.389, 0.86]
  yaw: 0.0
  kind: pallet
  height_m: 1.063
- type: box
  center: [65.335, 33.345]
  size: [2.398, 0.826]
  yaw: 0.0
  kind: pallet
  height_m: 1.261
- type: box
  center: [80.67, 34.92]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [83.3, 34.92]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [85.93, 34.92]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [88.56, 34.92]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [91.19, 34.92]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [93.82, 34.92]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [96.45, 34.92]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [80.67, 33.87]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [83.3, 33.87]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [85.93, 33.87]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [88.56, 33.87]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [91.19, 33.87]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [93.82, 33.87]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [96.45, 33.87]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [80.67, 32.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [83.3, 32.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [85.93, 32.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [88.56, 32.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [91.19, 32.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [93.82, 32.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [96.45, 32.82]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [81.985, 34.395]
  size: [2.412, 0.867]
  yaw: 0.0
  kind: pallet
  height_m: 0.346
- type: box
  center: [87.245, 34.395]
  size: [2.394, 0.829]
  yaw: 0.0
  kind: pallet
  height_m: 0.543
- type: box
  center: [92.505, 34.395]
  size: [2.369, 0.817]
  yaw: 0.0
  kind: pallet
  height_m: 1.218
- type: box
  center: [81.985, 33.345]
  size: [2.382, 0.867]
  yaw: 0.0
  kind: pallet
  height_m: 1.234
- type: box
  center: [84.615, 33.345]
  size: [2.402, 0.845]
  yaw: 0.0
  kind: pallet
  height_m: 0.306
- type: box
  center: [89.875, 33.345]
  size: [2.413, 0.868]
  yaw: 0.0
  kind: pallet
  height_m: 1.037
- type: box
  center: [92.505, 33.345]
  size: [2.423, 0.808]
  yaw: 0.0
  kind: pallet
  height_m: 1.283
- type: box
  center: [95.135, 33.345]
  size: [2.376, 0.851]
  yaw: 0.0
  kind: pallet
  height_m: 1.223
- type: box
  center: [3.55, 29.72]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [6.18, 29.72]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [8.81, 29.72]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [11.44, 29.72]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [14.07, 29.72]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [16.7, 29.72]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [19.33, 29.72]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [3.55, 28.67]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [6.18, 28.67]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [8.81, 28.67]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [11.44, 28.67]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [14.07, 28.67]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [16.7, 28.67]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [19.33, 28.67]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [3.55, 27.62]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [6.18, 27.62]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [8.81, 27.62]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [11.44, 27.62]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [14.07, 27.62]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [16.7, 27.62]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [19.33, 27.62]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [4.865, 29.195]
  size: [2.357, 0.81]
  yaw: 0.0
  kind: pallet
  height_m: 0.391
- type: box
  center: [10.125, 29.195]
  size: [2.356, 0.847]
  yaw: 0.0
  kind: pallet
  height_m: 0.424
- type: box
  center: [12.755, 29.195]
  size: [2.422, 0.863]
  yaw: 0.0
  kind: pallet
  height_m: 0.221
- type: box
  center: [15.385, 29.195]
  size: [2.429, 0.808]
  yaw: 0.0
  kind: pallet
  height_m: 1.098
- type: box
  center: [10.125, 28.145]
  size: [2.331, 0.844]
  yaw: 0.0
  kind: pallet
  height_m: 0.319
- type: box
  center: [12.755, 28.145]
  size: [2.39, 0.862]
  yaw: 0.0
  kind: pallet
  height_m: 1.195
- type: box
  center: [18.015, 28.145]
  size: [2.338, 0.861]
  yaw: 0.0
  kind: pallet
  height_m: 0.625
- type: box
  center: [22.83, 29.72]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [25.46, 29.72]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [28.09, 29.72]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [30.72, 29.72]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [33.35, 29.72]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [35.98, 29.72]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [38.61, 29.72]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [22.83, 28.67]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [25.46, 28.67]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [28.09, 28.67]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [30.72, 28.67]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [33.35, 28.67]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [35.98, 28.67]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [38.61, 28.67]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [22.83, 27.62]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [25.46, 27.62]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [28.09, 27.62]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [30.72, 27.62]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [33.35, 27.62]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [35.98, 27.62]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [38.61, 27.62]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [29.405, 29.195]
  size: [2.398, 0.804]
  yaw: 0.0
  kind: pallet
  height_m: 1.112
- type: box
  center: [32.035, 29.195]
  size: [2.43, 0.826]
  yaw: 0.0
  kind: pallet
  height_m: 1.262
- type: box
  center: [34.665, 29.195]
  size: [2.349, 0.836]
  yaw: 0.0
  kind: pallet
  height_m: 1.166
- type: box
  center: [37.295, 29.195]
  size: [2.407, 0.814]
  yaw: 0.0
  kind: pallet
  height_m: 0.224
- type: box
  center: [26.775, 28.145]
  size: [2.404, 0.819]
  yaw: 0.0
  kind: pallet
  height_m: 0.236
- type: box
  center: [29.405, 28.145]
  size: [2.385, 0.821]
  yaw: 0.0
  kind: pallet
  height_m: 0.604
- type: box
  center: [32.035, 28.145]
  size: [2.415, 0.853]
  yaw: 0.0
  kind: pallet
  height_m: 0.225
- type: box
  center: [34.665, 28.145]
  size: [2.365, 0.838]
  yaw: 0.0
  kind: pallet
  height_m: 1.39
- type: box
  center: [42.11, 29.72]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [44.74, 29.72]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [47.37, 29.72]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [50.0, 29.72]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [52.63, 29.72]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [55.26, 29.72]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [57.89, 29.72]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [42.11, 28.67]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [44.74, 28.67]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [47.37, 28.67]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [50.0, 28.67]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [52.63, 28.67]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [55.26, 28.67]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [57.89, 28.67]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [42.11, 27.62]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [44.74, 27.62]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [47.37, 27.62]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [50.0, 27.62]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [52.63, 27.62]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [55.26, 27.62]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [57.89, 27.62]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [43.425, 29.195]
  size: [2.4, 0.824]
  yaw: 0.0
  kind: pallet
  height_m: 0.362
- type: box
  center: [51.315, 29.195]
  size: [2.413, 0.805]
  yaw: 0.0
  kind: pallet
  height_m: 0.694
- type: box
  center: [53.945, 29.195]
  size: [2.37, 0.867]
  yaw: 0.0
  kind: pallet
  height_m: 0.501
- type: box
  center: [56.575, 29.195]
  size: [2.376, 0.855]
  yaw: 0.0
  kind: pallet
  height_m: 1.283
- type: box
  center: [46.055, 28.145]
  size: [2.398, 0.851]
  yaw: 0.0
  kind: pallet
  height_m: 1.109
- type: box
  center: [48.685, 28.145]
  size: [2.401, 0.868]
  yaw: 0.0
  kind: pallet
  height_m: 0.45
- type: box
  center: [53.945, 28.145]
  size: [2.363, 0.846]
  yaw: 0.0
  kind: pallet
  height_m: 1.376
- type: box
  center: [61.39, 29.72]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [64.02, 29.72]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [66.65, 29.72]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [69.28, 29.72]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [71.91, 29.72]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [74.54, 29.72]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [77.17, 29.72]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [61.39, 28.67]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [64.02, 28.67]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [66.65, 28.67]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [69.28, 28.67]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [71.91, 28.67]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [74.54, 28.67]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [77.17, 28.67]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [61.39, 27.62]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [64.02, 27.62]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [66.65, 27.62]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [69.28, 27.62]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [71.91, 27.62]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [74.54, 27.62]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [77.17, 27.62]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [62.705, 29.195]
  size: [2.354, 0.811]
  yaw: 0.0
  kind: pallet
  height_m: 1.225
- type: box
  center: [67.965, 29.195]
  size: [2.355, 0.853]
  yaw: 0.0
  kind: pallet
  height_m: 0.666
- type: box
  center: [70.595, 29.195]
  size: [2.347, 0.836]
  yaw: 0.0
  kind: pallet
  height_m: 0.766
- type: box
  center: [73.225, 29.195]
  size: [2.425, 0.866]
  yaw: 0.0
  kind: pallet
  height_m: 1.371
- type: box
  center: [75.855, 29.195]
  size: [2.38, 0.858]
  yaw: 0.0
  kind: pallet
  height_m: 0.39
- type: box
  center: [62.705, 28.145]
  size: [2.368, 0.841]
  yaw: 0.0
  kind: pallet
  height_m: 1.226
- type: box
  center: [70.595, 28.145]
  size: [2.405, 0.819]
  yaw: 0.0
  kind: pallet
  height_m: 0.846
- type: box
  center: [80.67, 29.72]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [83.3, 29.72]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [85.93, 29.72]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [88.56, 29.72]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [91.19, 29.72]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [93.82, 29.72]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [96.45, 29.72]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [80.67, 28.67]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [83.3, 28.67]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [85.93, 28.67]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [88.56, 28.67]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [91.19, 28.67]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [93.82, 28.67]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [96.45, 28.67]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [80.67, 27.62]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [83.3, 27.62]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [85.93, 27.62]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [88.56, 27.62]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [91.19, 27.62]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [93.82, 27.62]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [96.45, 27.62]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [84.615, 29.195]
  size: [2.356, 0.812]
  yaw: 0.0
  kind: pallet
  height_m: 0.232
- type: box
  center: [89.875, 29.195]
  size: [2.364, 0.862]
  yaw: 0.0
  kind: pallet
  height_m: 0.49
- type: box
  center: [92.505, 29.195]
  size: [2.392, 0.844]
  yaw: 0.0
  kind: pallet
  height_m: 0.445
- type: box
  center: [81.985, 28.145]
  size: [2.334, 0.845]
  yaw: 0.0
  kind: pallet
  height_m: 0.328
- type: box
  center: [84.615, 28.145]
  size: [2.429, 0.813]
  yaw: 0.0
  kind: pallet
  height_m: 0.997
- type: box
  center: [87.245, 28.145]
  size: [2.423, 0.812]
  yaw: 0.0
  kind: pallet
  height_m: 0.716
- type: box
  center: [89.875, 28.145]
  size: [2.427, 0.851]
  yaw: 0.0
  kind: pallet
  height_m: 0.28
- type: box
  center: [92.505, 28.145]
  size: [2.366, 0.867]
  yaw: 0.0
  kind: pallet
  height_m: 1.097
- type: box
  center: [95.135, 28.145]
  size: [2.347, 0.811]
  yaw: 0.0
  kind: pallet
  height_m: 0.289
- type: box
  center: [3.55, 24.52]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [6.18, 24.52]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [8.81, 24.52]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [11.44, 24.52]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [14.07, 24.52]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [16.7, 24.52]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [19.33, 24.52]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [3.55, 23.47]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [6.18, 23.47]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [8.81, 23.47]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [11.44, 23.47]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [14.07, 23.47]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [16.7, 23.47]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [19.33, 23.47]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [3.55, 22.42]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [6.18, 22.42]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [8.81, 22.42]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [11.44, 22.42]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [14.07, 22.42]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [16.7, 22.42]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [19.33, 22.42]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [4.865, 23.995]
  size: [2.423, 0.809]
  yaw: 0.0
  kind: pallet
  height_m: 0.953
- type: box
  center: [7.495, 23.995]
  size: [2.389, 0.819]
  yaw: 0.0
  kind: pallet
  height_m: 0.659
- type: box
  center: [10.125, 23.995]
  size: [2.425, 0.87]
  yaw: 0.0
  kind: pallet
  height_m: 0.687
- type: box
  center: [12.755, 23.995]
  size: [2.363, 0.81]
  yaw: 0.0
  kind: pallet
  height_m: 0.639
- type: box
  center: [15.385, 23.995]
  size: [2.333, 0.853]
  yaw: 0.0
  kind: pallet
  height_m: 0.804
- type: box
  center: [18.015, 23.995]
  size: [2.403, 0.806]
  yaw: 0.0
  kind: pallet
  height_m: 0.74
- type: box
  center: [4.865, 22.945]
  size: [2.388, 0.823]
  yaw: 0.0
  kind: pallet
  height_m: 1.032
- type: box
  center: [7.495, 22.945]
  size: [2.34, 0.85]
  yaw: 0.0
  kind: pallet
  height_m: 0.903
- type: box
  center: [10.125, 22.945]
  size: [2.358, 0.864]
  yaw: 0.0
  kind: pallet
  height_m: 0.512
- type: box
  center: [12.755, 22.945]
  size: [2.412, 0.822]
  yaw: 0.0
  kind: pallet
  height_m: 1.028
- type: box
  center: [15.385, 22.945]
  size: [2.41, 0.804]
  yaw: 0.0
  kind: pallet
  height_m: 0.982
- type: box
  center: [22.83, 24.52]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [25.46, 24.52]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [28.09, 24.52]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [30.72, 24.52]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [33.35, 24.52]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [35.98, 24.52]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [38.61, 24.52]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [22.83, 23.47]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [25.46, 23.47]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [28.09, 23.47]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [30.72, 23.47]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [33.35, 23.47]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [35.98, 23.47]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [38.61, 23.47]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [22.83, 22.42]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [25.46, 22.42]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [28.09, 22.42]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [30.72, 22.42]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [33.35, 22.42]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [35.98, 22.42]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [38.61, 22.42]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [24.145, 23.995]
  size: [2.391, 0.806]
  yaw: 0.0
  kind: pallet
  height_m: 1.393
- type: box
  center: [26.775, 23.995]
  size: [2.339, 0.866]
  yaw: 0.0
  kind: pallet
  height_m: 1.173
- type: box
  center: [34.665, 23.995]
  size: [2.383, 0.81]
  yaw: 0.0
  kind: pallet
  height_m: 0.297
- type: box
  center: [26.775, 22.945]
  size: [2.375, 0.815]
  yaw: 0.0
  kind: pallet
  height_m: 0.288
- type: box
  center: [29.405, 22.945]
  size: [2.418, 0.843]
  yaw: 0.0
  kind: pallet
  height_m: 0.963
- type: box
  center: [32.035, 22.945]
  size: [2.337, 0.823]
  yaw: 0.0
  kind: pallet
  height_m: 1.205
- type: box
  center: [42.11, 24.52]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [44.74, 24.52]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [47.37, 24.52]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [50.0, 24.52]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [52.63, 24.52]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [55.26, 24.52]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [57.89, 24.52]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [42.11, 23.47]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [44.74, 23.47]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [47.37, 23.47]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [50.0, 23.47]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [52.63, 23.47]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [55.26, 23.47]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [57.89, 23.47]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [42.11, 22.42]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [44.74, 22.42]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [47.37, 22.42]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [50.0, 22.42]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [52.63, 22.42]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [55.26, 22.42]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [57.89, 22.42]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [43.425, 23.995]
  size: [2.351, 0.835]
  yaw: 0.0
  kind: pallet
  height_m: 0.991
- type: box
  center: [46.055, 23.995]
  size: [2.414, 0.804]
  yaw: 0.0
  kind: pallet
  height_m: 0.764
- type: box
  center: [51.315, 23.995]
  size: [2.347, 0.858]
  yaw: 0.0
  kind: pallet
  height_m: 1.01
- type: box
  center: [53.945, 23.995]
  size: [2.362, 0.862]
  yaw: 0.0
  kind: pallet
  height_m: 0.985
- type: box
  center: [56.575, 23.995]
  size: [2.36, 0.817]
  yaw: 0.0
  kind: pallet
  height_m: 0.57
- type: box
  center: [43.425, 22.945]
  size: [2.369, 0.823]
  yaw: 0.0
  kind: pallet
  height_m: 0.993
- type: box
  center: [48.685, 22.945]
  size: [2.349, 0.805]
  yaw: 0.0
  kind: pallet
  height_m: 1.17
- type: box
  center: [51.315, 22.945]
  size: [2.409, 0.845]
  yaw: 0.0
  kind: pallet
  height_m: 0.522
- type: box
  center: [53.945, 22.945]
  size: [2.386, 0.836]
  yaw: 0.0
  kind: pallet
  height_m: 0.933
- type: box
  center: [56.575, 22.945]
  size: [2.353, 0.808]
  yaw: 0.0
  kind: pallet
  height_m: 1.368
- type: box
  center: [61.39, 24.52]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [64.02, 24.52]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [66.65, 24.52]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [69.28, 24.52]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [71.91, 24.52]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [74.54, 24.52]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [77.17, 24.52]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [61.39, 23.47]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [64.02, 23.47]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [66.65, 23.47]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [69.28, 23.47]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [71.91, 23.47]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [74.54, 23.47]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [77.17, 23.47]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [61.39, 22.42]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [64.02, 22.42]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [66.65, 22.42]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [69.28, 22.42]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [71.91, 22.42]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [74.54, 22.42]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [77.17, 22.42]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [62.705, 23.995]
  size: [2.422, 0.816]
  yaw: 0.0
  kind: pallet
  height_m: 0.427
- type: box
  center: [67.965, 23.995]
  size: [2.373, 0.817]
  yaw: 0.0
  kind: pallet
  height_m: 0.942
- type: box
  center: [75.855, 23.995]
  size: [2.417, 0.831]
  yaw: 0.0
  kind: pallet
  height_m: 0.568
- type: box
  center: [62.705, 22.945]
  size: [2.356, 0.865]
  yaw: 0.0
  kind: pallet
  height_m: 0.806
- type: box
  center: [67.965, 22.945]
  size: [2.419, 0.809]
  yaw: 0.0
  kind: pallet
  height_m: 0.644
- type: box
  center: [80.67, 24.52]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [83.3, 24.52]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [85.93, 24.52]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [88.56, 24.52]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [91.19, 24.52]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [93.82, 24.52]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [96.45, 24.52]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [80.67, 23.47]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [83.3, 23.47]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [85.93, 23.47]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [88.56, 23.47]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [91.19, 23.47]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [93.82, 23.47]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [96.45, 23.47]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [80.67, 22.42]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [83.3, 22.42]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [85.93, 22.42]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [88.56, 22.42]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [91.19, 22.42]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [93.82, 22.42]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [96.45, 22.42]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [81.985, 23.995]
  size: [2.402, 0.81]
  yaw: 0.0
  kind: pallet
  height_m: 1.393
- type: box
  center: [84.615, 23.995]
  size: [2.355, 0.835]
  yaw: 0.0
  kind: pallet
  height_m: 0.525
- type: box
  center: [87.245, 23.995]
  size: [2.388, 0.846]
  yaw: 0.0
  kind: pallet
  height_m: 1.024
- type: box
  center: [89.875, 23.995]
  size: [2.356, 0.861]
  yaw: 0.0
  kind: pallet
  height_m: 0.348
- type: box
  center: [95.135, 23.995]
  size: [2.378, 0.833]
  yaw: 0.0
  kind: pallet
  height_m: 0.454
- type: box
  center: [81.985, 22.945]
  size: [2.357, 0.858]
  yaw: 0.0
  kind: pallet
  height_m: 0.501
- type: box
  center: [84.615, 22.945]
  size: [2.395, 0.839]
  yaw: 0.0
  kind: pallet
  height_m: 1.101
- type: box
  center: [89.875, 22.945]
  size: [2.399, 0.846]
  yaw: 0.0
  kind: pallet
  height_m: 0.787
- type: box
  center: [92.505, 22.945]
  size: [2.422, 0.832]
  yaw: 0.0
  kind: pallet
  height_m: 0.579
- type: box
  center: [3.55, 19.32]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [6.18, 19.32]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [8.81, 19.32]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [11.44, 19.32]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [14.07, 19.32]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [16.7, 19.32]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [19.33, 19.32]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [3.55, 18.27]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [6.18, 18.27]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [8.81, 18.27]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [11.44, 18.27]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [14.07, 18.27]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [16.7, 18.27]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [19.33, 18.27]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [3.55, 17.22]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [6.18, 17.22]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [8.81, 17.22]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [11.44, 17.22]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [14.07, 17.22]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [16.7, 17.22]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [19.33, 17.22]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [7.495, 18.795]
  size: [2.336, 0.812]
  yaw: 0.0
  kind: pallet
  height_m: 0.963
- type: box
  center: [10.125, 18.795]
  size: [2.388, 0.818]
  yaw: 0.0
  kind: pallet
  height_m: 0.434
- type: box
  center: [12.755, 18.795]
  size: [2.425, 0.806]
  yaw: 0.0
  kind: pallet
  height_m: 1.228
- type: box
  center: [15.385, 18.795]
  size: [2.34, 0.846]
  yaw: 0.0
  kind: pallet
  height_m: 0.668
- type: box
  center: [4.865, 17.745]
  size: [2.397, 0.83]
  yaw: 0.0
  kind: pallet
  height_m: 1.376
- type: box
  center: [7.495, 17.745]
  size: [2.357, 0.804]
  yaw: 0.0
  kind: pallet
  height_m: 0.258
- type: box
  center: [10.125, 17.745]
  size: [2.408, 0.822]
  yaw: 0.0
  kind: pallet
  height_m: 1.005
- type: box
  center: [12.755, 17.745]
  size: [2.332, 0.867]
  yaw: 0.0
  kind: pallet
  height_m: 1.36
- type: box
  center: [15.385, 17.745]
  size: [2.344, 0.857]
  yaw: 0.0
  kind: pallet
  height_m: 0.282
- type: box
  center: [22.83, 19.32]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [25.46, 19.32]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [28.09, 19.32]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [30.72, 19.32]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [33.35, 19.32]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [35.98, 19.32]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [38.61, 19.32]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [22.83, 18.27]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [25.46, 18.27]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [28.09, 18.27]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [30.72, 18.27]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [33.35, 18.27]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [35.98, 18.27]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [38.61, 18.27]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [22.83, 17.22]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [25.46, 17.22]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [28.09, 17.22]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [30.72, 17.22]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [33.35, 17.22]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [35.98, 17.22]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [38.61, 17.22]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [26.775, 18.795]
  size: [2.341, 0.852]
  yaw: 0.0
  kind: pallet
  height_m: 0.659
- type: box
  center: [29.405, 18.795]
  size: [2.337, 0.818]
  yaw: 0.0
  kind: pallet
  height_m: 0.207
- type: box
  center: [32.035, 18.795]
  size: [2.357, 0.828]
  yaw: 0.0
  kind: pallet
  height_m: 1.207
- type: box
  center: [34.665, 18.795]
  size: [2.426, 0.848]
  yaw: 0.0
  kind: pallet
  height_m: 0.524
- type: box
  center: [37.295, 18.795]
  size: [2.336, 0.862]
  yaw: 0.0
  kind: pallet
  height_m: 1.322
- type: box
  center: [26.775, 17.745]
  size: [2.401, 0.841]
  yaw: 0.0
  kind: pallet
  height_m: 1.282
- type: box
  center: [29.405, 17.745]
  size: [2.361, 0.84]
  yaw: 0.0
  kind: pallet
  height_m: 1.268
- type: box
  center: [32.035, 17.745]
  size: [2.408, 0.824]
  yaw: 0.0
  kind: pallet
  height_m: 0.503
- type: box
  center: [42.11, 19.32]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [44.74, 19.32]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [47.37, 19.32]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [50.0, 19.32]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [52.63, 19.32]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [55.26, 19.32]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [57.89, 19.32]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [42.11, 18.27]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [44.74, 18.27]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [47.37, 18.27]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [50.0, 18.27]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [52.63, 18.27]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [55.26, 18.27]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [57.89, 18.27]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [42.11, 17.22]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [44.74, 17.22]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [47.37, 17.22]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [50.0, 17.22]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [52.63, 17.22]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [55.26, 17.22]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [57.89, 17.22]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [46.055, 18.795]
  size: [2.379, 0.868]
  yaw: 0.0
  kind: pallet
  height_m: 0.791
- type: box
  center: [48.685, 18.795]
  size: [2.332, 0.856]
  yaw: 0.0
  kind: pallet
  height_m: 1.202
- type: box
  center: [51.315, 18.795]
  size: [2.415, 0.821]
  yaw: 0.0
  kind: pallet
  height_m: 0.811
- type: box
  center: [46.055, 17.745]
  size: [2.396, 0.824]
  yaw: 0.0
  kind: pallet
  height_m: 1.247
- type: box
  center: [53.945, 17.745]
  size: [2.413, 0.818]
  yaw: 0.0
  kind: pallet
  height_m: 0.442
- type: box
  center: [61.39, 19.32]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [64.02, 19.32]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [66.65, 19.32]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [69.28, 19.32]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [71.91, 19.32]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [74.54, 19.32]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [77.17, 19.32]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [61.39, 18.27]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [64.02, 18.27]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [66.65, 18.27]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [69.28, 18.27]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [71.91, 18.27]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [74.54, 18.27]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [77.17, 18.27]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [61.39, 17.22]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [64.02, 17.22]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [66.65, 17.22]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [69.28, 17.22]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [71.91, 17.22]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [74.54, 17.22]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [77.17, 17.22]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [65.335, 18.795]
  size: [2.394, 0.8]
  yaw: 0.0
  kind: pallet
  height_m: 0.981
- type: box
  center: [70.595, 18.795]
  size: [2.422, 0.851]
  yaw: 0.0
  kind: pallet
  height_m: 0.282
- type: box
  center: [75.855, 18.795]
  size: [2.372, 0.846]
  yaw: 0.0
  kind: pallet
  height_m: 1.25
- type: box
  center: [65.335, 17.745]
  size: [2.35, 0.816]
  yaw: 0.0
  kind: pallet
  height_m: 1.364
- type: box
  center: [67.965, 17.745]
  size: [2.35, 0.845]
  yaw: 0.0
  kind: pallet
  height_m: 0.252
- type: box
  center: [75.855, 17.745]
  size: [2.364, 0.816]
  yaw: 0.0
  kind: pallet
  height_m: 0.479
- type: box
  center: [80.67, 19.32]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [83.3, 19.32]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [85.93, 19.32]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [88.56, 19.32]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [91.19, 19.32]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [93.82, 19.32]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [96.45, 19.32]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [80.67, 18.27]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [83.3, 18.27]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [85.93, 18.27]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [88.56, 18.27]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [91.19, 18.27]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [93.82, 18.27]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [96.45, 18.27]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [80.67, 17.22]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [83.3, 17.22]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [85.93, 17.22]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [88.56, 17.22]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [91.19, 17.22]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [93.82, 17.22]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [96.45, 17.22]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [87.245, 18.795]
  size: [2.361, 0.853]
  yaw: 0.0
  kind: pallet
  height_m: 0.836
- type: box
  center: [81.985, 17.745]
  size: [2.346, 0.806]
  yaw: 0.0
  kind: pallet
  height_m: 0.286
- type: box
  center: [87.245, 17.745]
  size: [2.4, 0.837]
  yaw: 0.0
  kind: pallet
  height_m: 1.252
- type: box
  center: [95.135, 17.745]
  size: [2.421, 0.837]
  yaw: 0.0
  kind: pallet
  height_m: 0.292
- type: box
  center: [3.55, 14.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [6.18, 14.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [8.81, 14.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [11.44, 14.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [14.07, 14.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [16.7, 14.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [19.33, 14.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [3.55, 13.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [6.18, 13.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [8.81, 13.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [11.44, 13.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [14.07, 13.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [16.7, 13.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [19.33, 13.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [4.865, 13.62]
  size: [2.409, 0.812]
  yaw: 0.0
  kind: pallet
  height_m: 0.903
- type: box
  center: [12.755, 13.62]
  size: [2.363, 0.812]
  yaw: 0.0
  kind: pallet
  height_m: 0.28
- type: box
  center: [18.015, 13.62]
  size: [2.389, 0.807]
  yaw: 0.0
  kind: pallet
  height_m: 1.332
- type: box
  center: [22.83, 14.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [25.46, 14.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [28.09, 14.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [30.72, 14.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [33.35, 14.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [35.98, 14.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [38.61, 14.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [22.83, 13.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [25.46, 13.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [28.09, 13.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [30.72, 13.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [33.35, 13.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [35.98, 13.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [38.61, 13.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [24.145, 13.62]
  size: [2.332, 0.812]
  yaw: 0.0
  kind: pallet
  height_m: 0.203
- type: box
  center: [26.775, 13.62]
  size: [2.392, 0.794]
  yaw: 0.0
  kind: pallet
  height_m: 0.554
- type: box
  center: [29.405, 13.62]
  size: [2.413, 0.811]
  yaw: 0.0
  kind: pallet
  height_m: 0.305
- type: box
  center: [34.665, 13.62]
  size: [2.414, 0.773]
  yaw: 0.0
  kind: pallet
  height_m: 0.222
- type: box
  center: [37.295, 13.62]
  size: [2.345, 0.806]
  yaw: 0.0
  kind: pallet
  height_m: 1.144
- type: box
  center: [42.11, 14.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [44.74, 14.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [47.37, 14.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [50.0, 14.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [52.63, 14.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [55.26, 14.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [57.89, 14.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [42.11, 13.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [44.74, 13.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [47.37, 13.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [50.0, 13.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [52.63, 13.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [55.26, 13.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [57.89, 13.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [43.425, 13.62]
  size: [2.376, 0.753]
  yaw: 0.0
  kind: pallet
  height_m: 1.093
- type: box
  center: [46.055, 13.62]
  size: [2.338, 0.752]
  yaw: 0.0
  kind: pallet
  height_m: 0.399
- type: box
  center: [48.685, 13.62]
  size: [2.363, 0.814]
  yaw: 0.0
  kind: pallet
  height_m: 0.223
- type: box
  center: [51.315, 13.62]
  size: [2.331, 0.77]
  yaw: 0.0
  kind: pallet
  height_m: 0.466
- type: box
  center: [53.945, 13.62]
  size: [2.376, 0.755]
  yaw: 0.0
  kind: pallet
  height_m: 0.567
- type: box
  center: [56.575, 13.62]
  size: [2.418, 0.8]
  yaw: 0.0
  kind: pallet
  height_m: 0.332
- type: box
  center: [61.39, 14.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [64.02, 14.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [66.65, 14.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [69.28, 14.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [71.91, 14.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [74.54, 14.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [77.17, 14.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [61.39, 13.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [64.02, 13.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [66.65, 13.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [69.28, 13.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [71.91, 13.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [74.54, 13.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [77.17, 13.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [62.705, 13.62]
  size: [2.389, 0.781]
  yaw: 0.0
  kind: pallet
  height_m: 0.421
- type: box
  center: [65.335, 13.62]
  size: [2.345, 0.773]
  yaw: 0.0
  kind: pallet
  height_m: 0.933
- type: box
  center: [70.595, 13.62]
  size: [2.4, 0.784]
  yaw: 0.0
  kind: pallet
  height_m: 0.466
- type: box
  center: [75.855, 13.62]
  size: [2.334, 0.759]
  yaw: 0.0
  kind: pallet
  height_m: 0.44
- type: box
  center: [80.67, 14.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [83.3, 14.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [85.93, 14.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [88.56, 14.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [91.19, 14.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [93.82, 14.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [96.45, 14.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [80.67, 13.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [83.3, 13.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [85.93, 13.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [88.56, 13.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [91.19, 13.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [93.82, 13.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [96.45, 13.12]
  size: [0.1, 0.1]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [87.245, 13.62]
  size: [2.33, 0.75]
  yaw: 0.0
  kind: pallet
  height_m: 0.277
- type: box
  center: [89.875, 13.62]
  size: [2.398, 0.795]
  yaw: 0.0
  kind: pallet
  height_m: 0.201
- type: box
  center: [95.135, 13.62]
  size: [2.372, 0.795]
  yaw: 0.0
  kind: pallet
  height_m: 0.584
rooms:
- name: racks
  theme: warehouse
  region:
  - [0.4, 10.3]
  - [99.6, 10.3]
  - [99.6, 59.6]
  - [0.4, 59.6]
- name: dock
  theme: storage
  region:
  - [0.4, 0.4]
  - [99.6, 0.4]
  - [99.6, 9.7]
  - [0.4, 9.7]
spawns:
- pose: [81.2, 10.35, 2.1646]
  room: racks
- pose: [10.4, 11.55, 2.3516]
  room: racks
- pose: [4.4, 15.15, -2.0772]
  room: racks
- pose: [70.4, 17.55, -1.6532]
  room: racks
- pose: [54.8, 21.15, -0.0234]
  room: racks
- pose: [24.8, 30.75, -1.263]
  room: racks
- pose: [23.6, 31.95, -2.1444]
  room: racks
- pose: [35.6, 31.95, -3.097]
  room: racks
- pose: [90.8, 31.95, -2.0633]
  room: racks
- pose: [80.0, 34.35, -2.0777]
  room: racks
- pose: [92.0, 35.55, 0.0209]
  room: racks
- pose: [21.2, 36.75, 2.4716]
  room: racks
- pose: [81.2, 36.75, -2.7899]
  room: racks
- pose: [81.2, 41.55, -2.8619]
  room: racks
- pose: [96.8, 41.55, 2.9807]
  room: racks
- pose: [20.0, 51.15, -3.0787]
  room: racks
- pose: [77.6, 52.35, -1.9101]
  room: racks
- pose: [98.0, 52.35, 1.5467]
  room: racks
- pose: [4.4, 53.55, 0.5969]
  room: racks
- pose: [34.4, 53.55, -0.5247]
  room: racks
- pose: [75.2, 2.05, 2.8631]
  room: dock
- pose: [84.8, 2.05, -2.4501]
  room: dock
- pose: [40.4, 6.85, 0.5296]
  room: dock
- pose: [51.2, 8.05, 2.14]
  room: dock

fleetsim_world: 1
name: training_hall
description: 'Training hall after thesis Fig. 6.2, 46 x 30 m: five themed rooms joined by 1.6 m doors
  -- machine room (upper left, as machine_room), lab, office, warehouse (the unseen evaluation room) and
  storage.'
walls:
- points:
  - [0.0, 0.0]
  - [46.0, 0.0]
  - [46.0, 30.0]
  - [0.0, 30.0]
  thickness: 0.2
  closed: true
  height_m: 2.0
  name: outer
- points:
  - [0.0, 16.0]
  - [4.7, 16.0]
  thickness: 0.2
  closed: false
  height_m: 2.0
  name: interior
- points:
  - [6.5, 16.0]
  - [23.1, 16.0]
  thickness: 0.2
  closed: false
  height_m: 2.0
  name: interior
- points:
  - [24.9, 16.0]
  - [39.1, 16.0]
  thickness: 0.2
  closed: false
  height_m: 2.0
  name: interior
- points:
  - [40.9, 16.0]
  - [46.0, 16.0]
  thickness: 0.2
  closed: false
  height_m: 2.0
  name: interior
- points:
  - [18.0, 16.0]
  - [18.0, 20.1]
  thickness: 0.2
  closed: false
  height_m: 2.0
  name: interior
- points:
  - [18.0, 21.9]
  - [18.0, 30.0]
  thickness: 0.2
  closed: false
  height_m: 2.0
  name: interior
- points:
  - [32.0, 16.0]
  - [32.0, 22.1]
  thickness: 0.2
  closed: false
  height_m: 2.0
  name: interior
- points:
  - [32.0, 23.9]
  - [32.0, 30.0]
  thickness: 0.2
  closed: false
  height_m: 2.0
  name: interior
- points:
  - [28.0, 0.0]
  - [28.0, 7.1]
  thickness: 0.2
  closed: false
  height_m: 2.0
  name: interior
- points:
  - [28.0, 8.9]
  - [28.0, 16.0]
  thickness: 0.2
  closed: false
  height_m: 2.0
  name: interior
obstacles:
- type: box
  center: [6.945, 15.825]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [8.087, 15.825]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [9.229, 15.825]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [10.371, 15.825]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [11.513, 15.825]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [12.655, 15.825]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [6.945, 14.815]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [8.087, 14.815]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [9.229, 14.815]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [10.371, 14.815]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [11.513, 14.815]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [12.655, 14.815]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [9.8, 15.32]
  size: [0.869, 0.781]
  yaw: 0.0
  kind: pallet
  height_m: 0.62
- type: box
  center: [10.942, 15.32]
  size: [0.892, 0.816]
  yaw: 0.0
  kind: pallet
  height_m: 0.946
- type: box
  center: [15.345, 15.825]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [16.563, 15.825]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [17.782, 15.825]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [19.0, 15.825]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [20.218, 15.825]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [21.437, 15.825]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [22.655, 15.825]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [15.345, 14.815]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [16.563, 14.815]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [17.782, 14.815]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [19.0, 14.815]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [20.218, 14.815]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [21.437, 14.815]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [22.655, 14.815]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [17.172, 15.32]
  size: [0.985, 0.798]
  yaw: 0.0
  kind: pallet
  height_m: 1.371
- type: box
  center: [19.609, 15.32]
  size: [0.952, 0.829]
  yaw: 0.0
  kind: pallet
  height_m: 0.533
- type: box
  center: [20.828, 15.32]
  size: [0.95, 0.828]
  yaw: 0.0
  kind: pallet
  height_m: 1.312
- type: box
  center: [22.046, 15.32]
  size: [0.945, 0.777]
  yaw: 0.0
  kind: pallet
  height_m: 0.473
- type: box
  center: [2.745, 12.725]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [3.984, 12.725]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [5.223, 12.725]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [6.461, 12.725]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [7.7, 12.725]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [8.939, 12.725]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [10.178, 12.725]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [11.416, 12.725]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [12.655, 12.725]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [2.745, 11.67]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [3.984, 11.67]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [5.223, 11.67]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [6.461, 11.67]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [7.7, 11.67]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [8.939, 11.67]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [10.178, 11.67]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [11.416, 11.67]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [12.655, 11.67]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [2.745, 10.615]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [3.984, 10.615]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [5.223, 10.615]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [6.461, 10.615]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [7.7, 10.615]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [8.939, 10.615]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [10.178, 10.615]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [11.416, 10.615]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [12.655, 10.615]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [3.364, 12.198]
  size: [0.961, 0.875]
  yaw: 0.0
  kind: pallet
  height_m: 1.148
- type: box
  center: [5.842, 12.198]
  size: [0.992, 0.86]
  yaw: 0.0
  kind: pallet
  height_m: 1.051
- type: box
  center: [8.319, 12.198]
  size: [1.016, 0.867]
  yaw: 0.0
  kind: pallet
  height_m: 1.221
- type: box
  center: [12.036, 12.198]
  size: [0.96, 0.876]
  yaw: 0.0
  kind: pallet
  height_m: 1.259
- type: box
  center: [3.364, 11.143]
  size: [1.007, 0.827]
  yaw: 0.0
  kind: pallet
  height_m: 1.073
- type: box
  center: [4.603, 11.143]
  size: [1.023, 0.82]
  yaw: 0.0
  kind: pallet
  height_m: 0.326
- type: box
  center: [7.081, 11.143]
  size: [1.009, 0.827]
  yaw: 0.0
  kind: pallet
  height_m: 1.17
- type: box
  center: [8.319, 11.143]
  size: [0.96, 0.883]
  yaw: 0.0
  kind: pallet
  height_m: 0.947
- type: box
  center: [9.558, 11.143]
  size: [1.039, 0.817]
  yaw: 0.0
  kind: pallet
  height_m: 0.975
- type: box
  center: [15.345, 12.725]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [16.584, 12.725]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [17.822, 12.725]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [19.061, 12.725]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [20.3, 12.725]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [21.539, 12.725]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [22.777, 12.725]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [24.016, 12.725]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [25.255, 12.725]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [15.345, 11.67]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [16.584, 11.67]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [17.822, 11.67]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [19.061, 11.67]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [20.3, 11.67]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [21.539, 11.67]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [22.777, 11.67]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [24.016, 11.67]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [25.255, 11.67]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [15.345, 10.615]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [16.584, 10.615]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [17.822, 10.615]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [19.061, 10.615]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [20.3, 10.615]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [21.539, 10.615]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [22.777, 10.615]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [24.016, 10.615]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [25.255, 10.615]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [17.203, 12.198]
  size: [1.008, 0.844]
  yaw: 0.0
  kind: pallet
  height_m: 0.284
- type: box
  center: [18.442, 12.198]
  size: [0.983, 0.844]
  yaw: 0.0
  kind: pallet
  height_m: 0.762
- type: box
  center: [20.919, 12.198]
  size: [0.978, 0.873]
  yaw: 0.0
  kind: pallet
  height_m: 1.105
- type: box
  center: [24.636, 12.198]
  size: [0.977, 0.88]
  yaw: 0.0
  kind: pallet
  height_m: 1.192
- type: box
  center: [15.964, 11.143]
  size: [1.013, 0.849]
  yaw: 0.0
  kind: pallet
  height_m: 0.462
- type: box
  center: [17.203, 11.143]
  size: [0.97, 0.855]
  yaw: 0.0
  kind: pallet
  height_m: 1.189
- type: box
  center: [20.919, 11.143]
  size: [0.964, 0.853]
  yaw: 0.0
  kind: pallet
  height_m: 1.106
- type: box
  center: [22.158, 11.143]
  size: [1.023, 0.84]
  yaw: 0.0
  kind: pallet
  height_m: 0.972
- type: box
  center: [23.397, 11.143]
  size: [0.97, 0.818]
  yaw: 0.0
  kind: pallet
  height_m: 0.722
- type: box
  center: [24.636, 11.143]
  size: [0.991, 0.865]
  yaw: 0.0
  kind: pallet
  height_m: 0.696
- type: box
  center: [2.745, 8.525]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [3.984, 8.525]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [5.223, 8.525]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [6.461, 8.525]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [7.7, 8.525]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [8.939, 8.525]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [10.178, 8.525]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [11.416, 8.525]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [12.655, 8.525]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [2.745, 7.47]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [3.984, 7.47]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [5.223, 7.47]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [6.461, 7.47]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [7.7, 7.47]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [8.939, 7.47]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [10.178, 7.47]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [11.416, 7.47]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [12.655, 7.47]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [2.745, 6.415]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [3.984, 6.415]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [5.223, 6.415]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [6.461, 6.415]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [7.7, 6.415]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [8.939, 6.415]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [10.178, 6.415]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [11.416, 6.415]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [12.655, 6.415]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [4.603, 7.998]
  size: [1.013, 0.818]
  yaw: 0.0
  kind: pallet
  height_m: 1.382
- type: box
  center: [5.842, 7.998]
  size: [0.954, 0.877]
  yaw: 0.0
  kind: pallet
  height_m: 0.748
- type: box
  center: [7.081, 7.998]
  size: [1.032, 0.846]
  yaw: 0.0
  kind: pallet
  height_m: 0.553
- type: box
  center: [9.558, 7.998]
  size: [0.976, 0.825]
  yaw: 0.0
  kind: pallet
  height_m: 0.826
- type: box
  center: [4.603, 6.943]
  size: [0.971, 0.856]
  yaw: 0.0
  kind: pallet
  height_m: 0.908
- type: box
  center: [8.319, 6.943]
  size: [1.016, 0.879]
  yaw: 0.0
  kind: pallet
  height_m: 0.523
- type: box
  center: [15.345, 8.525]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [16.584, 8.525]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [17.822, 8.525]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [19.061, 8.525]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [20.3, 8.525]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [21.539, 8.525]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [22.777, 8.525]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [24.016, 8.525]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [25.255, 8.525]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [15.345, 7.47]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [16.584, 7.47]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [17.822, 7.47]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [19.061, 7.47]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [20.3, 7.47]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [21.539, 7.47]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [22.777, 7.47]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [24.016, 7.47]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [25.255, 7.47]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [15.345, 6.415]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [16.584, 6.415]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [17.822, 6.415]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [19.061, 6.415]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [20.3, 6.415]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [21.539, 6.415]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [22.777, 6.415]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [24.016, 6.415]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [25.255, 6.415]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [18.442, 7.998]
  size: [1.034, 0.827]
  yaw: 0.0
  kind: pallet
  height_m: 0.244
- type: box
  center: [19.681, 7.998]
  size: [1.017, 0.868]
  yaw: 0.0
  kind: pallet
  height_m: 0.428
- type: box
  center: [22.158, 7.998]
  size: [0.964, 0.858]
  yaw: 0.0
  kind: pallet
  height_m: 0.918
- type: box
  center: [23.397, 7.998]
  size: [1.006, 0.831]
  yaw: 0.0
  kind: pallet
  height_m: 0.943
- type: box
  center: [24.636, 7.998]
  size: [0.982, 0.827]
  yaw: 0.0
  kind: pallet
  height_m: 0.786
- type: box
  center: [18.442, 6.943]
  size: [0.973, 0.839]
  yaw: 0.0
  kind: pallet
  height_m: 1.001
- type: box
  center: [19.681, 6.943]
  size: [1.04, 0.872]
  yaw: 0.0
  kind: pallet
  height_m: 1.297
- type: box
  center: [20.919, 6.943]
  size: [0.993, 0.816]
  yaw: 0.0
  kind: pallet
  height_m: 0.806
- type: box
  center: [23.397, 6.943]
  size: [1.047, 0.847]
  yaw: 0.0
  kind: pallet
  height_m: 0.738
- type: box
  center: [24.636, 6.943]
  size: [1.043, 0.87]
  yaw: 0.0
  kind: pallet
  height_m: 0.497
- type: box
  center: [14.569, 0.718]
  size: [0.833, 1.092]
  yaw: 0.0
  kind: pallet
  height_m: 1.2
- type: box
  center: [23.44, 2.526]
  size: [0.877, 1.048]
  yaw: 0.0
  kind: pallet
  height_m: 1.2
- type: box
  center: [5.392, 2.523]
  size: [0.859, 1.046]
  yaw: 0.0
  kind: pallet
  height_m: 1.2
- type: box
  center: [2.292, 0.533]
  size: [0.823, 0.82]
  yaw: 0.0
  kind: pallet
  height_m: 1.2
- type: box
  center: [1.987, 2.661]
  size: [0.988, 0.819]
  yaw: 0.0
  kind: pallet
  height_m: 1.2
- type: box
  center: [17.006, 0.559]
  size: [1.085, 0.869]
  yaw: 0.0
  kind: pallet
  height_m: 1.2
- type: box
  center: [8.788, 0.656]
  size: [0.976, 1.013]
  yaw: 0.0
  kind: pallet
  height_m: 1.2
- type: box
  center: [25.76, 2.756]
  size: [0.706, 0.684]
  yaw: 0.0
  kind: box
  height_m: 0.8
- type: box
  center: [12.008, 2.762]
  size: [0.715, 0.52]
  yaw: 0.0
  kind: box
  height_m: 0.8
- type: box
  center: [25.842, 0.494]
  size: [0.574, 0.471]
  yaw: 1.2375
  kind: box
  height_m: 0.8
- type: box
  center: [20.842, 0.427]
  size: [0.771, 0.626]
  yaw: 0.0
  kind: box
  height_m: 0.8
- type: box
  center: [19.245, 2.643]
  size: [0.778, 0.831]
  yaw: 0.0
  kind: box
  height_m: 0.8
- type: box
  center: [40.044, 0.416]
  size: [2.378, 0.572]
  yaw: 0.0
  kind: shelf
  height_m: 2.0
- type: box
  center: [45.572, 11.685]
  size: [0.595, 1.688]
  yaw: 0.0
  kind: shelf
  height_m: 2.0
- type: box
  center: [28.419, 11.44]
  size: [0.579, 3.441]
  yaw: 0.0
  kind: shelf
  height_m: 2.0
- type: box
  center: [36.524, 0.367]
  size: [2.152, 0.474]
  yaw: 0.0
  kind: shelf
  height_m: 2.0
- type: box
  center: [45.622, 4.166]
  size: [0.495, 1.76]
  yaw: 0.0
  kind: shelf
  height_m: 2.0
- type: box
  center: [28.344, 2.926]
  size: [0.428, 2.637]
  yaw: 0.0
  kind: shelf
  height_m: 2.0
- type: box
  center: [36.385, 15.598]
  size: [1.68, 0.544]
  yaw: 0.0
  kind: shelf
  height_m: 2.0
- type: box
  center: [31.445, 0.38]
  size: [1.823, 0.5]
  yaw: 0.0
  kind: shelf
  height_m: 2.0
- type: box
  center: [30.784, 15.643]
  size: [2.399, 0.454]
  yaw: 0.0
  kind: shelf
  height_m: 2.0
- type: box
  center: [43.097, 15.57]
  size: [1.721, 0.599]
  yaw: 0.0
  kind: shelf
  height_m: 2.0
- type: box
  center: [45.611, 7.911]
  size: [0.517, 2.48]
  yaw: 0.0
  kind: shelf
  height_m: 2.0
- type: box
  center: [44.489, 0.417]
  size: [2.786, 0.573]
  yaw: 0.0
  kind: shelf
  height_m: 2.0
- type: box
  center: [45.612, 14.798]
  size: [0.516, 2.026]
  yaw: 0.0
  kind: shelf
  height_m: 2.0
- type: box
  center: [32.982, 12.928]
  size: [4.4, 0.848]
  yaw: 0.0
  kind: shelf
  height_m: 2.0
- type: box
  center: [38.001, 5.559]
  size: [4.505, 0.94]
  yaw: 0.0
  kind: shelf
  height_m: 2.0
- type: box
  center: [39.469, 10.03]
  size: [3.553, 0.545]
  yaw: 0.0
  kind: shelf
  height_m: 2.0
- type: box
  center: [40.06, 12.669]
  size: [3.974, 0.887]
  yaw: 0.0
  kind: shelf
  height_m: 2.0
- type: box
  center: [35.47, 9.114]
  size: [0.822, 2.502]
  yaw: 0.0
  kind: shelf
  height_m: 2.0
- type: box
  center: [41.234, 2.802]
  size: [3.564, 0.744]
  yaw: 0.0
  kind: shelf
  height_m: 2.0
- type: box
  center: [30.825, 5.334]
  size: [0.72, 4.175]
  yaw: 0.0
  kind: shelf
  height_m: 2.0
- type: box
  center: [34.851, 3.051]
  size: [2.845, 0.618]
  yaw: 0.0
  kind: shelf
  height_m: 2.0
- type: box
  center: [33.017, 8.05]
  size: [0.672, 0.703]
  yaw: -0.9824
  kind: box
  height_m: 0.8
- type: box
  center: [43.44, 8.999]
  size: [0.769, 0.895]
  yaw: -2.9983
  kind: box
  height_m: 0.8
- type: box
  center: [43.679, 13.139]
  size: [0.629, 0.854]
  yaw: 0.0
  kind: box
  height_m: 0.8
- type: box
  center: [30.706, 9.616]
  size: [0.663, 0.606]
  yaw: 0.0
  kind: box
  height_m: 0.8
- type: box
  center: [42.326, 6.192]
  size: [0.997, 0.981]
  yaw: 0.2227
  kind: box
  height_m: 0.8
- type: box
  center: [32.79, 5.301]
  size: [0.514, 0.51]
  yaw: 2.8707
  kind: box
  height_m: 0.8
- type: box
  center: [38.34, 8.027]
  size: [0.939, 0.82]
  yaw: 0.0
  kind: box
  height_m: 0.8
- type: box
  center: [33.329, 10.92]
  size: [0.907, 0.592]
  yaw: 0.0
  kind: box
  height_m: 0.8
- type: box
  center: [33.692, 15.492]
  size: [0.848, 0.731]
  yaw: 0.027
  kind: box
  height_m: 0.8
- type: polygon
  points:
  - [1.2, 17.2]
  - [4.4, 17.2]
  - [4.4, 18.19]
  - [2.48, 18.19]
  - [2.48, 19.4]
  - [1.2, 19.4]
  kind: machine
  height_m: 1.5
  name: lathe_1
- type: box
  center: [9.0, 17.6]
  size: [4.4, 0.7]
  yaw: 0.0
  kind: conveyor
  height_m: 1.5
  name: conveyor_1
- type: polygon
  points:
  - [16.1, 17.2]
  - [16.1, 20.0]
  - [13.9, 20.0]
  - [13.9, 18.8]
  - [15.0, 18.8]
  - [15.0, 18.4]
  - [13.9, 18.4]
  - [13.9, 17.2]
  kind: machine
  height_m: 1.5
  name: press_1
- type: polygon
  points:
  - [1.7, 23.0]
  - [2.155, 22.2]
  - [3.845, 22.2]
  - [4.3, 23.0]
  - [3.845, 23.8]
  - [2.155, 23.8]
  kind: machine
  height_m: 1.5
  name: mill_1
- type: polygon
  points:
  - [9.6, 24.0]
  - [8.4, 24.0]
  - [8.4, 22.9]
  - [7.5, 22.9]
  - [7.5, 22.0]
  - [10.5, 22.0]
  - [10.5, 22.9]
  - [9.6, 22.9]
  kind: machine
  height_m: 1.5
  name: assembly_1
- type: box
  center: [15.2, 23.0]
  size: [2.4, 1.6]
  yaw: 0.0
  kind: machine
  height_m: 1.5
  name: cnc_1
- type: polygon
  points:
  - [1.87, 26.7]
  - [4.13, 26.7]
  - [4.4, 26.97]
  - [4.4, 28.23]
  - [4.13, 28.5]
  - [1.87, 28.5]
  - [1.6, 28.23]
  - [1.6, 26.97]
  kind: machine
  height_m: 1.5
  name: welder_1
- type: polygon
  points:
  - [10.5, 28.6]
  - [7.5, 28.6]
  - [7.5, 27.6]
  - [9.15, 27.6]
  - [9.15, 26.6]
  - [10.5, 26.6]
  kind: machine
  height_m: 1.5
  name: lathe_2
- type: box
  center: [15.0, 27.8]
  size: [2.2, 1.6]
  yaw: 0.0
  kind: machine
  height_m: 1.5
  name: oven_1
- type: circle
  center: [6.0, 20.7]
  radius: 0.25
  kind: column
  height_m: 3.0
- type: circle
  center: [12.0, 20.7]
  radius: 0.25
  kind: column
  height_m: 3.0
- type: circle
  center: [6.0, 25.3]
  radius: 0.25
  kind: column
  height_m: 3.0
- type: circle
  center: [12.0, 25.3]
  radius: 0.25
  kind: column
  height_m: 3.0
- type: circle
  center: [12.8, 18.2]
  radius: 0.3
  kind: box
  height_m: 0.9
  name: barrel
- type: circle
  center: [5.2, 28.9]
  radius: 0.3
  kind: box
  height_m: 0.9
  name: barrel
- type: box
  center: [0.38, 20.8]
  size: [0.5, 1.2]
  yaw: 0.0
  kind: cabinet
  height_m: 1.9
- type: box
  center: [0.38, 25.4]
  size: [0.5, 1.0]
  yaw: 0.0
  kind: cabinet
  height_m: 1.9
- type: box
  center: [17.62, 25.4]
  size: [0.5, 1.2]
  yaw: 0.0
  kind: cabinet
  height_m: 1.9
- type: box
  center: [6.0, 29.62]
  size: [1.2, 0.5]
  yaw: 0.0
  kind: cabinet
  height_m: 1.9
- type: box
  center: [12.0, 29.62]
  size: [1.6, 0.5]
  yaw: 0.0
  kind: cabinet
  height_m: 1.9
- type: box
  center: [15.5, 16.38]
  size: [1.0, 0.5]
  yaw: 0.0
  kind: cabinet
  height_m: 1.9
- type: box
  center: [12.6, 23.0]
  size: [0.7, 1.6]
  yaw: 0.0
  kind: table
  height_m: 0.9
- type: box
  center: [14.857, 25.581]
  size: [0.561, 0.56]
  yaw: 0.0
  kind: box
  height_m: 0.8
- type: box
  center: [6.231, 23.376]
  size: [0.504, 0.741]
  yaw: 0.0
  kind: box
  height_m: 0.8
- type: box
  center: [8.944, 19.708]
  size: [0.404, 0.652]
  yaw: 1.3834
  kind: box
  height_m: 0.8
- type: box
  center: [2.639, 25.284]
  size: [0.661, 0.568]
  yaw: 0.4319
  kind: box
  height_m: 0.8
- type: box
  center: [12.436, 28.102]
  size: [0.47, 0.532]
  yaw: 0.0
  kind: box
  height_m: 0.8
- type: box
  center: [3.112, 20.652]
  size: [0.745, 0.442]
  yaw: 0.0
  kind: box
  height_m: 0.8
- type: box
  center: [17.518, 18.186]
  size: [0.701, 0.44]
  yaw: 0.0
  kind: box
  height_m: 0.8
- type: box
  center: [6.132, 27.193]
  size: [0.418, 0.532]
  yaw: 1.2645
  kind: box
  height_m: 0.8
- type: box
  center: [20.595, 27.766]
  size: [1.67, 0.832]
  yaw: 0.0
  kind: table
  height_m: 0.9
- type: box
  center: [22.078, 18.123]
  size: [2.218, 0.818]
  yaw: 0.0
  kind: table
  height_m: 0.9
- type: box
  center: [30.692, 20.692]
  size: [2.233, 0.886]
  yaw: 0.0
  kind: table
  height_m: 0.9
- type: box
  center: [27.822, 27.851]
  size: [1.817, 0.781]
  yaw: 0.0
  kind: table
  height_m: 0.9
- type: box
  center: [23.948, 26.152]
  size: [0.854, 1.95]
  yaw: 0.0
  kind: table
  height_m: 0.9
- type: box
  center: [20.697, 24.111]
  size: [1.901, 0.779]
  yaw: 0.0
  kind: table
  height_m: 0.9
- type: box
  center: [24.744, 20.87]
  size: [0.888, 1.754]
  yaw: 0.0
  kind: table
  height_m: 0.9
- type: box
  center: [27.462, 25.406]
  size: [2.166, 0.848]
  yaw: 0.0
  kind: table
  height_m: 0.9
- type: box
  center: [27.533, 19.224]
  size: [0.892, 1.968]
  yaw: 0.0
  kind: table
  height_m: 0.9
- type: box
  center: [22.362, 20.735]
  size: [0.832, 1.693]
  yaw: 0.0
  kind: table
  height_m: 0.9
- type: box
  center: [31.004, 25.061]
  size: [1.679, 0.812]
  yaw: 0.0
  kind: table
  height_m: 0.9
- type: box
  center: [23.737, 29.462]
  size: [1.866, 0.85]
  yaw: 0.0
  kind: table
  height_m: 0.9
- type: box
  center: [28.36, 22.885]
  size: [2.056, 0.781]
  yaw: 0.0
  kind: table
  height_m: 0.9
- type: box
  center: [26.484, 16.388]
  size: [1.962, 0.516]
  yaw: 0.0
  kind: cabinet
  height_m: 1.9
- type: box
  center: [31.582, 17.97]
  size: [0.576, 0.763]
  yaw: 0.0
  kind: cabinet
  height_m: 1.9
- type: box
  center: [31.162, 29.58]
  size: [1.288, 0.579]
  yaw: 0.0
  kind: cabinet
  height_m: 1.9
- type: box
  center: [20.318, 21.738]
  size: [0.75, 0.458]
  yaw: 0.0
  kind: box
  height_m: 0.8
- type: box
  center: [23.343, 23.614]
  size: [0.42, 0.528]
  yaw: -1.2098
  kind: box
  height_m: 0.8
- type: box
  center: [24.94, 18.131]
  size: [0.752, 0.488]
  yaw: 0.0
  kind: box
  height_m: 0.8
- type: box
  center: [29.696, 18.542]
  size: [0.382, 0.627]
  yaw: 0.9068
  kind: box
  height_m: 0.8
- type: box
  center: [25.39, 23.491]
  size: [0.565, 0.316]
  yaw: 0.0
  kind: box
  height_m: 0.8
- type: box
  center: [20.013, 20.072]
  size: [0.319, 0.446]
  yaw: 0.0
  kind: box
  height_m: 0.8
- type: box
  center: [45.482, 26.828]
  size: [0.776, 1.517]
  yaw: 0.0
  kind: desk
  height_m: 0.75
- type: box
  center: [41.438, 29.518]
  size: [1.621, 0.704]
  yaw: 0.0
  kind: desk
  height_m: 0.75
- type: box
  center: [45.518, 22.943]
  size: [0.704, 1.424]
  yaw: 0.0
  kind: desk
  height_m: 0.75
- type: box
  center: [34.611, 29.493]
  size: [1.567, 0.753]
  yaw: 0.0
  kind: desk
  height_m: 0.75
- type: box
  center: [45.478, 19.306]
  size: [0.784, 1.752]
  yaw: 0.0
  kind: desk
  height_m: 0.75
- type: box
  center: [45.055, 29.499]
  size: [1.581, 0.742]
  yaw: 0.0
  kind: desk
  height_m: 0.75
- type: box
  center: [38.3, 29.491]
  size: [1.765, 0.758]
  yaw: 0.0
  kind: desk
  height_m: 0.75
- type: box
  center: [32.367, 27.384]
  size: [0.474, 1.192]
  yaw: 0.0
  kind: cabinet
  height_m: 1.9
- type: box
  center: [38.006, 23.856]
  size: [1.668, 0.774]
  yaw: 0.0
  kind: desk
  height_m: 0.75
- type: box
  center: [38.006, 24.629]
  size: [1.668, 0.774]
  yaw: 0.0
  kind: desk
  height_m: 0.75
- type: box
  center: [34.29, 18.267]
  size: [1.412, 0.768]
  yaw: 0.0
  kind: desk
  height_m: 0.75
- type: box
  center: [34.29, 19.035]
  size: [1.412, 0.768]
  yaw: 0.0
  kind: desk
  height_m: 0.75
- type: box
  center: [41.19, 26.489]
  size: [1.741, 0.788]
  yaw: 0.0
  kind: desk
  height_m: 0.75
- type: box
  center: [41.19, 27.278]
  size: [1.741, 0.788]
  yaw: 0.0
  kind: desk
  height_m: 0.75
- type: box
  center: [37.446, 19.003]
  size: [1.47, 0.729]
  yaw: 0.0
  kind: desk
  height_m: 0.75
- type: box
  center: [37.446, 19.732]
  size: [1.47, 0.729]
  yaw: 0.0
  kind: desk
  height_m: 0.75
- type: box
  center: [43.075, 23.562]
  size: [1.432, 0.777]
  yaw: 0.0
  kind: desk
  height_m: 0.75
- type: box
  center: [43.075, 24.339]
  size: [1.432, 0.777]
  yaw: 0.0
  kind: desk
  height_m: 0.75
- type: box
  center: [34.654, 22.745]
  size: [1.537, 0.764]
  yaw: 0.0
  kind: desk
  height_m: 0.75
- type: box
  center: [34.654, 23.509]
  size: [1.537, 0.764]
  yaw: 0.0
  kind: desk
  height_m: 0.75
- type: box
  center: [42.037, 19.937]
  size: [1.454, 0.709]
  yaw: 0.0
  kind: desk
  height_m: 0.75
- type: box
  center: [42.037, 20.646]
  size: [1.454, 0.709]
  yaw: 0.0
  kind: desk
  height_m: 0.75
rooms:
- name: warehouse
  theme: warehouse
  region:
  - [0.4, 0.4]
  - [27.6, 0.4]
  - [27.6, 15.6]
  - [0.4, 15.6]
- name: storage
  theme: storage
  region:
  - [28.4, 0.4]
  - [45.6, 0.4]
  - [45.6, 15.6]
  - [28.4, 15.6]
- name: machine_room
  theme: machine_room
  region:
  - [0.4, 16.4]
  - [17.6, 16.4]
  - [17.6, 29.6]
  - [0.4, 29.6]
- name: lab
  theme: lab
  region:
  - [18.4, 16.4]
  - [31.6, 16.4]
  - [31.6, 29.6]
  - [18.4, 29.6]
- name: office
  theme: office
  region:
  - [32.4, 16.4]
  - [45.6, 16.4]
  - [45.6, 29.6]
  - [32.4, 29.6]
spawns:
- pose: [9.2, 3.2, -1.554]
  room: warehouse
- pose: [18.8, 4.4, 0.7885]
  room: warehouse
- pose: [40.6, 4.4, -1.9198]
  room: storage
- pose: [44.2, 5.6, 1.2897]
  room: storage
- pose: [10.2, 18.8, -1.1326]
  room: machine_room
- pose: [4.2, 26.0, 2.1226]
  room: machine_room
- pose: [23.2, 22.4, -1.594]
  room: lab
- pose: [20.8, 26.0, 2.6798]
  room: lab
- pose: [37.2, 27.2, -1.0593]
  room: office
- pose: [36.0, 28.4, -2.9227]
  room: office

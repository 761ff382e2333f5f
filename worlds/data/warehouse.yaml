fleetsim_world: 1
name: warehouse
description: 'Warehouse (thesis sec. 6.3, WH: the unseen evaluation room), 40 x 30 m: rows of racks built
  from 0.09 m posts holding pallets, 2 m aisles, cross aisles, a staging zone with loose pallets along
  the bottom wall.'
walls:
- points:
  - [0.0, 0.0]
  - [40.0, 0.0]
  - [40.0, 30.0]
  - [0.0, 30.0]
  thickness: 0.2
  closed: true
  height_m: 2.0
  name: outer
obstacles:
- type: box
  center: [2.745, 29.825]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [3.739, 29.825]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [4.734, 29.825]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [5.728, 29.825]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [6.722, 29.825]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [7.717, 29.825]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [8.711, 29.825]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [9.706, 29.825]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [10.7, 29.825]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [11.694, 29.825]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [12.689, 29.825]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [13.683, 29.825]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [14.677, 29.825]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [15.672, 29.825]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [16.666, 29.825]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [17.661, 29.825]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [18.655, 29.825]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [2.745, 28.715]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [3.739, 28.715]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [4.734, 28.715]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [5.728, 28.715]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [6.722, 28.715]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [7.717, 28.715]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [8.711, 28.715]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [9.706, 28.715]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [10.7, 28.715]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [11.694, 28.715]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [12.689, 28.715]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [13.683, 28.715]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [14.677, 28.715]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [15.672, 28.715]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [16.666, 28.715]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [17.661, 28.715]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [18.655, 28.715]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [6.225, 29.27]
  size: [0.741, 0.871]
  yaw: 0.0
  kind: pallet
  height_m: 0.708
- type: box
  center: [7.22, 29.27]
  size: [0.709, 0.893]
  yaw: 0.0
  kind: pallet
  height_m: 0.437
- type: box
  center: [10.203, 29.27]
  size: [0.719, 0.891]
  yaw: 0.0
  kind: pallet
  height_m: 0.466
- type: box
  center: [11.197, 29.27]
  size: [0.709, 0.916]
  yaw: 0.0
  kind: pallet
  height_m: 0.73
- type: box
  center: [13.186, 29.27]
  size: [0.804, 0.922]
  yaw: 0.0
  kind: pallet
  height_m: 0.767
- type: box
  center: [16.169, 29.27]
  size: [0.785, 0.885]
  yaw: 0.0
  kind: pallet
  height_m: 0.425
- type: box
  center: [21.345, 29.825]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [22.339, 29.825]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [23.334, 29.825]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [24.328, 29.825]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [25.322, 29.825]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [26.317, 29.825]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [27.311, 29.825]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [28.306, 29.825]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [29.3, 29.825]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [30.294, 29.825]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [31.289, 29.825]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [32.283, 29.825]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [33.278, 29.825]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [34.272, 29.825]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [35.266, 29.825]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [36.261, 29.825]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [37.255, 29.825]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [21.345, 28.715]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [22.339, 28.715]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [23.334, 28.715]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [24.328, 28.715]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [25.322, 28.715]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [26.317, 28.715]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [27.311, 28.715]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [28.306, 28.715]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [29.3, 28.715]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [30.294, 28.715]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [31.289, 28.715]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [32.283, 28.715]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [33.278, 28.715]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [34.272, 28.715]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [35.266, 28.715]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [36.261, 28.715]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [37.255, 28.715]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [22.837, 29.27]
  size: [0.784, 0.928]
  yaw: 0.0
  kind: pallet
  height_m: 0.97
- type: box
  center: [23.831, 29.27]
  size: [0.803, 0.927]
  yaw: 0.0
  kind: pallet
  height_m: 1.305
- type: box
  center: [26.814, 29.27]
  size: [0.723, 0.922]
  yaw: 0.0
  kind: pallet
  height_m: 0.96
- type: box
  center: [27.808, 29.27]
  size: [0.74, 0.872]
  yaw: 0.0
  kind: pallet
  height_m: 1.05
- type: box
  center: [28.803, 29.27]
  size: [0.745, 0.918]
  yaw: 0.0
  kind: pallet
  height_m: 1.304
- type: box
  center: [29.797, 29.27]
  size: [0.803, 0.933]
  yaw: 0.0
  kind: pallet
  height_m: 0.607
- type: box
  center: [33.775, 29.27]
  size: [0.787, 0.913]
  yaw: 0.0
  kind: pallet
  height_m: 0.953
- type: box
  center: [36.758, 29.27]
  size: [0.786, 0.91]
  yaw: 0.0
  kind: pallet
  height_m: 0.507
- type: box
  center: [2.745, 26.625]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [3.739, 26.625]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [4.734, 26.625]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [5.728, 26.625]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [6.722, 26.625]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [7.717, 26.625]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [8.711, 26.625]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [9.706, 26.625]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [10.7, 26.625]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [11.694, 26.625]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [12.689, 26.625]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [13.683, 26.625]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [14.677, 26.625]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [15.672, 26.625]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [16.666, 26.625]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [17.661, 26.625]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [18.655, 26.625]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [2.745, 25.47]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [3.739, 25.47]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [4.734, 25.47]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [5.728, 25.47]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [6.722, 25.47]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [7.717, 25.47]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [8.711, 25.47]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [9.706, 25.47]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [10.7, 25.47]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [11.694, 25.47]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [12.689, 25.47]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [13.683, 25.47]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [14.677, 25.47]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [15.672, 25.47]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [16.666, 25.47]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [17.661, 25.47]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [18.655, 25.47]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [2.745, 24.315]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [3.739, 24.315]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [4.734, 24.315]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [5.728, 24.315]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [6.722, 24.315]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [7.717, 24.315]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [8.711, 24.315]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [9.706, 24.315]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [10.7, 24.315]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [11.694, 24.315]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [12.689, 24.315]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [13.683, 24.315]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [14.677, 24.315]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [15.672, 24.315]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [16.666, 24.315]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [17.661, 24.315]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [18.655, 24.315]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [6.225, 26.047]
  size: [0.726, 0.984]
  yaw: 0.0
  kind: pallet
  height_m: 0.362
- type: box
  center: [8.214, 26.047]
  size: [0.722, 0.937]
  yaw: 0.0
  kind: pallet
  height_m: 0.968
- type: box
  center: [12.192, 26.047]
  size: [0.706, 0.955]
  yaw: 0.0
  kind: pallet
  height_m: 0.555
- type: box
  center: [17.163, 26.047]
  size: [0.777, 0.928]
  yaw: 0.0
  kind: pallet
  height_m: 1.398
- type: box
  center: [18.158, 26.047]
  size: [0.728, 0.977]
  yaw: 0.0
  kind: pallet
  height_m: 1.097
- type: box
  center: [3.242, 24.892]
  size: [0.797, 0.973]
  yaw: 0.0
  kind: pallet
  height_m: 0.881
- type: box
  center: [6.225, 24.892]
  size: [0.745, 0.959]
  yaw: 0.0
  kind: pallet
  height_m: 1.122
- type: box
  center: [7.22, 24.892]
  size: [0.745, 0.944]
  yaw: 0.0
  kind: pallet
  height_m: 0.27
- type: box
  center: [11.197, 24.892]
  size: [0.762, 0.924]
  yaw: 0.0
  kind: pallet
  height_m: 1.333
- type: box
  center: [13.186, 24.892]
  size: [0.73, 0.953]
  yaw: 0.0
  kind: pallet
  height_m: 0.842
- type: box
  center: [16.169, 24.892]
  size: [0.734, 0.921]
  yaw: 0.0
  kind: pallet
  height_m: 0.649
- type: box
  center: [17.163, 24.892]
  size: [0.747, 0.983]
  yaw: 0.0
  kind: pallet
  height_m: 1.166
- type: box
  center: [21.345, 26.625]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [22.339, 26.625]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [23.334, 26.625]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [24.328, 26.625]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [25.322, 26.625]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [26.317, 26.625]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [27.311, 26.625]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [28.306, 26.625]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [29.3, 26.625]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [30.294, 26.625]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [31.289, 26.625]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [32.283, 26.625]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [33.278, 26.625]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [34.272, 26.625]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [35.266, 26.625]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [36.261, 26.625]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [37.255, 26.625]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [21.345, 25.47]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [22.339, 25.47]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [23.334, 25.47]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [24.328, 25.47]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [25.322, 25.47]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [26.317, 25.47]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [27.311, 25.47]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [28.306, 25.47]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [29.3, 25.47]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [30.294, 25.47]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [31.289, 25.47]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [32.283, 25.47]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [33.278, 25.47]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [34.272, 25.47]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [35.266, 25.47]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [36.261, 25.47]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [37.255, 25.47]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [21.345, 24.315]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [22.339, 24.315]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [23.334, 24.315]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [24.328, 24.315]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [25.322, 24.315]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [26.317, 24.315]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [27.311, 24.315]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [28.306, 24.315]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [29.3, 24.315]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [30.294, 24.315]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [31.289, 24.315]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [32.283, 24.315]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [33.278, 24.315]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [34.272, 24.315]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [35.266, 24.315]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [36.261, 24.315]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [37.255, 24.315]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [23.831, 26.047]
  size: [0.785, 0.956]
  yaw: 0.0
  kind: pallet
  height_m: 0.932
- type: box
  center: [24.825, 26.047]
  size: [0.777, 0.983]
  yaw: 0.0
  kind: pallet
  height_m: 0.713
- type: box
  center: [26.814, 26.047]
  size: [0.744, 0.971]
  yaw: 0.0
  kind: pallet
  height_m: 1.366
- type: box
  center: [28.803, 26.047]
  size: [0.707, 0.963]
  yaw: 0.0
  kind: pallet
  height_m: 1.029
- type: box
  center: [29.797, 26.047]
  size: [0.775, 0.981]
  yaw: 0.0
  kind: pallet
  height_m: 0.553
- type: box
  center: [30.792, 26.047]
  size: [0.802, 0.984]
  yaw: 0.0
  kind: pallet
  height_m: 0.212
- type: box
  center: [32.78, 26.047]
  size: [0.713, 0.951]
  yaw: 0.0
  kind: pallet
  height_m: 0.871
- type: box
  center: [33.775, 26.047]
  size: [0.726, 0.961]
  yaw: 0.0
  kind: pallet
  height_m: 1.169
- type: box
  center: [34.769, 26.047]
  size: [0.792, 0.956]
  yaw: 0.0
  kind: pallet
  height_m: 0.235
- type: box
  center: [35.763, 26.047]
  size: [0.766, 0.935]
  yaw: 0.0
  kind: pallet
  height_m: 1.399
- type: box
  center: [36.758, 26.047]
  size: [0.743, 0.926]
  yaw: 0.0
  kind: pallet
  height_m: 1.018
- type: box
  center: [21.842, 24.892]
  size: [0.762, 0.92]
  yaw: 0.0
  kind: pallet
  height_m: 0.824
- type: box
  center: [23.831, 24.892]
  size: [0.725, 0.946]
  yaw: 0.0
  kind: pallet
  height_m: 1.144
- type: box
  center: [24.825, 24.892]
  size: [0.781, 0.972]
  yaw: 0.0
  kind: pallet
  height_m: 0.914
- type: box
  center: [25.82, 24.892]
  size: [0.77, 0.938]
  yaw: 0.0
  kind: pallet
  height_m: 0.533
- type: box
  center: [26.814, 24.892]
  size: [0.781, 0.952]
  yaw: 0.0
  kind: pallet
  height_m: 1.108
- type: box
  center: [27.808, 24.892]
  size: [0.751, 0.916]
  yaw: 0.0
  kind: pallet
  height_m: 0.801
- type: box
  center: [28.803, 24.892]
  size: [0.72, 0.922]
  yaw: 0.0
  kind: pallet
  height_m: 1.096
- type: box
  center: [29.797, 24.892]
  size: [0.754, 0.962]
  yaw: 0.0
  kind: pallet
  height_m: 1.307
- type: box
  center: [30.792, 24.892]
  size: [0.717, 0.967]
  yaw: 0.0
  kind: pallet
  height_m: 0.376
- type: box
  center: [33.775, 24.892]
  size: [0.775, 0.978]
  yaw: 0.0
  kind: pallet
  height_m: 1.096
- type: box
  center: [35.763, 24.892]
  size: [0.769, 0.983]
  yaw: 0.0
  kind: pallet
  height_m: 0.321
- type: box
  center: [36.758, 24.892]
  size: [0.732, 0.97]
  yaw: 0.0
  kind: pallet
  height_m: 0.759
- type: box
  center: [2.745, 22.225]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [3.739, 22.225]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [4.734, 22.225]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [5.728, 22.225]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [6.722, 22.225]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [7.717, 22.225]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [8.711, 22.225]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [9.706, 22.225]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [10.7, 22.225]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [11.694, 22.225]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [12.689, 22.225]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [13.683, 22.225]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [14.677, 22.225]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [15.672, 22.225]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [16.666, 22.225]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [17.661, 22.225]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [18.655, 22.225]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [2.745, 21.07]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [3.739, 21.07]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [4.734, 21.07]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [5.728, 21.07]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [6.722, 21.07]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [7.717, 21.07]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [8.711, 21.07]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [9.706, 21.07]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [10.7, 21.07]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [11.694, 21.07]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [12.689, 21.07]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [13.683, 21.07]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [14.677, 21.07]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [15.672, 21.07]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [16.666, 21.07]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [17.661, 21.07]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [18.655, 21.07]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [2.745, 19.915]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [3.739, 19.915]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [4.734, 19.915]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [5.728, 19.915]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [6.722, 19.915]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [7.717, 19.915]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [8.711, 19.915]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [9.706, 19.915]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [10.7, 19.915]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [11.694, 19.915]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [12.689, 19.915]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [13.683, 19.915]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [14.677, 19.915]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [15.672, 19.915]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [16.666, 19.915]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [17.661, 19.915]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [18.655, 19.915]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [3.242, 21.647]
  size: [0.752, 0.946]
  yaw: 0.0
  kind: pallet
  height_m: 0.616
- type: box
  center: [4.237, 21.647]
  size: [0.714, 0.92]
  yaw: 0.0
  kind: pallet
  height_m: 0.761
- type: box
  center: [5.231, 21.647]
  size: [0.753, 0.947]
  yaw: 0.0
  kind: pallet
  height_m: 1.349
- type: box
  center: [6.225, 21.647]
  size: [0.77, 0.919]
  yaw: 0.0
  kind: pallet
  height_m: 0.978
- type: box
  center: [7.22, 21.647]
  size: [0.75, 0.928]
  yaw: 0.0
  kind: pallet
  height_m: 0.878
- type: box
  center: [8.214, 21.647]
  size: [0.768, 0.934]
  yaw: 0.0
  kind: pallet
  height_m: 0.868
- type: box
  center: [9.208, 21.647]
  size: [0.772, 0.933]
  yaw: 0.0
  kind: pallet
  height_m: 0.274
- type: box
  center: [10.203, 21.647]
  size: [0.749, 0.964]
  yaw: 0.0
  kind: pallet
  height_m: 1.023
- type: box
  center: [11.197, 21.647]
  size: [0.711, 0.932]
  yaw: 0.0
  kind: pallet
  height_m: 1.251
- type: box
  center: [14.18, 21.647]
  size: [0.794, 0.949]
  yaw: 0.0
  kind: pallet
  height_m: 0.572
- type: box
  center: [16.169, 21.647]
  size: [0.8, 0.93]
  yaw: 0.0
  kind: pallet
  height_m: 1.376
- type: box
  center: [17.163, 21.647]
  size: [0.717, 0.935]
  yaw: 0.0
  kind: pallet
  height_m: 1.144
- type: box
  center: [10.203, 20.492]
  size: [0.803, 0.967]
  yaw: 0.0
  kind: pallet
  height_m: 0.208
- type: box
  center: [12.192, 20.492]
  size: [0.717, 0.978]
  yaw: 0.0
  kind: pallet
  height_m: 1.127
- type: box
  center: [13.186, 20.492]
  size: [0.711, 0.96]
  yaw: 0.0
  kind: pallet
  height_m: 0.534
- type: box
  center: [14.18, 20.492]
  size: [0.734, 0.924]
  yaw: 0.0
  kind: pallet
  height_m: 1.003
- type: box
  center: [15.175, 20.492]
  size: [0.767, 0.951]
  yaw: 0.0
  kind: pallet
  height_m: 0.527
- type: box
  center: [21.345, 22.225]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [22.339, 22.225]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [23.334, 22.225]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [24.328, 22.225]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [25.322, 22.225]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [26.317, 22.225]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [27.311, 22.225]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [28.306, 22.225]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [29.3, 22.225]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [30.294, 22.225]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [31.289, 22.225]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [32.283, 22.225]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [33.278, 22.225]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [34.272, 22.225]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [35.266, 22.225]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [36.261, 22.225]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [37.255, 22.225]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [21.345, 21.07]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [22.339, 21.07]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [23.334, 21.07]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [24.328, 21.07]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [25.322, 21.07]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [26.317, 21.07]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [27.311, 21.07]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [28.306, 21.07]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [29.3, 21.07]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [30.294, 21.07]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [31.289, 21.07]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [32.283, 21.07]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [33.278, 21.07]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [34.272, 21.07]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [35.266, 21.07]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [36.261, 21.07]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [37.255, 21.07]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [21.345, 19.915]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [22.339, 19.915]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [23.334, 19.915]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [24.328, 19.915]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [25.322, 19.915]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [26.317, 19.915]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [27.311, 19.915]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [28.306, 19.915]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [29.3, 19.915]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [30.294, 19.915]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [31.289, 19.915]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [32.283, 19.915]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [33.278, 19.915]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [34.272, 19.915]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [35.266, 19.915]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [36.261, 19.915]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [37.255, 19.915]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [21.842, 21.647]
  size: [0.751, 0.969]
  yaw: 0.0
  kind: pallet
  height_m: 0.587
- type: box
  center: [23.831, 21.647]
  size: [0.736, 0.968]
  yaw: 0.0
  kind: pallet
  height_m: 1.152
- type: box
  center: [24.825, 21.647]
  size: [0.716, 0.981]
  yaw: 0.0
  kind: pallet
  height_m: 0.456
- type: box
  center: [26.814, 21.647]
  size: [0.788, 0.974]
  yaw: 0.0
  kind: pallet
  height_m: 0.828
- type: box
  center: [27.808, 21.647]
  size: [0.714, 0.933]
  yaw: 0.0
  kind: pallet
  height_m: 0.788
- type: box
  center: [29.797, 21.647]
  size: [0.761, 0.928]
  yaw: 0.0
  kind: pallet
  height_m: 1.283
- type: box
  center: [30.792, 21.647]
  size: [0.772, 0.931]
  yaw: 0.0
  kind: pallet
  height_m: 0.544
- type: box
  center: [31.786, 21.647]
  size: [0.795, 0.926]
  yaw: 0.0
  kind: pallet
  height_m: 0.332
- type: box
  center: [33.775, 21.647]
  size: [0.778, 0.92]
  yaw: 0.0
  kind: pallet
  height_m: 0.344
- type: box
  center: [35.763, 21.647]
  size: [0.722, 0.962]
  yaw: 0.0
  kind: pallet
  height_m: 0.847
- type: box
  center: [21.842, 20.492]
  size: [0.766, 0.922]
  yaw: 0.0
  kind: pallet
  height_m: 0.517
- type: box
  center: [28.803, 20.492]
  size: [0.71, 0.956]
  yaw: 0.0
  kind: pallet
  height_m: 0.842
- type: box
  center: [30.792, 20.492]
  size: [0.709, 0.939]
  yaw: 0.0
  kind: pallet
  height_m: 0.837
- type: box
  center: [31.786, 20.492]
  size: [0.731, 0.94]
  yaw: 0.0
  kind: pallet
  height_m: 1.338
- type: box
  center: [33.775, 20.492]
  size: [0.742, 0.975]
  yaw: 0.0
  kind: pallet
  height_m: 0.473
- type: box
  center: [2.745, 17.825]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [3.739, 17.825]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [4.734, 17.825]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [5.728, 17.825]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [6.722, 17.825]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [7.717, 17.825]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [8.711, 17.825]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [9.706, 17.825]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [10.7, 17.825]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [11.694, 17.825]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [12.689, 17.825]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [13.683, 17.825]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [14.677, 17.825]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [15.672, 17.825]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [16.666, 17.825]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [17.661, 17.825]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [18.655, 17.825]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [2.745, 16.67]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [3.739, 16.67]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [4.734, 16.67]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [5.728, 16.67]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [6.722, 16.67]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [7.717, 16.67]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [8.711, 16.67]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [9.706, 16.67]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [10.7, 16.67]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [11.694, 16.67]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [12.689, 16.67]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [13.683, 16.67]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [14.677, 16.67]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [15.672, 16.67]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [16.666, 16.67]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [17.661, 16.67]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [18.655, 16.67]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [2.745, 15.515]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [3.739, 15.515]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [4.734, 15.515]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [5.728, 15.515]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [6.722, 15.515]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [7.717, 15.515]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [8.711, 15.515]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [9.706, 15.515]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [10.7, 15.515]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [11.694, 15.515]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [12.689, 15.515]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [13.683, 15.515]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [14.677, 15.515]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [15.672, 15.515]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [16.666, 15.515]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [17.661, 15.515]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [18.655, 15.515]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [3.242, 17.247]
  size: [0.717, 0.957]
  yaw: 0.0
  kind: pallet
  height_m: 0.237
- type: box
  center: [4.237, 17.247]
  size: [0.744, 0.959]
  yaw: 0.0
  kind: pallet
  height_m: 0.621
- type: box
  center: [6.225, 17.247]
  size: [0.709, 0.967]
  yaw: 0.0
  kind: pallet
  height_m: 0.318
- type: box
  center: [9.208, 17.247]
  size: [0.78, 0.946]
  yaw: 0.0
  kind: pallet
  height_m: 1.185
- type: box
  center: [12.192, 17.247]
  size: [0.739, 0.932]
  yaw: 0.0
  kind: pallet
  height_m: 0.294
- type: box
  center: [14.18, 17.247]
  size: [0.759, 0.95]
  yaw: 0.0
  kind: pallet
  height_m: 1.079
- type: box
  center: [17.163, 17.247]
  size: [0.779, 0.949]
  yaw: 0.0
  kind: pallet
  height_m: 0.344
- type: box
  center: [18.158, 17.247]
  size: [0.733, 0.975]
  yaw: 0.0
  kind: pallet
  height_m: 0.949
- type: box
  center: [5.231, 16.092]
  size: [0.758, 0.946]
  yaw: 0.0
  kind: pallet
  height_m: 0.614
- type: box
  center: [6.225, 16.092]
  size: [0.709, 0.974]
  yaw: 0.0
  kind: pallet
  height_m: 1.219
- type: box
  center: [8.214, 16.092]
  size: [0.767, 0.948]
  yaw: 0.0
  kind: pallet
  height_m: 1.285
- type: box
  center: [9.208, 16.092]
  size: [0.715, 0.981]
  yaw: 0.0
  kind: pallet
  height_m: 0.559
- type: box
  center: [10.203, 16.092]
  size: [0.707, 0.918]
  yaw: 0.0
  kind: pallet
  height_m: 0.72
- type: box
  center: [12.192, 16.092]
  size: [0.749, 0.961]
  yaw: 0.0
  kind: pallet
  height_m: 0.862
- type: box
  center: [13.186, 16.092]
  size: [0.738, 0.951]
  yaw: 0.0
  kind: pallet
  height_m: 0.791
- type: box
  center: [15.175, 16.092]
  size: [0.753, 0.935]
  yaw: 0.0
  kind: pallet
  height_m: 0.959
- type: box
  center: [16.169, 16.092]
  size: [0.738, 0.971]
  yaw: 0.0
  kind: pallet
  height_m: 0.978
- type: box
  center: [21.345, 17.825]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [22.339, 17.825]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [23.334, 17.825]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [24.328, 17.825]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [25.322, 17.825]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [26.317, 17.825]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [27.311, 17.825]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [28.306, 17.825]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [29.3, 17.825]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [30.294, 17.825]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [31.289, 17.825]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [32.283, 17.825]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [33.278, 17.825]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [34.272, 17.825]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [35.266, 17.825]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [36.261, 17.825]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [37.255, 17.825]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [21.345, 16.67]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [22.339, 16.67]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [23.334, 16.67]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [24.328, 16.67]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [25.322, 16.67]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [26.317, 16.67]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [27.311, 16.67]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [28.306, 16.67]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [29.3, 16.67]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [30.294, 16.67]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [31.289, 16.67]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [32.283, 16.67]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [33.278, 16.67]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [34.272, 16.67]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [35.266, 16.67]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [36.261, 16.67]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [37.255, 16.67]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [21.345, 15.515]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [22.339, 15.515]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [23.334, 15.515]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [24.328, 15.515]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [25.322, 15.515]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [26.317, 15.515]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [27.311, 15.515]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [28.306, 15.515]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [29.3, 15.515]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [30.294, 15.515]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [31.289, 15.515]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [32.283, 15.515]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [33.278, 15.515]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [34.272, 15.515]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [35.266, 15.515]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [36.261, 15.515]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [37.255, 15.515]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [22.837, 17.247]
  size: [0.705, 0.923]
  yaw: 0.0
  kind: pallet
  height_m: 0.837
- type: box
  center: [23.831, 17.247]
  size: [0.711, 0.945]
  yaw: 0.0
  kind: pallet
  height_m: 0.375
- type: box
  center: [24.825, 17.247]
  size: [0.793, 0.951]
  yaw: 0.0
  kind: pallet
  height_m: 0.516
- type: box
  center: [25.82, 17.247]
  size: [0.728, 0.963]
  yaw: 0.0
  kind: pallet
  height_m: 1.348
- type: box
  center: [27.808, 17.247]
  size: [0.775, 0.975]
  yaw: 0.0
  kind: pallet
  height_m: 0.622
- type: box
  center: [29.797, 17.247]
  size: [0.747, 0.97]
  yaw: 0.0
  kind: pallet
  height_m: 0.399
- type: box
  center: [30.792, 17.247]
  size: [0.775, 0.942]
  yaw: 0.0
  kind: pallet
  height_m: 0.51
- type: box
  center: [33.775, 17.247]
  size: [0.708, 0.92]
  yaw: 0.0
  kind: pallet
  height_m: 0.444
- type: box
  center: [36.758, 17.247]
  size: [0.768, 0.918]
  yaw: 0.0
  kind: pallet
  height_m: 0.911
- type: box
  center: [22.837, 16.092]
  size: [0.74, 0.947]
  yaw: 0.0
  kind: pallet
  height_m: 1.152
- type: box
  center: [23.831, 16.092]
  size: [0.801, 0.928]
  yaw: 0.0
  kind: pallet
  height_m: 1.269
- type: box
  center: [24.825, 16.092]
  size: [0.717, 0.952]
  yaw: 0.0
  kind: pallet
  height_m: 0.29
- type: box
  center: [25.82, 16.092]
  size: [0.787, 0.948]
  yaw: 0.0
  kind: pallet
  height_m: 1.395
- type: box
  center: [26.814, 16.092]
  size: [0.736, 0.964]
  yaw: 0.0
  kind: pallet
  height_m: 0.361
- type: box
  center: [29.797, 16.092]
  size: [0.779, 0.947]
  yaw: 0.0
  kind: pallet
  height_m: 1.094
- type: box
  center: [30.792, 16.092]
  size: [0.799, 0.966]
  yaw: 0.0
  kind: pallet
  height_m: 0.877
- type: box
  center: [32.78, 16.092]
  size: [0.733, 0.942]
  yaw: 0.0
  kind: pallet
  height_m: 0.596
- type: box
  center: [34.769, 16.092]
  size: [0.755, 0.931]
  yaw: 0.0
  kind: pallet
  height_m: 0.575
- type: box
  center: [2.745, 13.425]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [3.739, 13.425]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [4.734, 13.425]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [5.728, 13.425]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [6.722, 13.425]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [7.717, 13.425]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [8.711, 13.425]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [9.706, 13.425]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [10.7, 13.425]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [11.694, 13.425]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [12.689, 13.425]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [13.683, 13.425]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [14.677, 13.425]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [15.672, 13.425]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [16.666, 13.425]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [17.661, 13.425]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [18.655, 13.425]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [2.745, 12.27]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [3.739, 12.27]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [4.734, 12.27]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [5.728, 12.27]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [6.722, 12.27]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [7.717, 12.27]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [8.711, 12.27]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [9.706, 12.27]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [10.7, 12.27]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [11.694, 12.27]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [12.689, 12.27]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [13.683, 12.27]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [14.677, 12.27]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [15.672, 12.27]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [16.666, 12.27]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [17.661, 12.27]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [18.655, 12.27]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [2.745, 11.115]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [3.739, 11.115]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [4.734, 11.115]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [5.728, 11.115]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [6.722, 11.115]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [7.717, 11.115]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [8.711, 11.115]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [9.706, 11.115]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [10.7, 11.115]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [11.694, 11.115]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [12.689, 11.115]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [13.683, 11.115]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [14.677, 11.115]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [15.672, 11.115]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [16.666, 11.115]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [17.661, 11.115]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [18.655, 11.115]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [3.242, 12.847]
  size: [0.762, 0.965]
  yaw: 0.0
  kind: pallet
  height_m: 0.479
- type: box
  center: [5.231, 12.847]
  size: [0.753, 0.934]
  yaw: 0.0
  kind: pallet
  height_m: 0.458
- type: box
  center: [6.225, 12.847]
  size: [0.718, 0.925]
  yaw: 0.0
  kind: pallet
  height_m: 0.607
- type: box
  center: [8.214, 12.847]
  size: [0.784, 0.935]
  yaw: 0.0
  kind: pallet
  height_m: 0.357
- type: box
  center: [9.208, 12.847]
  size: [0.74, 0.967]
  yaw: 0.0
  kind: pallet
  height_m: 0.208
- type: box
  center: [11.197, 12.847]
  size: [0.778, 0.949]
  yaw: 0.0
  kind: pallet
  height_m: 1.199
- type: box
  center: [12.192, 12.847]
  size: [0.751, 0.93]
  yaw: 0.0
  kind: pallet
  height_m: 1.362
- type: box
  center: [15.175, 12.847]
  size: [0.781, 0.978]
  yaw: 0.0
  kind: pallet
  height_m: 0.526
- type: box
  center: [16.169, 12.847]
  size: [0.723, 0.918]
  yaw: 0.0
  kind: pallet
  height_m: 0.333
- type: box
  center: [4.237, 11.692]
  size: [0.745, 0.937]
  yaw: 0.0
  kind: pallet
  height_m: 0.221
- type: box
  center: [5.231, 11.692]
  size: [0.732, 0.949]
  yaw: 0.0
  kind: pallet
  height_m: 1.014
- type: box
  center: [6.225, 11.692]
  size: [0.785, 0.93]
  yaw: 0.0
  kind: pallet
  height_m: 0.662
- type: box
  center: [9.208, 11.692]
  size: [0.793, 0.95]
  yaw: 0.0
  kind: pallet
  height_m: 0.982
- type: box
  center: [10.203, 11.692]
  size: [0.753, 0.932]
  yaw: 0.0
  kind: pallet
  height_m: 1.238
- type: box
  center: [11.197, 11.692]
  size: [0.731, 0.97]
  yaw: 0.0
  kind: pallet
  height_m: 0.771
- type: box
  center: [13.186, 11.692]
  size: [0.743, 0.966]
  yaw: 0.0
  kind: pallet
  height_m: 0.947
- type: box
  center: [15.175, 11.692]
  size: [0.792, 0.958]
  yaw: 0.0
  kind: pallet
  height_m: 1.145
- type: box
  center: [16.169, 11.692]
  size: [0.726, 0.927]
  yaw: 0.0
  kind: pallet
  height_m: 1.305
- type: box
  center: [21.345, 13.425]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [22.339, 13.425]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [23.334, 13.425]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [24.328, 13.425]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [25.322, 13.425]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [26.317, 13.425]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [27.311, 13.425]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [28.306, 13.425]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [29.3, 13.425]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [30.294, 13.425]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [31.289, 13.425]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [32.283, 13.425]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [33.278, 13.425]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [34.272, 13.425]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [35.266, 13.425]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [36.261, 13.425]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [37.255, 13.425]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [21.345, 12.27]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [22.339, 12.27]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [23.334, 12.27]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [24.328, 12.27]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [25.322, 12.27]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [26.317, 12.27]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [27.311, 12.27]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [28.306, 12.27]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [29.3, 12.27]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [30.294, 12.27]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [31.289, 12.27]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [32.283, 12.27]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [33.278, 12.27]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [34.272, 12.27]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [35.266, 12.27]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [36.261, 12.27]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [37.255, 12.27]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [21.345, 11.115]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [22.339, 11.115]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [23.334, 11.115]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [24.328, 11.115]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [25.322, 11.115]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [26.317, 11.115]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [27.311, 11.115]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [28.306, 11.115]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [29.3, 11.115]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [30.294, 11.115]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [31.289, 11.115]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [32.283, 11.115]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [33.278, 11.115]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [34.272, 11.115]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [35.266, 11.115]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [36.261, 11.115]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [37.255, 11.115]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [27.808, 12.847]
  size: [0.801, 0.92]
  yaw: 0.0
  kind: pallet
  height_m: 0.662
- type: box
  center: [31.786, 12.847]
  size: [0.779, 0.968]
  yaw: 0.0
  kind: pallet
  height_m: 1.064
- type: box
  center: [32.78, 12.847]
  size: [0.705, 0.923]
  yaw: 0.0
  kind: pallet
  height_m: 1.361
- type: box
  center: [33.775, 12.847]
  size: [0.784, 0.932]
  yaw: 0.0
  kind: pallet
  height_m: 0.977
- type: box
  center: [34.769, 12.847]
  size: [0.766, 0.984]
  yaw: 0.0
  kind: pallet
  height_m: 1.374
- type: box
  center: [35.763, 12.847]
  size: [0.724, 0.953]
  yaw: 0.0
  kind: pallet
  height_m: 1.069
- type: box
  center: [36.758, 12.847]
  size: [0.752, 0.952]
  yaw: 0.0
  kind: pallet
  height_m: 1.04
- type: box
  center: [21.842, 11.692]
  size: [0.711, 0.916]
  yaw: 0.0
  kind: pallet
  height_m: 0.451
- type: box
  center: [22.837, 11.692]
  size: [0.751, 0.954]
  yaw: 0.0
  kind: pallet
  height_m: 0.972
- type: box
  center: [28.803, 11.692]
  size: [0.79, 0.966]
  yaw: 0.0
  kind: pallet
  height_m: 0.921
- type: box
  center: [29.797, 11.692]
  size: [0.778, 0.937]
  yaw: 0.0
  kind: pallet
  height_m: 1.165
- type: box
  center: [30.792, 11.692]
  size: [0.71, 0.931]
  yaw: 0.0
  kind: pallet
  height_m: 0.621
- type: box
  center: [32.78, 11.692]
  size: [0.726, 0.921]
  yaw: 0.0
  kind: pallet
  height_m: 1.153
- type: box
  center: [33.775, 11.692]
  size: [0.71, 0.961]
  yaw: 0.0
  kind: pallet
  height_m: 0.912
- type: box
  center: [34.769, 11.692]
  size: [0.77, 0.964]
  yaw: 0.0
  kind: pallet
  height_m: 0.213
- type: box
  center: [2.745, 9.025]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [3.739, 9.025]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [4.734, 9.025]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [5.728, 9.025]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [6.722, 9.025]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [7.717, 9.025]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [8.711, 9.025]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [9.706, 9.025]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [10.7, 9.025]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [11.694, 9.025]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [12.689, 9.025]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [13.683, 9.025]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [14.677, 9.025]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [15.672, 9.025]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [16.666, 9.025]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [17.661, 9.025]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [18.655, 9.025]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [2.745, 7.87]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [3.739, 7.87]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [4.734, 7.87]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [5.728, 7.87]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [6.722, 7.87]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [7.717, 7.87]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [8.711, 7.87]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [9.706, 7.87]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [10.7, 7.87]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [11.694, 7.87]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [12.689, 7.87]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [13.683, 7.87]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [14.677, 7.87]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [15.672, 7.87]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [16.666, 7.87]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [17.661, 7.87]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [18.655, 7.87]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [2.745, 6.715]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [3.739, 6.715]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [4.734, 6.715]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [5.728, 6.715]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [6.722, 6.715]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [7.717, 6.715]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [8.711, 6.715]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [9.706, 6.715]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [10.7, 6.715]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [11.694, 6.715]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [12.689, 6.715]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [13.683, 6.715]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [14.677, 6.715]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [15.672, 6.715]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [16.666, 6.715]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [17.661, 6.715]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [18.655, 6.715]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [4.237, 8.447]
  size: [0.707, 0.935]
  yaw: 0.0
  kind: pallet
  height_m: 1.101
- type: box
  center: [5.231, 8.447]
  size: [0.712, 0.932]
  yaw: 0.0
  kind: pallet
  height_m: 1.051
- type: box
  center: [6.225, 8.447]
  size: [0.751, 0.983]
  yaw: 0.0
  kind: pallet
  height_m: 0.399
- type: box
  center: [8.214, 8.447]
  size: [0.723, 0.928]
  yaw: 0.0
  kind: pallet
  height_m: 0.262
- type: box
  center: [9.208, 8.447]
  size: [0.736, 0.953]
  yaw: 0.0
  kind: pallet
  height_m: 1.247
- type: box
  center: [13.186, 8.447]
  size: [0.767, 0.985]
  yaw: 0.0
  kind: pallet
  height_m: 1.029
- type: box
  center: [14.18, 8.447]
  size: [0.769, 0.984]
  yaw: 0.0
  kind: pallet
  height_m: 0.265
- type: box
  center: [16.169, 8.447]
  size: [0.744, 0.959]
  yaw: 0.0
  kind: pallet
  height_m: 0.818
- type: box
  center: [18.158, 8.447]
  size: [0.767, 0.922]
  yaw: 0.0
  kind: pallet
  height_m: 0.701
- type: box
  center: [5.231, 7.292]
  size: [0.78, 0.931]
  yaw: 0.0
  kind: pallet
  height_m: 1.043
- type: box
  center: [6.225, 7.292]
  size: [0.781, 0.971]
  yaw: 0.0
  kind: pallet
  height_m: 1.127
- type: box
  center: [8.214, 7.292]
  size: [0.787, 0.936]
  yaw: 0.0
  kind: pallet
  height_m: 0.759
- type: box
  center: [10.203, 7.292]
  size: [0.775, 0.961]
  yaw: 0.0
  kind: pallet
  height_m: 0.829
- type: box
  center: [12.192, 7.292]
  size: [0.8, 0.953]
  yaw: 0.0
  kind: pallet
  height_m: 1.153
- type: box
  center: [15.175, 7.292]
  size: [0.756, 0.918]
  yaw: 0.0
  kind: pallet
  height_m: 1.236
- type: box
  center: [16.169, 7.292]
  size: [0.758, 0.967]
  yaw: 0.0
  kind: pallet
  height_m: 0.583
- type: box
  center: [21.345, 9.025]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [22.339, 9.025]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [23.334, 9.025]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [24.328, 9.025]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [25.322, 9.025]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [26.317, 9.025]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [27.311, 9.025]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [28.306, 9.025]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [29.3, 9.025]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [30.294, 9.025]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [31.289, 9.025]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [32.283, 9.025]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [33.278, 9.025]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [34.272, 9.025]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [35.266, 9.025]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [36.261, 9.025]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [37.255, 9.025]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [21.345, 7.87]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [22.339, 7.87]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [23.334, 7.87]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [24.328, 7.87]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [25.322, 7.87]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [26.317, 7.87]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [27.311, 7.87]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [28.306, 7.87]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [29.3, 7.87]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [30.294, 7.87]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [31.289, 7.87]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [32.283, 7.87]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [33.278, 7.87]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [34.272, 7.87]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [35.266, 7.87]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [36.261, 7.87]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [37.255, 7.87]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [21.345, 6.715]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [22.339, 6.715]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [23.334, 6.715]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [24.328, 6.715]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [25.322, 6.715]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [26.317, 6.715]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [27.311, 6.715]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [28.306, 6.715]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [29.3, 6.715]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [30.294, 6.715]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [31.289, 6.715]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [32.283, 6.715]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [33.278, 6.715]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [34.272, 6.715]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [35.266, 6.715]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [36.261, 6.715]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [37.255, 6.715]
  size: [0.09, 0.09]
  yaw: 0.0
  kind: rack
  height_m: 2.5
- type: box
  center: [22.837, 8.447]
  size: [0.72, 0.949]
  yaw: 0.0
  kind: pallet
  height_m: 1.323
- type: box
  center: [25.82, 8.447]
  size: [0.76, 0.928]
  yaw: 0.0
  kind: pallet
  height_m: 0.731
- type: box
  center: [27.808, 8.447]
  size: [0.728, 0.981]
  yaw: 0.0
  kind: pallet
  height_m: 1.087
- type: box
  center: [28.803, 8.447]
  size: [0.71, 0.933]
  yaw: 0.0
  kind: pallet
  height_m: 1.127
- type: box
  center: [31.786, 8.447]
  size: [0.732, 0.924]
  yaw: 0.0
  kind: pallet
  height_m: 0.319
- type: box
  center: [33.775, 8.447]
  size: [0.742, 0.97]
  yaw: 0.0
  kind: pallet
  height_m: 0.687
- type: box
  center: [35.763, 8.447]
  size: [0.73, 0.975]
  yaw: 0.0
  kind: pallet
  height_m: 0.216
- type: box
  center: [23.831, 7.292]
  size: [0.735, 0.922]
  yaw: 0.0
  kind: pallet
  height_m: 1.167
- type: box
  center: [25.82, 7.292]
  size: [0.719, 0.978]
  yaw: 0.0
  kind: pallet
  height_m: 1.267
- type: box
  center: [26.814, 7.292]
  size: [0.741, 0.975]
  yaw: 0.0
  kind: pallet
  height_m: 0.253
- type: box
  center: [28.803, 7.292]
  size: [0.772, 0.942]
  yaw: 0.0
  kind: pallet
  height_m: 1.063
- type: box
  center: [29.797, 7.292]
  size: [0.722, 0.952]
  yaw: 0.0
  kind: pallet
  height_m: 1.378
- type: box
  center: [32.78, 7.292]
  size: [0.759, 0.984]
  yaw: 0.0
  kind: pallet
  height_m: 0.83
- type: box
  center: [3.831, 1.892]
  size: [0.951, 0.833]
  yaw: 0.0
  kind: pallet
  height_m: 1.2
- type: box
  center: [14.739, 3.199]
  size: [0.882, 0.811]
  yaw: 0.0
  kind: pallet
  height_m: 1.2
- type: box
  center: [14.032, 0.731]
  size: [0.853, 1.125]
  yaw: 0.0
  kind: pallet
  height_m: 1.2
- type: box
  center: [7.295, 1.797]
  size: [1.159, 0.814]
  yaw: 0.0
  kind: pallet
  height_m: 1.2
- type: box
  center: [20.461, 2.04]
  size: [0.987, 0.821]
  yaw: 0.0
  kind: pallet
  height_m: 1.2
- type: box
  center: [37.676, 3.219]
  size: [1.046, 0.893]
  yaw: 0.0
  kind: pallet
  height_m: 1.2
- type: box
  center: [23.956, 3.124]
  size: [0.941, 1.008]
  yaw: 0.0
  kind: pallet
  height_m: 1.2
- type: box
  center: [27.788, 3.271]
  size: [1.101, 0.846]
  yaw: 0.0
  kind: pallet
  height_m: 1.2
- type: box
  center: [34.989, 1.82]
  size: [1.051, 0.896]
  yaw: 0.0
  kind: pallet
  height_m: 1.2
- type: box
  center: [32.291, 1.922]
  size: [0.876, 0.804]
  yaw: 0.0
  kind: pallet
  height_m: 1.2
- type: box
  center: [11.137, 1.734]
  size: [0.845, 0.867]
  yaw: 0.0
  kind: pallet
  height_m: 1.2
- type: box
  center: [17.577, 2.016]
  size: [0.846, 0.913]
  yaw: 0.0
  kind: pallet
  height_m: 1.2
- type: box
  center: [29.834, 0.587]
  size: [0.942, 0.859]
  yaw: 0.0
  kind: pallet
  height_m: 1.2
- type: box
  center: [25.647, 0.61]
  size: [0.808, 0.911]
  yaw: 0.0
  kind: pallet
  height_m: 1.2
rooms:
- name: warehouse
  theme: warehouse
  region:
  - [0.4, 0.4]
  - [39.6, 0.4]
  - [39.6, 29.6]
  - [0.4, 29.6]
spawns:
- pose: [27.2, 1.8, -1.5113]
  room: warehouse
- pose: [20.0, 4.2, -0.4867]
  room: warehouse
- pose: [30.8, 4.2, -1.2854]
  room: warehouse
- pose: [22.4, 10.2, 0.9494]
  room: warehouse
- pose: [24.8, 10.2, 2.8382]
  room: warehouse
- pose: [38.0, 10.2, -2.1771]
  room: warehouse
- pose: [24.8, 18.6, 0.1128]
  room: warehouse
- pose: [6.8, 23.4, 1.1158]
  room: warehouse

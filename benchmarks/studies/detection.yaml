# detection (benchmarks/studies/detection.py): the shipped detectors beside the thesis' simulation rows.
full:
  seeds: [1000, 1001]       # never used in training
  minutes: 1.5              # per seed, 10 Hz: 900 frames
  wide_seeds: [1000, 1001, 1002, 1003, 1004, 1005, 1006, 1007, 1008, 1009]   # the tracked warehouse rows again
quick:
  seeds: [1000]
  minutes: 0.2
  wide_seeds: [1001]
targets:                    # ROW_METRIC -> the figure this study sets out to reach
  cls_wh_ekf_precision: ">= 95%"
  cls_wh_ekf_recall: ">= 90%"
  cls_wh_ekf_pos_error_m: "<= 0.07 m"
  dyn_lstm_wh_ekf_precision: ">= 95%"
  dyn_lstm_wh_ekf_recall: ">= 90%"
  dyn_map_mr_ekf_precision: ">= 98.5%"
  dyn_map_mr_ekf_recall: ">= 98.5%"
  points_wh_ekf_track_precision: ">= 97%"      # CLS-POINTS, its shipped EKF weights (also ahead of geom's F1)
  points_wh_ekf_track_recall: ">= 97%"
  points_wh_ekf_track_pos_error_m: "<= 0.03 m"
  points_wh_ekf_track_ap_0.3: ">= 0.95"
  points_wh10_ekf_track_precision: ">= 97%"    # the same on ten seeds
  points_wh10_ekf_track_recall: ">= 97%"

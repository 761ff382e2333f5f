# localization (benchmarks/localization.py): EKF consistency, accuracy, associations, cost.
full:
  world: machine_room
  fleet: [raw, cob]        # raw_0 is judged
  runs: 20
  seconds: 60.0
  timing_seconds: 60.0
quick:
  runs: 10
  seconds: 10.0
  timing_seconds: 10.0
targets:             # summary key -> the figure this study sets out to reach (the NEES: its 95% band)
  ekf_us_per_robot_scan: "<= 200"

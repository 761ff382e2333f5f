# localization (benchmarks/studies/localization.py): EKF consistency, accuracy, associations, cost.
full:
  world: machine_room
  fleet: [raw, cob]        # raw_0 is judged
  runs: 20
  seconds: 60.0
  timing_seconds: 60.0
  preset: default          # --preset NAME replaces it; a preset with field errors runs the field setup:
  field_runs: 20           # the warehouse with warehouse-mixed's fleet, seeds 0..field_runs-1
  field_seconds: 60.0
quick:
  runs: 10
  seconds: 10.0
  timing_seconds: 10.0
  field_runs: 4
targets:             # summary key -> the figure this study sets out to reach (the NEES: its 95% band)
  ekf_us_per_robot_scan: "<= 200"

# gridmap (benchmarks/studies/gridmap.py): grid-map building speed, one core.
full:
  world: machine_room
  fleet: [cob, raw]
  seed: 0
  steps: 60            # fused scans of both robots over 60 steps, cycled through
  calls: 1000          # the Bresenham reference gets calls / 100
  repeats: 7
  record_minutes: 1.0
quick:
  steps: 15
  calls: 200
  repeats: 3
  record_minutes: 0.2
targets:             # summary key -> the figure this study sets out to reach
  binary_per_s: ">= 30,000"
  raytraced_per_s: ">= 5,000"
  accumulated_per_s: ">= 10,000"
  static_crop_per_s: ">= 5,000"
  record_samples_per_s: ">= 250"

# sim-speed (benchmarks/studies/sim_speed.py): ray casting and world stepping, one thread.
full:
  room_world: machine_room         # ~150 segments
  warehouse_world: warehouse       # ~3,000 segments
  fleet_scan: [cob, raw, agv, cob, raw]
  fleet_step: [raw, agv, raw, agv, raw]
  calls: 200
  repeats: 7
  pymunk_scans: 60
quick:
  calls: 20
  repeats: 3
  pymunk_scans: 10
targets:                           # summary key -> the figure this study sets out to reach
  scans_per_s: ">= 10,000"
  steps_per_s: ">= 700"
  speedup_vs_pymunk: ">= 15x"
  warehouse_cost_ratio: "<= 2x"

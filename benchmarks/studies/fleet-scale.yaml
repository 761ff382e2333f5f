# fleet-scale (benchmarks/studies/fleet_scale.py): world step cost against fleet size.
full:
  world: fulfilment_hall           # 100 x 60 m
  fleet_types: [raw, cob]          # alternating Rob@Work (2 scanners) / Care-O-bot (3)
  robots: [5, 10, 20, 50, 100, 200, 500]
  localization: [grt, ekf]
  warmup: 10
  steps: 40
  env_agents: [50, 200]
  env_steps: 10
  seed: 0
quick:
  robots: [5, 20, 50]
  warmup: 3
  steps: 8
  env_agents: [50]
  env_steps: 3
targets:                           # summary key -> the figure this study sets out to reach
  per_robot_ratio_200_grt: "<= 1.3x"
  per_robot_ratio_200_ekf: "<= 1.3x"
  realtime_100_grt: ">= 5x"
  realtime_100_ekf: ">= 3x"
  realtime_500_grt: ">= 1x"

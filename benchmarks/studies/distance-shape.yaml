# distance-shape (benchmarks/studies/distance_shape.py): detection by distance (Fig. 6.5) and by robot type
# (Table 6.15) for the shipped classifier(s) and the geom baseline on the same episodes.
full:
  world: warehouse
  localization: ekf
  seeds: [1000, 1001, 1002]
  minutes: 1.5
  models: [cls, cls-ray, cls-points, geom]
quick:
  seeds: [1000]
  minutes: 0.05

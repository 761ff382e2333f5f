# coop (benchmarks/studies/coop.py) runs in one process and reads no configuration: this file holds its targets.
targets:                                  # check name -> the figure the study sets out to reach
  corridor_ci_rmse_reduction: ">= 0.5"    # robot A's RMSE with CI at least 50% below the baseline's
  corridor_ci_no_diverged: "== 0"         # diverged runs with CI in the corridor
  twins_ci_no_diverged: "== 0"            # the same in corridor-twins
  twins_ci_wrong_below_1pct: "< 0.01"     # wrong associations with CI in corridor-twins, as a fraction

# Static (fixed-grip) test: homogeneous strain, then the crack, then free evolution.
defaults:
  - /schema/load/load@_here_
protocol: static
strain: [0.2]          # one replica per strain, all batched in one launch

# @package _global_
# Bracket the static propagation threshold epsilon_0 on the standard
# set (W = 400 is ample: the concentration factor saturates once the crack is a few L long):
#   python -m warpcrack +experiment=threshold
defaults:
  - override /load: static

experiment_name: threshold
task: threshold
lattice:
  width: 400
threshold:
  low: null                # null: 0.85 eps_c/K of the lattice (the quasi-static estimate)
  high: null               # null: 1.15 eps_c/K
  points: 6
  tolerance: 0.005
  steady_heights: 8.0      # propagates: ran 8 heights past a0, the last 4 at a steady V (null: to the edge)
  steady_tolerance: 0.05

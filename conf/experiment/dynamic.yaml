# @package _global_
# Dynamic (constant-speed) test, batched over pulling speeds, with the static reference:
#   python -m warpcrack +experiment=dynamic 'load.U=[0.001,0.01]'
defaults:
  - override /load: dynamic

experiment_name: dynamic
load:
  U: [0.001, 0.003, 0.01, 0.03, 0.1]
  strain_cap: 0.4

# @package _global_
# Static-test V(eps) curve of the multi model on the standard set:
#   python -m warpcrack +experiment=static 'load.strain=[0.2,0.25]'
defaults:
  - override /model: multi
  - override /load: static

experiment_name: static
load:
  strain: [0.16, 0.18, 0.20, 0.25, 0.30]

# @package _global_
# Static-test V(eps) curve on the standard set, for either model (model=multi | single):
#   python -m warpcrack +experiment=static 'load.strain=[0.2,0.25]'
defaults:
  - override /load: static

experiment_name: static
load:
  strain: [0.16, 0.18, 0.20, 0.25, 0.30]

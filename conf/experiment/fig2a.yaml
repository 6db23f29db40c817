# @package _global_
# Paper Fig. 2(a): single model, dynamic V(eps) at pulling speeds around U_c = E d / eta = 1.25
# (the curve shifts upwards once U is not well below U_c):
#   python -m warpcrack +experiment=fig2a
defaults:
  - override /model: single
  - override /load: dynamic

experiment_name: fig2a
lattice:
  width: 3000
load:
  U: [0.01, 0.25, 0.625, 1.25, 2.5]
  strain_cap: 0.4

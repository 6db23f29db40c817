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
analysis:
  # Near U_c the strain sweeps from eps_0 to eps_c in about one tau: the crack grows only tens
  # of columns, so V(eps) is read from the first columns on, over a short stencil.
  skip_start: 0.5
  local_window: 3

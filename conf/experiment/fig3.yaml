# @package _global_
# Paper Fig. 3(a),(d): multi model, dynamic tests from U = 0.001 to 0.1 (U_c,m = U_c / N = 0.125)
# on a W = 6000 lattice; the table gives eps_min, eps_max, Delta_min, Delta_max and c2:
#   python -m warpcrack +experiment=fig3
defaults:
  - override /model: multi
  - override /load: dynamic

experiment_name: fig3
lattice:
  width: 6000
load:
  U: [0.001, 0.003, 0.01, 0.03, 0.1]
  strain_cap: 0.4

# @package _global_
# Paper Fig. 4: the velocity jump, both models, static and dynamic tests (warpcrack/tasks/jump.py).
# The tip column vitrifies (E -> E_G = 100 E) once the applied strain reaches eps_J:
#   python -m warpcrack +experiment=jump
#   python -m warpcrack +experiment=jump 'jump.models=[multi]' jump.multi.speed_ratio=0.05
defaults:
  - override /vitrification: tip_column

experiment_name: jump
task: jump
jump:
  models: [single, multi]
  single:                  # Fig. 4(a)
    strain: 0.2            # eps_J: G_J / G_c = (0.2 / 0.32)^2 = 0.39
    speed_ratio: 0.008     # U / U_c
    width: 400             # the crack runs ~70 d before the jump
    static_strains: [0.16, 0.18, 0.25, 0.3]
  multi:                   # Fig. 4(b)
    strain: 0.22           # G_J / G_c = 0.47
    speed_ratio: 0.007     # U / U_c,m
    width: 1000            # the crack runs ~420 d before the jump
    static_strains: [0.16, 0.18, 0.2, 0.25, 0.3]
  static_width: 400
  jump_window: 10
  agreement: 0.05

# @package _global_
# How fast may a dynamic test pull and still reproduce the static one (warpcrack/advisor.py)?
# Give the material's longest relaxation time, or the lattice's eta/E, with the sample height:
#   python -m warpcrack +experiment=advise advise.tau_max=35.8 advise.height=10
#   python -m warpcrack +experiment=advise advise.eta_over_E=0.8 advise.confirm=true
experiment_name: advise
task: advise
advise:
  tau_max: null         # the material's longest relaxation time; when set it takes precedence over eta_over_E
  eta_over_E: 0.8       # the paper's standard set (eta / E = 80 / 100)
  height: 10.0          # L
  spacing: 1.0          # d
  tolerance: 0.01       # both strain bounds within 1% of the static ones
  confirm: false

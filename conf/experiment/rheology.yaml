# @package _global_
# Paper Appendix B-C (Figs. A1-A3): relaxation spectra, creep compliance, E' and E'' of both
# models, exact from the creep chain's eigenmodes, with creep tests run by the Warp kernels:
#   python -m warpcrack +experiment=rheology
#   python -m warpcrack +experiment=rheology rheology.N_max=80 'rheology.simulate=[10]'
experiment_name: rheology
task: rheology
rheology:
  N_max: 40
  plot_N: [1, 2, 5, 10, 20, 40]
  simulate: [2, 5, 10, 20]
  stress: 20.0
  creep_duration: 5.0
  rubber_deviation: 0.1
  tangent_slope: 0.5       # t_S: log-log tangent of D(t) where its slope last equals this

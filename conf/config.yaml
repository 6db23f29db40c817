# warpcrack primary config. `python -m warpcrack` runs this embedded default:
# the multi-relaxation model, static (fixed-grip) test, the paper's standard set
# (E, eta, eps_c, L, d) = (100, 80, 0.32, 10, 1), W = 1000 d, a0 = 100 d.
# Select an experiment with +experiment=NAME (conf/experiment/); the group is left out
# of this list on purpose, so that `+experiment=` adds it.
defaults:
  - config_schema
  - model: multi        # conf/model    <-> warpcrack/models/
  - lattice: standard   # conf/lattice  <-> warpcrack/lattice.py
  - load: static        # conf/load     <-> warpcrack/loading.py
  - vitrification: none # conf/vitrification <-> warpcrack/vitrification.py
  - override hydra/help: warpcrack  # conf/hydra/help: the page of --help with overrides
  - _self_

experiment_name: default

load:
  strain: [0.16, 0.18, 0.20, 0.25, 0.30]

run:                    # warpcrack/simulation.py (driver)
  device: auto          # auto | cpu | cuda | cuda:N
  max_time: 100000.0
  edge_margin: 20
  arrest_quiet_time: null
  sync_steps: 200
  progress: true
  verbose: false        # Warp's banner, CUDA driver notes and kernel-load lines

analysis:               # warpcrack/analysis.py (stationary window, in heights L)
  skip_start: 5.0
  skip_end: 3.0
  min_points: 20

output:                 # warpcrack/store.py, warpcrack/plots.py
  store: results.zarr
  plots: true
  flush_seconds: 2.0
  figure_format: png      # png | pdf | svg, for every figure

hydra:
  callbacks:
    writable_output:    # warpcrack/cli.py: an unwritable run folder is one line, not Hydra's traceback
      _target_: warpcrack.cli.WritableOutput
    sweep_summary:      # warpcrack/sweep_summary.py: a multirun's one summary, a line per job, once all have ended
      _target_: warpcrack.sweep_summary.SweepSummary
  # .hydra/ (config, hydra, overrides) is written by warpcrack/cli.py (JobRecord), not by Hydra before the task:
  # a relaunch that the folder's store refuses then changes no file there
  output_subdir: null
  job:
    name: warpcrack
    chdir: false
  run:
    dir: outputs/${now:%Y-%m-%d}/${now:%H-%M-%S.%f}_${experiment_name}
  sweep:
    dir: outputs/multirun/${now:%Y-%m-%d}/${now:%H-%M-%S.%f}_${experiment_name}
    subdir: ${hydra.job.num}

# @package hydra.launcher
# Local cores, one job per process (joblib/loky): python -m warpcrack -m hydra/launcher=local ...
# Each job batches its own replica list; keep n_jobs x (threads a job uses) within the cores.
defaults:
  - joblib
n_jobs: 2

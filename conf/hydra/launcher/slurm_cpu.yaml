# @package hydra.launcher
# A Slurm cluster, CPU jobs: python -m warpcrack -m hydra/launcher=slurm_cpu hydra.launcher.partition=NAME ...
# Warp's CPU backend runs a kernel on one thread; the single model's solves use a few more.
defaults:
  - submitit_slurm
timeout_min: 240
nodes: 1
tasks_per_node: 1
cpus_per_task: 4
mem_gb: 16
gpus_per_node: 0
partition: null
array_parallelism: 64

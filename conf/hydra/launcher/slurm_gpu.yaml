# @package hydra.launcher
# A Slurm cluster, one GPU per job: python -m warpcrack -m hydra/launcher=slurm_gpu hydra.launcher.partition=NAME ...
# run.device=auto picks the job's GPU; batch many replicas per job (load.U / load.strain lists).
defaults:
  - submitit_slurm
timeout_min: 120
nodes: 1
tasks_per_node: 1
cpus_per_task: 8
mem_gb: 32
gpus_per_node: 1
partition: null
array_parallelism: 16

# @package _global_
# Every figure of the paper from simulations, and the claims table, into one folder with
# REPRODUCTION.md (warpcrack/paper.py):
#   python -m warpcrack +experiment=paper                    # the full set (~15 min on 2 CPU cores)
#   python -m warpcrack +experiment=paper paper.quick=true   # a few minutes, loose
#   python -m warpcrack +experiment=paper paper.publish=true # also refresh REPRODUCTION.md in the repository
experiment_name: paper
task: paper
paper:
  quick: false
  publish: false
run:
  progress: false

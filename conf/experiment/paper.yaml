# @package _global_
# Every figure of the paper from simulations, and the claims table, into one folder with
# REPRODUCTION.md (warpcrack/tasks/paper.py):
#   python -m warpcrack +experiment=paper                    # the full set
#   python -m warpcrack +experiment=paper paper.quick=true   # a reduced set, checked loosely
#   python -m warpcrack +experiment=paper paper.publish=true # also refresh REPRODUCTION.md in the repository
# Wall times: docs/PERFORMANCE.md.
experiment_name: paper
task: paper
paper:
  quick: false
  publish: false
run:
  progress: false

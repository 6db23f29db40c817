# The paper's standard lattice: N = L/d = 10, W = 1000 d, a0 = 100 d.
defaults:
  - /schema/lattice/lattice@_here_
height: 10
width: 1000
spacing: 1.0
crack_length: 100
crack_row: null        # null: N // 2 (the layer between rows 5 and 6)

# Dynamic test: start unstretched with the crack, pull the top row up at constant speed U.
defaults:
  - /schema/load/load@_here_
protocol: dynamic
U: [0.001]             # one replica per speed, all batched in one launch (length per time unit)
strain_cap: 0.4        # stop a replica once U t / L reaches this (above eps_c: the sample has failed by then)

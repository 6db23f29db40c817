# The paper's velocity-jump model (Sec. III.C): once the applied strain reaches eps_J, the
# vertical springs of the crack-tip column switch from E to E_G (warpcrack/vitrification.py).
defaults:
  - /schema/vitrification/vitrification@_here_
enabled: true
strain: 0.2                  # eps_J
modulus_ratio: 100.0         # E_G / E
trigger: global              # global: applied strain >= eps_J | local: the crack-tip spring's strain >= eps_J
include_crack_spring: false  # true: the tip spring is glassy too, and the crack slows or arrests instead
zone_width: 1                # glassy columns from the tip on
revert: true                 # a column goes back to E once the tip has passed it

# No vitrification: every spring keeps the rubbery modulus E.
defaults:
  - /schema/vitrification/vitrification@_here_
enabled: false

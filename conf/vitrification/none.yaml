# No vitrification: every spring keeps the rubbery modulus E.
defaults:
  - vitrification_schema
enabled: false

# Hydra's help page for `python -m warpcrack --help KEY=VALUE ...` (the composed config with those
# overrides); `python -m warpcrack --help` alone prints the app's page (warpcrack/help.py).
app_name: warpcrack
header: |
  warpcrack: crack propagation in viscoelastic solids on 2-D spring-bead lattices, static and dynamic tests.
  The config below is composed with the overrides given; `python -m warpcrack --help` alone lists the
  experiments, config groups and main keys.
footer: |
  Powered by Hydra (https://hydra.cc); Hydra's own options: --hydra-help
template: |
  ${hydra.help.header}
  == Config ==
  $CONFIG
  ${hydra.help.footer}

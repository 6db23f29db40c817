"""Writes docs/tutorial.ipynb from the cells below (python scripts/make_tutorial.py), so that it is reviewed as code."""
from pathlib import Path

import nbformat as nbf

cells = [
("md", """# warpcrack from Python

This notebook runs the lattice models from Python, as `python -m warpcrack` does from a shell: the same configs, the
same checks, the same stores. Each call takes Hydra overrides as strings, or the same overrides spelled as keywords,
and returns a typed result. It runs in about two minutes on two CPU cores (the test suite executes it:
`tests/test_notebook.py`)."""),
("code", """import warpcrack as wc
import numpy as np

wc.__version__"""),
("md", """## Compose a config

`wc.compose` builds the config the command line would run. Keywords are overrides: a string picks a config group's
file (`model="single"`), a mapping sets keys below a node."""),
("code", """cfg = wc.compose(model="single", load={"strain": [0.2, 0.25, 0.3]}, lattice={"width": 200})
print(cfg.model.name, cfg.model.E, cfg.model.eta, list(cfg.load.strain), cfg.lattice.width)"""),
("md", """A mistake is one line, raised before any compute, with the spelling the schema knows:"""),
("code", """try:
    wc.compose(model={"etaa": 40})
except wc.ConfigError as err:
    print(err)"""),
("md", """## A static test

Three strains of the Kelvin–Voigt (single-relaxation) model, batched as replicas of one launch, on a lattice of
width W = 200 d. `run` returns a `CurveResult`: its config, its store, the per-replica V, and the dataset."""),
("code", """import tempfile, pathlib

work = pathlib.Path(tempfile.mkdtemp(prefix="warpcrack-notebook-"))
static = wc.run(model="single", load={"strain": [0.2, 0.25, 0.3]}, lattice={"width": 200, "crack_length": 40},
                run={"progress": False}, output={"plots": False}, output_dir=work / "static")
print(static.report())"""),
("code", """static.static.V_over_Vc, static.stop_reason"""),
("code", """ds = static.dataset
ds[["strain", "energy_release_rate", "velocity"]]"""),
("md", """V against G, in the paper's scaled units (V_c = E d / η, G_c = E ε_c² L / 2):"""),
("code", """import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

fig, ax = plt.subplots(figsize=(4, 3))
ax.loglog(static.static.G_over_Gc, static.static.V_over_Vc, "o-")
ax.set_xlabel(r"$G/G_c$")
ax.set_ylabel(r"$V/V_c$")
fig.tight_layout()"""),
("md", """## A dynamic test

The top grip pulled at U = 0.01 (in d per time unit), well below U_c = E d / η = 1.25: the bounds ε_min and ε_max
of the dynamic window. The static reference is switched off here to keep the notebook short."""),
("code", """dynamic = wc.run("+experiment=dynamic", model="single", load={"U": [0.01]},
                 lattice={"width": 300, "crack_length": 40}, analysis={"compare_static": False},
                 run={"progress": False}, output={"plots": False}, output_dir=work / "dynamic")
bounds = dynamic.dynamic
print(f"eps_min = {bounds.epsilon_min[0]:.4f}, eps_max = {bounds.epsilon_max[0]:.4f} "
      f"(observed: {bool(bounds.epsilon_max_observed[0])}), U/U_c = {bounds.U_over_Uc[0]:.3g}")"""),
("md", """## A small sweep, one dataset

Two viscosities, each a run of its own into one folder; `wc.open(folder, concat=True)` joins their per-replica
results, labelled by what each run changed."""),
("code", """for eta in (40.0, 80.0):
    wc.run(model="single", load={"strain": [0.25, 0.3]}, lattice={"width": 200, "crack_length": 40},
           run={"progress": False}, output={"plots": False}, output_dir=work / "sweep" / f"eta_{eta:g}",
           **{"model.eta": eta})
sweep = wc.open(work / "sweep", concat=True)
sweep[["velocity"]]"""),
("code", """# V scales as E d / eta: V eta is one number at each strain
(sweep["velocity"] * sweep["eta"]).values.reshape(2, 2)"""),
]
nb = nbf.v4.new_notebook()
nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3", "language": "python"}
nb.cells = [nbf.v4.new_markdown_cell(t) if k == "md" else nbf.v4.new_code_cell(t) for k, t in cells]
nbf.write(nb, Path(__file__).resolve().parents[1] / "docs" / "tutorial.ipynb")

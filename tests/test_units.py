"""Units: the dimensionless results do not depend on the units of length (d), modulus (E) and
viscosity (eta). Two runs at the same dimensionless parameters (N, W, a0 in d; eps, eps_c;
U / U_c,m), one in the standard units and one with d, E and eta all changed, give the same
V / V_c, G / G_c (static) and eps_min, eps_max, Delta (dynamic), up to float32 rounding.
(V / V_c was once off by a factor d: V is counted in columns per time, V_c = E d / eta in
length per time.)"""

import numpy as np
import pytest

from warpcrack.tasks.curve import run

from test_config import composed

COMMON = ["lattice.width=220", "lattice.crack_length=50", "run.progress=false", "output.plots=false"]
UNITS = {"standard": (1.0, 100.0, 80.0), "changed": (2.5, 37.0, 210.0)}  # (d, E, eta)


def overrides(units, *extra):
    d, E, eta = UNITS[units]
    return [*COMMON, f"lattice.spacing={d}", f"model.E={E}", f"model.eta={eta}", *extra]


@pytest.mark.parametrize("model", ["multi", "single", "zener"])
def test_static_results_are_invariant_under_the_units(tmp_path, model):
    out = {u: run(composed(*overrides(u, f"model={model}", "load.strain=[0.2,0.3]")), tmp_path / u) for u in UNITS}
    a, b = out["standard"], out["changed"]
    a, b = a.static, b.static
    np.testing.assert_allclose(b.G_over_Gc, a.G_over_Gc, rtol=1e-12)
    np.testing.assert_allclose(b.V_over_Vc, a.V_over_Vc, rtol=1e-4)
    # and V itself (columns per time) scales with the time unit eta / E alone
    tau = {u: UNITS[u][2] / UNITS[u][1] for u in UNITS}
    np.testing.assert_allclose(b.velocity * tau["changed"], a.velocity * tau["standard"], rtol=1e-4)


def test_dynamic_bounds_are_invariant_under_the_units(tmp_path):
    """The same U / U_c,m = 0.2 (U_c,m = E d / (eta N)) in both unit systems."""
    out = {}
    for u, (d, E, eta) in UNITS.items():
        speed = 0.2 * E * d / (eta * 10)
        out[u] = run(composed(*overrides(u, "load=dynamic", f"load.U=[{speed!r}]", "lattice.width=400",
                                           "analysis.static_width=300")), tmp_path / u)
    a, b = out["standard"], out["changed"]
    for name in ("epsilon_min", "epsilon_max", "delta_min", "delta_max", "U_over_Ucm"):
        np.testing.assert_allclose(getattr(b.dynamic, name), getattr(a.dynamic, name), rtol=1e-4, err_msg=name)

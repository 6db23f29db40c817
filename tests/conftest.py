"""Shared fixtures: a device list (CPU always, CUDA when present), small-lattice builders, and a guard
that the suite leaves nothing in the checkout."""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import pytest
from warpcrack.config import run_settings
from warpcrack.device import init_warp, select_device
from warpcrack.lattice import Lattice
from warpcrack.loading import StaticLoading
from warpcrack.models import MultiRelaxationModel
from warpcrack.simulation import Simulation

init_warp()
import warp as wp  # noqa: E402

DEVICES = ["cpu"] + [str(d) for d in wp.get_cuda_devices()]


@pytest.fixture(params=DEVICES)
def device(request):
    return select_device(request.param)


CHECKOUT = Path(__file__).resolve().parent.parent
# what a run of the suite may add at the checkout's top level (all git-ignored): pytest's and Hypothesis's
# caches, a wheel build's folder, the default run's outputs
MAY_ADD = {".pytest_cache", ".hypothesis", "build", "outputs", "multirun", "__pycache__"}


@pytest.fixture(scope="session", autouse=True)
def the_checkout_stays_clean():
    """Nothing new at the checkout's top level once the session ends: a test that ran a relative path in
    the checkout (run.kernel_cache=abc) once left two kernel caches there, and they were committed."""
    before = set(os.listdir(CHECKOUT))
    yield
    made = sorted(set(os.listdir(CHECKOUT)) - before - MAY_ADD)
    assert not made, f"the tests left {made} in the checkout {CHECKOUT}"


run_config = run_settings


def make_sim(strains, *, device="cpu", height=10, width=200, crack_length=50, crack_row=None, E=100.0, eta=80.0,
             strain_critical=0.32, **overrides) -> Simulation:
    """A multi-model static test on the production path (the schema's defaults: the window, its
    integrator ``auto``), but for what ``overrides`` names: the model's keys (``dt_safety``,
    ``break_scope``, ``far_field_tolerance``, ``window_integrator``, ``series_tolerance``,
    ``steps_per_advance``; ``far_field_tolerance=None`` steps every column with RK4) and the
    run's (conf/run)."""
    lattice = Lattice(height, width, 1.0, crack_length, height // 2 if crack_row is None else crack_row)
    keys = ("dt_safety", "break_scope", "far_field_tolerance", "window_integrator", "series_tolerance",
            "steps_per_advance")
    model = MultiRelaxationModel(E, eta, strain_critical, **{k: overrides.pop(k) for k in keys if k in overrides})
    run_overrides = overrides
    loading = StaticLoading(np.asarray(strains, dtype=np.float64))
    return Simulation(model, lattice, loading, run_config(**run_overrides), device)

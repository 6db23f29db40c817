"""Shared fixtures: a device list (CPU always, CUDA when present) and small-lattice builders."""

from __future__ import annotations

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


run_config = run_settings


def make_sim(strains, *, device="cpu", height=10, width=200, crack_length=50, crack_row=None, E=100.0, eta=80.0,
             strain_critical=0.32, dt_safety=0.35, break_scope="all", far_field_tolerance=None,
             window_integrator="chebyshev", series_tolerance=1e-6, steps_per_advance=8.0,
             **run_overrides) -> Simulation:
    """A multi-model static test; ``far_field_tolerance=None`` steps every column (brute force, RK4)."""
    lattice = Lattice(height, width, 1.0, crack_length, height // 2 if crack_row is None else crack_row)
    model = MultiRelaxationModel(E, eta, strain_critical, dt_safety, break_scope,
                                 far_field_tolerance=far_field_tolerance, window_integrator=window_integrator,
                                 series_tolerance=series_tolerance, steps_per_advance=steps_per_advance)
    loading = StaticLoading(np.asarray(strains, dtype=np.float64))
    return Simulation(model, lattice, loading, run_config(**run_overrides), device)

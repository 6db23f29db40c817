"""Model with a single relaxation time (paper Eq. 4): every spring a Kelvin-Voigt element.

    gamma d(Delta y_m)/dt + k Delta y_m = 0,   Delta y_m = sum over intact springs (u_m - u_m').

With uniform moduli the whole field relaxes towards the elastic equilibrium of the
present lattice with the one time tau = gamma / k = eta / E:

    u(t) = u*(t) + (u(t0) - u*(t0)) exp(-(t - t0) / tau),   u*(t) = u_top(t) phi,

where phi is the equilibrium at unit top displacement (u* is linear in u_top; a moving top
makes u* move linearly in time). The step is therefore exact for any length: the driver's
event location converges on the exact break time, and ``search_step`` only sets how far
ahead a step looks. After every break, phi is re-solved on a window of columns around the
broken springs (:func:`warpcrack.equilibrium.update_equilibrium_locally`), which costs far
less than a full re-solve because the change decays over a few heights.

Devices: phi lives on the device in float64 (it sets the break times through e* - eps_c,
where float32 would cost ~1e-6 in time) beside the float32 state, with a host mirror that
the scipy solves update and copy up after each update (a memcpy on the CPU).
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np
import warp as wp

from .. import kernels
from ..equilibrium import equilibrium_displacement, update_equilibrium_locally
from ..lattice import BOND_RIGHT, BOND_UP
from .base import Model


@dataclass
class SingleRelaxationModel(Model):
    E: float
    eta: float
    strain_critical: float
    break_scope: str = "all"
    search_step: float = 1.0  # step length in units of tau; the result does not depend on it
    equilibrium_tolerance: float = 1e-10  # local re-solve: largest change allowed on the window edge (phi units)
    equilibrium_update: str = "local"  # "local" window re-solve, or "full" sparse direct re-solve (the baseline)

    name = "single"
    updates_after_breaks = True

    @classmethod
    def from_config(cls, cfg) -> "SingleRelaxationModel":
        return cls(float(cfg.E), float(cfg.eta), float(cfg.strain_critical), str(cfg.break_scope),
                   float(cfg.search_step), float(cfg.equilibrium_tolerance), str(cfg.equilibrium_update))

    @property
    def tau(self) -> float:
        """The single relaxation time gamma / k = eta / E."""
        return self.eta / self.E

    def stable_step(self) -> float:
        return float("inf")  # exact propagation: no stability limit

    def nominal_step(self) -> float:
        return self.search_step * self.tau

    def breakable_row(self, lattice) -> int:
        return lattice.crack_row if self.break_scope == "crack_layer" else -1

    def bind(self, state, lattice) -> None:
        self._lattice = lattice
        self._bonds = state.bonds.numpy().copy()  # host mirror, kept in step with the break events
        self._phi = np.stack([equilibrium_displacement(b, 1.0) for b in self._bonds])  # [R, rows, cols] float64
        self._phi_device = wp.array(self._phi, dtype=wp.float64, device=state.device)
        self.solved_columns = 0  # columns re-solved so far (cost accounting)
        # Columns where u may still differ from u*: (replica, time of the change, first, last).
        # Under a fixed grip nothing else moves, so the driver steps only their union.
        self._fixed_grip = bool(np.all(state.top_speed.numpy() == 0.0))
        top = state.top_offset.numpy()
        u0 = state.displacement.numpy()[0]
        self._windows = []
        for r in range(self._phi.shape[0]):
            deviation = np.abs(u0[r] - top[r] * self._phi[r]).max(axis=0)
            moving = np.flatnonzero(deviation > 1e-9 * max(abs(top[r]), 1.0))
            if moving.size:
                self._windows.append((r, 0.0, int(moving[0]), int(moving[-1])))
        self.update_seconds = 0.0  # wall time spent updating the equilibrium

    def checkpoint(self) -> dict:
        """phi and the moving-column windows (for checkpoints; phi is not re-solved, to stay bitwise)."""
        windows = np.array(self._windows, dtype=np.float64).reshape(-1, 4)
        return {"phi": self._phi.copy(), "windows": windows}

    def restore(self, state, arrays: dict) -> None:
        self._bonds = state.bonds.numpy().copy()
        self._phi = np.array(arrays["phi"], dtype=np.float64)
        self._phi_device.assign(self._phi)
        self._windows = [(int(r), float(t), int(lo), int(hi)) for r, t, lo, hi in arrays["windows"]]

    def crossing_inputs(self, state) -> list:
        """The equilibrium and 1/tau: fixed-grip crossings are then located in closed form."""
        return [self._phi_device, wp.float64(1.0 / self.tau)]

    def trial_step_launches(self, state) -> list:
        return [wp.launch(
            kernels.single_exact_step,
            dim=(state.displacement.shape[1], state.displacement.shape[3]),
            inputs=[state.displacement, state.parity, state.active, state.time, state.step, state.top_offset,
                    state.top_speed, self._phi_device, wp.float64(1.0 / self.tau), 0],
            device=state.device,
            record_cmd=True,
        )]

    def after_breaks(self, state, events: dict) -> None:
        """Update phi of every replica that lost springs (events: dict of [n] arrays)."""
        start = time.perf_counter()
        for r in np.unique(events["replica"]):
            sel = events["replica"] == r
            rows, cols, kinds = events["row"][sel], events["column"][sel], events["kind"][sel]
            up = kinds == 0
            self._bonds[r, rows[up], cols[up]] &= ~np.uint8(BOND_UP)
            self._bonds[r, rows[~up], cols[~up]] &= ~np.uint8(BOND_RIGHT)
            if self.equilibrium_update == "full":
                old = self._phi[r].copy()
                self._phi[r] = equilibrium_displacement(self._bonds[r], 1.0, current=self._phi[r])
                changed = np.flatnonzero(np.abs(self._phi[r] - old).max(axis=0) > self.equilibrium_tolerance)
                lo, hi = (int(changed[0]), int(changed[-1])) if changed.size else (int(cols.min()), int(cols.max()))
                self.solved_columns += self._lattice.column_count
            else:
                lo, hi = update_equilibrium_locally(self._phi[r], self._bonds[r], (int(cols.min()), int(cols.max())),
                                                    self._lattice.height, self.equilibrium_tolerance)
                self.solved_columns += hi - lo + 1
            self._windows.append((int(r), float(events["time"][sel].max()), lo, hi))
            self._phi_device[int(r)].assign(self._phi[r])
        self.update_seconds += time.perf_counter() - start

    # A deviation u - u* decays as exp(-t / tau): after this many tau it is below float32
    # resolution of u, and the columns it occupied no longer move.
    DEVIATION_LIFETIME = 25.0

    def active_columns(self, time: np.ndarray) -> tuple[int, int] | None:
        """Columns that can still change (first, last), or None for the whole lattice.

        Under a fixed grip only the columns of recent equilibrium changes move; a moving
        top moves every bead, so then the whole lattice is active.
        """
        if not self._fixed_grip:
            return None
        horizon = self.DEVIATION_LIFETIME * self.tau
        self._windows = [w for w in self._windows if time[w[0]] - w[1] < horizon]
        if not self._windows:
            return (0, 0)
        return (min(w[2] for w in self._windows), max(w[3] for w in self._windows))

"""Model with a single relaxation time (paper Eq. 4): every spring a Kelvin-Voigt element.

    gamma d(Delta y_m)/dt + k Delta y_m = 0,   Delta y_m = sum over intact springs (u_m - u_m').

With uniform moduli the whole field relaxes towards the elastic equilibrium of the
present lattice with the one time tau = gamma / k = eta / E:

    u(t) = u*(t) + (u(t0) - u*(t0)) exp(-(t - t0) / tau),   u*(t) = u_top(t) phi,

where phi is the equilibrium at unit top displacement (u* is linear in u_top; a moving top
makes u* move linearly in time). The step is therefore exact for any length: the driver's
event location converges on the exact break time, and ``search_step`` only sets how far
ahead a step looks. After every break, phi is updated on a window of columns around the broken
springs, factored once per few heights of advance and corrected per broken spring by low rank
(:class:`warpcrack.equilibrium.FactoredStrip`), or re-solved per break
(:func:`warpcrack.equilibrium.update_equilibrium_locally`, where the low-rank update does not apply):
both cost far less than a full re-solve because the change decays over a few heights.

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
from ..equilibrium import (FIRST_WINDOW_MARGIN, FactoredStrip, edge_change, equilibrium_displacement, one_blas_thread,
                           update_equilibrium_locally)
from ..lattice import BOND_RIGHT, BOND_UP
from .base import Model


def unit_equilibria(bonds: np.ndarray) -> np.ndarray:
    """[R, rows, cols] float64 (length per unit top displacement): the equilibrium phi of each replica's
    bonds [R, rows, cols], solved once per distinct bond pattern (replicas start from the same cut)."""
    solved: dict[bytes, np.ndarray] = {}
    out = np.empty(bonds.shape, dtype=np.float64)
    for r, b in enumerate(bonds):
        key = b.tobytes()
        if key not in solved:
            solved[key] = equilibrium_displacement(b, 1.0)
        out[r] = solved[key]
    return out


@dataclass
class SingleRelaxationModel(Model):
    E: float
    eta: float
    strain_critical: float
    break_scope: str = "all"
    search_step: float = 1.0  # step length in units of tau; the result does not depend on it
    equilibrium_tolerance: float = 1e-10  # local re-solve: largest change allowed on the window edge (phi units)
    # "low_rank": a factored window updated per broken spring (FactoredStrip); "local": a window re-solved per
    # break; "full": the lattice re-solved (the baseline)
    equilibrium_update: str = "low_rank"

    name = "single"
    updates_after_breaks = True

    # low_rank: a factored window reaches FIRST_WINDOW_MARGIN heights beyond the springs broken in it (the reach
    # of update_equilibrium_locally's first window) and STRIP_AHEAD heights more ahead of the tip, so that the tip
    # advances that far per factorization; it is made anew once its Green's columns would pass STRIP_BYTES
    STRIP_AHEAD = 2
    STRIP_BYTES = 256 * 2**20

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

    def arrest_quiet_time(self, lattice) -> float:
        """5 tau. Between breaks every bead approaches the equilibrium of the present crack as one exponential,
        u - u* ~ exp(-t / tau) (tau_c for the Zener lattice), so every spring's strain moves monotonically from
        its present value to its equilibrium one: if the equilibrium breaks nothing, nothing ever breaks, and the
        arrest check is a proof whenever it is made. Five tau spares equilibrium solves right after a break."""
        return 5.0 * self.tau

    def breakable_row(self, lattice) -> int:
        return lattice.crack_row if self.break_scope == "crack_layer" else -1

    def bind(self, state, lattice) -> None:
        self._lattice = lattice
        self._bonds = state.bonds.numpy().copy()  # host mirror, kept in step with the break events
        with one_blas_thread():
            self._phi = unit_equilibria(self._bonds)  # [R, rows, cols] float64
        self._phi_device = wp.array(self._phi, dtype=wp.float64, device=state.device)
        self.solved_columns = 0  # columns re-solved so far (cost accounting)
        self._strips: dict[int, FactoredStrip] = {}  # low_rank: each replica's factored window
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
        """phi, the moving-column windows and each factored window's first bonds and columns (phi is
        not re-solved, and a factored window is made again from the same bonds: bitwise)."""
        windows = np.array(self._windows, dtype=np.float64).reshape(-1, 4)
        R = self._bonds.shape[0]
        strip_bonds = np.zeros_like(self._bonds)
        strip_columns = np.full((R, 2), -1, dtype=np.int64)
        springs = [self._strips[r].springs if r in self._strips else np.zeros((0, 3), np.int64) for r in range(R)]
        strip_springs = np.full((R, max([1] + [len(k) for k in springs]), 3), -1, dtype=np.int64)  # -1: padding
        for r, strip in self._strips.items():
            strip_bonds[r], strip_columns[r] = strip.base_bonds, (strip.lo, strip.hi)
            strip_springs[r, :len(springs[r])] = springs[r]
        return {"phi": self._phi.copy(), "windows": windows, "strip_bonds": strip_bonds,
                "strip_columns": strip_columns, "strip_springs": strip_springs}

    def restore(self, state, arrays: dict) -> None:
        self._bonds = state.bonds.numpy().copy()
        self._phi = np.array(arrays["phi"], dtype=np.float64)
        self._phi_device.assign(self._phi)
        self._windows = [(int(r), float(t), int(lo), int(hi)) for r, t, lo, hi in arrays["windows"]]
        self._strips = {}
        if "strip_columns" not in arrays:  # a checkpoint of the local or full update
            return
        with one_blas_thread():  # the same arithmetic as the run's (threads would sum in another order)
            for r, (lo, hi) in enumerate(np.asarray(arrays["strip_columns"])):
                if lo >= 0:
                    springs = [key for key in np.asarray(arrays["strip_springs"][r]) if key[0] >= 0]
                    self._strips[r] = FactoredStrip(self._phi[r], np.asarray(arrays["strip_bonds"][r]), int(lo),
                                                    int(hi), springs)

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
        with one_blas_thread():
            self._update_equilibria(events)
        self.update_seconds += time.perf_counter() - start

    def _update_equilibria(self, events: dict) -> None:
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
            elif self.equilibrium_update == "low_rank":
                lo, hi = self._update_low_rank(int(r), int(cols.min()), int(cols.max()))
            else:
                lo, hi = update_equilibrium_locally(self._phi[r], self._bonds[r], (int(cols.min()), int(cols.max())),
                                                    self._lattice.height, self.equilibrium_tolerance)
                self.solved_columns += hi - lo + 1
            self._windows.append((int(r), float(events["time"][sel].max()), lo, hi))
            self._phi_device[int(r)].assign(self._phi[r])

    def _update_low_rank(self, r: int, first: int, last: int) -> tuple[int, int]:
        """phi of replica r after springs of columns first..last broke, by its factored window
        (made anew where the breaks near its edge, or its Green's columns fill STRIP_BYTES); where
        that does not apply, or the change reaches the window's edge, by the local re-solve.
        Returns the window re-solved (first, last column), as the local re-solve does."""
        phi, bonds, cols = self._phi[r], self._bonds[r], self._lattice.column_count
        margin = FIRST_WINDOW_MARGIN * self._lattice.height
        strip = self._strips.get(r)
        x = None
        if (strip is not None and strip.covers(first, last, margin)
                and (strip.spring_count + 1) * strip.free_beads * 8 <= self.STRIP_BYTES):
            x = strip.solve(phi, bonds)
        if x is None:
            lo, hi = max(0, first - margin), min(cols - 1, last + margin + self.STRIP_AHEAD * self._lattice.height)
            try:
                strip = FactoredStrip(phi, bonds, lo, hi)  # made with the present bonds: x0 is the answer
                x = strip.field_at_making
            except np.linalg.LinAlgError:  # a floating cluster in the window
                strip = None
        if strip is not None:
            old = phi[1:-1, strip.lo:strip.hi + 1]
            if edge_change(x, old, strip.lo, strip.hi, cols) <= self.equilibrium_tolerance:
                self._strips[r] = strip
                phi[1:-1, strip.lo:strip.hi + 1] = x
                self.solved_columns += strip.hi - strip.lo + 1
                return strip.lo, strip.hi
        self._strips.pop(r, None)
        lo, hi = update_equilibrium_locally(phi, bonds, (first, last), self._lattice.height, self.equilibrium_tolerance)
        self.solved_columns += hi - lo + 1
        return lo, hi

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

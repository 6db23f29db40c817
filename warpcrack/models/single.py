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
from dataclasses import dataclass, field

import numpy as np
import warp as wp

from .. import kernels
from . import single_kernels
from ..equilibrium import (FIRST_WINDOW_MARGIN, FactoredStrip, edge_change, equilibrium_displacement, one_blas_thread,
                           update_equilibrium_locally)
from ..lattice import BOND_RIGHT, BOND_UP, Lattice
from ..registry import SingleModelConfig
from ..state import Part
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


_DEFAULT = SingleModelConfig  # one default per setting: the schema's


@dataclass(frozen=True)
class SingleRelaxationModel(Model):
    E: float
    eta: float
    strain_critical: float
    break_scope: str = _DEFAULT.break_scope
    search_step: float = _DEFAULT.search_step  # step length in units of tau; the result does not depend on it
    # local re-solve: largest change allowed on the window edge (phi units)
    equilibrium_tolerance: float = _DEFAULT.equilibrium_tolerance
    # "low_rank": a factored window updated per broken spring (FactoredStrip); "local": a window re-solved per
    # break; "full": the lattice re-solved (the baseline)
    equilibrium_update: str = _DEFAULT.equilibrium_update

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

    def bind(self, state, lattice) -> None:
        """``state.model``: phi of every replica's cut lattice, and the columns still moving."""
        bonds = state.bonds.numpy().copy()  # host mirror, kept in step with the break events
        with one_blas_thread():
            phi = unit_equilibria(bonds)
        state.model = self._fields(state, lattice, bonds, phi)

    def _fields(self, state, lattice, bonds: np.ndarray, phi: np.ndarray) -> "SingleFields":
        """The part of a start state ``state`` with the host bonds and phi given: the moving columns are those
        where the start displacement differs from u* = u_top phi (none under a homogeneous start)."""
        # Columns where u may still differ from u*: (replica, time of the change, first, last).
        # Under a fixed grip nothing else moves, so the driver steps only their union.
        top = state.top_offset.numpy()
        u0 = state.displacement.numpy()[0]
        windows = []
        for r in range(phi.shape[0]):
            deviation = np.abs(u0[r] - top[r] * phi[r]).max(axis=0)
            moving = np.flatnonzero(deviation > 1e-9 * max(abs(top[r]), 1.0))
            if moving.size:
                windows.append((r, 0.0, int(moving[0]), int(moving[-1])))
        return SingleFields(lattice=lattice, bonds=bonds, phi_host=phi,
                            phi=wp.array(phi, dtype=wp.float64, device=state.device), windows=windows,
                            fixed_grip=bool(np.all(state.top_speed.numpy() == 0.0)))

    def crossing_inputs(self, state) -> list:
        """The equilibrium and 1/tau: fixed-grip crossings are then located in closed form."""
        return [state.model.phi, wp.float64(1.0 / self.tau)]

    def kernel_modules(self) -> list:
        """Its exact step (:mod:`warpcrack.models.single_kernels`)."""
        return [(single_kernels.exact_relaxation_step.module, None)]

    def trial_step_launches(self, state) -> list:
        return [wp.launch(
            single_kernels.exact_relaxation_step,
            dim=(state.displacement.shape[1], state.displacement.shape[3]),
            inputs=[kernels.replica_arrays(state), state.model.phi, None, wp.float64(1.0 / self.tau), 0],
            device=state.device,
            record_cmd=True,
        )]

    def after_breaks(self, state, events: dict) -> None:
        """Update phi of every replica that lost springs (events: dict of [n] arrays)."""
        start = time.perf_counter()
        with one_blas_thread():
            self._update_equilibria(state.model, events)
        state.model.update_seconds += time.perf_counter() - start

    def _update_equilibria(self, f: "SingleFields", events: dict) -> None:
        """phi (host and device) and the bonds' mirror of part ``f`` after the breaks ``events``."""
        for r in np.unique(events["replica"]):
            sel = events["replica"] == r
            rows, cols, kinds = events["row"][sel], events["column"][sel], events["kind"][sel]
            up = kinds == 0
            f.bonds[r, rows[up], cols[up]] &= ~np.uint8(BOND_UP)
            f.bonds[r, rows[~up], cols[~up]] &= ~np.uint8(BOND_RIGHT)
            if self.equilibrium_update == "full":
                old = f.phi_host[r].copy()
                f.phi_host[r] = equilibrium_displacement(f.bonds[r], 1.0, current=f.phi_host[r])
                changed = np.flatnonzero(np.abs(f.phi_host[r] - old).max(axis=0) > self.equilibrium_tolerance)
                lo, hi = (int(changed[0]), int(changed[-1])) if changed.size else (int(cols.min()), int(cols.max()))
                f.solved_columns += f.lattice.column_count
            elif self.equilibrium_update == "low_rank":
                lo, hi = self._update_low_rank(f, int(r), int(cols.min()), int(cols.max()))
            else:
                lo, hi = update_equilibrium_locally(f.phi_host[r], f.bonds[r], (int(cols.min()), int(cols.max())),
                                                    f.lattice.height, self.equilibrium_tolerance)
                f.solved_columns += hi - lo + 1
            f.windows.append((int(r), float(events["time"][sel].max()), lo, hi))
            f.phi[int(r)].assign(f.phi_host[r])

    def _update_low_rank(self, f: "SingleFields", r: int, first: int, last: int) -> tuple[int, int]:
        """phi of replica r after springs of columns first..last broke, by its factored window
        (made anew where the breaks near its edge, or its Green's columns fill STRIP_BYTES); where
        that does not apply, or the change reaches the window's edge, by the local re-solve.
        Returns the window re-solved (first, last column), as the local re-solve does."""
        phi, bonds, cols = f.phi_host[r], f.bonds[r], f.lattice.column_count
        margin = FIRST_WINDOW_MARGIN * f.lattice.height
        strip = f.strips.get(r)
        x = None
        if (strip is not None and strip.covers(first, last, margin)
                and (strip.spring_count + 1) * strip.free_beads * 8 <= self.STRIP_BYTES):
            x = strip.solve(phi, bonds)
        if x is None:
            lo, hi = max(0, first - margin), min(cols - 1, last + margin + self.STRIP_AHEAD * f.lattice.height)
            try:
                strip = FactoredStrip(phi, bonds, lo, hi)  # made with the present bonds: x0 is the answer
                x = strip.field_at_making
            except np.linalg.LinAlgError:  # a floating cluster in the window
                strip = None
        if strip is not None:
            old = phi[1:-1, strip.lo:strip.hi + 1]
            if edge_change(x, old, strip.lo, strip.hi, cols) <= self.equilibrium_tolerance:
                f.strips[r] = strip
                phi[1:-1, strip.lo:strip.hi + 1] = x
                f.solved_columns += strip.hi - strip.lo + 1
                return strip.lo, strip.hi
        f.strips.pop(r, None)
        lo, hi = update_equilibrium_locally(phi, bonds, (first, last), f.lattice.height, self.equilibrium_tolerance)
        f.solved_columns += hi - lo + 1
        return lo, hi

    # A deviation u - u* decays as exp(-t / tau): after this many tau it is below float32
    # resolution of u, and the columns it occupied no longer move.
    DEVIATION_LIFETIME = 25.0

    def active_columns(self, state, time: np.ndarray) -> tuple[int, int] | None:
        """Columns that can still change (first, last), or None for the whole lattice.

        Under a fixed grip only the columns of recent equilibrium changes move; a moving
        top moves every bead, so then the whole lattice is active.
        """
        f = state.model
        if not f.fixed_grip:
            return None
        horizon = self.DEVIATION_LIFETIME * self.tau
        f.windows = [w for w in f.windows if time[w[0]] - w[1] < horizon]
        if not f.windows:
            return (0, 0)
        return (min(w[2] for w in f.windows), max(w[3] for w in f.windows))


@dataclass
class SingleFields(Part):
    """The single model's arrays in the State (``state.model``): phi on the device and its host
    mirror, the bonds' host mirror, the factored windows and the columns still moving."""

    lattice: Lattice  # the geometry (not an array)
    bonds: np.ndarray  # [R, rows, cols] uint8: host mirror of state.bonds, kept in step with the break events
    phi_host: np.ndarray  # [R, rows, cols] float64 (length per unit top displacement): the unit equilibria
    phi: wp.array  # [R, rows, cols] float64: the same on the device (sets break times through e* - eps_c)
    # (replica, time of the change, first column, last column) where u may still differ from u*
    windows: list = field(default_factory=list)
    fixed_grip: bool = True  # every top still: only the columns of recent changes move
    strips: dict = field(default_factory=dict)  # low_rank: replica -> its FactoredStrip (a factorization cache)
    solved_columns: int = 0  # columns re-solved so far (cost accounting)
    update_seconds: float = 0.0  # wall time spent updating the equilibrium

    PREFIX = "model"
    # what checkpoint() writes: phi as it is, and the windows and factored windows in arrays
    CHECKPOINT = ("phi", "windows", "strip_bonds", "strip_columns", "strip_springs")

    def checkpoint(self, state) -> dict:
        """phi, the moving-column windows [n, 4] and each factored window's first bonds [R, rows, cols], columns
        [R, 2] and springs [R, k, 3] (-1: none): phi is not re-solved, and a factored window is made again from the
        same bonds (bitwise)."""
        windows = np.array(self.windows, dtype=np.float64).reshape(-1, 4)
        R = self.bonds.shape[0]
        strip_bonds = np.zeros_like(self.bonds)
        strip_columns = np.full((R, 2), -1, dtype=np.int64)
        springs = [self.strips[r].springs if r in self.strips else np.zeros((0, 3), np.int64) for r in range(R)]
        strip_springs = np.full((R, max([1] + [len(k) for k in springs]), 3), -1, dtype=np.int64)  # -1: padding
        for r, strip in self.strips.items():
            strip_bonds[r], strip_columns[r] = strip.base_bonds, (strip.lo, strip.hi)
            strip_springs[r, :len(springs[r])] = springs[r]
        return {"phi": self.phi_host.copy(), "windows": windows, "strip_bonds": strip_bonds,
                "strip_columns": strip_columns, "strip_springs": strip_springs}

    def restore(self, state, arrays: dict) -> None:
        self.bonds = state.bonds.numpy().copy()
        self.phi_host = np.array(arrays["phi"], dtype=np.float64)
        self.phi.assign(self.phi_host)
        self.windows = [(int(r), float(t), int(lo), int(hi)) for r, t, lo, hi in arrays["windows"]]
        self.strips = {}
        if "strip_columns" not in arrays:  # a checkpoint of the local or full update
            return
        with one_blas_thread():  # the same arithmetic as the run's (threads would sum in another order)
            for r, (lo, hi) in enumerate(np.asarray(arrays["strip_columns"])):
                if lo >= 0:
                    springs = [key for key in np.asarray(arrays["strip_springs"][r]) if key[0] >= 0]
                    self.strips[r] = FactoredStrip(self.phi_host[r], np.asarray(arrays["strip_bonds"][r]), int(lo),
                                                   int(hi), springs)

    def replica_slice(self, arrays: dict, replicas: np.ndarray) -> dict:
        """As :meth:`Part.replica_slice`, the windows of the replicas kept renumbered among them."""
        windows = arrays["windows"]
        index = np.full(self.bonds.shape[0], -1)
        index[replicas] = np.arange(len(replicas))
        kept = windows[index[windows[:, 0].astype(np.int64)] >= 0].copy()
        kept[:, 0] = index[kept[:, 0].astype(np.int64)]
        out = {k: v if k in self.SHARED else v[replicas] for k, v in arrays.items() if k != "windows"}
        out["windows"] = kept
        return out

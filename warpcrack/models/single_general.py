"""Kelvin-Voigt lattice with heterogeneous moduli: the general single-model integrator.

Every spring s is a spring k_s = E_s d in parallel with a dashpot gamma = eta d. The force
balance at each free bead, sum over springs (k_s e_s + gamma de_s/dt) = 0, reads

    gamma L_FF du_F/dt = -(K_FF u_F + K_FB u_B(t)) - gamma L_FB du_B/dt,

with L the graph Laplacian of the intact springs, K the same weighted by k_s, F the free
beads and B the clamped bottom and driven top rows. With non-uniform k_s it has many
relaxation times (e.g. a vitrified column, E_G = 100 E). It is integrated with classical
RK4; each stage is one solve with L_FF, factorised once per lattice change (SuperLU). The
rates lie in [min E_s / eta, max E_s / eta], so the step is ``dt_safety * 2.785 eta / max E_s``.
Breaks are located by the driver exactly as for the multi model. With uniform moduli this
reduces to the exact model (:mod:`.single`), against which it is tested.

With a vitrified crack tip (:mod:`warpcrack.vitrification`) the glassy columns' vertical
springs take E_G, following the zone from step to step; a step is shortened to the glassy
stability limit only while some column is glassy, so the rubbery stretches of a run keep
the long step.

Host path on every device: the stages are scipy solves on float64 copies of the state.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import scipy.sparse.linalg as spla
import warp as wp

from ..equilibrium import weighted_laplacian
from ..lattice import BOND_RIGHT, BOND_UP
from .base import Model
from ..vitrification import TipVitrification
from .multi import RK4_REAL_STABILITY


class HostStep:
    """A trial step computed on the host, replayed by the driver like a recorded launch."""

    def __init__(self, fn):
        self._fn = fn

    def launch(self):
        self._fn()


@dataclass
class GeneralSingleRelaxationModel(Model):
    E: float
    eta: float
    strain_critical: float
    break_scope: str = "all"
    dt_safety: float = 0.35
    steps_per_advance: float = 8.0  # at least this many RK4 steps between two tip advances (0: no such cap)
    modulus_up: np.ndarray | None = field(default=None, repr=False)  # [rows, cols] E of each vertical spring
    modulus_right: np.ndarray | None = field(default=None, repr=False)  # [rows, cols] E of each shear spring
    vitrification: TipVitrification | None = None

    name = "single"
    updates_after_breaks = True

    @classmethod
    def from_config(cls, cfg, vitrification: TipVitrification | None = None) -> "GeneralSingleRelaxationModel":
        return cls(float(cfg.E), float(cfg.eta), float(cfg.strain_critical), str(cfg.break_scope),
                   float(cfg.dt_safety), float(cfg.get("steps_per_advance", 8.0)), vitrification=vitrification)

    def _max_modulus(self) -> float:
        return max([self.E] + [float(np.max(m)) for m in (self.modulus_up, self.modulus_right) if m is not None])

    def stable_step(self) -> float:
        return RK4_REAL_STABILITY * self.eta / self._max_modulus()

    def nominal_step(self) -> float:
        return self.dt_safety * self.stable_step()

    def breakable_row(self, lattice) -> int:
        return lattice.crack_row if self.break_scope == "crack_layer" else -1

    def bind(self, state, lattice) -> None:
        self._state = state
        self._lattice = lattice
        shape = (lattice.row_count, lattice.column_count)
        self._k_up = np.full(shape, self.E) if self.modulus_up is None else np.asarray(self.modulus_up, float)
        self._k_right = np.full(shape, self.E) if self.modulus_right is None else np.asarray(self.modulus_right, float)
        self._bonds = state.bonds.numpy().copy()
        R = state.bonds.shape[0]
        self._glassy = np.zeros((R, lattice.column_count), bool)  # [R, cols] glassy columns the operators were built for
        if self.vitrification is not None:
            self.vitrification.bind(state, lattice, self.steps_per_advance)
            self._glassy = self.vitrification.glassy_columns()
            glassy_rate = self.E * self.vitrification.modulus_ratio / self.eta
            self._glassy_step = self.dt_safety * RK4_REAL_STABILITY / glassy_rate
        self._free = np.zeros(shape, bool)
        self._free[1:-1] = True
        self._free = self._free.ravel()
        self._top = np.zeros(shape, bool)
        self._top[-1] = True
        self._top = self._top.ravel()[~self._free]  # top beads among the boundary beads
        self._operators = [self._factorise(r) for r in range(state.bonds.shape[0])]
        self._no_equilibrium = wp.zeros((1, 1, 1), dtype=wp.float64, device=state.device)

    def _vertical_moduli(self, r: int) -> np.ndarray:
        """[rows, cols] E of replica r's vertical springs, the glassy columns' at E_G."""
        if not self._glassy[r].any():
            return self._k_up
        glassy = self.vitrification.glassy_springs(self._glassy[r])
        return np.where(glassy, self._k_up * self.vitrification.modulus_ratio, self._k_up)

    def vertical_moduli(self, r: int) -> np.ndarray:
        """[rows, cols] vertical spring moduli of replica r relative to the shear springs' (arrest check)."""
        return self._vertical_moduli(r) / self.E

    def _factorise(self, r: int):
        lap = weighted_laplacian(self._bonds[r])
        f, b = self._free, ~self._free
        return {"solve": spla.splu(lap[f][:, f].tocsc()).solve, "L_FB": lap[f][:, b], **self._stiffness(r)}

    def _stiffness(self, r: int) -> dict:
        stiff = weighted_laplacian(self._bonds[r], self._vertical_moduli(r) / self.eta, self._k_right / self.eta)
        f, b = self._free, ~self._free
        return {"K_FF": stiff[f][:, f], "K_FB": stiff[f][:, b]}

    def event_launches(self, state) -> list:
        return [] if self.vitrification is None else self.vitrification.locate_launches(state)

    def after_step_launches(self, state) -> list:
        return [] if self.vitrification is None else self.vitrification.update_launches()

    def _follow_glassy_zone(self, active: np.ndarray, h: np.ndarray) -> bool:
        """Rebuild the stiffness of replicas whose glassy zone moved; cap their steps while glassy.

        Returns True when a step was shortened (``h`` [R] is changed in place)."""
        glassy = self.vitrification.glassy_columns()
        for r in np.flatnonzero((glassy != self._glassy).any(axis=1)):
            self._glassy[r] = glassy[r]
            self._operators[r].update(self._stiffness(r))
        capped = (active == 1) & self._glassy.any(axis=1) & (h > self._glassy_step)
        h[capped] = self._glassy_step
        return bool(capped.any())

    def checkpoint(self) -> dict:
        return {} if self.vitrification is None else self.vitrification.checkpoint()

    def restore(self, state, arrays: dict) -> None:
        """Rebuild the operators from the restored bonds and glassy zone (the factorisation is deterministic)."""
        if self.vitrification is not None:
            self.vitrification.restore(arrays)
            self._glassy = self.vitrification.glassy_columns()
        self._bonds = state.bonds.numpy().copy()
        self._operators = [self._factorise(r) for r in range(self._bonds.shape[0])]

    def crossing_inputs(self, state) -> list:
        return [self._no_equilibrium, wp.float64(0.0)]

    def trial_step_launches(self, state) -> list:
        return [HostStep(self._trial_step)]

    def _rate(self, op, u_free, top, top_speed):
        """du_F/dt for the free beads (float64) with the top row at ``top`` moving at ``top_speed``."""
        u_b = np.where(self._top, top, 0.0)
        v_b = np.where(self._top, top_speed, 0.0)
        return op["solve"](-(op["K_FF"] @ u_free + op["K_FB"] @ u_b) - op["L_FB"] @ v_b)

    def _trial_step(self) -> None:
        s = self._state
        disp = s.displacement.numpy()
        parity, active = s.parity.numpy(), s.active.numpy()
        t, h = s.time.numpy(), s.step.numpy().copy()
        offset, speed = s.top_offset.numpy(), s.top_speed.numpy()
        if self.vitrification is not None and self._follow_glassy_zone(active, h):
            s.step.assign(h)  # the driver accepts or re-steps with the step this trial used
        rows, cols = self._lattice.row_count, self._lattice.column_count
        for r in np.flatnonzero(active):
            op, p = self._operators[r], parity[r]
            top = lambda c: offset[r] + speed[r] * (t[r] + c * h[r])  # noqa: E731
            u0 = disp[p, r].astype(np.float64).ravel()[self._free]
            k1 = self._rate(op, u0, top(0.0), speed[r])
            k2 = self._rate(op, u0 + 0.5 * h[r] * k1, top(0.5), speed[r])
            k3 = self._rate(op, u0 + 0.5 * h[r] * k2, top(0.5), speed[r])
            k4 = self._rate(op, u0 + h[r] * k3, top(1.0), speed[r])
            trial = np.zeros(rows * cols)
            trial[self._free] = u0 + h[r] / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4)
            trial = trial.reshape(rows, cols)
            trial[-1] = top(1.0)
            disp[1 - p, r] = trial
        if wp.get_device(s.device).is_cuda:
            s.displacement.assign(disp)

    def after_breaks(self, state, events: dict) -> None:
        for r in np.unique(events["replica"]):
            sel = events["replica"] == r
            up = events["kind"][sel] == 0
            rows, cols = events["row"][sel], events["column"][sel]
            self._bonds[r, rows[up], cols[up]] &= ~np.uint8(BOND_UP)
            self._bonds[r, rows[~up], cols[~up]] &= ~np.uint8(BOND_RIGHT)
            self._operators[r] = self._factorise(r)

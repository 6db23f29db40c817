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
from ..lattice import BOND_RIGHT, BOND_UP, Lattice
from ..registry import SingleModelConfig
from ..state import Part
from .base import Model
from ..vitrification import TipVitrification
from .multi import RK4_REAL_STABILITY


class HostStep:
    """A trial step computed on the host, replayed by the driver like a recorded launch."""

    def __init__(self, fn):
        self._fn = fn

    def launch(self):
        self._fn()


_DEFAULT = SingleModelConfig  # one default per setting: the schema's (integrator = general)


@dataclass(frozen=True)
class GeneralSingleRelaxationModel(Model):
    E: float
    eta: float
    strain_critical: float
    break_scope: str = _DEFAULT.break_scope
    dt_safety: float = _DEFAULT.dt_safety
    # at least this many RK4 steps between two tip advances (0: no such cap)
    steps_per_advance: float = _DEFAULT.steps_per_advance
    modulus_up: np.ndarray | None = field(default=None, repr=False)  # [rows, cols] E of each vertical spring
    modulus_right: np.ndarray | None = field(default=None, repr=False)  # [rows, cols] E of each shear spring
    vitrification: TipVitrification | None = None

    name = "single"
    updates_after_breaks = True

    @classmethod
    def from_config(cls, cfg, vitrification: TipVitrification | None = None) -> "GeneralSingleRelaxationModel":
        return cls(float(cfg.E), float(cfg.eta), float(cfg.strain_critical), str(cfg.break_scope),
                   float(cfg.dt_safety), float(cfg.steps_per_advance), vitrification=vitrification)

    def _max_modulus(self) -> float:
        return max([self.E] + [float(np.max(m)) for m in (self.modulus_up, self.modulus_right) if m is not None])

    def stable_step(self) -> float:
        return RK4_REAL_STABILITY * self.eta / self._max_modulus()

    def nominal_step(self) -> float:
        return self.dt_safety * self.stable_step()

    def bind(self, state, lattice) -> None:
        """``state.model``: the spring moduli, the bonds' host mirror, the glassy columns and each replica's
        factorised operators (and ``state.vitrification``)."""
        shape = (lattice.row_count, lattice.column_count)
        R = state.replica_count
        glassy_step = float("inf")
        if self.vitrification is not None:
            self.vitrification.bind(state, lattice, self.steps_per_advance)
            glassy_rate = self.E * self.vitrification.modulus_ratio / self.eta
            glassy_step = self.dt_safety * RK4_REAL_STABILITY / glassy_rate
        free = np.zeros(shape, bool)
        free[1:-1] = True
        free = free.ravel()
        top = np.zeros(shape, bool)
        top[-1] = True
        f = GeneralFields(
            lattice=lattice,
            modulus_up=np.full(shape, self.E) if self.modulus_up is None else np.asarray(self.modulus_up, float),
            modulus_right=np.full(shape, self.E) if self.modulus_right is None else np.asarray(self.modulus_right,
                                                                                               float),
            bonds=state.bonds.numpy().copy(),
            glassy=np.zeros((R, lattice.column_count), bool) if self.vitrification is None
            else state.vitrification.glassy_columns(),
            glassy_step=glassy_step, free=free, top=top.ravel()[~free],
            no_equilibrium=wp.zeros((1, 1, 1), dtype=wp.float64, device=state.device))
        f.operators = [self._factorise(f, r) for r in range(R)]
        state.model = f

    def _vertical_moduli(self, f: "GeneralFields", r: int) -> np.ndarray:
        """[rows, cols] E of replica r's vertical springs, the glassy columns' at E_G."""
        if not f.glassy[r].any():
            return f.modulus_up
        glassy = self.vitrification.glassy_springs(f.lattice, f.glassy[r])
        return np.where(glassy, f.modulus_up * self.vitrification.modulus_ratio, f.modulus_up)

    def vertical_moduli(self, state, r: int) -> np.ndarray:
        """[rows, cols] vertical spring moduli of replica r relative to the shear springs' (arrest check)."""
        return self._vertical_moduli(state.model, r) / self.E

    def _factorise(self, f: "GeneralFields", r: int) -> dict:
        lap = weighted_laplacian(f.bonds[r])
        free, b = f.free, ~f.free
        return {"solve": spla.splu(lap[free][:, free].tocsc()).solve, "L_FB": lap[free][:, b],
                **self._stiffness(f, r)}

    def _stiffness(self, f: "GeneralFields", r: int) -> dict:
        stiff = weighted_laplacian(f.bonds[r], self._vertical_moduli(f, r) / self.eta, f.modulus_right / self.eta)
        free, b = f.free, ~f.free
        return {"K_FF": stiff[free][:, free], "K_FB": stiff[free][:, b]}

    def event_launches(self, state) -> list:
        return [] if self.vitrification is None else self.vitrification.locate_launches(state)

    def after_step_launches(self, state) -> list:
        return [] if self.vitrification is None else self.vitrification.update_launches(state, self.steps_per_advance)

    def _follow_glassy_zone(self, state, active: np.ndarray, h: np.ndarray) -> bool:
        """Rebuild the stiffness of replicas whose glassy zone moved; cap their steps while glassy.

        Returns True when a step was shortened (``h`` [R] is changed in place)."""
        f = state.model
        glassy = state.vitrification.glassy_columns()
        for r in np.flatnonzero((glassy != f.glassy).any(axis=1)):
            f.glassy[r] = glassy[r]
            f.operators[r].update(self._stiffness(f, r))
        capped = (active == 1) & f.glassy.any(axis=1) & (h > f.glassy_step)
        h[capped] = f.glassy_step
        return bool(capped.any())

    def crossing_inputs(self, state) -> list:
        return [state.model.no_equilibrium, wp.float64(0.0)]

    def kernel_modules(self) -> list:
        """Its step runs on the host: only the vitrified zone's kernels."""
        return [] if self.vitrification is None else self.vitrification.kernel_modules()

    def trial_step_launches(self, state) -> list:
        return [HostStep(lambda: self._trial_step(state))]

    def restored(self, state) -> None:
        """The operators of the restored bonds and glassy zone (the factorisation is deterministic)."""
        f = state.model
        f.operators = [self._factorise(f, r) for r in range(f.bonds.shape[0])]

    def _rate(self, f, op, u_free, top, top_speed):
        """du_F/dt for the free beads (float64) with the top row at ``top`` moving at ``top_speed``."""
        u_b = np.where(f.top, top, 0.0)
        v_b = np.where(f.top, top_speed, 0.0)
        return op["solve"](-(op["K_FF"] @ u_free + op["K_FB"] @ u_b) - op["L_FB"] @ v_b)

    def _trial_step(self, s) -> None:
        f = s.model
        disp = s.displacement.numpy()
        parity, active = s.parity.numpy(), s.active.numpy()
        t, h = s.time.numpy(), s.step.numpy().copy()
        offset, speed = s.top_offset.numpy(), s.top_speed.numpy()
        if self.vitrification is not None and self._follow_glassy_zone(s, active, h):
            s.step.assign(h)  # the driver accepts or re-steps with the step this trial used
        rows, cols = f.lattice.row_count, f.lattice.column_count
        for r in np.flatnonzero(active):
            op, p = f.operators[r], parity[r]
            top = lambda c: offset[r] + speed[r] * (t[r] + c * h[r])  # noqa: E731
            u0 = disp[p, r].astype(np.float64).ravel()[f.free]
            k1 = self._rate(f, op, u0, top(0.0), speed[r])
            k2 = self._rate(f, op, u0 + 0.5 * h[r] * k1, top(0.5), speed[r])
            k3 = self._rate(f, op, u0 + 0.5 * h[r] * k2, top(0.5), speed[r])
            k4 = self._rate(f, op, u0 + h[r] * k3, top(1.0), speed[r])
            trial = np.zeros(rows * cols)
            trial[f.free] = u0 + h[r] / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4)
            trial = trial.reshape(rows, cols)
            trial[-1] = top(1.0)
            disp[1 - p, r] = trial
        if wp.get_device(s.device).is_cuda:
            s.displacement.assign(disp)

    def after_breaks(self, state, events: dict) -> None:
        f = state.model
        for r in np.unique(events["replica"]):
            sel = events["replica"] == r
            up = events["kind"][sel] == 0
            rows, cols = events["row"][sel], events["column"][sel]
            f.bonds[r, rows[up], cols[up]] &= ~np.uint8(BOND_UP)
            f.bonds[r, rows[~up], cols[~up]] &= ~np.uint8(BOND_RIGHT)
            f.operators[r] = self._factorise(f, r)


@dataclass
class GeneralFields(Part):
    """The general integrator's arrays in the State (``state.model``), all on the host but one."""

    lattice: Lattice  # the geometry (not an array)
    modulus_up: np.ndarray  # [rows, cols] float64: E of each vertical spring (force / area)
    modulus_right: np.ndarray  # [rows, cols] float64: E of each shear spring
    bonds: np.ndarray  # [R, rows, cols] uint8: host mirror of state.bonds, kept in step with the break events
    glassy: np.ndarray  # [R, cols] bool: the glassy columns the operators were built for
    glassy_step: float  # the RK4 step while a column is glassy (time; inf: no vitrified tip)
    free: np.ndarray  # [rows * cols] bool: the free beads (all but the bottom and top rows)
    top: np.ndarray  # [boundary beads] bool: the top row's beads among the boundary beads
    no_equilibrium: wp.array  # [1, 1, 1] float64: the crossing search's dummy equilibrium (no closed form)
    operators: list = field(default_factory=list)  # per replica: L_FF's factorisation, L_FB, K_FF, K_FB

    PREFIX = "model"

    def restore(self, state, arrays: dict) -> None:
        """The bonds and glassy zone as restored; nothing of its own is checkpointed (the zone is
        ``state.vitrification``'s), and the operators are made again from them by the model."""
        self.bonds = state.bonds.numpy().copy()
        if state.vitrification is not None:
            self.glassy = state.vitrification.glassy_columns()
        self.operators = []  # made again by the model (GeneralSingleRelaxationModel.restored)


"""Model with multi relaxation times (paper Eq. 5): friction on every bead.

    gamma du_m/dt = k * sum over intact springs (u_m' - u_m),   k = E d, gamma = eta d.

The model chooses how it is stepped (:meth:`MultiRelaxationModel.stepper`). By default
(``far_field_tolerance``) only the columns near the tip are stepped (:mod:`warpcrack.window`),
from break to break with the exact Chebyshev expansion of the linear flow between breaks
(``window_integrator = chebyshev``, :mod:`warpcrack.window.chebyshev`): no time step, a series
tolerance instead. ``auto`` (the default) takes it wherever it is the faster
(:func:`warpcrack.window.window_integrator_for`).

Every-column stepping (``far_field_tolerance = null``), ``window_integrator = rk4`` and the
vitrified tip use classical RK4; the launches below are the every-column path. A break is
located inside a step, so the step only needs to resolve the smooth dynamics
between breaks; its size is a fraction ``dt_safety`` of RK4's stability limit on the
negative real axis, ``2.785 / lambda_max``, with ``lambda_max <= 8 E / eta`` by Gershgorin
(at most four springs per bead), and at most 1 / ``steps_per_advance`` of the time between
two tip advances (:func:`warpcrack.kernels.capped_step`): a fast crack breaks a spring every
two or three stability-limited steps, which alone errs by 1e-3 in V at eps = 0.3.

With a vitrified crack tip (:mod:`warpcrack.vitrification`) the glassy springs are E_G / E
times stiffer, which would shrink an explicit step as much everywhere. Instead the step is
Strang-split: half a step of the exact flow of the extra stiffness E_G - E of the glassy
columns, the RK4 step of the lattice with every spring at E, and the other half step. Both
sub-flows are contractions, so the soft step stays stable, and the splitting is second
order in the step (tested against plain RK4 with a step small enough for E_G).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import warp as wp

from .. import kernels
from ..config import MultiModelConfig
from ..vitrification import TipVitrification
from ..window import WindowExtent, WindowStepper
from .base import Model, Stepper
from .every_column import EveryColumnStepper

RK4_REAL_STABILITY = 2.785293563405282  # |z| where R(z) = 1 + z + z^2/2 + z^3/6 + z^4/24 = -1


_DEFAULT = MultiModelConfig  # one default per setting: the schema's


@dataclass
class MultiRelaxationModel(Model):
    E: float
    eta: float
    strain_critical: float
    dt_safety: float = _DEFAULT.dt_safety
    break_scope: str = _DEFAULT.break_scope
    vitrification: TipVitrification | None = None
    far_field_tolerance: float | None = _DEFAULT.far_field_tolerance  # the window's (warpcrack.window); None: every column
    window_integrator: str = _DEFAULT.window_integrator  # the window's integrator: "chebyshev", "rk4" or "auto"
    series_tolerance: float = _DEFAULT.series_tolerance  # chebyshev: dropped tail of each step's series
    steps_per_advance: float = _DEFAULT.steps_per_advance  # RK4: at least this many steps between two tip advances
    _rounding_carry: wp.array | None = field(default=None, init=False, repr=False)  # set by bind

    name = "multi"
    updates_after_breaks = False

    @classmethod
    def from_config(cls, cfg, vitrification: TipVitrification | None = None) -> "MultiRelaxationModel":
        """The model of a ``conf/model/multi`` node (every key is in the schema: no fallbacks)."""
        tol = cfg.far_field_tolerance
        return cls(float(cfg.E), float(cfg.eta), float(cfg.strain_critical), float(cfg.dt_safety),
                   str(cfg.break_scope), vitrification, None if tol is None else float(tol),
                   str(cfg.window_integrator), float(cfg.series_tolerance), float(cfg.steps_per_advance))

    @property
    def relax_rate(self) -> float:
        """k / gamma = E / eta, units 1/time."""
        return self.E / self.eta

    @property
    def spectral_radius(self) -> float:
        """lambda = 8 E / eta >= the largest rate of the lattice's modes (Gershgorin), 1/time."""
        return 8.0 * self.relax_rate

    def stable_step(self) -> float:
        return RK4_REAL_STABILITY / self.spectral_radius

    def nominal_step(self) -> float:
        return self.dt_safety * self.stable_step()

    def stepper(self, lattice, drive, device: str) -> Stepper:
        """The one place where the multi model's integrator is chosen: the window
        (:mod:`warpcrack.window`; its integrator ``window_integrator``) wherever it applies,
        else every column with RK4. A vitrified tip steps with a split flow that the fused
        window kernels do not carry, and a force-loaded top row is not uniform in time like a
        driven one (the far field's closed forms assume a driven top): both step every column,
        as does ``far_field_tolerance = None``."""
        if self.far_field_tolerance is None or self.vitrification is not None or drive.top_free:
            return EveryColumnStepper(self, lattice, device)
        extent = WindowExtent.for_tolerance(lattice, self.far_field_tolerance)
        # a pull that may break any row can tear the flaps parked behind the tip: their first breaks
        # are searched before the run (warpcrack.window.wake)
        pulled = bool(np.any(drive.top_speed != 0.0)) and self.breakable_row(lattice) < 0
        return WindowStepper(self, extent, lattice, drive.replica_count, device, pulled)

    def breakable_row(self, lattice) -> int:
        return lattice.crack_row if self.break_scope == "crack_layer" else -1

    def bind(self, state, lattice) -> None:
        shape = state.displacement.shape[1:]
        self._stage_a = wp.zeros(shape, dtype=wp.float32, device=state.device)
        self._stage_b = wp.zeros(shape, dtype=wp.float32, device=state.device)
        self._stage_acc = wp.zeros(shape, dtype=wp.float32, device=state.device)
        self._no_equilibrium = wp.zeros((1, 1, 1), dtype=wp.float64, device=state.device)
        self._crack_row = lattice.crack_row
        self._state = state
        # what float32 rounding dropped from each bead's last update (the compensated sum of
        # kernels.multi_rk4_stage): [2, R, rows, cols], parity-buffered like the displacement
        self._rounding_carry = wp.zeros(state.displacement.shape, dtype=wp.float32, device=state.device)
        if self.vitrification is not None:
            self.vitrification.bind(state, lattice, self.steps_per_advance)
            self._mode_scratch = wp.zeros(shape, dtype=wp.float64, device=state.device)

    def crossing_inputs(self, state) -> list:
        """No closed-form crossing: the driver interpolates (a dummy equilibrium, inv_tau = 0)."""
        return [self._no_equilibrium, wp.float64(0.0)]

    def trial_step_launches(self, state) -> list:
        """Recorded launches that write the trial state (replayed by the driver each iteration)."""
        grid = (state.displacement.shape[1], state.displacement.shape[3])
        split = self.vitrification is not None
        # stage buffers: 0 reads the state -> a; 1 reads a -> b; 2 reads b -> a; 3 reads a -> trial
        ins = (self._stage_a, self._stage_a, self._stage_b, self._stage_a)
        outs = (self._stage_a, self._stage_b, self._stage_a, self._stage_b)
        rk4 = [
            wp.launch(
                kernels.multi_rk4_stage, dim=grid, device=state.device, record_cmd=True,
                inputs=[state.displacement, state.parity, state.bonds, state.active, state.time, state.step,
                        state.top_offset, state.top_speed, ins[stage], self._stage_acc, outs[stage],
                        wp.float32(self.relax_rate), stage, int(split), state.top_free, state.top_load,
                        self._rounding_carry, 0])
            for stage in range(4)
        ]
        if not split:
            return rk4
        v = self.vitrification
        extra_rate = wp.float64((v.modulus_ratio - 1.0) * self.relax_rate)  # (E_G - E) / eta
        half = [
            wp.launch(
                kernels.glassy_column_flow, dim=grid, device=state.device, record_cmd=True,
                inputs=[state.displacement, self._rounding_carry, state.parity, state.bonds, state.active, v.glassy,
                        state.step,
                        wp.float64(0.5), extra_rate, self._crack_row, int(v.include_crack_spring), copy,
                        self._mode_scratch, 0])
            for copy in (1, 0)
        ]
        return [half[0], *rk4, half[1]]

    def event_launches(self, state) -> list:
        return [] if self.vitrification is None else self.vitrification.locate_launches(state)

    def after_step_launches(self, state) -> list:
        return [] if self.vitrification is None else self.vitrification.update_launches()

    def device_bytes(self) -> int:
        arrays = (self._stage_a, self._stage_b, self._stage_acc, self._rounding_carry)
        return sum(a.capacity for a in arrays if a is not None)

    def checkpoint(self) -> dict:
        """The model's own state beyond the driver's arrays (for checkpoints): the accepted
        rounding carry [R, rows, cols] float32 (every-column stepping) and the glassy zone."""
        out = {} if self.vitrification is None else self.vitrification.checkpoint()
        if self._rounding_carry is not None:  # bound: every-column stepping
            carry, parity = self._rounding_carry.numpy(), self._state.parity.numpy()
            out["rounding_carry"] = np.stack([carry[parity[r], r] for r in range(parity.size)])
        return out

    def restore(self, state, arrays: dict) -> None:
        if self.vitrification is not None:
            self.vitrification.restore(arrays)
        if self._rounding_carry is not None:  # both buffers: the next trial reads either
            self._rounding_carry.assign(np.stack([arrays["rounding_carry"]] * 2))

    def vertical_moduli(self, r: int) -> np.ndarray | None:
        """[rows, cols] vertical spring moduli of replica r relative to E (None: uniform)."""
        if self.vitrification is None:
            return None
        glassy = self.vitrification.glassy_springs(self.vitrification.glassy_columns()[r])
        return np.where(glassy, self.vitrification.modulus_ratio, 1.0)

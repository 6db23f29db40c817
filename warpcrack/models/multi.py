"""Model with multi relaxation times (paper Eq. 5): friction on every bead.

    gamma du_m/dt = k * sum over intact springs (u_m' - u_m),   k = E d, gamma = eta d.

Integrated with classical RK4. The driver locates each break inside a step, so the step
only needs to resolve the smooth dynamics between breaks; its size is a fraction
``dt_safety`` of RK4's stability limit on the negative real axis, ``2.785 / lambda_max``,
with ``lambda_max <= 8 E / eta`` by Gershgorin (at most four springs per bead).
"""

from __future__ import annotations

from dataclasses import dataclass

import warp as wp

from .. import kernels

RK4_REAL_STABILITY = 2.785293563405282  # |z| where R(z) = 1 + z + z^2/2 + z^3/6 + z^4/24 = -1


@dataclass
class MultiRelaxationModel:
    E: float
    eta: float
    strain_critical: float
    dt_safety: float
    break_scope: str = "all"

    name = "multi"
    updates_after_breaks = False

    @classmethod
    def from_config(cls, cfg) -> "MultiRelaxationModel":
        return cls(float(cfg.E), float(cfg.eta), float(cfg.strain_critical), float(cfg.dt_safety),
                   str(cfg.break_scope))

    @property
    def relax_rate(self) -> float:
        """k / gamma = E / eta, units 1/time."""
        return self.E / self.eta

    def stable_step(self) -> float:
        return RK4_REAL_STABILITY / (8.0 * self.relax_rate)

    def nominal_step(self) -> float:
        return self.dt_safety * self.stable_step()

    def breakable_row(self, lattice) -> int:
        return lattice.crack_row if self.break_scope == "crack_layer" else -1

    def bind(self, state, lattice) -> None:
        shape = state.displacement.shape[1:]
        self._stage_a = wp.zeros(shape, dtype=wp.float32, device=state.device)
        self._stage_b = wp.zeros(shape, dtype=wp.float32, device=state.device)
        self._stage_acc = wp.zeros(shape, dtype=wp.float32, device=state.device)
        self._no_equilibrium = wp.zeros((1, 1, 1), dtype=wp.float64, device=state.device)

    def crossing_inputs(self, state) -> list:
        """No closed-form crossing: the driver interpolates (a dummy equilibrium, inv_tau = 0)."""
        return [self._no_equilibrium, wp.float64(0.0)]

    def trial_step_launches(self, state) -> list:
        """Recorded launches that write the trial state (replayed by the driver each iteration)."""
        # stage buffers: 0 reads the state -> a; 1 reads a -> b; 2 reads b -> a; 3 reads a -> trial
        ins = (self._stage_a, self._stage_a, self._stage_b, self._stage_a)
        outs = (self._stage_a, self._stage_b, self._stage_a, self._stage_b)
        return [
            wp.launch(
                kernels.multi_rk4_stage,
                dim=(state.displacement.shape[1], state.displacement.shape[3]),
                inputs=[state.displacement, state.parity, state.bonds, state.active, state.time, state.step,
                        state.top_offset, state.top_speed, ins[stage], self._stage_acc, outs[stage],
                        wp.float32(self.relax_rate), stage, 0],
                device=state.device,
                record_cmd=True,
            )
            for stage in range(4)
        ]

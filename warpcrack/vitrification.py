"""Vitrification of the crack tip (paper Sec. III.C): the model of the velocity jump.

Once the strain exceeds eps_J, the vertical springs of the column at the crack tip switch
from the rubbery modulus E to the glassy modulus E_G. The paper leaves the details open;
each is a setting here (``conf/vitrification``):

* ``trigger``: ``global`` (default, the paper's): the applied strain u_top / L reached eps_J.
  Under fixed grip that is the whole run or none of it; under pulling it happens at
  ``t_J = (eps_J L - u_top(0)) / U``, and the driver lands a step on t_J.
  ``local``: the strain of the crack-tip spring itself reached eps_J, latched for that tip
  column (the driver locates the crossing inside the step, as it does a break). Every tip
  spring passes eps_J on its way to eps_c, so with eps_J < eps_c the tip goes glassy in
  every break cycle: the crack speeds up at every applied strain, with no jump at
  ``(eps_J / eps_c)^2 G_c``.
* ``include_crack_spring``: whether the crack-tip spring is among the glassy springs
  (default no). A glassy tip spring is E_G / E times stiffer than its neighbours, so it
  takes the strain far more slowly: the crack slows down or arrests instead of jumping.
  With it excluded the stiff column above and below transmits the grip to the tip spring
  at once, and the crack jumps, which is the paper's mechanism.
* ``zone_width``: glassy columns from the tip on (default 1, the tip column).
* ``revert``: whether a column returns to E once the tip has passed it (default yes: only
  the tip vicinity is glassy, as in the paper's discussion).

This module owns the zone's arrays (a part of the run's State) and the launches that move it; the models
use ``glassy[r, c]`` to stiffen those columns. The multi model treats the stiff springs by
Strang splitting (their extra stiffness relaxes exactly, see
:func:`warpcrack.models.multi_kernels.glassy_column_flow`), so its step stays the soft one; the general
single model sets the moduli of its RK4 step from the same flags.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import warp as wp

from . import kernels, vitrification_kernels
from .lattice import Lattice
from .state import Part

TRIGGERS = ("global", "local")


@dataclass
class VitrifiedZone(Part):
    """The zone's arrays in the State (``state.vitrification``), per replica."""

    lattice: Lattice  # the geometry the zone lives on (not an array: never checkpointed)
    vitrify_time: wp.array  # [R] float64 (time): the global trigger's onset t_J (inf: none; local trigger: inf)
    tip: wp.array  # [R] int32: the crack tip the zone was placed for
    latched_tip: wp.array  # [R] int32: the tip column whose spring reached eps_J (local trigger; -1: none)
    zone_start: wp.array  # [R] int32: the zone's first column (-1: no zone)
    glassy: wp.array  # [R, cols] uint8: 1 where a column is glassy

    PREFIX = "model_vitrification"  # the name checkpoints carry: the model's vitrified tip
    CHECKPOINT = ("tip", "latched_tip", "zone_start", "glassy")

    def glassy_columns(self) -> np.ndarray:
        """[R, cols] bool, the glassy columns now (a host copy)."""
        return self.glassy.numpy().astype(bool)


@dataclass(frozen=True)
class TipVitrification:
    """The settings; the zone itself is a part of the run's State (:class:`VitrifiedZone`)."""

    strain_jump: float  # eps_J
    modulus_ratio: float  # E_G / E
    trigger: str = "global"  # global | local
    include_crack_spring: bool = False
    zone_width: int = 1  # columns
    revert: bool = True

    @classmethod
    def from_config(cls, cfg) -> "TipVitrification | None":
        if not cfg.enabled:
            return None
        return cls(float(cfg.strain), float(cfg.modulus_ratio), str(cfg.trigger), bool(cfg.include_crack_spring),
                   int(cfg.zone_width), bool(cfg.revert))

    def bind(self, state, lattice, steps_per_advance: float = 0.0) -> None:
        """Set ``state.vitrification``, the zone placed for the start state.

        Sets ``state.landing_time`` to the onset t_J of a global trigger under pulling. A zone
        switching on restarts the model's RK4 step cap (``steps_per_advance``; 0: none).
        """
        R = state.time.shape[0]
        device = state.device
        offset, speed = state.top_offset.numpy(), state.top_speed.numpy()
        strain_now = offset / lattice.sample_height
        onset = np.full(R, np.inf)
        pulled = speed > 0
        onset[pulled] = (self.strain_jump * lattice.sample_height - offset[pulled]) / speed[pulled]
        onset = np.where(strain_now >= self.strain_jump, 0.0, onset)  # fixed grip at or above eps_J: from t = 0
        if self.trigger == "global":
            landing = state.landing_time.numpy()
            state.landing_time.assign(np.where(onset > 0, np.minimum(landing, onset), landing))
        state.vitrification = VitrifiedZone(
            lattice=lattice,
            vitrify_time=wp.array(onset if self.trigger == "global" else np.full(R, np.inf), dtype=wp.float64,
                                  device=device),
            tip=wp.array(np.full(R, lattice.crack_length, np.int32), dtype=wp.int32, device=device),
            latched_tip=wp.array(np.full(R, -1, np.int32), dtype=wp.int32, device=device),
            zone_start=wp.array(np.full(R, -1, np.int32), dtype=wp.int32, device=device),
            glassy=wp.zeros((R, lattice.column_count), dtype=wp.uint8, device=device))
        self._update_launch(state, steps_per_advance).launch()

    def _update_launch(self, state, steps_per_advance: float):
        """The recorded launch that moves the tip and the glassy zone after an iteration's breaks."""
        return wp.launch(
            vitrification_kernels.update_tip_zone, dim=state.replica_count, device=state.device, record_cmd=True,
            inputs=[kernels.replica_arrays(state), vitrification_kernels.tip_zone(self, state),
                    wp.float64(1e-9 * state.nominal_step), wp.float64(steps_per_advance),
                    wp.float64(state.nominal_step * kernels.FIRST_STEP_FRACTION)])

    def kernel_modules(self) -> list:
        """(Warp module, None) of the zone's kernels (:mod:`warpcrack.vitrification_kernels`)."""
        return [(vitrification_kernels.update_tip_zone.module, None)]

    def locate_launches(self, state) -> list:
        """Launches folded into the crossing search (the local trigger's onset is an event)."""
        if self.trigger != "local":
            return []
        return [wp.launch(vitrification_kernels.locate_tip_strain_crossing, dim=state.time.shape[0],
                          device=state.device, record_cmd=True,
                          inputs=[kernels.replica_arrays(state), vitrification_kernels.tip_zone(self, state)])]

    def update_launches(self, state, steps_per_advance: float = 0.0) -> list:
        """Launches after the breaks of an iteration: move the tip and the glassy zone."""
        return [self._update_launch(state, steps_per_advance)]

    def glassy_springs(self, lattice, glassy_row: np.ndarray) -> np.ndarray:
        """[rows, cols] bool: the vertical springs made glassy by one replica's glassy columns ``glassy_row`` [cols]."""
        springs = np.broadcast_to(glassy_row, (lattice.row_count, glassy_row.size)).copy()
        if not self.include_crack_spring:
            springs[lattice.crack_row] = False
        return springs

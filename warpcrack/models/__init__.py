"""Lattice models, swappable behind one small interface used by the driver.

A model provides:

* ``name``; ``strain_critical``; ``breakable_row(lattice)`` (-1: every spring may break);
* ``nominal_step()``: the integrator step it wants, chosen from its stability limit;
* ``bind(state, lattice)``: allocate its arrays on the state's device;
* ``trial_step_launches(state)``: recorded Warp launches that write
  ``state.displacement[1 - parity]`` = the state advanced by ``state.step`` per replica,
  from ``state.displacement[parity]`` at ``state.time``.

* ``crossing_inputs(state)``: the equilibrium array and ``1/tau`` for the closed-form
  crossing of the crossing kernel (``1/tau = 0``: linear interpolation);
* optional ``event_launches(state)`` (more crossing searches, before the step is resolved),
  ``after_step_launches(state)`` (after the breaks) and ``vertical_moduli(r)`` (spring
  moduli relative to E, for the arrest check), used by the vitrified tip;
* optional ``active_region_extent(lattice)``: a :class:`warpcrack.active_region.WindowExtent`
  (or None) to step only the columns near the tip, with the fused kernel of
  :mod:`warpcrack.active_region` (the multi model's RK4; ``relax_rate`` gives its E/eta);
* ``updates_after_breaks``: when True, the driver calls ``after_breaks(state, events)``
  after every iteration that broke springs, before the next step (the single model
  re-solves its equilibrium there).

The driver owns event location, breaking and stop rules, so a model only integrates.
"""

from .multi import MultiRelaxationModel
from .single import SingleRelaxationModel
from .single_general import GeneralSingleRelaxationModel
from ..vitrification import TipVitrification


def build_model(cfg, vitrification_cfg=None):
    """The model of ``cfg`` (conf/model), with the vitrified tip of ``vitrification_cfg`` if enabled."""
    vitrification = TipVitrification.from_config(vitrification_cfg) if vitrification_cfg is not None else None
    if cfg.name == "multi":
        return MultiRelaxationModel.from_config(cfg, vitrification)
    if cfg.name == "single":
        if cfg.integrator == "general":
            return GeneralSingleRelaxationModel.from_config(cfg, vitrification)
        if vitrification is not None:  # config.validate says this in one line before any compute
            raise ValueError("model.integrator = exact needs uniform moduli; vitrification needs integrator = general")
        return SingleRelaxationModel.from_config(cfg)
    raise ValueError(f"unknown model.name {cfg.name!r}")


__all__ = ["GeneralSingleRelaxationModel", "MultiRelaxationModel", "SingleRelaxationModel", "build_model"]

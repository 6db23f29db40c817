"""The two protocols a lattice model meets: :class:`Model` (its physics, for the driver) and
:class:`Stepper` (how its replicas advance, chosen by the model).

The driver (:class:`warpcrack.simulation.Simulation`) holds one model and the one stepper the
model chose for the lattice, loading and device (:meth:`Model.stepper`). It owns the host reads,
the stop rules and the writers; the stepper owns the iterations between two host reads; the
model owns its integrator.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Protocol

import numpy as np

from .every_column import EveryColumnStepper

if TYPE_CHECKING:
    from ..breaking import BreakRule
    from ..lattice import Lattice
    from ..loading import Drive
    from ..state import SimState


class Stepper(Protocol):
    """Advances every replica of one :class:`~warpcrack.state.SimState` by whole integrator
    iterations (trial step, break located inside it, breaks, tip), with no host read unless
    the model needs one (a model that re-solves after breaks)."""

    name: str  # what it is, for logs: "every column", "window rk4", "window chebyshev"
    displacement_buffers: int  # of state.displacement: 2 (accepted and trial, by parity), or 1

    def kernel_modules(self) -> list:
        """(Warp module, block_dim or None) of every kernel it launches: the driver loads them before
        the run (compiling them on a first run: :mod:`warpcrack.kernel_cache`)."""

    def first_step(self) -> float:
        """The first step to try (time), before the driver lands it on a landing or stop time."""

    def bind(self, state: "SimState", rule: "BreakRule", iterations: int) -> None:
        """Allocate its arrays on the state's device and record its launches, ``iterations``
        whole iterations between two host reads."""

    def advance(self, iterations: int) -> None:
        """``iterations`` whole iterations of every running replica."""

    def accepted_fields(self) -> tuple[np.ndarray, np.ndarray]:
        """Host copies of the accepted displacement [R, rows, cols] float32 (length) and bonds
        [R, rows, cols] uint8 of every replica, the whole lattice; the device state untouched."""

    def device_bytes(self) -> int:
        """Device bytes it holds beyond the state (a diagnostic: scripts/bench.py)."""

    def checkpoint(self) -> dict:
        """Its own state beyond the driver's arrays (name -> numpy array), for a bitwise resume."""

    def restore(self, state: "SimState", arrays: dict) -> None:
        """Continue from :meth:`checkpoint` output, once the driver has restored its arrays."""


class Model:
    """What the driver asks of every lattice model; the defaults are those of a model with no
    extras (the multi and single models override what they have).

    A model that steps every column (:class:`warpcrack.models.every_column.EveryColumnStepper`)
    also provides ``bind(state, lattice)``, ``trial_step_launches(state)`` (recorded launches
    writing ``state.displacement[1 - parity]``, the state advanced by ``state.step`` from
    ``state.displacement[parity]``) and ``crossing_inputs(state)`` (the equilibrium array and
    ``1/tau`` of the closed-form crossing; ``1/tau = 0``: linear interpolation).
    """

    name: str
    E: float  # elastic modulus (spring constant k = E d)
    eta: float  # viscosity (friction gamma = eta d)
    strain_critical: float  # eps_c
    updates_after_breaks = False  # True: after_breaks(state, events) after every iteration that broke springs
    steps_per_advance = 0.0  # RK4 steps at least between two tip advances (0: no such cap)

    def nominal_step(self) -> float:
        """The integrator step it wants (time), from its stability limit."""
        raise NotImplementedError

    def breakable_row(self, lattice: "Lattice") -> int:
        """The only row whose springs may break, or -1: every row."""
        raise NotImplementedError

    def arrest_quiet_time(self, lattice: "Lattice") -> float:
        """How long a crack must break nothing before the driver asks whether the equilibrium of the present
        crack breaks anything more (time; ``run.arrest_quiet_time`` overrides it). By default five times the
        slowest relaxation of a chain of N springs with friction on its beads, eta N^2 / E: strains may still
        rise that long after a break."""
        return 5.0 * self.eta * lattice.height ** 2 / self.E

    def stepper(self, lattice: "Lattice", drive: "Drive", device: str) -> Stepper:
        """The stepper of this model on ``lattice`` under ``drive`` on ``device``: every column."""
        return EveryColumnStepper(self, lattice, device)

    def event_launches(self, state: "SimState") -> list:
        """Recorded launches that search more crossings, before a step is resolved."""
        return []

    def after_step_launches(self, state: "SimState") -> list:
        """Recorded launches run after the breaks of every iteration."""
        return []

    def after_breaks(self, state: "SimState", events: dict) -> None:
        """Called with the new events when ``updates_after_breaks``."""

    def active_columns(self, time: np.ndarray) -> tuple[int, int] | None:
        """The columns (first, last) the step must cover at ``time`` [R] (None: all)."""
        return None

    def vertical_moduli(self, r: int) -> np.ndarray | None:
        """[rows, cols] vertical spring moduli of replica r relative to E (None: uniform), for the arrest check."""
        return None

    def device_bytes(self) -> int:
        """Device bytes of its own arrays (bound by ``bind``)."""
        return 0

    def checkpoint(self) -> dict:
        """The model's own state beyond the driver's arrays (name -> numpy array)."""
        return {}

    def restore(self, state: "SimState", arrays: dict) -> None:
        """Continue from :meth:`checkpoint` output."""

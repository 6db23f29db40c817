"""The window's extent: how far the crack tip's disturbance reaches along the lattice.

Away from the tip the lattice is uniform along x. A disturbance of the tip field decays along
x like ``exp(-s |x|)``: in the tip frame, ``s^2 + (gamma V / k) s - lambda = 0`` (the steady
advection-diffusion of the lowest chain mode ``lambda``), whose roots give
``|s| >= acosh(1 + lambda / 2)`` both for the precursor ahead and for the influence of the
rear boundary on the tip. So a window of ``ln(1 / tolerance) / s`` columns on each side bounds
the truncation error of the field at the tip by ``tolerance`` (relative), at every crack
speed. ``model.far_field_tolerance`` sets it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass


def _slowest_decay(springs: int, held_both_ends: bool) -> float:
    """acosh(1 + lambda/2) of the lowest Laplacian mode of a chain of ``springs`` springs."""
    if springs <= 0:
        return math.inf
    lam = 2.0 * (1.0 - math.cos(math.pi / springs)) if held_both_ends else \
        2.0 * (1.0 - math.cos(math.pi / (2 * springs + 1)))
    return math.acosh(1.0 + 0.5 * lam)


@dataclass(frozen=True)
class WindowExtent:
    """Columns integrated around the tip: ``tip - behind .. tip + ahead`` (plus one ghost each side)."""

    behind: int
    ahead: int

    @classmethod
    def for_tolerance(cls, lattice, tolerance: float) -> "WindowExtent":
        decades = math.log(1.0 / tolerance)
        s_ahead = _slowest_decay(lattice.height, True)
        # the wake: the crack layer splits a column into a chain held at the bottom and one held at the top
        lower, upper = lattice.crack_row, lattice.height - lattice.crack_row - 1
        s_behind = min(_slowest_decay(lower, False), _slowest_decay(upper, False))
        # both sides reach past one lattice height, the bulk-failure distance (breaking.is_detached):
        # a break in the front ghost or in a parked column is then always detached from the tip
        reach = lattice.height + 2
        return cls(max(int(math.ceil(decades / s_behind)), reach), max(int(math.ceil(decades / s_ahead)), reach))

    @property
    def span(self) -> int:
        """Columns of the per-replica scratch: the window and both ghosts."""
        return self.behind + self.ahead + 3

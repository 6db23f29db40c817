"""Lattice geometry and the builder of its bond arrays (host numpy, copied to the device once).

Beads sit at columns ``i = 0..W`` and rows ``j = 0..N`` of a square lattice of spacing ``d``
(``L = N d``). Each bead owns the vertical spring to (i, j+1) and the horizontal spring to
(i+1, j); see :mod:`warpcrack.kernels` for the bit layout. The initial crack of length
``a0`` removes the vertical springs of the crack layer (rows ``crack_row`` - ``crack_row+1``)
at columns ``0..a0-1``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

BOND_UP = 1
BOND_RIGHT = 2


@dataclass(frozen=True)
class Lattice:
    """Time-invariant geometry. Sizes are counts; lengths are in units of ``spacing``."""

    height: int  # N: springs in series along y
    width: int  # W: springs in series along x
    spacing: float  # d
    crack_length: int  # a0 / d
    crack_row: int  # lower row of the crack layer

    @classmethod
    def from_config(cls, cfg) -> "Lattice":
        row = cfg.height // 2 if cfg.crack_row is None else int(cfg.crack_row)
        return cls(int(cfg.height), int(cfg.width), float(cfg.spacing), int(cfg.crack_length), row)

    @property
    def row_count(self) -> int:
        return self.height + 1

    @property
    def column_count(self) -> int:
        return self.width + 1

    @property
    def sample_height(self) -> float:
        """L = N d."""
        return self.height * self.spacing

    def bead_heights(self) -> np.ndarray:
        """Reference y of each row, shape [rows], units of length."""
        return np.arange(self.row_count) * self.spacing

    def intact_bonds(self, replica_count: int) -> np.ndarray:
        """Bond bits of the uncut lattice, shape [R, rows, cols], uint8."""
        bits = np.full((self.row_count, self.column_count), BOND_UP | BOND_RIGHT, dtype=np.uint8)
        bits[-1, :] &= ~np.uint8(BOND_UP)  # the top row has nothing above it
        bits[:, -1] &= ~np.uint8(BOND_RIGHT)  # the right edge has nothing to its right
        return np.broadcast_to(bits, (replica_count,) + bits.shape).copy()

    def cut_initial_crack(self, bonds: np.ndarray) -> np.ndarray:
        """Remove the crack-layer vertical springs at columns < a0, in place; returns ``bonds``."""
        bonds[:, self.crack_row, : self.crack_length] &= ~np.uint8(BOND_UP)
        return bonds

    def bonds_after(self, events: dict, replica_count: int) -> np.ndarray:
        """Bond bits [R, rows, cols] uint8 of the initial cracked lattice with every spring of
        ``events`` removed (dict of [n] arrays replica, row, column, kind: 0 vertical, 1
        shear). Every broken spring is an event, so this is the lattice at any time of a
        run, from its event log alone (tested equal to the stored final bonds)."""
        bonds = self.cut_initial_crack(self.intact_bonds(replica_count))
        kind = np.asarray(events["kind"])
        index = (np.asarray(events["replica"]), np.asarray(events["row"]), np.asarray(events["column"]))
        for k, bit in ((0, BOND_UP), (1, BOND_RIGHT)):
            sel = kind == k
            bonds[tuple(a[sel] for a in index)] &= ~np.uint8(bit)
        return bonds

"""Quasi-static elastic equilibrium of a cracked lattice (host, scipy sparse direct solve).

The equilibrium ``u*`` of either model solves the graph Laplace equation
``sum over intact springs (u_m' - u_m) = 0`` at every free bead, with row 0 at 0 and the top
row at ``u_top``. It is what the multi model relaxes to when no spring breaks, so it decides
whether a quiet crack has arrested for good: the crack can move again only if some
breakable spring of ``u*`` reaches ``strain_critical``. Because ``u*`` is linear in
``u_top``, ``u*`` at unit applied strain gives the stress concentration factor ``K`` of the
crack, and the quasi-static propagation threshold ``epsilon_0 = strain_critical / K``.

Beads in clusters cut off from both boundary rows carry no load; they are set to their
current mean (no internal strain), which is their equilibrium up to a rigid shift.
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla
from scipy.sparse.csgraph import connected_components

from .lattice import BOND_RIGHT, BOND_UP, Lattice


def _bond_pairs(bonds: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Flat bead indices (a, b) of every intact spring; bonds is [rows, cols] uint8."""
    rows, cols = bonds.shape
    idx = np.arange(rows * cols).reshape(rows, cols)
    up = (bonds & BOND_UP) != 0
    right = (bonds & BOND_RIGHT) != 0
    up[-1, :] = False
    right[:, -1] = False
    a = np.concatenate([idx[up], idx[right]])
    b = np.concatenate([idx[np.roll(up, 1, axis=0)], idx[np.roll(right, 1, axis=1)]])
    return a, b


def equilibrium_displacement(bonds: np.ndarray, top_displacement: float, current: np.ndarray | None = None) -> np.ndarray:
    """``u*`` of one replica: shape [rows, cols], units of length.

    bonds: [rows, cols] uint8 bond bits; top_displacement: u of the top row (length);
    current: [rows, cols] present displacement, used only for floating clusters.
    """
    rows, cols = bonds.shape
    n = rows * cols
    a, b = _bond_pairs(bonds)
    adjacency = sp.coo_matrix((np.ones(a.size), (a, b)), shape=(n, n)).tocsr()
    adjacency = adjacency + adjacency.T
    laplacian = sp.diags(np.asarray(adjacency.sum(axis=1)).ravel()) - adjacency

    fixed = np.zeros(n, dtype=bool)
    fixed[:cols] = True
    fixed[-cols:] = True
    value = np.zeros(n)
    value[-cols:] = top_displacement

    _, label = connected_components(adjacency, directed=False)
    anchored = np.isin(label, np.unique(label[fixed]))
    free = anchored & ~fixed
    u = value.copy()
    if free.any():
        lap = laplacian.tocsr()
        rhs = -lap[free][:, fixed] @ value[fixed]
        u[free] = spla.spsolve(lap[free][:, free].tocsc(), rhs)
    floating = ~anchored
    if floating.any():
        cur = np.zeros(n) if current is None else np.asarray(current, dtype=np.float64).ravel()
        for lab in np.unique(label[floating]):
            members = label == lab
            u[members] = cur[members].mean()
    return u.reshape(rows, cols)


def spring_strains(u: np.ndarray, bonds: np.ndarray, spacing: float) -> tuple[np.ndarray, np.ndarray]:
    """Strains of the intact springs: (vertical [rows, cols], horizontal |.| [rows, cols]); NaN where absent."""
    vertical = np.full(u.shape, np.nan)
    horizontal = np.full(u.shape, np.nan)
    up = (bonds[:-1] & BOND_UP) != 0
    right = (bonds[:, :-1] & BOND_RIGHT) != 0
    vertical[:-1][up] = ((u[1:] - u[:-1]) / spacing)[up]
    horizontal[:, :-1][right] = (np.abs(u[:, 1:] - u[:, :-1]) / spacing)[right]
    return vertical, horizontal


def max_breakable_strain(u: np.ndarray, bonds: np.ndarray, spacing: float, breakable_row: int) -> float:
    """Largest strain among springs allowed to break (breakable_row < 0: all springs)."""
    vertical, horizontal = spring_strains(u, bonds, spacing)
    if breakable_row >= 0:
        return float(np.nanmax(vertical[breakable_row])) if np.isfinite(vertical[breakable_row]).any() else 0.0
    vals = np.concatenate([vertical[np.isfinite(vertical)], horizontal[np.isfinite(horizontal)]])
    return float(vals.max()) if vals.size else 0.0


def stress_concentration(lattice: Lattice, crack_length: int | None = None) -> float:
    """K: the largest spring strain of the equilibrium at unit applied strain, for a straight crack."""
    a = lattice.crack_length if crack_length is None else crack_length
    bonds = lattice.intact_bonds(1)[0]
    bonds[lattice.crack_row, :a] &= ~np.uint8(BOND_UP)
    u = equilibrium_displacement(bonds, lattice.sample_height)
    return max_breakable_strain(u, bonds, lattice.spacing, -1)

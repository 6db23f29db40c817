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


def solve_laplace(bonds: np.ndarray, fixed: np.ndarray, values: np.ndarray,
                  modulus_up: np.ndarray | None = None) -> np.ndarray:
    """Elastic equilibrium on the spring graph: sum over intact springs k_s (u_nb - u) = 0 at free beads.

    bonds: [rows, cols] uint8; fixed: [rows, cols] bool (Dirichlet beads); values: [rows, cols]
    float64, the Dirichlet values and, for beads in clusters that touch no fixed bead (they
    carry no load), the values whose cluster mean they take; modulus_up: [rows, cols] relative
    stiffness of each vertical spring (None: all springs equal). Returns [rows, cols] float64.
    """
    rows, cols = bonds.shape
    n = rows * cols
    a, b = _bond_pairs(bonds)
    adjacency = sp.coo_matrix((np.ones(a.size), (a, b)), shape=(n, n)).tocsr()
    adjacency = adjacency + adjacency.T
    laplacian = weighted_laplacian(bonds, modulus_up)
    fixed = fixed.ravel()
    value = np.asarray(values, dtype=np.float64).ravel()
    _, label = connected_components(adjacency, directed=False)
    anchored = np.isin(label, np.unique(label[fixed]))
    free = anchored & ~fixed
    u = value.copy()
    if free.any():
        rhs = -laplacian[free][:, fixed] @ value[fixed]
        u[free] = spla.spsolve(laplacian[free][:, free].tocsc(), rhs)
    floating = ~anchored
    if floating.any():
        for lab in np.unique(label[floating]):
            members = label == lab
            u[members] = value[members].mean()
    return u.reshape(rows, cols)


def equilibrium_displacement(bonds: np.ndarray, top_displacement: float, current: np.ndarray | None = None,
                             modulus_up: np.ndarray | None = None) -> np.ndarray:
    """``u*`` of one replica: shape [rows, cols], units of length.

    bonds: [rows, cols] uint8 bond bits; top_displacement: u of the top row (length);
    current: [rows, cols] present displacement, used only for floating clusters;
    modulus_up: [rows, cols] vertical spring moduli, relative to the shear springs (None: uniform).
    """
    rows, cols = bonds.shape
    fixed = np.zeros((rows, cols), dtype=bool)
    fixed[0] = fixed[-1] = True
    values = np.zeros((rows, cols)) if current is None else np.array(current, dtype=np.float64)
    values[0] = 0.0
    values[-1] = top_displacement
    return solve_laplace(bonds, fixed, values, modulus_up)


def _solve_strip(field: np.ndarray, bonds: np.ndarray, lo: int, hi: int) -> np.ndarray:
    """Equilibrium of the free beads (rows 1..N-1) of columns lo..hi, every other bead held.

    Columns are numbered column-major, so the graph Laplacian is symmetric positive definite
    and banded (bandwidth N - 1): one LAPACK banded Cholesky solve. Raises LinAlgError when
    the window holds a floating cluster (the matrix is then singular).
    """
    rows, cols = bonds.shape
    nf = rows - 2
    width = hi - lo + 1
    b = bonds[:, lo:hi + 1]
    up = (b & BOND_UP) != 0  # [rows, width]: spring (i, j)-(i, j+1)
    right = (b & BOND_RIGHT) != 0  # spring (i, j)-(i+1, j)
    left = (bonds[:, lo - 1] & BOND_RIGHT) != 0 if lo > 0 else np.zeros(rows, bool)
    # degree and right-hand side of each free bead, [nf, width]
    up_f, down_f = up[1:-1], up[:-2]
    right_f = right[1:-1].copy()
    if hi == cols - 1:
        right_f[:, -1] = False
    left_f = np.zeros((nf, width), bool)
    left_f[:, 1:] = right[1:-1, :-1]
    left_f[:, 0] = left[1:-1]
    degree = up_f.astype(float) + down_f + right_f + left_f
    rhs = np.zeros((nf, width))
    rhs[-1] += up_f[-1] * field[-1, lo:hi + 1]  # top row held
    rhs[0] += down_f[0] * field[0, lo:hi + 1]  # bottom row held
    if lo > 0:
        rhs[:, 0] += left_f[:, 0] * field[1:-1, lo - 1]
    if hi < cols - 1:
        rhs[:, -1] += right_f[:, -1] * field[1:-1, hi + 1]
    n = nf * width
    band = np.zeros((nf + 1, n))  # upper form: band[nf + i - j, j] = A[i, j]
    band[nf] = degree.T.ravel()
    vert = np.zeros((nf, width))  # coupling of (j, i) to (j + 1, i), on the free rows only
    vert[:-1] = up_f[:-1]
    band[nf - 1, 1:] = -vert.T.ravel()[:-1]
    band[0, nf:] = -right_f[:, :-1].T.ravel().astype(float)
    solution = solve_banded_spd(band, rhs.T.ravel())
    return solution.reshape(width, nf).T


def solve_banded_spd(band: np.ndarray, rhs: np.ndarray) -> np.ndarray:
    from scipy.linalg import solveh_banded

    return solveh_banded(band, rhs, check_finite=False)


def update_equilibrium_locally(field: np.ndarray, bonds: np.ndarray, columns: tuple[int, int], height: int,
                               tolerance: float = 1e-10) -> tuple[int, int]:
    """Re-solve the equilibrium ``field`` ([rows, cols], in place) after local bond changes.

    A break changes the equilibrium only near it: the change decays into the lattice over
    a few heights. The field is re-solved on a window of columns around ``columns`` (the
    first and last column whose springs changed), holding the old values one column beyond
    the window. The window starts 8 heights wide on each side and doubles until the change
    on its two edge columns is below ``tolerance`` (absolute, in the field's units), or it
    covers the whole lattice. Returns the window (first, last column) used.
    """
    rows, cols = bonds.shape
    margin = 8 * height
    while True:
        lo = max(0, columns[0] - margin)
        hi = min(cols - 1, columns[1] + 1 + margin)
        old = field[1:-1, lo:hi + 1].copy()
        try:
            new = _solve_strip(field, bonds, lo, hi)
        except np.linalg.LinAlgError:  # a floating cluster: the general solver handles it
            glo, ghi = max(0, lo - 1), min(cols - 1, hi + 1)
            sub_bonds = bonds[:, glo:ghi + 1].copy()
            sub_bonds[:, -1] &= ~np.uint8(BOND_RIGHT)
            fixed = np.zeros(sub_bonds.shape, dtype=bool)
            fixed[0] = fixed[-1] = True
            fixed[:, 0] |= glo < lo  # the held columns beyond the window
            fixed[:, -1] |= ghi > hi
            new = solve_laplace(sub_bonds, fixed, field[:, glo:ghi + 1])[1:-1, lo - glo:hi - glo + 1]
        change = np.abs(new - old)
        edge = max(change[:, 0].max() if lo > 0 else 0.0, change[:, -1].max() if hi < cols - 1 else 0.0)
        if edge <= tolerance or (lo == 0 and hi == cols - 1):
            field[1:-1, lo:hi + 1] = new
            return lo, hi
        margin *= 2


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


def static_threshold(lattice: Lattice, strain_critical: float) -> float:
    """eps_0 = eps_c / K: the applied strain at which the equilibrium crack's tip spring just reaches
    eps_c (the quasi-static propagation threshold; the bracketed one agrees to ~1e-3)."""
    return strain_critical / stress_concentration(lattice)


def weighted_laplacian(bonds: np.ndarray, weight_up: np.ndarray | None = None,
                       weight_right: np.ndarray | None = None) -> sp.csr_matrix:
    """Graph Laplacian of the intact springs, each weighted (default 1), over all beads.

    bonds, weight_up, weight_right: [rows, cols]; the weights of a bead's up and right
    springs. ``(L u)_m = sum over springs w_s (u_m - u_m')``. Returns [n, n], n = rows * cols.
    """
    rows, cols = bonds.shape
    n = rows * cols
    idx = np.arange(n).reshape(rows, cols)
    up = (bonds & BOND_UP) != 0
    right = (bonds & BOND_RIGHT) != 0
    up[-1, :] = False
    right[:, -1] = False
    wu = np.ones((rows, cols)) if weight_up is None else weight_up
    wr = np.ones((rows, cols)) if weight_right is None else weight_right
    a = np.concatenate([idx[up], idx[right]])
    b = np.concatenate([idx[np.roll(up, 1, axis=0)], idx[np.roll(right, 1, axis=1)]])
    w = np.concatenate([wu[up], wr[right]])
    adjacency = sp.coo_matrix((w, (a, b)), shape=(n, n)).tocsr()
    adjacency = adjacency + adjacency.T
    return (sp.diags(np.asarray(adjacency.sum(axis=1)).ravel()) - adjacency).tocsr()

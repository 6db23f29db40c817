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

import functools

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla
from scipy.sparse.csgraph import connected_components

from .lattice import BOND_RIGHT, BOND_UP, Lattice


_blas = None  # threadpoolctl's controller of the loaded BLAS libraries, made on first use


def one_blas_thread():
    """A context in which BLAS runs on one thread. The host's solves are many and small: on threads,
    two processes side by side (a sweep's jobs, the test suite's workers) slow each other 2 to 5
    times, their BLAS threads spinning on the same cores (docs/PERFORMANCE.md, "Tall lattices")."""
    global _blas
    if _blas is None:
        from threadpoolctl import ThreadpoolController

        _blas = ThreadpoolController()
    return _blas.limit(limits=1, user_api="blas")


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
    system = StripSystem(field, bonds, lo, hi)
    return solve_banded_spd(system.band(), system.rhs.T.ravel()).reshape(system.width, system.nf).T


class StripSystem:
    """The equilibrium equations A x = rhs of the free beads (rows 1..N-1) of columns lo..hi, with
    every other bead held at ``field`` ([rows, cols]); x is [N - 1, width], numbered column-major.

    Each free bead's intact springs to its four neighbours (``up``, ``down``, ``right``, ``left``,
    [N - 1, width] bool; a spring to a held bead counts in the degree and moves its value to the
    right-hand side)."""

    def __init__(self, field: np.ndarray, bonds: np.ndarray, lo: int, hi: int):
        rows, cols = bonds.shape
        self.lo, self.hi, self.nf, self.width = lo, hi, rows - 2, hi - lo + 1
        nf, width = self.nf, self.width
        b = bonds[:, lo:hi + 1]
        up = (b & BOND_UP) != 0  # [rows, width]: spring (i, j)-(i, j+1)
        right = (b & BOND_RIGHT) != 0  # spring (i, j)-(i+1, j)
        left = (bonds[:, lo - 1] & BOND_RIGHT) != 0 if lo > 0 else np.zeros(rows, bool)
        self.up, self.down = up[1:-1], up[:-2]
        self.right = right[1:-1].copy()
        if hi == cols - 1:
            self.right[:, -1] = False
        self.left = np.zeros((nf, width), bool)
        self.left[:, 1:] = right[1:-1, :-1]
        self.left[:, 0] = left[1:-1]
        self.degree = self.up.astype(float) + self.down + self.right + self.left
        rhs = np.zeros((nf, width))
        rhs[-1] += self.up[-1] * field[-1, lo:hi + 1]  # top row held
        rhs[0] += self.down[0] * field[0, lo:hi + 1]  # bottom row held
        if lo > 0:
            rhs[:, 0] += self.left[:, 0] * field[1:-1, lo - 1]
        if hi < cols - 1:
            rhs[:, -1] += self.right[:, -1] * field[1:-1, hi + 1]
        self.rhs = rhs

    def band(self) -> np.ndarray:
        """A in LAPACK's upper banded form, [N, n]: band[N - 1 + i - j, j] = A[i, j]."""
        nf, n = self.nf, self.nf * self.width
        band = np.zeros((nf + 1, n))
        band[nf] = self.degree.T.ravel()
        vert = np.zeros((nf, self.width))  # coupling of (j, i) to (j + 1, i), on the free rows only
        vert[:-1] = self.up[:-1]
        band[nf - 1, 1:] = -vert.T.ravel()[:-1]
        band[0, nf:] = -self.right[:, :-1].T.ravel().astype(float)
        return band

    def residual(self, x: np.ndarray) -> np.ndarray:
        """rhs - A x at every free bead ([N - 1, width]), the couplings inside the window only."""
        coupled = np.zeros_like(x)
        coupled[:-1] += self.up[:-1] * x[1:]
        coupled[1:] += self.down[1:] * x[:-1]
        coupled[:, :-1] += self.right[:, :-1] * x[:, 1:]
        coupled[:, 1:] += self.left[:, 1:] * x[:, :-1]
        return self.rhs - (self.degree * x - coupled)


def _aligned_like(values: np.ndarray) -> np.ndarray:
    """A copy of ``values`` (Fortran order) starting on a 64-byte boundary. BLAS kernels peel their
    vector loops to the data's alignment, so a sum's order, and its last bit, can depend on where an
    array happens to lie: pinned, two processes (a run and its resumption) compute the same bits."""
    buffer = np.empty(values.size + 8)
    start = (-buffer.ctypes.data % 64) // 8
    out = buffer[start:start + values.size].reshape(values.shape, order="F")
    out[...] = values
    return out


def _solve_spd_small(matrix: np.ndarray, rhs: np.ndarray, singular: float) -> np.ndarray | None:
    """x with matrix x = rhs for a small symmetric positive definite matrix ([k, k]), by elimination
    without pivoting, in array updates that sum in one fixed order (no BLAS reductions, whose last bit
    depends on alignment); None if a pivot falls below ``singular`` times the largest diagonal entry."""
    a, x = np.array(matrix, dtype=np.float64), np.array(rhs, dtype=np.float64)
    k, scale = x.size, float(np.max(np.abs(np.diag(matrix)), initial=0.0))
    for i in range(k):
        pivot = a[i, i]
        if not pivot > singular * scale:
            return None
        factor = a[i + 1:, i] / pivot
        a[i + 1:, i:] -= factor[:, None] * a[i, i:][None, :]
        x[i + 1:] -= factor * x[i]
    for i in range(k - 1, -1, -1):
        x[i] /= a[i, i]
        x[:i] -= a[:i, i] * x[i]
    return x


class FactoredStrip:
    """The equilibrium on a window of columns, factored once and then updated for each broken spring.

    At its making, the window's matrix A0 (:class:`StripSystem`, the bonds of that moment) is
    factored (banded Cholesky, O(n N^2) for n free beads) and x0 = A0^-1 rhs is solved. A spring
    between two free beads a, b broken since removes u u^T from A (u = e_a - e_b; the right-hand
    side is unchanged), so for the k springs broken so far, U = [u_1 .. u_k], by Woodbury

        A^-1 rhs = x0 + G (I - U^T G)^-1 U^T x0,   G = A0^-1 U:

    one banded solve per broken spring (O(n N)) and a k x k system, instead of a factorization per
    break. G's columns are kept sorted by spring, each a pure function of A0 and its spring, so the
    result depends only on the bonds at the making and now, not on how breaks were grouped between
    calls: a checkpoint keeps the first (and the window), and a strip made again from them repeats
    the arithmetic bitwise.
    :meth:`solve` answers None where this does not apply (a spring to a held bead, a floating
    cluster, which the residual shows); the caller then re-solves from scratch.
    """

    RESIDUAL_TOLERANCE = 1e-12  # max |rhs - A x| accepted (the field's units; rounding leaves ~1e-15)
    SINGULAR_PIVOT = 1e-10  # a pivot of I - U^T G below this (relative): A singular, a floating cluster (exactly
    # singular ones come out near 1e-16; the weakest connection a run makes, one spring, near 1 / N^2)

    def __init__(self, field: np.ndarray, bonds: np.ndarray, lo: int, hi: int, springs=()):
        from scipy.linalg import cho_solve_banded, cholesky_banded

        self.lo, self.hi = lo, hi
        self.base_bonds = bonds.copy()  # [rows, cols] uint8: the bonds at the making (a checkpoint keeps them)
        self.bonds = self.base_bonds[:, lo:hi + 1]
        self._system = StripSystem(field, bonds, lo, hi)
        self._factor = _aligned_like(cholesky_banded(self._system.band(), check_finite=False))  # LinAlgError: floats
        self._cho_solve = cho_solve_banded
        self.x0 = self._solve(self._system.rhs).T.ravel()  # [n], column-major
        self._keys: list[tuple[int, int, int]] = []  # (kind, row - 1, column - lo) of each row of G^T, sorted
        self._ends = np.zeros((2, 0), dtype=np.int64)  # [2, k]: free-bead indices a, b of each spring
        self._green = np.zeros((0, self.free_beads))  # [capacity, n]: G^T, its first k rows in use
        for key in springs:
            self._add(tuple(int(v) for v in key))

    @property
    def free_beads(self) -> int:
        return self._system.nf * self._system.width

    @property
    def spring_count(self) -> int:
        """Springs broken since the making whose columns of G are held."""
        return len(self._keys)

    @property
    def field_at_making(self) -> np.ndarray:
        """x0, the window's equilibrium with the bonds at the making, [N - 1, width]."""
        return self.x0.reshape(self._system.width, self._system.nf).T

    @property
    def springs(self) -> np.ndarray:
        """[k, 3] int64: (kind 0 vertical / 1 horizontal, free row, window column) of G's columns, sorted."""
        return np.array(self._keys, dtype=np.int64).reshape(-1, 3)

    def _solve(self, rhs: np.ndarray) -> np.ndarray:
        nf, width = self._system.nf, self._system.width
        b = _aligned_like(rhs.T.ravel())  # solved in place (overwrite_b): the pinned alignment is the one used
        return self._cho_solve((self._factor, False), b, overwrite_b=True, check_finite=False).reshape(width, nf).T

    def _add(self, key: tuple[int, int, int]) -> None:
        """Insert A0^-1 u of the spring ``key`` into G at its sorted place (a tip's new springs come
        last among their kind, so little moves)."""
        import bisect

        nf, k = self._system.nf, len(self._keys)
        kind, row, column = key
        a = row + column * nf
        b = a + 1 if kind == 0 else a + nf
        if k == self._green.shape[0]:  # grow by doubling: amortised O(n) per spring
            grown = np.zeros((max(8, 2 * k), self.free_beads))
            grown[:k] = self._green[:k]
            self._green = grown
        u = np.zeros(self.free_beads)
        u[a], u[b] = 1.0, -1.0
        at = bisect.bisect(self._keys, key)
        self._green[at + 1:k + 1] = self._green[at:k].copy()
        self._green[at] = self._solve(u.reshape(self._system.width, nf).T).T.ravel()
        self._keys.insert(at, key)
        self._ends = np.insert(self._ends, at, [a, b], axis=1)

    def covers(self, first: int, last: int, margin: int) -> bool:
        """Whether columns first..last lie at least ``margin`` columns inside the window."""
        return self.lo + margin <= first and last <= self.hi - margin

    def solve(self, field: np.ndarray, bonds: np.ndarray) -> np.ndarray | None:
        """The window's equilibrium with the present ``bonds`` ([rows, cols]; the held beads at ``field``,
        unchanged outside the window since the making), [N - 1, width], or None where this does not apply."""
        base, now = self.bonds, bonds[:, self.lo:self.hi + 1]
        nf, width = self._system.nf, self._system.width
        present = StripSystem(field, bonds, self.lo, self.hi)
        if not np.array_equal(present.rhs, self._system.rhs):
            return None  # a spring to a held bead changed
        # springs broken since the making between two free beads of the window; new ones join G in order
        up_rows, up_cols = np.nonzero(((base & ~now) & BOND_UP)[1:-2])
        right_rows, right_cols = np.nonzero(((base & ~now) & BOND_RIGHT)[1:-1, :-1])
        broken = set(zip([0] * up_rows.size, up_rows.tolist(), up_cols.tolist()))
        broken |= set(zip([1] * right_rows.size, right_rows.tolist(), right_cols.tolist()))
        if not broken.issuperset(self._keys):
            return None  # a spring healed: not this strip's kind of change
        for key in sorted(broken.difference(self._keys)):
            self._add(key)
        a, b = self._ends
        expected = self._system.degree.T.ravel().copy()
        np.subtract.at(expected, a, 1.0)
        np.subtract.at(expected, b, 1.0)
        if not np.array_equal(present.degree.T.ravel(), expected):
            return None  # a spring to a held bead broke
        k = len(self._keys)
        if k == 0:
            return self.field_at_making
        green = self._green[:k]  # G^T
        capacitance = np.eye(k) - (green[:, a] - green[:, b]).T  # I - U^T G, positive definite as A is
        y = _solve_spd_small(capacitance, self.x0[a] - self.x0[b], self.SINGULAR_PIVOT)
        if y is None:
            return None  # A is singular: a cluster of beads floats free of the held ones
        x = self.x0.copy()
        for j in range(k):  # x0 + G y, one spring at a time: the same sums in every process (BLAS's
            x += y[j] * green[j]  # vectorised reductions depend on the arrays' alignment)
        x = x.reshape(width, nf).T
        if not np.all(np.abs(present.residual(x)) <= self.RESIDUAL_TOLERANCE):
            return None  # rounding grew past the guard: re-solve from scratch
        return x


def solve_banded_spd(band: np.ndarray, rhs: np.ndarray) -> np.ndarray:
    from scipy.linalg import solveh_banded

    return solveh_banded(band, rhs, check_finite=False)


FIRST_WINDOW_MARGIN = 8  # heights: a window re-solved after a break reaches this far beyond it, to begin with


def edge_change(new: np.ndarray, old: np.ndarray, lo: int, hi: int, cols: int) -> float:
    """The largest change of a window's solution (``new`` against ``old``, [N - 1, width]) on its edge
    columns lo and hi, each where it borders held columns (of a lattice of ``cols`` columns)."""
    change = np.abs(new - old)
    return max(change[:, 0].max() if lo > 0 else 0.0, change[:, -1].max() if hi < cols - 1 else 0.0)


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
    margin = FIRST_WINDOW_MARGIN * height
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
        edge = edge_change(new, old, lo, hi, cols)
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


@functools.lru_cache(maxsize=64)
def stress_concentration(lattice: Lattice, crack_length: int | None = None) -> float:
    """K: the largest spring strain of the equilibrium at unit applied strain, for a straight crack
    (one solve per lattice and process: a task asks for it in its validation and its run alike)."""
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


def glassy_response(bonds: np.ndarray, loads: np.ndarray, columns: tuple[int, int], height: int,
                    tolerance: float) -> tuple[np.ndarray, int, int]:
    """The displacement ``delta`` that solves ``L delta = loads`` with rows 0 and N held at 0, on a window of
    columns around ``columns`` (the first and last column where ``loads`` is nonzero), holding 0 beyond it.

    bonds: [rows, cols] uint8; loads: [rows, cols] float64, the force on each bead over the stiffness of one
    spring (a length; the held rows' entries are ignored). The window starts FIRST_WINDOW_MARGIN heights
    beyond ``columns`` on each side and doubles until |delta| on its edge columns is at most ``tolerance``
    (length) or it covers the lattice, as :func:`update_equilibrium_locally`. A cluster that floats free of
    the held beads carries no load and is left at 0. Returns (delta [N - 1, width], first, last column).
    """
    rows, cols = bonds.shape
    margin = FIRST_WINDOW_MARGIN * height
    while True:
        lo, hi = max(0, columns[0] - margin), min(cols - 1, columns[1] + 1 + margin)
        system = StripSystem(np.zeros((rows, cols)), bonds, lo, hi)
        rhs = loads[1:-1, lo:hi + 1]
        try:
            delta = solve_banded_spd(system.band(), rhs.T.ravel()).reshape(system.width, system.nf).T
        except np.linalg.LinAlgError:  # a floating cluster in the window
            delta = _anchored_solve(system, rhs)
        if edge_change(delta, np.zeros_like(delta), lo, hi, cols) <= tolerance or (lo == 0 and hi == cols - 1):
            return delta, lo, hi
        margin *= 2


def _anchored_solve(system: StripSystem, rhs: np.ndarray) -> np.ndarray:
    """``A x = rhs`` of a window (:class:`StripSystem`) whose matrix is singular: on the beads linked to a
    held bead, with the beads of floating clusters at 0."""
    nf, width = system.nf, system.width
    band = system.band()
    n = nf * width
    diagonals = [band[nf], band[nf - 1, 1:], band[0, nf:]]
    matrix = sp.diags([diagonals[0], diagonals[1], diagonals[1], diagonals[2], diagonals[2]],
                      [0, 1, -1, nf, -nf], shape=(n, n)).tocsr()
    links = matrix.copy()
    links.setdiag(0)
    links.eliminate_zeros()
    _, label = connected_components(links, directed=False)
    degree = system.degree.T.ravel()
    coupled = np.asarray(abs(links).sum(axis=1)).ravel()
    held = degree > coupled + 0.5  # a bead with a spring to a held bead
    anchored = np.isin(label, np.unique(label[held]))
    x = np.zeros(n)
    if anchored.any():
        x[anchored] = spla.spsolve(matrix[anchored][:, anchored].tocsc(), rhs.T.ravel()[anchored])
    return x.reshape(width, nf).T

"""The quasi-static solver against closed-form equilibria."""

import numpy as np
import pytest

from warpcrack.equilibrium import (FactoredStrip, _solve_strip, equilibrium_displacement, one_blas_thread, max_breakable_strain, stress_concentration,
                                   update_equilibrium_locally)
from warpcrack.lattice import BOND_UP, Lattice


def test_uncut_lattice_is_homogeneous():
    lat = Lattice(8, 30, 1.0, 0, 4)
    bonds = lat.intact_bonds(1)[0]
    u = equilibrium_displacement(bonds, 0.25 * 8)
    np.testing.assert_allclose(u, 0.25 * np.arange(9)[:, None] * np.ones((1, 31)), atol=1e-12)


def test_fully_cut_layer_unloads_both_halves():
    lat = Lattice(8, 30, 1.0, 31, 4)
    bonds = lat.cut_initial_crack(lat.intact_bonds(1))[0]
    u = equilibrium_displacement(bonds, 2.0)
    np.testing.assert_allclose(u[:5], 0.0, atol=1e-12)
    np.testing.assert_allclose(u[5:], 2.0, atol=1e-12)
    assert max_breakable_strain(u, bonds, 1.0, -1) < 1e-12


def test_floating_cluster_takes_its_mean():
    lat = Lattice(4, 6, 1.0, 0, 2)
    bonds = lat.intact_bonds(1)[0]
    bonds[1, 3] &= ~np.uint8(BOND_UP)  # isolate bead (3, 2): cut its four springs
    bonds[2, 3] &= ~np.uint8(BOND_UP)
    bonds[2, 2] &= ~np.uint8(2)
    bonds[2, 3] &= ~np.uint8(2)
    current = np.full((5, 7), 0.7)
    u = equilibrium_displacement(bonds, 1.0, current=current)
    assert u[2, 3] == 0.7


def test_concentration_factor_saturates_with_crack_length():
    lat = Lattice(10, 600, 1.0, 100, 5)
    k = [stress_concentration(lat, a) for a in (40, 100, 300)]
    assert 2.0 < k[0] < 2.3
    assert abs(k[1] - k[2]) < 1e-9  # a crack longer than a few L sees no end effect


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_local_update_matches_a_full_solve(seed):
    """Break springs one at a time near a crack tip; the windowed re-solve must track the
    full sparse solve of the whole lattice."""
    rng = np.random.default_rng(seed)
    lat = Lattice(10, 500, 1.0, 100, 5)
    bonds = lat.cut_initial_crack(lat.intact_bonds(1))[0]
    phi = equilibrium_displacement(bonds, 1.0)
    for k in range(40):
        col = 100 + k
        bonds[5, col] &= ~np.uint8(BOND_UP)
        if rng.random() < 0.3:  # a shear break beside the crack now and then
            bonds[rng.integers(4, 7), col] &= ~np.uint8(2)
        lo, hi = update_equilibrium_locally(phi, bonds, (col, col), lat.height)
        assert hi - lo < 300  # local: far less than the whole lattice
    np.testing.assert_allclose(phi, equilibrium_displacement(bonds, 1.0), atol=1e-9)


def test_local_update_handles_a_floating_cluster():
    lat = Lattice(4, 60, 1.0, 10, 2)
    bonds = lat.cut_initial_crack(lat.intact_bonds(1))[0]
    phi = equilibrium_displacement(bonds, 1.0)
    bonds[1, 30] &= ~np.uint8(BOND_UP)  # isolate bead (30, 2)
    bonds[2, 30] &= ~np.uint8(BOND_UP)
    bonds[2, 29] &= ~np.uint8(2)
    bonds[2, 30] &= ~np.uint8(2)
    update_equilibrium_locally(phi, bonds, (29, 30), lat.height)
    expected = equilibrium_displacement(bonds, 1.0, current=phi)
    np.testing.assert_allclose(phi, expected, atol=1e-9)


def random_breaks(rng, lat, count):
    """Springs broken one at a time near an advancing tip: the crack layer's vertical springs, shear
    breaks beside them, now and then a spring far from the crack or next to a held row."""
    col = lat.crack_length
    for _ in range(count):
        roll = rng.random()
        if roll < 0.6:
            yield BOND_UP, lat.crack_row, col
            col += 1
        elif roll < 0.85:
            yield 2, int(rng.integers(lat.crack_row - 2, lat.crack_row + 3)), col + int(rng.integers(-3, 3))
        elif roll < 0.95:
            yield BOND_UP, int(rng.integers(1, lat.row_count - 2)), col + int(rng.integers(-20, 20))
        else:
            yield BOND_UP, int(rng.choice([0, lat.row_count - 2])), col  # a spring to a held row


@pytest.mark.parametrize("height, width, seed", [(10, 500, 0), (10, 500, 1), (10, 500, 2), (20, 1200, 3),
                                                 (40, 2400, 4), (40, 4000, 5)])
def test_factored_strip_is_a_fresh_solve_of_its_window(height, width, seed):
    """Differential test of the low-rank update at the sizes runs use (N up to 40, W = 100 N): after
    every break, FactoredStrip.solve equals a fresh banded solve of the same window, or declines (a
    spring to a held bead, a floating cluster); it declines nothing else."""
    with one_blas_thread():  # as the model runs it (two test workers' BLAS threads would contend)
        check_factored_strip(height, width, seed)


def check_factored_strip(height, width, seed):
    rng = np.random.default_rng(seed)
    lat = Lattice(height, width, 1.0, 10 * height, height // 2)
    bonds = lat.cut_initial_crack(lat.intact_bonds(1))[0]
    phi = equilibrium_displacement(bonds, 1.0)
    lo, hi = lat.crack_length - 8 * height, lat.crack_length + 10 * height
    strip = FactoredStrip(phi, bonds, lo, hi)
    solved = declined = 0
    for bit, row, col in random_breaks(rng, lat, 3 * height):
        if not lo <= col <= hi:
            continue
        bonds[row, col] &= ~np.uint8(bit)
        x = strip.solve(phi, bonds)
        held_row = bit == BOND_UP and row in (0, lat.row_count - 2)
        held_column = bit == 2 and col in (lo - 1, hi)
        if x is None:
            assert held_row or held_column, (bit, row, col)  # no floating cluster in these sequences
            declined += 1
            strip = FactoredStrip(phi, bonds, lo, hi)
            continue
        want = _solve_strip(phi, bonds, lo, hi)
        np.testing.assert_allclose(x, want, rtol=0, atol=1e-11)
        solved += 1
    assert solved >= 2 * height and declined < solved / 4  # the low-rank path did the work


def test_factored_strip_declines_a_floating_cluster_and_repeats_bitwise():
    lat = Lattice(4, 60, 1.0, 10, 2)
    bonds = lat.cut_initial_crack(lat.intact_bonds(1))[0]
    phi = equilibrium_displacement(bonds, 1.0)
    strip = FactoredStrip(phi, bonds, 5, 50)
    bonds[2, 30] &= ~np.uint8(BOND_UP)
    bonds[2, 29] &= ~np.uint8(2)
    first = strip.solve(phi, bonds)
    assert first is not None
    # made again from the bonds at its making and its springs in order, it gives the same bits
    again = FactoredStrip(phi, strip.base_bonds, 5, 50, strip.springs).solve(phi, bonds)
    assert np.array_equal(first, again)
    bonds[1, 30] &= ~np.uint8(BOND_UP)
    bonds[2, 30] &= ~np.uint8(2)  # bead (row 2, column 30) now floats: A is singular
    assert strip.solve(phi, bonds) is None

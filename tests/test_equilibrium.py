"""The quasi-static solver against closed-form equilibria."""

import numpy as np
import pytest

from warpcrack.equilibrium import (equilibrium_displacement, max_breakable_strain, stress_concentration,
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

"""The quasi-static solver against closed-form equilibria."""

import numpy as np

from warpcrack.equilibrium import equilibrium_displacement, max_breakable_strain, stress_concentration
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

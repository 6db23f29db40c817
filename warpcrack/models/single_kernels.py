"""The single model's Warp kernel (:mod:`warpcrack.models.single`): the exact relaxation step, which
the Zener lattice (:mod:`warpcrack.models.zener`) steps with too. The driver's kernels locate the
breaks inside it (:func:`warpcrack.kernels.locate_crossings`, in closed form under a fixed grip)."""

import warp as wp

from ..kernels import ReplicaArrays

wp.set_module_options({"enable_backward": False, "optimization_level": 3})  # as every module: one PCH, no adjoints


@wp.kernel
def exact_relaxation_step(
    replicas: ReplicaArrays,
    unit_equilibrium: wp.array3d(dtype=wp.float64),
    deviation: wp.array3d(dtype=wp.float64),
    inv_tau: wp.float64,
    column_offset: int,  # first column of the launch (threads cover columns offset..offset+dim-1)
):
    """Exact relaxation over one trial step, one thread per column: the single model's (Kelvin-Voigt)
    and the Zener lattice's step, written to the trial buffer of ``replicas.displacement``.

    With uniform moduli every bead relaxes with one time tau (1 / ``inv_tau``) towards the elastic
    equilibrium ``u*(t) = u_top(t) * phi`` of the present lattice (``unit_equilibrium`` = phi
    [R, rows, cols] float64, the equilibrium at unit top displacement; u* is linear in u_top):
    ``u(t + h) = u*(t + h) + w exp(-h / tau)``, exact for any h, ``w = u(t) - u*(t)`` the deviation
    of the accepted state. ``deviation`` [R, rows, cols] float64 (length): w as a model carries it in
    float64 (the Zener lattice); an empty array (None): w from the float32 state (the single model).
    """
    r, local_column = wp.tid()
    i = column_offset + local_column
    if replicas.active[r] == 0:
        return
    state = replicas.displacement
    rows = state.shape[2]
    p = replicas.parity[r]
    h = replicas.step[r]
    t = replicas.time[r]
    top_offset = replicas.top_offset[r]
    top_speed = replicas.top_speed[r]
    top_now = top_offset + top_speed * t
    top_next = top_offset + top_speed * (t + h)
    decay = wp.exp(-h * inv_tau)
    carried = deviation.shape[0] > 0
    for j in range(rows):
        phi = unit_equilibrium[r, j, i]  # float64: the equilibrium sets the break times
        w = wp.float64(0.0)
        if carried:
            w = deviation[r, j, i]
        else:
            w = wp.float64(state[p, r, j, i]) - top_now * phi
        state[1 - p, r, j, i] = wp.float32(top_next * phi + w * decay)

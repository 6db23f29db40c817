"""The Zener lattice's Warp kernels (:mod:`warpcrack.models.zener`), run after each accepted step.

Every spring a Zener element: a spring E0 in parallel with a Maxwell arm (E1 in series with eta).
With uniform moduli the deviation w = u - u_top(t) phi decays as exp(-t / tau_c) between breaks,
tau_c = (eta / E1) (E0 + E1) / E0, whatever the top does; each arm's pull follows in closed form.
The trial step is the single model's exact one (:func:`warpcrack.models.single_kernels.exact_relaxation_step`,
from the float64 deviation).
"""

import warp as wp

from ..kernels import ReplicaArrays

wp.set_module_options({"enable_backward": False, "optimization_level": 3})  # as every module: one PCH, no adjoints


@wp.func
def maxwell_arm_after(q: wp.float64, d_phi: wp.float64, d_w: wp.float64, arm_decay: wp.float64,
                      creep_decay: wp.float64, pulled: wp.float64) -> wp.float64:
    # q' = (E1/E0) de/dt - q / tau_1 integrated exactly over the step, the extension being
    # u_top(t) d_phi + d_w exp(-t / tau_c) (the E1 / E0 factors cancel: see ZenerModel)
    return q * arm_decay + pulled * d_phi - d_w * (creep_decay - arm_decay)


@wp.kernel
def zener_arm_update(
    replicas: ReplicaArrays,
    arm_time: wp.array(dtype=wp.float64),
    unit_equilibrium: wp.array3d(dtype=wp.float64),
    deviation: wp.array3d(dtype=wp.float64),
    arm_up: wp.array3d(dtype=wp.float64),
    arm_right: wp.array3d(dtype=wp.float64),
    inv_tau_arm: wp.float64,
    inv_tau_creep: wp.float64,
    tau_rubbery: wp.float64,
    column_offset: int,
):
    """The Maxwell-arm pull of every spring over the step just accepted (``arm_time[r]`` to ``time[r]``,
    where ``accepted[r]``), in closed form. ``arm_up`` / ``arm_right`` [R, rows, cols] float64: the arm's
    force over k0 = E0 d (a length) of the vertical / shear spring owned by each bead. Broken springs too:
    the ones broken at this step's end need their pull at the break (the break kernel ran first), the
    older ones are never read. Reads the deviation at the step's start: :func:`zener_deviation_decay`
    runs after it."""
    r, local_column = wp.tid()
    i = column_offset + local_column
    if replicas.accepted[r] == 0:
        return
    h = replicas.time[r] - arm_time[r]
    rows = deviation.shape[1]
    cols = deviation.shape[2]
    arm_decay = wp.exp(-h * inv_tau_arm)
    creep_decay = wp.exp(-h * inv_tau_creep)
    pulled = tau_rubbery * replicas.top_speed[r] * (wp.float64(1.0) - arm_decay)
    for j in range(rows):
        phi = unit_equilibrium[r, j, i]
        w = deviation[r, j, i]
        if j + 1 < rows:
            arm_up[r, j, i] = maxwell_arm_after(arm_up[r, j, i], unit_equilibrium[r, j + 1, i] - phi,
                                                deviation[r, j + 1, i] - w, arm_decay, creep_decay, pulled)
        if i + 1 < cols:
            arm_right[r, j, i] = maxwell_arm_after(arm_right[r, j, i], unit_equilibrium[r, j, i + 1] - phi,
                                                   deviation[r, j, i + 1] - w, arm_decay, creep_decay, pulled)


@wp.kernel
def zener_deviation_decay(
    replicas: ReplicaArrays,
    arm_time: wp.array(dtype=wp.float64),
    deviation: wp.array3d(dtype=wp.float64),
    inv_tau_creep: wp.float64,
    column_offset: int,
):
    """``w <- w exp(-h / tau_c)`` over the step just accepted (``deviation`` [R, rows, cols], length)."""
    r, local_column = wp.tid()
    i = column_offset + local_column
    if replicas.accepted[r] == 0:
        return
    decay = wp.exp(-(replicas.time[r] - arm_time[r]) * inv_tau_creep)
    for j in range(deviation.shape[1]):
        deviation[r, j, i] = deviation[r, j, i] * decay


@wp.kernel
def zener_stamp_time(replicas: ReplicaArrays, arm_time: wp.array(dtype=wp.float64)):
    """The time the arms and the deviation now stand at, ``arm_time`` [R] float64 (after the two kernels above)."""
    r = wp.tid()
    if replicas.accepted[r] == 1:
        arm_time[r] = replicas.time[r]

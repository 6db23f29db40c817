"""Zener (standard-linear-solid) lattice: every spring a spring E0 in parallel with a Maxwell arm,
a spring E1 in series with a dashpot eta (Sakumichi & Okumura, Sci. Rep. 7, 8065, 2017).

For a spring of extension x (length) the tension over k0 = E0 d is ``x + q``, and the arm's pull q
(a length: its force over k0) follows

    dq/dt = (E1 / E0) dx/dt - q / tau_1,   tau_1 = eta / E1,

so the rubbery modulus is E0 (q relaxed), the glassy one E_inf = E0 + E1 (q frozen), and E1 -> inf
at fixed eta is the Kelvin-Voigt spring of the single model (q -> (eta / E0) dx/dt). The beads carry no
friction and are in force balance at every instant, as in the single model.

With uniform moduli the balance gives u = u* + w, with u* = u_top(t) phi the rubbery equilibrium of the
present lattice (phi at unit top displacement, as in the single model) and w = (E1 / E_inf) L^-1 B^T v
(v the dashpots' extensions). Between breaks w obeys

    dw/dt = -w / tau_c,   tau_c = lambda tau_1 = (eta / E0) lambda / (lambda - 1),   lambda = E_inf / E0,

exactly, whatever the top does: the field is the single model's with tau -> tau_c, stepped exactly, and
its fixed-grip crossings are in the same closed form. Each arm's pull then follows in closed form too
(:func:`warpcrack.models.zener_kernels.maxwell_arm_after`). What differs is a break: the dashpots cannot
move at once, so the lattice answers the lost spring's tension T = k0 (x + q) elastically, with the glassy stiffness
lambda k0, on the new lattice:

    L delta = (x + q) / lambda (e_b - e_a),   u -> u + delta,   q -> q + (lambda - 1) (delta_b - delta_a)

for every spring, a <- b being the lost spring's beads (:func:`warpcrack.equilibrium.glassy_response`,
a window around it, doubled until delta on its edge is below the tolerance). The jump may lift other
springs past eps_c: they break at the same instant (the next iteration is a step of zero length, so
the driver's break kernel takes them, with its stop rules), and so on until the cascade stops. The
initial crack is cut the same way: the sample is held at its start strain long enough to relax (q = 0),
then cut at t = 0.

State beyond the single model's (float64, on the device): the deviation w [R, rows, cols] (length), the
arms' pulls q of the vertical and shear springs [R, rows, cols] (length), and the time [R] they stand at.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, fields

import numpy as np
import warp as wp

from .. import kernels
from . import single_kernels, zener_kernels
from ..equilibrium import glassy_response, one_blas_thread
from ..lattice import BOND_RIGHT, BOND_UP
from ..registry import ZenerModelConfig
from .single import SingleFields, SingleRelaxationModel


@dataclass(frozen=True)
class ZenerModel(SingleRelaxationModel):
    """The Zener lattice: ``E`` is the rubbery modulus E0, ``modulus_ratio`` lambda = E_inf / E0 > 1.
    ``equilibrium_update`` as the single model's for phi; ``full`` also solves every glassy answer on the whole
    lattice and steps every column (no moving-column windows): the exact path of warpcrack.crosscheck."""

    # one default per setting: the schema's (the single model's fields, redeclared, keep their places)
    break_scope: str = ZenerModelConfig.break_scope
    search_step: float = ZenerModelConfig.search_step
    equilibrium_tolerance: float = ZenerModelConfig.equilibrium_tolerance
    equilibrium_update: str = ZenerModelConfig.equilibrium_update
    modulus_ratio: float = ZenerModelConfig.modulus_ratio

    name = "zener"

    @classmethod
    def from_config(cls, cfg) -> "ZenerModel":
        return cls(float(cfg.E), float(cfg.eta), float(cfg.strain_critical), str(cfg.break_scope),
                   float(cfg.search_step), float(cfg.equilibrium_tolerance), str(cfg.equilibrium_update),
                   modulus_ratio=float(cfg.modulus_ratio))

    # -- time scales ---------------------------------------------------------------------
    @property
    def tau_rubbery(self) -> float:
        """eta / E0: the Kelvin-Voigt limit's time (time)."""
        return self.eta / self.E

    @property
    def tau_arm(self) -> float:
        """tau_1 = eta / E1: the Maxwell arm's relaxation time at fixed extension (time)."""
        return self.eta / (self.E * (self.modulus_ratio - 1.0))

    @property
    def tau(self) -> float:
        """tau_c = lambda tau_1: the time the field relaxes with between breaks (the creep time)."""
        return self.modulus_ratio * self.tau_arm

    @property
    def glassy_modulus(self) -> float:
        """E_inf = lambda E0."""
        return self.modulus_ratio * self.E

    # -- binding ---------------------------------------------------------------------------
    def bind(self, state, lattice) -> None:
        """The single model's binding after the initial cut's glassy answer: the sample, relaxed at
        its start displacement, loses the initial crack's springs at t = 0."""
        R = state.replica_count
        top = state.top_offset.numpy()
        heights = lattice.bead_heights() / lattice.sample_height
        before = top[:, None, None] * heights[None, :, None] * np.ones((1, 1, lattice.column_count))  # relaxed
        intact = lattice.intact_bonds(R)
        bonds = state.bonds.numpy()
        jump_columns = 0  # columns of glassy answers solved so far (cost accounting)
        delta = np.zeros_like(before)
        with one_blas_thread():
            for r in range(R):
                delta[r], lo, hi = self._jump(lattice, bonds[r], self._lost_tensions(
                    intact[r] & ~bonds[r], before[r], np.zeros_like(before[r]), np.zeros_like(before[r])), top[r])
                jump_columns += max(hi - lo + 1, 0)
        after = before + delta
        disp = state.displacement.numpy()
        disp[:] = after.astype(np.float32)[None]
        if wp.get_device(state.device).is_cuda:
            state.displacement.assign(disp)
        super().bind(state, lattice)  # phi, the moving windows (where after differs from top phi), the strips
        single, device = state.model, state.device
        arm_up, arm_right = np.zeros_like(after), np.zeros_like(after)
        for r in range(R):
            self._add_arm_jump(arm_up[r], arm_right[r], delta[r], bonds[r])
        state.model = ZenerFields(
            **{f.name: getattr(single, f.name) for f in fields(single)},
            deviation=wp.array(after - top[:, None, None] * single.phi_host, dtype=wp.float64, device=device),
            arm_up=wp.array(arm_up, dtype=wp.float64, device=device),
            arm_right=wp.array(arm_right, dtype=wp.float64, device=device),
            arm_time=wp.zeros(R, dtype=wp.float64, device=device), jump_columns=jump_columns)
        self._cascade(state, np.arange(R))

    # -- the step --------------------------------------------------------------------------
    def kernel_modules(self) -> list:
        """The single model's exact step, and the arms' kernels (:mod:`warpcrack.models.zener_kernels`)."""
        return [*super().kernel_modules(), (zener_kernels.zener_arm_update.module, None)]

    def trial_step_launches(self, state) -> list:
        return [wp.launch(
            single_kernels.exact_relaxation_step,
            dim=(state.displacement.shape[1], state.displacement.shape[3]),
            inputs=[kernels.replica_arrays(state), state.model.phi, state.model.deviation, wp.float64(1.0 / self.tau),
                    0],
            device=state.device,
            record_cmd=True,
        )]

    def after_step_launches(self, state) -> list:
        """The arms and the deviation follow each accepted step, over the launched columns."""
        grid = (state.replica_count, state.displacement.shape[3])
        f = state.model
        arms = wp.launch(zener_kernels.zener_arm_update, dim=grid, device=state.device, record_cmd=True,
                         inputs=[kernels.replica_arrays(state), f.arm_time, f.phi, f.deviation, f.arm_up, f.arm_right,
                                 wp.float64(1.0 / self.tau_arm), wp.float64(1.0 / self.tau),
                                 wp.float64(self.tau_rubbery), 0])
        decay = wp.launch(zener_kernels.zener_deviation_decay, dim=grid, device=state.device, record_cmd=True,
                          inputs=[kernels.replica_arrays(state), f.arm_time, f.deviation, wp.float64(1.0 / self.tau),
                                  0])
        stamp = wp.launch(zener_kernels.zener_stamp_time, dim=state.replica_count, device=state.device,
                          record_cmd=True, inputs=[kernels.replica_arrays(state), f.arm_time])
        return [arms, decay, stamp]

    def active_columns(self, state, time: np.ndarray) -> tuple[int, int] | None:
        """The single model's moving columns; the arms and the deviation are stepped over the same ones by the
        stepper (elsewhere both have decayed below float32 resolution of u, as u - u* there)."""
        return None if self.equilibrium_update == "full" else super().active_columns(state, time)  # full: all

    # -- breaks ----------------------------------------------------------------------------
    def after_breaks(self, state, events: dict) -> None:
        """Every replica that lost springs: phi as in the single model, then the glassy answer to the lost
        tensions, the deviation and arms after it, and the cascade check."""
        start = time.perf_counter()
        replicas = np.unique(events["replica"])
        cuda = wp.get_device(state.device).is_cuda
        f = state.model
        w, arm_up, arm_right = f.deviation.numpy(), f.arm_up.numpy(), f.arm_right.numpy()
        top = state.top_offset.numpy() + state.top_speed.numpy() * state.time.numpy()
        phi_before = {int(r): f.phi_host[r].copy() for r in replicas}
        tensions = {}
        for r in replicas:
            r = int(r)
            sel = events["replica"] == r
            lost = np.zeros_like(f.bonds[r])  # the mirror still holds the bonds before these breaks
            up = events["kind"][sel] == 0
            lost[events["row"][sel][up], events["column"][sel][up]] |= np.uint8(BOND_UP)
            lost[events["row"][sel][~up], events["column"][sel][~up]] |= np.uint8(BOND_RIGHT)
            u = top[r] * f.phi_host[r] + w[r]
            tensions[r] = self._lost_tensions(lost, u, arm_up[r], arm_right[r])
        with one_blas_thread():
            self._update_equilibria(f, events)  # phi and the bonds' mirror, as the single model
            disp, parity = state.displacement.numpy(), state.parity.numpy()
            for r in replicas:
                r = int(r)
                delta, lo, hi = self._jump(f.lattice, f.bonds[r], tensions[r], top[r])
                if hi >= lo:
                    f.jump_columns += hi - lo + 1
                    f.windows.append((r, float(state.time.numpy()[r]), lo, hi))
                w[r] += delta - top[r] * (f.phi_host[r] - phi_before[r])
                self._add_arm_jump(arm_up[r], arm_right[r], delta, f.bonds[r])
                disp[parity[r], r] = (top[r] * f.phi_host[r] + w[r]).astype(np.float32)
        if cuda:
            for device_array, host in ((f.deviation, w), (f.arm_up, arm_up), (f.arm_right, arm_right),
                                       (state.displacement, disp)):
                device_array.assign(host)
        self._cascade(state, replicas)
        f.update_seconds += time.perf_counter() - start

    def _lost_tensions(self, lost: np.ndarray, u: np.ndarray, arm_up: np.ndarray, arm_right: np.ndarray) -> np.ndarray:
        """The loads [rows, cols] (length) that the loss of the springs flagged in ``lost`` puts on their beads:
        each spring's tension over k0, x + q (u [rows, cols] length, before the loss), pulling its lower
        (left) bead down and its upper (right) bead up, i.e. the tension it no longer exerts."""
        loads = np.zeros_like(u)
        rows, cols = np.nonzero(lost & np.uint8(BOND_UP))
        tension = u[rows + 1, cols] - u[rows, cols] + arm_up[rows, cols]
        np.add.at(loads, (rows + 1, cols), tension)
        np.add.at(loads, (rows, cols), -tension)
        rows, cols = np.nonzero(lost & np.uint8(BOND_RIGHT))
        tension = u[rows, cols + 1] - u[rows, cols] + arm_right[rows, cols]
        np.add.at(loads, (rows, cols + 1), tension)
        np.add.at(loads, (rows, cols), -tension)
        return loads

    def _jump(self, lattice, bonds: np.ndarray, loads: np.ndarray, top: float) -> tuple[np.ndarray, int, int]:
        """The glassy answer delta [rows, cols] (length) of the lattice ``bonds`` to ``loads`` (stiffness
        lambda k0), and the window (first, last column) it was solved on (last < first: none)."""
        delta = np.zeros_like(loads)
        nonzero = np.flatnonzero(np.abs(loads[1:-1]).max(axis=0) > 0.0)
        if nonzero.size == 0:
            return delta, 0, -1
        tolerance = self.equilibrium_tolerance * max(abs(top), self.strain_critical * lattice.spacing)
        # equilibrium_update = full is the exact path (warpcrack.crosscheck): the whole lattice solved, no window
        columns = (0, bonds.shape[1] - 1) if self.equilibrium_update == "full" else (int(nonzero[0]), int(nonzero[-1]))
        inner, lo, hi = glassy_response(bonds, loads / self.modulus_ratio, columns, lattice.height, tolerance)
        delta[1:-1, lo:hi + 1] = inner
        return delta, lo, hi

    def _add_arm_jump(self, arm_up: np.ndarray, arm_right: np.ndarray, delta: np.ndarray, bonds: np.ndarray) -> None:
        """The arms' pulls after a glassy answer delta (the dashpots held): q += (lambda - 1) x(delta)."""
        gain = self.modulus_ratio - 1.0
        arm_up[:-1] += np.where((bonds[:-1] & BOND_UP) != 0, gain * (delta[1:] - delta[:-1]), 0.0)
        arm_right[:, :-1] += np.where((bonds[:, :-1] & BOND_RIGHT) != 0, gain * (delta[:, 1:] - delta[:, :-1]), 0.0)

    def _cascade(self, state, replicas) -> None:
        """A replica whose breakable springs a glassy answer lifted to eps_c takes a step of zero length next,
        so that the driver's break kernel removes them at (this) instant, with its stop rules."""
        disp, parity = state.displacement.numpy(), state.parity.numpy()
        bonds, step = state.bonds.numpy(), state.step.numpy()
        threshold = np.float32(self.strain_critical) - np.float32(state.strain_tolerance)
        lattice = state.model.lattice
        inv_d = np.float32(1.0 / lattice.spacing)
        row = self.breakable_row(lattice)
        lifted = False
        for r in replicas:
            u = disp[parity[r], r]
            up = (bonds[r, :-1] & BOND_UP) != 0
            strain_up = (u[1:] - u[:-1]) * inv_d
            if row >= 0:
                over = bool((up[row] & (strain_up[row] >= threshold)).any())
            else:
                right = (bonds[r, :, :-1] & BOND_RIGHT) != 0
                strain_right = np.abs(u[:, 1:] - u[:, :-1]) * inv_d
                over = bool((up & (strain_up >= threshold)).any() or (right & (strain_right >= threshold)).any())
            if over:
                step[r] = 0.0  # resolve_steps accepts a step this short at once: the breaks share this instant
                lifted = True
        if lifted and wp.get_device(state.device).is_cuda:
            state.step.assign(step)



@dataclass
class ZenerFields(SingleFields):
    """The Zener lattice's arrays in the State (``state.model``): the single model's, and (float64, on the
    device) the deviation w = u - u* [R, rows, cols] (length), the arms' pulls q of the vertical and shear
    springs [R, rows, cols] (length, their force over k0), and the time [R] they stand at."""

    deviation: wp.array = None
    arm_up: wp.array = None
    arm_right: wp.array = None
    arm_time: wp.array = None
    jump_columns: int = 0  # columns of glassy answers solved so far (cost accounting)

    ARMS = ("deviation", "arm_up", "arm_right", "arm_time")
    CHECKPOINT = SingleFields.CHECKPOINT + ARMS

    def checkpoint(self, state) -> dict:
        """The single model's, and the deviation, the arms and their time (restored as they are: bitwise)."""
        out = super().checkpoint(state)
        out.update({name: getattr(self, name).numpy().copy() for name in self.ARMS})
        return out

    def restore(self, state, arrays: dict) -> None:
        super().restore(state, arrays)
        for name in self.ARMS:
            getattr(self, name).assign(np.asarray(arrays[name], dtype=np.float64))

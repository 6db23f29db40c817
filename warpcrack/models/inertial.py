"""The paper's two lattices with a bead mass m (``model.mass > 0``): one inertial family,

    m d2u/dt2 = k sum_s (u_nb - u) + c sum_s (du_nb/dt - du/dt) - gamma du/dt,   k = E d,

with a Kelvin-Voigt dashpot c = eta d on every spring (``model=single``: the mode-III Kelvin
lattice of Kessler & Levine, PRE 59, 1999) or a friction gamma = eta d on every bead
(``model=multi``). At m = 0 they are the paper's Eq. 4 and Eq. 5.

Inertia number ``I = m k / (eta d)^2`` (= m E / (eta^2 d)): the squared ratio of the damping time
m / (eta d) to the elastic period sqrt(m / k). The long-wave speed is c_w = d sqrt(k / m).

Integrator: classical RK4 on (u, v) over every column, each break located inside its step by the
driver (regula falsi on the step length: :mod:`warpcrack.models.every_column`). Why RK4 and not an
exact propagator: between breaks the flow is linear, but its modes are those of the cut lattice,
which change at every break; RK4 needs no factorization, runs the same kernel on CPU and GPU, and
its error is set by one knob (``dt_safety``) shown to converge (tests/models/test_inertial.py). Its
step is ``dt_safety`` times the largest step for which every mode of the lattice is stable (the
RK4 region scanned over the lattice's Laplacian spectrum [0, 8 E_max / E], :func:`rk4_stable_step`),
and at most 1 / ``steps_per_advance`` of the time between two tip advances.

Why every column and no window: waves carry a break's load across the whole sample at c_w, so
the far field is not a closed form of the tip's history; the every-column path is the exact path
(:mod:`warpcrack.crosscheck` compares it with a finer step).

The energy ledger (dissipated energy and the grips' work) is integrated with the state: the run's
energy balance, work = elastic + kinetic + dissipated + broken springs' energy, holds to the
integrator's tolerance (:meth:`InertialLatticeModel.energy_balance`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import warp as wp

from .. import kernels
from . import inertial_kernels
from ..lattice import BOND_RIGHT, BOND_UP
from ..registry import DAMPING_OF_MODEL, InertialConfig, inertia_number
from ..state import Part
from ..vitrification import TipVitrification
from .base import ImposedTipHooks, Model

def rk4_amplification(z: np.ndarray) -> np.ndarray:
    """|R(z)| of classical RK4, R(z) = 1 + z + z^2/2 + z^3/6 + z^4/24."""
    return np.abs(1 + z * (1 + z / 2 * (1 + z / 3 * (1 + z / 4))))


def mode_rates(mass: float, spring: float, dashpot: float, friction: float, stiffness_modes: np.ndarray,
               dashpot_modes: np.ndarray) -> np.ndarray:
    """The two rates s (1/time, complex) of every mode: m s^2 + (c mu + gamma) s + k lambda = 0, for
    the Laplacian eigenvalues ``stiffness_modes`` (lambda) and ``dashpot_modes`` (mu), arrays of one shape."""
    b = (dashpot * dashpot_modes + friction) / mass
    disc = np.sqrt((b * b - 4 * spring * stiffness_modes / mass).astype(complex))
    return np.concatenate([(-b + disc) / 2, (-b - disc) / 2])


def rk4_stable_step(rates: np.ndarray) -> float:
    """The largest h with |R(h s)| <= 1 for every rate s, every shorter step stable too (time)."""
    rates = rates[np.abs(rates) > 0]
    h = 2.785 / np.abs(rates).max()  # stable for every rate (the region holds the disc of radius 2.78 to the left)
    stable = lambda h: bool(np.all(rk4_amplification(h * rates) <= 1 + 1e-12))  # noqa: E731
    # scan upward by 1% until a step is unstable: the region is not convex, so bisection alone could jump a gap
    while stable(h * 1.01):
        h *= 1.01
    lo, hi = h, h * 1.01
    for _ in range(40):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if stable(mid) else (lo, mid)
    return lo


@dataclass(frozen=True)
class InertialLatticeModel(ImposedTipHooks, Model):
    E: float
    eta: float
    strain_critical: float
    mass: float  # bead mass m (mass)
    name: str  # "single": a dashpot on every spring | "multi": friction on every bead
    spacing: float  # d (length): k = E d, c = gamma = eta d
    break_scope: str = "all"
    dt_safety: float = InertialConfig.inertial_dt_safety  # RK4 step as a fraction of its stability limit
    steps_per_advance: float = 8.0  # at least this many RK4 steps between two tip advances
    vitrification: TipVitrification | None = None

    updates_after_breaks = False

    @classmethod
    def from_config(cls, cfg, vitrification: TipVitrification | None = None, spacing: float = 1.0):
        """The model of a ``model`` node with ``mass > 0`` (``conf/model/single`` or ``multi``)."""
        return cls(float(cfg.E), float(cfg.eta), float(cfg.strain_critical), float(cfg.mass), str(cfg.name),
                   float(spacing), str(cfg.break_scope), float(cfg.inertial_dt_safety), float(cfg.steps_per_advance),
                   vitrification)

    # -- the material ------------------------------------------------------------------------------
    @property
    def damping(self) -> str:
        """"spring" (a Kelvin-Voigt dashpot on every spring) or "bead" (friction on every bead)."""
        return DAMPING_OF_MODEL[self.name]

    @property
    def spring(self) -> float:
        """k = E d (force / length)."""
        return self.E * self.spacing

    @property
    def damper(self) -> float:
        """c = gamma = eta d (force time / length): the dashpot of a spring or the friction of a bead."""
        return self.eta * self.spacing

    @property
    def inertia_number(self) -> float:
        """I = m k / (eta d)^2 (dimensionless): (damping time m / (eta d))^2 over (elastic time sqrt(m / k))^2."""
        return inertia_number(self.mass, self.E, self.eta, self.spacing)

    @property
    def wave_speed(self) -> float:
        """The long-wave (shear) speed c_w = d sqrt(k / m) (length / time)."""
        return self.spacing * np.sqrt(self.spring / self.mass)

    @property
    def wave_speed_columns(self) -> float:
        """c_w in columns per time: the unit of a crack velocity V here."""
        return float(np.sqrt(self.spring / self.mass))

    def law(self) -> inertial_kernels.InertialLaw:
        law = inertial_kernels.InertialLaw()
        law.spring_rate = self.spring / self.mass
        law.dashpot_rate = self.damper / self.mass if self.damping == "spring" else 0.0
        law.friction_rate = self.damper / self.mass if self.damping == "bead" else 0.0
        v = self.vitrification
        law.glassy_ratio = 1.0 if v is None else float(v.modulus_ratio)
        law.crack_row = -1  # set by trial_step_launches: the lattice's
        law.include_crack_spring = 0 if v is None else int(v.include_crack_spring)
        return law

    # -- time steps --------------------------------------------------------------------------------
    def stable_step(self) -> float:
        """RK4's stability limit over every mode of the lattice (time). The Laplacian of the springs has its
        eigenvalues in [0, 8] (Gershgorin: at most four springs a bead); a vitrified column's springs stiffen
        it to at most 4 E_G / E + 4. With uniform springs the dashpot's and the springs' Laplacians are one
        and the modes pair them; with a glassy column they differ, and every pair in the two ranges is
        scanned (a bound)."""
        ratio = 1.0 if self.vitrification is None else float(self.vitrification.modulus_ratio)
        stiff_max = 8.0 if ratio == 1.0 else 4.0 * ratio + 4.0
        spring_dashpot = self.damper if self.damping == "spring" else 0.0
        friction = self.damper if self.damping == "bead" else 0.0
        grid = np.linspace(0.0, 1.0, 801)
        if ratio == 1.0:
            lam, mu = 8.0 * grid, 8.0 * grid
        else:
            lam, mu = (a.ravel() for a in np.meshgrid(stiff_max * grid, 8.0 * grid[::8]))
        return rk4_stable_step(mode_rates(self.mass, self.spring, spring_dashpot, friction, lam, mu))

    def nominal_step(self) -> float:
        return self.dt_safety * self.stable_step()

    def arrest_quiet_time(self, lattice) -> float:
        """Five times the slowest of: the overdamped relaxation eta N^2 / E of a chain of N springs, and the
        ringing time of its lowest mode (its amplitude's decay time: 2 m / gamma with bead friction,
        2 m / (c lambda_1) with dashpots, lambda_1 = (pi / N)^2 the chain's lowest eigenvalue). A ringing
        lattice may still overshoot its equilibrium strain, so the equilibrium check alone proves nothing
        until the ringing has died."""
        overdamped = self.eta * lattice.height ** 2 / self.E
        lowest = (np.pi / lattice.height) ** 2
        ringing = 2 * self.mass / (self.damper * (lowest if self.damping == "spring" else 1.0))
        return 5.0 * max(overdamped, ringing)

    # -- stepping every column --------------------------------------------------------------------
    def bind(self, state, lattice) -> None:
        """``state.model``: the velocity (0 at the start: the loading's start is at rest), the carries, the
        ledger and the RK4 stages; and the vitrified zone."""
        shape, full, device = state.displacement.shape[1:], state.displacement.shape, state.device
        zeros = lambda s, dtype=wp.float32: wp.zeros(s, dtype=dtype, device=device)  # noqa: E731
        buffers = inertial_kernels.InertialBuffers()
        buffers.velocity, buffers.displacement_carry, buffers.velocity_carry = zeros(full), zeros(full), zeros(full)
        buffers.dissipated, buffers.grip_work = zeros(full, wp.float64), zeros(full, wp.float64)
        buffers.u_a, buffers.u_b, buffers.v_a, buffers.v_b = (zeros(shape) for _ in range(4))
        buffers.u_rates, buffers.v_rates = zeros(shape), zeros(shape)
        buffers.dissipated_rates, buffers.work_rates = zeros(shape, wp.float64), zeros(shape, wp.float64)
        # the top row moves at the top speed from t = 0 (rows 0 and N are the boundary's)
        speed = state.top_speed.numpy()
        velocity = np.zeros(full, np.float32)
        velocity[:, :, -1, :] = speed[None, :, None]
        buffers.velocity.assign(velocity)
        state.model = InertialFields(crack_row=lattice.crack_row, buffers=buffers, velocity=buffers.velocity,
                                     displacement_carry=buffers.displacement_carry,
                                     velocity_carry=buffers.velocity_carry, dissipated=buffers.dissipated,
                                     grip_work=buffers.grip_work,
                                     no_equilibrium=zeros((1, 1, 1), wp.float64),
                                     no_glassy=wp.zeros((0, 0), dtype=wp.uint8, device=device))
        if self.vitrification is not None:
            self.vitrification.bind(state, lattice, self.steps_per_advance)

    def kernel_modules(self) -> list:
        vitrified = [] if self.vitrification is None else self.vitrification.kernel_modules()
        return [(inertial_kernels.inertial_rk4_stage.module, None), *vitrified]

    def trial_step_launches(self, state) -> list:
        """The four RK4 stages (replayed by the driver each iteration)."""
        grid = (state.displacement.shape[1], state.displacement.shape[3])
        law = self.law()
        law.crack_row = state.model.crack_row
        glassy = state.model.no_glassy if self.vitrification is None else state.vitrification.glassy
        return [wp.launch(inertial_kernels.inertial_rk4_stage, dim=grid, device=state.device, record_cmd=True,
                          inputs=[kernels.replica_arrays(state), state.model.buffers, law, glassy, stage, 0])
                for stage in range(4)]

    # -- energy ------------------------------------------------------------------------------------
    def energy_balance(self, state, broken_energy: np.ndarray) -> dict:
        """The energy terms [R] of every replica at its accepted state (energy): ``elastic`` (the intact
        springs), ``kinetic``, ``dissipated`` and ``work`` (by the top grip) since t = 0, and
        ``broken`` = ``broken_energy`` [R], the elastic energy the broken springs held when they broke
        (1/2 k (eps_c d)^2 each, at the threshold). ``residual`` = work + initial - (the rest), with
        ``initial`` the elastic energy of the start state (the caller's: ``state`` is at time t)."""
        u = state.accepted_buffer().astype(np.float64)
        parity, R = state.parity.numpy(), state.replica_count
        v = state.model.velocity.numpy()[parity, np.arange(R)].astype(np.float64)
        replicas = np.arange(R)
        dissipated = state.model.dissipated.numpy()[parity, replicas]
        work = state.model.grip_work.numpy()[parity, replicas]
        bonds = state.bonds.numpy()
        return {"elastic": self.elastic_energy(u, bonds, state),
                "kinetic": 0.5 * self.mass * (v[:, 1:-1] ** 2).sum(axis=(1, 2)),
                "dissipated": self.mass * dissipated.sum(axis=(1, 2)),
                "work": self.mass * work.sum(axis=(1, 2)),
                "broken": np.asarray(broken_energy, np.float64)}

    def elastic_energy(self, u: np.ndarray, bonds: np.ndarray, state=None) -> np.ndarray:
        """1/2 k sum (E_s / E) (du)^2 over the intact springs of u [R, rows, cols] (length): [R] (energy)."""
        up = (bonds[:, :-1] & BOND_UP) != 0
        right = (bonds[:, :, :-1] & BOND_RIGHT) != 0
        stretch = np.diff(u, axis=1) ** 2 * up
        if self.vitrification is not None and state is not None:
            moduli = np.stack([self.vertical_moduli(state, r)[:-1] for r in range(u.shape[0])])
            stretch = stretch * moduli
        shear = np.diff(u, axis=2) ** 2 * right
        return 0.5 * self.spring * (stretch.sum(axis=(1, 2)) + shear.sum(axis=(1, 2)))


@dataclass
class InertialFields(Part):
    """The inertial lattice's arrays in the State (``state.model``)."""

    crack_row: int  # the lattice's crack row (a glassy column's crack spring stays soft unless told)
    buffers: inertial_kernels.InertialBuffers  # the kernel's view of the arrays below and the stages' scratch
    velocity: wp.array  # [2, R, rows, cols] float32 (length / time), parity-buffered like the displacement
    displacement_carry: wp.array  # [2, R, rows, cols] float32 (length): rounding carry of u's compensated sum
    velocity_carry: wp.array  # [2, R, rows, cols] float32 (length / time): the same of v
    dissipated: wp.array  # [2, R, rows, cols] float64 (energy / mass): what each bead's dampers dissipated
    grip_work: wp.array  # [2, R, rows, cols] float64 (energy / mass): the grip's work through each top spring
    no_equilibrium: wp.array  # [1, 1, 1] float64: the crossing search's dummy equilibrium (no closed form)
    no_glassy: wp.array  # [0, 0] uint8: the kernel's glassy flags without vitrification

    PREFIX = "model"
    CHECKPOINT = ("velocity", "displacement_carry", "velocity_carry", "dissipated", "grip_work")
    BUFFERED = CHECKPOINT

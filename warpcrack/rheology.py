"""Rheology of the two lattice models (paper Appendix B-C), exact from the creep chain.

Creep test: a stress sigma_0 on the top row from t = 0, bottom row fixed. Every column then
moves alike, shear springs stay unstrained, and the multi model reduces to the *creep chain*
of N beads (rows 1..N) with friction gamma = eta d each, springs k = E d in series, bead 0
held and bead N loaded:

    gamma du/dt = -k A u + sigma_0 d^2 e_N,

A the path Laplacian held at one end and free at the other. Its spectrum is closed-form,

    lambda_k = 2 - 2 cos((2k - 1) pi / (2N + 1)),   v_k(m) = sqrt(4 / (2N + 1)) sin((2k - 1) pi m / (2N + 1)),

for k, m = 1..N, so the relaxation times are tau_k = (eta / E) / lambda_k. With
a_k = v_k(N)^2 / (E N lambda_k) (they sum to 1 / E):

    D(t) = sum_k a_k (1 - exp(-t / tau_k)),     D*(w) = i w int D(t) exp(-i w t) dt = sum_k a_k / (1 + i w tau_k),

and E*(w) = 1 / D*(w) = E' + i E''. (The paper writes E* = E' - i E'' but its own single-model
result E'' = eta w > 0 needs the + sign with its transform; we follow the result.) Nothing is
fitted: the paper fitted D(t) with at most 12 exponentials, which is exact only for N <= 12.

Derived quantities, each with its construction:

* tau_min, tau_2nd, tau_max: the smallest, second largest and largest tau_k. As N grows,
  tau_min -> tau_0 = eta / (4 E) (lambda_max -> 4).
* E_G(N) = E'(w -> inf) = sum(a_k / tau_k^2) / (sum a_k / tau_k)^2 (the expansion of 1 / D* at large w).
* w_R(N): where the rubbery plateau ends, defined as the lowest w at which E''(w) falls
  ``deviation`` (default 10%) below its low-frequency line E^2 (sum a_k tau_k) w.
* t_S(N): on log-log axes, the tangent to D(t) where the local slope d ln D / d ln t last
  equals 1/2 (the chain's diffusive t^(1/2) line, next to the plateau), extended to the
  plateau D = 1 / E; t_S is where they meet.

The single model has the one time tau = eta / E: D = (1 - exp(-t / tau)) / E, E' = E, E'' = eta w.

The Zener lattice (:class:`ZenerRheology`) has no bead friction: in the creep test its N elements
in series carry one stress at every instant, so the lattice is one Zener element exactly, for every
N. With E1 = E_inf - E0 and tau_1 = eta / E1: one relaxation time tau_1 of strength E1,
E(t) = E0 + E1 exp(-t / tau_1); one retardation time tau_c = (E_inf / E0) tau_1,
D(t) = 1/E0 - (1/E0 - 1/E_inf) exp(-t / tau_c); E*(w) = E0 + E1 i w tau_1 / (1 + i w tau_1), whose
E' climbs from the rubbery plateau E0 to the glassy E_inf about w = 1 / tau_1, where E'' peaks at E1 / 2.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


# -- the Zener lattice ------------------------------------------------------------------

@dataclass(frozen=True)
class ZenerRheology:
    """The Zener lattice's linear response, exact: rubbery modulus E0, E_inf = ratio E0, arm viscosity eta."""

    E0: float
    ratio: float  # E_inf / E0 > 1
    eta: float

    @property
    def E1(self) -> float:
        return (self.ratio - 1.0) * self.E0

    @property
    def glassy_modulus(self) -> float:
        return self.ratio * self.E0

    @property
    def relaxation_time(self) -> float:
        """tau_1 = eta / E1, the one relaxation time (strength E1)."""
        return self.eta / self.E1

    @property
    def retardation_time(self) -> float:
        """tau_c = (E_inf / E0) tau_1, the one creep time."""
        return self.ratio * self.relaxation_time

    def relaxation_modulus(self, t) -> np.ndarray:
        """E(t) after a unit strain step at t = 0 (modulus)."""
        return self.E0 + self.E1 * np.exp(-np.asarray(t, float) / self.relaxation_time)

    def creep_compliance(self, t) -> np.ndarray:
        """D(t) after a unit stress step at t = 0 (1 / modulus)."""
        return 1.0 / self.E0 - (1.0 / self.E0 - 1.0 / self.glassy_modulus) * np.exp(
            -np.asarray(t, float) / self.retardation_time)

    def complex_modulus(self, omega) -> np.ndarray:
        """E*(w) = E' + i E''."""
        iwt = 1j * np.asarray(omega, float) * self.relaxation_time
        return self.E0 + self.E1 * iwt / (1.0 + iwt)

    def constant_rate_stress(self, t, strain_rate: float) -> np.ndarray:
        """sigma(t) under a strain rising at ``strain_rate`` from a relaxed start: E0 rate t + eta rate (1 - e^-t/tau_1)."""
        t = np.asarray(t, float)
        return strain_rate * (self.E0 * t + self.eta * (1.0 - np.exp(-t / self.relaxation_time)))


def simulate_zener_pull(ratio: float, *, E: float, eta: float, strain_rate: float, duration: float, height: int = 4,
                        device: str = "cpu") -> tuple[np.ndarray, np.ndarray]:
    """An uncut Zener lattice (N = ``height``, W = 8) pulled at ``strain_rate`` by the Warp kernels of
    ``model=zener``: (time [n], stress [n]) of its top springs, their tension over d^2 from the model's state."""
    from .config import run_settings
    from .lattice import Lattice
    from .loading import DynamicLoading
    from .models import ZenerModel
    from .simulation import Simulation

    lattice = Lattice(height, 8, 1.0, 0, height // 2)
    speed = strain_rate * lattice.sample_height
    model = ZenerModel(E, eta, 10.0, modulus_ratio=ratio, search_step=0.5 / ratio)  # steps of tau_1 / 2
    sim = Simulation(model, lattice, DynamicLoading(np.array([speed]), 10.0 * 0.999), run_settings(), device)
    times, stresses = [], []
    while float(sim.state.time.numpy()[0]) < duration:
        sim.advance(1)
        t = float(sim.state.time.numpy()[0])
        fields = sim.state.model
        u = fields.phi_host[0] * speed * t + fields.deviation.numpy()[0]
        tension = (u[-1] - u[-2]) + fields.arm_up.numpy()[0, -2]  # over k0 = E d: a length
        times.append(t)
        stresses.append(float(np.mean(tension)) * E / lattice.spacing)
    return np.array(times), np.array(stresses)


# -- the creep chain ---------------------------------------------------------------------

def chain_eigenvalues(N: int) -> np.ndarray:
    """[N] eigenvalues of the creep chain Laplacian (held at bead 0, free at bead N), ascending."""
    k = np.arange(1, N + 1)
    return 2.0 - 2.0 * np.cos((2 * k - 1) * np.pi / (2 * N + 1))


def chain_modes(N: int) -> np.ndarray:
    """[N, N] orthonormal eigenvectors: column k-1 is v_k over beads m = 1..N."""
    m = np.arange(1, N + 1)[:, None]
    k = np.arange(1, N + 1)[None, :]
    return np.sqrt(4.0 / (2 * N + 1)) * np.sin((2 * k - 1) * np.pi * m / (2 * N + 1))


def chain_matrix(N: int) -> np.ndarray:
    """[N, N] the creep chain's Laplacian A, built bead by bead (for checks)."""
    A = np.zeros((N, N))
    for m in range(N):  # bead m + 1: the spring below it, and the one above unless it is the top
        A[m, m] += 1.0
        if m > 0:
            A[m, m - 1] -= 1.0
        if m < N - 1:
            A[m, m] += 1.0
            A[m, m + 1] -= 1.0
    return A


def relaxation_times(N: int, E: float, eta: float) -> np.ndarray:
    """[N] tau_k = (eta / E) / lambda_k, descending (tau_max first); units of time."""
    return (eta / E) / chain_eigenvalues(N)


def creep_weights(N: int, E: float) -> np.ndarray:
    """[N] a_k of D(t) = sum a_k (1 - exp(-t / tau_k)), in the order of relaxation_times; units 1 / modulus."""
    v_top = chain_modes(N)[-1]
    return v_top ** 2 / (E * N * chain_eigenvalues(N))


@dataclass(frozen=True)
class Rheology:
    """The linear response of one model: N (None: the single model), E and eta."""

    E: float
    eta: float
    N: int | None = None  # creep-chain length for the multi model; None for the single model

    @property
    def times(self) -> np.ndarray:
        """[n] relaxation times (time), descending."""
        if self.N is None:
            return np.array([self.eta / self.E])
        return relaxation_times(self.N, self.E, self.eta)

    @property
    def weights(self) -> np.ndarray:
        """[n] creep weights a_k (1 / modulus), summing to 1 / E."""
        if self.N is None:
            return np.array([1.0 / self.E])
        return creep_weights(self.N, self.E)

    def creep_compliance(self, t) -> np.ndarray:
        """D(t) [1 / modulus] at times t [time]."""
        t = np.asarray(t, dtype=np.float64)[..., None]
        return np.sum(self.weights * -np.expm1(-t / self.times), axis=-1)

    def compliance_log_slope(self, t) -> np.ndarray:
        """d ln D / d ln t at times t."""
        t = np.asarray(t, dtype=np.float64)
        tt = t[..., None]
        rate = np.sum(self.weights / self.times * np.exp(-tt / self.times), axis=-1)
        return t * rate / self.creep_compliance(t)

    def complex_compliance(self, omega) -> np.ndarray:
        """D*(w) = sum a_k / (1 + i w tau_k) at angular frequencies w [1 / time]."""
        w = np.asarray(omega, dtype=np.float64)[..., None]
        return np.sum(self.weights / (1.0 + 1j * w * self.times), axis=-1)

    def complex_modulus(self, omega) -> np.ndarray:
        """E*(w) = 1 / D*(w) = E' + i E''."""
        return 1.0 / self.complex_compliance(omega)

    def glassy_modulus(self) -> float:
        """E_G = E'(w -> inf) = sum(a_k / tau_k^2) / (sum a_k / tau_k)^2 (inf for the single model: E' = E, no plateau)."""
        if self.N is None:
            return float("nan")
        a, tau = self.weights, self.times
        return float(np.sum(a / tau ** 2) / np.sum(a / tau) ** 2)

    def low_frequency_viscosity(self) -> float:
        """E''(w) / w as w -> 0: E^2 sum a_k tau_k (for the single model: eta)."""
        return float(self.E ** 2 * np.sum(self.weights * self.times))

    def rubber_frequency(self, deviation: float = 0.1) -> float:
        """w_R: the lowest w at which E''(w) falls ``deviation`` below its low-frequency line."""
        from scipy.optimize import brentq

        eta0 = self.low_frequency_viscosity()

        def gap(log_w):
            w = np.exp(log_w)
            return 1.0 - self.complex_modulus(w).imag / (eta0 * w) - deviation

        grid = np.linspace(np.log(1e-3 / self.times[0]), np.log(1e3 / self.times[-1]), 600)
        values = gap(grid)
        above = np.flatnonzero(values > 0)
        if above.size == 0 or above[0] == 0:
            return float("nan")  # the single model: E'' = eta w never leaves its line
        i = above[0]
        return float(np.exp(brentq(gap, grid[i - 1], grid[i], xtol=1e-12)))

    def saturation_time(self, tangent_slope: float = 0.5) -> float:
        """t_S: the log-log tangent to D(t) where d ln D / d ln t = ``tangent_slope`` (the last time,
        on the way into the plateau), extended to the plateau D = 1 / E (see the module docstring)."""
        from scipy.optimize import brentq

        grid = np.geomspace(1e-4 * self.times[-1], 1e3 * self.times[0], 2000)
        gap = self.compliance_log_slope(grid) - tangent_slope
        cross = np.flatnonzero((gap[:-1] > 0) & (gap[1:] <= 0))
        if cross.size == 0:
            return float("nan")
        k = cross[-1]
        ln_t = brentq(lambda x: self.compliance_log_slope(np.exp(x)) - tangent_slope, np.log(grid[k]),
                      np.log(grid[k + 1]), xtol=1e-13)
        return tangent_intersection(np.exp(ln_t), float(self.creep_compliance(np.exp(ln_t))), tangent_slope, self.E)


def tangent_intersection(t_star: float, D_star: float, slope: float, E: float) -> float:
    """Where the log-log line of ``slope`` through (t*, D*) reaches the plateau 1 / E."""
    return float(t_star * (1.0 / (E * D_star)) ** (1.0 / slope))


def saturation_time(t: np.ndarray, D: np.ndarray, E: float, tangent_slope: float = 0.5) -> float:
    """t_S of a sampled creep curve (t [n] time, D [n] 1/modulus), as ``Rheology.saturation_time``:
    the local slope from finite differences of ln D over ln t, its last crossing of
    ``tangent_slope`` interpolated linearly in ln t."""
    keep = (t > 0) & (D > 0)
    if np.count_nonzero(keep) < 3:  # too short a record for a slope
        return float("nan")
    ln_t, ln_D = np.log(t[keep]), np.log(D[keep])
    s = np.gradient(ln_D, ln_t)
    cross = np.flatnonzero((s[:-1] > tangent_slope) & (s[1:] <= tangent_slope))
    if cross.size == 0:
        return float("nan")
    k = cross[-1]
    f = (s[k] - tangent_slope) / (s[k] - s[k + 1])
    x = ln_t[k] + f * (ln_t[k + 1] - ln_t[k])
    y = ln_D[k] + f * (ln_D[k + 1] - ln_D[k])
    return tangent_intersection(float(np.exp(x)), float(np.exp(y)), tangent_slope, E)


def lattice_spectrum(N: int, W: int, count: int = 8) -> np.ndarray:
    """[count] smallest eigenvalues of the full 2-D creep lattice (rows 1..N free, row 0 held,
    shear springs included), from a sparse eigensolver on the graph Laplacian; for checks
    against the separable closed form lambda_k (chain) + 2 - 2 cos(m pi / (W + 1))."""
    import scipy.sparse.linalg as spla

    from .equilibrium import weighted_laplacian
    from .lattice import Lattice

    lattice = Lattice(N, W, 1.0, 0, N // 2)
    lap = weighted_laplacian(lattice.intact_bonds(1)[0])
    free = np.arange(lattice.column_count, lattice.row_count * lattice.column_count)  # rows 1..N
    sub = lap[free][:, free].tocsc()
    if sub.shape[0] <= 400:
        return np.linalg.eigvalsh(sub.toarray())[:count]
    return np.sort(spla.eigsh(sub, k=count, sigma=-1e-9, which="LM", return_eigenvectors=False))


def separable_spectrum(N: int, W: int, count: int = 8) -> np.ndarray:
    """[count] smallest lambda_k(chain) + 2 - 2 cos(m pi / (W + 1)), k = 1..N, m = 0..W."""
    horizontal = 2.0 - 2.0 * np.cos(np.arange(W + 1) * np.pi / (W + 1))
    return np.sort((chain_eigenvalues(N)[:, None] + horizontal[None, :]).ravel())[:count]


# -- fits ---------------------------------------------------------------------------------

@dataclass(frozen=True)
class PowerLaw:
    """y = c N^nu, fitted by least squares in log-log, with standard errors."""

    c: float
    nu: float
    c_stderr: float
    nu_stderr: float

    def __call__(self, N):
        return self.c * np.asarray(N, dtype=np.float64) ** self.nu


def fit_power_law(N, y) -> PowerLaw:
    x, z = np.log(np.asarray(N, dtype=np.float64)), np.log(np.asarray(y, dtype=np.float64))
    ok = np.isfinite(z)
    x, z = x[ok], z[ok]
    if x.size < 3:  # a line and its scatter need three points (rubber_frequency is NaN where E'' stays on its line)
        return PowerLaw(float("nan"), float("nan"), float("nan"), float("nan"))
    (nu, lnc), cov = np.polyfit(x, z, 1, cov=True)
    c = float(np.exp(lnc))
    return PowerLaw(c, float(nu), c * float(np.sqrt(cov[1, 1])), float(np.sqrt(cov[0, 0])))


# -- creep by direct simulation (the Warp kernels of the multi model) -----------------------

def simulate_creep(N: int, *, E: float, eta: float, stress: float, duration: float, device: str = "cpu",
                   width: int = 3, dt_safety: float = 0.35, samples: int = 4000) -> tuple[np.ndarray, np.ndarray]:
    """The multi model's creep test run by the driver: (time [n], D(t) [n]).

    A force sigma_0 d^2 on every top bead of an uncracked N x width lattice, the top row free;
    D(t) = u_top(t) / (L sigma_0) from the mean top-row displacement at each host read.
    """
    from .config import run_settings
    from .lattice import Lattice
    from .loading import CreepLoading
    from .models import MultiRelaxationModel
    from .simulation import Simulation

    lattice = Lattice(N, width, 1.0, 0, N // 2)
    model = MultiRelaxationModel(E, eta, strain_critical=1e9, dt_safety=dt_safety)  # nothing breaks
    loading = CreepLoading(np.array([stress]), E, duration)
    steps = duration / model.nominal_step()
    sync = max(1, int(steps // samples))
    recorder = _TopRecorder()
    sim = Simulation(model, lattice, loading, run_settings(max_time=float(duration), sync_steps=sync), device,
                     writers=[recorder])
    sim.run()
    t, u = np.array(recorder.time), np.array(recorder.top)
    return t, u / (lattice.sample_height * stress)


class _TopRecorder:
    """A writer (:class:`warpcrack.state.Writer`) that keeps the top-row displacement of replica
    0 at each host read, in memory: nothing to flush or checkpoint."""

    checkpoint_due = False

    def __init__(self):
        self.time, self.top = [], []

    def flush(self) -> None:
        pass

    def write_checkpoint(self, ckpt: dict) -> None:
        pass

    def on_sync(self, snap, status) -> None:
        if snap.running[0]:
            self.time.append(float(snap.time[0]))
            self.top.append(float(snap.top_displacement[0]))

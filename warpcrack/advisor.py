"""Test-speed advisor: how fast may a dynamic crack test pull and still give the static curve?

The paper's practical conclusion: a dynamic test reproduces the static V(G) when the
longest relaxation time is shorter than the stretching time, tau_max < L / U; for the
lattice with multi relaxation times this is U < U_c,m = (E d / eta) / N (Eq. 7), and the
strain window it sees narrows linearly with U (Eqs. 8):

    eps_min = eps_0 (1 + c2_min U / U_c,m),      eps_max = eps_c (1 - c2_max U / U_c,m).

Given a material's longest relaxation time tau_max (or the lattice's N = L / d and eta / E),
the advisor maps it onto the lattice model (tau_max = (eta / E) / lambda_1(N), the creep
chain's slowest mode, :mod:`warpcrack.rheology`), and reports U_c,m, the largest speed at
which both bounds stay within ``tolerance`` of the static ones,
``U_max = tolerance U_c,m / max(c2_min, c2_max)``, and the window [eps_min, eps_max] at U_max.

c2_min and c2_max are the slopes measured by ``python -m warpcrack +experiment=fig3`` over
U / U_c,m <= 0.3 (0.347 and 0.891; the paper gives 0.9 for both); ``confirm`` re-measures
the window at U_max by a dynamic simulation of the lattice model.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass


from .rheology import chain_eigenvalues


@dataclass(frozen=True)
class Advice:
    N: int  # L / d
    spacing: float  # d (length)
    eta_over_E: float  # time
    tau_max: float  # longest relaxation time (time)
    U_c: float  # E d / eta (length / time)
    U_c_m: float  # U_c / N
    U_max: float  # largest pulling speed keeping both bounds within tolerance
    tolerance: float
    epsilon_0: float  # static lower bound (eps_c / K of the lattice, unless given)
    strain_critical: float  # static upper bound eps_c
    epsilon_min: float  # predicted dynamic bounds at U_max
    epsilon_max: float
    stretch_time: float  # L / U_max, to compare with tau_max

    def as_dict(self) -> dict:
        return asdict(self)


def advise(*, height: float, spacing: float = 1.0, tau_max: float | None = None, eta_over_E: float | None = None,
           strain_critical: float = 0.32, epsilon_0: float | None = None, tolerance: float = 0.01,
           c2_min: float = 0.347, c2_max: float = 0.891) -> Advice:
    """The advice for a sample of height L = ``height`` on lattice scale d = ``spacing``.

    Give either ``tau_max`` (the material's longest relaxation time) or ``eta_over_E``.
    ``epsilon_0`` defaults to the lattice's quasi-static threshold eps_c / K.
    """
    if (tau_max is None) == (eta_over_E is None):
        raise ValueError("give exactly one of tau_max and eta_over_E")
    N = int(round(height / spacing))
    lam1 = float(chain_eigenvalues(N)[0])
    if tau_max is not None:
        eta_over_E = tau_max * lam1  # the lattice whose slowest creep mode is tau_max
    tau = eta_over_E / lam1
    u_c = spacing / eta_over_E
    u_cm = u_c / N
    u_max = tolerance * u_cm / max(c2_min, c2_max)
    if epsilon_0 is None:
        epsilon_0 = strain_critical / lattice_concentration(N)
    x = u_max / u_cm
    return Advice(N=N, spacing=float(spacing), eta_over_E=float(eta_over_E), tau_max=float(tau), U_c=float(u_c), U_c_m=float(u_cm),
                  U_max=float(u_max), tolerance=float(tolerance), epsilon_0=float(epsilon_0),
                  strain_critical=float(strain_critical), epsilon_min=float(epsilon_0 * (1 + c2_min * x)),
                  epsilon_max=float(strain_critical * (1 - c2_max * x)), stretch_time=float(height / u_max))


def lattice_concentration(N: int) -> float:
    """K of a long straight crack in an N-high lattice (saturated: the crack is 10 heights long)."""
    from .equilibrium import stress_concentration
    from .lattice import Lattice

    return stress_concentration(Lattice(N, 40 * N, 1.0, 10 * N, N // 2))


def format_advice(a: Advice, confirmed: dict | None = None) -> str:
    lines = [
        f"lattice: N = L/d = {a.N}, eta/E = {a.eta_over_E:.4g}, tau_max = {a.tau_max:.4g} "
        f"(= {a.tau_max / a.eta_over_E:.4g} eta/E)",
        f"U_c = E d/eta = {a.U_c:.4g}   U_c,m = U_c/N = {a.U_c_m:.4g}",
        f"largest pulling speed for bounds within {100 * a.tolerance:g}% of the static ones: U_max = {a.U_max:.4g} "
        f"(U_max/U_c,m = {a.U_max / a.U_c_m:.4g}; stretching time L/U_max = {a.stretch_time:.4g} "
        f"= {a.stretch_time / a.tau_max:.3g} tau_max)",
        f"static window [eps_0, eps_c] = [{a.epsilon_0:.4f}, {a.strain_critical:.4f}];  "
        f"dynamic window at U_max [eps_min, eps_max] = [{a.epsilon_min:.4f}, {a.epsilon_max:.4f}]",
    ]
    if confirmed:
        lines.append(f"simulated at U_max (W = {confirmed['width']}): eps_min = {confirmed['epsilon_min']:.4f}, "
                     f"eps_max = {confirmed['epsilon_max']:.4f}"
                     + ("" if confirmed["epsilon_max_observed"] else " (not observed: the tip reached the edge)"))
    return "\n".join(lines)

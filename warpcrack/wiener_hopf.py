"""Steady cracks of the strip in closed form, with or without a bead mass: Slepyan's Wiener-Hopf method (Slepyan
1981; Marder & Gross 1995; Kessler & Levine, PRE 59, 5154, 1999), derived here for this project's strip (only its
crack layer breaks: ``model.break_scope = crack_layer``) and solved by quadrature. At m = 0 it is the exact V(eps)
of the paper's two lattices; with a mass, of the inertial ones (warpcrack/models/inertial.py). It
shares nothing with :mod:`warpcrack.travelling_wave` but the :class:`~warpcrack.travelling_wave.Strip`: that
module discretises the advance-delay equations on a grid in xi, this one transforms them exactly.

Derivation (xi = t - i T the time since column i's break, T = 1 / v; f^(w) = int f(xi) e^{i w xi} dxi):

- A mode e^{-i w xi} of the uncut strip obeys, row by row, k~ (U_{j+1} + U_{j-1} - (2 + s) U_j) = 0 with the
  complex stiffness k~ = k - i c w of a spring and its dashpot and
  s(w) = 4 sin^2(w T / 2) + (-m w^2 - i gamma w) / k~ (the shear springs to the columns one period apart,
  inertia and bead friction). Hence 2 cosh(theta) = 2 + s and the Dirichlet Green's function of rows 1..N-1,
  G(i, j) = sinh(i theta) sinh((N - j) theta) / (sinh(theta) sinh(N theta)), i <= j.
- Cutting the crack spring behind the tip is a force dipole p(xi) = H(xi) (k + c d/dxi) e on rows c, c + 1,
  e the spring's extension. The strip answers with the extension k~ e^ = k~ e0^ + g p^,
  g = G(c, c) + G(c+1, c+1) - 2 G(c, c+1), so sigma = (k + c d/dxi) e splits into its parts behind (+) and
  ahead (-) of the tip as sigma^_- + L sigma^_+ = 2 pi (k Delta / N) delta(w), with the kernel L = 1 - g.
- With L = L_+ L_- (analytic and free of zeros above and below the real axis, -> 1 far out), the bounded
  solution is sigma^_- = -i A L_-(w) / w, A = k Delta / (N L_-(0)). The spring's extension at the tip is
  e(0) = sigma^_-(-i k / c) / c (its dashpot's memory, e(0) = int_{-inf}^0 e^{k s / c} sigma(s) ds / c); it
  breaks at eps_c d. With Delta_G = eps_c d sqrt(N), the Griffith displacement of the strip:

      Delta / Delta_G = sqrt(N) L_-(0) / L_-(-i beta),   beta = k / c   (L_-(-i inf) = 1 when c = 0),

  and the Cauchy integral of log L over the real axis, folded onto w > 0 by L(-w) = conj L(w), gives

      log(Delta / Delta_G) = -(1 / pi) int_0^inf [b(w) beta^2 / (w (w^2 + beta^2)) + a(w) beta / (w^2 + beta^2)] dw,

  a = log|L|, b = arg L (continuous, 0 at w = 0; the factorisation needs it back at 0 far out: index zero,
  which every damped strip here has; :func:`driving_displacement` checks it). For c = 0 the bracket is b / w.

The closed form is exact for the lattice; only the quadrature is numerical (adaptive, 1e-11 relative). As
N -> infinity, with the crack in the middle, L tends to sqrt(s / (s + 4)), Slepyan's kernel, and the same
integral gives the unbounded lattice's sqrt(G / G_c) (``infinite=True``).
"""

from __future__ import annotations

import numpy as np
import scipy.integrate as integrate
import scipy.optimize as optimize

from warpcrack.travelling_wave import Strip


def _mode_shift(strip: Strip, velocity: float, omega: np.ndarray) -> np.ndarray:
    """s(w) [n] (dimensionless): the shear springs, inertia and friction of a mode, per vertical stiffness"""
    w = np.asarray(omega, dtype=np.float64).astype(np.complex128)
    stiffness = strip.spring - 1j * strip.dashpot * w
    return 4.0 * np.sin(0.5 * w / velocity) ** 2 + (-strip.mass * w ** 2 - 1j * strip.friction * w) / stiffness


def kernel(strip: Strip, velocity: float, omega: np.ndarray, infinite: bool = False) -> np.ndarray:
    """L(w) = 1 - g(w) on real frequencies ``omega`` [n] (1 / time) for the steady crack at ``velocity``
    (columns / time): complex [n], L(0) = 1 / N; ``infinite``: the unbounded lattice's sqrt(s / (s + 4))
    (the strip's limit N -> inf with the crack in the middle), L(0) = 0."""
    s = _mode_shift(strip, velocity, omega)
    if infinite:
        return np.sqrt(s / (s + 4.0))
    N, c = strip.height, strip.crack_row
    theta = np.arccosh(1.0 + 0.5 * s)  # the principal branch: Re theta >= 0, the mode decays into the strip

    def green(i, j):
        """G(i, j), i <= j, written with e^{-theta} so that it neither overflows at large N nor cancels at
        small theta: sinh(x theta) = e^{x theta} (1 - e^{-2 x theta}) / 2"""
        if i == 0 or j == N:
            return np.zeros_like(theta)
        flat = theta == 0.0  # s = 0 (massless, frictionless, w = 2 pi v n): the static chain's i (N - j) / N
        t = np.where(flat, 1.0, theta)
        value = (np.exp((i - j - 1) * t) * np.expm1(-2 * i * t) * np.expm1(-2 * (N - j) * t)
                 / (np.expm1(-2 * t) * np.expm1(-2 * N * t)))
        return np.where(flat, i * (N - j) / N, value)

    g = green(c, c) + green(c + 1, c + 1) - 2.0 * green(c, c + 1)
    return 1.0 - g


def _bracket(strip: Strip, omega: np.ndarray, L: np.ndarray, phase: np.ndarray) -> np.ndarray:
    """the closed form's integrand at ``omega`` [n] (> 0), from L [n] and its continuous phase [n]"""
    a = np.log(np.abs(L))
    if strip.dashpot == 0.0:
        return phase / omega
    beta = strip.spring / strip.dashpot
    return phase * beta ** 2 / (omega * (omega ** 2 + beta ** 2)) + a * beta / (omega ** 2 + beta ** 2)


def _cutoff(strip: Strip, velocity: float) -> float:
    """a frequency (1 / time), a whole number of kernel periods 2 pi v, at least 64 and 40 times past every rate
    of the strip (sqrt(k / m), c / m, k / gamma, k / c): beyond it L stays close to 1, or, massless and
    frictionless, repeats one period"""
    scales = []
    if strip.mass > 0.0:
        scales += [np.sqrt(strip.spring / strip.mass), strip.dashpot / strip.mass]
    if strip.friction > 0.0:
        scales.append(strip.spring / strip.friction)
    if strip.dashpot > 0.0:
        scales.append(strip.spring / strip.dashpot)
    if not any(scales):
        raise ValueError("a strip with no mass, dashpot or friction has no dynamics: set one of them > 0")
    width = 2.0 * np.pi * velocity
    return width * max(64, int(np.ceil(40.0 * max(scales) / width)))


def _segments(strip: Strip, velocity: float, cutoff: float, infinite: bool) -> tuple[np.ndarray, np.ndarray]:
    """(0, cutoff) cut at each kernel period and wherever L crosses the negative real axis, as segment ends
    [n + 1], with the multiple of 2 pi [n] that makes np.angle continuous on each segment (the phase of
    L is continuous from 0 at w = 0; np.angle jumps where it passes +-pi)"""
    width = 2.0 * np.pi * velocity
    for per_period in (256, 1024, 4096):
        probe = np.linspace(0.0, cutoff, int(round(cutoff / width)) * per_period + 1)
        probe[0] = 1e-3 * probe[1]
        L = kernel(strip, velocity, probe, infinite)
        phase = np.unwrap(np.angle(L))
        if np.max(np.abs(np.diff(phase))) < 0.5:  # resolved: no near-zero of L slips between probes
            break
    else:
        raise ValueError(f"the kernel has a near-zero on the real axis at v = {velocity} that 4096 points a period "
                         "do not resolve: the strip is nearly undamped there, outside this closed form")
    if abs(phase[-1]) > 0.5 * np.pi:
        raise ValueError(f"the kernel's phase does not return to 0 at v = {velocity} (index != 0): "
                         "outside this closed form")
    turns = np.round((phase - np.angle(L)) / (2.0 * np.pi))  # [probes]: np.angle's branch
    imaginary = lambda w: kernel(strip, velocity, np.array([w]), infinite)[0].imag  # noqa: E731
    crossings = [optimize.brentq(imaginary, probe[i], probe[i + 1]) for i in np.flatnonzero(np.diff(turns))]
    ends = np.union1d(np.arange(0.0, cutoff + 0.5 * width, width), crossings)
    middle = 0.5 * (ends[1:] + ends[:-1])
    return ends, 2.0 * np.pi * np.round(np.interp(middle, probe, turns))


def log_delta_ratio(strip: Strip, velocity: float, rtol: float = 1e-11, infinite: bool = False) -> float:
    """log(Delta / Delta_G) of the steady crack at ``velocity`` (columns / time), by the closed form above;
    ``infinite``: of the unbounded lattice, log sqrt(G / G_c) (Kelvin-Voigt with a mass only: with bead
    friction the phase of L tends to -pi / 4 at w -> 0, the integral diverges, and the strip's Delta / Delta_G
    grows without bound with N). The integral is
    adaptive Gauss-Kronrod on every segment of (0, cutoff) at once (scipy.integrate.quad_vec), then the tail
    to infinity, where L is close to 1 (Gauss-Legendre in 1 / w), or for the massless Kelvin-Voigt strip, whose
    kernel is periodic, the tail's leading term beta <log|L|>_period / cutoff."""
    if infinite and (strip.friction > 0.0 or strip.mass == 0.0 or strip.dashpot == 0.0):
        raise ValueError("the infinite lattice's closed form here needs Kelvin-Voigt dashpots, a mass and no "
                         "bead friction")
    if infinite and velocity >= np.sqrt(strip.spring / strip.mass):
        raise ValueError(f"v = {velocity} >= c_w = {np.sqrt(strip.spring / strip.mass)} columns / time: the unbounded "
                         "lattice holds no steady crack there at finite G (G / G_c -> inf as v -> c_w)")
    cutoff = _cutoff(strip, velocity)
    ends, turns = _segments(strip, velocity, cutoff, infinite)
    lengths = np.diff(ends)

    def on_segments(t):
        omega = ends[:-1] + t * lengths
        L = kernel(strip, velocity, omega, infinite)
        return _bracket(strip, omega, L, np.angle(L) + turns) * lengths

    head = integrate.quad_vec(on_segments, 0.0, 1.0, epsabs=1e-14, epsrel=rtol, norm="max", limit=2000)[0].sum()
    if strip.mass == 0.0 and strip.friction == 0.0:
        width = 2.0 * np.pi * velocity
        nodes, weights = np.polynomial.legendre.leggauss(64)
        period = 0.5 * width * (nodes + 1.0)
        mean_log = np.dot(0.5 * weights, np.log(np.abs(kernel(strip, velocity, period))))
        tail = (strip.spring / strip.dashpot) * mean_log / cutoff
    else:  # w = cutoff / t on (0, 1]: the bracket falls as w^-4 there, so as t^2 after the map
        nodes, weights = np.polynomial.legendre.leggauss(32)
        t = ((np.arange(16)[:, None] + 0.5 * (nodes[None, :] + 1.0)) / 16).ravel()
        omega = cutoff / t
        L = kernel(strip, velocity, omega, infinite)
        tail = np.dot(np.tile(weights / 32, 16), _bracket(strip, omega, L, np.angle(L)) * cutoff / t ** 2)
    return float(-(head + tail) / np.pi)


def driving_displacement(strip: Strip, velocity: float, **quadrature) -> float:
    """Delta(v) (length): the driving displacement of the steady crack at ``velocity`` (columns / time)."""
    griffith = strip.strain_critical * strip.spacing * np.sqrt(strip.height)
    return float(griffith * np.exp(log_delta_ratio(strip, velocity, **quadrature)))


def steady_velocity(strip: Strip, delta: float, bracket: tuple[float, float], rtol: float = 1e-10) -> float:
    """V(Delta): the speed (columns / time) inside ``bracket`` of the steady crack under the driving displacement
    ``delta`` (length), the root of Delta(v) = delta (brentq). Where Delta(v) is not monotone (lattice trapping)
    the bracket picks the branch; on the paper's overdamped lattices it rises from Delta_+ for every v."""
    return float(optimize.brentq(lambda v: driving_displacement(strip, v) - delta, *bracket, rtol=rtol))

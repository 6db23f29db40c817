"""The models a config may choose, one entry each (:data:`MODELS`), and the loading protocols
(:data:`LOADINGS`, declared beside the protocols in :mod:`warpcrack.loading`).

A model's entry holds, in one place: its schema (the keys and defaults of ``conf/model/<name>.yaml``, which
Hydra validates the file against), the checks of its own keys (:func:`warpcrack.config.validate` calls them
after the material keys every model has), its classes and how a ``model`` node builds them, its speed scale
(U_c or U_c,m, :data:`warpcrack.analysis.SPEED_SCALES`), what a vitrified tip asks of it, and its exact path
(:mod:`warpcrack.crosscheck`). Code that differs by model asks the entry (``MODELS[name]``); nothing else
branches on a model's name (tests/test_layering.py).

A new model is its module in ``warpcrack/models/``, its entry (and schema) here, its ``conf/model`` file and its
test. Its class is named by its module path and imported when it is built: this module is read by the config's
checks, which import no Warp and no scipy (start-up: docs/PERFORMANCE.md).
"""

from __future__ import annotations

import importlib
from dataclasses import dataclass, field
from typing import Any, Callable, Mapping, Optional

from omegaconf import MISSING

from .analysis import SPEED_SCALES, SpeedScale
from .loading import LOADINGS, LoadConfig, LoadingEntry
from .ranges import finite, need


# -- schemas: one per conf/model file -----------------------------------------------------------------------------

@dataclass
class MaterialConfig:
    """What every lattice model has (``conf/model``): its material and breaking rule."""

    name: str = MISSING  # a name of MODELS: "multi" (friction on every bead, paper Eq. 5) | "single" (Eq. 4) | ...
    E: float = 100.0  # elastic modulus; spring constant k = E d
    eta: float = 80.0  # viscosity; friction coefficient gamma = eta d
    strain_critical: float = 0.32  # epsilon_c: a spring breaks when its strain reaches this
    break_scope: str = "all"  # "all" springs may break, or only the "crack_layer" vertical ones


@dataclass
class InertialConfig:
    """A bead mass (``model.mass``): the single and multi lattices with inertia (warpcrack/models/inertial.py)."""

    mass: float = 0.0  # bead mass m; 0: overdamped (the paper's models); > 0: inertia number I = m E / (eta^2 d)
    # mass > 0: the RK4 step as a fraction of its stability limit over the lattice's modes (and at most
    # 1 / steps_per_advance of the time between two tip advances); V converged to 2e-5 (docs/NUMERICS.md)
    inertial_dt_safety: float = 0.35


@dataclass
class MultiModelConfig(InertialConfig, MaterialConfig):
    """The multi-relaxation model (``conf/model/multi.yaml``) and its integrators."""

    name: str = "multi"
    dt_safety: float = 0.35  # RK4 step as a fraction of its stability limit 2.785 / (8 E / eta)
    steps_per_advance: float = 8.0  # RK4: at least this many steps between two tip advances
    # step only the columns where the tip's disturbance exceeds this fraction (warpcrack/window/);
    # None steps every column (brute force)
    far_field_tolerance: Optional[float] = 1e-2
    # the window's integrator: "chebyshev" exponential steps between breaks (warpcrack/window/chebyshev.py),
    # "rk4", or "auto": the faster on the device (warpcrack.window.window_integrator_for)
    window_integrator: str = "auto"
    series_tolerance: float = 1e-6  # chebyshev: the dropped tail of each step's series (relative)


@dataclass
class SingleModelConfig(InertialConfig, MaterialConfig):
    """The single-relaxation (Kelvin-Voigt) model (``conf/model/single.yaml``) and its integrators."""

    name: str = "single"
    dt_safety: float = 0.1  # integrator=general: RK4 step as a fraction of its stability limit
    steps_per_advance: float = 8.0  # integrator=general: at least this many steps between two tip advances
    search_step: float = 1.0  # exact step length in units of tau = eta / E (results do not depend on it)
    equilibrium_tolerance: float = 1e-10  # local equilibrium re-solve, largest change left at the window edge
    equilibrium_update: str = "low_rank"  # "low_rank" factored window | "local" window re-solve | "full" (baseline)
    integrator: str = "exact"  # "exact" (uniform moduli), or "general" RK4 (heterogeneous moduli; uses dt_safety)


@dataclass
class ZenerModelConfig(MaterialConfig):
    """The Zener (standard-linear-solid) lattice (``conf/model/zener.yaml``): ``E`` is the rubbery modulus E0."""

    name: str = "zener"
    modulus_ratio: float = 100.0  # lambda = E_inf / E0 > 1 (glassy over rubbery); E1 = (lambda - 1) E0
    search_step: float = 1.0  # exact step length in units of tau_c (results do not depend on it)
    equilibrium_tolerance: float = 1e-10  # local re-solves (phi and the glassy answer), change left at the edge
    equilibrium_update: str = "low_rank"  # phi: "low_rank" factored window | "local" window re-solve | "full"


BREAK_SCOPES = ("all", "crack_layer")
WINDOW_INTEGRATORS = ("auto", "chebyshev", "rk4")
EQUILIBRIUM_UPDATES = ("low_rank", "local", "full")
SINGLE_INTEGRATORS = ("exact", "general")
# m E / (eta^2 d) of a bead mass (warpcrack/models/inertial.py); the lower end: see check_inertia
INERTIA_RANGE = (1e-4, 1e4)


# -- checks: the keys of each schema (the material keys: warpcrack.config._check_model) ----------------------------

def _check_rk4(m) -> None:
    """The RK4 step's keys (the multi model, the single model's general integrator)."""
    # below 1e-3 a step is a thousandth of the stability limit: float32 rounds its updates away
    # long before, and the run only grows (the convergence tests stop at 0.0025)
    need(finite(m.dt_safety) and 1e-3 <= m.dt_safety <= 1, "model.dt_safety", m.dt_safety, "1e-3 <= dt_safety <= 1")
    need(finite(m.steps_per_advance) and 0 <= m.steps_per_advance <= 1e4, "model.steps_per_advance",
         m.steps_per_advance, "0 <= steps <= 1e4 (0: the step is capped by stability only)")


def _check_search_step(m, unit: str) -> None:
    need(finite(m.search_step) and 1e-3 <= m.search_step <= 10, "model.search_step", m.search_step,
         f"1e-3 <= step <= 10 (units of {unit})")


def _check_equilibrium(m) -> None:
    """The exact steppers' equilibrium updates (the single model, the Zener lattice)."""
    need(m.equilibrium_update in EQUILIBRIUM_UPDATES, "model.equilibrium_update", m.equilibrium_update,
         " | ".join(EQUILIBRIUM_UPDATES))
    need(finite(m.equilibrium_tolerance) and 0 < m.equilibrium_tolerance < 1e-3, "model.equilibrium_tolerance",
         m.equilibrium_tolerance, "0 < tolerance < 1e-3")


def _check_mass(m) -> None:
    """A bead mass: 0 (overdamped), or an inertia number I = m E / (eta^2 d) in INERTIA_RANGE (d: checked with the
    lattice, :func:`check_inertia`)."""
    need(finite(m.mass) and m.mass >= 0, "model.mass", m.mass, "0 (overdamped) or m > 0 (a bead mass)")
    need(finite(m.inertial_dt_safety) and 1e-3 <= m.inertial_dt_safety <= 1, "model.inertial_dt_safety",
         m.inertial_dt_safety, "1e-3 <= dt_safety <= 1")


# where a model with a mass puts eta d: on every spring (Kelvin-Voigt, the single model) or every bead (multi)
DAMPING_OF_MODEL = {"single": "spring", "multi": "bead"}


def inertia_number(mass: float, E: float, eta: float, spacing: float) -> float:
    """I = m k / (eta d)^2 = m E / (eta^2 d) of a bead mass m (dimensionless)."""
    return mass * E / (eta * eta * spacing)


def check_inertia(m, spacing: float) -> None:
    """The inertia number of ``model.mass`` on a lattice of spacing ``spacing`` (after both nodes' own checks)."""
    if m.mass == 0:
        return
    lo, hi = INERTIA_RANGE
    number = inertia_number(m.mass, m.E, m.eta, spacing)
    need(lo <= number <= hi, "model.mass", m.mass,
         f"0, or an inertia number m E / (eta^2 d) in [{lo:g}, {hi:g}] (now {number:.3g}; below {lo:g} the steps grow "
         f"as 1 / I while V departs from the overdamped model's linearly in I, by 3e-4 to 1.5e-3 at I = {lo:g} "
         f"(measured at eps = 0.3, N = 6): use mass = 0; "
         f"above {hi:g} a wave rings for over 100 periods and no run settles), i.e. "
         f"{lo * m.eta ** 2 * spacing / m.E:.4g} <= m <= {hi * m.eta ** 2 * spacing / m.E:.4g}")


def _check_multi(m) -> None:
    _check_mass(m)
    _check_rk4(m)
    need(m.window_integrator in WINDOW_INTEGRATORS, "model.window_integrator", m.window_integrator,
         " | ".join(WINDOW_INTEGRATORS))
    need(finite(m.series_tolerance) and 1e-12 <= m.series_tolerance <= 1e-3, "model.series_tolerance",
         m.series_tolerance, "1e-12 <= tolerance <= 1e-3")
    if m.far_field_tolerance is not None:
        need(finite(m.far_field_tolerance) and 0 < m.far_field_tolerance <= 0.1, "model.far_field_tolerance",
             m.far_field_tolerance, "0 < tolerance <= 0.1, or null (step every column)")


def _check_single(m) -> None:
    _check_mass(m)
    _check_rk4(m)
    _check_search_step(m, "tau = eta/E")
    need(m.integrator in SINGLE_INTEGRATORS, "model.integrator", m.integrator, " | ".join(SINGLE_INTEGRATORS))
    _check_equilibrium(m)


def _check_zener(m) -> None:
    # the Zener lattice is stepped exactly only: no RK4 step to set
    _check_search_step(m, "tau_c")
    _check_equilibrium(m)
    # above 1e8 the arm's time eta / E1 is below 1e-8 tau: the glassy answer (1 / lambda of a break's
    # tension) falls under float32 resolution of u, and model=single is the same lattice
    need(finite(m.modulus_ratio) and 1.0 + 1e-6 <= m.modulus_ratio <= 1e8, "model.modulus_ratio",
         m.modulus_ratio, "1 + 1e-6 <= E_inf / E0 <= 1e8 (at 1 there is no arm; beyond 1e8 use model=single, "
         "its Kelvin-Voigt limit)")


def _any_tip(m, task: str) -> None:
    """A model that steps any vitrified tip: nothing to check."""


def _general_integrator_tip(m, task: str) -> None:
    # (task = jump runs each model with its own integrator: checked on those runs' configs)
    if task != "jump" and m.mass == 0:  # with a mass the inertial RK4 steps any tip
        need(m.integrator == "general", "model.integrator", m.integrator,
             "general with vitrification.enabled (the exact propagator needs uniform moduli)")


def _no_imposed_tip(m, task: str) -> None:
    need(False, "vitrification", "tip_column", "none with model=zener (its tip vitrifies by itself: the Maxwell arms "
         "freeze under a fast crack)")


# -- crosscheck: each model's exact path and its beads' speed bound (warpcrack.crosscheck) ------------------------

def _multi_exact(m, step_divisor: float) -> list:
    if m.mass > 0:  # every column already: the finer step is the exact path
        return [f"model.inertial_dt_safety={m.inertial_dt_safety / step_divisor!r}"]
    return ["model.far_field_tolerance=null", f"model.dt_safety={m.dt_safety / step_divisor!r}"]


def _single_exact(m, step_divisor: float) -> list:
    step = [f"model.dt_safety={m.dt_safety / step_divisor!r}"] if m.integrator == "general" else []
    if m.mass > 0:
        step = [f"model.inertial_dt_safety={m.inertial_dt_safety / step_divisor!r}"]
    return ["model.equilibrium_update=full", *step]


def _zener_exact(m, step_divisor: float) -> list:
    # full: phi and every glassy answer solved on the whole lattice, every column stepped
    return ["model.equilibrium_update=full"]


def _multi_bead_speed(m, spacing: float, ratio: float, pull: float, top: float) -> float:
    # (E/eta) times the sum of a bead's springs' stretches, each below eps_c d where every spring breaks
    stretch = min(top, m["strain_critical"] * spacing) if m["break_scope"] == "all" else top
    return max(pull, m["E"] / m["eta"] * (2.0 * ratio + 2.0) * stretch)


def _single_bead_speed(m, spacing: float, ratio: float, pull: float, top: float) -> float:
    return pull + m["E"] / m["eta"] * ratio * top  # relaxing towards the moving equilibrium at E_G / eta at most


def _zener_bead_speed(m, spacing: float, ratio: float, pull: float, top: float) -> float:
    lam = float(m["modulus_ratio"])
    rate = m["E"] / m["eta"] * (lam - 1.0) / lam  # 1 / tau_c; the glassy jumps are instants on both paths
    return pull + rate * ratio * top


# -- the entries ------------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class ModelClass:
    """A model class, named by its module under ``warpcrack.models`` (imported when built)."""

    path: str  # "module:Class", e.g. "multi:MultiRelaxationModel"
    refuses_tip: str = ""  # why it cannot take a vitrified tip ("": its from_config takes one)

    def load(self) -> type:
        module, _, name = self.path.partition(":")
        return getattr(importlib.import_module(f".models.{module}", __package__), name)

    def build(self, cfg, vitrification, **lattice):
        """The model of node ``cfg``; ``lattice``: the lattice keys its class takes besides (``spacing``)."""
        if self.refuses_tip:
            if vitrification is not None:  # config.validate says this in one line before any compute
                raise ValueError(self.refuses_tip)
            return self.load().from_config(cfg, **lattice)
        return self.load().from_config(cfg, vitrification, **lattice)


@dataclass(frozen=True)
class ModelEntry:
    """One model, in one place: what a ``model`` node with ``name`` is, how it is checked and built, and what
    the tasks ask of it."""

    name: str  # model.name and the conf/model file's name
    schema: type  # its keys and their defaults (the classes' defaults too: tests/test_layering.py)
    check: Callable[[Any], None]  # the schema's own keys: raises ConfigError, one line
    classes: Mapping[str, ModelClass]  # by the value of ``integrator_key`` ("" where the model has one class)
    speed_scale: SpeedScale  # U_crit of its dynamic tests: U_c,m or U_c
    check_tip: Callable[[Any, str], None]  # (model node, task) with vitrification.enabled
    exact_overrides: Callable[[Any, float], list]  # (model node, RK4 step divisor): its exact path's model keys
    # (stored model config, d, E_G / E, pull U, top displacement): the fastest a bead moves (length / time)
    bead_speed_bound: Callable[..., float]
    integrator_key: str = ""  # the model key that chooses among ``classes`` ("": one class)
    # the class of a node with model.mass > 0 (None: the model has no mass), whatever its integrator key
    inertial: Optional[ModelClass] = None
    tip_keys: Mapping[str, Any] = field(default_factory=dict)  # model keys an imposed vitrified tip needs
    # eta du/dt = sum over intact springs E_s (u_nb - u): a bead's speed is a function of the stored state
    # (friction on every bead; crosscheck bounds it bead by bead)
    rate_of_state: bool = False

    def model_class(self, cfg) -> ModelClass:
        if self.inertial is not None and cfg.mass > 0:
            return self.inertial
        choice = str(cfg[self.integrator_key]) if self.integrator_key else ""
        if choice not in self.classes:
            raise ValueError(f"unknown model.{self.integrator_key} {choice!r}")
        return self.classes[choice]

    def build(self, cfg, vitrification=None, spacing: float | None = None):
        """The model of a ``model`` node, with ``vitrification`` (a TipVitrification, or None), on a lattice of
        spacing d = ``spacing`` (length; an inertial model's k = E d and mass need it)."""
        cls = self.model_class(cfg)
        if cls is not self.inertial:
            return cls.build(cfg, vitrification)
        if spacing is None:
            raise ValueError("a model with model.mass > 0 is built with the lattice spacing (build_model's spacing)")
        return cls.build(cfg, vitrification, spacing=float(spacing))

    def critical_speed(self, E: float, eta: float, spacing: float, height: int) -> float:
        """U_crit (length / time) of its dynamic tests on a lattice of N = ``height``, spacing d."""
        return self.speed_scale.of(E, eta, spacing, height)


_INERTIAL = ModelClass("inertial:InertialLatticeModel")
_EXACT_ONLY = "model.integrator = exact needs uniform moduli; vitrification needs integrator = general"
_OWN_TIP = "model=zener makes its own glassy tip; vitrification applies to multi and single"

MODELS = {entry.name: entry for entry in (
    ModelEntry("multi", MultiModelConfig, _check_multi, {"": ModelClass("multi:MultiRelaxationModel")},
               SPEED_SCALES["U_over_Ucm"], _any_tip, _multi_exact, _multi_bead_speed, rate_of_state=True,
               inertial=_INERTIAL),
    ModelEntry("single", SingleModelConfig, _check_single,
               {"exact": ModelClass("single:SingleRelaxationModel", refuses_tip=_EXACT_ONLY),
                "general": ModelClass("single_general:GeneralSingleRelaxationModel")},
               SPEED_SCALES["U_over_Uc"], _general_integrator_tip, _single_exact, _single_bead_speed,
               integrator_key="integrator", tip_keys={"integrator": "general"}, inertial=_INERTIAL),
    ModelEntry("zener", ZenerModelConfig, _check_zener, {"": ModelClass("zener:ZenerModel", refuses_tip=_OWN_TIP)},
               SPEED_SCALES["U_over_Uc"], _no_imposed_tip, _zener_exact, _zener_bead_speed),
)}


def model_entry(name: str) -> ModelEntry:
    """The entry of model ``name`` (ValueError for a name that has none)."""
    if name not in MODELS:
        raise ValueError(f"unknown model.name {name!r}")
    return MODELS[name]


__all__ = ["BREAK_SCOPES", "DAMPING_OF_MODEL", "EQUILIBRIUM_UPDATES", "INERTIA_RANGE", "InertialConfig", "LOADINGS", "LoadConfig", "LoadingEntry", "MODELS",
           "MaterialConfig", "ModelClass", "ModelEntry", "MultiModelConfig", "SINGLE_INTEGRATORS", "SingleModelConfig",
           "WINDOW_INTEGRATORS", "ZenerModelConfig", "check_inertia", "inertia_number", "model_entry"]

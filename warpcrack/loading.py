"""Loading protocols: the initial displacement field and the motion of the top row.

A protocol is a swappable part with a small contract, used by the driver:

* ``replica_count``: number of lattice replicas it drives;
* ``initial_displacement(lattice)``: ``[R, rows, cols]`` float32, units of length;
* ``top_offset``, ``top_speed``: ``[R]`` float64; the top row sits at
  ``u_top(t) = top_offset + top_speed * t`` (length, length/time);
* ``stop_time(lattice, max_time)``: ``[R]`` float64, when each replica stops at the latest;
* ``replica_coords()``: per-replica parameters stored beside the results (name -> ``[R]``);
* ``subset(replicas)``: the same protocol for some of its replicas (a shard of a run).

The protocols a config chooses (``conf/load``) are the entries of :data:`LOADINGS`, one per protocol: its
class, how a ``load`` node builds it, the keys it reads, its checks (:func:`warpcrack.config.validate` calls
them) and what the tasks, plots and stores ask of it (``pulled``, ``coordinate``). A new protocol is its class
and its entry here, its ``conf/load`` file and its test. The creep test is built by the rheology code only
(:mod:`warpcrack.rheology`), never from a config: it has no entry.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Callable, List

import numpy as np
from omegaconf import MISSING

from .analysis import break_band, velocity_scale
from .lattice import Lattice
from .ranges import MAX_TIME_IN_TAU, finite, need


@dataclass
class LoadConfig:
    """The schema of every ``conf/load`` file: the protocol and the keys of each (one replica per entry of
    its ``replicas_key`` list, :class:`LoadingEntry`)."""

    protocol: str = MISSING  # a name of LOADINGS: "static" (fixed grip) | "dynamic" (top pulled at speed U)
    strain: List[float] = field(default_factory=lambda: [0.2])  # static: applied global strain per replica
    U: List[float] = field(default_factory=lambda: [0.001])  # dynamic: pulling speed per replica (length per time)
    strain_cap: float = 0.4  # dynamic: a replica stops once the global strain U t / L reaches this


@dataclass(frozen=True)
class StaticLoading:
    """Fixed grip: homogeneous strain ``u = strain * y``, top row held at ``strain * L``."""

    strain: np.ndarray  # [R] applied global strain, dimensionless

    name = "static"
    top_free = False  # the top row is driven

    @property
    def replica_count(self) -> int:
        return int(self.strain.shape[0])

    def initial_displacement(self, lattice: Lattice) -> np.ndarray:
        u = self.strain[:, None, None] * lattice.bead_heights()[None, :, None]
        return np.broadcast_to(u, (self.replica_count, lattice.row_count, lattice.column_count)).astype(np.float32)

    def top_load(self, lattice: Lattice) -> np.ndarray:
        return np.zeros(self.replica_count, dtype=np.float64)

    def top_offset(self, lattice: Lattice) -> np.ndarray:
        return self.strain.astype(np.float64) * lattice.sample_height

    def top_speed(self, lattice: Lattice) -> np.ndarray:
        return np.zeros(self.replica_count, dtype=np.float64)

    def stop_time(self, lattice: Lattice, max_time: float) -> np.ndarray:
        return np.full(self.replica_count, float(max_time))

    def replica_coords(self) -> dict:
        return {"strain": self.strain.astype(np.float64)}

    def subset(self, replicas: np.ndarray) -> "StaticLoading":
        """The same test of the replicas ``replicas`` [k] (indices) only (a shard's)."""
        return StaticLoading(self.strain[replicas])


@dataclass(frozen=True)
class DynamicLoading:
    """Constant-speed stretching: unstretched start, top row moving up at ``speed``.

    The global strain grows as ``eps(t) = U t / L``; a replica stops at the latest when it
    reaches ``strain_cap`` (or ``run.max_time``).
    """

    speed: np.ndarray  # [R] pulling speed U, length / time
    strain_cap: float  # stop once the global strain reaches this

    name = "dynamic"
    top_free = False  # the top row is driven

    @property
    def replica_count(self) -> int:
        return int(self.speed.shape[0])

    def initial_displacement(self, lattice: Lattice) -> np.ndarray:
        return np.zeros((self.replica_count, lattice.row_count, lattice.column_count), dtype=np.float32)

    def top_load(self, lattice: Lattice) -> np.ndarray:
        return np.zeros(self.replica_count, dtype=np.float64)

    def top_offset(self, lattice: Lattice) -> np.ndarray:
        return np.zeros(self.replica_count, dtype=np.float64)

    def top_speed(self, lattice: Lattice) -> np.ndarray:
        return self.speed.astype(np.float64)

    def stop_time(self, lattice: Lattice, max_time: float) -> np.ndarray:
        return np.minimum(self.strain_cap * lattice.sample_height / self.speed, float(max_time))

    def replica_coords(self) -> dict:
        return {"speed": self.speed.astype(np.float64)}

    def subset(self, replicas: np.ndarray) -> "DynamicLoading":
        """The same test of the replicas ``replicas`` [k] (indices) only (a shard's)."""
        return DynamicLoading(self.speed[replicas], self.strain_cap)


@dataclass(frozen=True)
class CreepLoading:
    """Creep test (paper Appendix B): a force sigma_0 d^2 on every top bead from t = 0, top row free.

    Every column then behaves alike and the shear springs stay unstrained: the lattice is
    the one-dimensional creep chain. The compliance is ``D(t) = u_top(t) / (L sigma_0)``.
    """

    stress: np.ndarray  # [R] applied stress sigma_0 (force / area; k = E d)
    modulus: float  # E, to express the force per bead in units of k (a length)
    duration: float  # time of the test

    name = "creep"
    top_free = True

    @property
    def replica_count(self) -> int:
        return int(self.stress.shape[0])

    def initial_displacement(self, lattice: Lattice) -> np.ndarray:
        return np.zeros((self.replica_count, lattice.row_count, lattice.column_count), dtype=np.float32)

    def top_load(self, lattice: Lattice) -> np.ndarray:
        """[R] force on each top bead over k: sigma_0 d^2 / (E d), a length."""
        return self.stress.astype(np.float64) * lattice.spacing / self.modulus

    def top_offset(self, lattice: Lattice) -> np.ndarray:
        return np.zeros(self.replica_count, dtype=np.float64)

    def top_speed(self, lattice: Lattice) -> np.ndarray:
        return np.zeros(self.replica_count, dtype=np.float64)

    def stop_time(self, lattice: Lattice, max_time: float) -> np.ndarray:
        return np.full(self.replica_count, min(float(max_time), self.duration))

    def replica_coords(self) -> dict:
        return {"stress": self.stress.astype(np.float64)}


@dataclass(frozen=True)
class Drive:
    """What a loading does to R replicas of one lattice, evaluated once (:meth:`of`): the one
    record the driver and the steppers read."""

    name: str  # the protocol: static, dynamic or creep
    replica_count: int
    top_offset: np.ndarray  # [R] float64, length: u_top(0)
    top_speed: np.ndarray  # [R] float64, length / time: u_top(t) = top_offset + top_speed t
    top_load: np.ndarray  # [R] float64, force on each top bead over k (length); zero unless top_free
    stop_time: np.ndarray  # [R] float64, time: a replica stops at the latest here
    top_free: bool  # the top row is free and loaded (creep), not driven

    @classmethod
    def of(cls, loading, lattice: Lattice, max_time: float) -> "Drive":
        return cls(loading.name, loading.replica_count, np.asarray(loading.top_offset(lattice), np.float64),
                   np.asarray(loading.top_speed(lattice), np.float64),
                   np.asarray(loading.top_load(lattice), np.float64),
                   np.asarray(loading.stop_time(lattice, max_time), np.float64), bool(loading.top_free))

    def top_displacement(self, time: np.ndarray) -> np.ndarray:
        """[R] float64 (length): u_top at ``time`` [R] of a driven top row."""
        return self.top_offset + self.top_speed * time


def static_strain_ceiling(strain, lat, m):
    """The largest static strain a run resolves: eps_c less twice the break band that a strain of
    this size has (closer, every spring of the bulk is at its breaking strain in float32).
    ``strain``: a number or an array of them (the ceiling of each); ``lat``, ``m``: the lattice and
    model nodes (height, spacing; strain_critical)."""
    scale = np.maximum(np.asarray(strain, dtype=np.float64) * lat.height, m.strain_critical) * lat.spacing
    ceiling = m.strain_critical - 2 * break_band(scale, lat.spacing)
    return float(ceiling) if np.ndim(ceiling) == 0 else ceiling


def _check_static(load, lat, m) -> None:
    strains = list(load.strain)
    need(len(strains) >= 1, "load.strain", strains, "a non-empty list")
    ok = [finite(s) and 0 <= s for s in strains]
    # at eps_c every spring of the bulk is at its breaking strain: no crack test, the sample fails at
    # once; in float32 that holds within the break band of eps_c (twice it, for margin)
    ceiling = static_strain_ceiling([s if good else 0.0 for s, good in zip(strains, ok)], lat, m)
    for k in (k for k, (s, good) in enumerate(zip(strains, ok)) if not (good and s < ceiling[k])):
        need(False, f"load.strain[{k}]", strains[k],
             f"0 <= eps < model.strain_critical - 2 x the float32 break band = {ceiling[k]:.9g}")


def _check_dynamic(load, lat, m) -> None:
    tau = m.eta / m.E
    speeds = list(load.U)
    need(len(speeds) >= 1, "load.U", speeds, "a non-empty list")
    u_c = velocity_scale(m.E, m.eta, lat.spacing)
    lo, hi = 1e-12 * u_c, 1e4 * u_c
    for k in (k for k, u in enumerate(speeds) if not (finite(u) and lo <= u <= hi)):
        need(False, f"load.U[{k}]", speeds[k], f"1e-12 U_c <= U <= 1e4 U_c (U_c = E d / eta = {u_c:g})")
    need(finite(load.strain_cap) and 0 < load.strain_cap <= 10 * m.strain_critical, "load.strain_cap",
         load.strain_cap, f"0 < cap <= 10 eps_c = {10 * m.strain_critical:g}")
    pull_duration = load.strain_cap * lat.height * lat.spacing / min(speeds)  # strain_cap L / U
    need(pull_duration <= MAX_TIME_IN_TAU * tau, "load.U", speeds,
         f"a test that ends within {MAX_TIME_IN_TAU:g} tau (strain_cap L / U)")


@dataclass(frozen=True)
class LoadingEntry:
    """One loading protocol, in one place: what a ``load`` node with ``protocol = name`` is and does."""

    name: str  # load.protocol, the conf/load file's name and the store's ``protocol`` attribute
    loading_class: type  # the protocol's class (its contract: this module's docstring)
    build: Callable[[Any], Any]  # a load node -> the loading
    keys: tuple  # the LoadConfig keys besides ``protocol`` that it reads (conf/load/<name>.yaml sets them)
    replicas_key: str  # the load key whose list has one entry per replica
    coordinate: str  # the store's per-replica coordinate (the loading's replica_coords)
    # the top row moves at a constant speed: the dynamic test's analysis (eps_min, eps_max, V(eps), c2 against the
    # model's speed scale); otherwise a fixed grip, whose analysis is one V per replica
    pulled: bool
    check: Callable[[Any, Any, Any], None]  # (load, lattice, model nodes): raises ConfigError, one line


LOADINGS = {entry.name: entry for entry in (
    LoadingEntry("static", StaticLoading, lambda cfg: StaticLoading(np.asarray(list(cfg.strain), dtype=np.float64)),
                 keys=("strain",), replicas_key="strain", coordinate="strain", pulled=False, check=_check_static),
    LoadingEntry("dynamic", DynamicLoading,
                 lambda cfg: DynamicLoading(np.asarray(list(cfg.U), dtype=np.float64), float(cfg.strain_cap)),
                 keys=("U", "strain_cap"), replicas_key="U", coordinate="speed", pulled=True, check=_check_dynamic),
)}


def build_loading(cfg):
    """The loading of a ``load`` node (conf/load), by its entry in :data:`LOADINGS`."""
    if cfg.protocol not in LOADINGS:
        raise ValueError(f"unknown load.protocol {cfg.protocol!r}")
    return LOADINGS[cfg.protocol].build(cfg)

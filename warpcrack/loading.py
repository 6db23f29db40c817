"""Loading protocols: the initial displacement field and the motion of the top row.

A protocol is a swappable part with a small contract, used by the driver:

* ``replica_count``: number of lattice replicas it drives;
* ``initial_displacement(lattice)``: ``[R, rows, cols]`` float32, units of length;
* ``top_offset``, ``top_speed``: ``[R]`` float64; the top row sits at
  ``u_top(t) = top_offset + top_speed * t`` (length, length/time);
* ``stop_time(lattice, max_time)``: ``[R]`` float64, when each replica stops at the latest;
* ``replica_coords()``: per-replica parameters stored beside the results (name -> ``[R]``);
* ``subset(replicas)``: the same protocol for some of its replicas (a shard of a run).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .lattice import Lattice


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


def build_loading(cfg):
    if cfg.protocol == "static":
        return StaticLoading(np.asarray(list(cfg.strain), dtype=np.float64))
    if cfg.protocol == "dynamic":
        return DynamicLoading(np.asarray(list(cfg.U), dtype=np.float64), float(cfg.strain_cap))
    raise ValueError(f"unknown load.protocol {cfg.protocol!r}")

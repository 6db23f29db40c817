"""The State of a batch of replicas, what a writer sees at a host read, and outcomes.

One :class:`State` owns every evolving array of a run: the lattice fields and the driver's
per-replica arrays, and one :class:`Part` each for the model's internals (``state.model``), the
window near the tip (``state.window``), the vitrified zone (``state.vitrification``) and the
driver's loop counters (``state.loop``). Models and steppers are parameters and launches: they
keep no array of their own, so a checkpoint is the State's checkpointed fields and nothing else
(:meth:`State.checkpoint`), and any replicas of it can be taken out (``replicas=``).

Shared by the driver (:mod:`warpcrack.simulation`), the models' steppers and the writers; it
holds data and the helpers that read it, never a step.
"""

from __future__ import annotations

from dataclasses import dataclass, field, fields
from enum import IntEnum
from typing import ClassVar, Protocol

import numpy as np
import warp as wp

from . import breaking


class StopReason(IntEnum):
    """Why a replica stopped. The kernels write the codes they detect (``breaking.STOP_*``) at
    the instant it happens; arrest is the host's rule."""

    RUNNING = 0
    REACHED_EDGE = 1  # the crack reached the stop column near the right edge
    ARRESTED = 2  # quiet, and the equilibrium of the present crack breaks nothing more
    TIME_LIMIT = 3  # run.max_time reached, or (dynamic) the strain cap
    BULK_FAILURE = 4  # a spring broke more than a lattice height from the crack tip (breaking.is_detached)
    STEADY = 5  # the crack ran steadily for run.steady_heights lattice heights: it propagates (decided early)


assert (StopReason.REACHED_EDGE, StopReason.TIME_LIMIT, StopReason.BULK_FAILURE) == \
    (breaking.STOP_REACHED_EDGE, breaking.STOP_TIME_LIMIT, breaking.STOP_BULK_FAILURE)


class NumericalInstabilityError(RuntimeError):
    """The integration produced non-finite or out-of-bound displacements."""


class EventLogOverflowError(RuntimeError):
    """More springs broke between two host reads than the event log holds (message: one line)."""




class Part:
    """The arrays one component keeps in a :class:`State` (a dataclass of device or host arrays).

    ``CHECKPOINT`` names the fields a resume needs, each [R, ...] with the replica first;
    ``BUFFERED`` those of them that are [B, R, ...] buffers selected by ``state.parity`` like the
    displacement (the accepted buffer is checkpointed; a restore fills every buffer); the other
    fields are scratch or derived, made anew by the owner. Checkpoint keys are
    ``f"{PREFIX}_{name}"``. A part whose checkpoint is not its fields as they are (the single
    model's factored windows) overrides :meth:`checkpoint` and :meth:`restore`."""

    PREFIX: ClassVar[str] = ""
    CHECKPOINT: ClassVar[tuple[str, ...]] = ()
    BUFFERED: ClassVar[tuple[str, ...]] = ()
    SHARED: ClassVar[tuple[str, ...]] = ()  # checkpointed fields that are not per replica (kept whole by a slice)

    def checkpoint(self, state: "State") -> dict:
        """name -> numpy copy of every checkpointed field, its replica axis first."""
        out = {}
        for name in self.CHECKPOINT:
            value = getattr(self, name)
            value = value.numpy() if isinstance(value, wp.array) else np.asarray(value)
            if name in self.BUFFERED:
                value = value[state.parity.numpy(), np.arange(state.replica_count)]
            out[name] = value.copy()
        return out

    def restore(self, state: "State", arrays: dict) -> None:
        """The checkpointed fields from :meth:`checkpoint` output (a buffered one into every buffer)."""
        for name in self.CHECKPOINT:
            value = np.asarray(arrays[name])
            target = getattr(self, name)
            if name in self.BUFFERED:
                value = np.stack([value] * target.shape[0])
            if isinstance(target, wp.array):  # its dtype, without a copy of the device array to read it
                target.assign(value.astype(wp.dtype_to_numpy(target.dtype), copy=False))
            else:
                setattr(self, name, np.array(value, dtype=np.asarray(target).dtype))

    def replica_slice(self, arrays: dict, replicas: np.ndarray) -> dict:
        """The checkpoint ``arrays`` of :meth:`checkpoint` for the replicas ``replicas`` [k] only."""
        return {k: (v if k in self.SHARED else v[replicas]) for k, v in arrays.items()}

    def device_bytes(self) -> int:
        """Device bytes of its arrays (a diagnostic: scripts/bench.py)."""
        seen, total = set(), 0
        for f in fields(self):
            value = getattr(self, f.name)
            if isinstance(value, wp.array) and value.ptr not in seen:
                seen.add(value.ptr)
                total += value.capacity
        return total


@dataclass
class LoopCounters(Part):
    """The driver's host-side loop state, per replica [R] (and the iterations run, [1])."""

    status: np.ndarray  # [R] int32, StopReason after the host's stop rules
    last_break: np.ndarray  # [R] float64 (time), the last break per replica
    last_arrest_check: np.ndarray  # [R] float64 (time), the last arrest check (-inf: none)
    bulk_failure_time: np.ndarray  # [R] float64 (time), the first detached break (NaN: none)
    next_steady_check: np.ndarray  # [R] float64 (columns), the crack length the steady rule next looks at
    iterations: np.ndarray  # [1] int64, integrator iterations run so far

    PREFIX = "loop"
    CHECKPOINT = ("status", "last_break", "last_arrest_check", "bulk_failure_time", "next_steady_check",
                  "iterations")
    SHARED = ("iterations",)

    @classmethod
    def start(cls, replicas: int, first_steady_check: float) -> "LoopCounters":
        return cls(np.zeros(replicas, np.int32), np.zeros(replicas), np.full(replicas, -np.inf),
                   np.full(replicas, np.nan), np.full(replicas, first_steady_check), np.zeros(1, np.int64))


@dataclass
class State:
    """Every evolving array of R replicas (rows = N + 1, cols = W + 1): the driver's device arrays
    below, and the parts of the model, the window, the vitrified zone and the loop."""

    device: str
    # [B, R, rows, cols] float32, length: B = 2 buffers, accepted and trial selected by parity (every-column
    # stepping), or B = 1, the accepted state (window stepping keeps its trial in its own scratch)
    displacement: wp.array
    parity: wp.array  # [R] int32: which displacement buffer holds the accepted state
    bonds: wp.array  # [R, rows, cols] uint8 bond bits (breaking.BOND_UP | BOND_RIGHT)
    active: wp.array  # [R] int32, 1 while the replica integrates
    time: wp.array  # [R] float64, time of the accepted state
    step: wp.array  # [R] float64, size of the step being attempted
    top_offset: wp.array  # [R] float64, length
    top_speed: wp.array  # [R] float64, length / time
    top_load: wp.array  # [R] float64, force on each top bead over k (length), when the top row is free
    stop_time: wp.array  # [R] float64, time limit of each replica
    landing_time: wp.array  # [R] float64, a time a step must end on (a scheduled model change; inf: none)
    crossing: wp.array  # [R] float32, earliest crossing fraction in the trial step (>= 1: none)
    accepted: wp.array  # [R] int32, 1 where the last trial was accepted
    blowup: wp.array  # [R] int32, 1 once a non-finite or unbounded value appeared
    tip: wp.array  # [R] int32, crack length (first intact crack-layer spring), kept by every-column stepping
    stop_reason: wp.array  # [R] int32, why the kernels stopped the replica (StopReason; 0 running)
    advance: wp.array  # [R, 2] float64 (time): the last tip advance (-1: none) and the interval before it
    event_count: wp.array  # [1] int32, events logged since the last host read
    event_replica: wp.array  # [capacity] int32
    event_row: wp.array  # [capacity] int32
    event_column: wp.array  # [capacity] int32
    event_kind: wp.array  # [capacity] int32, 0 vertical, 1 horizontal
    event_span: wp.array  # [capacity] int32, columns the event stands for (breaking.EventLog)
    event_time: wp.array  # [capacity] float64
    nominal_step: float = 0.0  # the step the model asked for (time)
    strain_tolerance: float = 0.0  # band of the break test, from float32 rounding (dimensionless)
    top_free: int = 0  # 1: the top row is free and loaded (creep test), not driven
    loop: LoopCounters | None = None  # the driver's (warpcrack.simulation)
    model: Part | None = None  # the model's internals (warpcrack.models), bound by its stepper
    window: Part | None = None  # the window near the tip (warpcrack.window), when it steps the model
    vitrification: Part | None = None  # the vitrified zone (warpcrack.vitrification)

    # the driver's arrays a resume needs (state_{name}), besides the accepted displacement
    CHECKPOINT: ClassVar[tuple[str, ...]] = ("parity", "bonds", "active", "time", "step", "tip", "stop_reason",
                                             "advance")

    def parts(self) -> list[Part]:
        """The parts that are set, in restore order (the model's last: it may derive from the others)."""
        return [p for p in (self.loop, self.vitrification, self.window, self.model) if p is not None]

    def checkpoint(self, replicas: np.ndarray | None = None) -> dict:
        """Host copies of every checkpointed field (name -> numpy array), of the replicas ``replicas``
        [k] only if given: the driver's arrays (``state_``) and each part's (its ``PREFIX``)."""
        out = {f"state_{k}": getattr(self, k).numpy().copy() for k in self.CHECKPOINT}
        out["state_accepted_displacement"] = self.accepted_buffer()
        if replicas is not None:
            out = {k: v[replicas] for k, v in out.items()}
        for part in self.parts():
            arrays = part.checkpoint(self)
            if replicas is not None:
                arrays = part.replica_slice(arrays, np.asarray(replicas))
            out.update({f"{part.PREFIX}_{k}": v for k, v in arrays.items()})
        return out

    def restore(self, ckpt: dict) -> None:
        """Continue from :meth:`checkpoint` output (of all replicas of a State of the same shape)."""
        for k in self.CHECKPOINT:
            getattr(self, k).assign(ckpt[f"state_{k}"])
        disp = self.displacement.numpy()
        for buffer in range(disp.shape[0]):  # both buffers (every column) or the single one (window)
            disp[buffer] = ckpt["state_accepted_displacement"]
        self.displacement.assign(disp)
        for part in self.parts():
            prefix = f"{part.PREFIX}_"
            part.restore(self, {k[len(prefix):]: v for k, v in ckpt.items() if k.startswith(prefix)})

    def device_bytes(self) -> int:
        """Device bytes of the parts' arrays (the driver's own are counted by the caller)."""
        return sum(p.device_bytes() for p in self.parts())

    @property
    def replica_count(self) -> int:
        return self.time.shape[0]

    @property
    def events(self) -> "breaking.EventLog":
        """The six event arrays as the one struct the kernels take."""
        log = breaking.EventLog()
        log.count, log.replica, log.row = self.event_count, self.event_replica, self.event_row
        log.column, log.kind, log.span, log.time = self.event_column, self.event_kind, self.event_span, \
            self.event_time
        return log


    def read_events(self, start: int, stop: int) -> dict:
        """Events ``start..stop`` of the device buffer, one per broken spring (a span is expanded
        into its columns); dict of [n] arrays."""
        if stop > self.event_time.shape[0]:
            raise EventLogOverflowError(f"{stop} spring breaks between two host reads overflowed the event buffer "
                               f"({self.event_time.shape[0]}); lower run.sync_steps")
        span = self.event_span[start:stop].numpy()
        expand = lambda a: np.repeat(a[start:stop].numpy(), span)  # noqa: E731
        first = np.repeat(np.cumsum(span) - span, span)  # where each expanded run starts
        return {
            "replica": expand(self.event_replica),
            "row": expand(self.event_row),
            "column": (expand(self.event_column) + np.arange(first.size) - first).astype(np.int32),
            "kind": expand(self.event_kind),
            "time": expand(self.event_time),
        }

    def accepted_buffer(self) -> np.ndarray:
        """[R, rows, cols] float32 (length): the buffer holding each replica's accepted state, as
        stored (the far field of window stepping not filled in)."""
        disp, par = self.displacement.numpy(), self.parity.numpy()
        return disp[par, np.arange(self.replica_count)]  # a copy: advanced indexing


@dataclass
class Snapshot:
    """What a writer sees at a host read; numpy copies, never device views."""

    time: np.ndarray  # [R] float64
    crack_length: np.ndarray  # [R] int32
    running: np.ndarray  # [R] bool, running before this read's stop rules
    events: dict  # name -> [n] arrays: replica, row, column, kind, time (sorted)
    top_displacement: np.ndarray | None = None  # [R] float64 mean u of the top row (free-top runs only), length


@dataclass
class ReplicaOutcome:
    stop_reason: np.ndarray  # [R] int32 (StopReason)
    final_time: np.ndarray  # [R] float64
    final_crack_length: np.ndarray  # [R] int32
    final_displacement: np.ndarray  # [R, rows, cols] float32
    final_bonds: np.ndarray  # [R, rows, cols] uint8
    bulk_failure_time: np.ndarray = None  # [R] float64, the first break detached from the tip (NaN: none)
    events: dict = field(default_factory=dict)  # all events of the run, sorted by (replica, time)
    wall_seconds: float = 0.0
    iterations: int = 0


EVENT_DTYPES = {"replica": np.int32, "row": np.int32, "column": np.int32, "kind": np.int32, "time": np.float64}


def joined_reads(reads: list[dict]) -> dict:
    """The events of successive host reads (each :func:`sorted_events`) as one log in the same order, by
    replica, then time, row, column and kind: a stable sort by replica is enough, since a replica's events
    of a later read come later in time (O(n), where a sort by five keys costs seconds at R = 4096)."""
    events = {k: np.concatenate([e[k] for e in reads]) for k in reads[0]}
    order = np.argsort(events["replica"], kind="stable")
    return {k: v[order] for k, v in events.items()}


def sorted_events(events: dict) -> dict:
    """Events (dict of [n] arrays) in a deterministic order: replica, time, row, column, kind (the spring:
    row, column and kind folded into one int64 key, in the same order, so that three keys are sorted)."""
    column, kind = events["column"].astype(np.int64), events["kind"].astype(np.int64)
    width = int(column.max(initial=0)) + 1
    spring = (events["row"].astype(np.int64) * width + column) * 2 + kind  # kind is 0 or 1
    order = np.argsort(spring, kind="stable")  # stable passes from the last key to the first: np.lexsort's order,
    order = order[np.argsort(events["time"][order], kind="stable")]  # at 60% of its time (and less on the
    order = order[np.argsort(events["replica"][order], kind="stable")]  # nearly sorted log of a CPU run)
    return {k: v[order] for k, v in events.items()}




class Writer(Protocol):
    """What the driver calls on each writer; a writer observes and never changes the state."""

    checkpoint_due: bool  # True: hand it a checkpoint at this host read (``write_checkpoint``)

    def on_sync(self, snapshot: Snapshot, status: np.ndarray) -> None:
        """The host read's samples and events; ``status`` [R] int32 (StopReason) after its stop rules."""

    def flush(self) -> None:
        """Make what it holds durable now (before a checkpoint on a stop signal)."""

    def write_checkpoint(self, ckpt: dict) -> None:
        """Keep ``Simulation.checkpoint()`` output (name -> numpy array) to resume from."""


def first_intact(bonds: np.ndarray, crack_row: int) -> np.ndarray:
    """[R] int32 crack lengths of host bonds [R, rows, cols]: the first intact crack-layer
    spring of each replica (the column count if none)."""
    intact = (bonds[:, crack_row, :] & int(breaking.BOND_UP)) != 0
    return np.where(intact.any(axis=1), np.argmax(intact, axis=1), bonds.shape[2]).astype(np.int32)

"""The driver: owns the device arrays, the step loop, the stop rules, and triggers writers.

Order of work in one integrator iteration (all replicas in one launch each, no host read):

1. ``model.trial_step``: trial state ``u(t + h_r)`` from the accepted state at ``t_r``;
2. ``locate_crossings``: the earliest fraction of the step at which a breakable spring's
   strain crosses ``strain_critical`` (linear interpolation), and blow-up detection;
3. ``resolve_steps``: a replica with a crossing redoes its step, shortened to land on it
   (regula falsi, converging on the break time); otherwise it accepts the trial;
4. ``break_springs``: on accepted states, springs at ``strain_critical`` (within the
   strain tolerance) are removed and logged as events; a break at the stop column ends
   that replica, and so does a break more than a lattice height from the crack tip (bulk
   failure, :func:`kernels.is_detached`), at the time of the break;
5. ``advance_crack_tips``: the crack tip after the breaks.

Break times are therefore located inside the step, not rounded up to step ends (which
would lock the break period to whole steps). Every stop rule but arrest fires in the kernels
at its instant and writes ``stop_reason``: a replica never runs on past its stop between two
host reads.

A model that offers ``active_region_extent`` (the multi model) is instead stepped on the
columns near each crack tip only, by one fused launch that runs whole iterations, a block
of threads per replica (:mod:`warpcrack.active_region`); the far field is filled in exactly
whenever the host reads the full field (:meth:`Simulation.accepted_fields`); a break there (a
ghost column standing for the far field, a parked flap) is an event like any other
(:mod:`warpcrack.wake`). Every column is stepped when the model declines (vitrified tip) and
under a force-loaded top. Every ``run.sync_steps`` iterations the host reads the small
per-replica arrays, takes the stop reasons the kernels wrote, applies the one stop rule that
needs the host (arrest), hands the new samples and events to the writers, and updates the
progress bar.
"""

from __future__ import annotations

import logging
import time as wallclock
from dataclasses import dataclass, field
from enum import IntEnum

import numpy as np
import warp as wp

from . import interrupt, kernels
from .window import ActiveRegion
from .analysis import break_band
from .equilibrium import equilibrium_displacement, max_breakable_strain
from .lattice import Lattice

log = logging.getLogger(__name__)


class StopReason(IntEnum):
    """Why a replica stopped. The kernels write the codes they detect (``kernels.STOP_*``) at
    the instant it happens; arrest is the host's rule."""

    RUNNING = 0
    REACHED_EDGE = 1  # the crack reached the stop column near the right edge
    ARRESTED = 2  # quiet, and the equilibrium of the present crack breaks nothing more
    TIME_LIMIT = 3  # run.max_time reached, or (dynamic) the strain cap
    BULK_FAILURE = 4  # a spring broke more than a lattice height from the crack tip (kernels.is_detached)


assert (StopReason.REACHED_EDGE, StopReason.TIME_LIMIT, StopReason.BULK_FAILURE) == \
    (kernels.STOP_REACHED_EDGE, kernels.STOP_TIME_LIMIT, kernels.STOP_BULK_FAILURE)


class NumericalInstabilityError(RuntimeError):
    """The integration produced non-finite or out-of-bound displacements."""


@dataclass
class SimState:
    """Device arrays of all replicas. R replicas, rows = N + 1, cols = W + 1."""

    device: str
    displacement: wp.array  # [2, R, rows, cols] float32, length; parity-selected accepted/trial
    parity: wp.array  # [R] int32: which displacement buffer holds the accepted state
    bonds: wp.array  # [R, rows, cols] uint8 bond bits (kernels.BOND_UP | BOND_RIGHT)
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
    event_span: wp.array  # [capacity] int32, columns the event stands for (kernels.EventLog)
    event_time: wp.array  # [capacity] float64
    nominal_step: float = 0.0  # the step the model asked for (time)
    strain_tolerance: float = 0.0  # band of the break test, from float32 rounding (dimensionless)
    top_free: int = 0  # 1: the top row is free and loaded (creep test), not driven

    @property
    def events(self) -> "kernels.EventLog":
        """The six event arrays as the one struct the kernels take."""
        log = kernels.EventLog()
        log.count, log.replica, log.row = self.event_count, self.event_replica, self.event_row
        log.column, log.kind, log.span, log.time = self.event_column, self.event_kind, self.event_span, \
            self.event_time
        return log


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


def sorted_events(events: dict) -> dict:
    """Events (dict of [n] arrays) in a deterministic order: replica, time, row, column, kind."""
    order = np.lexsort((events["kind"], events["column"], events["row"], events["time"], events["replica"]))
    return {k: v[order] for k, v in events.items()}


class Simulation:
    """Runs one model under one loading protocol on R replicas until each one stops."""

    def __init__(self, model, lattice: Lattice, loading, run_cfg, device: str, writers=()):
        self.model = model
        self.lattice = lattice
        self.loading = loading
        self.run_cfg = run_cfg
        self.writers = list(writers)
        self.replica_count = loading.replica_count
        self.nominal_step = model.nominal_step()
        self.stop_column = lattice.column_count - 1 - int(run_cfg.edge_margin)
        quiet = run_cfg.arrest_quiet_time
        self.arrest_quiet_time = float(quiet) if quiet is not None else 5.0 * model.eta * lattice.height ** 2 / model.E
        self.breakable_row = model.breakable_row(lattice)
        self.stop_time = loading.stop_time(lattice, run_cfg.max_time)
        top_max = float(np.max(np.abs(loading.top_offset(lattice)) + np.abs(loading.top_speed(lattice)) * self.stop_time
                               + lattice.height * np.abs(self._top_load())))  # a loaded chain stretches to N load
        # A bounded diffusion obeys the maximum principle: |u| <= max |boundary value|.
        self.displacement_bound = 2.0 * top_max + 10.0 * lattice.spacing
        # A strain is a difference of two float32 displacements of size <= top_max: its rounding
        # error is about eps * top_max / d. The band must exceed that (else the break-time
        # iteration stalls on noise) and stays well below eps_c.
        u_scale = max(top_max, model.strain_critical * lattice.spacing)
        self.strain_tolerance = break_band(u_scale, lattice.spacing)
        extent = model.active_region_extent(lattice) if hasattr(model, "active_region_extent") else None
        if extent is not None and getattr(loading, "top_free", False):
            extent = None  # a force-loaded top row is not uniform in time like a driven one: step every column
        self.active_region = None if extent is None else \
            ActiveRegion(extent, lattice, self.replica_count, device, getattr(model, "window_integrator", "rk4"))
        self.state = self._allocate(device)
        if self.active_region is None:
            model.bind(self.state, lattice)
        else:
            self.active_region.bind(self.state, model, self.breakable_row, self.strain_tolerance)
        first = self.state.step.numpy()  # the first step, too, ends on a landing time and on the stop time
        for until in (self.state.landing_time.numpy(), self.stop_time):
            first = np.where((until > 0) & (until < first), until, first)
        self.state.step.assign(first)
        self._launches = self._record_iteration()
        self._columns = (0, lattice.column_count - 1)
        if hasattr(model, "active_columns"):
            self._restrict_columns(model.active_columns(np.zeros(self.replica_count)))
        self._graph = None
        self._events_handed = 0  # events of the current buffer already given to the model

    def _top_load(self) -> np.ndarray:
        """[R] force on each top bead over k (length); zero unless the top row is free."""
        if getattr(self.loading, "top_free", False):
            return np.asarray(self.loading.top_load(self.lattice), dtype=np.float64)
        return np.zeros(self.replica_count)

    def _allocate(self, device: str) -> SimState:
        R, lat = self.replica_count, self.lattice
        u0 = self.loading.initial_displacement(lat)
        bonds = lat.cut_initial_crack(lat.intact_bonds(R))
        capacity = int(min(2 * bonds.size, max(65536, 16 * R * self.run_cfg.sync_steps)))
        z = lambda dtype, n=R: wp.zeros(n, dtype=dtype, device=device)  # noqa: E731
        state = SimState(
            device=device,
            # active-region stepping keeps its trial in window scratch: one buffer
            displacement=wp.array(np.stack([u0] if self.active_region is not None else [u0, u0]), dtype=wp.float32,
                                  device=device),
            parity=z(wp.int32),
            bonds=wp.array(bonds, dtype=wp.uint8, device=device),
            active=wp.array(np.ones(R, np.int32), dtype=wp.int32, device=device),
            time=z(wp.float64),
            step=wp.array(np.full(R, self._first_step()), dtype=wp.float64, device=device),
            top_offset=wp.array(self.loading.top_offset(lat), dtype=wp.float64, device=device),
            top_speed=wp.array(self.loading.top_speed(lat), dtype=wp.float64, device=device),
            top_load=wp.array(self._top_load(), dtype=wp.float64, device=device),
            stop_time=wp.array(self.stop_time, dtype=wp.float64, device=device),
            landing_time=wp.array(np.full(R, np.inf), dtype=wp.float64, device=device),
            crossing=wp.array(np.full(R, 2.0, np.float32), dtype=wp.float32, device=device),
            accepted=z(wp.int32),
            blowup=z(wp.int32),
            tip=wp.array(self._first_intact(bonds), dtype=wp.int32, device=device),
            stop_reason=z(wp.int32),
            advance=wp.zeros((R, 2), dtype=wp.float64, device=device),  # the crack was made at t = 0
            event_count=z(wp.int32, 1),
            event_replica=z(wp.int32, capacity),
            event_row=z(wp.int32, capacity),
            event_column=z(wp.int32, capacity),
            event_kind=z(wp.int32, capacity),
            event_span=z(wp.int32, capacity),
            event_time=z(wp.float64, capacity),
            nominal_step=self.nominal_step,
            strain_tolerance=float(self.strain_tolerance),
            top_free=int(getattr(self.loading, "top_free", False)),
        )
        return state

    def _first_step(self) -> float:
        """The first step (time): the Chebyshev window's longest; an RK4 step capped between tip
        advances starts short on the freshly cut crack's transient (kernels.capped_step)."""
        if self.active_region is not None and self.active_region.integrator == "chebyshev":
            return self.active_region.longest_step(self.model)
        if getattr(self.model, "steps_per_advance", 0) > 0:
            return self.nominal_step * kernels.FIRST_STEP_FRACTION
        return self.nominal_step

    def _first_intact(self, bonds: np.ndarray) -> np.ndarray:
        """[R] int32 crack lengths of host bonds [R, rows, cols]: the first intact crack-layer
        spring of each replica (the column count if none)."""
        intact = (bonds[:, self.lattice.crack_row, :] & int(kernels.BOND_UP)) != 0
        return np.where(intact.any(axis=1), np.argmax(intact, axis=1), bonds.shape[2]).astype(np.int32)

    # -- one iteration -------------------------------------------------------------------
    def _record_iteration(self) -> list:
        """The launches of one iteration, recorded once: arrays never move, so they replay."""
        s, lat, m = self.state, self.lattice, self.model
        grid = (self.replica_count, lat.column_count)
        inv_d = wp.float32(1.0 / lat.spacing)
        ec = wp.float32(m.strain_critical)
        tol = wp.float32(self.strain_tolerance)
        if self.active_region is not None:  # one launch runs sync_steps whole iterations per replica
            self._column_launches = []
            return [self.active_region.record_launch(s, m, self.run_cfg.sync_steps, self.nominal_step,
                                                     self.breakable_row, self.strain_tolerance,
                                                     self.displacement_bound, self.stop_column)]
        trial = m.trial_step_launches(s)
        model_events = m.event_launches(s) if hasattr(m, "event_launches") else []
        after_step = m.after_step_launches(s) if hasattr(m, "after_step_launches") else []
        locate = wp.launch(kernels.locate_crossings, dim=grid, device=s.device, record_cmd=True,
                           inputs=[s.displacement, s.parity, s.bonds, s.active, self.breakable_row, ec, tol, inv_d,
                                   wp.float32(self.displacement_bound), s.step, s.top_offset, s.top_speed,
                                   *m.crossing_inputs(s), s.crossing, s.blowup, 0])
        resolve = wp.launch(kernels.resolve_steps, dim=self.replica_count, device=s.device, record_cmd=True,
                            inputs=[s.active, s.crossing, s.parity, s.time, s.step, s.accepted,
                                    wp.float64(self.nominal_step), wp.float64(1e-9 * self.nominal_step),
                                    s.stop_time, s.landing_time, s.stop_reason])
        brk = wp.launch(kernels.break_springs, dim=grid, device=s.device, record_cmd=True,
                        inputs=[s.displacement, s.parity, s.bonds, s.accepted, s.active, s.time,
                                self.breakable_row, ec, tol, inv_d, lat.crack_row, self.stop_column,
                                s.tip, lat.height, s.stop_reason, s.events, 0])
        tips = wp.launch(kernels.advance_crack_tips, dim=self.replica_count, device=s.device, record_cmd=True,
                         inputs=[s.bonds, lat.crack_row, s.accepted, s.time, s.tip, s.advance, s.step,
                                 wp.float64(getattr(m, "steps_per_advance", 0)),
                                 wp.float64(self.nominal_step * kernels.FIRST_STEP_FRACTION)])
        self._column_launches = trial + [locate, brk]  # launched over (replica, column)
        return trial + [locate, *model_events, resolve, brk, tips, *after_step]

    def _restrict_columns(self, columns) -> None:
        """Launch the column kernels over columns (first, last) only (None: all columns)."""
        first, last = (0, self.lattice.column_count - 1) if columns is None else columns
        if (first, last) == self._columns:
            return
        self._columns = (first, last)
        for launch in self._column_launches:
            launch.set_dim((self.replica_count, last - first + 1))
            launch.set_param_by_name("column_offset", first)

    def _iterate(self) -> None:
        for launch in self._launches:
            launch.launch()

    def _advance_between_syncs(self) -> None:
        """run.sync_steps iterations with no host read (one CUDA graph replay on GPUs), or,
        for a model that updates itself after breaks, one iteration at a time with the new
        events handed to it before the next step."""
        n = self.run_cfg.sync_steps
        s = self.state
        if self.active_region is not None:
            self._launches[0].launch()
            return
        if self.model.updates_after_breaks:
            for _ in range(n):
                self._iterate()
                count = int(s.event_count.numpy()[0])
                if count > self._events_handed:
                    self.model.after_breaks(s, self._read_events(self._events_handed, count))
                    self._events_handed = count
                    if hasattr(self.model, "active_columns"):
                        self._restrict_columns(self.model.active_columns(s.time.numpy()))
            return
        if not wp.get_device(s.device).is_cuda:
            for _ in range(n):
                self._iterate()
            return
        if self._graph is None:
            with wp.ScopedCapture(device=s.device) as capture:
                for _ in range(n):
                    self._iterate()
            self._graph = capture.graph
        wp.capture_launch(self._graph)

    def _crack_lengths(self) -> np.ndarray:
        """[R] int32: the crack length of every replica now, from its bonds."""
        if not hasattr(self, "_tip_read"):
            self._tip_read = wp.zeros(self.replica_count, dtype=wp.int32, device=self.state.device)
        self._tip_read.fill_(self.lattice.column_count)
        wp.launch(kernels.find_crack_tips, dim=(self.replica_count, self.lattice.column_count),
                  device=self.state.device, inputs=[self.state.bonds, self.lattice.crack_row, self._tip_read])
        return self._tip_read.numpy().copy()

    def _read_events(self, start: int, stop: int) -> dict:
        """Events ``start..stop`` of the device buffer, one per broken spring (a span is expanded
        into its columns); dict of [n] arrays."""
        s = self.state
        if stop > s.event_time.shape[0]:
            raise RuntimeError(f"{stop} spring breaks between two host reads overflowed the event buffer "
                               f"({s.event_time.shape[0]}); lower run.sync_steps")
        span = s.event_span[start:stop].numpy()
        expand = lambda a: np.repeat(a[start:stop].numpy(), span)  # noqa: E731
        first = np.repeat(np.cumsum(span) - span, span)  # where each expanded run starts
        return {
            "replica": expand(s.event_replica),
            "row": expand(s.event_row),
            "column": (expand(s.event_column) + np.arange(first.size) - first).astype(np.int32),
            "kind": expand(s.event_kind),
            "time": expand(s.event_time),
        }

    def _drain_events(self) -> dict:
        s = self.state
        ev = self._read_events(0, int(s.event_count.numpy()[0]))
        s.event_count.zero_()
        self._events_handed = 0
        return sorted_events(ev)  # atomics fill the buffer in arbitrary order

    def accepted_fields(self) -> tuple[np.ndarray, np.ndarray]:
        """Host copies of the accepted displacement and bonds of every replica, [R, rows, cols]
        float32 (length) and uint8. With active-region stepping the far field is filled in
        exactly (:meth:`ActiveRegion.materialize`); the device state is not touched."""
        s = self.state
        raw, bonds = self._accepted_buffer(), s.bonds.numpy()
        if self.active_region is not None:
            lat = self.lattice
            return self.active_region.materialize(raw, bonds, s.time.numpy(), self.loading.top_offset(lat),
                                                  self.loading.top_speed(lat), self.model.relax_rate)
        return raw, bonds.copy()

    def _accepted_buffer(self) -> np.ndarray:
        """[R, rows, cols] float32: the device buffer holding each replica's accepted state, as stored."""
        disp, par = self.state.displacement.numpy(), self.state.parity.numpy()
        return np.stack([disp[par[r], r] for r in range(self.replica_count)])

    # -- host-side stop rule: arrest ------------------------------------------------------
    def _has_arrested(self, r: int, bonds: np.ndarray, u: np.ndarray, top: float) -> bool:
        # a vitrified zone changes the equilibrium: the model gives its vertical moduli (relative to E)
        moduli = self.model.vertical_moduli(r) if hasattr(self.model, "vertical_moduli") else None
        u_eq = equilibrium_displacement(bonds, top, current=u, modulus_up=moduli)
        strain = max_breakable_strain(u_eq, bonds, self.lattice.spacing, self.breakable_row)
        log.debug("replica %d: equilibrium max breakable strain %.6f (critical %.6f)", r, strain,
                  self.model.strain_critical)
        return strain < self.model.strain_critical - self.strain_tolerance

    # -- checkpoint and resume ---------------------------------------------------------------
    # A checkpoint is taken at a host read, after the stop rules: the accepted state, the
    # driver's host-side loop state and the model's own state. Restored, the run repeats the
    # uninterrupted run's iterations exactly (bitwise on the CPU): nothing else carries over.
    DEVICE_FIELDS = ("parity", "bonds", "active", "time", "step", "tip", "stop_reason", "advance")

    def checkpoint(self) -> dict:
        """Host copies of everything the rest of the run depends on (name -> numpy array)."""
        s = self.state
        ckpt = {f"state_{k}": getattr(s, k).numpy().copy() for k in self.DEVICE_FIELDS}
        ckpt["state_accepted_displacement"] = self._accepted_buffer()
        ckpt.update({f"loop_{k}": np.asarray(v).copy() for k, v in self._loop.items()})
        if self.active_region is not None:  # the raw buffer above plus the window: a bitwise resume
            ckpt.update({f"region_{k}": v for k, v in self.active_region.checkpoint().items()})
        if hasattr(self.model, "checkpoint"):
            ckpt.update({f"model_{k}": np.asarray(v) for k, v in self.model.checkpoint().items()})
        return ckpt

    def restore(self, ckpt: dict, events: dict) -> None:
        """Continue from ``checkpoint()`` output; ``events`` are the break events logged before it."""
        s = self.state
        for k in self.DEVICE_FIELDS:
            getattr(s, k).assign(ckpt[f"state_{k}"])
        disp = s.displacement.numpy()
        for buffer in range(disp.shape[0]):  # both buffers (every column) or the single one (active region)
            disp[buffer] = ckpt["state_accepted_displacement"]
        s.displacement.assign(disp)
        if self.active_region is not None:
            self.active_region.restore({k[7:]: v for k, v in ckpt.items() if k.startswith("region_")})
        self._loop = {k[5:]: np.array(v) for k, v in ckpt.items() if k.startswith("loop_")}
        if hasattr(self.model, "restore"):
            self.model.restore(s, {k[6:]: v for k, v in ckpt.items() if k.startswith("model_")})
        if hasattr(self.model, "active_columns"):
            self._restrict_columns(self.model.active_columns(ckpt["state_time"]))
        self._prior_events = events

    def run(self) -> ReplicaOutcome:
        s, R = self.state, self.replica_count
        lat = self.lattice
        if not hasattr(self, "_loop"):
            self._loop = {"status": np.zeros(R, np.int32),
                          "last_break": np.zeros(R),  # time of the last break per replica
                          "last_arrest_check": np.full(R, -np.inf),
                          "bulk_failure_time": np.full(R, np.nan),
                          "iterations": np.zeros(1, np.int64)}
        loop = self._loop
        status, last_break = loop["status"], loop["last_break"]
        last_arrest_check, bulk_failure_time = loop["last_arrest_check"], loop["bulk_failure_time"]
        # Under a rising load a quiet crack is waiting, not arrested; under a force there is no fixed grip.
        can_arrest = (self.loading.top_speed(lat) == 0.0) & (s.top_free == 0)
        all_events = [getattr(self, "_prior_events", None) or {k: np.zeros(0, t) for k, t in EVENT_DTYPES.items()}]
        a0 = lat.crack_length
        span = max(self.stop_column - a0, 1)
        progress = None
        if self.run_cfg.progress:
            from tqdm.auto import tqdm

            progress = tqdm(total=R * span, unit="col", desc=f"{self.model.name}/{self.loading.name}",
                            mininterval=1.0, leave=False)
        start = wallclock.perf_counter()
        try:
            while True:
                self._advance_between_syncs()
                loop["iterations"][0] += self.run_cfg.sync_steps
                running_before = status == StopReason.RUNNING
                t = s.time.numpy().copy()
                active = s.active.numpy().copy()
                tips = self._crack_lengths()
                events = self._drain_events()
                all_events.append(events)
                blowup = s.blowup.numpy()
                if blowup.any():
                    bad = int(np.flatnonzero(blowup)[0])
                    raise NumericalInstabilityError(
                        f"replica {bad}: displacement became non-finite or exceeded {self.displacement_bound:.3g} "
                        f"at t = {t[bad]:.6g} (step {self.nominal_step:.4g}); the integrator is unstable for these "
                        "parameters - lower model.dt_safety")
                for r in np.unique(events["replica"]):
                    last_break[r] = events["time"][events["replica"] == r].max()
                # device-side stops, each at its instant: the stop column, bulk failure, the time limit
                codes = s.stop_reason.numpy()
                for r in np.flatnonzero(running_before & (active == 0) & (status == StopReason.RUNNING)):
                    if codes[r] == StopReason.RUNNING:
                        raise RuntimeError(f"replica {r} stopped at t = {t[r]:.6g} with no stop reason (a bug)")
                    status[r] = codes[r]
                    if status[r] == StopReason.BULK_FAILURE:
                        bulk_failure_time[r] = t[r]
                # host-side stop: arrest, checked at most once per quiet period
                due = running_before & can_arrest & (active == 1) & (t - last_break >= self.arrest_quiet_time) \
                    & (t - last_arrest_check >= self.arrest_quiet_time)
                if due.any():
                    field_now, bonds_host = self.accepted_fields()
                    top = self.loading.top_offset(lat) + self.loading.top_speed(lat) * t
                    stop = np.zeros(R, np.int32)
                    for r in np.flatnonzero(due):
                        last_arrest_check[r] = t[r]
                        if self._has_arrested(r, bonds_host[r], field_now[r], top[r]):
                            status[r] = StopReason.ARRESTED
                            stop[r] = 1
                    if stop.any():
                        active = np.where(stop == 1, 0, active).astype(np.int32)
                        s.active.assign(active)
                top_u = None
                if s.top_free:  # a force-loaded top row: its displacement is the observable (creep compliance)
                    field_now = self.accepted_fields()[0]
                    top_u = np.array([field_now[r, -1].mean() for r in range(R)], dtype=np.float64)
                snap = Snapshot(time=t, crack_length=tips, running=running_before, events=events,
                                top_displacement=top_u)
                for w in self.writers:
                    w.on_sync(snap, status)
                running = status == StopReason.RUNNING
                # a stop signal: this host read is a safe point; leave a checkpoint to resume from
                stopping = interrupt.pending() is not None and running.any()
                ckpt = None  # taken once for every writer that checkpoints
                for w in self.writers:
                    if stopping and hasattr(w, "write_checkpoint"):
                        w.flush()
                    if getattr(w, "checkpoint_due", False) and running.any():
                        ckpt = self.checkpoint() if ckpt is None else ckpt
                        w.write_checkpoint(ckpt)
                if stopping:
                    raise interrupt.RunInterrupted(interrupt.pending(), f" at t = {t[running].min():.6g}")
                if progress is not None:
                    done = int(np.where(status != StopReason.RUNNING, span, np.clip(tips - a0, 0, span)).sum())
                    running = status == StopReason.RUNNING
                    if running.any():
                        progress.set_postfix(t=f"{t[running].min():.4g}", running=int(running.sum()), refresh=False)
                    progress.update(done - progress.n)
                if not (status == StopReason.RUNNING).any():
                    break
        finally:
            if progress is not None:
                progress.close()
        field_final, bonds_final = self.accepted_fields()
        events = sorted_events({k: np.concatenate([e[k] for e in all_events]) for k in all_events[0]})
        outcome = ReplicaOutcome(
            stop_reason=status,
            final_time=s.time.numpy().copy(),
            final_crack_length=self._first_intact(bonds_final),  # the far field's copies included
            final_displacement=field_final,
            final_bonds=bonds_final,
            bulk_failure_time=bulk_failure_time,
            events=events,
            wall_seconds=wallclock.perf_counter() - start,
            iterations=int(loop["iterations"][0]),
        )
        return outcome

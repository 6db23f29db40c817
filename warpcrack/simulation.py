"""The driver: owns the step loop, the stop rules and the host reads, and triggers the writers.

It holds one model and the one stepper the model chose (:meth:`warpcrack.models.base.Model.stepper`):
every column (:mod:`warpcrack.models.every_column`) or the window near each crack tip
(:mod:`warpcrack.window`). Whichever it is, a break is located inside its step, and every stop
rule but arrest fires on the device at its instant and writes ``stop_reason``: a replica never
runs on past its stop between two host reads.

Every ``run.sync_steps`` iterations the host reads the small per-replica arrays, takes the stop
reasons the kernels wrote, applies the one stop rule that needs the host (arrest: quiet, and
the equilibrium of the present crack breaks nothing more), hands the new samples and events to
the writers, and updates the progress bar. The full field is read only when a rule or a writer
needs it (:meth:`Simulation.accepted_fields`).
"""

from __future__ import annotations

import logging
import time as wallclock

import numpy as np
import warp as wp

from . import breaking, interrupt, kernel_cache
from .analysis import break_band
from .breaking import BreakRule
from .lattice import Lattice
from .loading import Drive
from .progress import Bar, Progress
from .state import EVENT_DTYPES, LoopCounters, NumericalInstabilityError, ReplicaOutcome, Snapshot, State, \
    StopReason, Writer, first_intact, joined_reads, sorted_events
from .timing import Phases

log = logging.getLogger(__name__)

__all__ = ["NumericalInstabilityError", "ReplicaOutcome", "Simulation", "Snapshot", "State", "StopReason"]


def event_capacity(replicas: int, sync_steps: int, springs: int) -> int:
    """Slots of the event log between two host reads: 16 per replica and iteration (a run breaks about
    one), but no more than 2^22 (117 MB) where 4 per replica and iteration fit in that, never fewer
    than 65536, and never more than twice the springs. An overflow stops the run in one line (lower
    run.sync_steps)."""
    per_iteration = replicas * sync_steps
    return int(min(2 * springs, max(65536, min(16 * per_iteration, max(4 * per_iteration, 2**22)))))


def break_rule(model, lattice: Lattice, drive: Drive, edge_margin: int) -> BreakRule:
    """The break rule of a run of ``model`` on ``lattice`` under ``drive`` (all its replicas: a shard
    of them takes the rule of the whole run, so that it breaks the same springs at the same instants)."""
    top_max = float(np.max(np.abs(drive.top_offset) + np.abs(drive.top_speed) * drive.stop_time
                           + lattice.height * np.abs(drive.top_load)))  # a loaded chain stretches to N load
    # A strain is a difference of two float32 displacements of size <= top_max: its rounding
    # error is about eps * top_max / d. The band must exceed that (else the break-time
    # iteration stalls on noise) and stays well below eps_c.
    u_scale = max(top_max, model.strain_critical * lattice.spacing)
    return BreakRule(
        strain_critical=model.strain_critical,
        strain_tolerance=break_band(u_scale, lattice.spacing),
        breakable_row=model.breakable_row(lattice),
        spacing=lattice.spacing,
        # a bounded diffusion obeys the maximum principle: |u| <= max |boundary value|
        displacement_bound=2.0 * top_max + 10.0 * lattice.spacing,
        crack_row=lattice.crack_row,
        stop_column=lattice.column_count - 1 - int(edge_margin),
        reach=lattice.height,  # bulk failure: a break more than a lattice height from the tip
    )


class Simulation:
    """Runs one model under one loading protocol on R replicas until each one stops.

    ``rule``: the break rule, by default that of these replicas (:func:`break_rule`; a shard passes its
    run's); ``progress``: what it tells of its progress (default: a bar if ``run.progress``, else
    nothing); ``phases``: where it adds the seconds of its phases (compile, stepping, host reads)."""

    def __init__(self, model, lattice: Lattice, loading, run_cfg, device: str, writers: tuple[Writer, ...] = (),
                 rule: BreakRule | None = None, progress: Progress | None = None, phases: Phases | None = None):
        self.model = model
        self.lattice = lattice
        self.loading = loading
        self.run_cfg = run_cfg
        self.writers = list(writers)
        self.replica_count = loading.replica_count
        self.nominal_step = model.nominal_step()
        self.phases = phases if phases is not None else Phases()
        self.progress = progress if progress is not None else (Bar() if run_cfg.progress else Progress())
        quiet = run_cfg.arrest_quiet_time
        self.arrest_quiet_time = float(quiet) if quiet is not None else model.arrest_quiet_time(lattice)
        set_up = wallclock.perf_counter()
        self.drive = drive = Drive.of(loading, lattice, run_cfg.max_time)
        self.stop_time = drive.stop_time
        self.rule = rule if rule is not None else break_rule(model, lattice, drive, run_cfg.edge_margin)
        self.stepper = model.stepper(lattice, drive, device)
        self.progress.start(self.replica_count * self._span, f"{model.name}/{loading.name}")
        modules = [(breaking.find_crack_tips.module, None), *self.stepper.kernel_modules()]
        compile_seconds = kernel_cache.load(modules, device, announce=self.progress.note)
        self.state = self._allocate(device)
        self.state.loop = LoopCounters.start(self.replica_count, self._first_steady_check())
        self.stepper.bind(self.state, self.rule, self.run_cfg.sync_steps)
        first = self.state.step.numpy()  # the first step, too, ends on a landing time and on the stop time
        for until in (self.state.landing_time.numpy(), self.stop_time):
            first = np.where((until > 0) & (until < first), until, first)
        self.state.step.assign(first)
        self._tip_read = wp.zeros(self.replica_count, dtype=wp.int32, device=device)
        self._prior_events = {k: np.zeros(0, t) for k, t in EVENT_DTYPES.items()}  # logged before a restore
        self._crack_layer_events: list[dict] = []  # the steady rule's record: the crack layer's vertical breaks
        self.phases.add("compile", compile_seconds)
        self.phases.add("set-up", wallclock.perf_counter() - set_up - compile_seconds)

    @property
    def _span(self) -> int:
        """Columns a crack advances from a0 to the stop column (at least 1): the progress of a replica."""
        return max(self.rule.stop_column - self.lattice.crack_length, 1)

    # what the rest of the code reads of the break rule
    @property
    def stop_column(self) -> int:
        return self.rule.stop_column

    @property
    def breakable_row(self) -> int:
        return self.rule.breakable_row

    @property
    def strain_tolerance(self) -> float:
        return self.rule.strain_tolerance

    @property
    def displacement_bound(self) -> float:
        return self.rule.displacement_bound

    def _allocate(self, device: str) -> State:
        R, lat, drive = self.replica_count, self.lattice, self.drive
        u0 = self.loading.initial_displacement(lat)
        bonds = lat.cut_initial_crack(lat.intact_bonds(R))
        capacity = event_capacity(R, int(self.run_cfg.sync_steps), bonds.size)
        z = lambda dtype, n=R: wp.zeros(n, dtype=dtype, device=device)  # noqa: E731
        # only the first event_count entries are ever read: no fill needed (hundreds of MB at R = 4096)
        log_slots = lambda dtype: wp.empty(capacity, dtype=dtype, device=device)  # noqa: E731
        state = State(
            device=device,
            displacement=wp.array(np.stack([u0] * self.stepper.displacement_buffers), dtype=wp.float32,
                                  device=device),
            parity=z(wp.int32),
            bonds=wp.array(bonds, dtype=wp.uint8, device=device),
            active=wp.array(np.ones(R, np.int32), dtype=wp.int32, device=device),
            time=z(wp.float64),
            step=wp.array(np.full(R, self.stepper.first_step()), dtype=wp.float64, device=device),
            top_offset=wp.array(drive.top_offset, dtype=wp.float64, device=device),
            top_speed=wp.array(drive.top_speed, dtype=wp.float64, device=device),
            top_load=wp.array(drive.top_load, dtype=wp.float64, device=device),
            stop_time=wp.array(drive.stop_time, dtype=wp.float64, device=device),
            landing_time=wp.array(np.full(R, np.inf), dtype=wp.float64, device=device),
            crossing=wp.array(np.full(R, 2.0, np.float32), dtype=wp.float32, device=device),
            accepted=z(wp.int32),
            blowup=z(wp.int32),
            tip=wp.array(first_intact(bonds, lat.crack_row), dtype=wp.int32, device=device),
            stop_reason=z(wp.int32),
            advance=wp.zeros((R, 2), dtype=wp.float64, device=device),  # the crack was made at t = 0
            event_count=z(wp.int32, 1),
            event_replica=log_slots(wp.int32),
            event_row=log_slots(wp.int32),
            event_column=log_slots(wp.int32),
            event_kind=log_slots(wp.int32),
            event_span=log_slots(wp.int32),
            event_time=log_slots(wp.float64),
            nominal_step=self.nominal_step,
            strain_tolerance=float(self.rule.strain_tolerance),
            top_free=int(drive.top_free),
        )
        return state

    # -- what the loop, the writers and the tests use -----------------------------------------
    def advance(self, iterations: int | None = None) -> None:
        """``iterations`` whole iterations of every running replica (default ``run.sync_steps``),
        with no host read; no stop rule of the host (arrest) is applied, no writer is called."""
        self.stepper.advance(self.run_cfg.sync_steps if iterations is None else int(iterations))

    def crack_lengths(self) -> np.ndarray:
        """[R] int32: the crack length of every replica now, from its bonds."""
        self._tip_read.fill_(self.lattice.column_count)
        wp.launch(breaking.find_crack_tips, dim=(self.replica_count, self.lattice.column_count),
                  device=self.state.device, inputs=[self.state.bonds, self.lattice.crack_row, self._tip_read])
        return self._tip_read.numpy().copy()

    def drain_events(self) -> dict:
        """The events logged since the last drain (dict of [n] arrays, sorted); the buffer emptied."""
        s = self.state
        ev = s.read_events(0, int(s.event_count.numpy()[0]))
        s.event_count.zero_()
        return sorted_events(ev)  # atomics fill the buffer in arbitrary order

    def accepted_fields(self) -> tuple[np.ndarray, np.ndarray]:
        """Host copies of the accepted displacement and bonds of every replica, [R, rows, cols]
        float32 (length) and uint8, the whole lattice (a window stepper fills the far field in
        exactly); the device state is not touched."""
        return self.stepper.accepted_fields()

    # -- host-side stop rule: arrest ------------------------------------------------------
    def _has_arrested(self, r: int, bonds: np.ndarray, u: np.ndarray, top: float) -> bool:
        from .equilibrium import equilibrium_displacement, max_breakable_strain  # scipy: only runs that may arrest

        # a vitrified zone changes the equilibrium: the model gives its vertical moduli (relative to E)
        u_eq = equilibrium_displacement(bonds, top, current=u, modulus_up=self.model.vertical_moduli(self.state, r))
        strain = max_breakable_strain(u_eq, bonds, self.lattice.spacing, self.breakable_row)
        log.debug("replica %d: equilibrium max breakable strain %.6f (critical %.6f)", r, strain,
                  self.model.strain_critical)
        return strain < self.model.strain_critical - self.strain_tolerance

    # -- checkpoint and resume ---------------------------------------------------------------
    # A checkpoint is taken at a host read, after the stop rules: the State's checkpointed fields
    # (the accepted state, the loop counters, the model's, the window's and the vitrified zone's).
    # Restored, the run repeats the uninterrupted run's iterations exactly (bitwise on the CPU).
    def checkpoint(self, replicas: np.ndarray | None = None) -> dict:
        """Host copies of everything the rest of the run depends on (name -> numpy array), of the
        replicas ``replicas`` [k] only if given (:meth:`warpcrack.state.State.checkpoint`)."""
        return self.state.checkpoint(replicas)

    def restore(self, ckpt: dict, events: dict) -> None:
        """Continue from ``checkpoint()`` output; ``events`` are the break events logged before it."""
        self.state.restore(ckpt)
        self.stepper.restored()
        if events:
            self._prior_events = events
            self._crack_layer_events = [self._crack_layer(events)]

    def run(self) -> ReplicaOutcome:
        """Advance every replica until each has stopped; a host read every ``run.sync_steps`` iterations."""
        lat = self.lattice
        status = self.state.loop.status
        all_events = [self._prior_events]
        a0 = lat.crack_length
        span = self._span
        start = wallclock.perf_counter()
        try:
            while True:
                with self.phases.phase("stepping"):
                    self.advance()
                    wp.synchronize_device(self.state.device)  # a GPU launch returns at once: wait for its kernels
                self.state.loop.iterations[0] += self.run_cfg.sync_steps
                with self.phases.phase("host reads"):
                    snap = self._host_read()
                all_events.append(snap.events)
                with self.phases.phase("store"):
                    self._hand_to_writers(snap)
                running = status == StopReason.RUNNING
                done = int(np.where(~running, span, np.clip(snap.crack_length - a0, 0, span)).sum())
                self.progress.update(done, int(running.sum()), float(snap.time[running].min()) if running.any() else 0.0)
                if not running.any():
                    break
        finally:
            self.progress.close()
        with self.phases.phase("host reads"):
            field_final, bonds_final = self.accepted_fields()
        events = joined_reads(all_events)
        return ReplicaOutcome(
            stop_reason=status,
            final_time=self.state.time.numpy().copy(),
            final_crack_length=first_intact(bonds_final, lat.crack_row),  # the far field's copies included
            final_displacement=field_final,
            final_bonds=bonds_final,
            bulk_failure_time=self.state.loop.bulk_failure_time,
            events=events,
            wall_seconds=wallclock.perf_counter() - start,
            iterations=int(self.state.loop.iterations[0]),
        )

    def _host_read(self) -> Snapshot:
        """One host read: the per-replica arrays, the new events, and the stop rules (the device's,
        each taken at its instant, then arrest); the loop state updated."""
        s, R, loop = self.state, self.replica_count, self.state.loop
        status = loop.status
        running_before = status == StopReason.RUNNING
        t = s.time.numpy().copy()
        active = s.active.numpy().copy()
        tips = self.crack_lengths()
        events = self.drain_events()
        blowup = s.blowup.numpy()
        if blowup.any():
            bad = int(np.flatnonzero(blowup)[0])
            raise NumericalInstabilityError(
                f"replica {bad}: displacement became non-finite or exceeded {self.displacement_bound:.3g} "
                f"at t = {t[bad]:.6g} (step {self.nominal_step:.4g}); the integrator is unstable for these "
                "parameters - lower model.dt_safety")
        np.maximum.at(loop.last_break, events["replica"], events["time"])  # breaks come later than before
        # device-side stops, each at its instant: the stop column, bulk failure, the time limit
        codes = s.stop_reason.numpy()
        for r in np.flatnonzero(running_before & (active == 0) & (status == StopReason.RUNNING)):
            if codes[r] == StopReason.RUNNING:
                raise RuntimeError(f"replica {r} stopped at t = {t[r]:.6g} with no stop reason (a bug)")
            status[r] = codes[r]
            if status[r] == StopReason.BULK_FAILURE:
                loop.bulk_failure_time[r] = t[r]
        self._check_arrest(t, active, running_before)
        self._check_steady(t, tips, events)
        top_u = None
        if self.drive.top_free:  # a force-loaded top row: its displacement is the observable (creep compliance)
            field_now = self.accepted_fields()[0]
            top_u = np.array([field_now[r, -1].mean() for r in range(R)], dtype=np.float64)
        return Snapshot(time=t, crack_length=tips, running=running_before, events=events, top_displacement=top_u)

    def _check_arrest(self, t: np.ndarray, active: np.ndarray, running_before: np.ndarray) -> None:
        """The host's stop rule, arrest, checked at most once per quiet period. Under a rising load
        a quiet crack is waiting, not arrested; under a force there is no fixed grip."""
        loop = self.state.loop
        if self.drive.top_free or not np.any(self.drive.top_speed == 0.0):
            return
        quiet = self.arrest_quiet_time
        due = running_before & (self.drive.top_speed == 0.0) & (active == 1) & (t - loop.last_break >= quiet) \
            & (t - loop.last_arrest_check >= quiet)
        if not due.any():
            return
        field_now, bonds_host = self.accepted_fields()
        top = self.drive.top_displacement(t)
        stop = np.zeros(self.replica_count, np.int32)
        for r in np.flatnonzero(due):
            loop.last_arrest_check[r] = t[r]
            if self._has_arrested(r, bonds_host[r], field_now[r], top[r]):
                loop.status[r] = StopReason.ARRESTED
                stop[r] = 1
        if stop.any():
            self.state.active.assign(np.where(stop == 1, 0, active).astype(np.int32))

    # -- host-side stop rule: a steady crack propagates (run.steady_heights) -------------------------
    def _first_steady_check(self) -> float:
        """The crack length at which the steady rule first looks (inf: the rule is off)."""
        heights = self.run_cfg.steady_heights
        if heights is None:
            return np.inf
        return self.lattice.crack_length + float(heights) * self.lattice.height

    def _crack_layer(self, events: dict) -> dict:
        sel = (events["row"] == self.lattice.crack_row) & (events["kind"] == 0)
        return {k: events[k][sel] for k in ("replica", "time", "column")}

    def _check_steady(self, t: np.ndarray, tips: np.ndarray, events: dict) -> None:
        """Stop, as ``STEADY``, a replica whose crack has advanced ``run.steady_heights`` (H) lattice heights
        past a0 and whose last H/2 heights ran at a steady V: the least-squares V of their two quarters
        (by crack length) agree within ``run.steady_tolerance``. The first H/2 are the start's transient.
        A replica that is not steady yet is looked at again after another half height. The criterion is
        tested against running to the edge on generated cases (tests/test_steady.py)."""
        loop = self.state.loop
        if not np.isfinite(loop.next_steady_check).any():
            return
        self._crack_layer_events.append(self._crack_layer(events))
        due = np.flatnonzero((loop.status == StopReason.RUNNING) & (tips >= loop.next_steady_check))
        if not due.size:
            return
        from .analysis import tip_histories

        record = {k: np.concatenate([e[k] for e in self._crack_layer_events]) for k in ("replica", "time", "column")}
        self._crack_layer_events = [record]
        mine = np.isin(record["replica"], due)
        index = np.full(self.replica_count, -1)
        index[due] = np.arange(due.size)
        histories = tip_histories(index[record["replica"][mine]], record["time"][mine], record["column"][mine],
                                  due.size, self.lattice.crack_length)
        L = self.lattice.height
        half = 0.5 * float(self.run_cfg.steady_heights) * L
        stop = np.zeros(self.replica_count, bool)
        for k, r in enumerate(due):
            times, lengths = histories.of(k)
            now = lengths[-1] if lengths.size else self.lattice.crack_length
            quarters = [(now - half, now - half / 2), (now - half / 2, now + 0.5)]
            speeds = [_slope(times, lengths, lo, hi) for lo, hi in quarters]
            steady = all(np.isfinite(v) and v > 0 for v in speeds) and \
                abs(speeds[1] - speeds[0]) <= float(self.run_cfg.steady_tolerance) * speeds[1]
            if steady:
                loop.status[r] = StopReason.STEADY
                stop[r] = True
            else:
                loop.next_steady_check[r] = now + 0.5 * L
        if stop.any():
            active = self.state.active.numpy()
            self.state.active.assign(np.where(stop, 0, active).astype(np.int32))

    def _hand_to_writers(self, snap: Snapshot) -> None:
        """The snapshot to every writer, and a checkpoint where one is due. On a stop signal this
        host read is a safe point: the writers flush, a checkpoint is left, and the run stops."""
        status = self.state.loop.status
        for w in self.writers:
            w.on_sync(snap, status)
        running = status == StopReason.RUNNING
        stopping = interrupt.pending() is not None and running.any()
        ckpt = None  # taken once for every writer that checkpoints
        for w in self.writers:
            if stopping:
                w.flush()
            if w.checkpoint_due and running.any():
                ckpt = self.checkpoint() if ckpt is None else ckpt
                w.write_checkpoint(ckpt)
        if stopping:
            raise interrupt.RunInterrupted(interrupt.pending(), f" at t = {snap.time[running].min():.6g}")


def _slope(times: np.ndarray, lengths: np.ndarray, lo: float, hi: float) -> float:
    """The least-squares V (columns per time) of the tip advances with lo <= crack length < hi (NaN: fewer
    than 3 at distinct times)."""
    sel = (lengths >= lo) & (lengths < hi)
    t, a = times[sel], lengths[sel].astype(np.float64)
    if np.unique(t).size < 3:
        return float("nan")
    tc = t - t.mean()
    return float((tc * (a - a.mean())).sum() / (tc * tc).sum())

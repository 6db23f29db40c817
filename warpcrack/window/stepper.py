"""The window stepper: active-region stepping's layout, its one launch and its host side; its arrays are a
part of the State (:class:`WindowFields`)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import warp as wp

from ..kernels import FIRST_STEP_FRACTION, replica_arrays
from ..state import Part
from . import chebyshev
from .far_field import advance_parked_chains, fill_far_field
from .extent import WindowExtent
from .layout import VOTES, Layout, WindowBuffers, window_lanes
from .rk4 import WINDOW_ITERATIONS
from .wake import Wake, examine_initial_wake


def window_integrator_for(name: str) -> str:
    """The window integrator that ``model.window_integrator = name`` runs: "auto" is Chebyshev on
    every device and at every replica count.

    Both integrators are converged (tests/window/test_chebyshev.py), but not to the same digits: RK4's
    step leaves V about 9e-4 high at eps = 0.3, where Chebyshev's series is exact to its tolerance.
    A config must give the same answer on a laptop and on a cluster (issue 20), so the default does
    not switch integrators by device, whatever RK4's blocks gain on a GPU with few replicas
    (docs/PERFORMANCE.md, "Multi model: step-loop throughput"); ``rk4`` is there to be asked for.
    """
    return "chebyshev" if name == "auto" else name


@dataclass
class WindowFields(Part):
    """The window's arrays in the State (``state.window``). Checkpointed: what persists between
    launches (the window's tip, the parked wake behind it, the tip advances); the rest is scratch
    that every launch rebuilds from the accepted state."""

    # [sections * R * span * rows] float32: the window's beads, sections laid out by warpcrack.window.layout
    # (rk4: accepted, trial, stages a and b, accumulator, start rate; chebyshev: accepted, trial, bound, v_1..)
    scratch: wp.array
    window_bonds: wp.array  # [R * span * rows] uint8: the window's bond bits
    votes: wp.array  # [2, R, VOTES] float32: each block's reductions, double-buffered by iteration parity
    window_tip: wp.array  # [R] int32: the column the window is placed around
    advance: wp.array  # [R, 2] float64 (time): the last tip advance and the interval before it (0: unknown)
    parked_time: wp.array  # [R, cols] float64 (time): when a column behind the window was parked (NaN: not parked)
    parked_break_time: wp.array  # [R, cols] float64 (time): a parked column's first break (inf: none; NaN: unknown)
    parked_break_row: wp.array  # [R, cols] int32: the row of that break (-1: none)
    flap_failure: wp.array  # [R] float64 (time): the first break of a parked flap (inf: none)
    wake_work: wp.array  # [R, rows + 2, rows] float64: the wake examination's scratch ([1, 1, 1] unpulled)
    # chebyshev only ([1]-sized placeholders for rk4):
    series: wp.array  # [R, SERIES_ROWS, MAX_ORDER + 1] float64 (1): each step's series coefficients
    samples: wp.array  # [R, MAX_ORDER + 1] sample_vector float64 (1): the coefficients at the sample times
    order: wp.array  # [R] int32: the current step's last term
    passes: wp.array  # [R] float64: stencil passes made, per replica
    candidate_springs: wp.array  # [R * 2 * span * rows] int32: each step's springs that may break ([1] for rk4)
    candidate_count: wp.array  # [2, R] int32: their number, by iteration parity ([1, 1] for rk4)
    weights: wp.array  # [R * span * rows] vec4 float32 (1/time): per window bead ([1] for one lane)
    column_view: wp.array  # the scratch seen a column at a time (one lane), else the scratch itself
    column_weights: wp.array  # [section / rows, 4] column float32 (1/time) (one lane), else [1, 1] float32

    PREFIX = "region"  # the name checkpoints carry
    CHECKPOINT = ("window_tip", "parked_time", "parked_break_time", "parked_break_row", "flap_failure", "advance")


class WindowStepper:
    """Active-region stepping of the multi model for R replicas: its layout, the one launch that
    runs whole iterations of every replica, and the far field filled in on the host
    (:class:`warpcrack.models.base.Stepper`). Its arrays are the State's ``state.window``."""

    displacement_buffers = 1  # the accepted state; the trial lives in the window's scratch

    def __init__(self, model, extent: WindowExtent, lattice, replica_count: int, device: str, pulled: bool = False):
        self.model = model
        self.pulled = pulled  # the top moves and any row may break: the parked wake is examined (bind)
        self.extent = extent
        self.lattice = lattice
        rows, R = lattice.row_count, replica_count
        span = extent.span
        self.integrator = integrator = window_integrator_for(model.window_integrator)
        self.name = f"window {integrator}"
        self.section = R * span * rows  # beads of one scratch section
        # chebyshev: accepted, trial, bound, v_1..v_MAX_ORDER; rk4: accepted, trial, stages a and b, accumulator,
        # start rate
        self.sections = 3 + chebyshev.MAX_ORDER if integrator == "chebyshev" else 6
        if self.sections * self.section >= 2 ** 31:  # the kernel indexes the scratch with int32
            raise ValueError(f"{R} replicas need {self.sections * self.section} window scratch words, over int32 "
                             f"indexing: run at most {(2 ** 31 - 1) // (self.sections * span * rows)} replicas per "
                             "simulation, or set model.far_field_tolerance=null")
        self.lanes, self.row_lanes = window_lanes(span, rows, R, device)
        if integrator == "chebyshev":
            self.kernel = chebyshev.chebyshev_kernel(self.lanes == 1, rows)
        else:
            self.kernel = WINDOW_ITERATIONS[self.lanes == 1]
        if self.lanes > 1 and self.row_lanes == 1:  # a lane per column: a row contiguous
            self.strides = (span * rows, 1, span)
        else:  # a lane per bead, or one lane walking column by column: a column contiguous
            self.strides = (span * rows, rows, 1)
        self._device = device

    def _fields(self, R: int) -> WindowFields:
        """The window's arrays for R replicas, placed for the freshly cut crack."""
        device, lattice, extent = self._device, self.lattice, self.extent
        rows, cols = lattice.row_count, lattice.column_count
        chebyshev_steps = self.integrator == "chebyshev"
        scratch = wp.zeros(self.sections * self.section, dtype=wp.float32, device=device)
        one = lambda dtype: wp.zeros(1, dtype=dtype, device=device)  # noqa: E731  (rk4: placeholders)
        series, samples, order, passes = one(wp.float64), one(chebyshev.sample_vector), one(wp.int32), one(wp.float64)
        weights, column_view = one(wp.vec4), scratch
        column_weights = wp.zeros((1, 1), dtype=wp.float32, device=device)
        candidate_springs, candidate_count = one(wp.int32), wp.zeros((1, 1), dtype=wp.int32, device=device)
        if chebyshev_steps:
            candidate_springs = wp.zeros(2 * self.section, dtype=wp.int32, device=device)
            candidate_count = wp.zeros((2, R), dtype=wp.int32, device=device)
            series = wp.zeros((R, chebyshev.SERIES_ROWS, chebyshev.MAX_ORDER + 1), dtype=wp.float64, device=device)
            samples = wp.zeros((R, chebyshev.MAX_ORDER + 1), dtype=chebyshev.sample_vector, device=device)
            order = wp.zeros(R, dtype=wp.int32, device=device)
            passes = wp.zeros(R, dtype=wp.float64, device=device)
            if self.lanes == 1:  # one lane sees the scratch and weights a column at a time (a column is contiguous)
                column = wp.types.vector(length=rows, dtype=wp.float32)
                column_view = wp.array(ptr=scratch.ptr, dtype=column, shape=(scratch.size // rows,), device=device)
                column_weights = wp.zeros((self.section // rows, 4), dtype=column, device=device)
            else:  # blocks of lanes take a bead each: the column views are placeholders
                weights = wp.zeros(self.section, dtype=wp.vec4, device=device)
        # before the first advance, the Chebyshev window's predictor has none (-1), the RK4 window's step cap the
        # crack's creation at t = 0
        first = -1.0 if chebyshev_steps else 0.0
        parked = np.full((R, cols), np.nan)  # NaN: in the window, or ahead of it
        parked[:, : max(lattice.crack_length - extent.behind - 1, 0)] = 0.0
        return WindowFields(
            scratch=scratch,
            window_bonds=wp.zeros(self.section, dtype=wp.uint8, device=device),
            votes=wp.zeros((2, R, VOTES), dtype=wp.float32, device=device),
            window_tip=wp.array(np.full(R, lattice.crack_length, np.int32), dtype=wp.int32, device=device),
            advance=wp.array(np.tile([first, 0.0], (R, 1)), dtype=wp.float64, device=device),
            parked_time=wp.array(parked, dtype=wp.float64, device=device),
            parked_break_time=wp.array(np.full((R, cols), np.nan), dtype=wp.float64, device=device),
            parked_break_row=wp.array(np.full((R, cols), -1, np.int32), dtype=wp.int32, device=device),
            flap_failure=wp.array(np.full(R, np.inf), dtype=wp.float64, device=device),
            wake_work=wp.zeros((R, rows + 2, rows) if self.pulled else (1, 1, 1), dtype=wp.float64, device=device),
            series=series, samples=samples, order=order, passes=passes, candidate_springs=candidate_springs,
            candidate_count=candidate_count, weights=weights, column_view=column_view, column_weights=column_weights)

    def kernel_modules(self) -> list:
        """(Warp module, block_dim) of every kernel it launches, to load before the run."""
        return [(self.kernel.module, self.lanes), (advance_parked_chains.module, None)] + \
            ([(examine_initial_wake.module, None)] if self.pulled else [])

    def first_step(self) -> float:
        """The first step (time): the Chebyshev window's longest; an RK4 step capped between tip
        advances starts short on the freshly cut crack's transient (kernels.capped_step)."""
        if self.integrator == "chebyshev":
            return chebyshev.longest_step(self.model.spectral_radius, self.model.series_tolerance)
        nominal = self.model.nominal_step()
        return nominal * FIRST_STEP_FRACTION if self.model.steps_per_advance > 0 else nominal

    def bind(self, state, rule, iterations: int) -> None:
        """The parked wake's arrays for this state, the first breaks of the columns parked
        before the first step (:mod:`warpcrack.window.wake`), and the launch. Under a fixed
        grip, or when only the crack layer may break, no parked spring can break: nothing to
        examine."""
        model, breakable_row, strain_tolerance = self.model, rule.breakable_row, rule.strain_tolerance
        R = state.time.shape[0]
        self.state = state
        state.window = w = self._fields(R)
        pulled = self.pulled
        wake = Wake()
        wake.parked_time, wake.break_time, wake.break_row = w.parked_time, w.parked_break_time, w.parked_break_row
        wake.failure = w.flap_failure
        wake.work = w.wake_work
        wake.relax_rate = wp.float64(model.relax_rate)
        wake.inv_spacing = wp.float64(1.0 / self.lattice.spacing)
        wake.threshold = wp.float64(model.strain_critical) - wp.float64(strain_tolerance)
        wake.critical = wp.float64(model.strain_critical)
        wake.breakable_row = breakable_row
        self.wake = wake
        if pulled:
            wp.launch(examine_initial_wake, dim=R, device=self._device,
                      inputs=[replica_arrays(state), wake])
        else:
            w.parked_break_time.fill_(np.inf)
        self._iterations = int(iterations)
        self._launch = self._record(state, rule)


    def _record(self, s, rule):
        """The one launch that runs whole iterations of every replica (recorded)."""
        model, w = self.model, s.window
        nominal_step = model.nominal_step()
        self.min_step = 1e-9 * nominal_step  # the kernels' landing precision (time)
        layout = Layout()
        layout.section = self.section
        layout.sr, layout.sk, layout.sj = self.strides
        layout.row_lanes = self.row_lanes
        layout.behind, layout.ahead = self.extent.behind, self.extent.ahead
        buffers = WindowBuffers()
        buffers.scratch, buffers.window_bonds, buffers.votes = w.scratch, w.window_bonds, w.votes
        head = [replica_arrays(s, tip=w.window_tip, advance=w.advance), self.wake, buffers]
        if self.integrator == "chebyshev":
            tables = chebyshev.SeriesTables()
            tables.series, tables.samples, tables.order, tables.passes = w.series, w.samples, w.order, w.passes
            tables.spectral_radius = wp.float64(model.spectral_radius)
            tables.longest = wp.float64(chebyshev.longest_step(model.spectral_radius, model.series_tolerance))
            tables.max_order = chebyshev.MAX_ORDER
            tables.tolerance = wp.float64(model.series_tolerance)
            candidates = chebyshev.CrossingCandidates()
            candidates.springs, candidates.count = w.candidate_springs, w.candidate_count
            inputs = [*head, w.weights, w.column_view, w.column_weights, tables, candidates, layout, self._iterations,
                      wp.float32(model.relax_rate), wp.float64(self.min_step)]
        else:
            inputs = [*head, layout, self._iterations, wp.float32(model.relax_rate), wp.float64(nominal_step),
                      wp.float64(self.min_step), wp.float64(model.steps_per_advance)]
        inputs += [rule.on_device(), s.events]
        return wp.launch(self.kernel, dim=(s.time.shape[0], self.lanes), block_dim=self.lanes, device=s.device,
                         record_cmd=True, inputs=inputs)

    def advance(self, iterations: int) -> None:
        """``iterations`` whole iterations of every replica: one launch."""
        if iterations != self._iterations:
            self._launch.set_param_by_name("iterations", int(iterations))
            self._iterations = int(iterations)
        self._launch.launch()

    def restored(self) -> None:
        """Nothing to re-derive: the launch reads the State's arrays, restored in place."""

    def accepted_fields(self) -> tuple[np.ndarray, np.ndarray]:
        """The whole lattice's accepted field and bonds, the far field filled in exactly
        (:func:`warpcrack.window.far_field.fill_far_field`)."""
        s = self.state
        return fill_far_field(s.displacement[0], s.bonds.numpy(), s.time.numpy(), s.top_offset.numpy(),
                              s.top_speed.numpy(), self.model.relax_rate, s.window.window_tip.numpy(),
                              s.window.parked_time.numpy(), s.window.parked_break_time.numpy(),
                              s.window.parked_break_row.numpy(), self.extent.ahead, self.min_step)

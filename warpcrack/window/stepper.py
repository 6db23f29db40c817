"""The window stepper: owns active-region stepping's device arrays, its one launch and its host side."""

from __future__ import annotations

import numpy as np
import warp as wp

from ..kernels import FIRST_STEP_FRACTION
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


class WindowStepper:
    """Active-region stepping of the multi model for R replicas: the window's device arrays,
    the one launch that runs whole iterations of every replica, and the far field filled in
    on the host (:class:`warpcrack.models.base.Stepper`)."""

    displacement_buffers = 1  # the accepted state; the trial lives in the window's scratch

    def __init__(self, model, extent: WindowExtent, lattice, replica_count: int, device: str, pulled: bool = False):
        self.model = model
        self.pulled = pulled  # the top moves and any row may break: the parked wake is examined (bind)
        self.extent = extent
        self.lattice = lattice
        rows, cols, R = lattice.row_count, lattice.column_count, replica_count
        span = extent.span
        self.integrator = integrator = window_integrator_for(model.window_integrator)
        self.name = f"window {integrator}"
        self.section = R * span * rows  # beads of one scratch section
        if integrator == "chebyshev":
            sections = 3 + chebyshev.MAX_ORDER  # accepted, trial, bound, v_1..v_MAX_ORDER
            # [R, SERIES_ROWS, MAX_ORDER + 1] float64, dimensionless: each step's series coefficients
            self.series = wp.zeros((R, chebyshev.SERIES_ROWS, chebyshev.MAX_ORDER + 1), dtype=wp.float64,
                                   device=device)
            # [R, MAX_ORDER + 1] of SAMPLES float64: the coefficients at the sample times, by term
            self.samples = wp.zeros((R, chebyshev.MAX_ORDER + 1), dtype=chebyshev.sample_vector, device=device)
            self.order = wp.zeros(R, dtype=wp.int32, device=device)  # [R]: the current step's last term
            self.passes = wp.zeros(R, dtype=wp.float64, device=device)  # stencil passes made, per replica
        else:
            sections = 6  # accepted, trial, RK4 stages a and b, accumulator, start rate
        if sections * self.section >= 2 ** 31:  # the kernel indexes the scratch with int32
            raise ValueError(f"{R} replicas need {sections * self.section} window scratch words, over int32 "
                             f"indexing: run at most {(2 ** 31 - 1) // (sections * span * rows)} replicas per "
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
        self.scratch = wp.zeros(sections * self.section, dtype=wp.float32, device=device)
        if integrator == "chebyshev":
            if self.lanes == 1:  # one lane sees the scratch and weights a column at a time (a column is contiguous)
                column = wp.types.vector(length=rows, dtype=wp.float32)
                self._columns = wp.array(ptr=self.scratch.ptr, dtype=column, shape=(self.scratch.size // rows,),
                                         device=device)
                self._column_weights = wp.zeros((self.section // rows, 4), dtype=column, device=device)  # 1/time
                self.weights = wp.zeros(1, dtype=wp.vec4, device=device)  # unused by one lane
            else:  # blocks of lanes take a bead each: the column views are placeholders
                self.weights = wp.zeros(self.section, dtype=wp.vec4, device=device)  # per window bead, 1/time
                self._columns = self.scratch
                self._column_weights = wp.zeros((1, 1), dtype=wp.float32, device=device)
        self.window_bonds = wp.zeros(self.section, dtype=wp.uint8, device=device)
        self.votes = wp.zeros((2, R, VOTES), dtype=wp.float32, device=device)
        # [R, 2] (time): the last tip advance and the interval before it (0: unknown); before the first
        # advance, the Chebyshev window's predictor has none (-1), the RK4 window's step cap the crack's
        # creation at t = 0
        first = -1.0 if integrator == "chebyshev" else 0.0
        self.tip_advance = wp.array(np.tile([first, 0.0], (R, 1)), dtype=wp.float64, device=device)
        self.window_tip = wp.array(np.full(R, lattice.crack_length, np.int32), dtype=wp.int32, device=device)
        parked = np.full((R, cols), np.nan)  # NaN: in the window, or ahead of it
        parked[:, : max(lattice.crack_length - extent.behind - 1, 0)] = 0.0
        self.parked_time = wp.array(parked, dtype=wp.float64, device=device)
        self.parked_break_time = wp.array(np.full((R, cols), np.nan), dtype=wp.float64, device=device)
        self.parked_break_row = wp.array(np.full((R, cols), -1, np.int32), dtype=wp.int32, device=device)
        self.flap_failure = wp.array(np.full(R, np.inf), dtype=wp.float64, device=device)
        self._device = device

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
        R, rows = state.time.shape[0], self.lattice.row_count
        self.state = state
        pulled = self.pulled
        wake = Wake()
        wake.parked_time, wake.break_time, wake.break_row = self.parked_time, self.parked_break_time, \
            self.parked_break_row
        wake.failure = self.flap_failure
        wake.work = wp.zeros((R, rows + 2, rows) if pulled else (1, 1, 1), dtype=wp.float64, device=self._device)
        wake.relax_rate = wp.float64(model.relax_rate)
        wake.inv_spacing = wp.float64(1.0 / self.lattice.spacing)
        wake.threshold = wp.float64(model.strain_critical) - wp.float64(strain_tolerance)
        wake.critical = wp.float64(model.strain_critical)
        wake.breakable_row = breakable_row
        self.wake = wake
        if pulled:
            wp.launch(examine_initial_wake, dim=R, device=self._device,
                      inputs=[state.displacement, state.bonds, wake, state.stop_time, state.top_offset,
                              state.top_speed])
        else:
            self.parked_break_time.fill_(np.inf)
        self._iterations = int(iterations)
        self._launch = self._record(state, rule)


    def _record(self, s, rule):
        """The one launch that runs whole iterations of every replica (recorded)."""
        model = self.model
        nominal_step = model.nominal_step()
        self.min_step = 1e-9 * nominal_step  # the kernels' landing precision (time)
        layout = Layout()
        layout.section = self.section
        layout.sr, layout.sk, layout.sj = self.strides
        layout.row_lanes = self.row_lanes
        layout.behind, layout.ahead = self.extent.behind, self.extent.ahead
        buffers = WindowBuffers()
        buffers.scratch, buffers.window_bonds, buffers.votes = self.scratch, self.window_bonds, self.votes
        head = [s.displacement, s.bonds, s.active, s.time, s.step, s.top_offset, s.top_speed, s.stop_time,
                s.landing_time, s.blowup, self.window_tip, s.stop_reason, self.wake, self.tip_advance, buffers]
        if self.integrator == "chebyshev":
            tables = chebyshev.SeriesTables()
            tables.series, tables.samples, tables.order, tables.passes = self.series, self.samples, self.order, \
                self.passes
            tables.spectral_radius = wp.float64(model.spectral_radius)
            tables.longest = wp.float64(chebyshev.longest_step(model.spectral_radius, model.series_tolerance))
            tables.max_order = chebyshev.MAX_ORDER
            tables.tolerance = wp.float64(model.series_tolerance)
            inputs = [*head, self.weights, self._columns, self._column_weights, tables, layout, self._iterations,
                      wp.float32(model.relax_rate), wp.float64(self.min_step)]
        else:
            inputs = [*head, layout, self._iterations, wp.float32(model.relax_rate), wp.float64(nominal_step),
                      wp.float64(self.min_step), wp.float64(model.steps_per_advance)]
        inputs += [rule.on_device(), s.events]
        return wp.launch(self.kernel, dim=(s.time.shape[0], self.lanes), block_dim=self.lanes, device=s.device,
                         record_cmd=True, inputs=inputs)

    def device_bytes(self) -> int:
        extra = (self.weights, self._column_weights, self.series, self.samples, self.order,
                 self.passes) if self.integrator == "chebyshev" else ()
        return sum(a.capacity for a in (self.scratch, self.window_bonds, self.window_tip, self.parked_time,
                                        self.parked_break_time, self.parked_break_row, self.flap_failure,
                                        self.wake.work, self.votes, self.tip_advance, *extra))

    def _persistent(self) -> dict:
        arrays = {"window_tip": self.window_tip, "parked_time": self.parked_time,
                  "parked_break_time": self.parked_break_time, "parked_break_row": self.parked_break_row,
                  "flap_failure": self.flap_failure, "advance": self.tip_advance}
        return arrays

    def advance(self, iterations: int) -> None:
        """``iterations`` whole iterations of every replica: one launch."""
        if iterations != self._iterations:
            self._launch.set_param_by_name("iterations", int(iterations))
            self._iterations = int(iterations)
        self._launch.launch()

    def checkpoint(self) -> dict:
        """The window's persistent arrays; with the raw accepted buffer, a bitwise resume."""
        return {f"region_{name}": a.numpy().copy() for name, a in self._persistent().items()}

    def restore(self, state, arrays: dict) -> None:
        for name, a in self._persistent().items():
            a.assign(arrays[f"region_{name}"])

    def accepted_fields(self) -> tuple[np.ndarray, np.ndarray]:
        """The whole lattice's accepted field and bonds, the far field filled in exactly
        (:func:`warpcrack.window.far_field.fill_far_field`)."""
        s = self.state
        return fill_far_field(s.displacement[0], s.bonds.numpy(), s.time.numpy(), s.top_offset.numpy(),
                              s.top_speed.numpy(), self.model.relax_rate, self.window_tip.numpy(),
                              self.parked_time.numpy(), self.parked_break_time.numpy(),
                              self.parked_break_row.numpy(), self.extent.ahead, self.min_step)

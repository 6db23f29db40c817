"""The owner of active-region stepping: the window's device arrays, its launch and its host side."""

from __future__ import annotations

import numpy as np
import warp as wp

from . import chebyshev
from .far_field import fill_far_field
from .extent import WindowExtent
from .layout import VOTES, window_lanes
from .rk4 import WINDOW_ITERATIONS
from .wake import Wake, examine_initial_wake


def window_integrator_for(name: str, span: int, rows: int, replicas: int, device: str) -> str:
    """The window integrator that ``model.window_integrator = name`` runs ("auto": the faster).

    Both are converged (tests/test_chebyshev.py), so "auto" is a speed setting. On the CPU the
    Chebyshev steps are 8x faster than RK4. On a GPU they are faster once the replicas fill the
    card with a lane per column: measured on an H200 (docs/PERFORMANCE.md), 3.4e11 against
    2.9e11 lattice bead-updates/s at R = 4096 and 65536. With fewer replicas a block's lanes
    wait on the step's serial coefficient tables, and RK4 is faster: 2.3e11 against 1.6e11 at
    R = 256.
    """
    if name != "auto":
        return name
    if not wp.get_device(device).is_cuda:
        return "chebyshev"
    _, row_lanes = window_lanes(span, rows, replicas, device)
    return "chebyshev" if row_lanes == 1 else "rk4"



class ActiveRegion:
    """Device arrays and host helpers of active-region stepping for R replicas."""

    def __init__(self, extent: WindowExtent, lattice, replica_count: int, device: str, integrator: str = "rk4"):
        self.extent = extent
        self.lattice = lattice
        rows, cols, R = lattice.row_count, lattice.column_count, replica_count
        span = extent.span
        self.integrator = integrator = window_integrator_for(integrator, span, rows, R, device)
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
        self.advance = wp.array(np.tile([first, 0.0], (R, 1)), dtype=wp.float64, device=device)
        self.window_tip = wp.array(np.full(R, lattice.crack_length, np.int32), dtype=wp.int32, device=device)
        parked = np.full((R, cols), np.nan)  # NaN: in the window, or ahead of it
        parked[:, : max(lattice.crack_length - extent.behind - 1, 0)] = 0.0
        self.parked_time = wp.array(parked, dtype=wp.float64, device=device)
        self.parked_break_time = wp.array(np.full((R, cols), np.nan), dtype=wp.float64, device=device)
        self.parked_break_row = wp.array(np.full((R, cols), -1, np.int32), dtype=wp.int32, device=device)
        self.flap_failure = wp.array(np.full(R, np.inf), dtype=wp.float64, device=device)
        self._device = device

    def bind(self, state, model, breakable_row: int, strain_tolerance: float) -> None:
        """The parked wake's arrays for this state, and the first breaks of the columns parked
        before the first step (:mod:`warpcrack.wake`). Under a fixed grip, or when only the
        crack layer may break, no parked spring can break: nothing to examine."""
        R, rows = state.time.shape[0], self.lattice.row_count
        pulled = bool(np.any(state.top_speed.numpy() != 0.0)) and breakable_row < 0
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
        if not pulled:
            self.parked_break_time.fill_(np.inf)
            return
        wp.launch(examine_initial_wake, dim=R, device=self._device,
                  inputs=[state.displacement, state.bonds, wake, state.stop_time, state.top_offset, state.top_speed])

    def longest_step(self, model) -> float:
        return chebyshev.longest_step(model.spectral_radius, model.series_tolerance)

    def record_launch(self, s, model, iterations: int, nominal_step: float, breakable_row: int,
                      strain_tolerance: float, displacement_bound: float, stop_column: int):
        """The one launch that runs ``iterations`` whole iterations of every replica (recorded)."""
        lat = self.lattice
        self.min_step = 1e-9 * nominal_step  # the kernels' landing precision (time)
        head = [s.displacement, s.bonds, s.active, s.time, s.step, s.top_offset, s.top_speed, s.stop_time,
                s.landing_time, s.blowup, self.window_tip, s.stop_reason, self.wake]
        tail = [breakable_row, wp.float32(model.strain_critical), wp.float32(strain_tolerance),
                wp.float32(1.0 / lat.spacing), wp.float32(displacement_bound), lat.crack_row, stop_column,
                lat.height, s.events]
        geometry = [self.section, *self.strides, self.row_lanes, int(iterations), self.extent.behind,
                    self.extent.ahead, wp.float32(model.relax_rate)]
        if self.integrator == "chebyshev":
            inputs = [*head, self.advance, self.window_bonds, self.weights, self.scratch, self._columns,
                      self._column_weights, self.votes, self.series, self.samples, self.order, self.passes,
                      *geometry, wp.float64(model.spectral_radius), wp.float64(self.longest_step(model)),
                      wp.float64(self.min_step), chebyshev.MAX_ORDER, wp.float64(model.series_tolerance), *tail]
        else:
            inputs = [*head, self.advance, self.window_bonds, self.scratch, self.votes, *geometry,
                      wp.float64(nominal_step), wp.float64(self.min_step),
                      wp.float64(getattr(model, "steps_per_advance", 0.0)), *tail]
        return wp.launch(self.kernel, dim=(s.time.shape[0], self.lanes), block_dim=self.lanes, device=s.device,
                         record_cmd=True, inputs=inputs)

    def device_bytes(self) -> int:
        extra = (self.weights, self._column_weights, self.series, self.samples, self.order,
                 self.passes) if self.integrator == "chebyshev" else ()
        return sum(a.capacity for a in (self.scratch, self.window_bonds, self.window_tip, self.parked_time,
                                        self.parked_break_time, self.parked_break_row, self.flap_failure,
                                        self.wake.work, self.votes, self.advance, *extra))

    def _persistent(self) -> dict:
        arrays = {"window_tip": self.window_tip, "parked_time": self.parked_time,
                  "parked_break_time": self.parked_break_time, "parked_break_row": self.parked_break_row,
                  "flap_failure": self.flap_failure, "advance": self.advance}
        return arrays

    def checkpoint(self) -> dict:
        return {name: a.numpy().copy() for name, a in self._persistent().items()}

    def restore(self, arrays: dict) -> None:
        for name, a in self._persistent().items():
            a.assign(arrays[name])

    def materialize(self, raw: np.ndarray, bonds: np.ndarray, time: np.ndarray, top_offset: np.ndarray,
                    top_speed: np.ndarray, relax_rate: float) -> tuple[np.ndarray, np.ndarray]:
        """The full accepted field and bonds, [R, rows, cols] float32 (length) and uint8 bits,
        from the device arrays as stored (:func:`warpcrack.window.far_field.fill_far_field`)."""
        return fill_far_field(raw, bonds, time, top_offset, top_speed, relax_rate, self.window_tip.numpy(),
                              self.parked_time.numpy(), self.parked_break_time.numpy(),
                              self.parked_break_row.numpy(), self.extent.ahead, self.min_step)

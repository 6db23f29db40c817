"""Every-column stepping: the model's trial step over the whole lattice, and the driver's
kernels (:mod:`warpcrack.kernels`) that locate each break inside the step and apply it.

Order of work in one iteration (all replicas in one launch each, no host read):

1. the model's trial step: ``u(t + h_r)`` from the accepted state at ``t_r``;
2. ``locate_crossings``: the earliest fraction of the step at which a breakable spring's
   strain crosses ``strain_critical`` (linear interpolation, or the model's closed form), and
   blow-up detection;
3. ``resolve_steps``: a replica with a crossing redoes its step, shortened to land on it
   (regula falsi, converging on the break time); otherwise it accepts the trial;
4. ``break_springs``: on accepted states, springs at ``strain_critical`` (within the strain
   tolerance) are removed and logged as events; a break at the stop column ends that replica,
   and so does a break more than a lattice height from the crack tip (bulk failure), at the
   time of the break;
5. ``advance_crack_tips``: the crack tip after the breaks.

Break times are therefore located inside the step, not rounded up to step ends (which would
lock the break period to whole steps). On a GPU the iterations between two host reads replay
as one CUDA graph.
"""

from __future__ import annotations

import numpy as np
import warp as wp

from .. import kernels


class EveryColumnStepper:
    """Steps every column of R replicas with a model's trial step (RK4, or the single model's
    exact exponential step); the columns launched shrink to the model's ``active_columns``."""

    name = "every column"
    displacement_buffers = 2  # accepted and trial, selected by state.parity

    def __init__(self, model, lattice, device: str):
        self.model = model
        self.lattice = lattice
        self.device = device
        self._columns = (0, lattice.column_count - 1)  # launched columns (first, last)
        self._graphs = {}  # iterations -> captured CUDA graph

    def kernel_modules(self) -> list:
        """(Warp module, block_dim) of every kernel it launches: the break kernels of :mod:`warpcrack.kernels`
        and the model's own (its trial steps and hooks, :meth:`Model.kernel_modules`)."""
        return [(kernels.locate_crossings.module, None), *self.model.kernel_modules()]

    def first_step(self) -> float:
        """An RK4 step capped between tip advances starts short on the freshly cut crack's
        transient (kernels.capped_step); otherwise the model's nominal step (time)."""
        nominal = self.model.nominal_step()
        return nominal * kernels.FIRST_STEP_FRACTION if self.model.steps_per_advance > 0 else nominal

    def bind(self, state, rule, iterations: int) -> None:
        self.state = state
        self.model.bind(state, self.lattice)
        self._launches = self._record(state, rule)
        self._restrict_columns(self.model.active_columns(state, np.zeros(state.replica_count)))

    def _record(self, s, rule) -> list:
        """The launches of one iteration, recorded once: arrays never move, so they replay."""
        lat, m = self.lattice, self.model
        R = s.replica_count
        grid = (R, lat.column_count)
        nominal = m.nominal_step()
        device_rule = rule.on_device()
        trial = m.trial_step_launches(s)
        locate = wp.launch(kernels.locate_crossings, dim=grid, device=s.device, record_cmd=True,
                           inputs=[kernels.replica_arrays(s), device_rule, *m.crossing_inputs(s), 0])
        resolve = wp.launch(kernels.resolve_steps, dim=R, device=s.device, record_cmd=True,
                            inputs=[kernels.replica_arrays(s), wp.float64(nominal), wp.float64(1e-9 * nominal)])
        brk = wp.launch(kernels.break_springs, dim=grid, device=s.device, record_cmd=True,
                        inputs=[kernels.replica_arrays(s), device_rule, s.events, 0])
        tips = wp.launch(kernels.advance_crack_tips, dim=R, device=s.device, record_cmd=True,
                         inputs=[kernels.replica_arrays(s), rule.crack_row, wp.float64(m.steps_per_advance),
                                 wp.float64(nominal * kernels.FIRST_STEP_FRACTION)])
        after = m.after_step_launches(s)
        # launched over (replica, column): the trial step, the crossings, the breaks and the model's column kernels
        self._column_launches = trial + [locate, brk] + [a for a in after if _over_columns(a)]
        return trial + [locate, *m.event_launches(s), resolve, brk, tips, *after]

    def _restrict_columns(self, columns) -> None:
        """Launch the column kernels over columns (first, last) only (None: all columns)."""
        first, last = (0, self.lattice.column_count - 1) if columns is None else columns
        if (first, last) == self._columns:
            return
        self._columns = (first, last)
        for launch in self._column_launches:
            launch.set_dim((self.state.replica_count, last - first + 1))
            launch.set_param_by_name("column_offset", first)

    def _iterate(self) -> None:
        for launch in self._launches:
            launch.launch()

    def advance(self, iterations: int) -> None:
        """``iterations`` iterations with no host read (one CUDA graph replay on GPUs), or, for a
        model that updates itself after breaks, one at a time, the new events handed to it
        before the next step."""
        s = self.state
        if self.model.updates_after_breaks:
            handed = int(s.event_count.numpy()[0])  # every event buffered so far was handed
            for _ in range(iterations):
                self._iterate()
                count = int(s.event_count.numpy()[0])
                if count > handed:
                    self.model.after_breaks(s, s.read_events(handed, count))
                    handed = count
                    self._restrict_columns(self.model.active_columns(s, s.time.numpy()))
            return
        if not wp.get_device(s.device).is_cuda:
            for _ in range(iterations):
                self._iterate()
            return
        if iterations not in self._graphs:
            with wp.ScopedCapture(device=s.device) as capture:
                for _ in range(iterations):
                    self._iterate()
            self._graphs[iterations] = capture.graph
        wp.capture_launch(self._graphs[iterations])

    def accepted_fields(self) -> tuple[np.ndarray, np.ndarray]:
        return self.state.accepted_buffer(), self.state.bonds.numpy().copy()

    def restored(self) -> None:
        """The model's part was restored with the State: its caches made again, launch over the columns it moves
        now."""
        self.model.restored(self.state)
        self._restrict_columns(self.model.active_columns(self.state, self.state.time.numpy()))


def _over_columns(launch) -> bool:
    """Whether a recorded launch is of a kernel over (replica, column), offset by ``column_offset``."""
    return any(arg.label == "column_offset" for arg in launch.kernel.adj.args)

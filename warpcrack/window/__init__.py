"""Active-region stepping of the multi model: only the columns near the crack tip are integrated.

Why it is exact to a set tolerance (:mod:`.extent`): away from the tip the lattice is uniform
along x. Ahead of the tip every column is an uncut chain in the same state, so one *ghost*
column, integrated as an isolated chain, stands for all of them; a column entering the window
copies the ghost. Behind the tip every column is a chain cut at the crack layer; the rear
ghost is integrated as an isolated chain, and a column that falls behind it is *parked*: it
evolves in closed form, evaluated only when the full field is read (:mod:`.far_field`), and
its flaps' breaks are found in closed form too (:mod:`.wake`).

One block of threads per replica runs ``sync_steps`` whole integrator iterations per launch,
with one of two integrators: classical RK4 (:mod:`.rk4`) or exact Chebyshev exponential steps
from break to break (:mod:`.chebyshev`). Both share the window's layout, votes and barrier
(:mod:`.layout`) and what follows an accepted step: breaks, tip-following, parking
(:mod:`.moves`). On a GPU the block's lanes share the window's beads; on the CPU, where Warp
runs a kernel on one thread, one lane walks the window. The lanes change the speed only,
never the arithmetic. :class:`.stepper.WindowStepper` owns the arrays and the launch.
"""

from .extent import WindowExtent
from .stepper import WindowStepper, window_integrator_for

__all__ = ["WindowExtent", "WindowStepper", "window_integrator_for"]

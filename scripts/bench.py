"""Benchmarks: warpcrack against baselines run in the same process, reported as ratios.

    python scripts/bench.py            # full table (minutes)
    python scripts/bench.py --quick    # every path once on small sizes (CI: runs, not speed)

Case "multi model, time to V": the static test (standard set) to the stationary-window V of
every replica, warpcrack (RK4, breaks located inside the step) against the brute-force
baselines of scripts/baselines/explicit.py (forward Euler, breaks at step ends; numpy and
numba-parallel), each baseline at the largest step, halving from 0.1, whose V is within 1%
of warpcrack's for every replica (the step is found with the numba baseline; numpy runs the
same scheme at the same step). For the 32-replica sweep the numpy time is its measured cost
per step times the steps it needs (a full run takes over 10 minutes).

Case "single-model break event": the Kelvin-Voigt model's cost per break event with the
local equilibrium update (default) against a full sparse direct re-solve per event, at
W = 1000 and W = 6000 (static test, eps = 0.2, standard set, the crack advancing 150
columns). Both runs must give the same V; the ratio is of wall time per event, for the
whole run and for the equilibrium update alone.
"""

from __future__ import annotations

import argparse
import datetime
import platform
import sys
import time

import numpy as np

sys.path.insert(0, str(__import__("pathlib").Path(__file__).resolve().parent))
from baselines import explicit  # noqa: E402
from warpcrack.analysis import fit_velocity, replica_velocities, stationary_window
from warpcrack.config import run_settings as run_config
from warpcrack.device import select_device
from warpcrack.lattice import Lattice
from warpcrack.loading import StaticLoading
from warpcrack.models import MultiRelaxationModel, SingleRelaxationModel
from warpcrack.simulation import Simulation


def single_break_event(width: int, advance: int, mode: str, device: str) -> dict:
    lattice = Lattice(10, width, 1.0, 100, 5)
    model = SingleRelaxationModel(100.0, 80.0, 0.32, equilibrium_update=mode)
    sim = Simulation(model, lattice, StaticLoading(np.array([0.2])), run_config(edge_margin=width - 100 - advance),
                     device)
    start = time.perf_counter()
    out = sim.run()
    wall = time.perf_counter() - start
    n = out.events["time"].size
    window = stationary_window(100, sim.stop_column, 10, 5.0, 3.0)
    fit = replica_velocities(out.events, 1, 5, 100, window, 10)[0]
    return {"events": n, "per_event": wall / n, "update_per_event": model.update_seconds / n, "V": fit.velocity}


def _window_velocity(times: dict, crack_length: int, stop_column: int, height: int) -> float:
    cols = np.array(sorted(times))
    if cols.size < 4:
        return float("nan")
    t = np.array([times[c] for c in cols])
    return fit_velocity(t, cols, stationary_window(crack_length, stop_column, height, 5.0, 3.0), 20).velocity


def multi_warpcrack(strains, width: int, device: str) -> dict:
    lattice = Lattice(10, width, 1.0, 100, 5)
    sim = Simulation(MultiRelaxationModel(100.0, 80.0, 0.32, 0.35), lattice, StaticLoading(np.asarray(strains)),
                     run_config(), device)
    start = time.perf_counter()
    out = sim.run()
    wall = time.perf_counter() - start
    fits = replica_velocities(out.events, len(strains), 5, 100, stationary_window(100, sim.stop_column, 10, 5.0, 3.0),
                              20)
    return {"wall": wall, "V": np.array([f.velocity for f in fits]), "steps": out.iterations}


def multi_baseline(runner, strains, width: int, dt: float, max_steps: int | None = None) -> dict:
    max_time = 1e5 if max_steps is None else max_steps * dt
    start = time.perf_counter()
    times = runner(list(strains), dt=dt, width=width, max_time=max_time)
    wall = time.perf_counter() - start
    return {"wall": wall, "V": np.array([_window_velocity(t, 100, width - 20, 10) for t in times]), "times": times}


def baseline_step(strains, width: int, reference: np.ndarray) -> tuple[float, dict, dict]:
    """The largest Euler step (0.1 / 2^k) whose V is within 1% of the reference for every replica.

    Returns (dt, the numba run at dt, its tip-advance times); that run is the timed one."""
    dt = 0.1
    while dt > 1e-4:
        run = multi_baseline(explicit.run_numba, strains, width, dt)
        if np.all(np.abs(run["V"] / reference - 1) <= 0.01):
            return dt, run, run["times"]
        dt /= 2
    raise RuntimeError("no Euler step down to 1e-4 gives V within 1%")


def multi_cases(quick: bool, device: str):
    """Yields one result row per case, as soon as it is measured."""
    if quick:
        cases = [("static eps = 0.25", [0.25], 300), ("sweep, 4 replicas", list(np.linspace(0.2, 0.3, 4)), 300)]
    else:
        cases = [("static eps = 0.2", [0.2], 1000), ("static eps = 0.3", [0.3], 1000),
                 ("sweep, 32 replicas", list(np.linspace(0.17, 0.3, 32)), 1000)]
    for label, strains, width in cases:
        ours = multi_warpcrack(strains, width, device)
        dt, numba_run, times = baseline_step(strains, width, ours["V"])
        if len(strains) > 8 and not quick:  # numpy: cost per step x steps needed (a full run is > 10 min)
            probe = 2000
            t_probe = multi_baseline(explicit.run_numpy, strains, width, dt, max_steps=probe)["wall"]
            steps = int(np.ceil(max(max(t.values()) for t in times if t) / dt))
            numpy_run = {"wall": t_probe / probe * steps, "V": numba_run["V"], "estimated": True}
        else:
            numpy_run = multi_baseline(explicit.run_numpy, strains, width, dt)
        yield {"case": label, "W": width, "R": len(strains), "dt": dt, "ours": ours, "numba": numba_run,
               "numpy": numpy_run}


def throughput(replicas: int, width: int, iterations: int, device: str) -> dict:
    """Bead-updates per second of the multi model's step loop (R replicas, static eps = 0.2, no host
    work between host reads but the stop rules): R x (N - 1) x (W + 1) beads x accepted steps / wall."""
    lattice = Lattice(10, width, 1.0, 100, 5)
    sim = Simulation(MultiRelaxationModel(100.0, 80.0, 0.32, 0.35), lattice,
                     StaticLoading(np.full(replicas, 0.2)), run_config(sync_steps=200), device)
    sim._advance_between_syncs()  # compile, capture the graph, warm up
    import warp as wp

    wp.synchronize_device(device)
    t0 = sim.state.time.numpy().copy()
    start = time.perf_counter()
    for _ in range(iterations // 200):
        sim._advance_between_syncs()
    wp.synchronize_device(device)
    wall = time.perf_counter() - start
    steps = (sim.state.time.numpy() - t0) / sim.nominal_step  # accepted steps, in nominal-step units
    beads = (lattice.row_count - 2) * lattice.column_count
    return {"wall": wall, "bead_updates_per_s": float(beads * steps.sum() / wall),
            "bytes_per_bead": _device_bytes_per_bead(sim)}


def _device_bytes_per_bead(sim) -> float:
    """Device bytes of the per-bead arrays (state, bonds, RK4 stages) per bead."""
    s, m = sim.state, sim.model
    arrays = [s.displacement, s.bonds, m._stage_a, m._stage_b, m._stage_acc]
    total = sum(a.capacity for a in arrays)  # bytes
    beads = s.bonds.size
    return total / beads


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--quick", action="store_true", help="small sizes: check that every path runs")
    parser.add_argument("--device", default="cpu")
    args = parser.parse_args(argv)
    device = select_device(args.device)
    widths, advance = ((400,), 120) if args.quick else ((1000, 6000), 150)
    single_break_event(200, 40, "local", device)  # compile and warm caches outside the timings

    print(f"# warpcrack bench  {datetime.date.today()}  device={device}  host={platform.node()} "
          f"python={platform.python_version()}")
    print()
    print("## single model: cost per break event, local equilibrium update vs full direct re-solve")
    print()
    print("| W | events | full: ms/event | local: ms/event | speed-up (run) | full update ms | local update ms "
          "| speed-up (update) | V full | V local |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    ok = True
    for width in widths:
        full = single_break_event(width, advance, "full", device)
        local = single_break_event(width, advance, "local", device)
        same = abs(full["V"] - local["V"]) <= 1e-5 * abs(full["V"])
        ok &= bool(same)
        print(f"| {width} | {local['events']} | {1e3 * full['per_event']:.2f} | {1e3 * local['per_event']:.3f} | "
              f"{full['per_event'] / local['per_event']:.1f}x | {1e3 * full['update_per_event']:.2f} | "
              f"{1e3 * local['update_per_event']:.3f} | {full['update_per_event'] / local['update_per_event']:.1f}x | "
              f"{full['V']:.6f} | {local['V']:.6f} |")
    if not ok:
        print("error: local and full updates disagree on V", file=sys.stderr)

    print()
    print("## multi model: time to the stationary-window V, warpcrack vs brute-force Euler baselines")
    print()
    print("| case | W | R | baseline dt | warpcrack s | numba s | numpy s | vs numba | vs numpy | V warpcrack "
          "| V numba | target (20x numpy, 3x numba) |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    explicit.run_numba([0.25], dt=0.05, width=60, crack_length=20, max_time=5.0)  # compile outside the timings
    for row in multi_cases(args.quick, device):
        o, nb, npy = row["ours"]["wall"], row["numba"]["wall"], row["numpy"]["wall"]
        est = " (est.)" if row["numpy"].get("estimated") else ""
        met = "met" if npy / o >= 20 and nb / o >= 3 else "not met"
        print(f"| {row['case']} | {row['W']} | {row['R']} | {row['dt']:.4g} | {o:.2f} | {nb:.2f} | {npy:.2f}{est} | "
              f"{nb / o:.2f}x | {npy / o:.2f}x | {np.nanmean(row['ours']['V']):.5g} | "
              f"{np.nanmean(row['numba']['V']):.5g} | {met} |", flush=True)

    print()
    print("## multi model: step-loop throughput (static eps = 0.2, standard lattice)")
    print()
    print("| R | W | bead-updates/s | device bytes per bead |")
    print("|---|---|---|---|")
    sizes = [(4, 300, 400)] if args.quick else ([(1, 1000, 2000), (32, 1000, 2000)] if device == "cpu"
                                                 else [(1, 1000, 4000), (256, 1000, 4000), (1024, 1000, 4000)])
    for R, width, iterations in sizes:
        tp = throughput(R, width, iterations, device)
        print(f"| {R} | {width} | {tp['bead_updates_per_s']:.3g} | {tp['bytes_per_bead']:.0f} |", flush=True)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())

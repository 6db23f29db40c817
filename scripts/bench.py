"""Benchmarks: warpcrack against baselines run in the same process, reported as ratios.

    python scripts/bench.py            # full table (minutes)
    python scripts/bench.py --quick    # every path once on small sizes (CI: runs, not speed)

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
from warpcrack.analysis import replica_velocities, stationary_window
from warpcrack.config import run_settings as run_config
from warpcrack.device import select_device
from warpcrack.lattice import Lattice
from warpcrack.loading import StaticLoading
from warpcrack.models import SingleRelaxationModel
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
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())

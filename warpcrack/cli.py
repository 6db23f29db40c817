"""Command line: ``python -m warpcrack [+experiment=NAME] [key=value ...]`` (a Hydra app).

The Hydra entry point is a thin shell over :func:`run`, which takes a composed config and
an output folder, so tests, sweeps and launchers (which pickle the task function) call
the same code. Bad input stops before any compute with one line on stderr, exit code 2.
"""

from __future__ import annotations

import logging
import sys
from pathlib import Path

import hydra
import numpy as np
from omegaconf import DictConfig, OmegaConf

from .analysis import energy_release_rate, replica_velocities, stationary_window, velocity_scale
from .config import ConfigError, register_configs, validate
from .device import DeviceError, select_device
from .lattice import Lattice
from .loading import build_loading
from .models import build_model
from .simulation import NumericalInstabilityError, Simulation, StopReason
from .store import StoreError, ZarrWriter, open_results
from .threshold import find_threshold, format_threshold

log = logging.getLogger("warpcrack")

register_configs()

# conf/ lives beside the package at the repository top level (an editable install).
CONFIG_DIR = str(Path(__file__).resolve().parent.parent / "conf")


def run(cfg: DictConfig, output_dir: str | Path) -> dict:
    """Run one experiment into ``output_dir``; returns a summary with per-replica results."""
    validate(cfg)
    device = select_device(str(cfg.run.device))
    output_dir = Path(output_dir)
    output_dir.mkdir(parents=True, exist_ok=True)
    lattice = Lattice.from_config(cfg.lattice)
    model = build_model(cfg.model)
    loading = build_loading(cfg.load)

    sim = Simulation(model, lattice, loading, cfg.run, device)
    store_path = output_dir / cfg.output.store
    attrs = {
        "model": model.name,
        "protocol": loading.name,
        "device": device,
        "config": OmegaConf.to_container(cfg, resolve=True),
        "stop_reason_names": {int(s): s.name.lower() for s in StopReason},
        "nominal_step": sim.nominal_step,
        "stop_column": sim.stop_column,
        "units": {"length": "d (lattice spacing)", "time": "eta/E for d = 1", "velocity": "d per time unit"},
    }
    writer = ZarrWriter(store_path, loading.replica_count, (lattice.row_count, lattice.column_count), attrs,
                        loading.replica_coords(), flush_seconds=float(cfg.output.flush_seconds))
    sim.writers.append(writer)
    log.info("%s model, %s test, %d replicas on %s; step %.4g (stability limit %.4g)", model.name, loading.name,
             loading.replica_count, device, sim.nominal_step, model.stable_step())
    try:
        outcome = sim.run()
    except BaseException as exc:
        writer.fail(f"{exc.__class__.__name__}: {exc}")
        raise

    window = stationary_window(lattice.crack_length, sim.stop_column, lattice.height,
                               cfg.analysis.skip_start, cfg.analysis.skip_end)
    fits = replica_velocities(outcome.events, loading.replica_count, lattice.crack_row, lattice.crack_length,
                              window, cfg.analysis.min_points)
    velocity = np.array([f.velocity for f in fits])
    strain = loading.replica_coords()["strain"]
    per_replica = {
        "energy_release_rate": energy_release_rate(model.E, strain, lattice.sample_height),
        "velocity": velocity,
        "velocity_stderr": np.array([f.stderr for f in fits]),
        "velocity_points": np.array([f.points for f in fits], dtype=np.int32),
        "velocity_steadiness": np.array([f.steadiness for f in fits]),
        # the crack ran: it reached the stop column, or it was still running steadily at the time limit
        "propagated": (outcome.stop_reason == StopReason.REACHED_EDGE) | np.array([f.ok for f in fits], dtype=bool),
        "stop_reason": outcome.stop_reason.astype(np.int32),
        "final_time": outcome.final_time,
        "final_crack_length": outcome.final_crack_length.astype(np.int32),
    }
    writer.finish(per_replica, outcome.final_displacement, outcome.final_bonds)

    figures = []
    if cfg.output.plots:
        from .plots import standard_figures

        figures = standard_figures(open_results(store_path), output_dir)

    Vc = velocity_scale(model.E, model.eta, lattice.spacing)
    Gc = energy_release_rate(model.E, model.strain_critical, lattice.sample_height)
    summary = {
        "store": str(store_path),
        "figures": [str(f) for f in figures],
        "strain": strain,
        "G_over_Gc": per_replica["energy_release_rate"] / Gc,
        "velocity": velocity,
        "V_over_Vc": velocity / Vc,
        "stop_reason": [StopReason(int(s)).name.lower() for s in outcome.stop_reason],
        "wall_seconds": outcome.wall_seconds,
    }
    return summary


def format_table(summary: dict) -> str:
    lines = [f"{'strain':>8} {'G/G_c':>8} {'V':>11} {'V/V_c':>11}  stop"]
    for e, g, v, vv, s in zip(summary["strain"], summary["G_over_Gc"], summary["velocity"], summary["V_over_Vc"],
                              summary["stop_reason"]):
        lines.append(f"{e:8.4f} {g:8.4f} {v:11.6g} {vv:11.6g}  {s}")
    return "\n".join(lines)


@hydra.main(version_base="1.3", config_path=CONFIG_DIR, config_name="config")
def hydra_entry(cfg: DictConfig) -> dict:
    from hydra.core.hydra_config import HydraConfig

    output_dir = HydraConfig.get().runtime.output_dir
    try:
        if cfg.task == "threshold":
            validate(cfg)
            result = find_threshold(cfg, output_dir, run)
            (Path(output_dir) / "threshold.yaml").write_text(OmegaConf.to_yaml(OmegaConf.create(result)))
            print(format_threshold(result))
            print(f"results: {output_dir}")
            return result
        summary = run(cfg, output_dir)
    except (ConfigError, DeviceError, StoreError, NumericalInstabilityError) as exc:
        print(f"warpcrack: error: {exc}", file=sys.stderr)
        sys.exit(2)
    print(format_table(summary))
    print(f"results: {summary['store']}")
    for f in summary["figures"]:
        print(f"figure:  {f}")
    print(f"wall time: {summary['wall_seconds']:.1f} s")
    return summary


def main() -> None:
    hydra_entry()

"""task = curve (the default): V against eps (static) or the dynamic test's V(eps) and its bounds.

One simulation of every replica into one store, its analysis, and figures. The store's lock
is taken before the store is looked at; a complete store of the same config is the result,
a partial one resumes from its checkpoint (docs/ROBUSTNESS.md, "Crash safety").
"""

from __future__ import annotations

import logging
import shutil
from pathlib import Path

import numpy as np
from omegaconf import DictConfig, OmegaConf

from .. import config, interrupt
from ..analysis import (analyze_dynamic, critical_speeds, crack_velocity_scale, energy_release_rate, log_interpolate,
                        replica_velocities, stationary_window)
from ..device import select_device
from ..lattice import Lattice
from ..loading import build_loading
from ..models import build_model
from ..simulation import Simulation
from ..state import StopReason
from ..store import StoreError, StoreLock, ZarrWriter, check_resumable, open_results

NAME = "curve"
log = logging.getLogger("warpcrack")


def validate(cfg) -> None:
    """Nothing beyond the groups' checks (:func:`warpcrack.config.validate`): a curve reads only them."""


def report(summary: dict) -> None:
    print(format_table(summary, SCREEN_ROWS, summary.get("table")))
    print(f"results: {summary['store']}")
    for f in summary["figures"]:
        print(f"figure:  {f}")
    if summary.get("reused"):
        print("reused: the store was complete with this config (a new run needs its own directory)")
    else:
        print(f"wall time: {summary['wall_seconds']:.1f} s")


def run(cfg: DictConfig, output_dir: str | Path) -> dict:
    """Run one experiment into ``output_dir``; returns a summary with per-replica results.

    The store's lock is taken before the store is looked at. A complete store of the same
    config is the result (reused: a relaunched finished job, or a finished phase of a longer
    one); a partial one resumes from its checkpoint (docs/ROBUSTNESS.md, "Crash safety")."""
    config.validate(cfg)
    validate(cfg)
    device = select_device(str(cfg.run.device), verbose=bool(cfg.run.verbose))
    output_dir = Path(output_dir)
    try:
        output_dir.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise StoreError(f"{output_dir}: cannot create the run directory ({exc.strerror})") from None
    lattice = Lattice.from_config(cfg.lattice)
    model = build_model(cfg.model, cfg.vitrification)
    loading = build_loading(cfg.load)

    store_path = output_dir / cfg.output.store
    resolved = OmegaConf.to_container(cfg, resolve=True)
    with StoreLock(store_path):
        mode = check_resumable(store_path, resolved) if store_path.exists() else "new"
        if mode == "complete":
            log.info("%s is complete with this config: its results are reused", store_path)
            return _with_table(_summary_from_store(store_path, model, lattice), output_dir)
        sim = Simulation(model, lattice, loading, cfg.run, device)
        attrs = {
            "model": model.name,
            "protocol": loading.name,
            "device": device,
            "config": resolved,
            "stop_reason_names": {int(s): s.name.lower() for s in StopReason},
            "nominal_step": sim.nominal_step,
            "strain_tolerance": float(sim.strain_tolerance),  # the break band: a spring breaks at eps_c - this
            "stop_column": sim.stop_column,
        }
        if mode == "resume":  # a killed or interrupted run of this config: continue from its last checkpoint
            writer, checkpoint, events = ZarrWriter.resume(store_path, loading.replica_count,
                                                           flush_seconds=float(cfg.output.flush_seconds))
            sim.restore(checkpoint, events)
            log.info("resuming %s from its checkpoint at t = %s", store_path, np.round(checkpoint["state_time"], 4))
        else:
            if mode == "restart":  # killed before its first checkpoint: nothing to keep
                shutil.rmtree(store_path)
            writer = ZarrWriter(store_path, loading.replica_count, (lattice.row_count, lattice.column_count), attrs,
                                loading.replica_coords(), flush_seconds=float(cfg.output.flush_seconds))
        sim.writers.append(writer)
        log.info("%s model, %s test, %d replicas on %s; step %.4g (stability limit %.4g)", model.name, loading.name,
                 loading.replica_count, device, sim.nominal_step, model.stable_step())
        if loading.name == "dynamic":
            _report_critical_speeds(model, lattice, loading.speed)
        try:
            outcome = sim.run()
            if loading.name == "dynamic":
                summary = _finish_dynamic(cfg, model, lattice, loading, sim, outcome, writer, output_dir)
            else:
                summary = _finish_static(cfg, model, lattice, loading, sim, outcome, writer)
        except interrupt.RunInterrupted as exc:  # resumable: the driver left a checkpoint
            writer.interrupt(exc.signal_name)
            raise
        except BaseException as exc:  # never leave a store looking complete, or running, after an error
            writer.fail(f"{exc.__class__.__name__}: {exc}")
            raise
    figures = []
    if cfg.output.plots:
        from ..figure_process import standard_figures  # a prestarted child's, else drawn here

        figures = standard_figures(store_path, output_dir)
    summary.update({"store": str(store_path), "figures": [str(f) for f in figures], "protocol": loading.name,
                    "model": model.name, "stop_reason": [StopReason(int(s)).name.lower() for s in outcome.stop_reason],
                    "wall_seconds": outcome.wall_seconds})
    return _with_table(summary, output_dir)


def _with_table(summary: dict, output_dir: Path) -> dict:
    """The summary, with the whole table written to ``table.txt`` beside the store when it is longer
    than a screen (the console shows its head, tail and extremes: :func:`format_table`)."""
    if len(table_parts(summary)[1]) > SCREEN_ROWS:
        path = Path(output_dir) / "table.txt"
        path.write_text(format_table(summary) + "\n")
        summary["table"] = str(path)
    return summary


def _summary_from_store(store_path: Path, model, lattice) -> dict:
    """The summary :func:`run` returned when it wrote the complete store at ``store_path``."""
    ds = open_results(store_path)
    names = ds.attrs.get("summary_names") or {"per_replica": [], "attrs": []}
    if ds.attrs["protocol"] == "static":
        summary = _static_summary(model, lattice, ds["strain"].values, ds["energy_release_rate"].values,
                                  ds["velocity"].values)
    else:
        summary = {"speed": ds["speed"].values, **{k: ds[k].values for k in names["per_replica"]},
                   **{k: ds.attrs[k] for k in names["attrs"]}}
    stop_names = ds.attrs["stop_reason_names"]
    summary.update({"store": str(store_path), "figures": [], "protocol": ds.attrs["protocol"], "model": model.name,
                    "stop_reason": [stop_names[str(int(s))] for s in ds["stop_reason"].values], "wall_seconds": 0.0,
                    "reused": True})
    return summary


def _common_per_replica(outcome) -> dict:
    return {"stop_reason": outcome.stop_reason.astype(np.int32), "final_time": outcome.final_time,
            "final_crack_length": outcome.final_crack_length.astype(np.int32)}


def _finish_static(cfg, model, lattice, loading, sim, outcome, writer) -> dict:
    window = stationary_window(lattice.crack_length, sim.stop_column, lattice.height,
                               cfg.analysis.skip_start, cfg.analysis.skip_end)
    fits = replica_velocities(outcome.events, loading.replica_count, lattice.crack_row, lattice.crack_length,
                              window, cfg.analysis.min_points)
    velocity = fits.velocity
    strain = loading.replica_coords()["strain"]
    per_replica = {
        "energy_release_rate": energy_release_rate(model.E, strain, lattice.sample_height),
        "velocity": velocity,
        "velocity_stderr": fits.stderr,
        "velocity_points": fits.points.astype(np.int32),
        "velocity_steadiness": fits.steadiness,
        # the crack ran: it reached the stop column, or it was still running steadily at the time limit
        "propagated": (outcome.stop_reason == StopReason.REACHED_EDGE) | fits.ok,
        **_common_per_replica(outcome),
    }
    writer.finish(per_replica, outcome.final_displacement, outcome.final_bonds)
    return _static_summary(model, lattice, strain, per_replica["energy_release_rate"], velocity)


def _static_summary(model, lattice, strain, energy_release_rate_, velocity) -> dict:
    Vc = crack_velocity_scale(model.E, model.eta)  # V is in columns per time
    Gc = energy_release_rate(model.E, model.strain_critical, lattice.sample_height)
    return {"strain": strain, "G_over_Gc": energy_release_rate_ / Gc, "velocity": velocity, "V_over_Vc": velocity / Vc}


def _finish_dynamic(cfg, model, lattice, loading, sim, outcome, writer, output_dir) -> dict:
    from ..equilibrium import static_threshold  # scipy: a static run needs none

    epsilon_0 = static_threshold(lattice, model.strain_critical)
    result = analyze_dynamic(
        outcome.events, loading.speed, outcome.stop_reason, outcome.bulk_failure_time, height=lattice.height,
        spacing=lattice.spacing, crack_row=lattice.crack_row, crack_length=lattice.crack_length,
        stop_column=sim.stop_column, E=model.E, eta=model.eta, strain_critical=model.strain_critical,
        epsilon_0=epsilon_0, half_window=cfg.analysis.local_window, skip_start=cfg.analysis.skip_start,
        skip_end=cfg.analysis.skip_end, model=model.name)
    curve = result["curve"]
    extra = {f"curve_{k}": (("curve_point",), v) for k, v in curve.items()}
    if cfg.analysis.compare_static and curve["strain"].size:
        ref = _static_reference(cfg, curve["strain"], epsilon_0, Path(output_dir) / "static_reference")
        static_v = log_interpolate(curve["strain"], ref["strain"], ref["velocity"])
        extra.update({"static_strain": (("static_point",), ref["strain"]),
                      "static_velocity": (("static_point",), ref["velocity"]),
                      "curve_static_velocity": (("curve_point",), static_v),
                      "curve_deviation": (("curve_point",), curve["velocity"] / static_v - 1.0)})
        result["attrs"]["static_reference_clipped"] = ref["clipped"]  # strains moved out of the break band
    per_replica = {**result["per_replica"], "propagated": np.isfinite(result["per_replica"]["epsilon_min"]),
                   **_common_per_replica(outcome)}
    names = {"per_replica": sorted(result["per_replica"]), "attrs": sorted(result["attrs"])}  # to rebuild the summary
    writer.finish(per_replica, outcome.final_displacement, outcome.final_bonds, extra=extra,
                  attrs={**result["attrs"], "summary_names": names})
    return {"speed": loading.speed, **result["per_replica"], **result["attrs"]}


def _static_reference(cfg, strains: np.ndarray, epsilon_0: float, folder: Path) -> dict:
    """Static V at strains spanning the dynamic curve, on a narrower lattice (V does not depend on W).

    The grid is derived from the measured curve, whose top may lie inside the float32 break band
    below eps_c, where a static test is refused: it is clipped to the largest strain a static test
    accepts (:func:`warpcrack.config.clip_static_strains`), never refused, and the log says so."""
    lo = max(1.03 * epsilon_0, float(strains.min()))
    hi = max(float(strains.max()), lo * 1.01)
    grid, clipped = config.clip_static_strains(np.geomspace(lo, hi, cfg.analysis.static_points), cfg.lattice,
                                               cfg.model)
    if clipped:
        log.warning("static reference: %d of its strains (up to %.9g, from the dynamic curve) lie in the float32 "
                    "break band below eps_c; clipped to %.9g, the largest a static test resolves", clipped, hi,
                    grid.max())
    grid = np.unique(grid)  # clipped ends may coincide
    ref_cfg = OmegaConf.merge(cfg, {"load": {"protocol": "static", "strain": grid.tolist()},
                                    "lattice": {"width": min(cfg.lattice.width, cfg.analysis.static_width)},
                                    "output": {"plots": False}})
    log.info("static reference: %d strains in [%.4f, %.4f] on W = %d", grid.size, grid.min(), grid.max(),
             ref_cfg.lattice.width)
    summary = run(ref_cfg, folder)
    return {"strain": np.asarray(summary["strain"]), "velocity": np.asarray(summary["velocity"]),
            "clipped": clipped}


def _report_critical_speeds(model, lattice, speeds) -> None:
    u_c, u_cm = critical_speeds(model.E, model.eta, lattice.spacing, lattice.height)
    relevant, label = (u_cm, "U_c,m = U_c / N") if model.name == "multi" else (u_c, "U_c = E d / eta")
    print(f"U_c = E d / eta = {u_c:.4g}   U_c,m = U_c / N = {u_cm:.4g}   ({model.name} model: {label} applies)")
    for u in speeds:
        if u > 0.1 * relevant:
            log.warning("U = %.4g is not well below %s = %.4g (U / U_crit = %.3g): the dynamic V(eps) will "
                        "deviate from the static one", u, label.split(" =")[0], relevant, u / relevant)


SCREEN_ROWS = 40  # a table of more replicas is printed as its head, tail and extremes


def table_parts(summary: dict) -> tuple[str, list[str], list[str], np.ndarray]:
    """(header, a row per replica, the notes below, [R] float64 the value whose extremes are shown:
    V for a static test, eps_min for a dynamic one)."""
    if summary["protocol"] == "dynamic":
        ratio = "U/U_c,m" if summary["model"] == "multi" else "U/U_c"
        header = f"{'U':>9} {ratio:>8} {'eps_min':>8} {'eps_max':>8} {'Delta_min':>9} {'Delta_max':>9}  stop"
        rows, marks = [], set()
        for k, u in enumerate(summary["speed"]):
            mark = " "
            if not summary["epsilon_max_observed"][k]:
                mark = "*" if summary["stop_reason"][k] == "reached_edge" else "+"
            marks.add(mark)
            rows.append(f"{u:9.4g} {summary['relevant_speed_ratio'][k]:8.4g} {summary['epsilon_min'][k]:8.4f} "
                        f"{summary['epsilon_max'][k]:7.4f}{mark} {summary['delta_min'][k]:9.4f} "
                        f"{summary['delta_max'][k]:9.4f}  {summary['stop_reason'][k]}")
        notes = []
        if "*" in marks:
            notes.append("* no bulk failure seen (the tip reached the edge first): eps_max = eps_c is the bound the "
                         "breaking rule implies, not a measurement; a wider lattice observes it")
        if "+" in marks:
            notes.append("+ no bulk failure before the run stopped (time limit or arrest): eps_max = eps_c is implied, "
                         "not measured; raise run.max_time or load.strain_cap")
        notes.append(f"eps_0 (static, eps_c/K) = {summary['epsilon_0']:.4f};  fits Delta = c2 U/U_c,m over all U:  "
                     f"c2(min) = {summary['c2_min']:.3f} +- {summary['c2_min_stderr']:.3f},  "
                     f"c2(max) = {summary['c2_max']:.3f} +- {summary['c2_max_stderr']:.3f}")
        notes.append(f"  over U/U_c,m <= {summary['linear_regime']}:  "
                     f"c2(min) = {summary['c2_min_linear']:.3f} +- {summary['c2_min_linear_stderr']:.3f},  "
                     f"c2(max) = {summary['c2_max_linear']:.3f} +- {summary['c2_max_linear_stderr']:.3f}")
        return header, rows, notes, np.asarray(summary["epsilon_min"], dtype=np.float64)
    header = f"{'strain':>8} {'G/G_c':>8} {'V':>11} {'V/V_c':>11}  stop"
    rows = [f"{e:8.4f} {g:8.4f} {v:11.6g} {vv:11.6g}  {s}" for e, g, v, vv, s in
            zip(summary["strain"], summary["G_over_Gc"], summary["velocity"], summary["V_over_Vc"],
                summary["stop_reason"])]
    return header, rows, [], np.asarray(summary["velocity"], dtype=np.float64)


def format_table(summary: dict, screen_rows: int | None = None, full_table: str | None = None) -> str:
    """The table of the run. With more than ``screen_rows`` replicas: its first and last rows, the rows
    of the extremes (fastest and slowest V; lowest and highest eps_min), and where the whole one is."""
    header, rows, notes, key = table_parts(summary)
    if screen_rows is None or len(rows) <= screen_rows:
        return "\n".join([header, *rows, *notes])
    part = screen_rows // 4
    shown = [header, *rows[:part], f"{'...':>8}  ({len(rows) - 2 * part} more rows)", *rows[-part:]]
    finite = np.flatnonzero(np.isfinite(key))
    if finite.size:
        label = ("V", "fastest", "slowest") if summary["protocol"] == "static" else ("eps_min", "highest", "lowest")
        high, low = finite[np.argmax(key[finite])], finite[np.argmin(key[finite])]
        shown += [f"{label[1]} {label[0]}:", rows[high], f"{label[2]} {label[0]}:", rows[low]]
    measured = np.count_nonzero(np.isfinite(key))
    shown.append(f"{len(rows)} replicas, {measured} with a finite {'V' if summary['protocol'] == 'static' else 'eps_min'}"
                 + (f"; the whole table: {full_table}" if full_table else ""))
    return "\n".join([*shown, *notes])

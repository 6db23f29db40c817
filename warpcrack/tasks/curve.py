"""task = curve (the default): V against eps (static) or the dynamic test's V(eps) and its bounds.

One simulation of every replica into one store, its analysis, and figures. The store's lock
is taken before the store is looked at; a complete store of the same config is the result,
a partial one resumes from its checkpoint (docs/ROBUSTNESS.md, "Crash safety").

With ``run.workers`` above 1 (or ``auto`` on a large run) the replicas are sharded across worker
processes (:mod:`warpcrack.shards`) and merged into the same store, bitwise; with ``run.shard=K``
a job runs only shard K (a Slurm array), and ``python -m warpcrack.merge`` joins the shards.
"""

from __future__ import annotations

import logging
import shutil
from pathlib import Path

import numpy as np
from omegaconf import DictConfig, OmegaConf

from .. import config, shards
from ..analysis import (analyze_dynamic, critical_speeds, crack_velocity_scale, energy_release_rate, log_interpolate,
                        replica_velocities, stationary_window)
from ..device import first_device, select_device
from ..lattice import Lattice
from ..loading import build_loading
from ..models import build_model
from ..progress import Bar, Progress, ShardBars
from ..recording import recording, store_mode
from ..simulation import Simulation
from ..state import StopReason
from ..store import StoreError, StoreLock, ZarrWriter, open_results
from ..timing import Phases

NAME = "curve"
log = logging.getLogger("warpcrack")


def validate(cfg) -> None:
    """Nothing beyond the groups' checks (:func:`warpcrack.config.validate`): a curve reads only them."""


def report(summary: dict) -> None:
    if "shard" in summary:
        s = summary["shard"]
        print(f"shard {s['index']} of {s['count']} complete: {summary['store']}")
        print("when every shard is complete, make the run's one store: python -m warpcrack.merge SWEEP_DIR")
        return
    print(format_table(summary, SCREEN_ROWS, summary.get("table")))
    print(f"results: {summary['store']}")
    for f in summary["figures"]:
        print(f"figure:  {f}")
    if summary.get("reused"):
        print("reused: the store was complete with this config (a new run needs its own directory)")


def run(cfg: DictConfig, output_dir: str | Path, phases: Phases | None = None) -> dict:
    """Run one experiment into ``output_dir``; returns a summary with per-replica results.

    The store's lock is taken before the store is looked at. A complete store of the same
    config is the result (reused: a relaunched finished job, or a finished phase of a longer
    one); a partial one resumes from its checkpoint (docs/ROBUSTNESS.md, "Crash safety"), in one
    process or in the shards it started with. ``phases``: where the seconds of each phase go."""
    config.validate(cfg)
    validate(cfg)
    phases = phases if phases is not None else Phases()
    output_dir = Path(output_dir)
    try:
        output_dir.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise StoreError(f"{output_dir}: cannot create the run directory ({exc.strerror})") from None
    with phases.phase("set-up"):
        from .. import kernel_cache

        kernel_cache.configure(cfg.run.kernel_cache)
        lattice = Lattice.from_config(cfg.lattice)
        model = build_model(cfg.model, cfg.vitrification)
        loading = build_loading(cfg.load)
        resolved = OmegaConf.to_container(cfg, resolve=True)
    if cfg.run.shard is not None:  # a job of a sharded sweep: this shard only (python -m warpcrack.merge joins them)
        return _run_one_shard(cfg, resolved, loading, lattice, output_dir, phases)
    store_path = output_dir / cfg.output.store
    with StoreLock(store_path):
        mode = store_mode(store_path, resolved)
        if mode == "complete":
            log.info("%s is complete with this config: its results are reused", store_path)
            shutil.rmtree(output_dir / shards.FOLDER, ignore_errors=True)  # a merge killed before its clean-up
            return _with_table(_summary_from_store(store_path, model, lattice), output_dir)
        plan = None if mode == "resume" else _plan(cfg, loading, lattice, output_dir)  # a checkpoint: one process
        if plan is not None:
            if mode == "restart":  # a merge cut short: the shards hold the run
                shutil.rmtree(store_path)
            summary, outcome = _run_sharded(cfg, resolved, model, lattice, loading, plan, store_path, output_dir,
                                            phases)
        else:
            with phases.phase("set-up"):
                device = select_device(first_device(cfg.run.device), verbose=bool(cfg.run.verbose))
            sim = Simulation(model, lattice, loading, cfg.run, device, phases=phases)  # adds set-up and compile
            log.info("%s model, %s test, %d replicas on %s; step %.4g (stability limit %.4g)", model.name,
                     loading.name, loading.replica_count, device, sim.nominal_step, model.stable_step())
            if loading.name == "dynamic":
                _report_critical_speeds(model, lattice, loading.speed)
            with recording(store_path, mode, sim, resolved, device, float(cfg.output.flush_seconds)) as writer:
                outcome = sim.run()
                summary = _finish(cfg, model, lattice, loading, sim.stop_column, outcome, writer, output_dir, phases)
    return finished_summary(cfg, summary, outcome, model, loading, store_path, output_dir, phases)


def finished_summary(cfg, summary: dict, outcome, model, loading, store_path: Path, output_dir: Path,
                     phases: Phases) -> dict:
    """A run's summary once its store is complete: its figures drawn, what it was, and the whole table
    written beside the store when it is longer than a screen."""
    figures = []
    if cfg.output.plots:
        from ..figure_process import standard_figures  # a prestarted child's, else drawn here

        with phases.phase("figures"):
            figures = standard_figures(store_path, output_dir)
    summary.update({"store": str(store_path), "figures": [str(f) for f in figures], "protocol": loading.name,
                    "model": model.name, "stop_reason": [StopReason(int(s)).name.lower() for s in outcome.stop_reason],
                    "wall_seconds": outcome.wall_seconds, "phases": phases.seconds})
    with phases.phase("report"):
        return _with_table(summary, output_dir)


def _finish(cfg, model, lattice, loading, stop_column: int, outcome, writer, output_dir, phases: Phases) -> dict:
    if loading.name == "dynamic":
        return _finish_dynamic(cfg, model, lattice, loading, stop_column, outcome, writer, output_dir, phases)
    return _finish_static(cfg, model, lattice, loading, stop_column, outcome, writer, phases)


# -- sharded runs (warpcrack/shards.py) ---------------------------------------------------------------------

def _plan(cfg, loading, lattice, output_dir: Path):
    """The shards of this run: those it started with (a relaunch), else run.workers' (None: one process)."""
    plan = shards.saved_plan(output_dir)
    if plan is not None:
        return plan
    devices = shards.device_list(cfg.run.device, verbose=bool(cfg.run.verbose))
    count = shards.shard_count(cfg.run.workers, loading.replica_count, lattice.row_count * lattice.column_count,
                               devices)
    if count == 1:
        return None
    plan = shards.Plan.dealt(loading.replica_count, count, devices)
    shards.save_plan(output_dir, plan)
    return plan


def _run_sharded(cfg, resolved, model, lattice, loading, plan, store_path: Path, output_dir: Path, phases: Phases):
    """Every shard of ``plan`` in its worker (resumed where it stopped), then the merge into ``store_path``."""
    span = max(lattice.column_count - 1 - int(cfg.run.edge_margin) - lattice.crack_length, 1)
    log.info("%s model, %s test, %d replicas in %d shards on %s", model.name, loading.name, loading.replica_count,
             plan.count, ", ".join(dict.fromkeys(plan.devices)))
    if loading.name == "dynamic":
        _report_critical_speeds(model, lattice, loading.speed)
    bars = ShardBars(Bar() if cfg.run.progress else Progress(), plan.count, loading.replica_count * span,
                     f"{model.name}/{loading.name}")
    try:
        with phases.phase("shards"):
            slowest = shards.run_all(resolved, plan, output_dir, bars)
    finally:
        bars.close()
    phases.merge({k: v for k, v in slowest.items()}, prefix="shard ")
    stores = [plan.store(output_dir / shards.FOLDER, k) for k in range(plan.count)]
    summary, outcome = merge_run(cfg, resolved, model, lattice, loading, stores, store_path, output_dir, phases)
    shutil.rmtree(output_dir / shards.FOLDER, ignore_errors=True)  # the merged store holds everything now
    return summary, outcome


def merge_run(cfg, resolved: dict, model, lattice, loading, stores: list[Path], store_path: Path, output_dir: Path,
              phases: Phases):
    """The complete shard stores ``stores`` merged into the run's store at ``store_path`` (bitwise the store one
    process writes), then its analysis: (summary, outcome). The caller holds the store's lock."""
    with phases.phase("merge"):
        merged = shards.merge(stores)
        writer = ZarrWriter(store_path, loading.replica_count, (lattice.row_count, lattice.column_count),
                            {**merged.attrs, "config": resolved}, loading.replica_coords(),
                            flush_seconds=float(cfg.output.flush_seconds))
    try:
        with phases.phase("merge"):
            writer.append(merged.time, merged.crack_length, merged.store_events, merged.sample_events)
        summary = _finish(cfg, model, lattice, loading, int(merged.attrs["stop_column"]), merged.outcome, writer,
                          output_dir, phases)
    except BaseException as exc:  # never leave a store looking complete after an error; the shards stay
        writer.fail(f"{exc.__class__.__name__}: {exc}")
        raise
    return summary, merged.outcome


def _run_one_shard(cfg, resolved, loading, lattice, output_dir: Path, phases: Phases) -> dict:
    """A job of a sharded sweep (``run.shard=K`` of ``run.workers`` shards): shard K into ``output_dir``."""
    count = int(cfg.run.workers)
    devices = shards.device_list(cfg.run.device, bool(cfg.run.verbose))
    plan = shards.Plan.dealt(loading.replica_count, count, devices)
    store = plan.store(output_dir, int(cfg.run.shard))
    phases.merge(shards.run_shard(resolved, int(cfg.run.shard), plan, store,
                                  Bar() if cfg.run.progress else Progress()))
    return {"shard": {"index": int(cfg.run.shard), "count": count}, "store": str(store), "phases": phases.seconds}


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


def _finish_static(cfg, model, lattice, loading, stop_column: int, outcome, writer, phases: Phases) -> dict:
    window = stationary_window(lattice.crack_length, stop_column, lattice.height,
                               cfg.analysis.skip_start, cfg.analysis.skip_end)
    with phases.phase("analysis"):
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
        # the crack ran: it reached the stop column, was stopped as steady, or ran steadily to the time limit
        "propagated": np.isin(outcome.stop_reason, (StopReason.REACHED_EDGE, StopReason.STEADY)) | fits.ok,
        **_common_per_replica(outcome),
    }
    with phases.phase("store"):
        writer.finish(per_replica, outcome.final_displacement, outcome.final_bonds)
    return _static_summary(model, lattice, strain, per_replica["energy_release_rate"], velocity)


def _static_summary(model, lattice, strain, energy_release_rate_, velocity) -> dict:
    Vc = crack_velocity_scale(model.E, model.eta)  # V is in columns per time
    Gc = energy_release_rate(model.E, model.strain_critical, lattice.sample_height)
    return {"strain": strain, "G_over_Gc": energy_release_rate_ / Gc, "velocity": velocity, "V_over_Vc": velocity / Vc}


def _finish_dynamic(cfg, model, lattice, loading, stop_column: int, outcome, writer, output_dir,
                    phases: Phases) -> dict:
    from ..equilibrium import static_threshold  # scipy: a static run needs none

    with phases.phase("analysis"):
        epsilon_0 = static_threshold(lattice, model.strain_critical)
        result = analyze_dynamic(
            outcome.events, loading.speed, outcome.stop_reason, outcome.bulk_failure_time, height=lattice.height,
            spacing=lattice.spacing, crack_row=lattice.crack_row, crack_length=lattice.crack_length,
            stop_column=stop_column, E=model.E, eta=model.eta, strain_critical=model.strain_critical,
            epsilon_0=epsilon_0, half_window=cfg.analysis.local_window, skip_start=cfg.analysis.skip_start,
            skip_end=cfg.analysis.skip_end, model=model.name)
    curve = result["curve"]
    extra = {f"curve_{k}": (("curve_point",), v) for k, v in curve.items()}
    if cfg.analysis.compare_static and curve["strain"].size:
        with phases.phase("static reference"):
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
    with phases.phase("store"):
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
                                    "output": {"plots": False},
                                    # a few replicas on a narrow lattice: as many workers as that pays for
                                    "run": {"workers": "auto", "shard": None}})
    log.info("static reference: %d strains in [%.4f, %.4f] on W = %d", grid.size, grid.min(), grid.max(),
             ref_cfg.lattice.width)
    summary = run(ref_cfg, folder)
    return {"strain": np.asarray(summary["strain"]), "velocity": np.asarray(summary["velocity"]),
            "clipped": clipped}


def _report_critical_speeds(model, lattice, speeds) -> None:
    u_c, u_cm = critical_speeds(model.E, model.eta, lattice.spacing, lattice.height)
    relevant, label = (u_cm, "U_c,m = U_c / N") if model.name == "multi" else (u_c, "U_c = E d / eta")
    print(f"U_c = E d / eta = {u_c:.4g}   U_c,m = U_c / N = {u_cm:.4g}   ({model.name} model: {label} applies)")
    fast = np.asarray(speeds)[np.asarray(speeds) > 0.1 * relevant]
    name = label.split(" =")[0]
    if fast.size == 1:
        log.warning("U = %.4g is not well below %s = %.4g (U / U_crit = %.3g): the dynamic V(eps) will deviate "
                    "from the static one", fast[0], name, relevant, fast[0] / relevant)
    elif fast.size:  # one line for a sweep, not one per replica
        log.warning("%d of the %d speeds (U = %.4g to %.4g) are not well below %s = %.4g (U / U_crit up to %.3g): "
                    "their dynamic V(eps) will deviate from the static one", fast.size, np.size(speeds), fast.min(),
                    fast.max(), name, relevant, fast.max() / relevant)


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

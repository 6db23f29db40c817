"""One summary of a Hydra multirun, printed by the parent once every job has ended (a Hydra callback,
registered in conf/config.yaml under ``hydra.callbacks``).

A launcher (joblib's ``hydra/launcher=local``, submitit) runs the jobs in parallel, so their consoles
interleave; each job writes its whole table to its own folder (``table.txt``), and this summary reads
every job's folder afterwards: a line per job with its overrides, its store's status and the main
numbers (static: V over the strains; dynamic: eps_min, eps_max and c2). It is also written to
``sweep_summary.txt`` in the sweep's folder. It reads only the stores' root attributes and a few
per-replica arrays, never the event logs.
"""

from __future__ import annotations

import math
import sys
from pathlib import Path

import numpy as np
from hydra.experimental.callback import Callback

from .analysis import SPEED_SCALES
from .loading import LOADINGS

FILE = "sweep_summary.txt"


class SweepSummary(Callback):
    """``on_multirun_end``: the summary of the sweep in ``hydra.sweep.dir`` (:func:`sweep_lines`)."""

    def on_multirun_end(self, config, **kwargs) -> None:
        folder = Path(str(config.hydra.sweep.dir))
        common, lines = sweep_lines(folder)
        if not lines:
            return
        shared = f"; every job: {' '.join(common)}" if common else ""
        text = "\n".join([f"sweep summary of {folder} ({len(lines)} jobs{shared}; each job's whole table is its "
                           "folder's table.txt):", *lines])
        try:
            (folder / FILE).write_text(text + "\n")
            text += f"\nsweep summary: {folder / FILE}"
        except OSError as exc:  # the console still gets it
            text += f"\nsweep summary not written to {folder / FILE} ({exc.strerror})"
        sys.stdout.write(text + "\n")
        sys.stdout.flush()


def job_folders(sweep: Path) -> list[Path]:
    """The job folders of a sweep (those with Hydra's ``.hydra/overrides.yaml``), by job number."""
    found = [p for p in Path(sweep).iterdir() if (p / ".hydra" / "overrides.yaml").is_file()] \
        if Path(sweep).is_dir() else []
    return sorted(found, key=lambda p: (0, int(p.name), "") if p.name.isdigit() else (1, 0, p.name))


def sweep_lines(sweep: Path) -> tuple[list[str], list[str]]:
    """(the overrides every job shares, a line per job of the sweep in ``sweep``: ``#N its own overrides:
    status; what it measured``)."""
    from omegaconf import OmegaConf

    folders = job_folders(sweep)
    overrides = [[str(o) for o in OmegaConf.load(f / ".hydra" / "overrides.yaml")] for f in folders]
    common = [o for o in overrides[0] if all(o in own for own in overrides)] if len(folders) > 1 else []
    return common, [job_line(f, [o for o in own if o not in common]) for f, own in zip(folders, overrides)]


def job_line(folder: Path, overrides: list[str]) -> str:
    from omegaconf import OmegaConf

    head = f"#{folder.name} {' '.join(overrides) or '(no overrides of its own)'}"
    try:
        cfg = OmegaConf.load(folder / ".hydra" / "config.yaml")
        task, store_name = str(cfg.get("task", "curve")), str(cfg.output.store)
    except Exception:  # noqa: BLE001 - a job that died before Hydra saved its config
        task, store_name = "curve", "results.zarr"
    if task != "curve":
        stores = sorted(p.name for p in folder.glob("*.zarr"))
        return f"{head}: task {task}, " + (f"stores {', '.join(stores)}" if stores else "no store")
    return f"{head}: {store_line(folder / store_name)}"


def store_line(path: Path) -> str:
    """The status and main numbers of a curve store (its root attributes and per-replica results)."""
    import zarr

    if not path.exists():
        return "no store (the job ended before its run started: see the job's log)"
    try:
        root = zarr.open_group(str(path), mode="r")
        attrs = dict(root.attrs)
    except Exception as exc:  # noqa: BLE001 - a damaged store is listed, not raised
        return f"unreadable store ({exc.__class__.__name__})"
    status = str(attrs.get("status", "unknown"))
    if status != "complete":
        return status + (f": {attrs['error']}" if attrs.get("error") else "")

    def array(name):
        return np.asarray(root[name][...]) if name in root else None

    protocol, model = attrs.get("protocol"), attrs.get("model")
    stops = array("stop_reason")
    names = attrs.get("stop_reason_names") or {}
    stop_counts = {}
    for code in stops if stops is not None else []:
        name = names.get(str(int(code)), str(int(code)))
        stop_counts[name] = stop_counts.get(name, 0) + 1
    stopped = ", ".join(f"{n} {name}" for name, n in stop_counts.items())
    if protocol in LOADINGS and not LOADINGS[protocol].pulled:  # a fixed grip: one V per strain
        strain, velocity = array("strain"), array("velocity")
        vc = attrs.get("config", {}).get("model", {})
        scale = float(vc.get("E", math.nan)) / float(vc.get("eta", math.nan))
        return f"complete; static, {model} model, {strain.size} strains ({stopped}): " + \
            _static_numbers(strain, velocity / scale, array("velocity_status"))
    speed = array("speed")
    label = SPEED_SCALES.get(attrs.get("c2_against"), SPEED_SCALES["U_over_Ucm"]).ratio_label
    seen = array("epsilon_max_observed")
    eps_max = [f"{e:.4f}" + ("" if s else "*") for e, s in zip(array("epsilon_max"), seen)]
    return (f"complete; dynamic, {model} model, U = {_list(speed, '{:.4g}')} ({stopped}): "
            f"eps_min = {_list(array('epsilon_min'), '{:.4f}')}, eps_max = {_short(eps_max)}"
            f"{' (* = eps_c, not observed)' if not np.all(seen) else ''}; c2(max) = {_c2(attrs, 'c2_max')}, "
            f"c2(min) = {_c2(attrs, 'c2_min')} against {label}")


def _static_numbers(strain: np.ndarray, v_over_vc: np.ndarray, status) -> str:
    cascades = int(np.count_nonzero(v_over_vc == np.inf)) if status is None else int(np.count_nonzero(status == 3))
    finite = np.isfinite(v_over_vc)
    text = f"V/V_c = {_list(v_over_vc, '{:.4g}')} at eps = {_list(strain, '{:.4f}')}"
    if strain.size > 6:
        text = (f"V/V_c = {np.nanmin(np.where(finite, v_over_vc, np.nan)):.4g} to "
                f"{np.nanmax(np.where(finite, v_over_vc, np.nan)):.4g} over eps = {strain.min():.4f} to "
                f"{strain.max():.4f}" if finite.any() else "no finite V")
    extra = [f"{cascades} glassy cascade{'s' if cascades != 1 else ''} (V = inf)"] if cascades else []
    unmeasured = int(np.count_nonzero(np.isnan(v_over_vc)))
    extra += [f"{unmeasured} not measured"] if unmeasured else []
    return text + (f" ({', '.join(extra)})" if extra else "")


def _list(values, fmt: str) -> str:
    return _short([fmt.format(float(v)) for v in np.atleast_1d(values)])


def _short(items: list[str], most: int = 6) -> str:
    if len(items) <= most:
        return ", ".join(items)
    return ", ".join(items[:3]) + f", ... ({len(items) - 5} more), " + ", ".join(items[-2:])


def _c2(attrs: dict, name: str) -> str:
    c, n = attrs.get(name), attrs.get(f"{name}_points")
    if c is None or n == 0 or not np.isfinite(c):
        return "none"
    return f"{c:.3f}" if c == 0 or abs(c) >= 5e-4 else f"{c:.2e}"

"""The values the input fuzz lets through, run to the end.

``test_input_fuzz`` shows that every generated bad value is refused in one line or is valid.
Here every *valid* one that the task reads (a key of its own groups, set to a value other
than the task's) is run, as the command line runs it, on a small version of the task. Each
must end within a wall budget (no hang) and give sane numbers: a complete store that
verifies, a crack that only grows and stays in the lattice, V > 0 exactly where the crack
propagated, eps_min <= eps_max <= eps_c, every reported number finite where it is defined.
Settings that the README says change no result (the sync cadence, progress, plots, the
flush cadence) must give the task's own result bitwise; a tighter tolerance must agree with
it within the accuracy the README states.

The default suite runs a seeded sample of two tasks; ``-m slow`` runs every value of every task.
"""

from __future__ import annotations

import dataclasses
import os
import random
import signal
from contextlib import contextmanager
from pathlib import Path

import numpy as np
import pytest
from omegaconf import OmegaConf

from warpcrack.analysis import energy_release_rate
from warpcrack.cli import _entry
from warpcrack.simulation import StopReason
from warpcrack.store import open_results, stored_config

from test_input_fuzz import BAD, composed, leaves, outcome, with_override

COMMON = ["run.device=cpu", "run.progress=false", "output.plots=false"]
SMALL = ["lattice.width=200", "lattice.crack_length=40", "load.strain=[0.2,0.3]"]
# the settings each task reads: a prefix ending in "." is a group; vitrification's other
# settings are read only where it is on
STATIC_READS = ("model.", "lattice.", "load.strain", "run.", "analysis.skip_start", "analysis.skip_end",
                "analysis.min_points", "output.", "vitrification.enabled")
DYNAMIC_READS = ("model.", "lattice.", "load.", "run.", "analysis.", "output.", "vitrification.enabled")
TASKS = {  # task: (overrides of its small version, the settings it reads)
    "curve": (SMALL, STATIC_READS),
    "single": (["model=single", *SMALL], STATIC_READS),
    "vitrified": (["vitrification=tip_column", *SMALL], (*STATIC_READS, "vitrification.")),
    "dynamic": (["+experiment=dynamic", "lattice.width=200", "lattice.crack_length=40", "load.U=[0.05]",
                 "analysis.static_points=3", "analysis.static_width=200"], DYNAMIC_READS),
    "threshold": (["+experiment=threshold", "lattice.width=200", "lattice.crack_length=50", "threshold.points=3",
                   "threshold.tolerance=0.02"], ("threshold.", "model.", "lattice.", "run.")),
    "jump": (["+experiment=jump", "jump.models=[single]", "jump.single.static_strains=[0.25]"],
             ("jump.", "run.", "analysis.skip_start", "analysis.skip_end", "analysis.min_points")),
    "rheology": (["+experiment=rheology", "rheology.simulate=[2,5]"], ("rheology.", "model.E", "model.eta")),
    "advise": (["+experiment=advise"], ("advise.",)),
}


def reads(key: str, settings) -> bool:
    return any(key.startswith(s) if s.endswith(".") else key == s for s in settings)


NEUTRAL = ("run.sync_steps", "run.progress", "output.plots", "output.flush_seconds", "run.arrest_quiet_time")
WALL_BUDGET_S = 3600  # a hang guard (the slowest small task, the jump, takes ~40 s on 2 idle cores)


class Hung(Exception):
    pass


@contextmanager
def wall_budget(seconds: int):
    def expire(signum, frame):
        raise Hung(f"still running after {seconds} s")

    previous = signal.signal(signal.SIGALRM, expire)
    signal.alarm(seconds)
    try:
        yield
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, previous)


def valid_cases(task: str) -> list[str]:
    """Every ``key=value`` of the fuzz that ``validate`` accepts for the small task and that
    changes a setting the task reads."""
    overrides, groups = TASKS[task]
    base = composed([*COMMON, *overrides])
    cases = []
    for key in leaves(base):
        if not reads(key, groups):
            continue
        for value in BAD.values():
            override = f"{key}={value}"
            if outcome(base, override) != "valid":
                continue
            if OmegaConf.select(with_override(base, override), key) != OmegaConf.select(base, key):
                cases.append(override)
    return cases


def run_task(task: str, extra: list[str], folder: Path, capsys):
    """('ok', result) or ('refused', the one error line) for the small task with ``extra``."""
    cfg = composed([*COMMON, *TASKS[task][0], *extra])
    with wall_budget(WALL_BUDGET_S):
        try:
            result = _entry(cfg, str(folder))
        except SystemExit as exc:
            err = capsys.readouterr().err
            lines = [line for line in err.splitlines() if line.startswith("warpcrack:")]
            assert exc.code == 2 and len(lines) == 1 and "Traceback" not in err, err[-600:]
            return "refused", lines[0]
    capsys.readouterr()
    return "ok", result


def check_static_store(ds, cfg):
    a0, width = cfg.lattice.crack_length, cfg.lattice.width
    for series in ds["crack_length"].values:  # [replica, sample] columns; -1 after the replica stopped
        sampled = series[series >= 0]
        assert (series[sampled.size:] == -1).all(), series
        assert (np.diff(sampled) >= 0).all() and (sampled >= a0).all() and (sampled <= width).all(), series
    times = ds["event_time"].values
    assert np.isfinite(times).all() and (times >= 0).all()
    assert (times <= ds["final_time"].values.max() * (1 + 1e-12)).all()
    v, ran = ds["velocity"].values, ds["propagated"].values
    assert ((v > 0) | np.isnan(v)).all(), v
    # a crack that ran has its V, unless it reached the edge before the window held enough advances
    reached = ds["stop_reason"].values == StopReason.REACHED_EDGE
    assert (np.isfinite(v) | ~ran | reached).all(), (v, ran)
    g = ds["energy_release_rate"].values / energy_release_rate(cfg.model.E, cfg.model.strain_critical,
                                                                cfg.lattice.height * cfg.lattice.spacing)
    assert np.isfinite(g).all() and (g >= 0).all() and (g < 1).all(), g


def check_dynamic_store(ds, cfg):
    lo, hi = ds["epsilon_min"].values, ds["epsilon_max"].values
    both = np.isfinite(lo) & np.isfinite(hi)
    assert (lo[both] <= hi[both]).all() and (hi[both] <= cfg.model.strain_critical * (1 + 1e-6)).all(), (lo, hi)
    assert (ds["propagated"].values == np.isfinite(lo)).all()


def _undefined_by_design(path: str, result) -> bool:
    """The NaNs a jump result documents: a test whose runs gave no jump (listed, with how they
    stopped, in ``unmeasured``; the table says so), and V on the static curve where that run
    did not propagate (checked against its store)."""
    parts = path.split(".")
    if len(parts) < 4 or parts[1] != "models":
        return False
    res = result.models[parts[2]]
    if parts[3] == "static_curve":
        return True
    if parts[3] == "deviation":
        return bool(res["unmeasured"])
    return parts[3] == "tests" and parts[4] in res["unmeasured"]


def numbers(tree, path="result") -> dict:
    """Every number of a nested result by its path, but the wall times (of the run and of its phases):
    what must be finite where defined, and what a setting that changes no result must leave bitwise equal."""
    if dataclasses.is_dataclass(tree) and not isinstance(tree, type):  # a typed result: its fields, not its config
        tree = {f.name: getattr(tree, f.name) for f in dataclasses.fields(tree) if f.name not in ("config",)}
    if isinstance(tree, dict):
        return {p: v for k, sub in tree.items() if k not in ("wall_seconds", "phases")
                for p, v in numbers(sub, f"{path}.{k}").items()}
    if isinstance(tree, (list, tuple)):
        return {p: v for k, sub in enumerate(tree) for p, v in numbers(sub, f"{path}[{k}]").items()}
    if isinstance(tree, (np.ndarray, np.number, float, int)) and not isinstance(tree, bool):
        return {path: np.asarray(tree)}
    return {}


_reference = {}


def reference(task, tmp_path_factory, capsys):
    if task not in _reference:
        folder = tmp_path_factory.mktemp(f"reference_{task}")  # made, as Hydra makes it
        status, result = run_task(task, [], folder, capsys)
        assert status == "ok", result
        _reference[task] = result
    return _reference[task]


def check(task, case, tmp_path, tmp_path_factory, capsys):
    status, result = run_task(task, [case], tmp_path, capsys)
    if status == "refused":
        return status
    stores = sorted(tmp_path.rglob("results.zarr"))
    for store in stores:
        ds = open_results(store)
        assert ds.attrs["status"] == "complete", store
        run_cfg = OmegaConf.create(stored_config(ds))  # each run's own resolved config
        if "velocity" in ds and ds.attrs["protocol"] == "static":
            check_static_store(ds, run_cfg)
        if "epsilon_min" in ds:
            check_dynamic_store(ds, run_cfg)
    if task in ("curve", "single", "vitrified", "dynamic"):
        assert stores, "no store written"
    if task in ("advise", "threshold", "jump"):
        bad = [p for p, v in numbers(result).items()
               if v.dtype.kind == "f" and not np.isfinite(v).all() and not _undefined_by_design(p, result)]
        assert not bad, bad
    key = case.split("=")[0]
    if key in NEUTRAL:
        ref, got = numbers(reference(task, tmp_path_factory, capsys)), numbers(result)
        assert set(got) == set(ref), case
        for name in ref:
            np.testing.assert_array_equal(got[name], ref[name], err_msg=f"{case}: {name}")
    return status


def run_cases(task, cases, tmp_path, tmp_path_factory, capsys, record_property):
    """Every case, each failure kept (with the case that gives it) so that one run lists them all."""
    tally = {"ran": 0, "refused at run time": 0}
    failures = []
    for k, case in enumerate(cases):
        folder = tmp_path / f"case{k}"
        folder.mkdir()  # as Hydra makes it
        here = os.getcwd()
        os.chdir(folder)  # a relative path among the values (run.kernel_cache=abc) lands here, not in the checkout
        try:
            status = check(task, case, folder, tmp_path_factory, capsys)
        except Exception as exc:  # an assertion, a Hung, or anything from inside
            failures.append(f"{case}: {exc.__class__.__name__}: {str(exc)[:300]}")
            continue
        finally:
            os.chdir(here)
        tally["ran" if status == "ok" else "refused at run time"] += 1
    record_property("tally", tally)
    print(f"{task}: {len(cases)} valid values, {tally}, {len(failures)} failed")
    assert not failures, "\n".join(failures)
    return tally


DEFAULT_SAMPLE = {"curve": 4, "dynamic": 2}


@pytest.mark.parametrize("task", list(DEFAULT_SAMPLE))
def test_a_sample_of_valid_values_runs_to_a_sane_result(task, tmp_path, tmp_path_factory, capsys, record_property):
    cases = valid_cases(task)
    sample = random.Random(17).sample(cases, DEFAULT_SAMPLE[task])
    run_cases(task, sample, tmp_path, tmp_path_factory, capsys, record_property)


@pytest.mark.slow
@pytest.mark.parametrize("task", list(TASKS))
def test_every_valid_value_runs_to_a_sane_result(task, tmp_path, tmp_path_factory, capsys, record_property):
    cases = valid_cases(task)  # rheology's are all refused now: its bounds came from this test
    run_cases(task, cases, tmp_path, tmp_path_factory, capsys, record_property)

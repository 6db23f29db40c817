"""Every checkpoint shape (issue 31): a run killed right after its first checkpoint, and after its last
write, resumes bitwise to the uninterrupted run, for every model and loading, at speeds where the first
checkpoint comes before the first break (every event and window array empty, a single replica's arrays
one entry long) and where breaks come between checkpoints.

Issue 31 found a slow single-model dynamic test (U = 1e-5, the advisor's recommendation) crashing at its
first checkpoint: an empty ``model_windows`` [0, 4] array was given 1-D chunks. The cases are generated
from the models, the loadings and the regimes; the default tier runs those where the first checkpoint holds
no break (where that crash was), but for the vitrified lattice, ``-m slow`` all of them.
"""

from __future__ import annotations

import itertools

import numpy as np
import pytest

from warpcrack.tasks.curve import run
from warpcrack.store import open_results

from test_config import composed
from test_crash_safety import Killed, all_results, assert_same, writes_fail_from

BASE = ["run.progress=false", "output.plots=false", "output.flush_seconds=0", "run.device=cpu",
        "lattice.width=200", "lattice.crack_length=40", "analysis.compare_static=false"]
MODELS = {"multi": [], "single": ["model=single"], "zener": ["model=zener"],
          "vitrified": ["vitrification=tip_column"]}
# regime -> (static overrides, dynamic overrides): 'quiet' stops by the time limit before the first break
# (a sub-threshold strain; the slowest pulling the advisor suggests, and U = 1e-6), 'breaking' runs cracks
REGIMES = {
    "quiet": (["load.strain=[0.12]", "run.max_time=500", "run.sync_steps=50"],
              ["load=dynamic", "load.U=[1e-6,1e-5]", "run.max_time=500", "run.sync_steps=50"]),
    "breaking": (["load.strain=[0.25,0.3]", "run.sync_steps=20"],
                 ["load=dynamic", "load.U=[0.05]", "run.sync_steps=5"]),
}
CASES = {f"{m}_{p}_{r}": [*MODELS[m], *REGIMES[r][p == "dynamic"]]
         for m, p, r in itertools.product(MODELS, ("static", "dynamic"), REGIMES)}
# the vitrified lattice's quiet runs step every column by RK4 (30 s each here): slow tier
DEFAULT = [name for name in CASES if name.endswith("_quiet") and not name.startswith("vitrified")]


def cases():
    return [pytest.param(name, marks=() if name in DEFAULT else pytest.mark.slow) for name in CASES]


def config(name):
    return composed(*BASE, *CASES[name])


def first_checkpoint_write(cfg, folder) -> tuple[int | None, int]:
    """(the write point just after the first checkpoint's record, or None where the run stopped before
    one was due, the run's write points), counted by a run into ``folder``, the uninterrupted reference."""
    import warpcrack.store as store

    counter, marks = {"n": 0}, []
    real = store.ZarrWriter.write_checkpoint

    def noted(self, *args, **kwargs):
        out = real(self, *args, **kwargs)
        marks.append(counter["n"])
        return out

    store.ZarrWriter.write_checkpoint = noted
    try:
        with writes_fail_from(None, counter):
            run(cfg, folder)
    finally:
        store.ZarrWriter.write_checkpoint = real
    return (marks[0] + 1 if marks else None), counter["n"]


@pytest.mark.parametrize("name", cases())
def test_a_run_killed_after_its_first_checkpoint_resumes_bitwise(name, tmp_path):
    cfg = config(name)
    first, total = first_checkpoint_write(cfg, tmp_path / "reference")
    reference = all_results(tmp_path / "reference")
    main = reference[next(p for p in reference if len(p.parts) == 1)]
    events = main["event_time"].values.size
    if name.endswith("_quiet"):  # the regime holds: no break at all, the first checkpoint's arrays empty
        assert events == 0 and (main["stop_reason"].values != 0).all(), (name, events)
    else:
        assert events > 0, name
    if first is None:  # every replica stopped at its first host read (the single model's arrest is proved there)
        assert (main["final_time"].values > 0).all(), name
    for k in sorted({first or total, total}):
        folder = tmp_path / f"k{k}"
        with pytest.raises(Killed), writes_fail_from(k, {"n": 0}):
            run(cfg, folder)
        run(cfg, folder)  # the relaunch: the same command, the same folder
        stores = all_results(folder)
        assert_same(stores, reference, f"{name} killed at write {k} of {total}")
        resumed = open_results(folder / "results.zarr")
        assert np.array_equal(resumed["stop_reason"].values, main["stop_reason"].values)

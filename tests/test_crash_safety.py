"""Crash safety by fault injection: a run is killed before each file write its stores make, then
relaunched as the README says (the same command), and must end bitwise equal to the
uninterrupted run on the same device, resumed from its checkpoint or started afresh, never a wrong result.

A *write point* is one file write of the store protocol: every file zarr writes (each is a
temporary file renamed into place), the rename that publishes a new store, and every removal
(a creation cut short, a store restarted). The kill is simulated in-process: from the chosen write on,
every write fails before touching the disk (as if the process had died there), the run's
exception propagates out, and the lock is released as the kernel would on death. The
default suite kills at a spread of points; ``-m slow`` at every one.
"""

from __future__ import annotations

import os
import shutil
from contextlib import contextmanager

import numpy as np
import pytest
import zarr.storage._local as zarr_local

from warpcrack.tasks.curve import run
from warpcrack.store import open_results

from conftest import DEVICES
from test_config import composed

BASE = ["run.progress=false", "output.plots=false", "output.flush_seconds=0"]
CASES = {
    "multi_static": ["lattice.width=160", "lattice.crack_length=40", "load.strain=[0.22,0.3]", "run.sync_steps=20"],
    "multi_dynamic": ["lattice.width=200", "lattice.crack_length=40", "load=dynamic", "load.U=[0.05]",
                      "analysis.static_points=3", "analysis.static_width=200", "run.sync_steps=5"],
    "single_static": ["model=single", "lattice.width=160", "lattice.crack_length=30", "load.strain=[0.2,0.3]",
                      "run.sync_steps=50"],
}
COMPARED = ("time", "crack_length", "event_time", "event_replica", "event_row", "event_column", "event_kind",
            "stop_reason", "final_time", "final_crack_length", "displacement", "bonds")


class Killed(BaseException):
    """The simulated death of the process at a write point."""


@contextmanager
def writes_fail_from(k: int | None, counter: dict):
    """Count the write points; from the k-th on (1-based; None: never) each one raises Killed
    before it happens."""
    real_put, real_rename, real_rmtree = zarr_local._put, os.rename, shutil.rmtree

    def point():
        counter["n"] += 1
        if k is not None and counter["n"] >= k:
            raise Killed(counter["n"])

    def put(*args, **kwargs):
        point()
        return real_put(*args, **kwargs)

    def rename(*args, **kwargs):
        point()
        return real_rename(*args, **kwargs)

    def rmtree(*args, **kwargs):
        point()
        return real_rmtree(*args, **kwargs)

    zarr_local._put, os.rename, shutil.rmtree = put, rename, rmtree
    try:
        yield
    finally:
        zarr_local._put, os.rename, shutil.rmtree = real_put, real_rename, real_rmtree


def all_results(folder):
    """Every store under ``folder`` (the run's, and a dynamic test's static reference)."""
    return {p.relative_to(folder): open_results(p) for p in sorted(folder.rglob("results.zarr"))}


def config(case, device="cpu"):
    return composed(*BASE, f"run.device={device}", *CASES[case])


@pytest.fixture(scope="module")
def references(tmp_path_factory):
    """reference(case, device): the case's uninterrupted stores on that device, and its number
    of write points (each computed once; a resume is bitwise equal on the device it ran on)."""
    done = {}

    def reference(case, device="cpu"):
        if (case, device) not in done:
            folder = tmp_path_factory.mktemp(f"ref_{case}_{device.replace(':', '')}")
            counter = {"n": 0}
            with writes_fail_from(None, counter):
                run(config(case, device), folder)
            done[case, device] = (all_results(folder), counter["n"])
        return done[case, device]

    return reference


def kill_and_resume(case, k, folder, device="cpu"):
    """Kill a run of ``case`` at write point k, relaunch it; 'resumed' or 'restarted'."""
    cfg = config(case, device)
    counter = {"n": 0}
    with pytest.raises(Killed), writes_fail_from(k, counter):
        run(cfg, folder)
    run(cfg, folder)  # the relaunch: the same command, the same folder
    stores = all_results(folder)
    main = stores[next(p for p in stores if len(p.parts) == 1)]
    return stores, "resumed" if main.attrs.get("resumed", 0) else "restarted"


def assert_same(stores, reference, where):
    assert set(stores) == set(reference), where
    for path, ds in stores.items():
        ref = reference[path]
        assert ds.attrs["status"] == "complete" and "error" not in ds.attrs, (where, path)
        names = [n for n in ref.variables if n.startswith(("velocity", "curve_", "static_", "epsilon", "delta"))]
        for name in (*COMPARED, *names):
            if name in ref:
                np.testing.assert_array_equal(ds[name].values, ref[name].values, err_msg=f"{where} {path} {name}")


def kill_points(total: int, count: int) -> list[int]:
    return sorted({int(round(x)) for x in np.linspace(1, total, count)})


@pytest.mark.parametrize("device", DEVICES)
@pytest.mark.parametrize("case", list(CASES))
def test_a_kill_at_a_spread_of_write_points_resumes_to_the_same_result(case, device, references, tmp_path):
    reference, total = references(case, device)
    assert total > 50  # the run makes many writes: creation, flushes, checkpoints, the finish
    outcomes = []
    for k in kill_points(total, 9):
        stores, how = kill_and_resume(case, k, tmp_path / f"k{k}", device)
        assert_same(stores, reference, f"{case} on {device}, killed at write {k} of {total}")
        outcomes.append(how)
    assert "resumed" in outcomes and "restarted" in outcomes  # both recoveries were exercised


@pytest.mark.parametrize("device", DEVICES)
def test_a_second_kill_during_the_recovery_still_ends_in_the_same_result(device, references, tmp_path):
    """Killed, then killed again while the relaunch resumes or restarts, then relaunched: the
    recovery's own writes are as crash-safe as the run's."""
    case = "multi_static"
    reference, total = references(case, device)
    cfg = config(case, device)
    rng = np.random.default_rng(20261217)
    second_kills = 0
    for trial, first in enumerate(kill_points(total, 5)):
        folder = tmp_path / f"t{trial}"
        with pytest.raises(Killed), writes_fail_from(first, {"n": 0}):
            run(cfg, folder)
        second = int(rng.integers(1, max(2, total - first)))
        try:
            with writes_fail_from(second, {"n": 0}):
                run(cfg, folder)
        except Killed:
            second_kills += 1
        run(cfg, folder)
        assert_same(all_results(folder), reference,
                    f"{case} on {device}, killed at write {first}, then at the recovery's {second}")
    print(f"{case} on {device}: 5 runs killed, {second_kills} of them killed again during the recovery, all bitwise equal")
    assert second_kills >= 3  # the recovery itself was cut short in most trials


SLICES = 8  # the exhaustive test's write points, dealt round-robin so that xdist can spread them


@pytest.mark.slow
@pytest.mark.parametrize("part", range(SLICES))
@pytest.mark.parametrize("case", list(CASES))
def test_a_kill_at_every_write_point_resumes_to_the_same_result(case, part, references, tmp_path, record_property):
    """Together, the SLICES parts of a case kill it at every one of its write points."""
    reference, total = references(case)
    tally = {"resumed": 0, "restarted": 0}
    for k in range(1 + part, total + 1, SLICES):
        folder = tmp_path / f"k{k}"
        stores, how = kill_and_resume(case, k, folder)
        assert_same(stores, reference, f"{case}, killed at write {k} of {total}")
        tally[how] += 1
        shutil.rmtree(folder)
    record_property("write_points", total)
    record_property("resumed", tally["resumed"])
    record_property("restarted", tally["restarted"])
    print(f"{case} part {part}: {sum(tally.values())} of {total} write points, "
          f"{tally['resumed']} resumed bitwise equal, {tally['restarted']} restarted")

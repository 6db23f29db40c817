"""Faults that end a run other than by a kill: writes the file system refuses (a full disk, a read-only
mount, a folder not ours), a second stop signal, and checkpoints that no longer match their digests.

Each is injected at generated points of a real run, as the kill tests of tests/test_crash_safety.py do,
and each must end in one line with its exit code (74 for a refused write, 128 + the first signal), leave
every store resumable and labelled honestly (``interrupted`` where it can still be written, never
``failed`` or ``complete`` when it is not), and the same command must then finish the run bitwise equal
to an uninterrupted one. A damaged checkpoint is resumed from the one before it or started afresh,
never resumed into a wrong result.
"""

from __future__ import annotations

import errno
import os
import shutil
import signal
import subprocess
import sys
import tempfile
from contextlib import contextmanager
from pathlib import Path

import numpy as np
import pytest
import zarr
import zarr.storage._local as zarr_local

from warpcrack import interrupt
from warpcrack.cli import _entry
from warpcrack.store import EXIT_STORAGE
from warpcrack.tasks.curve import run

from test_crash_safety import CASES, Killed, all_results, assert_same, config, kill_points, references, \
    writes_fail_from  # noqa: F401 - references is a fixture

REFUSALS = (errno.ENOSPC, errno.EROFS, errno.EACCES)


@contextmanager
def writes_refused(k: int, code: int, persistent: bool, counter: dict):
    """The k-th write point (1-based), and with ``persistent`` every one after it (a disk that stays
    full), raises OSError(``code``) before touching the disk, as the kernel would refuse it."""
    real_put, real_rename, real_rmtree = zarr_local._put, os.rename, shutil.rmtree

    def point(path):
        counter["n"] += 1
        if counter["n"] == k or (persistent and counter["n"] > k):
            raise OSError(code, os.strerror(code), str(path))

    def put(path, *args, **kwargs):
        point(path)
        return real_put(path, *args, **kwargs)

    def rename(src, *args, **kwargs):
        point(src)
        return real_rename(src, *args, **kwargs)

    def rmtree(path, *args, **kwargs):
        point(path)
        return real_rmtree(path, *args, **kwargs)

    zarr_local._put, os.rename, shutil.rmtree = put, rename, rmtree
    try:
        yield
    finally:
        zarr_local._put, os.rename, shutil.rmtree = real_put, real_rename, real_rmtree


def statuses(folder) -> dict:
    """store (relative path) -> status, of every store under ``folder`` (read raw: no verification)."""
    return {p.relative_to(folder): dict(zarr.open_group(str(p), mode="r").attrs).get("status")
            for p in sorted(folder.rglob("results.zarr")) if (p / "zarr.json").exists()}


def refuse_and_resume(case, k, code, persistent, folder, capsys):
    """Refuse write point k of a run of ``case`` (and, ``persistent``, every later one), check its outcome,
    then relaunch it with the disk healed; the stores of the finished run."""
    cfg = config(case)
    with pytest.raises(SystemExit) as ended, writes_refused(k, code, persistent, {"n": 0}):
        _entry(cfg, str(folder))
    err = capsys.readouterr().err
    lines = [line for line in err.splitlines() if line.strip()]
    where = f"{case}, write {k} refused with {errno.errorcode[code]}{' from then on' if persistent else ''}"
    assert ended.value.code == EXIT_STORAGE, (where, err)
    assert len(lines) == 1 and lines[0].startswith("warpcrack: error:") and errno.errorcode[code] in lines[0], \
        (where, err)
    for store, status in statuses(folder).items():
        assert status != "failed", (where, store)  # a full disk is not a failed run
        if not persistent and status != "complete":
            assert status == "interrupted", (where, store, status)  # still writable: labelled
    run(cfg, folder)  # the disk freed: the same command
    return all_results(folder), where


def test_a_refused_write_at_a_spread_of_points_is_one_line_and_resumes(references, tmp_path, capsys):
    case = "multi_static"
    reference, total = references(case)
    points = kill_points(total, 5)
    for trial, k in enumerate(points):
        code = REFUSALS[trial % len(REFUSALS)]
        for persistent in (False, True):
            stores, where = refuse_and_resume(case, k, code, persistent, tmp_path / f"k{k}{persistent:d}", capsys)
            assert_same(stores, reference, where)
    print(f"{case}: {2 * len(points)} refused writes (transient and persistent), all one line, exit 74, "
          "resumed bitwise")


SLICES = 16  # the exhaustive test's write points, dealt round-robin so that xdist can spread them


@pytest.mark.slow
@pytest.mark.parametrize("part", range(SLICES))
@pytest.mark.parametrize("case", list(CASES))
def test_a_refused_write_at_every_point_is_one_line_and_resumes(case, part, references, tmp_path, capsys,
                                                                record_property):
    """Together, the SLICES parts of a case refuse each of its write points once as a transient error and
    once as a disk that stays full; each ends in one line, exit 74, and resumes bitwise."""
    reference, total = references(case)
    count = 0
    for k in range(1 + part, total + 1, SLICES):
        for persistent in (False, True):
            folder = tmp_path / f"k{k}{persistent:d}"
            code = REFUSALS[(k + persistent) % len(REFUSALS)]
            stores, where = refuse_and_resume(case, k, code, persistent, folder, capsys)
            assert_same(stores, reference, where)
            shutil.rmtree(folder)
            count += 1
    record_property("refused_writes", count)
    print(f"{case} part {part}: {count} refused writes of {total} points x 2, all resumed bitwise")


# -- a second stop signal --------------------------------------------------------------------------
@contextmanager
def signals_at(first: tuple[str, int], second: tuple[str, int], signums: tuple[int, int], counter: dict):
    """Deliver ``signums[0]`` at the ``first`` = (where, n)-th event and ``signums[1]`` at the ``second``:
    where is "write" (a write point of the store, inside a store write) or "poll" (the driver's look at
    :func:`interrupt.pending` at a host read, outside any write). The handler is the real one."""
    real_put, real_pending = zarr_local._put, interrupt.pending

    def event(where):
        counter[where] = counter.get(where, 0) + 1
        for (w, n), signum in zip((first, second), signums):
            if w == where and counter[where] == n:
                interrupt._ask(signum, None)

    def put(*args, **kwargs):
        event("write")
        return real_put(*args, **kwargs)

    def pending():
        value = real_pending()
        if value is not None:
            event("poll")  # only the polls after the first signal count
        return value

    zarr_local._put, interrupt.pending = put, pending
    try:
        yield
    finally:
        zarr_local._put, interrupt.pending = real_put, real_pending


def signal_twice_and_resume(case, first, second, signums, folder, capsys):
    cfg = config(case)
    with interrupt.stop_signals(), signals_at(first, second, signums, {}):
        try:
            _entry(cfg, str(folder))
            code = 0
        except SystemExit as ended:
            code = ended.code
    err = capsys.readouterr().err
    where = f"{case}: {signal.Signals(signums[0]).name} at {first}, {signal.Signals(signums[1]).name} at {second}"
    assert "Traceback" not in err, (where, err)
    if code == 0:  # the first signal came after the last host read: the run was done
        assert set(statuses(folder).values()) == {"complete"}, where
    else:
        assert code == 128 + signums[0], (where, code, err)
        lines = [line for line in err.splitlines() if line.startswith("warpcrack:")]
        assert len(lines) == 1 and signal.Signals(signums[0]).name in lines[0], (where, err)
        main = zarr.open_group(str(folder / "results.zarr"), mode="r").attrs
        assert main["status"] == "interrupted", (where, main["status"])  # never failed, never relabelled
        assert main["interruption"]["signal"] == signal.Signals(signums[0]).name, where
    run(cfg, folder)
    return all_results(folder), where, code


def double_signal_cases(total: int, count: int):
    """(first, second) events: the first signal at a spread of write points; the second at the same write,
    a few writes later (inside the shutdown's flush and checkpoint) or at the next host read's poll."""
    for j, k in enumerate(kill_points(total, count)):
        for second in (("write", k), ("write", k + 2), ("write", k + 6), ("poll", 1)):
            yield ("write", k), second, ((signal.SIGTERM, signal.SIGTERM), (signal.SIGINT, signal.SIGINT),
                                         (signal.SIGTERM, signal.SIGINT))[j % 3]


def test_a_second_signal_never_relabels_the_store(references, tmp_path, capsys):
    case = "multi_static"
    reference, total = references(case)
    stopped = 0
    for n, (first, second, signums) in enumerate(double_signal_cases(total, 3)):
        stores, where, code = signal_twice_and_resume(case, first, second, signums, tmp_path / f"s{n}", capsys)
        assert_same(stores, reference, where)
        stopped += code != 0
    print(f"{case}: {n + 1} double signals, {stopped} stopped the run (the rest came after its last host read), "
          "every store interrupted by the first and resumed bitwise")
    assert stopped >= (n + 1) // 2


@pytest.mark.slow
@pytest.mark.parametrize("case", list(CASES))
def test_a_second_signal_at_many_points_never_relabels_the_store(case, references, tmp_path, capsys,
                                                                 record_property):
    reference, total = references(case)
    cases = list(double_signal_cases(total, 40))
    for n, (first, second, signums) in enumerate(cases):
        stores, where, _ = signal_twice_and_resume(case, first, second, signums, tmp_path / f"s{n}", capsys)
        assert_same(stores, reference, where)
        shutil.rmtree(tmp_path / f"s{n}")
    record_property("double_signals", len(cases))


def test_two_real_sigterms_exit_143_and_leave_an_interrupted_store(tmp_path):
    """The command line, as Slurm sees it: TERM, then TERM again at once."""
    import time

    from test_resume import COMMON, MODELS, cli, kill_after_checkpoints, launch

    args = [*COMMON, *MODELS["single"]]
    run_dir = tmp_path / "stopped"
    run_dir.mkdir()
    proc = launch(args, run_dir)
    kill_after_checkpoints(proc, run_dir / "results.zarr", min_events=20, sig=signal.SIGTERM)
    time.sleep(0.01)
    if proc.poll() is None:
        proc.send_signal(signal.SIGTERM)
    proc.wait(timeout=3600)
    err = proc.stderr.read()
    assert proc.returncode == 143 and "Traceback" not in err, err
    attrs = zarr.open_group(str(run_dir / "results.zarr"), mode="r").attrs
    assert attrs["status"] == "interrupted" and attrs["interruption"]["signal"] == "SIGTERM"
    p = cli(*args, f"hydra.run.dir={run_dir}", cwd=tmp_path)
    assert p.returncode == 0, p.stderr


# -- damaged checkpoints ---------------------------------------------------------------------------
_WRITE_LOGS: dict = {}


def write_log(case) -> list[str]:
    """The paths of an uninterrupted run's write points, in order (computed once per case)."""
    if case not in _WRITE_LOGS:  # the write points of writes_fail_from: zarr's writes, renames and removals
        real = zarr_local._put, os.rename, shutil.rmtree
        log = []

        def logged(function):
            def write(path, *args, **kwargs):
                log.append(str(path))
                return function(path, *args, **kwargs)
            return write

        zarr_local._put, os.rename, shutil.rmtree = map(logged, real)
        try:
            run(config(case), Path(tempfile.mkdtemp()))
        finally:
            zarr_local._put, os.rename, shutil.rmtree = real
        _WRITE_LOGS[case] = log
    return _WRITE_LOGS[case]


def partial_store(case, folder):
    """A run of ``case`` killed just after its second checkpoint's commit: it holds that checkpoint and
    the one before, both whole (a kill later, inside the third, would be writing the older slot)."""
    log = write_log(case)
    slot_writes = [n for n, path in enumerate(log) if "/checkpoint_" in path]
    commits = [n for n, path in enumerate(log) if path.endswith("results.zarr/zarr.json")]
    second_slot = next(n for n in slot_writes if "/checkpoint_b/" in log[n])
    # the record naming checkpoint_b: the root write after its last array (creating an array in the slot also
    # tries the root's zarr.json, exclusively: a write point that changes nothing)
    commit = next(n for n in commits if n > second_slot and "/checkpoint_" not in log[n + 1])
    with pytest.raises(Killed), writes_fail_from(commit + 2, {"n": 0}):  # 1-based: the write after the commit
        run(config(case), folder)
    attrs = dict(zarr.open_group(str(folder / "results.zarr"), mode="r").attrs)
    assert attrs["checkpoint"]["group"] == "checkpoint_b" and attrs["checkpoint_previous"]["group"] == "checkpoint_a"
    return folder / "results.zarr", attrs


def set_attrs(store, **values):
    zarr.open_group(str(store), mode="r+").update_attributes(values)


def rewrite(store, name, change):
    """Rewrite the array ``name`` of ``store`` with ``change(values)``: valid chunks, new content."""
    arr = zarr.open_array(str(store / name), mode="r+")
    arr[...] = change(arr[...])


CHECKPOINT_DAMAGES = {
    "events one lower": lambda s, a: set_attrs(s, checkpoint={**a["checkpoint"], "events": a["checkpoint"]["events"] - 1}),
    "samples one lower": lambda s, a: set_attrs(s, checkpoint={**a["checkpoint"],
                                                               "samples": a["checkpoint"]["samples"] - 1}),
    "a name removed": lambda s, a: set_attrs(s, checkpoint={**a["checkpoint"], "names": a["checkpoint"]["names"][1:]}),
    "state_time removed": lambda s, a: set_attrs(s, checkpoint={
        **a["checkpoint"], "names": [n for n in a["checkpoint"]["names"] if n != "state_time"]}),
    "the other slot named": lambda s, a: set_attrs(s, checkpoint={**a["checkpoint"],
                                                                  "group": a["checkpoint_previous"]["group"]}),
    "no digest": lambda s, a: set_attrs(s, checkpoint={k: v for k, v in a["checkpoint"].items() if k != "digest"}),
    "a value changed": lambda s, a: rewrite(s / a["checkpoint"]["group"], "state_time", lambda v: v * 1.5),
    "an event moved": lambda s, a: rewrite(s, "event_column", lambda v: np.roll(v, 1)),
    "a sample changed": lambda s, a: rewrite(s, "time", lambda v: np.where(np.isfinite(v), v + 1e-9, v)),
    "both checkpoints' counts": lambda s, a: set_attrs(
        s, checkpoint={**a["checkpoint"], "events": 0}, checkpoint_previous={**a["checkpoint_previous"], "events": 0}),
}


def swap_two_state_arrays(store, attrs):
    """Swap the chunk files of two checkpoint arrays of one dtype and shape (each chunk valid)."""
    group = zarr.open_group(str(store / attrs["checkpoint"]["group"]), mode="r")
    arrays = {n: group[n] for n in attrs["checkpoint"]["names"]}
    for a in arrays:
        for b in arrays:
            if a < b and arrays[a].dtype == arrays[b].dtype and arrays[a].shape == arrays[b].shape \
                    and not np.array_equal(arrays[a][...], arrays[b][...]):
                ca, cb = store / attrs["checkpoint"]["group"] / a / "c", store / attrs["checkpoint"]["group"] / b / "c"
                tmp = ca.with_name("swap")
                ca.rename(tmp)
                cb.rename(ca)
                tmp.rename(cb)
                return
    pytest.skip("no two checkpoint arrays of one dtype and shape")


CHECKPOINT_DAMAGES["two state arrays swapped"] = swap_two_state_arrays


@pytest.mark.parametrize("damage", list(CHECKPOINT_DAMAGES))
def test_a_damaged_checkpoint_resumes_from_the_one_before_or_afresh_never_wrong(damage, references, tmp_path,
                                                                                capsys):
    case = "multi_static"
    reference, _ = references(case)
    store, attrs = partial_store(case, tmp_path / "run")
    CHECKPOINT_DAMAGES[damage](store, attrs)
    run(config(case), tmp_path / "run")
    stores = all_results(tmp_path / "run")
    assert_same(stores, reference, f"{case}, checkpoint damaged: {damage}")
    assert "Traceback" not in capsys.readouterr().err
    # the current checkpoint alone damaged: resumed from the one before; the record under both: afresh
    afresh = damage in ("an event moved", "a sample changed", "both checkpoints' counts")
    assert bool(stores[next(iter(stores))].attrs.get("resumed", 0)) is not afresh, damage


def test_orphans_are_removed_under_the_lock_at_resume(references, tmp_path):
    case = "multi_static"
    reference, _ = references(case)
    store, _ = partial_store(case, tmp_path / "run")
    orphans = [store / "zarr.0123456789abcdef0123456789abcdef.partial",
               store / "time" / "c" / "0" / "0.fedcba9876543210fedcba9876543210.partial"]
    for orphan in orphans:
        orphan.write_bytes(b"half a write")
    creating = store.with_name("results.zarr.creating")
    (creating / "time").mkdir(parents=True)
    run(config(case), tmp_path / "run")
    assert not any(o.exists() for o in orphans) and not creating.exists()
    assert not list(store.rglob("*.partial"))
    assert_same(all_results(tmp_path / "run"), reference, "orphans left by a kill")


def test_an_unwritable_run_folder_is_one_line_before_hydra_starts(tmp_path):
    """Hydra creates the run folder, opens its log there and saves its config: a folder that cannot be made
    (a read-only file system, a path under a file) is one line and its exit code, not Hydra's traceback."""
    blocker = tmp_path / "a_file"
    blocker.write_text("")
    for folder, code in (("/sys/warpcrack_test_run", EXIT_STORAGE), (str(blocker / "run"), 2)):
        p = subprocess.run([sys.executable, "-m", "warpcrack", "output.plots=false", f"hydra.run.dir={folder}"],
                           capture_output=True, text=True, cwd=tmp_path, timeout=3600)
        lines = [line for line in p.stderr.splitlines() if line.strip()]
        assert p.returncode == code and len(lines) == 1 and "hydra.run.dir" in lines[0], p.stderr
        assert "Traceback" not in p.stderr


def generated_checkpoint_damages(attrs) -> dict:
    """Every array of the current checkpoint changed in value (valid chunks), and removed from the record; each
    count of the record one higher and one lower; each field of the record removed."""
    mark = attrs["checkpoint"]
    damages = {}
    for name in mark["names"]:
        damages[f"{name} changed"] = lambda s, a, n=name: rewrite(
            s / a["checkpoint"]["group"], n, lambda v: (v ^ 1) if v.dtype.kind in "iub" and v.dtype != bool
            else (~v if v.dtype == bool else v + 1))
        damages[f"{name} not named"] = lambda s, a, n=name: set_attrs(
            s, checkpoint={**a["checkpoint"], "names": [m for m in a["checkpoint"]["names"] if m != n]})
    for field in ("samples", "events"):
        for step in (-1, 1):
            damages[f"{field} {step:+d}"] = lambda s, a, f=field, d=step: set_attrs(
                s, checkpoint={**a["checkpoint"], f: a["checkpoint"][f] + d})
    for field in mark:
        damages[f"no {field}"] = lambda s, a, f=field: set_attrs(
            s, checkpoint={k: v for k, v in a["checkpoint"].items() if k != f})
    return damages


@pytest.mark.slow
def test_every_generated_checkpoint_damage_resumes_never_wrong(references, tmp_path, record_property):
    case = "multi_static"
    reference, _ = references(case)
    _, attrs = partial_store(case, tmp_path / "probe")
    damages = generated_checkpoint_damages(attrs)
    outcomes = {"resumed": 0, "afresh": 0}
    for n, (name, damage) in enumerate(damages.items()):
        folder = tmp_path / f"d{n}"
        store, attrs = partial_store(case, folder)
        damage(store, attrs)
        run(config(case), folder)
        stores = all_results(folder)
        assert_same(stores, reference, f"{case}, checkpoint damaged: {name}")
        outcomes["resumed" if stores[next(iter(stores))].attrs.get("resumed", 0) else "afresh"] += 1
        shutil.rmtree(folder)
    record_property("checkpoint_damages", len(damages))
    print(f"{case}: {len(damages)} checkpoint damages, {outcomes['resumed']} resumed from the one before, "
          f"{outcomes['afresh']} started afresh, all bitwise equal")

"""Zarr store: round trip through xarray, partial and killed stores, schema versions."""

import os
import shutil

import numpy as np
import pytest
import zarr

from warpcrack.tasks.curve import run
from warpcrack.simulation import Snapshot
from warpcrack.store import StoreError, ZarrWriter, open_results, stored_config

from test_config import composed

SMALL = ["lattice.width=220", "lattice.crack_length=50", "load.strain=[0.2,0.3]", "run.progress=false",
         "output.plots=false", "output.flush_seconds=0"]


def test_round_trip_through_xarray(tmp_path):
    summary = run(composed(*SMALL), tmp_path)
    ds = open_results(tmp_path / "results.zarr")
    assert ds.attrs["status"] == "complete" and ds.attrs["model"] == "multi" and ds.attrs["protocol"] == "static"
    assert stored_config(ds)["lattice"]["width"] == 220 and isinstance(ds.attrs["config"], str)  # JSON: netCDF-safe
    assert ds["crack_length"].dims == ("replica", "sample") and ds["event_time"].dims == ("event",)
    assert ds["displacement"].dims == ("replica", "row", "column") and ds["displacement"].shape == (2, 11, 221)
    np.testing.assert_array_equal(ds["strain"].values, [0.2, 0.3])
    np.testing.assert_array_equal(ds["velocity"].values, summary.static.velocity)
    assert ds["propagated"].values.all() and np.isfinite(ds["velocity"].values).all()
    assert ds.sizes["sample"] == ds.attrs["committed_samples"] > 0
    assert ds.sizes["event"] == ds.attrs["committed_events"] >= 2 * 150
    # a complete store needs no warpcrack to read: plain xarray gives the same named dims
    import xarray as xr

    plain = xr.open_zarr(tmp_path / "results.zarr", consolidated=False)
    assert plain["crack_length"].dims == ("replica", "sample") and plain.attrs["status"] == "complete"
    np.testing.assert_array_equal(plain["velocity"].values, ds["velocity"].values)
    # the crack-length series ends where the events say the tip went
    last = [ds["crack_length"].values[r][ds["crack_length"].values[r] >= 0][-1] for r in range(2)]
    assert all(x >= 200 for x in last)


def snapshot(t, a, running, n_events=0):
    ev = {"replica": np.zeros(n_events, np.int32), "row": np.full(n_events, 5, np.int32),
          "column": np.arange(n_events, dtype=np.int32), "kind": np.zeros(n_events, np.int32),
          "time": np.linspace(0, 1, n_events)}
    return Snapshot(time=np.asarray(t, float), crack_length=np.asarray(a, np.int32),
                    running=np.asarray(running, bool), events=ev)


def make_writer(path):
    return ZarrWriter(path, 2, (3, 4), {"model": "multi", "protocol": "static", "config": {}}, {"strain": [0.1, 0.2]},
                      flush_seconds=0.0)


def test_partial_and_failed_stores_say_so(tmp_path):
    w = make_writer(tmp_path / "s.zarr")
    w.on_sync(snapshot([1.0, 1.0], [5, 5], [True, True], 3), np.zeros(2))
    w.on_sync(snapshot([2.0, 2.0], [6, 9], [True, False]), np.zeros(2))
    ds = open_results(tmp_path / "s.zarr")
    assert ds.attrs["status"] == "running"
    assert ds.sizes["sample"] == 2 and ds.sizes["event"] == 3
    np.testing.assert_array_equal(ds["crack_length"].values, [[5, 6], [5, -1]])  # stopped replicas: -1
    w.fail("KeyboardInterrupt: ")
    assert open_results(tmp_path / "s.zarr").attrs["status"] == "failed"


def test_reader_trusts_only_committed_entries(tmp_path):
    w = make_writer(tmp_path / "s.zarr")
    w.on_sync(snapshot([1.0, 1.0], [5, 5], [True, True]), np.zeros(2))
    # a kill mid-append: one array grew and got data, the commit count was never written
    arr = zarr.open_group(str(tmp_path / "s.zarr"), mode="r+")["time"]
    arr.resize((2, 5))
    arr[:, 1:] = 99.0
    ds = open_results(tmp_path / "s.zarr")
    assert ds.sizes["sample"] == 1 and np.all(ds["time"].values == 1.0)


def test_unknown_schema_and_non_stores_are_rejected(tmp_path):
    make_writer(tmp_path / "s.zarr")
    zarr.open_group(str(tmp_path / "s.zarr"), mode="r+").attrs["schema_version"] = 99
    with pytest.raises(StoreError, match="schema_version 99"):
        open_results(tmp_path / "s.zarr")
    with pytest.raises(StoreError, match="not a warpcrack results store"):
        open_results(tmp_path / "nothing.zarr")


def test_two_runs_never_share_a_store(tmp_path):
    make_writer(tmp_path / "s.zarr")
    with pytest.raises(StoreError, match="exists already"):
        make_writer(tmp_path / "s.zarr")


def test_an_error_after_the_run_marks_the_store_failed(tmp_path, monkeypatch):
    import warpcrack.tasks.curve as curve

    def broken(*args, **kwargs):
        raise RuntimeError("analysis broke")

    monkeypatch.setattr(curve, "_finish_static", broken)
    with pytest.raises(RuntimeError):
        run(composed(*SMALL), tmp_path)
    ds = open_results(tmp_path / "results.zarr")
    assert ds.attrs["status"] == "failed" and "analysis broke" in ds.attrs["error"]


# -- damage is detected on read, one line, never data ---------------------------------------------
def damaged_copy(tmp_path, source, name):
    target = tmp_path / name
    shutil.copytree(source, target)
    return target


@pytest.fixture(scope="module")
def complete_store(tmp_path_factory):
    folder = tmp_path_factory.mktemp("complete")
    run(composed(*SMALL), folder)
    return folder / "results.zarr"


def set_attr(path, **values):
    zarr.open_group(str(path), mode="r+").update_attributes(values)


@pytest.mark.parametrize("damage, message", [
    ("delete an event chunk", "chunk 0 of event_time is missing"),
    ("flip a byte of a result", "chunk 0 of velocity does not match the manifest"),  # the CRC: partial stores
    ("a negative committed count", "committed_events = -5 is not a count"),
    ("a count beyond the data", "committed_events = 1000000 exceeds event(_[a-z]+)?.s"),  # whichever is listed first
    ("an unknown status", "status 'done' is not one of"),
    ("a complete store without its results", "status complete but no stop_reason"),
])
def test_a_damaged_store_is_an_error_not_data(tmp_path, complete_store, damage, message):
    path = damaged_copy(tmp_path, complete_store, "d.zarr")
    if damage == "delete an event chunk":
        (path / "event_time" / "c" / "0").unlink()
    elif damage == "flip a byte of a result":
        chunk = path / "velocity" / "c" / "0"
        data = bytearray(chunk.read_bytes())
        data[len(data) // 2] ^= 0x10
        chunk.write_bytes(bytes(data))
    elif damage == "a negative committed count":
        set_attr(path, committed_events=-5)
    elif damage == "a count beyond the data":
        set_attr(path, committed_events=10**6)
    elif damage == "an unknown status":
        set_attr(path, status="done")
    else:
        shutil.rmtree(path / "stop_reason")
    with pytest.raises(StoreError, match=message) as info:
        open_results(path)
    assert "\n" not in str(info.value)


def test_a_damaged_checkpoint_is_never_resumed(tmp_path):
    """The resume verifies the checkpoint against its digest: a count, a name or an array changed falls
    back to the checkpoint before it, and with neither left, to a fresh start; a reader refuses a record
    that does not fit the store at all."""
    from warpcrack.store import NoUsableCheckpoint, ZarrWriter, check_resumable

    def two_checkpoints(path):
        w = make_writer(path)
        for k in range(2):
            w.on_sync(snapshot([k + 1.0, k + 1.0], [5 + k, 5 + k], [True, True], 3), np.zeros(2))
            w.write_checkpoint({"state_time": np.array([k + 1.0, k + 1.0])})
        attrs = dict(zarr.open_group(str(path), mode="r").attrs)
        return attrs["config"], dict(attrs["checkpoint"]), dict(attrs["checkpoint_previous"])

    config, mark, before = two_checkpoints(tmp_path / "s.zarr")
    assert check_resumable(tmp_path / "s.zarr", config) == "resume"
    set_attr(tmp_path / "s.zarr", checkpoint={**mark, "events": 10**6})
    with pytest.raises(StoreError, match="checkpoint record .* does not match"):
        open_results(tmp_path / "s.zarr")
    for k, damage in enumerate(({**mark, "events": mark["events"] - 1}, {**mark, "names": []},
                                {**mark, "group": before["group"]})):
        path = tmp_path / f"d{k}.zarr"
        two_checkpoints(path)
        set_attr(path, checkpoint=damage)
        resumed, ckpt, _ = ZarrWriter.resume(path, 2)
        assert resumed.skipped_checkpoints and "digest" in resumed.skipped_checkpoints[0]
        np.testing.assert_array_equal(ckpt["state_time"], [1.0, 1.0])  # the one before
    path = tmp_path / "neither.zarr"
    two_checkpoints(path)
    set_attr(path, checkpoint={**mark, "events": 1}, checkpoint_previous={**before, "samples": 0})
    with pytest.raises(NoUsableCheckpoint, match="no checkpoint verifies"):
        ZarrWriter.resume(path, 2)


def test_a_checkpoint_from_before_the_first_event_resumes(tmp_path):
    """A static run near its threshold can flush and checkpoint before any spring breaks; that checkpoint, and
    no later one, must still verify (its record digests hold no event arrays, the store's read-back holds empty
    ones): once it was taken for damage and the run started afresh."""
    from warpcrack.store import ZarrWriter

    w = make_writer(tmp_path / "s.zarr")
    w.on_sync(snapshot([1.0, 1.0], [5, 5], [True, True], 0), np.zeros(2))
    w.write_checkpoint({"state_time": np.array([1.0, 1.0])})
    w.on_sync(snapshot([2.0, 2.0], [6, 6], [True, True], 3), np.zeros(2))  # flushed, no checkpoint: the kill
    resumed, ckpt, events = ZarrWriter.resume(tmp_path / "s.zarr", 2)
    assert not resumed.skipped_checkpoints
    np.testing.assert_array_equal(ckpt["state_time"], [1.0, 1.0])
    assert events["time"].size == 0


def test_checkpoints_alternate_between_two_slots_and_never_write_the_current_one(tmp_path):
    w = make_writer(tmp_path / "s.zarr")
    marks = []
    for k in range(3):
        w.on_sync(snapshot([k + 1.0, k + 1.0], [5 + k, 5 + k], [True, True], 2), np.zeros(2))
        current = dict(zarr.open_group(str(tmp_path / "s.zarr"), mode="r").attrs).get("checkpoint")
        before = None if current is None else \
            open_results(tmp_path / "s.zarr") and zarr.open_group(str(tmp_path / "s.zarr"), mode="r")[current["group"]]["state_time"][:]
        w.write_checkpoint({"state_time": np.array([k + 1.0, k + 1.0])})
        mark = dict(zarr.open_group(str(tmp_path / "s.zarr"), mode="r").attrs["checkpoint"])
        marks.append(mark["group"])
        if current is not None:  # the slot that was current is untouched by the new checkpoint
            after = zarr.open_group(str(tmp_path / "s.zarr"), mode="r")[current["group"]]["state_time"][:]
            np.testing.assert_array_equal(before, after)
        assert mark["samples"] == k + 1 and mark["events"] == 2 * (k + 1)
    assert marks == ["checkpoint_a", "checkpoint_b", "checkpoint_a"]


def test_checkpoints_take_at_most_a_tenth_of_the_wall_time(tmp_path, monkeypatch):
    """After a checkpoint that cost over 0.5 s, a periodic flush asks for the next only once the time since is 10x
    that cost (a 0.5 GB checkpoint of 4096 inertial replicas took seconds at every 2 s flush: more than the
    stepping); a cheap one follows every flush, and so does every one with output.flush_seconds = 0 (everything
    durable at every host read: the crash-safety tests); a flush on a stop signal always asks for one. A fake clock: each checkpoint costs 3 s, 2 s of the driver's
    gather of the state and 1 s of the write, and both count."""
    import warpcrack.store as store

    clock = [100.0]
    monkeypatch.setattr(store.wallclock, "monotonic", lambda: clock[0])
    w = make_writer(tmp_path / "s.zarr")
    w.flush_seconds = 0.5  # a flush at every host read below; 0 would ask for a checkpoint at each
    real = store.checkpoint_digest

    def slow_digest(*args):
        clock[0] += 1.0  # inside write_checkpoint: the write costs 1 s
        return real(*args)

    monkeypatch.setattr(store, "checkpoint_digest", slow_digest)
    due = []
    for k in range(40):  # a host read a second
        clock[0] += 1.0
        w.on_sync(snapshot([k + 1.0, k + 1.0], [5, 5], [True, True], 0), np.zeros(2))
        due.append(w.checkpoint_due)
        if w.checkpoint_due:
            clock[0] += 2.0  # the driver gathers the state
            w.write_checkpoint({"state_time": np.array([k + 1.0, k + 1.0])})
    written = [k for k, d in enumerate(due) if d]
    assert written[0] == 0 and all(b - a == 30 for a, b in zip(written, written[1:]))  # 3 s / 0.1 after each
    assert sum(due) * 3.0 <= 0.1 * (40 + 3.0 * sum(due)) + 3.0
    assert dict(zarr.open_group(str(tmp_path / "s.zarr"), mode="r").attrs)["committed_samples"] == 40  # flushed
    w.flush()  # a stop signal
    assert w.checkpoint_due
    monkeypatch.setattr(store, "checkpoint_digest", real)  # cheap checkpoints from now: one at every flush
    w.write_checkpoint({"state_time": np.array([40.0, 40.0])})
    for k in range(40, 45):
        clock[0] += 1.0
        w.on_sync(snapshot([k + 1.0, k + 1.0], [5, 5], [True, True], 0), np.zeros(2))
        assert w.checkpoint_due
        w.write_checkpoint({"state_time": np.array([k + 1.0, k + 1.0])})
    monkeypatch.setattr(store, "checkpoint_digest", slow_digest)
    w.flush_seconds = 0.0  # costly, but asked for at every host read
    for k in range(45, 48):
        clock[0] += 1.0
        w.on_sync(snapshot([k + 1.0, k + 1.0], [5, 5], [True, True], 0), np.zeros(2))
        assert w.checkpoint_due
        w.write_checkpoint({"state_time": np.array([k + 1.0, k + 1.0])})


def test_an_unwritable_run_directory_is_one_line(tmp_path, monkeypatch):
    blocker = tmp_path / "a_file"
    blocker.write_text("")
    with pytest.raises(StoreError, match="cannot create the run directory") as info:
        run(composed(*SMALL), blocker / "run")  # a file where the folder should go
    assert "\n" not in str(info.value)
    real_open = os.open  # a read-only folder (as root, chmod does not stop writes: simulate its EACCES)

    def refuse(path, *args, **kwargs):
        if str(path).endswith(".lock"):
            raise PermissionError(13, "Permission denied", str(path))
        return real_open(path, *args, **kwargs)

    monkeypatch.setattr(os, "open", refuse)
    with pytest.raises(StoreError, match="cannot write the run here .Permission denied."):
        run(composed(*SMALL), tmp_path / "ro")

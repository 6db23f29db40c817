"""Zarr v3 results store: an observing writer, and a reader that returns xarray Datasets.

Schema version 1 (every array carries ``dimension_names``; see README, "The Zarr store"):

root attributes
    schema_version, warpcrack_version, model, protocol, device, config (resolved),
    status ("running" | "complete" | "failed"), error (when failed),
    committed_samples, committed_events (trust only these many entries on read),
    stop_reason_names, units.
per replica ``(replica)``
    strain, energy_release_rate, velocity, velocity_stderr, velocity_points,
    velocity_steadiness, propagated, stop_reason, final_time, final_crack_length.
time series ``(replica, sample)``
    time, crack_length (NaN / -1 once the replica has stopped).
break events ``(event)``
    event_time, event_replica, event_row, event_column, event_kind (0 vertical, 1 shear).
final field ``(replica, row, column)``
    displacement (float32, length), bonds (uint8 bits: 1 = up spring, 2 = right spring).

The writer appends while the run goes and records the committed counts only after the
data are written, so a store killed mid-append never claims more than it holds.
"""

from __future__ import annotations

import time as wallclock
from pathlib import Path

import numpy as np
import zarr

from . import __version__

SCHEMA_VERSION = 1
SAMPLE_CHUNK = 512
EVENT_CHUNK = 8192


class StoreError(RuntimeError):
    """The store cannot be read by this version (message: one line)."""


class ZarrWriter:
    """Observes the simulation at host reads and appends to ``results.zarr``; never mutates state."""

    def __init__(self, path: str | Path, replica_count: int, grid_shape: tuple[int, int], attrs: dict,
                 replica_coords: dict, flush_seconds: float = 2.0):
        self.path = Path(path)
        self.replica_count = replica_count
        self.flush_seconds = flush_seconds
        if self.path.exists():  # two runs never write one store
            raise StoreError(f"{self.path} exists already: give each run its own directory "
                             "(hydra.run.dir, or let Hydra choose one)")
        self.root = zarr.open_group(str(self.path), mode="w-", zarr_format=3)
        self.root.attrs.update({**attrs, "schema_version": SCHEMA_VERSION, "warpcrack_version": __version__,
                                "status": "running", "committed_samples": 0, "committed_events": 0})
        R = replica_count
        for name, values in replica_coords.items():
            self._array(name, (R,), np.float64, ("replica",), np.nan)[:] = values
        self._array("time", (R, 0), np.float64, ("replica", "sample"), np.nan, chunks=(R, SAMPLE_CHUNK))
        self._array("crack_length", (R, 0), np.int32, ("replica", "sample"), -1, chunks=(R, SAMPLE_CHUNK))
        for name, dtype in (("event_time", np.float64), ("event_replica", np.int32), ("event_row", np.int32),
                            ("event_column", np.int32), ("event_kind", np.int8)):
            self._array(name, (0,), dtype, ("event",), 0, chunks=(EVENT_CHUNK,))
        rows, cols = grid_shape
        self._array("displacement", (R, rows, cols), np.float32, ("replica", "row", "column"), np.nan,
                    chunks=(1, rows, cols))
        self._array("bonds", (R, rows, cols), np.uint8, ("replica", "row", "column"), 0, chunks=(1, rows, cols))
        self._samples: list[tuple[np.ndarray, np.ndarray]] = []
        self._events: list[dict] = []
        self._committed_samples = 0
        self._committed_events = 0
        self._last_flush = wallclock.monotonic()
        self.checkpoint_due = False  # the driver writes a checkpoint after each flush
        _claim(self.root)

    @classmethod
    def resume(cls, path: str | Path, replica_count: int, flush_seconds: float = 2.0):
        """Reopen a partial store at its last checkpoint: (writer, checkpoint arrays, events before it).

        The sample and event arrays are cut back to the checkpoint's counts, so the resumed
        run appends exactly what the uninterrupted run would have."""
        self = cls.__new__(cls)
        self.path = Path(path)
        self.replica_count = replica_count
        self.flush_seconds = flush_seconds
        self.root = zarr.open_group(str(self.path), mode="r+", zarr_format=3)
        _claim(self.root)
        mark = dict(self.root.attrs["checkpoint"])
        n_samples, n_events = int(mark["samples"]), int(mark["events"])
        self.root["time"].resize((replica_count, n_samples))
        self.root["crack_length"].resize((replica_count, n_samples))
        events = {}
        for key in ("time", "replica", "row", "column", "kind"):
            arr = self.root[f"event_{key}"]
            arr.resize((n_events,))
            events[key] = arr[:]
        events["kind"] = events["kind"].astype(np.int32)
        ckpt = {name: self.root[f"checkpoint/{name}"][...] for name in mark["names"]}
        self._samples, self._events = [], []
        self._committed_samples, self._committed_events = n_samples, n_events
        self.root.attrs.update({"status": "running", "committed_samples": n_samples, "committed_events": n_events,
                                "resumed": int(self.root.attrs.get("resumed", 0)) + 1})
        self._last_flush = wallclock.monotonic()
        self.checkpoint_due = False
        return self, ckpt, events

    def write_checkpoint(self, ckpt: dict) -> None:
        """Store the driver's checkpoint (name -> array) beside the data flushed with it; the
        ``checkpoint`` attribute, written last, makes it valid."""
        if not hasattr(self, "_checkpoint_arrays"):
            self._checkpoint_arrays = {}
        group = self.root.require_group("checkpoint")
        for name, values in ckpt.items():
            values = np.asarray(values)
            arr = self._checkpoint_arrays.get(name)
            if arr is None or arr.shape != values.shape or arr.dtype != values.dtype:
                arr = group.create_array(name, shape=values.shape, dtype=values.dtype, overwrite=True,
                                         chunks=values.shape if values.size else (1,))
                self._checkpoint_arrays[name] = arr
            if values.size:
                arr[...] = values
        self.root.attrs["checkpoint"] = {"samples": self._committed_samples, "events": self._committed_events,
                                         "names": sorted(ckpt)}
        self.checkpoint_due = False

    def _array(self, name, shape, dtype, dims, fill, chunks=None):
        return self.root.create_array(name, shape=shape, dtype=dtype, chunks=chunks or shape or (1,),
                                      dimension_names=dims, fill_value=fill)

    # -- observer hooks --------------------------------------------------------------------
    def on_sync(self, snapshot, status: np.ndarray) -> None:
        t = np.where(snapshot.running, snapshot.time, np.nan)
        a = np.where(snapshot.running, snapshot.crack_length, -1).astype(np.int32)
        self._samples.append((t, a))
        if snapshot.events["time"].size:
            self._events.append(snapshot.events)
        if wallclock.monotonic() - self._last_flush >= self.flush_seconds:
            self.flush()

    def flush(self) -> None:
        if self._samples:
            t = np.stack([s[0] for s in self._samples], axis=1)
            a = np.stack([s[1] for s in self._samples], axis=1)
            n0, n1 = self._committed_samples, self._committed_samples + t.shape[1]
            for name, block in (("time", t), ("crack_length", a)):
                arr = self.root[name]
                arr.resize((self.replica_count, n1))
                arr[:, n0:n1] = block
            self._committed_samples = n1
            self._samples = []
        if self._events:
            ev = {k: np.concatenate([e[k] for e in self._events]) for k in self._events[0]}
            n0, n1 = self._committed_events, self._committed_events + ev["time"].size
            for key in ("time", "replica", "row", "column", "kind"):
                arr = self.root[f"event_{key}"]
                arr.resize((n1,))
                arr[n0:n1] = ev[key].astype(arr.dtype)
            self._committed_events = n1
            self._events = []
        # Commit only after the data are on disk.
        self.root.attrs.update({"committed_samples": self._committed_samples,
                                "committed_events": self._committed_events})
        self._last_flush = wallclock.monotonic()
        self.checkpoint_due = True

    def finish(self, per_replica: dict, displacement: np.ndarray, bonds: np.ndarray, extra: dict | None = None,
               attrs: dict | None = None) -> None:
        """Write the results and mark the store complete.

        per_replica: name -> [R] array; extra: name -> (dimension names, array) for results
        on other axes (e.g. the dynamic test's V(eps) curve); attrs: summary attributes.
        """
        self.flush()
        arrays = {name: (("replica",), values) for name, values in per_replica.items()}
        arrays.update(extra or {})
        for name, (dims, values) in arrays.items():
            values = np.asarray(values)
            if name not in self.root:
                fill = False if values.dtype == bool else (-1 if values.dtype.kind in "iu" else np.nan)
                self._array(name, values.shape, values.dtype, tuple(dims), fill,
                            chunks=values.shape if values.size else (1,))
            if values.size:
                self.root[name][...] = values
        self.root["displacement"][:] = displacement
        self.root["bonds"][:] = bonds
        self.root.attrs.update({**(attrs or {}), "status": "complete"})

    def fail(self, message: str) -> None:
        try:
            self.flush()
        finally:
            self.root.attrs.update({"status": "failed", "error": message})


def _claim(root) -> None:
    """Record which process writes the store (see :func:`check_writable`)."""
    import os
    import socket

    root.attrs["writer"] = {"pid": os.getpid(), "host": socket.gethostname()}


def check_resumable(path: str | Path, config: dict) -> str:
    """What to do with an existing store at ``path`` for a run of ``config``: "resume" (a partial
    store of the same config with a checkpoint) or "restart" (partial, same config, killed before
    its first checkpoint). Raises StoreError when it is complete, of another config or schema,
    or being written by a live process on this host."""
    import os
    import socket

    try:
        attrs = dict(zarr.open_group(str(path), mode="r").attrs)
    except Exception:
        raise StoreError(f"{path} exists already and is not a results store: give each run its own directory")
    if attrs.get("schema_version") != SCHEMA_VERSION:
        raise StoreError(f"{path}: schema_version {attrs.get('schema_version')!r} is not supported by warpcrack "
                         f"{__version__} (supported: {SCHEMA_VERSION})")
    if attrs.get("status") == "complete":
        raise StoreError(f"{path} exists already and is complete: give each run its own directory "
                         "(hydra.run.dir, or let Hydra choose one)")
    writer = attrs.get("writer") or {}
    pid = writer.get("pid")
    if writer.get("host") == socket.gethostname() and pid not in (None, os.getpid()) and _alive(int(pid)):
        raise StoreError(f"{path} is being written by process {pid}: two runs never write one store")
    if _comparable(attrs.get("config")) != _comparable(config):
        raise StoreError(f"{path} exists already, from a different config: resume needs the same config, "
                         "else give the run its own directory")
    return "resume" if "checkpoint" in attrs else "restart"


def _alive(pid: int) -> bool:
    """Whether process ``pid`` exists on this host (one we may not signal exists too)."""
    import os

    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False  # that writer is gone: the store is partial
    except PermissionError:
        return True
    return True


VOLATILE_KEYS = (("run", "progress"), ("output", "flush_seconds"), ("output", "plots"))


def _comparable(config: dict | None) -> dict | None:
    """A config without the keys that do not change results (progress bar, flush cadence, plots)."""
    import copy

    if config is None:
        return None
    config = copy.deepcopy(config)
    for group, key in VOLATILE_KEYS:
        config.get(group, {}).pop(key, None)
    return config


def open_results(path: str | Path):
    """Load a results store as an in-memory ``xarray.Dataset``, trimmed to its committed entries.

    The dataset's ``attrs`` carry the store's status; a store whose status is not
    ``complete`` is partial (running, killed or failed) and says so.
    """
    import xarray as xr

    path = Path(path)
    try:
        group = zarr.open_group(str(path), mode="r")
    except Exception as exc:  # zarr raises several types for "not a store"
        raise StoreError(f"{path}: not a warpcrack results store ({exc.__class__.__name__})") from None
    attrs = dict(group.attrs)
    version = attrs.get("schema_version")
    if version != SCHEMA_VERSION:
        raise StoreError(f"{path}: schema_version {version!r} is not supported by warpcrack {__version__} "
                         f"(supported: {SCHEMA_VERSION})")
    # Arrays are trimmed one by one: after a kill mid-append they can differ in length,
    # which xarray.open_zarr would refuse.
    committed = {"sample": int(attrs["committed_samples"]), "event": int(attrs["committed_events"])}
    variables = {}
    for name, arr in group.arrays():
        dims = tuple(arr.metadata.dimension_names)
        index = tuple(slice(0, committed[d]) if d in committed else slice(None) for d in dims)
        variables[name] = (dims, arr[index])
    return xr.Dataset(variables, attrs=attrs)

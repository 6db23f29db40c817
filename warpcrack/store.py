"""Zarr v3 results store: an observing writer, and a verifying reader that returns xarray Datasets.

Schema version 5 (docs/DATA.md). Every array carries ``dimension_names`` and CF attributes
(:mod:`warpcrack.metadata`): ``long_name``; a quantity ``units`` "1" (a number of the model's units) and
its dimension in ``model_units``; a coded one ``flag_values`` or ``flag_masks`` and ``flag_meanings``. The
per-replica inputs (``strain`` or ``speed``) are coordinates of the arrays along ``replica`` (their
``coordinates`` attribute), and ``replica``, ``row``, ``column`` (and, once complete, ``sample``,
``event`` and the dimensions of the results) are index arrays. A complete store's metadata is
consolidated, so ``xarray.open_zarr(path)`` opens it as it is. :func:`open_results` returns a Dataset
whose attributes are netCDF types only (``ds.to_netcdf`` writes it): the nested root attributes become
JSON text, named in ``json_attributes``, and :func:`attribute` and :func:`stored_config` read them back.

root attributes
    schema_version, warpcrack_version, model, protocol, device, config (resolved), units (the model
    units' symbols), unit_system (the same as text),
    replica_coordinates (the names of the per-replica inputs),
    status ("running" | "complete" | "failed" | "interrupted"), error (when failed),
    interruption (when interrupted: the signal), committed_samples, committed_events
    (trust only these many entries on read), checkpoint (the current slot, see below),
    record_arrays (what a partial store holds; the rest are results, read once complete),
    summary_names (dynamic: the per-replica arrays and attributes of the printed summary),
    writer (pid, host), resumed (count), stop_reason_names (the codes of stop_reason, also its flags).
per replica ``(replica)``
    strain, energy_release_rate, velocity, velocity_stderr, velocity_points,
    velocity_steadiness, propagated, stop_reason, final_time, final_crack_length.
time series ``(replica, sample)``
    time, crack_length (NaN / -1 once the replica has stopped).
break events ``(event)``
    event_time, event_replica, event_row, event_column, event_kind (0 vertical, 1 shear).
final field ``(replica, row, column)``
    displacement (float32, length), bonds (uint8 bits: 1 = up spring, 2 = right spring).

Crash consistency. Every file the store writes is written whole or not at all (zarr's local
store writes a temporary file and renames it into place, zarr >= 3.1.3), and the protocol
builds on that:

* **One writer.** Before anything is created or read, the writer takes an exclusive
  ``flock`` on ``<store>.lock`` beside the store (:class:`StoreLock`). The kernel drops it
  when the process dies, however it dies, so no lock is ever stale on one host; across
  hosts it holds where the shared filesystem supports locks (NFSv4, Lustre with ``flock``).
  A second run into the same store stops with one line naming the holder.
* **Creation** happens in ``<store>.creating``, renamed to ``<store>`` once every array and
  the whole header exist: a store that exists has its header.
* **Commits.** Each group of attributes is written in one file write. A flush appends the
  data first and then commits the counts; a reader trusts only the committed entries.
* **Checkpoints** alternate between two groups, ``checkpoint_a`` and ``checkpoint_b``: each is
  written into the one that is not current, and the attribute naming it (with the sample and
  event counts it pairs with) is the commit. The current checkpoint is never written, so a
  kill leaves it whole: the old checkpoint or the new one, never a mix.
* **Resume** commits the checkpoint's counts (status ``running``) before cutting the arrays
  back to them, so a kill during the resume leaves a store that resumes again.
* **Damage** is detected on read: every chunk carries a CRC-32C checksum, every chunk of
  the committed region must exist (empty chunks are written too), and the committed counts
  and the checkpoint must fit the arrays. Any failure is one line (:class:`StoreError`),
  never data.
"""

from __future__ import annotations

import errno
import hashlib
import json
import os
import shutil
import socket
import time as wallclock
import warnings
from contextlib import contextmanager
from pathlib import Path

import numpy as np
import zarr

from . import interrupt
from .version import __version__
from .metadata import UNIT_NAMES, UNIT_SYSTEM, annotate, attributes

SCHEMA_VERSION = 5
# version 1: no checksums and no chunk manifest; version 2: no units, coordinates or consolidated
# metadata (open_results adds the first two in memory); version 3: no digests (the manifest of a
# complete store, the checkpoint's); version 4: the model units as ``units`` (``d/time``), no flags and no
# unit_system (open_results reads each in this schema's terms). All are read, never resumed.
READABLE_SCHEMAS = (1, 2, 3, 4, 5)
STATUSES = ("running", "complete", "failed", "interrupted")
EVENT_CHUNK = 2**17  # events per chunk (1 MiB of times): a flush appends to one or two chunks
CHUNK_BYTES = 4 * 2**20  # the field, checkpoint arrays and results: chunks of a few MiB, cut along the first axis
SERIES_CHUNK_BYTES = 2**20  # the time series: replicas x samples blocks, so that a flush rewrites little
SERIES_REPLICAS = 1024  # replicas per time-series chunk
CHECKPOINT_SLOTS = ("checkpoint_a", "checkpoint_b")  # written in turn: the current one is never touched
CHECKPOINT_OVERHEAD = 0.1  # the most of a run's wall time its periodic checkpoints may take (Writer._next_checkpoint)
CHECKPOINT_CHEAP = 0.5  # seconds: a checkpoint this quick follows every flush (1/4 of the default 2 s at most)
COMMITTED_DIMS = {"sample": "committed_samples", "event": "committed_events"}


class StoreError(RuntimeError):
    """The store cannot be used as asked (message: one line)."""


# The file system refused a write: full (ENOSPC, EDQUOT), read-only (EROFS) or not ours (EACCES,
# EPERM). An outcome, not a bug: the run stops in one line with EXIT_STORAGE (sysexits' EX_IOERR).
STORAGE_ERRNOS = frozenset({errno.ENOSPC, errno.EDQUOT, errno.EROFS, errno.EACCES, errno.EPERM})
EXIT_STORAGE = 74


class UnsupportedSchema(StoreError):
    """A store of a schema this warpcrack does not read (a newer one): not damaged, but not verifiable here."""


class StorageError(StoreError):
    """A write was refused by the file system (message: one line); the store keeps its last
    checkpoint and resumes once it can be written again."""

    exit_code = EXIT_STORAGE


def storage_cause(exc: BaseException | None) -> BaseException | None:
    """The refused write behind ``exc`` (an OSError with one of STORAGE_ERRNOS, or a StorageError),
    looking through the exceptions it was raised from; else None."""
    seen = set()
    while exc is not None and id(exc) not in seen:
        seen.add(id(exc))
        if isinstance(exc, StorageError) or (isinstance(exc, OSError) and exc.errno in STORAGE_ERRNOS):
            return exc
        exc = exc.__cause__ or exc.__context__
    return None


def describe_refusal(exc: BaseException) -> str:
    """``ENOSPC: No space left on device`` for an OSError, else the error's own line."""
    if isinstance(exc, OSError) and exc.errno is not None:
        return f"{errno.errorcode.get(exc.errno, exc.errno)}: {exc.strerror or os.strerror(exc.errno)}"
    return str(exc).splitlines()[0] if str(exc) else exc.__class__.__name__


# -- the writer lock --------------------------------------------------------------------------
class StoreLock:
    """An exclusive, non-blocking ``flock`` on ``<store>.lock``, held while a run writes ``store``.

    The lock file stays behind (it is only a name); the lock is the kernel's, released when the
    holder exits or dies. While held, the file records the holder (pid, host) for the error message."""

    def __init__(self, store: str | Path):
        self.store = Path(store)
        self.path = self.store.with_name(self.store.name + ".lock")
        self._fd: int | None = None

    def acquire(self) -> "StoreLock":
        import fcntl

        try:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            fd = os.open(self.path, os.O_RDWR | os.O_CREAT, 0o644)
        except OSError as exc:
            raise StoreError(f"{self.path.parent}: cannot write the run here ({exc.strerror})") from None
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            holder = os.pread(fd, 4096, 0).decode(errors="replace").strip()
            os.close(fd)
            raise StoreError(f"{self.store} is being written by another run ({holder or 'holder unknown'}): "
                             "two runs never write one store") from None
        os.ftruncate(fd, 0)
        os.pwrite(fd, json.dumps({"pid": os.getpid(), "host": socket.gethostname()}).encode(), 0)
        self._fd = fd
        return self

    def release(self) -> None:
        if self._fd is not None:
            try:  # the holder is named only while it holds: a relaunch refused under the lock leaves the file as found
                os.ftruncate(self._fd, 0)
            except OSError:
                pass  # a file system gone read-only: the stale name is harmless, the flock is the lock
            os.close(self._fd)  # closing the only descriptor drops the flock
            self._fd = None

    def __enter__(self) -> "StoreLock":
        return self.acquire()

    def __exit__(self, *exc) -> None:
        self.release()


# -- the writer ---------------------------------------------------------------------------------
class ZarrWriter:
    """Observes the simulation at host reads and appends to ``results.zarr``; never mutates state.

    The caller holds the store's :class:`StoreLock` for the writer's whole life."""

    def __init__(self, path: str | Path, replica_count: int, grid_shape: tuple[int, int], attrs: dict,
                 replica_coords: dict, flush_seconds: float = 2.0, sample_events: bool = False):
        self.path = Path(path)
        self.replica_count = replica_count
        self.flush_seconds = flush_seconds
        if self.path.exists():  # two runs never write one store
            raise StoreError(f"{self.path} exists already: give each run its own directory "
                             "(hydra.run.dir, or let Hydra choose one)")
        building = self.path.with_name(self.path.name + ".creating")
        shutil.rmtree(building, ignore_errors=True)  # a creation killed before its rename
        try:
            with _writing(hurry_at_end=False):  # a second signal waits for the writer: it labels the store
                root = zarr.open_group(str(building), mode="w-", zarr_format=3)
                R = replica_count
                rows, cols = grid_shape
                for dim, size in (("replica", R), ("row", rows), ("column", cols)):
                    _create(root, dim, (size,), np.int32, (dim,), -1)[:] = np.arange(size, dtype=np.int32)
                for name, values in replica_coords.items():
                    _create(root, name, (R,), np.float64, ("replica",), np.nan)[:] = values
                self.coordinates = " ".join(replica_coords)  # of every array along replica
                _create(root, "time", (R, 0), np.float64, ("replica", "sample"), np.nan, chunks=series_chunks(R),
                        coordinates=self.coordinates)
                _create(root, "crack_length", (R, 0), np.int32, ("replica", "sample"), -1, chunks=series_chunks(R),
                        coordinates=self.coordinates)
                for name, dtype in (("event_time", np.float64), ("event_replica", np.int32), ("event_row", np.int32),
                                    ("event_column", np.int32), ("event_kind", np.int8)):
                    _create(root, name, (0,), dtype, ("event",), 0, chunks=(EVENT_CHUNK,))
                if sample_events:  # a shard's store: where each host read's events begin, for the merge
                    _create(root, "sample_events", (0,), np.int64, ("sample",), 0, chunks=(EVENT_CHUNK,))
                # the final field, written now as fill so that every chunk exists from the start
                _create(root, "displacement", (R, rows, cols), np.float32, ("replica", "row", "column"), np.nan,
                        chunks=chunks_along_first((R, rows, cols), 4), coordinates=self.coordinates)[...] = np.nan
                _create(root, "bonds", (R, rows, cols), np.uint8, ("replica", "row", "column"), 0,
                        chunks=chunks_along_first((R, rows, cols), 1), coordinates=self.coordinates)[...] = 0
                record = sorted(name for name, _ in root.arrays())  # what a partial store holds
                root.update_attributes({**attrs, "schema_version": SCHEMA_VERSION, "warpcrack_version": __version__,
                                        "status": "running", "committed_samples": 0, "committed_events": 0,
                                        "record_arrays": record, "writer": _holder(), "units": UNIT_NAMES,
                                        "unit_system": UNIT_SYSTEM, "replica_coordinates": list(replica_coords)})
                os.rename(building, self.path)
        except OSError as exc:
            kind = StorageError if storage_cause(exc) is not None else StoreError
            raise kind(f"{self.path}: cannot create the store ({describe_refusal(exc)})") from None
        self.root = _open(self.path, "r+")
        self.sample_events = sample_events
        self._samples: list[tuple[np.ndarray, np.ndarray]] = []
        self._events: list[dict] = []
        self._committed_samples = 0
        self._committed_events = 0
        self._checkpoint_mark: dict | None = None  # the current checkpoint record
        self._digests = RecordDigests()
        self._slot_arrays: dict = {}  # slot -> name -> array handle (created once per slot and shape)
        self._last_flush = wallclock.monotonic()
        self.checkpoint_due = False  # the driver writes a checkpoint after each flush, CHECKPOINT_OVERHEAD allowing
        self._next_checkpoint = 0.0  # wall clock before which a periodic flush asks for none
        self._asked = float("inf")  # wall clock when the checkpoint now due was asked for

    @classmethod
    def resume(cls, path: str | Path, replica_count: int, flush_seconds: float = 2.0):
        """Reopen a partial store at its last checkpoint that verifies: (writer, checkpoint arrays,
        events before it).

        The current checkpoint is tried first, then the one before it (the other slot); each must
        match its digest, which covers its arrays, its names and counts, and the record's series and
        events up to those counts. None verifies: :class:`NoUsableCheckpoint` (the caller restarts
        the run afresh). The sample and event arrays are then cut back to the checkpoint's counts,
        so that the resumed run appends exactly what the uninterrupted run would have."""
        self = cls.__new__(cls)
        self.path = Path(path)
        self.replica_count = replica_count
        self.flush_seconds = flush_seconds
        self.root = _open(self.path, "r+")
        attrs = verified_attributes(self.path, self.root, checkpoint=False)
        self.coordinates = " ".join(attrs.get("replica_coordinates", ()))
        failures = []
        for key in ("checkpoint", "checkpoint_previous"):
            mark = attrs.get(key)
            if mark is None:
                continue
            try:
                ckpt, events, digests = _verified_checkpoint(self.path, self.root, attrs, mark)
                break
            except StoreError as exc:
                failures.append(f"{key}: {exc}")
        else:
            raise NoUsableCheckpoint(f"{self.path}: no checkpoint verifies ({'; '.join(failures) or 'none written'})")
        self.skipped_checkpoints = failures  # the newer one that did not verify, if any (said by the caller)
        n_samples, n_events = int(mark["samples"]), int(mark["events"])
        kept = {k: v for k, v in attrs.items() if k not in ("error", "interruption", "checkpoint_previous")}
        with _writing(hurry_at_end=False):  # a second signal waits for the writer: it labels the store
            _remove_orphans(self.path)
            # commit the checkpoint's counts first: a kill below leaves a store that resumes again
            self.root.attrs.put({**kept, "checkpoint": mark, "status": "running", "committed_samples": n_samples,
                                 "committed_events": n_events, "resumed": int(attrs.get("resumed", 0)) + 1,
                                 "writer": _holder()})
            for name in SERIES_NAMES:
                self.root[name].resize((replica_count, n_samples))
            self.sample_events = "sample_events" in self.root
            if self.sample_events:
                self.root["sample_events"].resize((n_samples,))
            for name in EVENT_NAMES:
                self.root[name].resize((n_events,))
        self._digests = digests
        self._samples, self._events = [], []
        self._slot_arrays = {}
        self._committed_samples, self._committed_events = n_samples, n_events
        self._checkpoint_mark = mark
        self._last_flush = wallclock.monotonic()
        self.checkpoint_due = False
        self._next_checkpoint = 0.0
        self._asked = float("inf")
        return self, ckpt, events

    def write_checkpoint(self, ckpt: dict) -> None:
        """Store the driver's checkpoint (name -> array) in the slot that is not current; the
        ``checkpoint`` attribute, one write naming that slot with the counts flushed with it and
        the digest of both, makes it current, and keeps the one before as ``checkpoint_previous``.
        The current slot is never written, so a kill leaves it whole."""
        # its cost from the moment it was asked for: the driver's gather of the state (device to host) and the write
        started = min(self._asked, wallclock.monotonic())
        current = self._checkpoint_mark["group"] if self._checkpoint_mark else None
        slot = CHECKPOINT_SLOTS[1] if current == CHECKPOINT_SLOTS[0] else CHECKPOINT_SLOTS[0]
        arrays = self._slot_arrays.setdefault(slot, {})
        values_of = {key: np.asarray(values) for key, values in ckpt.items()}
        with _writing():
            group = self.root.require_group(slot)
            for key, values in values_of.items():
                arr = arrays.get(key)
                if arr is None or arr.shape != values.shape or arr.dtype != values.dtype:
                    arr = _create(group, key, values.shape, values.dtype, None, 0,
                                  chunks=chunks_along_first(values.shape, values.itemsize), overwrite=True)
                    arrays[key] = arr
                if values.size:
                    arr[...] = values
            mark = {"group": slot, "samples": self._committed_samples, "events": self._committed_events,
                    "names": sorted(ckpt)}
            mark["digest"] = checkpoint_digest(mark, values_of, self._digests.hexdigests())
            self.root.update_attributes({"checkpoint": mark, "checkpoint_previous": self._checkpoint_mark})
        self._checkpoint_mark = mark
        self.checkpoint_due = False
        finished = wallclock.monotonic()
        cost = finished - started
        # flush_seconds = 0 asks for everything durable at every host read: a checkpoint each, whatever it costs
        spaced = cost > CHECKPOINT_CHEAP and self.flush_seconds > 0.0
        self._next_checkpoint = finished + cost / CHECKPOINT_OVERHEAD if spaced else 0.0

    # -- observer hooks --------------------------------------------------------------------
    def on_sync(self, snapshot, status: np.ndarray) -> None:
        t = np.where(snapshot.running, snapshot.time, np.nan)
        a = np.where(snapshot.running, snapshot.crack_length, -1).astype(np.int32)
        self._samples.append((t, a, snapshot.events["time"].size))
        if snapshot.events["time"].size:
            self._events.append(snapshot.events)
        if wallclock.monotonic() - self._last_flush >= self.flush_seconds:
            with _writing():
                self._flush()
            # a checkpoint follows the flush unless the last one cost over CHECKPOINT_CHEAP and writing one now would
            # take more than CHECKPOINT_OVERHEAD of the time since (4096 inertial replicas: 0.5 GB, seconds a write)
            self._asked = wallclock.monotonic()
            self.checkpoint_due = self._asked >= self._next_checkpoint

    def append(self, time: np.ndarray, crack_length: np.ndarray, events: dict, sample_events: np.ndarray) -> None:
        """A whole record at once (the merge of a sharded run): ``time`` and ``crack_length`` [R, n] of n host
        samples, the events (dict of [m] arrays) in the order they were logged, ``sample_events`` [n] of them
        per sample; one flush."""
        self._samples.extend((time[:, k], crack_length[:, k], int(c)) for k, c in enumerate(sample_events))
        if events["time"].size:
            self._events.append(events)
        self.flush()

    def flush(self) -> None:
        """Make the record durable now, and ask for a checkpoint with it whatever its cost (a stop signal, a
        merge's whole record)."""
        with _writing():
            self._flush()
        self.checkpoint_due = True
        self._asked = wallclock.monotonic()

    def _flush(self) -> None:
        if self._samples:
            blocks = {"time": np.stack([s[0] for s in self._samples], axis=1),
                      "crack_length": np.stack([s[1] for s in self._samples], axis=1)}
            if self.sample_events:
                blocks["sample_events"] = np.array([s[2] for s in self._samples], dtype=np.int64)
            n0 = self._committed_samples
            n1 = n0 + blocks["time"].shape[1]
            for name, block in blocks.items():
                arr = self.root[name]
                if block.ndim == 2:
                    arr.resize((self.replica_count, n1))
                    arr[:, n0:n1] = block
                else:
                    arr.resize((n1,))
                    arr[n0:n1] = block
                self._digests.add(name, block)
            self._committed_samples = n1
            self._samples = []
        if self._events:
            ev = {k: np.concatenate([e[k] for e in self._events]) for k in self._events[0]}
            n0, n1 = self._committed_events, self._committed_events + ev["time"].size
            for name in EVENT_NAMES:
                arr = self.root[name]
                arr.resize((n1,))
                values = ev[name.removeprefix("event_")].astype(arr.dtype)
                arr[n0:n1] = values
                self._digests.add(name, values)
            self._committed_events = n1
            self._events = []
        # Commit only after the data are on disk.
        self.root.update_attributes({"committed_samples": self._committed_samples,
                                     "committed_events": self._committed_events})
        self._last_flush = wallclock.monotonic()

    def finish(self, per_replica: dict, displacement: np.ndarray, bonds: np.ndarray, extra: dict | None = None,
               attrs: dict | None = None) -> None:
        """Write the results and mark the store complete (the last write, with the summary attrs
        and the manifest: every array's shape and a digest of each of its chunks).

        per_replica: name -> [R] array; extra: name -> (dimension names, array) for results
        on other axes (e.g. the dynamic test's V(eps) curve); attrs: summary attributes.
        """
        self.flush()
        with _writing(hurry_at_end=False):  # once it starts, the finish is the quickest way out
            self._finish(per_replica, displacement, bonds, extra, attrs)

    def _finish(self, per_replica, displacement, bonds, extra, attrs) -> None:
        arrays = {name: (("replica",), values) for name, values in per_replica.items()}
        arrays.update(extra or {})
        # the appended dimensions, and those of the results, get their index arrays now that their
        # lengths are final
        sizes = {"sample": self._committed_samples, "event": self._committed_events}
        for dims, values in (extra or {}).values():
            sizes.update(zip(dims, np.shape(values)))
        for dim, size in sizes.items():
            arrays[dim] = ((dim,), np.arange(size, dtype=np.int64))
        for name, (dims, values) in arrays.items():
            values = np.asarray(values)
            fill = False if values.dtype == bool else (-1 if values.dtype.kind in "iu" else np.nan)
            coordinates = {"replica": self.coordinates, "static_point": "static_strain"}.get(dims[0])
            arr = _create(self.root, name, values.shape, values.dtype, tuple(dims), fill,
                          chunks=chunks_along_first(values.shape, values.itemsize), overwrite=True,
                          coordinates=coordinates)
            if values.size:
                arr[...] = values
        self.root["displacement"][:] = displacement
        self.root["bonds"][:] = bonds
        _remove_orphans(self.path)
        manifest = store_manifest(self.path, self.root)
        self.root = seal(self.path)
        self.root.update_attributes({**(attrs or {}), "manifest": manifest, "status": "complete"})

    def fail(self, message: str) -> None:
        with _writing(hurry_at_end=False):
            try:
                self.flush()
            finally:
                self.root.update_attributes({"status": "failed", "error": message or "(no message)"})

    def interrupt(self, cause: dict) -> None:
        """Mark the store ``interrupted`` (resumable from its last checkpoint): after a stop signal
        (``cause`` {"signal": name}, with "hurried" after a second one) or a refused write ({"error": ...}).
        A store that cannot be written any more keeps the status it had (running: it resumes all the same)."""
        _label(self.root, {"status": "interrupted", "interruption": {
            **cause, "checkpoint": self._checkpoint_mark["group"] if self._checkpoint_mark else None}})


def _label(group, attrs: dict) -> None:
    """Commit ``attrs`` (a store's end label) on the way out of a run; a second signal does not cut it, and a
    store the file system no longer lets us write keeps the label it had (the refusal is reported by the caller)."""
    with _writing(hurry_at_end=False):
        try:
            group.update_attributes(attrs)
        except OSError as exc:
            if storage_cause(exc) is None:
                raise


class NoUsableCheckpoint(StoreError):
    """Neither checkpoint of a partial store verifies: the run is started afresh."""


SERIES_NAMES = ("time", "crack_length")
EVENT_NAMES = ("event_time", "event_replica", "event_row", "event_column", "event_kind")


def _crc32c(values: np.ndarray, crc: int = 0) -> int:
    """The CRC-32C of ``values``' bytes in C order, continuing ``crc`` (hardware-accelerated: checkpoints of
    thousands of replicas are hundreds of MB, and BLAKE2b over them would cost as much as writing them)."""
    import google_crc32c

    return google_crc32c.extend(crc, memoryview(np.ascontiguousarray(values).reshape(-1).view(np.uint8)))


class RecordDigests:
    """Running checksums of the record a partial store holds up to its committed counts: each time
    series sample after sample (its [R] column: a block's transpose), each event array and
    ``sample_events`` entry after entry, with their byte counts. Updated at each flush; a checkpoint's
    digest includes them, so that its counts and the record under them are verified with it before a resume."""

    def __init__(self):
        self._sums: dict[str, tuple[int, int]] = {}  # name -> (CRC-32C, bytes)

    def add(self, name: str, block: np.ndarray) -> None:
        """``block``: the [R, k] samples of a series, or the [k] entries of a 1-D record array."""
        crc, size = self._sums.get(name, (0, 0))
        ordered = block.T if block.ndim == 2 else block
        self._sums[name] = (_crc32c(ordered, crc), size + ordered.nbytes)

    def hexdigests(self) -> dict:
        """name -> checksum of the arrays with entries: an empty one is left out, so that a checkpoint taken
        before the first event (the writer has no sum for the event arrays yet) verifies against the store's
        record read back (empty event arrays there)"""
        return {name: f"{crc:08x}:{size}" for name, (crc, size) in sorted(self._sums.items()) if size}

    @classmethod
    def of_store(cls, path: Path, root, samples: int, events: int) -> "RecordDigests":
        """The digests of the record in ``root`` up to ``samples`` and ``events`` (read back in blocks)."""
        self = cls()
        sizes = {"sample": samples, "event": events}
        for name in (*SERIES_NAMES, "sample_events", *EVENT_NAMES):
            if name not in root:
                continue
            arr = root[name]
            n = sizes["event" if name.startswith("event_") else "sample"]
            step = max(1, arr.chunks[-1])
            for k0 in range(0, n, step):
                cut = slice(k0, min(n, k0 + step))
                index = (slice(None), cut) if arr.ndim == 2 else cut
                self.add(name, _read(path, arr, name, index))
            if n == 0:
                self._sums.setdefault(name, (0, 0))
        return self


def checkpoint_digest(mark: dict, arrays: dict, record: dict) -> str:
    """The digest (BLAKE2b) of a checkpoint: its record fields (slot, counts, names), every array's dtype,
    shape and CRC-32C of its bytes, and the record's running checksums (:class:`RecordDigests`) at its counts."""
    arrays = {name: f"{np.asarray(v).dtype.str}:{np.shape(v)}:{_crc32c(np.asarray(v)):08x}"
              for name, v in sorted(arrays.items())}
    fields = {k: mark[k] for k in ("group", "samples", "events", "names")}
    document = json.dumps({"fields": fields, "arrays": arrays, "record": record}, sort_keys=True)
    return hashlib.blake2b(document.encode(), digest_size=16).hexdigest()


def _verified_checkpoint(path: Path, root, attrs: dict, mark) -> tuple[dict, dict, RecordDigests]:
    """(checkpoint arrays, events before it, record digests at its counts) of the checkpoint record
    ``mark``, after checking it against its digest; StoreError (one line) when it does not match."""
    committed = {d: attrs.get(k) for d, k in COMMITTED_DIMS.items()}
    ok = isinstance(mark, dict) and isinstance(mark.get("group"), str) and mark["group"] in CHECKPOINT_SLOTS \
        and mark["group"] in root and isinstance(mark.get("names"), list) and isinstance(mark.get("digest"), str) \
        and all(isinstance(mark.get(k), int) and not isinstance(mark.get(k), bool) and 0 <= mark[k] <= committed[d]
                for k, d in (("samples", "sample"), ("events", "event")))
    if not ok:
        raise StoreError(f"record {json.dumps(mark)[:100]} is not a checkpoint of this store")
    group = root[mark["group"]]
    missing = [n for n in mark["names"] if not isinstance(n, str) or n not in group]
    if missing:
        raise StoreError(f"{mark['group']} lacks {missing[0]!r}")
    ckpt = {n: _read(path, group[n], f"{mark['group']}/{n}") for n in mark["names"]}
    digests = RecordDigests.of_store(path, root, mark["samples"], mark["events"])
    if checkpoint_digest(mark, ckpt, digests.hexdigests()) != mark["digest"]:
        raise StoreError(f"{mark['group']} does not match its digest (its arrays, counts or the record under them "
                         "changed)")
    events = {name.removeprefix("event_"): _read(path, root[name], name, slice(0, mark["events"]))
              for name in EVENT_NAMES}
    events["kind"] = events["kind"].astype(np.int32)
    return ckpt, events, digests


@contextmanager
def _writing(hurry_at_end: bool = True):
    """A section of store writes: zarr writes every chunk, empty ones too (so that a missing chunk
    is damage, :func:`_check_chunks`; arrays take it when opened), and a second stop signal waits
    for the section's end (:func:`warpcrack.interrupt.shielded`), so that it never cuts a write."""
    with interrupt.shielded(hurry_at_end), zarr.config.set({"array.write_empty_chunks": True}):
        yield


def chunks_along_first(shape: tuple, itemsize: int, target: int = CHUNK_BYTES) -> tuple:
    """Chunks of an array of ``shape``: whole along every axis but the first, which is cut so that a
    chunk holds about ``target`` bytes (one entry at least); every length at least 1, for an empty
    array too, and () for a scalar."""
    shape = tuple(int(n) for n in shape)
    if not shape:
        return ()
    row = itemsize * int(np.prod([max(n, 1) for n in shape[1:]], dtype=np.int64))
    return (max(1, min(shape[0], target // row)), *(max(n, 1) for n in shape[1:]))


def series_chunks(replica_count: int) -> tuple[int, int]:
    """Chunks of the (replica, sample) time series: up to SERIES_REPLICAS replicas by enough samples for
    about SERIES_CHUNK_BYTES of float64 (64 to 4096), so that each flush rewrites at most that per block."""
    replicas = max(1, min(replica_count, SERIES_REPLICAS))
    return replicas, int(np.clip(SERIES_CHUNK_BYTES // (8 * replicas), 64, 4096))


def _holder() -> dict:
    return {"pid": os.getpid(), "host": socket.gethostname()}


def _create(group, name, shape, dtype, dims, fill, chunks=None, overwrite=False, coordinates=None):
    """An array with a CRC-32C checksum on every chunk (created inside :func:`_writing`, so that
    every chunk is written, empty ones too). A data array (one with ``dims``) carries its units
    and long name, and ``coordinates`` (names, space-separated) when given."""
    from zarr.codecs import Crc32cCodec, ZstdCodec

    described = {}
    if dims is not None:
        described = attributes(name)
        if coordinates and name not in coordinates.split():
            described["coordinates"] = coordinates
    return group.create_array(name, shape=shape, dtype=dtype, chunks=chunks or shape or (1,),
                              dimension_names=dims, fill_value=fill, attributes=described,
                              compressors=(ZstdCodec(level=1), Crc32cCodec()), overwrite=overwrite)


def _open(path: Path, mode: str):
    """The store's root group as its files say, never through consolidated metadata: the writer and
    the verifier must see every array as it is on disk (a consolidation is a snapshot)."""
    return zarr.open_group(str(path), mode=mode, zarr_format=3, use_consolidated=False)


ORPHAN_SUFFIX = ".partial"  # zarr's temporary files (``zarr.<uuid>.partial``): a write cut short by a kill


def _damage_is_a_store_error(function):
    """``function``, with what zarr raises for a metadata document it cannot parse (a truncated or emptied
    ``zarr.json`` of an array or a group: JSONDecodeError, a validation error) turned into a StoreError."""
    import functools

    @functools.wraps(function)
    def checked(path, *args, **kwargs):
        try:
            return function(path, *args, **kwargs)
        except StoreError:
            raise
        except Exception as exc:  # zarr raises several types for a malformed document
            line = str(exc).splitlines()[0][:80] if str(exc) else ""
            raise StoreError(f"{path}: a zarr.json of the store cannot be read ({exc.__class__.__name__}"
                             f"{': ' + line if line else ''}): the store is damaged") from None

    return checked


def _quiet_about_orphans(function):
    """``function``, with zarr's warning about a temporary file of a write cut short by a kill (not
    part of the store; removed under the writer's lock at resume and finish) kept quiet: a reader
    lists the store as it is, orphans aside."""
    import functools

    @functools.wraps(function)
    def quietly(*args, **kwargs):
        with warnings.catch_warnings():
            warnings.filterwarnings("ignore", message=r"Object at .*\.partial is not recognized", category=UserWarning)
            return function(*args, **kwargs)

    return quietly


def _remove_orphans(path: Path) -> list[Path]:
    """Remove what writes cut short by a kill left in the store at ``path``: zarr's ``*.partial``
    temporary files, and a ``.creating`` folder beside it. The caller holds the writer's lock."""
    path = Path(path)
    removed = [p for p in path.rglob(f"*{ORPHAN_SUFFIX}") if p.is_file()]
    for orphan in removed:
        orphan.unlink(missing_ok=True)
    building = path.with_name(path.name + ".creating")
    if building.exists():
        shutil.rmtree(building)
        removed.append(building)
    return removed


def _chunk_files(path: Path, name: str):
    """(key, file) of every chunk file of the array ``name`` in the store at ``path``: the key is the
    chunk's index as zarr names it ("0/1"; "c" for a 0-d array)."""
    folder = Path(path) / name / "c"
    if folder.is_file():
        yield "c", folder
        return
    if not folder.is_dir():
        return
    for file in folder.rglob("*"):
        if file.is_file() and not file.name.endswith(ORPHAN_SUFFIX):
            yield file.relative_to(folder).as_posix(), file


def _digest(file: Path) -> str:
    # BLAKE2b, not CRC-32C: a chunk file ends with the CRC-32C of what precedes it, so a CRC-32C of the whole
    # file is one constant (the CRC's residue) for every chunk, and would tell no chunk from another
    return hashlib.blake2b(file.read_bytes(), digest_size=16).hexdigest()


@_quiet_about_orphans
def store_manifest(path: Path, group) -> dict:
    """array name -> {"shape", "chunks": {chunk key: digest}} of every array of the store (its
    checkpoint slots aside, which carry digests of their own): the final commit records it, so that
    a chunk replaced by another, valid one, an array removed or reshaped, is found on read."""
    manifest = {}
    for name, arr in sorted(group.arrays(), key=lambda item: item[0]):
        manifest[name] = {"shape": list(arr.shape),
                          "chunks": {key: _digest(file) for key, file in sorted(_chunk_files(path, name))}}
    return manifest


def seal(path: Path):
    """Consolidate the metadata of the finished store at ``path`` into its root, and return the root
    opened through it, so that the final commit (status complete) keeps the consolidation: then
    ``xarray.open_zarr(path)`` opens the store with no warning. The writer holds the lock."""
    import warnings

    with warnings.catch_warnings():  # zarr: consolidated metadata is not yet in the v3 specification
        warnings.simplefilter("ignore", category=UserWarning)
        zarr.consolidate_metadata(str(path))
        return zarr.open_group(str(path), mode="r+", zarr_format=3, use_consolidated=True)


# -- reading and verifying ----------------------------------------------------------------------
@_quiet_about_orphans
def _attributes(path: Path):
    """(group, attrs) of the store at ``path``, or StoreError when it is not a results store."""
    try:
        group = _open(path, "r")
        attrs = dict(group.attrs)
    except Exception as exc:  # zarr raises several types for "not a store" (a truncated zarr.json: JSONDecodeError)
        raise StoreError(f"{path}: not a warpcrack results store, or its zarr.json is damaged "
                         f"({exc.__class__.__name__})") from None
    version = attrs.get("schema_version")
    if not isinstance(version, int) or isinstance(version, bool):
        raise StoreError(f"{path}: schema_version {version!r} is not a version: not a warpcrack results store, or "
                         "its zarr.json is damaged")
    if version not in READABLE_SCHEMAS:
        raise UnsupportedSchema(f"{path}: schema_version {version!r} is not supported by warpcrack {__version__} "
                         f"(supported: {', '.join(map(str, READABLE_SCHEMAS))})")
    return group, attrs


# The root attributes a reader relies on, with their types (schema 3 on; older stores lack some).
ATTRIBUTE_TYPES = {"model": str, "protocol": str, "config": dict, "record_arrays": list, "units": dict}
OPTIONAL_ATTRIBUTE_TYPES = {"error": str, "interruption": dict, "stop_reason_names": dict, "summary_names": dict,
                            "replica_coordinates": list, "writer": dict, "resumed": int, "manifest": dict,
                            "shard": dict, "unit_system": str}
PROTOCOL_NAMES = ("static", "dynamic")
# what every complete store holds, a shard's too (schema 4; the manifest names the rest)
COMPLETE_ARRAYS = ("replica", "row", "column", "sample", "event", *SERIES_NAMES, *EVENT_NAMES, "displacement",
                   "bonds", "stop_reason", "final_time", "final_crack_length")


def _check_schema(path: Path, group, attrs: dict) -> None:
    """The attributes a reader relies on, of the right types; StoreError naming the first that is not."""
    def damaged(what: str) -> StoreError:
        return StoreError(f"{path}: {what}: the store is damaged")

    if attrs["schema_version"] >= 3:
        for key, kind in ATTRIBUTE_TYPES.items():
            if not isinstance(attrs.get(key), kind):
                raise damaged(f"attribute {key} = {json.dumps(attrs.get(key))[:60]} is not a {kind.__name__}")
    for key, kind in OPTIONAL_ATTRIBUTE_TYPES.items():
        if key in attrs and not (isinstance(attrs[key], kind) and not isinstance(attrs[key], bool)):
            raise damaged(f"attribute {key} = {json.dumps(attrs[key])[:60]} is not a {kind.__name__}")
    if "protocol" in attrs and attrs["protocol"] not in PROTOCOL_NAMES:
        raise damaged(f"protocol {attrs['protocol']!r} is not one of {', '.join(PROTOCOL_NAMES)}")
    if attrs.get("status") == "failed" and not isinstance(attrs.get("error"), str):
        raise damaged("status failed without its error")
    record = attrs.get("record_arrays")
    if isinstance(record, list) and attrs["schema_version"] >= 3:
        for name in record:
            if not isinstance(name, str) or name not in group:
                raise damaged(f"the record's array {name!r} is missing")


def _check_manifest(path: Path, group, attrs: dict, names=None) -> None:
    """A complete store of schema 4 against its manifest: the same arrays with the same shapes, and
    the chunks of ``names`` (None: of every array) each with its digest. StoreError on the first
    difference."""
    manifest = attrs.get("manifest")
    if not isinstance(manifest, dict):
        raise StoreError(f"{path}: status complete but no manifest: the store is damaged")
    present = {name: arr for name, arr in group.arrays()}
    for name in sorted(set(manifest) | set(present) | set(COMPLETE_ARRAYS)):
        entry, arr = manifest.get(name), present.get(name)
        if arr is None:
            raise StoreError(f"{path}: array {name} is missing: the store is damaged")
        if not isinstance(entry, dict) or not isinstance(entry.get("chunks"), dict):
            raise StoreError(f"{path}: array {name} is not in the manifest: the store is damaged")
        if list(arr.shape) != entry.get("shape"):
            raise StoreError(f"{path}: array {name} has shape {list(arr.shape)}, the manifest {entry.get('shape')}: "
                             "the store is damaged")
        if names is not None and name not in names:
            continue
        folder = Path(path) / name / "c"
        for key, digest in entry["chunks"].items():
            file = folder if key == "c" else folder.joinpath(*key.split("/"))
            if not file.is_file():
                raise StoreError(f"{path}: chunk {key} of {name} is missing: the store is damaged")
            if _digest(file) != digest:
                raise StoreError(f"{path}: chunk {key} of {name} does not match the manifest (replaced or changed): "
                                 "the store is damaged")


@_quiet_about_orphans
@_damage_is_a_store_error
def verified_attributes(path: Path, group, checkpoint: bool = True, names=None) -> dict:
    """The root attributes, after checking that the store is whole: its status and the attributes a
    reader relies on, its committed counts against the arrays, every chunk of the committed region
    present (schema 2), the checkpoint group it names (``checkpoint``: a resume verifies its own
    checkpoints against their digests instead), the results a complete store must hold, and a complete
    store's manifest (schema 4; the chunk digests of ``names``, None: of every array). StoreError (one
    line) on the first thing that is wrong."""
    attrs = dict(group.attrs)
    status = attrs.get("status")
    if not isinstance(status, str) or status not in STATUSES:
        raise StoreError(f"{path}: status {status!r} is not one of {', '.join(STATUSES)}: the store is damaged")
    _check_schema(path, group, attrs)
    committed = {}
    for dim, key in COMMITTED_DIMS.items():
        value = attrs.get(key)
        if not isinstance(value, int) or isinstance(value, bool) or value < 0:
            raise StoreError(f"{path}: {key} = {value!r} is not a count: the store is damaged")
        committed[dim] = value
    for name, arr in _arrays(group, attrs):
        dims = tuple(arr.metadata.dimension_names or ())
        for axis, dim in enumerate(dims):
            if dim in committed and committed[dim] > arr.shape[axis]:
                raise StoreError(f"{path}: {COMMITTED_DIMS[dim]} = {committed[dim]} exceeds {name}'s "
                                 f"{arr.shape[axis]} entries: the store is damaged")
        if attrs["schema_version"] >= 2:
            region = tuple(min(committed.get(d, n), n) for d, n in zip(dims, arr.shape))
            _check_chunks(path, name, arr, region)
    if status == "complete":
        for name in ("stop_reason", "final_time", "final_crack_length"):
            if name not in group:
                raise StoreError(f"{path}: status complete but no {name}: the store is damaged")
        if attrs["schema_version"] >= 4:
            _check_manifest(path, group, attrs, names)
    mark = attrs.get("checkpoint")
    # (a complete store's checkpoints are what the run left: never read again, so not part of its verification)
    if checkpoint and status != "complete" and mark is not None and attrs["schema_version"] >= 2:
        ok = isinstance(mark, dict) and isinstance(mark.get("group"), str) and mark["group"] in group \
            and all(isinstance(mark.get(k), int) and 0 <= mark[k] <= committed[d]
                    for k, d in (("samples", "sample"), ("events", "event")))
        if ok:
            sub = group[mark["group"]]
            ok = all(n in sub for n in mark.get("names", ()))
            for n in mark.get("names", ()) if ok else ():
                _check_chunks(path, f"{mark['group']}/{n}", sub[n], sub[n].shape)
        if not ok:
            raise StoreError(f"{path}: its checkpoint record {json.dumps(mark)[:120]} does not match the store: "
                             "damaged")
    return attrs


def _arrays(group, attrs: dict):
    """(name, array) of the store's data: every array once complete; before, only the running
    record (a finish cut short by a kill may have left some results half written)."""
    record = attrs.get("record_arrays")
    for name, arr in group.arrays():
        if attrs.get("status") == "complete" or record is None or name in record:
            yield name, arr


def _check_chunks(path: Path, name: str, arr, region: tuple) -> None:
    """Every chunk that holds an entry of ``region`` (a shape from the origin) exists as a file."""
    if any(n == 0 for n in region):
        return
    folder = Path(path) / name / "c"
    for index in np.ndindex(*[-(-n // c) for n, c in zip(region, arr.chunks)]):
        chunk = folder.joinpath(*map(str, index)) if index else folder
        if not chunk.is_file():
            raise StoreError(f"{path}: chunk {'/'.join(map(str, index)) or 'c'} of {name} is missing: the store is "
                             "damaged")


def _read(path: Path, arr, name: str, index=Ellipsis) -> np.ndarray:
    try:
        return arr[index]
    except Exception as exc:  # a checksum mismatch or an undecodable chunk
        raise StoreError(f"{path}: {name} cannot be read ({exc.__class__.__name__}: {str(exc)[:80]}): the store "
                         "is damaged") from None


@_quiet_about_orphans
@_damage_is_a_store_error
def check_resumable(path: str | Path, config: dict) -> str:
    """What to do with an existing store at ``path`` for a run of ``config``, the caller holding
    its lock: "complete" (done with this config: reuse it), "resume" (partial, with a
    checkpoint) or "restart" (partial, killed before its first checkpoint). Raises
    StoreError when it is of another config or schema, or damaged."""
    group, attrs = _attributes(Path(path))
    if _comparable(attrs.get("config")) != _comparable(config):
        raise StoreError(f"{path} exists already, from a different config: resume needs the same config, "
                         "else give the run its own directory")
    if attrs["schema_version"] != SCHEMA_VERSION:
        raise StoreError(f"{path}: schema_version {attrs['schema_version']} was written by an older warpcrack; "
                         f"this one resumes only schema {SCHEMA_VERSION}: give the run its own directory")
    verified_attributes(Path(path), group, checkpoint=False)  # a resume verifies its checkpoints itself
    if attrs["status"] == "complete":
        return "complete"
    return "resume" if "checkpoint" in attrs else "restart"


def open_task_store(path: str | Path, config: dict):
    """A task's summary store (``jump.zarr``, ``rheology.zarr``), created afresh with status
    ``running``, the caller holding its :class:`StoreLock`. Its content is recomputed from the
    task's runs (each reused once complete), so one left by an earlier launch of the same
    config is replaced; one of another config is refused."""
    path = Path(path)
    if path.exists():
        try:
            earlier = dict(_open(path, "r").attrs).get("config")
        except Exception:
            earlier = None  # a creation cut short: nothing to keep
        if earlier is not None and _comparable(earlier) != _comparable(config):
            raise StoreError(f"{path} exists already, from a different config: give the run its own directory")
        shutil.rmtree(path)
    group = zarr.open_group(str(path), mode="w-", zarr_format=3)
    group.update_attributes({"status": "running", "warpcrack_version": __version__, "config": config,
                             "units": UNIT_NAMES, "unit_system": UNIT_SYSTEM})
    return group


# keys that change no result: the progress bar, Warp's messages, the flush cadence, plots and their format, where
# kernels are cached, and how many processes share the replicas (a sharded run is bitwise the same: test_shards.py)
VOLATILE_KEYS = (("run", "progress"), ("run", "verbose"), ("output", "flush_seconds"), ("output", "plots"),
                 ("output", "figure_format"), ("run", "kernel_cache"), ("run", "workers"))


def _comparable(config: dict | None) -> dict | None:
    """A config without the keys that do not change results (progress bar, Warp's messages, flush cadence, plots)."""
    import copy

    if config is None:
        return None
    config = copy.deepcopy(config)
    for group, key in VOLATILE_KEYS:
        config.get(group, {}).pop(key, None)
    return config


@_quiet_about_orphans
@_damage_is_a_store_error
def read_variables(path: str | Path, names=None, verify_all: bool = False) -> tuple[dict, dict]:
    """(root attributes, name -> (dims, values, attributes)) of the store at ``path``, each array
    trimmed to the committed entries, after :func:`verified_attributes`; only ``names`` when given
    (whose chunks are checked against the manifest; every array's with ``verify_all``). The plain
    reader under :func:`open_results` (no xarray: a listing stays quick)."""
    path = Path(path)
    group, _ = _attributes(path)
    attrs = verified_attributes(path, group, names=None if verify_all else names)
    # Arrays are trimmed one by one: after a kill mid-append they can differ in length,
    # which xarray.open_zarr would refuse.
    committed = {d: int(attrs[k]) for d, k in COMMITTED_DIMS.items()}
    variables = {}
    for name, arr in sorted(_arrays(group, attrs), key=lambda item: item[0]):  # listing order is the file system's
        if names is not None and name not in names:
            continue
        dims = tuple(arr.metadata.dimension_names)
        index = tuple(slice(0, committed[d]) if d in committed else slice(None) for d in dims)
        variables[name] = (dims, _read(path, arr, name, index), dict(arr.attrs))
    return attrs, variables


def open_results(path: str | Path):
    """Load a results store as an in-memory ``xarray.Dataset``, trimmed to its committed entries,
    after :func:`verified_attributes` (damage is a StoreError, never data).

    Every dimension has an index coordinate; the per-replica inputs (``strain`` or ``speed``) and
    the static reference's ``static_strain`` are indexed coordinates, so ``ds.sel(strain=0.3)``
    selects a replica; every variable is described in :mod:`warpcrack.metadata`'s CF terms (also for
    stores written before them: :func:`~warpcrack.metadata.annotate`). The attributes are netCDF types
    only (:func:`netcdf_attributes`), so ``ds.to_netcdf(path)`` writes the Dataset as it is. They carry
    the store's status; a store whose status is not ``complete`` is partial (running, killed,
    interrupted or failed) and says so.
    """
    import xarray as xr

    attrs, variables = read_variables(path)
    attrs.pop("manifest", None)  # the store's bookkeeping, checked on read (its digests say nothing of the data)
    coordinates = set()
    for _, _, described in variables.values():
        coordinates.update(described.pop("coordinates", "").split())
    ds = xr.Dataset(variables, attrs=attrs)
    inputs = attrs.get("replica_coordinates") or [n for n in ("strain", "speed") if n in ds]  # schema <= 2
    ds = with_coordinates(ds, [*coordinates, *inputs, *(["static_strain"] if "static_velocity" in ds else [])])
    ds.attrs = netcdf_attributes(ds.attrs)
    return ds


JSON_ATTRIBUTES = "json_attributes"  # the root attribute naming those that hold JSON text


def _is_number(value) -> bool:
    return isinstance(value, (int, float, np.integer, np.floating)) and not isinstance(value, (bool, np.bool_))


def netcdf_attributes(attrs: dict) -> dict:
    """``attrs`` in netCDF types only: text and numbers as they are, a list of numbers as it is (an array
    once written); anything else (a dict, a list of text, a bool, None) as its JSON text, its name listed
    in ``json_attributes`` (:func:`attribute` decodes it). Idempotent."""
    encoded = str(attrs.get(JSON_ATTRIBUTES, "")).split()
    out = {}
    for key, value in attrs.items():
        if key == JSON_ATTRIBUTES:
            continue
        if isinstance(value, str) or _is_number(value) or (isinstance(value, np.ndarray) and value.ndim == 1
                                                           and value.dtype.kind in "iuf"):
            out[key] = value
        elif isinstance(value, (list, tuple)) and value and all(_is_number(v) for v in value):
            out[key] = list(value)
        else:
            out[key] = json.dumps(value.tolist() if isinstance(value, np.ndarray) else value)
            encoded.append(key)
    encoded = [key for key in dict.fromkeys(encoded) if key in out]
    if encoded:
        out[JSON_ATTRIBUTES] = " ".join(encoded)
    return out


def attribute(source, key: str, default=None):
    """The root attribute ``key`` of ``source`` (a Dataset from :func:`open_results`, or a store's own
    attributes, a dict) as the store holds it: JSON text named in ``json_attributes`` decoded (a dict, a
    list, ...); ``default`` when absent."""
    attrs = getattr(source, "attrs", source)
    if key not in attrs:
        return default
    value = attrs[key]
    if isinstance(value, str) and key in str(attrs.get(JSON_ATTRIBUTES, "")).split():
        return json.loads(value)
    return value


def stored_config(source) -> dict:
    """The resolved config a run was made with (:func:`attribute` ``config``; empty when the store has none)."""
    return attribute(source, "config", {})


def with_coordinates(ds, names):
    """``ds`` with an index coordinate on every dimension, ``names`` as coordinates, each 1-D one
    indexed for ``sel``, and every variable described (:func:`warpcrack.metadata.annotate`)."""
    missing = {dim: np.arange(size) for dim, size in ds.sizes.items() if dim not in ds.variables}
    ds = ds.assign_coords(missing).set_coords(sorted(set(names) & set(ds.variables)))
    for name in sorted(set(names) & set(ds.coords)):
        if ds[name].ndim == 1 and ds[name].dims[0] != name and name not in ds.xindexes:
            ds = ds.set_xindex(name)
    return annotate(ds)


def end_task_store(group, exc: BaseException) -> None:
    """Label a task's summary store after ``exc`` ended the task: ``interrupted`` after a stop signal or a
    refused write (its runs resume), else ``failed``. A store that cannot be written keeps its label."""
    resumable = isinstance(exc, interrupt.StopSignal) or storage_cause(exc) is not None
    _label(group, {"status": "interrupted" if resumable else "failed", "error": f"{exc.__class__.__name__}: {exc}"})


def write_task_array(group, name: str, values, dims: tuple, dtype=None, long_name: str | None = None):
    """A task store's array (``jump.zarr``, ``rheology.zarr``), with its units and long name (the
    table's, or ``long_name`` where the task's meaning of the name is its own)."""
    values = np.asarray(values) if dtype is None else np.asarray(values, dtype=dtype)
    described = {**attributes(name), **({"long_name": long_name} if long_name else {})}
    arr = group.create_array(name, shape=values.shape, dtype=values.dtype if dtype is None else dtype,
                             dimension_names=dims, attributes=described)
    arr[...] = values
    return arr


def complete_task_store(path: str | Path, attrs: dict) -> None:
    """Seal a task store (consolidated metadata) and commit its summary attributes, status complete."""
    seal(Path(path)).update_attributes({**attrs, "status": "complete"})

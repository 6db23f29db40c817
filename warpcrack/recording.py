"""One simulation recorded into one results store: started afresh, resumed from its checkpoint, or,
when the store is complete with the same config, not run at all.

The caller holds the store's :class:`~warpcrack.store.StoreLock` from :func:`store_mode` to the end of
:func:`recording` (docs/ROBUSTNESS.md, "Crash safety"). Used by a whole run (:mod:`warpcrack.tasks.curve`)
and by each shard of a sharded one (:mod:`warpcrack.shards`), so that both resume the same way.
"""

from __future__ import annotations

import logging
import shutil
from contextlib import contextmanager
from pathlib import Path

import numpy as np

from . import interrupt
from .state import StopReason
from .store import NoUsableCheckpoint, StorageError, ZarrWriter, check_resumable, describe_refusal, storage_cause

log = logging.getLogger("warpcrack")


def store_mode(store_path: Path, resolved: dict) -> str:
    """What to do with the store at ``store_path`` for a run of the ``resolved`` config: "new" (none
    there), "complete" (reuse it), "resume" (partial, with a checkpoint) or "restart" (partial, killed
    before its first checkpoint); StoreError when it holds another config or is damaged."""
    return check_resumable(store_path, resolved) if Path(store_path).exists() else "new"


def run_attributes(sim, resolved: dict, device: str) -> dict:
    """The root attributes a run's store starts with."""
    return {
        "model": sim.model.name,
        "protocol": sim.loading.name,
        "device": device,
        "config": resolved,
        "stop_reason_names": {int(s): s.name.lower() for s in StopReason},
        "nominal_step": sim.nominal_step,
        "strain_tolerance": float(sim.strain_tolerance),  # the break band: a spring breaks at eps_c - this
        "stop_column": sim.stop_column,
    }


@contextmanager
def recording(store_path: Path, mode: str, sim, resolved: dict, device: str, flush_seconds: float,
              attrs: dict | None = None, sample_events: bool = False):
    """The writer of ``sim``'s store at ``store_path`` (``mode`` "new", "resume" or "restart"), appended
    to the simulation's writers: a resumed store restores ``sim`` to its checkpoint first. If the block
    raises, the store is marked ``interrupted`` (a stop signal, or a write the file system refused:
    resumable) or ``failed``, never left looking complete; a refused write raises StorageError (one
    line). ``attrs``: root attributes beyond :func:`run_attributes`; ``sample_events``: record each host
    read's event count (a shard's store)."""
    R = sim.replica_count
    if mode == "resume":  # a killed or interrupted run of this config: continue from its last checkpoint
        try:
            writer, checkpoint, events = ZarrWriter.resume(store_path, R, flush_seconds=flush_seconds)
        except NoUsableCheckpoint as exc:  # never a wrong resume: the run starts over
            log.warning("%s; starting the run afresh", exc)
            mode = "restart"
        else:
            for skipped in writer.skipped_checkpoints:
                log.warning("%s: %s; resuming from the checkpoint before it", store_path, skipped)
            sim.restore(checkpoint, events)
            log.info("resuming %s from its checkpoint at t = %s", store_path, np.round(checkpoint["state_time"], 4))
    if mode != "resume":
        if mode == "restart":  # killed before its first checkpoint: nothing to keep
            shutil.rmtree(store_path)
        writer = ZarrWriter(store_path, R, (sim.lattice.row_count, sim.lattice.column_count),
                            {**run_attributes(sim, resolved, device), **(attrs or {})},
                            sim.loading.replica_coords(), flush_seconds=flush_seconds, sample_events=sample_events)
    sim.writers.append(writer)
    try:
        yield writer
    except interrupt.RunInterrupted as exc:  # resumable: the driver left a checkpoint
        writer.interrupt({"signal": exc.signal_name})
        raise
    except interrupt.StoppedAtOnce as exc:  # a second signal: the last checkpoint stands, the label is the first's
        writer.interrupt({"signal": exc.signal_name, "hurried": True})
        raise
    except BaseException as exc:  # never leave a store looking complete, or running, after an error
        refused = storage_cause(exc)
        if refused is None:
            writer.fail(f"{exc.__class__.__name__}: {exc}")
            raise
        writer.interrupt({"error": describe_refusal(refused)})  # where the store can still be written
        if isinstance(exc, StorageError):
            raise
        raise StorageError(f"{store_path}: a write was refused ({describe_refusal(refused)}): the run stopped; "
                           "its store resumes from the last checkpoint once it can be written: free the space "
                           "or fix the permissions, then run the same command again") from None

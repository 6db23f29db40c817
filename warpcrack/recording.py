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
from .store import ZarrWriter, check_resumable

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
    raises, the store is marked ``interrupted`` (a stop signal: resumable) or ``failed``, never left
    looking complete or running. ``attrs``: root attributes beyond :func:`run_attributes`;
    ``sample_events``: record each host read's event count (a shard's store)."""
    R = sim.replica_count
    if mode == "resume":  # a killed or interrupted run of this config: continue from its last checkpoint
        writer, checkpoint, events = ZarrWriter.resume(store_path, R, flush_seconds=flush_seconds)
        sim.restore(checkpoint, events)
        log.info("resuming %s from its checkpoint at t = %s", store_path, np.round(checkpoint["state_time"], 4))
    else:
        if mode == "restart":  # killed before its first checkpoint: nothing to keep
            shutil.rmtree(store_path)
        writer = ZarrWriter(store_path, R, (sim.lattice.row_count, sim.lattice.column_count),
                            {**run_attributes(sim, resolved, device), **(attrs or {})},
                            sim.loading.replica_coords(), flush_seconds=flush_seconds, sample_events=sample_events)
    sim.writers.append(writer)
    try:
        yield writer
    except interrupt.RunInterrupted as exc:  # resumable: the driver left a checkpoint
        writer.interrupt(exc.signal_name)
        raise
    except BaseException as exc:  # never leave a store looking complete, or running, after an error
        writer.fail(f"{exc.__class__.__name__}: {exc}")
        raise

"""The Python API: compose a config, derive configs from it, and run them, as the command line does.

::

    import warpcrack as wc

    result = wc.run("+experiment=static", model="single", load={"strain": [0.2, 0.25]},
                    lattice={"width": 300}, output_dir="runs/kv")
    result.curve.velocity       # [R] steady V, d per time unit
    result.dataset              # the run's store as an xarray Dataset (warpcrack.open)

Arguments mean what they mean on the command line: positional strings are Hydra overrides
(``"model.eta=40"``, ``"+experiment=jump"``); keywords are the same overrides spelled in Python:
a string for a config group is its option (``model="single"``), a mapping sets keys below its
node (``lattice={"width": 300}`` is ``lattice.width=300``), ``experiment="jump"`` is
``+experiment=jump``, and ``**{"model.eta": 40}`` spells a dotted key. Every value goes through
Hydra's override grammar and the schema's checks, so a mistake is the command line's one-line
:class:`~warpcrack.config.ConfigError`, raised before any compute.

:func:`run` and ``python -m warpcrack`` are one code path (:func:`run_config`, which the CLI calls
too), and the tasks compose their inner runs with :func:`derive` and :func:`run_config`, so that
every run, however started, is validated and stored the same way. Each task returns its typed
result (:mod:`warpcrack.results`).
"""

from __future__ import annotations

import math
import re
import os
from collections.abc import Mapping, Sequence
from datetime import datetime
from pathlib import Path
from typing import Any

from omegaconf import DictConfig, OmegaConf

from .composition import GROUPS  # config groups: a string value picks a file of conf/GROUP
from .config import ConfigError, unknown_key_message


def overrides_of(*overrides: str, **keys: Any) -> list[str]:
    """Hydra override strings for positional ``overrides`` and Python-spelled ``keys`` (module docstring)."""
    out = []
    for item in overrides:
        if not isinstance(item, str):
            raise ConfigError(f"override {item!r} is not a string: allowed 'key=value' strings, or keywords")
        out.append(item)
    for key, value in keys.items():
        if key == "experiment":
            out.append(f"+experiment={_option(key, value)}")
        elif key in GROUPS and isinstance(value, str):
            out.append(f"{key}={_option(key, value)}")
        else:
            out.extend(f"{dotted}={hydra_value(v, dotted)}" for dotted, v in _flat(key, value))
    return out


def compose(*overrides: str, **keys: Any) -> DictConfig:
    """The config ``python -m warpcrack OVERRIDES`` runs (without Hydra's own node), checked against the schema.

    Raises :class:`~warpcrack.config.ConfigError` (one line) for an unknown key, group option or experiment, or a
    value of the wrong type; the ranges are checked by :func:`run_config` (:func:`warpcrack.tasks.validate`)."""
    from .composition import compose as compose_overrides

    return compose_overrides(overrides_of(*overrides, **keys))


def derive(cfg: DictConfig, *overrides: str, **keys: Any) -> DictConfig:
    """A copy of the composed ``cfg`` with ``overrides`` and ``keys`` applied (the arguments of :func:`compose`).

    A group option (``model="single"``) replaces that group's node by its file's (conf/model/single.yaml), then the
    key overrides are applied in order, as Hydra applies a command line. What a task's inner run changes of its
    parent's config is therefore written as the override a user would type. ``cfg`` itself is not changed."""
    from hydra.core.override_parser.overrides_parser import OverridesParser
    from omegaconf.errors import OmegaConfBaseException

    out = cfg.copy()
    parsed = OverridesParser.create().parse_overrides(overrides_of(*overrides, **keys))
    for override in parsed:
        key = override.key_or_group
        if key == "experiment" or key.startswith("hydra"):
            raise ConfigError(f"{override.input_line}: an experiment or a Hydra setting is chosen when the config is "
                              "composed (warpcrack.compose), not derived")
        if override.is_delete() or override.is_sweep_override():
            raise ConfigError(f"{override.input_line}: allowed a single value (key=value), not a deletion or a sweep")
        value = override.value()
        if key in GROUPS:
            out[key] = group_node(key, str(value))
            continue
        try:
            if OmegaConf.select(out, key, default=_ABSENT) is _ABSENT:
                raise ConfigError(unknown_key_message(out, key))
            OmegaConf.update(out, key, value, merge=False, force_add=False)
        except OmegaConfBaseException as exc:
            raise ConfigError(f"{override.input_line}: {str(exc).splitlines()[0]}") from None
    return out


def group_node(group: str, option: str) -> DictConfig:
    """conf/GROUP/OPTION.yaml composed with its schema (a copy: the caller may change it)."""
    return _group_node(group, option).copy()


_ABSENT = object()
_GROUP_NODES: dict[tuple[str, str], DictConfig] = {}


def _group_node(group: str, option: str) -> DictConfig:
    if (group, option) not in _GROUP_NODES:
        _GROUP_NODES[group, option] = compose(**{group: option})[group]
    return _GROUP_NODES[group, option]


def run(*overrides: str, output_dir: str | Path | None = None, **keys: Any):
    """Compose (:func:`compose`) and run (:func:`run_config`) the config of ``overrides`` and ``keys``.

    ``output_dir``: the run's folder; by default ``outputs/DATE/TIME_NAME`` below the current folder, the command
    line's. The job's record is kept in its ``.hydra/`` (config.yaml, overrides.yaml: :class:`JobRecord`), as the
    command line keeps it, so that :func:`warpcrack.open` labels the run by its overrides in a sweep. Returns the task's typed
    result (:mod:`warpcrack.results`); raises the command line's errors (:class:`~warpcrack.config.ConfigError`,
    :class:`~warpcrack.store.StoreError`, ...) instead of exiting."""
    listed = overrides_of(*overrides, **keys)
    cfg = compose(*listed)
    if output_dir is None:
        stamp = datetime.now()
        output_dir = Path("outputs") / f"{stamp:%Y-%m-%d}" / f"{stamp:%H-%M-%S.%f}_{cfg.experiment_name}"
    return run_config(cfg, output_dir, JobRecord.of_overrides(output_dir, cfg, listed))


def run_config(cfg: DictConfig, output_dir: str | Path, record: JobRecord | None = None):
    """Validate ``cfg`` (every check, before any compute) and run its task into ``output_dir``: the one path of
    ``python -m warpcrack``, :func:`run` and every task's inner runs. Returns the task's typed result.

    ``record``: the job's record (``.hydra/``; None for a task's inner run, which belongs to its job's), written
    before the task in a fresh folder and, in one that holds an earlier run, once the task has returned: a
    relaunch the folder's store refuses changes no file."""
    from .tasks import task_module, validate

    validate(cfg)
    task = task_module(cfg.task)
    fresh = record is not None and record.folder_is_fresh()
    if fresh:
        record.write()
    result = task.run(cfg, output_dir)
    if record is not None and not fresh:  # the task took the folder's earlier run: the record is this job's now
        record.write()
    return result


RECORD_FOLDER = ".hydra"  # Hydra's default hydra.output_subdir; warpcrack/datasets.py reads overrides.yaml there


class JobRecord:
    """Hydra's record of a job, ``.hydra/`` with config.yaml, hydra.yaml and overrides.yaml, written by warpcrack
    instead of Hydra. Hydra writes it before the task runs (``hydra.core.utils.run_job``), so a relaunch that the
    folder's store then refuses would have rewritten the record of the run that stays there; conf/config.yaml
    sets ``hydra.output_subdir: null`` and :func:`run_config` writes these files when the job may (its docstring).
    Their text is Hydra's (``OmegaConf.to_yaml`` of the same nodes, taken before the task runs), hydra.yaml
    saying ``output_subdir: .hydra``, where they are."""

    def __init__(self, folder: str, files: dict[str, str]):
        self.folder = Path(folder)
        self.files = files  # name -> text

    @classmethod
    def of_this_job(cls, cfg: DictConfig) -> "JobRecord | None":
        """The running Hydra job's record; None where a command line set ``hydra.output_subdir`` (Hydra writes
        the record there itself, or null: none)."""
        import copy

        from hydra.core.hydra_config import HydraConfig
        from omegaconf import open_dict, read_write

        root = HydraConfig.instance().cfg  # {hydra: ...}, as Hydra saves it
        hydra_cfg = root.hydra
        if hydra_cfg.output_subdir is not None or any(
                item.split("=", 1)[0].lstrip("+~") == "hydra.output_subdir" for item in hydra_cfg.overrides.hydra):
            return None
        shown = copy.deepcopy(root)
        with read_write(shown.hydra), open_dict(shown.hydra):
            shown.hydra.output_subdir = RECORD_FOLDER
        return cls(hydra_cfg.runtime.output_dir, {"config.yaml": OmegaConf.to_yaml(cfg),
                                                  "hydra.yaml": OmegaConf.to_yaml(shown),
                                                  "overrides.yaml": OmegaConf.to_yaml(hydra_cfg.overrides.task)})

    @classmethod
    def of_overrides(cls, output_dir: str | Path, cfg: DictConfig, overrides: Sequence[str]) -> "JobRecord":
        """The record of a run started from Python (:func:`run`): its config and overrides, as Hydra writes them
        (no hydra.yaml: no Hydra app ran)."""
        return cls(str(output_dir), {"config.yaml": OmegaConf.to_yaml(cfg),
                                     "overrides.yaml": OmegaConf.to_yaml(OmegaConf.create(list(overrides)))})

    def folder_is_fresh(self) -> bool:
        """Nothing in the job's folder but log files (Hydra opens the job's log before the task runs)."""
        try:
            return all(entry.is_file() and entry.name.endswith(".log") for entry in os.scandir(self.folder))
        except FileNotFoundError:
            return True

    def write(self) -> None:
        folder = self.folder / RECORD_FOLDER
        folder.mkdir(parents=True, exist_ok=True)
        for name, text in self.files.items():
            part = folder / f".{name}.part"
            part.write_text(text, encoding="utf-8")
            os.replace(part, folder / name)  # a record is whole or the earlier one


def hydra_value(value: Any, key: str = "value") -> str:
    """``value`` written in Hydra's override grammar: numbers exactly (repr), true/false, null, quoted strings,
    [lists]. numpy scalars and arrays are numbers and lists."""
    if hasattr(value, "tolist") and not isinstance(value, (str, bytes)):
        value = value.tolist()  # numpy
    if value is None:
        return "null"
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        if math.isnan(value):
            return "nan"
        return ("inf" if value > 0 else "-inf") if math.isinf(value) else repr(value)
    if isinstance(value, str):  # a backslash is itself, but before a quote (or the closing quote): doubled
        quoted = re.sub(r"(\\*)'", lambda m: 2 * m.group(1) + "\\'", value)
        return "'" + re.sub(r"(\\+)$", lambda m: 2 * m.group(1), quoted) + "'"
    if isinstance(value, (list, tuple)):
        return "[" + ",".join(hydra_value(v, key) for v in value) + "]"
    if isinstance(value, Path):
        return hydra_value(str(value), key)
    raise ConfigError(f"{key} = {value!r}: allowed numbers, booleans, None, strings and lists of them")


def _option(key: str, value: Any) -> str:
    if not isinstance(value, str) or not value or not value.replace("_", "").isalnum():
        raise ConfigError(f"{key} = {value!r}: allowed the name of a file of conf/{key}/ (a word, e.g. 'single')")
    return value


def _flat(prefix: str, value: Any):
    """(dotted key, value) for every leaf of a mapping below ``prefix`` (a leaf: anything but a mapping)."""
    if isinstance(value, Mapping):
        for key, sub in value.items():
            yield from _flat(f"{prefix}.{key}", sub)
    else:
        yield prefix, value


__all__ = ["JobRecord", "compose", "derive", "group_node", "hydra_value", "overrides_of", "run", "run_config"]

"""The app's config composed as the command line composes it, and one line for each mistake in composing it.

:func:`compose` is ``python -m warpcrack --cfg job OVERRIDES`` as a function: the same config tree
(:data:`warpcrack.config.CONFIG_DIR`), primary config and Hydra compose API, without the ``hydra`` node. Each
mistake Hydra or OmegaConf finds while composing (a key no schema declares, with or without ``+``; a group option
or experiment that is not a file of conf/; a scalar where a list goes; ``experiment=`` without its ``+``; a value
of the wrong type; an override the grammar cannot parse) is one line, with the nearest spelling where one is
close (:mod:`difflib`), made by :func:`describe`: :func:`compose` raises it as a
:class:`~warpcrack.config.ConfigError`, and the command line prints it as ``warpcrack: error: LINE`` (exit 2).
"""

from __future__ import annotations

import copy
import difflib
import os
import re
import threading
from collections.abc import Iterable, Sequence
from contextlib import contextmanager
from pathlib import Path

from omegaconf import DictConfig

from . import config
from .config import CONFIG_DIR, ConfigError, unknown_key_message

GROUPS = ("model", "lattice", "load", "vitrification")  # config groups of conf/ a user picks with GROUP=OPTION


def compose(overrides: Sequence[str]) -> DictConfig:
    """The config that ``python -m warpcrack OVERRIDES`` runs, without Hydra's ``hydra`` node.

    Raises :class:`~warpcrack.config.ConfigError` (the command line's one line, without its ``warpcrack:
    error:``) for every composition mistake, a key added with ``+`` that no schema declares included. Ranges
    are checked later (:func:`warpcrack.tasks.validate`). Leaves Hydra's global state (GlobalHydra, its
    version base, its job name) as it found it, so it may be called from inside a running Hydra app; the
    config loader is built once per process, and a repeated composition is a copy of the first."""
    if isinstance(overrides, str) or not all(isinstance(item, str) for item in overrides):
        raise ConfigError(f"overrides = {overrides!r}: allowed a list of 'key=value' strings")
    overrides = list(overrides)
    key = (tuple(overrides), _tree_signature())
    with _LOCK:  # Hydra's singletons are the process's: one composition at a time
        if key not in _COMPOSED:
            _COMPOSED[key] = _compose(overrides)
            while len(_COMPOSED) > _COMPOSED_KEPT:
                _COMPOSED.pop(next(iter(_COMPOSED)))
        return copy.deepcopy(_COMPOSED[key])  # the caller's to change


def _compose(overrides: list[str]) -> DictConfig:
    from hydra import compose as hydra_compose

    with _own_hydra():
        try:
            cfg = hydra_compose(config_name="config", overrides=overrides)
        except Exception as exc:
            message = describe(exc, overrides)
            if message is None:
                raise
            raise ConfigError(message) from None
    unknown = config._unknown_key(cfg)  # added with '+': Hydra's force-add skips the schema
    if unknown is not None:
        raise ConfigError(unknown_key_message(cfg, unknown))
    return cfg


# Hydra's compose reads and merges every file of the defaults list (0.3 to 0.6 s on 2 cores), so a repeated
# composition (a task's inner runs, a notebook) is a copy of the first, while no file of conf/ has changed
_COMPOSED: dict = {}
_COMPOSED_KEPT = 64
_LOCK = threading.RLock()


def _tree_signature() -> tuple:
    """Every file of the config tree with its size and modification time (a changed file composes afresh)."""
    out = []
    for folder, _, names in os.walk(CONFIG_DIR):
        for name in names:
            stat = os.stat(os.path.join(folder, name))
            out.append((folder, name, stat.st_size, stat.st_mtime_ns))
    return tuple(sorted(out))


# -- Hydra's global state, ours while composing ------------------------------------------------------------------
_OWN: dict = {}  # Hydra's singletons as this module's compose sets them up, kept between calls


@contextmanager
def _own_hydra():
    """Hydra's singletons (GlobalHydra with our config loader, version base 1.3, the job's name) swapped in
    for the block, and whatever the process had (none, or a running app's) swapped back after it."""
    from hydra import initialize_config_dir
    from hydra.core.global_hydra import GlobalHydra
    from hydra.core.singleton import Singleton
    from hydra.core.utils import JobRuntime
    from hydra.version import VersionBase

    kinds = (GlobalHydra, VersionBase, JobRuntime)
    theirs = {kind: Singleton._instances.pop(kind) for kind in kinds if kind in Singleton._instances}
    try:
        if _OWN:
            Singleton._instances.update(_OWN)
        else:  # the first call: Hydra's own initialisation, in the emptied state it expects
            context = initialize_config_dir(config_dir=CONFIG_DIR, version_base="1.3", job_name="warpcrack")
            _OWN.update({kind: Singleton._instances[kind] for kind in kinds})
            context.__exit__(None, None, None)  # it removes GlobalHydra again: ours is kept in _OWN
            Singleton._instances.update(_OWN)
        yield
    finally:
        for kind in kinds:
            Singleton._instances.pop(kind, None)
        Singleton._instances.update(theirs)


# -- one line per composition mistake ----------------------------------------------------------------------------
def describe(exc: BaseException, overrides: Iterable[str] = ()) -> str | None:
    """The one-line message of a mistake Hydra found while composing (``exc``: what its compose raised), or
    None when ``exc`` is not a composition mistake. ``overrides``: the command line's arguments (flags are
    skipped), for the value a suggestion repeats."""
    from hydra.errors import CompactHydraException

    try:
        return _describe(exc, list(overrides))
    except Exception:  # a message Hydra words otherwise than this version: its own lines, joined
        if not isinstance(exc, CompactHydraException):
            return None
        lines = [ln.strip() for ln in str(exc).splitlines() if ln.strip()]
        return "; ".join(lines[:3]) or type(exc).__name__


def _describe(exc: BaseException, overrides: list) -> str | None:
    from hydra.errors import ConfigCompositionException, MissingConfigException, OverrideParseException

    written = [a for a in overrides if isinstance(a, str) and not a.startswith("-")]
    text = str(exc)
    first = text.splitlines()[0] if text else type(exc).__name__
    if isinstance(exc, MissingConfigException) and exc.missing_cfg_file and "/" in exc.missing_cfg_file:
        group, option = exc.missing_cfg_file.rsplit("/", 1)
        return unknown_option_message(group, option, exc.options)
    if isinstance(exc, OverrideParseException):
        grammar = next((ln.split()[1] for ln in text.splitlines() if ln.startswith("See http")), "")
        where = f" (the override grammar: {grammar})" if grammar else ""
        return f"{exc.override} is not an override Hydra can parse: {first}{where}"
    if not isinstance(exc, ConfigCompositionException):
        return None
    cause = exc.__cause__
    match = re.match(r"Could not override '(.+)'\. No match in the defaults list", first)
    if match:
        group = match.group(1)
        option = _value_of(group, written)
        if group == "experiment":
            return experiment_without_plus_message(option)
        return f"{group}={option}: {group} is not a config group of warpcrack: allowed {' | '.join(GROUPS)}"
    match = re.match(r"Could not override '(.+)'\.", first)
    if match and cause is not None and "not in" in str(cause):
        return unknown_key_message(getattr(cause, "object_type", None), match.group(1))
    match = re.match(r"Could not append to config\. An item is already at '(.+)'", first)
    if match:
        key = match.group(1)
        return f"+{key}: {key} is a setting already, and '+' adds a new one: write {key}={_value_of(key, written)}"
    match = re.match(r"Ambiguous value for argument '(([^=]+)=(.*))'", first)
    if match:
        line, key, values = match.groups()
        return (f"{line} is a sweep of several values: write '{key}=[{values}]' for a list in one run, or add -m "
                f"to run one job per value")
    match = re.match(r"Error merging override (\S+)", first)
    if match and cause is not None:
        key, _, value = match.group(1).partition("=")
        return merge_error_message(key.lstrip("+~"), value, cause)
    detail = f": {str(cause).splitlines()[0]}" if cause is not None and str(cause) else ""
    return f"{first}{detail}"


def unknown_option_message(group: str, option: str, options: Sequence[str] | None = None) -> str:
    """``group=option`` (or ``+experiment=option``) names no file of conf/GROUP: one line, with the nearest."""
    options = list(options) if options else _files_of(group)
    written = f"+{group}" if group == "experiment" else group
    what = "an experiment" if group == "experiment" else f"an option of {group}"
    close = difflib.get_close_matches(option, options, n=1, cutoff=0.6)
    hint = f"did you mean {written}={close[0]}? " if close else ""
    return f"{written}={option} is not {what}: {hint}(allowed {' | '.join(options)})"


def experiment_without_plus_message(option: str) -> str:
    """``experiment=NAME`` (no ``+``): the defaults list has no experiment to override; it is added with ``+``."""
    options = _files_of("experiment")
    close = difflib.get_close_matches(option, options, n=1, cutoff=0.6)
    right = close[0] if close else "NAME"
    allowed = "" if option in options else f" (allowed {' | '.join(options)})"
    return f"experiment={option}: an experiment is added to the config, not overridden: write +experiment={right}" \
           f"{allowed}"


def merge_error_message(key: str, value: str, cause: BaseException) -> str:
    """``key=value`` that the schema refused to take: a scalar for a list, or a value of the wrong type."""
    detail = str(cause).splitlines()[0] if str(cause) else type(cause).__name__
    if "is not a ListConfig, list or tuple" in detail:
        items = value[1:-1] if value.startswith("(") and value.endswith(")") else value
        per = "; a replica per entry" if key in ("load.strain", "load.U") else ""
        return f"{key} = {value} is not a list: write '{key}=[{items}]' (quoted for the shell{per})"
    match = re.search(r"could not be converted to (\w+)|is not a valid (bool)", detail)
    if match:
        kind = (match.group(1) or match.group(2)).lower()
        allowed = {"float": "a number", "integer": "an integer", "bool": "true | false"}.get(kind, f"a {kind}")
        return f"{key} = {value} is out of range: allowed {allowed}"
    if "does not support deletion" in detail:
        return f"~{key}: a setting of the schema cannot be deleted: allowed {key}=VALUE"
    return f"{key}={value}: {detail}"


def _value_of(key: str, written: Sequence[str]) -> str:
    """The value written for ``key`` on the command line (its last override), else VALUE."""
    for arg in reversed(written):
        name, sep, value = arg.partition("=")
        if sep and name.lstrip("+~") == key:
            return value
    return "VALUE"


def _files_of(group: str) -> list[str]:
    return sorted(p.stem for p in (Path(CONFIG_DIR) / group).glob("*.yaml"))


__all__ = ["compose", "describe", "unknown_key_message", "unknown_option_message"]

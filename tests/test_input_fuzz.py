"""Bad input, generated: every setting of every task, with each class of bad value, is either
refused at compose time by the schema (Hydra's override error), refused by
``config.validate`` in one line that names the key, or a valid value. Never another
exception from inside: a traceback there is a bug. Non-finite floats are always refused.

Classes: negative, zero, NaN, inf, huge (1e300), tiny (1e-300), a wrong type (a word), a
nested list, an unresolvable interpolation; and unknown keys added with ``+``.
"""

from __future__ import annotations

import copy

import pytest
from hydra import compose, initialize_config_dir
from hydra.core.override_parser.overrides_parser import OverridesParser
from hydra.errors import HydraException
from omegaconf import OmegaConf
from omegaconf.errors import OmegaConfBaseException

from warpcrack.config import CONFIG_DIR
from warpcrack.config import ConfigError
from warpcrack.tasks import validate

TASKS = {"curve": [], "dynamic": ["+experiment=dynamic"], "jump": ["+experiment=jump"],
         "rheology": ["+experiment=rheology"], "advise": ["+experiment=advise"],
         "threshold": ["+experiment=threshold"], "single": ["model=single"],
         "vitrified": ["vitrification=tip_column"]}
BAD = {"negative": "-1", "zero": "0", "nan": "nan", "inf": "inf", "huge": "1e300", "tiny": "1e-300",
       "word": "abc", "nested list": "[[0.2]]", "interpolation": "${nope}"}
NON_FINITE = ("nan", "inf")


def composed(overrides):
    with initialize_config_dir(config_dir=CONFIG_DIR, version_base="1.3"):
        return compose(config_name="config", overrides=list(overrides))


def leaves(cfg, prefix=""):
    """Every leaf key of a composed config (lists as one leaf)."""
    for key in cfg.keys():
        node = cfg._get_node(key)
        name = f"{prefix}{key}"
        if OmegaConf.is_dict(node):
            yield from leaves(cfg[key], name + ".")
        else:
            yield name


PARSER = OverridesParser.create()


def with_override(base, override: str):
    """``base`` with one command-line override applied as Hydra applies it (its grammar, then
    OmegaConf's typed update; a ``+`` adds a key); much faster than composing anew."""
    parsed = PARSER.parse_override(override)
    cfg = copy.deepcopy(base)
    if parsed.is_add():
        OmegaConf.set_struct(cfg, False)
    OmegaConf.update(cfg, parsed.key_or_group, parsed.value(), merge=True)
    OmegaConf.set_struct(cfg, True)
    return cfg


def outcome(base, override):
    """'schema' (refused by the override's parse or the typed update), 'refused' (ConfigError in
    one line), or 'valid'."""
    try:
        cfg = with_override(base, override)
    except (OmegaConfBaseException, HydraException, ValueError) as exc:  # Hydra's override errors
        if isinstance(exc, ConfigError):
            raise
        return "schema"
    try:
        validate(cfg)
    except ConfigError as exc:
        message = str(exc)
        assert "\n" not in message, message
        return "refused"
    return "valid"


# every key is in every composed config; the tasks differ in which checks validate runs
DEFAULT_TIER = ("curve", "jump", "rheology", "advise")


@pytest.mark.parametrize("task", [t if t in DEFAULT_TIER else pytest.param(t, marks=pytest.mark.slow) for t in TASKS])
def test_every_key_and_bad_value_is_refused_in_one_line_or_valid(task, record_property):
    base = composed(TASKS[task])
    keys = [k for k in leaves(base) if k not in ("experiment_name",)]
    tally = {}
    for key in keys:
        for name, value in BAD.items():
            result = outcome(base, f"{key}={value}")
            tally[(name, result)] = tally.get((name, result), 0) + 1
            if name in NON_FINITE:
                assert result != "valid" or _is_text(base, key), f"{key}={value} was accepted"
    for typo in ("model.etaa", "lattice.widht", "run.max_tiem", "nonsense"):
        assert outcome(base, f"+{typo}=40") in ("schema", "refused"), typo
    assert len(keys) > 40
    record_property("tally", {f"{a}/{b}": n for (a, b), n in sorted(tally.items())})
    assert tally  # the keys were tried


def _is_text(cfg, key) -> bool:
    """A string setting (a name or a path), where 'nan' is just a word and validated as one."""
    value = OmegaConf.select(cfg, key)
    return isinstance(value, str) or value is None


def test_the_command_line_shows_one_line_for_bad_values(tmp_path):
    import subprocess
    import sys

    for override in ("load.strain=[0.33]", "+model.etaa=40", "model.E=${nope}", "run.sync_steps=2147483648",
                     "jump.single.static_strains=[[0.2]]", "output.store=../escape.zarr"):
        p = subprocess.run([sys.executable, "-m", "warpcrack", override, f"hydra.run.dir={tmp_path / 'r'}",
                            "run.progress=false"], capture_output=True, text=True, cwd=tmp_path)
        errors = [line for line in p.stderr.splitlines() if line.startswith("warpcrack: error:")]
        assert p.returncode == 2 and len(errors) == 1 and "Traceback" not in p.stderr, (override, p.stderr[-400:])
        assert not (tmp_path / "escape.zarr").exists()

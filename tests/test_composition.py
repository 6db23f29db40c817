"""Composition mistakes are one line, with the nearest spelling, on the command line and in
warpcrack.composition.compose; compose() is the command line's config; a refused relaunch changes no file."""

import hashlib
import sys
from pathlib import Path

import hydra
import pytest
from hydra.core.global_hydra import GlobalHydra
from hydra.core.utils import JobRuntime
from hydra.version import VersionBase
from omegaconf import OmegaConf

from warpcrack.composition import compose
from warpcrack.config import CONFIG_DIR, ConfigError

from test_cli import SMALL, cli

# (arguments, what the one line must say): every mistake the issue met, and their neighbours
TYPOS = [
    (["model.etaa=40"], "model.etaa is not a setting of warpcrack: did you mean model.eta?"),
    (["+model.etaa=40"], "model.etaa is not a setting of warpcrack: did you mean model.eta?"),
    (["lattice.widht=400"], "lattice.widht is not a setting of warpcrack: did you mean lattice.width?"),
    (["modle=single"], "modle is not a setting of warpcrack: did you mean model?"),
    (["model=singel"], "model=singel is not an option of model: did you mean model=single? (allowed multi | single"),
    (["+experiment=jmp"], "+experiment=jmp is not an experiment: did you mean +experiment=jump? (allowed advise"),
    (["experiment=jump"], "experiment=jump: an experiment is added to the config, not overridden: write "
                          "+experiment=jump"),
    (["experiment=jmp"], "write +experiment=jump (allowed advise"),
    (["load.strain=0.2"], "load.strain = 0.2 is not a list: write 'load.strain=[0.2]'"),
    (["jump.models=single"], "jump.models = single is not a list: write 'jump.models=[single]'"),
    (["load.strain=0.2,0.3"], "write 'load.strain=[0.2,0.3]' for a list in one run, or add -m"),
    (["model.search_step=2"], "model.search_step is a setting of model=single or model=zener only"),
    (["model.eta=abc"], "model.eta = abc is out of range: allowed a number"),
    (["+model.eta=3"], "'+' adds a new one: write model.eta=3"),
    (["model.xyzzy=1"], "model.xyzzy is not a setting of warpcrack: allowed model's keys name, E, eta,"),
    (["hydra/launcher=lokal"], "did you mean hydra/launcher=local?"),
    (["model.eta=["], "model.eta=[ is not an override Hydra can parse"),
    (["-m", "model.etaa=40,80"], "model.etaa is not a setting of warpcrack: did you mean model.eta?"),
    (["-m", "model=singel,single"], "did you mean model=single?"),
    (["--cfg", "job", "lattice.widht=400"], "did you mean lattice.width?"),
    (["--help", "modle=single"], "did you mean model?"),
]


@pytest.mark.parametrize("args, expected", TYPOS, ids=[" ".join(a) for a, _ in TYPOS])
def test_a_composition_mistake_is_one_line_with_its_suggestion(tmp_path, args, expected):
    p = cli(*args, f"hydra.run.dir={tmp_path / 'r'}", f"hydra.sweep.dir={tmp_path / 'm'}", cwd=tmp_path)
    lines = p.stderr.splitlines()
    assert p.returncode == 2 and len(lines) == 1, p.stderr
    assert lines[0].startswith("warpcrack: error: ") and expected in lines[0], lines[0]
    assert "Traceback" not in p.stderr and "HYDRA_FULL_ERROR" not in p.stderr
    assert not (tmp_path / "r" / ".hydra").exists() and not (tmp_path / "m" / "0").exists()  # before any job
    overrides = [a for a in args if not a.startswith("-") and a != "job"]
    if args[0] not in ("-m", "--help"):  # compose() says the same line: one source
        with pytest.raises(ConfigError) as info:
            compose(overrides)
        assert f"warpcrack: error: {info.value}" == lines[0]


@pytest.mark.parametrize("overrides", [["+experiment=jump"], ["model=single"],
                                       ["load.strain=[0.2,0.25]", "lattice.width=300", "model.eta=40"]])
def test_compose_is_the_config_the_command_line_shows(tmp_path, overrides):
    p = cli("--cfg", "job", *overrides, cwd=tmp_path)
    assert p.returncode == 0, p.stderr
    cfg = compose(overrides)
    assert "hydra" not in cfg and OmegaConf.to_yaml(cfg) == p.stdout


def test_compose_leaves_hydra_as_it_found_it_and_repeats_cheaply():
    import time

    assert not GlobalHydra.instance().is_initialized()
    with hydra.initialize_config_dir(config_dir=CONFIG_DIR, version_base="1.3", job_name="someone_else"):
        theirs = GlobalHydra.instance().hydra
        version, name = VersionBase.instance().getbase(), JobRuntime.instance().get("name")
        assert compose(["model=zener"]).model.name == "zener"
        assert GlobalHydra.instance().hydra is theirs and JobRuntime.instance().get("name") == name
        assert VersionBase.instance().getbase() == version
        assert hydra.compose(config_name="config", overrides=["model=single"]).model.name == "single"  # still theirs
    assert not GlobalHydra.instance().is_initialized()
    started = time.perf_counter()
    first = compose(["lattice.height=12", "load=dynamic"])
    once = time.perf_counter() - started
    first.lattice.height = 99  # the caller's copy: the next call does not see it
    started = time.perf_counter()
    again = [compose(["lattice.height=12", "load=dynamic"]) for _ in range(10)]
    assert time.perf_counter() - started < 2 * once  # Hydra's compose once, then copies
    assert all(cfg.lattice.height == 12 and cfg.load.protocol == "dynamic" for cfg in again)
    with pytest.raises(ConfigError, match="a list of 'key=value' strings"):
        compose("model=single")


def test_compose_inside_a_running_hydra_app(tmp_path, monkeypatch):
    from hydra.core.hydra_config import HydraConfig

    seen = {}

    @hydra.main(version_base="1.3", config_path=CONFIG_DIR, config_name="config")
    def app(cfg):
        before = GlobalHydra.instance().hydra
        seen["model"] = compose(["model=single"]).model.name
        seen["same"] = GlobalHydra.instance().hydra is before and HydraConfig.get().run.dir == str(tmp_path / "app")
        with pytest.raises(ConfigError, match="did you mean lattice.width"):
            compose(["lattice.widht=3"])

    monkeypatch.setattr(sys, "argv", ["app", f"hydra.run.dir={tmp_path / 'app'}", "hydra/job_logging=none",
                                      "hydra/hydra_logging=none", "hydra.callbacks={}"])
    app()
    assert seen == {"model": "single", "same": True}


def tree_digest(folder: Path) -> dict:
    return {str(p.relative_to(folder)): hashlib.sha256(p.read_bytes()).hexdigest()
            for p in sorted(folder.rglob("*")) if p.is_file()}


def test_a_refused_relaunch_changes_no_file_and_an_accepted_one_updates_the_record(tmp_path):
    out = tmp_path / "r"
    args = (*SMALL, "load.strain=[0.2]", "output.plots=false", f"hydra.run.dir={out}")
    assert cli(*args, "model.eta=80", cwd=tmp_path).returncode == 0
    before = tree_digest(out)
    assert {".hydra/config.yaml", ".hydra/hydra.yaml", ".hydra/overrides.yaml", "warpcrack.log"} <= set(before)
    assert "eta: 80.0" in (out / ".hydra" / "config.yaml").read_text()
    assert OmegaConf.load(out / ".hydra" / "hydra.yaml").hydra.output_subdir == ".hydra"
    for refused in (["model.eta=40"], ["model.E=-1"], ["+model.etaa=40"]):  # by the store; by the checks
        p = cli(*args, *refused, cwd=tmp_path)
        assert p.returncode == 2 and len(p.stderr.splitlines()) == 1 and "Traceback" not in p.stderr, p.stderr
        assert tree_digest(out) == before, refused  # .hydra/*.yaml, the log, the store and its lock
    p = cli(*args, "model.eta=80", "output.flush_seconds=1.0", cwd=tmp_path)  # a key that changes no result
    assert p.returncode == 0 and "reused" in p.stdout, p.stderr
    assert OmegaConf.load(out / ".hydra" / "overrides.yaml")[-1] == "output.flush_seconds=1.0"


def test_a_run_refused_in_a_fresh_folder_leaves_no_record(tmp_path):
    p = cli(*SMALL, "model.E=-1", f"hydra.run.dir={tmp_path / 'r'}", cwd=tmp_path)
    assert p.returncode == 2 and "model.E" in p.stderr
    assert not (tmp_path / "r" / ".hydra").exists()

"""Every experiment composes; every out-of-range value fails with a one-line message naming its key."""

from pathlib import Path

import pytest
from hydra import compose, initialize_config_dir
from hydra.errors import ConfigCompositionException

from warpcrack.config import CONFIG_DIR
from warpcrack.config import ConfigError
from warpcrack.tasks import validate

EXPERIMENTS = sorted(p.stem for p in (Path(CONFIG_DIR) / "experiment").glob("*.yaml"))


def composed(*overrides):
    with initialize_config_dir(config_dir=CONFIG_DIR, version_base="1.3"):
        return compose(config_name="config", overrides=list(overrides))


def test_default_is_the_paper_standard_set():
    cfg = composed()
    validate(cfg)
    m, lat = cfg.model, cfg.lattice
    assert (m.E, m.eta, m.strain_critical, lat.height, lat.spacing) == (100.0, 80.0, 0.32, 10, 1.0)
    assert (lat.width, lat.crack_length) == (1000, 100)
    assert cfg.model.name == "multi" and cfg.load.protocol == "static"


@pytest.mark.parametrize("model", ["multi", "single"])
@pytest.mark.parametrize("name", EXPERIMENTS)
def test_every_experiment_composes_and_validates(name, model):
    cfg = composed(f"+experiment={name}", f"model={model}")
    validate(cfg)
    assert cfg.model.name == model


@pytest.mark.parametrize("override, key", [
    ("model.E=0", "model.E"),
    ("model.E=-1", "model.E"),
    ("model.E=nan", "model.E"),
    ("model.eta=0", "model.eta"),
    ("model.strain_critical=-0.1", "model.strain_critical"),
    ("model.dt_safety=1.5", "model.dt_safety"),
    ("model.window_integrator=euler", "model.window_integrator"),
    ("model.series_tolerance=0", "model.series_tolerance"),
    ("model.series_tolerance=0.1", "model.series_tolerance"),
    ("model.break_scope=everywhere", "model.break_scope"),
    ("model.name=foo", "model.name"),
    ("model=single model.search_step=0", "model.search_step"),
    ("model=zener model.modulus_ratio=1", "model.modulus_ratio"),
    ("model=zener model.modulus_ratio=1e9", "model.modulus_ratio"),
    ("model=zener model.search_step=20", "model.search_step"),
    ("model=zener vitrification=tip_column", "vitrification"),
    ("model=single model.equilibrium_tolerance=0.1", "model.equilibrium_tolerance"),
    ("model=single model.equilibrium_update=lazy", "model.equilibrium_update"),
    ("model=single model.integrator=implicit", "model.integrator"),
    ("lattice.height=1", "lattice.height"),
    ("lattice.width=1", "lattice.width"),
    ("lattice.spacing=0", "lattice.spacing"),
    ("lattice.crack_length=1000", "lattice.crack_length"),
    ("lattice.crack_length=-3", "lattice.crack_length"),
    ("lattice.crack_row=10", "lattice.crack_row"),
    ("load.strain=[0.2,-0.1]", "load.strain[1]"),
    ("load.strain=[]", "load.strain"),
    ("load.protocol=creep", "load.protocol"),
    ("run.device=tpu", "run.device"),
    ("run.max_time=0", "run.max_time"),
    ("run.edge_margin=900", "run.edge_margin"),
    ("run.arrest_quiet_time=-1", "run.arrest_quiet_time"),
    ("run.sync_steps=0", "run.sync_steps"),
    ("analysis.skip_start=-1", "analysis.skip_start"),
    ("analysis.min_points=1", "analysis.min_points"),
    ("output.flush_seconds=-1", "output.flush_seconds"),
    ("lattice.width=150", "analysis.skip_start + analysis.skip_end"),
    ("+experiment=threshold load=dynamic", "load.protocol"),
    ("load=dynamic load.U=[0.01,0]", "load.U[1]"),
    ("load=dynamic load.strain_cap=0", "load.strain_cap"),
    ("analysis.local_window=0", "analysis.local_window"),
    ("vitrification=tip_column vitrification.strain=0.5", "vitrification.strain"),
    ("vitrification=tip_column vitrification.modulus_ratio=0.5", "vitrification.modulus_ratio"),
    ("vitrification=tip_column vitrification.trigger=sometimes", "vitrification.trigger"),
    ("vitrification=tip_column vitrification.zone_width=0", "vitrification.zone_width"),
    ("model=single vitrification=tip_column", "model.integrator"),
    ("+experiment=jump jump.models=[multi,foo]", "jump.models"),
    ("+experiment=jump jump.multi.speed_ratio=0", "jump.multi.speed_ratio"),
    ("+experiment=jump jump.single.strain=0.4", "jump.single.strain"),
    ("+experiment=jump jump.jump_window=1", "jump.jump_window"),
    ("+experiment=jump jump.single.width=150", "jump.single.width"),
    ("+experiment=jump jump.static_width=150", "jump.static_width"),
    ("+experiment=jump jump.multi.static_strains=[0.2,-1]", "jump.multi.static_strains[1]"),
    ("+experiment=rheology rheology.N_max=0", "rheology.N_max"),
    ("+experiment=rheology rheology.tangent_slope=1.5", "rheology.tangent_slope"),
    ("+experiment=rheology rheology.plot_N=[50]", "rheology.plot_N"),
    ("+experiment=rheology rheology.stress=0", "rheology.stress"),
    ("+experiment=advise advise.eta_over_E=-1", "advise.eta_over_E"),
    ("+experiment=advise advise.tolerance=0.9", "advise.tolerance"),
    ("+experiment=advise advise.eta_over_E=null", "advise.tau_max"),
    ("+experiment=advise advise.epsilon_0=0.5", "advise.epsilon_0"),
    # found by running the fuzz's valid values end to end (tests/test_valid_inputs.py): each had hung,
    # traced back or shown a meaningless number
    ("vitrification=tip_column model.dt_safety=1e-300", "model.dt_safety"),
    ("+experiment=rheology rheology.stress=1e20", "rheology.stress"),
    ("+experiment=rheology rheology.stress=1e-300", "rheology.stress"),
    ("+experiment=rheology rheology.creep_duration=0.5", "rheology.creep_duration"),
    ("+experiment=rheology rheology.rubber_deviation=1e-300", "rheology.rubber_deviation"),
    ("+experiment=rheology rheology.tangent_slope=1e-300", "rheology.tangent_slope"),
    ("+experiment=rheology rheology.N_max=3 rheology.plot_N=[1] rheology.simulate=[2]", "rheology.N_max"),
    ("+experiment=threshold threshold.tolerance=1e-300", "threshold.tolerance"),
    ("+experiment=jump jump.single.strain=0.1", "jump.single.strain"),
    ("+experiment=jump jump.agreement=1e-300", "jump.agreement"),
    ("+experiment=advise advise.tolerance=1e-300", "advise.tolerance"),
    # within float32's break band of eps_c the whole bulk is at its breaking strain: a LinAlgError
    # traceback (multi) and V = -2.9e26 (single) before the band was part of the bound
    ("load.strain=[0.3199999999]", "load.strain[0]"),
    ("model=single load.strain=[0.3199999999]", "load.strain[0]"),
    ("+experiment=threshold lattice.crack_length=0", "threshold.high"),  # K = 1: the derived bracket reaches eps_c
    ("load=dynamic analysis.local_window=1000000000000", "analysis.local_window"),  # was an empty V(eps), exit 0
])
def test_out_of_range_values_name_their_key(override, key):
    with pytest.raises(ConfigError) as err:
        validate(composed(*override.split()))
    msg = str(err.value)
    assert msg.startswith(f"{key} = ") and "allowed" in msg and "\n" not in msg


def test_the_local_window_bound_is_the_advances_the_lattice_holds():
    """The largest local_window passes, one more is refused: 2 w + 1 tip advances between a0 and the stop column."""
    cfg = composed("load=dynamic")
    stop = cfg.lattice.width - cfg.run.edge_margin
    largest = (stop - cfg.lattice.crack_length - 1) // 2
    validate(composed("load=dynamic", f"analysis.local_window={largest}"))
    with pytest.raises(ConfigError, match=rf"^analysis.local_window = {largest + 1} is out of range: allowed 1 <= "
                                          rf"window <= {largest} "):
        validate(composed("load=dynamic", f"analysis.local_window={largest + 1}"))


@pytest.mark.parametrize("override, key", [("model.name=???", "model.name"), ("load.protocol=???", "load.protocol")])
def test_an_unset_key_is_a_one_line_error(override, key):
    with pytest.raises(ConfigError, match=f"^{key} is not set"):
        validate(composed(override))


def test_each_model_has_its_own_keys_and_the_choices_are_the_files():
    assert "search_step" in composed("model=single").model and "search_step" not in composed().model
    assert "far_field_tolerance" in composed().model and "far_field_tolerance" not in composed("model=single").model
    for wrong in (["model.search_step=2"], ["model=single", "model.far_field_tolerance=0.1"]):
        with pytest.raises(ConfigCompositionException):
            composed(*wrong)
    with pytest.raises(ConfigCompositionException) as err:
        composed("model=nope")
    options = str(err.value).split("Available options in 'model':")[1].split("Config search path")[0].split()
    assert options == ["multi", "single", "zener"]  # the files, not the schemas
    with pytest.raises(ConfigError, match=r"^model.name = 'single' is out of range: allowed multi, the model composed"):
        validate(composed("model.name=single"))


@pytest.mark.parametrize("override", ["model.E=abc", "model.Ee=1", "lattice.height=2.5"])
def test_type_errors_and_typos_fail_at_compose_time(override):
    with pytest.raises(ConfigCompositionException):
        composed(override)

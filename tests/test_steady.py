"""The early decision "it propagates" (run.steady_heights, the driver's STEADY stop) against running every
crack to the edge, on generated cases near the static threshold: a crack stopped as steady never arrests
when it is left to run, and every replica that reaches the edge had been stopped as steady or ran to the
edge in the early run too."""

import numpy as np
import pytest

from warpcrack.config import run_settings
from warpcrack.equilibrium import static_threshold
from warpcrack.lattice import Lattice
from warpcrack.loading import StaticLoading
from warpcrack.models import MultiRelaxationModel, SingleRelaxationModel
from warpcrack.simulation import Simulation
from warpcrack.state import StopReason

from test_config import composed


def generated_cases(count: int, seed: int) -> list[dict]:
    """Lattices of N = 4..12 rows, both models and break scopes, a0 of 2 to 6 heights, and strains spread over
    -6%..+6% of the quasi-static threshold eps_c / K, where cracks run slowest and a wrong early call is likeliest."""
    rng = np.random.default_rng(seed)
    cases = []
    for _ in range(count):
        N = int(rng.integers(4, 13))
        a0 = int(rng.integers(2, 7)) * N
        width = a0 + 22 * N + 20
        lattice = Lattice(N, width, 1.0, a0, int(rng.integers(1, N - 1)))
        estimate = static_threshold(lattice, 0.32)
        strains = np.sort(estimate * (1.0 + rng.uniform(-0.06, 0.06, 5)))
        cases.append({"model": str(rng.choice(["multi", "single"])), "scope": str(rng.choice(["all", "crack_layer"])),
                      "lattice": lattice, "strains": strains})
    return cases


def outcome(case: dict, steady_heights) -> np.ndarray:
    model = (MultiRelaxationModel(100.0, 80.0, 0.32, 0.35, break_scope=case["scope"]) if case["model"] == "multi"
             else SingleRelaxationModel(100.0, 80.0, 0.32, break_scope=case["scope"]))
    run = run_settings(steady_heights=steady_heights, max_time=2e5, sync_steps=max(1, case["lattice"].height // 2))
    sim = Simulation(model, case["lattice"], StaticLoading(case["strains"]), run, "cpu")
    return sim.run().stop_reason


def assert_the_same_calls(case: dict) -> dict:
    early, edge = outcome(case, 8.0), outcome(case, None)
    where = f"{case['model']} {case['scope']} N={case['lattice'].height} strains={np.round(case['strains'], 5)}"
    for e, f in zip(early, edge):
        assert (e == StopReason.ARRESTED) == (f == StopReason.ARRESTED), (where, early, edge)
        if e == StopReason.STEADY:
            assert f in (StopReason.REACHED_EDGE, StopReason.TIME_LIMIT), (where, early, edge)
        if f == StopReason.REACHED_EDGE:
            assert e in (StopReason.STEADY, StopReason.REACHED_EDGE), (where, early, edge)
    return {"steady": int(np.sum(early == StopReason.STEADY)), "arrested": int(np.sum(early == StopReason.ARRESTED))}


@pytest.mark.parametrize("case", generated_cases(4, 20261223), ids=lambda c: f"{c['model']}-N{c['lattice'].height}")
def test_the_early_call_is_the_run_to_the_edge_call(case):
    assert_the_same_calls(case)


@pytest.mark.slow
def test_the_early_call_is_the_run_to_the_edge_call_on_many_generated_cases(record_property):
    tally = {"steady": 0, "arrested": 0, "cases": 0}
    for case in generated_cases(40, 7):
        for key, value in assert_the_same_calls(case).items():
            tally[key] += value
        tally["cases"] += 1
    record_property("tally", tally)
    print(f"generated cases: {tally}")
    assert tally["steady"] > 20 and tally["arrested"] > 20  # both calls were exercised


def test_a_steady_stop_happens_past_its_heights_with_a_steady_velocity():
    lattice = Lattice(10, 400, 1.0, 50, 5)
    model = MultiRelaxationModel(100.0, 80.0, 0.32, 0.35)
    sim = Simulation(model, lattice, StaticLoading(np.array([0.2, 0.3])),
                     run_settings(steady_heights=6.0, sync_steps=5), "cpu")
    out = sim.run()
    assert list(out.stop_reason) == [StopReason.STEADY, StopReason.STEADY]
    # looked at from 6 heights on, every half height, each host read 5 iterations (breaks) apart
    assert np.all(out.final_crack_length >= 50 + 6 * 10) and np.all(out.final_crack_length < 50 + 8 * 10)


@pytest.mark.parametrize("override, key", [("run.steady_heights=1", "run.steady_heights"),
                                           ("run.steady_heights=500", "run.steady_heights"),
                                           ("run.steady_heights=4 run.steady_tolerance=0", "run.steady_tolerance"),
                                           ("+experiment=threshold threshold.steady_heights=1e9",
                                            "threshold.steady_heights")])
def test_bad_steady_settings_name_their_key(override, key):
    from warpcrack.config import ConfigError
    from warpcrack.tasks import validate

    with pytest.raises(ConfigError) as err:
        validate(composed(*override.split()))
    assert str(err.value).startswith(key)

"""Long physics runs on the paper's standard set (python -m pytest -m slow)."""

import pytest

from warpcrack.tasks.threshold import find_threshold

from test_config import composed


@pytest.mark.slow
@pytest.mark.parametrize("model", ["multi", "single"])
def test_standard_set_threshold_and_c1(tmp_path, model):
    """Both models bracket eps_0 around eps_c / K, and c1 = N (eps_0 / eps_c)^2 is the same
    for both, close to the paper's ~2.3 at N = 10."""
    cfg = composed("+experiment=threshold", f"model={model}", "threshold.tolerance=0.001", "run.progress=false")
    result = find_threshold(cfg, tmp_path)
    assert result.half_width <= 0.001
    assert result.low < result.quasi_static_epsilon_0 < result.high
    assert 2.1 < result.c1 < 2.4

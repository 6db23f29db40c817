"""``python -m warpcrack +experiment=paper paper.quick=true``: every figure and the claims table,
with the headline numbers checked loosely (the full set is REPRODUCTION.md), and the jump's
(Fig. 4) claims in full."""

import json

from test_cli import cli
from test_jump import assert_jump_claims


def test_quick_paper_reproduction(tmp_path):
    out = tmp_path / "paper"
    # ~270 s on an idle 2-core CPU (its jump, fig4, is 171 s), so 300 s was too tight beside another worker
    p = cli("+experiment=paper", "paper.quick=true", f"hydra.run.dir={out}", cwd=tmp_path, timeout=3600)
    assert p.returncode == 0, p.stderr
    report = (out / "REPRODUCTION.md").read_text()
    for figure in ("Fig. 2(a)", "Fig. 2(b,c)", "Fig. 3(a,d)", "Fig. 3(b,c)", "Fig. 4(a,b)", "Figs. A1-A3"):
        assert f"### {figure}" in report, figure
    assert len(list((out / "docs" / "reproduction").glob("*.png"))) == 10  # one per figure panel set
    claims = {c["claim"]: c for c in json.loads((out / "claims.json").read_text())["claims"]}

    def value(prefix):
        return next(c["value"] for k, c in claims.items() if k.startswith(prefix))

    assert value("U_c = E d/eta") == 1.25
    assert value("U_c,m = U_c/N") == 0.125
    assert 0.75 < value("Delta_max") < 1.05  # paper: 0.9
    assert 2.0 < value("c1 =") < 2.5  # paper: ~2.3
    assert abs(value("jump at G_J/G_c, single") / (0.2 / 0.32) ** 2 - 1) < 0.02  # 0.39
    assert abs(value("jump at G_J/G_c, multi") / (0.22 / 0.32) ** 2 - 1) < 0.02  # 0.47
    assert value("dynamic V(eps) shifts upwards") > 0.1  # above U_c the curve shifts up
    for figure in ("Fig. 2(c)", "Fig. 3(c)"):
        c = next(c for k, c in claims.items() if k.startswith(figure))
        assert c["agrees"], c  # rescaling shrinks the spread across parameter sets at least 4-fold
    assert abs(value("E_G") - 1.0) < 1e-9  # E_G = N E exactly
    assert_jump_claims(out / "fig4")  # the jump's runs are +experiment=jump's (its defaults)

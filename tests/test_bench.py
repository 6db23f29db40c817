"""The benchmark script runs every path (speed is measured by scripts/bench.py, never by tests)."""

import subprocess
import sys
from pathlib import Path

SCRIPT = Path(__file__).resolve().parent.parent / "scripts" / "bench.py"


def test_bench_quick_runs_every_path():
    p = subprocess.run([sys.executable, str(SCRIPT), "--quick"], capture_output=True, text=True,
                       timeout=3600)  # a hang guard: load may slow it, never fail it
    assert p.returncode == 0, p.stderr
    assert "| 400 |" in p.stdout  # one row per case, local and full agreeing on V

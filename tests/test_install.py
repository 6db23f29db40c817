"""A non-editable install runs: the wheel carries every module and Hydra's config tree (conf/ ->
warpcrack/conf), and the installed package finds it from any working directory."""

import os
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def dependency_paths() -> list[str]:
    """This interpreter's PYTHONPATH entries other than the checkout: where a machine keeps the
    dependencies on PYTHONPATH rather than in a venv (the GPU machine's /tmp/site), the installed
    copy still finds them, and it still cannot import this checkout instead of itself."""
    entries = [e for e in os.environ.get("PYTHONPATH", "").split(os.pathsep) if e]
    return [e for e in entries if Path(e).resolve() != ROOT]


def test_the_wheel_carries_every_config_and_runs_from_anywhere(tmp_path):
    pip = [sys.executable, "-m", "pip", "--disable-pip-version-check", "-q"]
    # built from a clean copy: a checkout's stale build/ folder would lend the wheel what pyproject forgot
    source = tmp_path / "source"
    shutil.copytree(ROOT, source, ignore=shutil.ignore_patterns("build", ".git", "*.egg-info", ".venv", "outputs",
                                                                 ".gpu", "__pycache__", ".hypothesis"))
    subprocess.run([*pip, "wheel", "--no-deps", "--no-build-isolation", "-w", str(tmp_path / "wheel"), str(source)],
                   check=True, capture_output=True)
    (wheel,) = (tmp_path / "wheel").glob("warpcrack-*.whl")
    shipped = set(zipfile.ZipFile(wheel).namelist())
    configs = {f"warpcrack/conf/{p.relative_to(ROOT / 'conf').as_posix()}" for p in (ROOT / "conf").rglob("*.yaml")}
    assert configs and configs <= shipped, sorted(configs - shipped)
    # every module of the checkout, subpackages included (pyproject lists them by hand)
    modules = {p.relative_to(ROOT).as_posix() for p in (ROOT / "warpcrack").rglob("*.py")
               if "__pycache__" not in p.parts}
    assert "warpcrack/window/chebyshev.py" in modules and modules <= shipped, sorted(modules - shipped)

    site = tmp_path / "site"
    subprocess.run([*pip, "install", "--no-deps", "--target", str(site), str(wheel)], check=True, capture_output=True)
    env = {"PYTHONPATH": os.pathsep.join([str(site), *dependency_paths()]), "PATH": "/usr/bin:/bin"}
    where = subprocess.run([sys.executable, "-c", "import warpcrack.cli as c; print(c.__file__); print(c.CONFIG_DIR)"],
                           cwd=tmp_path, env=env, capture_output=True, text=True, check=True).stdout.split()
    assert where == [str(site / "warpcrack" / "cli.py"), str(site / "warpcrack" / "conf")]
    job = subprocess.run([sys.executable, "-m", "warpcrack", "+experiment=jump", "--cfg", "job"], cwd=tmp_path, env=env,
                         capture_output=True, text=True)
    assert job.returncode == 0 and "static_strains" in job.stdout, job.stderr[-500:]


def test_the_package_is_found_from_the_folder_a_clone_sits_in(tmp_path):
    """Beside a folder named warpcrack (the clone), the installed package is imported, not that folder
    as an empty namespace package: the README's install (editable_mode=compat) and a wheel both do it."""
    (tmp_path / "warpcrack").symlink_to(ROOT, target_is_directory=True)
    found = subprocess.run([sys.executable, "-c", "import warpcrack; print(warpcrack.__file__, callable(warpcrack.open))"],
                           cwd=tmp_path, capture_output=True, text=True)
    assert found.returncode == 0, found.stderr[-500:]
    import warpcrack

    assert found.stdout.split() == [warpcrack.__file__, "True"]  # the package these tests run, not the folder

"""Differential check: a configuration's fast path against its exact path.

    python -m warpcrack.crosscheck [key=value ...]      # the overrides of python -m warpcrack

The *fast path* is the configuration as given. The *exact path* is the same physics with
every approximation switched off:

* multi model: every column stepped (``model.far_field_tolerance = null``, no ghost columns,
  no parked wake) by RK4 at a quarter of the step (``model.dt_safety / 4``: RK4's error falls
  256-fold);
* single model: the equilibrium re-solved in full after every break
  (``model.equilibrium_update = full``); with the general integrator, also a quarter step;
* Zener lattice: the same key, which there also solves every glassy answer on the whole lattice and steps
  every column (no moving-column windows).

Both run through :func:`warpcrack.api.run_config` into stores of their own and are compared from the
stores (:func:`compare`), so the writer and the reader are checked too:

* each path's final bonds are the initial lattice less its logged breaks (every broken
  spring is an event, :meth:`warpcrack.lattice.Lattice.bonds_after`);
* the same broken springs (replica, row, column, kind), each at the same time within
  ``BREAK_TIME_RTOL`` of the time plus the break band (:func:`break_band`), and so in the
  same order up to ties within that tolerance;
* the same stop reasons and final crack lengths; the final times of in-kernel stops, within
  the same tolerance;
* V (static), eps_min and eps_max (dynamic) within ``OBSERVABLE_RTOL`` (plus the break band);
* the final displacement within the bound of active-region stepping: ``far_field_tolerance``
  of the top displacement (the window's truncation and the parked wake's neglected shear both
  err at the tolerance's order; :func:`field_bound`), 1e-4 where both paths step every column.
  Arrested replicas stop at a host read, whose time depends on the read cadence, so their
  final time and field are not compared.

A replica stopped by the time limit ends at the same instant on both paths, but its crack is
at a slightly different phase of its break cycle: the break times drift apart by V's own
error (1e-5) times the number of breaks. Its fields then differ by that phase offset times
the beads' speed, which alone exceeds 1e-4 after a few hundred breaks (measured: 2.5e-4 near
the tip, LONG_RUN_TO_THE_TIME_LIMIT in tests/test_crosscheck.py). For the multi model the speed is
a function of the stored state (:func:`bead_speed_multi`), so the field check allows, bead
by bead, twice the offset times the larger speed (the factor covers the speed's change over
the offset, which is held below a tenth of the time since the last break; beyond that the
loose :func:`bead_speed_bound` is used). The single model's speed would need the dashpot
solve; its offsets stay within the strict bound in the generated cases, and it gets none.

Near the static threshold eps_0 the crack speed is ill-conditioned: V falls continuously to 0
there, so any small error of the field acts like a shift of the strain and moves V by
d ln V / d ln eps ~ eps / (eps - eps_0) times more. The relative tolerances of a static
replica's V and break times are multiplied by ``1 + eps / (eps - eps_0)`` (:func:`conditioning`).

Where the paths stop at a break, the springs that break at that last instant may differ by
those that sit inside the break band in one path and just outside it in the other; such a
spring is accepted when the other path's final strain there is within the field bound of
eps_c (stated by :func:`compare` and checked).
"""

from __future__ import annotations

import shlex
import sys
import tempfile
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .loading import LOADINGS
from .registry import MODELS
from .store import stored_config

BREAK_TIME_RTOL = 1e-4  # relative agreement of break times (V's own error is ~1e-5 in the standard set)
OBSERVABLE_RTOL = 1e-4  # V, eps_min and eps_max
FIELD_EXACT = 1e-4  # final displacement over the top displacement, where both paths step every column
TIP_COLUMNS = 5  # the columns each side of the tip reported apart (field_near_tip)


@dataclass
class Comparison:
    """What :func:`compare` found: ``problems`` (one line each; none: the paths agree) and the
    largest deviations it measured (name -> value), for reports."""

    problems: list = field(default_factory=list)
    measured: dict = field(default_factory=dict)

    @property
    def agree(self) -> bool:
        return not self.problems

    def note(self, name: str, value: float) -> None:
        self.measured[name] = max(self.measured.get(name, 0.0), float(value))


def exact_overrides(cfg, step_divisor: float = 4.0) -> list[str]:
    """The overrides that turn ``cfg`` (a composed config) into its exact path, whose RK4 step
    is the default's over ``step_divisor``."""
    reads = ["run.sync_steps=200"]  # the host read cadence changes no result (tests/test_crosscheck.py)
    return [*MODELS[cfg.model.name].exact_overrides(cfg.model, step_divisor), *reads]  # the model's exact path


QUIET = ["output.plots=false", "run.progress=false", "analysis.compare_static=false"]


def compose(overrides: list[str]):
    """The config of ``overrides``, as the command line composes it (:func:`warpcrack.api.compose`)."""
    from .api import compose as compose_overrides

    return compose_overrides(*overrides)


def run_both(overrides: list[str], folder: Path, step_divisor: float = 4.0):
    """Run the fast and the exact path of ``overrides`` into ``folder``/fast and /exact; their stores."""
    from .api import run_config
    from .store import open_results

    fast_cfg = compose([*overrides, *QUIET])
    exact_cfg = compose([*overrides, *QUIET, *exact_overrides(fast_cfg, step_divisor)])
    return [open_results(run_config(cfg, folder / name).store) for name, cfg in (("fast", fast_cfg),
                                                                                ("exact", exact_cfg))]


def break_band(ds) -> float:
    """How far in time (units of the run) a break may move inside its strain band: a kernel
    accepts a break anywhere within the strain tolerance of eps_c, so its time is uncertain by
    about (tolerance) / (the strain rate there). The rate taken is a slow one: eps_c E / eta
    (relaxation), or U / L where the test pulls more slowly than that."""
    cfg = stored_config(ds)
    m, lat = cfg["model"], cfg["lattice"]
    tol = float(ds.attrs["strain_tolerance"])
    rate = m["E"] / m["eta"] * m["strain_critical"]
    if LOADINGS[cfg["load"]["protocol"]].pulled:
        rate = min(rate, min(cfg["load"]["U"]) / (lat["height"] * lat["spacing"]))
    return 4.0 * tol / rate


def _events(ds) -> dict:
    return {k: ds[f"event_{k}"].values for k in ("replica", "row", "column", "kind", "time")}


def _lattice(ds):
    from .lattice import Lattice

    lat = stored_config(ds)["lattice"]
    return Lattice(lat["height"], lat["width"], lat["spacing"], lat["crack_length"],
                   lat["height"] // 2 if lat["crack_row"] is None else lat["crack_row"])


def _strain_at(ds, r: int, row: int, column: int, kind: int) -> float:
    """The final strain of one spring of replica r (vertical: kind 0; shear: |strain|)."""
    u = ds["displacement"].values[r].astype(np.float64)
    d = stored_config(ds)["lattice"]["spacing"]
    if kind == 0:
        return (u[row + 1, column] - u[row, column]) / d
    return abs(u[row, column + 1] - u[row, column]) / d


def _top_displacement(ds, r: int) -> float:
    cfg = stored_config(ds)
    L = cfg["lattice"]["height"] * cfg["lattice"]["spacing"]
    if LOADINGS[cfg["load"]["protocol"]].pulled:
        return cfg["load"]["U"][r] * float(ds["final_time"].values[r])
    return abs(cfg["load"]["strain"][r]) * L


def field_bound(ds) -> float:
    """The final displacement's allowed difference over the top displacement, for the fast
    path ``ds``: its ``far_field_tolerance`` when it steps an active region, else FIELD_EXACT."""
    m = stored_config(ds)["model"]
    # only a model with a far-field window (the multi model's schema) has the key
    window = m.get("far_field_tolerance") is not None and not stored_config(ds)["vitrification"]["enabled"]
    return float(m["far_field_tolerance"]) if window else FIELD_EXACT


def bead_speed_bound(ds, r: int) -> float:
    """The fastest a bead of replica r can move (length/time), to allow for final fields read at
    final times that differ within the break band. The top moves at U. Inside, a multi-model
    bead moves at (E/eta) times the sum of its springs' stretches (a glassy vertical spring is
    E_G / E times stiffer), each below eps_c d where every spring breaks, and below the top
    displacement anyway (both ends lie within [0, top]); a Kelvin-Voigt bead relaxes towards
    the moving equilibrium, both within [0, top], at a rate of at most E_G / eta (E / eta
    unvitrified); a Zener-lattice bead at the rate 1 / tau_c, its glassy jumps being instants (both paths
    take them at the same breaks)."""
    cfg = stored_config(ds)
    m, lat, vit = cfg["model"], cfg["lattice"], cfg["vitrification"]
    ratio = float(vit["modulus_ratio"]) if vit["enabled"] else 1.0
    pull = float(cfg["load"]["U"][r]) if LOADINGS[cfg["load"]["protocol"]].pulled else 0.0
    return MODELS[m["name"]].bead_speed_bound(m, lat["spacing"], ratio, pull, _top_displacement(ds, r))


def bead_speed_multi(ds, r: int) -> np.ndarray | None:
    """[rows, cols] float64 (length/time): an upper bound of |du/dt| of every bead of replica r in
    its stored final state, for the multi model (None for the single model). The multi
    model's rate is a function of the state, ``eta du/dt = sum over intact springs E_s (u_nb - u)``;
    the glassy springs at the final instant are not stored, so every vertical spring that can
    be glassy (:func:`_maybe_glassy`) adds its extra (E_G - E) |stretch| / eta. Rows 0 and N are
    exact functions of time on both paths: 0."""
    from .lattice import BOND_RIGHT, BOND_UP

    cfg = stored_config(ds)
    m, vit = cfg["model"], cfg["vitrification"]
    if not MODELS[m["name"]].rate_of_state or cfg["load"]["protocol"] not in LOADINGS:
        return None
    u = ds["displacement"].values[r].astype(np.float64)
    b = ds["bonds"].values[r]
    up, right = (b[:-1] & BOND_UP) != 0, (b[:, :-1] & BOND_RIGHT) != 0
    vertical = np.where(up, u[1:] - u[:-1], 0.0)  # [rows - 1, cols] stretch of each vertical spring
    shear = np.where(right, u[:, 1:] - u[:, :-1], 0.0)
    force = np.zeros_like(u)  # over E
    force[:-1] += vertical
    force[1:] -= vertical
    force[:, :-1] += shear
    force[:, 1:] -= shear
    speed = np.abs(force)
    if vit["enabled"]:
        extra = np.abs(np.where(_maybe_glassy(ds, r), vertical, 0.0)) * (float(vit["modulus_ratio"]) - 1.0)
        speed[:-1] += extra
        speed[1:] += extra
    speed[0] = speed[-1] = 0.0
    return speed * (m["E"] / m["eta"])


def _maybe_glassy(ds, r: int) -> np.ndarray:
    """[rows - 1, cols] bool: the vertical springs of replica r that can be glassy at its final
    instant: the zone's columns from the final tip (every column before it, too, when glassy
    columns do not revert), the crack-tip spring only when included."""
    cfg = stored_config(ds)
    vit, lat = cfg["vitrification"], _lattice(ds)
    tip = int(ds["final_crack_length"].values[r])
    cols = lat.column_count
    first = tip if vit["revert"] else 0
    springs = np.zeros((lat.row_count - 1, cols), bool)
    springs[:, first:min(tip + int(vit["zone_width"]), cols)] = True
    if not vit["include_crack_spring"]:
        springs[lat.crack_row] = False
    return springs


def phase_offset(fast, exact, r: int) -> tuple[float, float]:
    """The phase offset (time) of replica r's crack between the paths: the difference of the time
    of the last spring that broke on both; and the time since it, at the fast path's end."""
    key_f, key_e = _keyed(_events(fast), r), _keyed(_events(exact), r)
    common = set(key_f) & set(key_e)
    if not common:
        return 0.0, np.inf
    last = max(common, key=lambda k: key_e[k])
    return abs(key_f[last] - key_e[last]), float(fast["final_time"].values[r]) - key_f[last]


def conditioning(ds, r: int) -> float:
    """How much a small error is amplified in replica r's V: 1 + eps / (eps - eps_0) for a static
    strain eps above the threshold eps_0 = eps_c / K (the equilibrium criterion), 1 otherwise."""
    from .equilibrium import static_threshold

    cfg = stored_config(ds)
    if cfg["load"]["protocol"] not in LOADINGS or LOADINGS[cfg["load"]["protocol"]].pulled:
        return 1.0  # a strain that changes in time: no one threshold distance
    eps = float(cfg["load"]["strain"][r])
    eps0 = static_threshold(_lattice(ds), float(cfg["model"]["strain_critical"]))
    return 1.0 + eps / (eps - eps0) if eps > eps0 else np.inf


def compare(fast, exact) -> Comparison:
    """Compare two results stores of one configuration (``warpcrack.store.open_results``)."""
    from .simulation import StopReason

    out = Comparison()
    for name, ds in (("fast", fast), ("exact", exact)):  # the event log is the whole record
        bonds = _lattice(ds).bonds_after(_events(ds), ds.sizes["replica"])
        wrong = int(np.count_nonzero(bonds != ds["bonds"].values))
        if wrong:
            out.problems.append(f"{name} path: {wrong} bead bonds differ from the lattice less its logged breaks")
    band = max(break_band(fast), break_band(exact))
    ef, ee = _events(fast), _events(exact)
    reasons_f, reasons_e = fast["stop_reason"].values, exact["stop_reason"].values
    final_f, final_e = fast["final_time"].values, exact["final_time"].values
    d = stored_config(fast)["lattice"]["spacing"]
    crack_row = _lattice(fast).crack_row
    for r in range(fast.sizes["replica"]):
        amplified = conditioning(exact, r)
        tol = lambda t: BREAK_TIME_RTOL * amplified * np.abs(t) + band  # noqa: E731
        top = max(_top_displacement(fast, r), _top_displacement(exact, r))
        key_f, key_e = _keyed(ef, r), _keyed(ee, r)
        tied = set()  # springs broken at the last instant on one path only, within the band on the other
        stop_f, stop_e = StopReason(int(reasons_f[r])), StopReason(int(reasons_e[r]))
        if stop_f != stop_e:
            out.problems.append(f"replica {r}: stop reason {stop_f.name.lower()} (fast) != {stop_e.name.lower()} "
                                "(exact)")
        for only, mine, other, ds_other, t_stop, t_other in (("fast", key_f, key_e, exact, final_f[r], final_e[r]),
                                                              ("exact", key_e, key_f, fast, final_e[r], final_f[r])):
            for k in sorted(set(mine) - set(other)):
                t = mine[k]
                # the last instant of both runs: a spring in the band on one path, just outside on the other
                last = abs(t - t_stop) <= tol(t_stop) and abs(t_stop - t_other) <= tol(t_stop) \
                    and stop_f == stop_e != StopReason.ARRESTED
                slack = field_bound(fast) * top / d + 4.0 * float(ds_other.attrs["strain_tolerance"])
                strain = _strain_at(ds_other, r, *k)
                if last and strain >= float(stored_config(ds_other)["model"]["strain_critical"]) - slack:
                    out.note("last_instant_band_springs", out.measured.get("last_instant_band_springs", 0) + 1)
                    tied.add(k)
                    continue
                out.problems.append(f"replica {r}: spring (row {k[0]}, column {k[1]}, kind {k[2]}) broke at "
                                    f"t = {t:.8g} only on the {only} path (strain there on the other: {strain:.6g})")
        common = sorted(set(key_f) & set(key_e), key=lambda k: key_e[k])
        if common:
            tf = np.array([key_f[k] for k in common])
            te = np.array([key_e[k] for k in common])
            off = np.abs(tf - te)
            out.note("break_time_rel", np.max(off / np.maximum(np.abs(te), band)))
            out.note("break_time_over_tolerance", np.max(off / tol(te)))
            bad = off > tol(te)
            if bad.any():
                k = int(np.argmax(off - tol(te)))
                out.problems.append(f"replica {r}: {int(bad.sum())} break times differ; worst {common[k]} at "
                                    f"{tf[k]:.9g} (fast) vs {te[k]:.9g} (exact)")
            # the order: in exact order, the fast times never fall back by more than the tolerance
            back = np.maximum.accumulate(tf) - tf
            if (back > 2 * tol(te)).any():
                out.problems.append(f"replica {r}: the break order differs beyond the time tolerance")
        lengths = sorted((int(fast["final_crack_length"].values[r]), int(exact["final_crack_length"].values[r])))
        # a fast crack may run a few columns further in the last instant's band: only those ties may differ
        if lengths[0] != lengths[1] and not all((crack_row, c, 0) in tied for c in range(*lengths)):
            out.problems.append(f"replica {r}: final crack length {fast['final_crack_length'].values[r]} (fast) != "
                                f"{exact['final_crack_length'].values[r]} (exact)")
        if stop_f == stop_e and stop_f != StopReason.ARRESTED:
            off = abs(final_f[r] - final_e[r])
            out.note("final_time_rel", off / max(abs(final_e[r]), band))
            if off > tol(final_e[r]):
                out.problems.append(f"replica {r}: final time {final_f[r]:.9g} (fast) vs {final_e[r]:.9g} (exact)")
            fastest = max(bead_speed_bound(fast, r), bead_speed_bound(exact, r)) / max(top, 1e-30)
            moved = off * fastest
            phase = 0.0
            if stop_f == StopReason.TIME_LIMIT:  # the same instant, a different phase of the break cycle
                offset, since = phase_offset(fast, exact, r)
                out.note("phase_offset_rel", offset / max(abs(final_e[r]), band))
                speeds = [bead_speed_multi(ds, r) for ds in (fast, exact)] if offset <= 0.1 * since else [None]
                if speeds[0] is not None:
                    phase = 2.0 * offset * np.maximum(*speeds) / max(top, 1e-30)  # [rows, cols]
                else:
                    moved += offset * fastest
            _compare_field(fast, exact, r, top, moved, out, phase)
        _compare_observables(fast, exact, r, band, amplified, out)
    return out


def _keyed(events: dict, r: int) -> dict:
    sel = events["replica"] == r
    keys = zip(events["row"][sel].tolist(), events["column"][sel].tolist(), events["kind"][sel].tolist())
    return dict(zip(keys, events["time"][sel].tolist()))


def _compare_field(fast, exact, r: int, top: float, moved: float, out: Comparison, phase=0.0) -> None:
    """The final fields agree within the fast path's bound, plus ``moved``: how far a bead may
    move between the two final times, plus ``phase`` ([rows, cols] or 0): how far each bead
    moves over the crack's phase offset (all over the top displacement)."""
    uf = fast["displacement"].values[r].astype(np.float64)
    ue = exact["displacement"].values[r].astype(np.float64)
    diff = np.abs(uf - ue) / max(top, 1e-30)  # [rows, cols]
    excess = diff - phase  # what the phase offset does not explain
    tip = int(exact["final_crack_length"].values[r])
    near = diff[:, max(tip - TIP_COLUMNS, 0): tip + TIP_COLUMNS + 1]
    out.note("field_near_tip", near.max() if near.size else 0.0)
    out.note("field_elsewhere", diff.max())
    out.note("field_beyond_phase", excess.max())
    bound = field_bound(fast) + moved
    out.note("field_over_bound", excess.max() / bound)
    if excess.max() > bound:
        j, i = np.unravel_index(int(np.argmax(excess)), excess.shape)
        out.problems.append(f"replica {r}: final field differs by {diff[j, i]:.3g} of the top displacement at "
                            f"row {j}, column {i} (bound {bound:g}"
                            + (f" + phase offset {np.broadcast_to(phase, diff.shape)[j, i]:.3g})" if np.any(phase) else ")"))


def _compare_observables(fast, exact, r: int, band: float, amplified: float, out: Comparison) -> None:
    pulled = LOADINGS[fast.attrs["protocol"]].pulled
    names = ("epsilon_min", "epsilon_max") if pulled else ("velocity",)
    cfg = stored_config(fast)
    for name in names:
        x, y = float(fast[name].values[r]), float(exact[name].values[r])
        if np.isnan(x) and np.isnan(y):
            continue
        if np.isnan(x) != np.isnan(y):
            out.problems.append(f"replica {r}: {name} = {x:.8g} (fast) vs {y:.8g} (exact)")
            continue
        rel = abs(x - y) / max(abs(y), 1e-300)
        out.note(f"{name}_rel", rel)
        slack = OBSERVABLE_RTOL * amplified
        if pulled:  # a strain U t / L: the break band in time moves it too
            L = cfg["lattice"]["height"] * cfg["lattice"]["spacing"]
            slack += cfg["load"]["U"][r] * band / L / max(abs(y), 1e-300)
        if rel > slack:
            out.problems.append(f"replica {r}: {name} = {x:.8g} (fast) vs {y:.8g} (exact), relative {rel:.2g}")


def command(overrides: list[str]) -> str:
    """The one line that reproduces a comparison."""
    return "python -m warpcrack.crosscheck " + " ".join(shlex.quote(o) for o in overrides)


def check(overrides: list[str], folder: Path | None = None, step_divisor: float = 4.0) -> Comparison:
    """Run both paths of ``overrides`` and compare them (a temporary folder unless given)."""
    if folder is not None:
        return compare(*run_both(overrides, Path(folder), step_divisor))
    with tempfile.TemporaryDirectory(prefix="warpcrack-crosscheck-") as tmp:
        return compare(*run_both(overrides, Path(tmp), step_divisor))


def main(argv: list[str] | None = None) -> int:
    from .config import ConfigError

    overrides = list(sys.argv[1:] if argv is None else argv)
    try:
        result = check(overrides)
    except ConfigError as exc:
        print(f"warpcrack.crosscheck: error: {exc}", file=sys.stderr)
        return 2
    for name, value in sorted(result.measured.items()):
        print(f"  {name:28s} {value:.3g}")
    if result.agree:
        print("the fast path agrees with the exact path")
        return 0
    print(f"the fast path differs from the exact path ({len(result.problems)}):")
    for line in result.problems:
        print(f"  {line}")
    return 1


if __name__ == "__main__":
    sys.exit(main())

"""What every stored variable is: CF-style ``units`` and ``long_name``, one table for every store.

The writers attach these attributes to each array they create (``results.zarr``, ``jump.zarr``,
``rheology.zarr``), and :func:`annotate` fills them in when an older store is read, so a Dataset
from any store says what its numbers are. Units are those of the run's config, named in the
root attribute ``units`` (:data:`UNIT_NAMES`):

* ``d``: the lattice spacing (``lattice.spacing``); bead rows and columns are counted in it,
  and the crack velocity V in columns per time unit;
* ``length``, ``time``, ``modulus``: the config's own units (``model.eta / model.E`` is a time);
* ``1``: a pure number (CF's spelling of dimensionless).
"""

from __future__ import annotations

import re

UNIT_NAMES = {
    "d": "lattice spacing (lattice.spacing, in the length unit)",
    "length": "the config's unit of length (lattice.spacing is given in it)",
    "time": "the config's unit of time (model.eta / model.E is a time)",
    "modulus": "the config's unit of modulus (model.E is given in it)",
}

# name -> (units, long_name)
VARIABLES: dict[str, tuple[str, str]] = {
    # dimension coordinates
    "replica": ("1", "replica index (one lattice per applied strain or speed)"),
    "row": ("d", "bead row i (y = i d from the bottom grip)"),
    "column": ("d", "bead column j (x = j d from the left edge)"),
    "sample": ("1", "host sample index"),
    "event": ("1", "break event index, in the order the events were logged"),
    # what each replica was given
    "strain": ("1", "applied global strain eps"),
    "speed": ("length/time", "pulling speed U of the top grip"),
    # per replica: results
    "energy_release_rate": ("modulus*length", "energy release rate G = E eps^2 L / 2"),
    "velocity": ("d/time", "steady crack velocity V"),
    "velocity_stderr": ("d/time", "standard error of V"),
    "velocity_points": ("1", "tip advances in the stationary window"),
    "velocity_steadiness": ("1", "|V(first half) - V(second half)| / V in the stationary window"),
    "propagated": ("1", "the crack propagated (reached the stop column, or ran steadily to the time limit)"),
    "stop_reason": ("1", "why the replica stopped (codes in the root attribute stop_reason_names)"),
    "final_time": ("time", "time at which the replica stopped"),
    "final_crack_length": ("d", "crack length when the replica stopped"),
    # per replica: the dynamic test
    "U_over_Uc": ("1", "U / U_c, U_c = E d / eta"),
    "U_over_Ucm": ("1", "U / U_c,m, U_c,m = U_c / N"),
    "epsilon_min": ("1", "eps_min: strain at the first tip advance"),
    "epsilon_max": ("1", "eps_max: strain at bulk failure (eps_c when not observed)"),
    "epsilon_max_observed": ("1", "eps_max was observed (bulk failure before the tip reached the edge)"),
    "delta_min": ("1", "Delta_min = (eps_min - eps_0) / eps_0"),
    "delta_max": ("1", "Delta_max = (eps_c - eps_max) / eps_c"),
    "bulk_failure_strain": ("1", "strain at which a bulk spring broke (NaN: none)"),
    # a shard's store (run.workers): what the merge needs beyond the results store's record
    "bulk_failure_time": ("time", "time at which a bulk spring broke (NaN: none)"),
    "sample_events": ("1", "break events logged at this host sample (they follow those of the samples before)"),
    # time series and events
    "time": ("time", "time of the host sample (NaN once the replica stopped)"),
    "crack_length": ("d", "crack length at the host sample (-1 once the replica stopped)"),
    "event_time": ("time", "time of the break"),
    "event_replica": ("1", "replica of the broken spring"),
    "event_row": ("d", "row i of the broken spring's lower-left bead"),
    "event_column": ("d", "column j of the broken spring's lower-left bead"),
    "event_kind": ("1", "kind of the broken spring: 0 vertical, 1 shear"),
    # the dynamic test's local V(eps) curve and its static reference
    "curve_point": ("1", "point of the local V(eps) curve"),
    "curve_replica": ("1", "replica of the curve point"),
    "curve_time": ("time", "time of the curve point"),
    "curve_strain": ("1", "applied strain at the curve point"),
    "curve_crack_length": ("d", "crack length at the curve point"),
    "curve_velocity": ("d/time", "local crack velocity V at the curve point"),
    "curve_static_velocity": ("d/time", "static reference V at the curve point's strain"),
    "curve_deviation": ("1", "V / V_static - 1 at the curve point"),
    "static_point": ("1", "point of the static reference curve"),
    "static_strain": ("1", "strain of the static reference run"),
    "static_velocity": ("d/time", "V of the static reference run"),
    # final fields
    "displacement": ("length", "vertical displacement u of each bead at the end of the run"),
    "bonds": ("1", "intact springs of each bead (bits: 1 to (i, j+1), 2 to (i+1, j))"),
    # jump.zarr
    "model": ("1", "lattice model"),
    "test": ("1", "loading of the test (static or dynamic)"),
    "G_J_over_Gc": ("1", "G_J / G_c at the velocity jump"),
    "strain_J": ("1", "strain at the velocity jump"),
    "V_b": ("d/time", "crack velocity just below the jump"),
    "V_a": ("d/time", "crack velocity just above the jump"),
    "V_a_over_V_b": ("1", "V_a / V_b across the jump"),
    "agree": ("1", "the static and dynamic tests agree within jump.agreement"),
    # rheology.zarr
    "N": ("1", "beads per column N (chain length)"),
    "mode": ("1", "relaxation mode, slowest first"),
    "tau_min": ("time", "shortest relaxation time"),
    "tau_2nd": ("time", "second-longest relaxation time"),
    "tau_max": ("time", "longest relaxation time"),
    "glassy_modulus": ("modulus", "glassy modulus E_G"),
    "rubber_frequency": ("1/time", "frequency omega_R below which E' is rubbery"),
    "saturation_time": ("time", "creep saturation time t_S"),
    "relaxation_time": ("time", "relaxation times of the N-bead chain (NaN beyond its N modes)"),
    "omega": ("1/time", "angular frequency"),
    "plot_N": ("1", "N of the plotted curves"),
    "storage_modulus": ("modulus", "storage modulus E'"),
    "loss_modulus": ("modulus", "loss modulus E''"),
    "creep_compliance": ("1/modulus", "creep compliance D(t)"),
    "single_storage_modulus": ("modulus", "storage modulus E' of the Kelvin-Voigt model"),
    "single_loss_modulus": ("modulus", "loss modulus E'' of the Kelvin-Voigt model"),
    "single_creep_compliance": ("1/modulus", "creep compliance D(t) of the Kelvin-Voigt model"),
    "zener_ratio": ("1", "E_inf / E0 of the Zener lattice"),
    "V_b_over_Vc": ("1", "V_b / V_c: the slow branch's velocity at the jump"),
    "V_a_over_Vc": ("1", "V_a / V_c: the fast branch's velocity at the jump (inf: a cascade at one instant)"),
    "glassy_zone": ("d", "the trumpet's glassy zone V tau_1 / d ahead of the tip (loaded faster than its arms relax)"),
    "divergence_exponent": ("1", "p of V = A (eps_J - eps)^-p below the cascade's onset"),
    "divergence_amplitude": ("d/time", "A of V = A (eps_J - eps)^-p below the cascade's onset"),
    "cascade_prediction_G_over_Gc": ("1", "G/G_c above which a crack entering relaxed material cascades, "
                                           "(1 + (K - 1) / lambda)^-2"),
    "de_gennes_G_over_Gc": ("1", "de Gennes' fast-branch onset lambda G_0 / G_c"),
    "kelvin_voigt_velocity": ("d/time", "V of the single (Kelvin-Voigt, E0) model's static tests"),

    "zener_omega": ("1/time", "angular frequency of the Zener lattice's curves"),
    "zener_time": ("time", "time since the step of stress or strain"),
    "zener_storage_modulus": ("modulus", "storage modulus E' of the Zener lattice"),
    "zener_loss_modulus": ("modulus", "loss modulus E'' of the Zener lattice"),
    "zener_creep_compliance": ("1/modulus", "creep compliance D(t) of the Zener lattice"),
    "zener_relaxation_modulus": ("modulus", "relaxation modulus E(t) of the Zener lattice"),
}
PATTERNS = [  # names with a number in them
    (re.compile(r"simulated_time_N(\d+)"), ("time", "time of the Warp creep test, N = {}")),
    (re.compile(r"simulated_compliance_N(\d+)"), ("1/modulus", "creep compliance of the Warp creep test, N = {}")),
    (re.compile(r"sample_N(\d+)"), ("1", "sample of the Warp creep test, N = {}")),
    (re.compile(r"dynamic_curve_strain_(\d+)"), ("1", "applied strain of the dynamic V(eps) of zener_ratio[{}]")),
    (re.compile(r"dynamic_curve_velocity_(\d+)"), ("d/time", "dynamic V(eps) of zener_ratio[{}]")),
    (re.compile(r"dynamic_curve_(\d+)"), ("1", "sample of the dynamic V(eps) of zener_ratio[{}]")),
    (re.compile(r"zener_pull_time_(\d+)"), ("time", "time of the Warp constant-rate pull of zener_ratio[{}]")),
    (re.compile(r"zener_pull_stress_(\d+)"), ("modulus", "stress of the Warp constant-rate pull of zener_ratio[{}]")),
    (re.compile(r"zener_pull_sample_(\d+)"), ("1", "sample of the Warp constant-rate pull of zener_ratio[{}]")),
]


def attributes(name: str) -> dict:
    """``{"units", "long_name"}`` of the stored variable ``name``; KeyError for a name the table lacks
    (a writer that stores a new variable must describe it here)."""
    if name in VARIABLES:
        units, long_name = VARIABLES[name]
        return {"units": units, "long_name": long_name}
    for pattern, (units, template) in PATTERNS:
        match = pattern.fullmatch(name)
        if match:
            return {"units": units, "long_name": template.format(match.group(1))}
    raise KeyError(f"{name!r} has no entry in warpcrack.metadata.VARIABLES")


def annotate(ds):
    """``ds`` with ``units`` and ``long_name`` on every variable that lacks them (stores written
    before the attributes were); a name the table lacks is left as it is."""
    for name in ds.variables:
        try:
            described = attributes(str(name))
        except KeyError:
            continue
        for key, value in described.items():
            ds[name].attrs.setdefault(key, value)
    return ds

"""locogear from Python: cracked-pinion mesh stiffness, the Bo-Bo locomotive-track run, the angular
synchronous average and condition indicators of a signal, and crack-propagation studies (on one
process, or one case per task on a Dask cluster: ``python -m locogear.study``).

Every function takes its settings as a dict (or TOML text) with the keys of the corresponding TOML
file of the ``locogear`` CLI, plus keyword overrides; unknown keys and out-of-range values raise
``ValueError`` with the CLI's message, which names the field, the value and the limit.

    >>> import locogear
    >>> k = locogear.mesh_stiffness(crack={"depth_mm": 5.0})
    >>> t, ch = locogear.simulate({"duration_s": 0.5, "sample_rate_hz": 10000})
    >>> a = locogear.analyze(ch["motor[1].acc_z"][2500:], ch["drive[1].pinion_angle"][2500:], 1e-4)
    >>> a["indicators"]["fm4"]

Units: SI throughout (s, m, N, N/m, rad, m/s2), except where a name says otherwise (``_mm``,
``_deg``, ``_kmh``, ``_pct``), as in the CLI's files.
"""

from __future__ import annotations

from typing import Any, Mapping, Optional, Union

import numpy as np

from . import _locogear
from ._locogear import CaseResult, StudyPlan, StudyResult

__all__ = [
    "mesh_stiffness",
    "scenario",
    "simulate",
    "channel_units",
    "analyze",
    "plan_study",
    "run_case",
    "collect_study",
    "StudyPlan",
    "CaseResult",
    "StudyResult",
    "DEFAULT_POINTS_PER_REV",
]

DEFAULT_POINTS_PER_REV: int = _locogear.DEFAULT_POINTS_PER_REV

Config = Union[Mapping[str, Any], str, None]


def _overrides(**tables: Any) -> dict:
    return {k: v for k, v in tables.items() if v is not None}


def mesh_stiffness(
    config: Config = None,
    *,
    gear: Optional[Mapping[str, Any]] = None,
    crack: Optional[Mapping[str, Any]] = None,
    table: Optional[Mapping[str, Any]] = None,
) -> dict:
    """Time-varying mesh stiffness (TVMS) of the healthy and the cracked pair over one pinion
    revolution, by the potential energy method (``locogear stiffness``).

    ``config`` is a dict or TOML text with the tables of a ``locogear stiffness --config`` file:
    ``gear`` (the pair, default the reference traction gear 23/120), ``crack`` (``depth_mm`` [mm]
    at the deepest face, 0 = healthy, the default; ``angle_deg`` [deg]; ``length_pct`` [% of the
    face width]; ``profile`` "uniform" | "parabolic" | "linear"; ``tooth``) and ``table``
    (``points_per_mesh``, ``slices``, ``quadrature_points``). The keyword tables override keys of
    ``config``.

    Returns a dict:
      - ``angle_rad``: pinion angle of every table point [rad] (0 = start of engagement of tooth 0);
      - ``healthy_n_m``, ``cracked_n_m``: mesh stiffness [N/m] at those angles;
      - ``pairs_in_contact``: tooth pairs in contact at each point [-];
      - ``mesh_period_rad`` [rad], ``contact_ratio`` [-], ``cracked_tooth``;
      - ``cracked_tooth_engagement_rad``, ``cracked_tooth_single_contact_rad``: (start, end) [rad].

    Raises ValueError on a bad key or value (the message names the field).
    """
    return _locogear.mesh_stiffness(config, _overrides(gear=gear, crack=crack, table=table))


def scenario(config: Config = None, **overrides: Any) -> str:
    """The complete scenario (every default filled in) as TOML text: ``config`` (a dict or TOML
    text with the keys of a ``locogear simulate --config`` file) with ``overrides`` (top-level
    keys, e.g. ``duration_s=0.5`` or ``crack={"depth_mm": 5}``). Raises ValueError on a bad key."""
    return _locogear.scenario_toml(config, overrides)


def simulate(config: Config = None, **overrides: Any) -> tuple:
    """Runs the monolithic locomotive-track model of a scenario (``locogear simulate``).

    ``config`` is a dict or TOML text with the keys of a ``locogear simulate --config`` file;
    ``overrides`` set top-level keys. The main ones and their units:
      - ``speed_kmh`` [km/h] (default 100), ``duration_s`` [s] (default 10),
      - ``step_s`` [s] integration step (default 2e-5), ``sample_rate_hz`` [Hz] output rate
        (default 10000, anti-aliased; 1 / (n step_s) for a whole n),
      - ``irregularity = {"class": 1..6 or 0 for a smooth rail, "seed": int}``,
      - ``crack = {"depth_mm": [mm], "angle_deg": [deg], "length_pct": [%], ...}`` (drive 1's
        pinion; depth 0 = healthy), and the tables ``vehicle``, ``traction``, ``track``,
        ``contact``, ``gear``, ``table``, ``drives``.

    Returns ``(time_s, channels)``: the sample times [s] (numpy array) and a dict of numpy arrays,
    one per channel, e.g. ``motor[1].acc_z`` [m/s2], ``wheelset[1].acc_z`` [m/s2],
    ``drive[1].mesh_force`` [N], ``drive[1].mesh_stiffness`` [N/m], ``drive[1].dte`` [m],
    ``drive[1].pinion_angle`` [rad], ``drive[1].pinion_speed`` [rad/s], ``drive[1].motor_torque``
    [N.m], ``vehicle.speed`` [m/s]; ``channel_units()`` gives the unit of every channel. The
    values are those ``locogear simulate`` writes to responses.csv, bit for bit.

    Raises ValueError on a bad key or value (the message names the field, the value and the limit),
    RuntimeError if the run fails (e.g. the state turns non-finite).
    """
    return _locogear.simulate(config, overrides)


def channel_units() -> dict:
    """``{channel name: unit}`` of every channel ``simulate`` returns, in recording order."""
    return _locogear.channel_units()


def analyze(
    signal: Any,
    angle_rad: Any,
    sample_interval_s: float,
    *,
    teeth: int = 23,
    points_per_rev: int = DEFAULT_POINTS_PER_REV,
    config: Config = None,
) -> dict:
    """Angular synchronous average and condition indicators of one channel (``locogear analyze``).

    ``signal`` (any unit) and ``angle_rad`` (the tachometer: the shaft's unwrapped angle [rad], e.g.
    ``drive[1].pinion_angle``) are 1-D arrays sampled every ``sample_interval_s`` [s]. ``teeth`` is
    the mesh order of the shaft (23 for the reference pinion, 120 for the gear);
    ``points_per_rev`` the angle points of the average (a power of two). ``config`` (a dict or
    TOML text with the tables ``asa``, ``derived``, ``indicators`` of the analysis settings) sets
    the rest; ``teeth`` and ``points_per_rev`` override it.

    Returns a dict: ``revolutions``, ``points_per_rev``, ``first_revolution``, ``mean_shaft_hz``
    [Hz], ``shaft_angle_rad`` [rad] and the arrays ``average``, ``regular``, ``residual``,
    ``difference`` (the signal's unit) at those angles, ``order_amplitudes`` (orders 0..M/2, the
    signal's unit), and ``indicators``: ``{name: value}`` (``rms`` and ``peak_to_peak`` in the
    signal's unit, the others dimensionless: kurtosis, crest_factor, fm0, fm4, m6a, m8a, na4, nb4,
    energy_ratio, sideband_level_factor, energy_operator_kurtosis, and the order-spectrum
    statistics).

    Raises ValueError on bad input (the message names the field).
    """
    signal = np.ascontiguousarray(signal, dtype=np.float64)
    angle_rad = np.ascontiguousarray(angle_rad, dtype=np.float64)
    overrides = {"asa": {"points_per_rev": points_per_rev}, "derived": {"teeth": teeth}}
    return _locogear.analyze(signal, angle_rad, float(sample_interval_s), config, overrides)


def plan_study(config: Config = None, **flags: Any) -> StudyPlan:
    """The settings and cases of a crack-propagation study, before any case runs.

    Either the flags of ``locogear study`` as keywords (``scenario="depth"|"width"``, ``cases``,
    ``max_crack`` [% of the depth limit], ``width_depth`` [%], ``duration`` [s], ``speed``
    [km/h], ``transient`` [s], ``jobs``, ``solver="standalone"|"cosim"``, ``seed``,
    ``replicas`` (default 8), ``pfa`` (false-alarm probability, default 0.01),
    ``chain="realistic"|"off"`` (default realistic), ``noise_density`` [(m/s^2)/sqrt(Hz)],
    ``snr`` [dB], ``tacho_pulses``, ``speed_profile="constant"|"ramp"|"sine"``,
    ``speed_change`` [% of the speed], ``speed_period`` [s]), turned into settings by the same
    library function as the CLI's (same defaults and checks; not ``preset``), or ``config``: a
    dict or TOML text with the fields of the study settings (``growth``, ``cases``,
    ``max_crack_pct``, ``duration_s``, ``speed_kmh``, ``detection``, ``measurement``, ``base``
    (a scenario), ...), not both.

    The plan is picklable. ``run_case(plan, i, r)`` runs case ``i`` of replica ``r`` (anywhere:
    the runs are independent and deterministic, the seeds are in the plan), ``collect_study(plan,
    results, wall_s)`` with every case of every replica ranks them, computes the detection
    statistics and writes the CLI's outputs.
    """
    if config is not None:
        if flags:
            raise TypeError("plan_study takes a config or the CLI's flags, not both")
        return StudyPlan.from_config(config)
    return StudyPlan.from_flags(**flags)


def run_case(plan: StudyPlan, index: int, replica: int = 0) -> CaseResult:
    """Runs case ``index`` of replica ``replica`` (0 to ``plan.replicas - 1``; its irregularity
    and sensor-noise seeds are the plan's plus ``replica``, as in ``locogear study``) in this
    process (TVMS, simulation, measurement chain, analysis of every study channel) and returns
    its picklable result. Raises ValueError on bad input."""
    return _locogear.run_case(plan, index, replica)


def collect_study(
    plan: StudyPlan, results: Any, wall_s: float, jobs: Optional[int] = None
) -> StudyResult:
    """Assembles the study from the results of all its runs (every case of every replica, any
    order), ranks the indicators and computes their detection statistics over the replicas, with
    the library code of ``locogear study``. ``wall_s`` [s] is the study's wall time, ``jobs`` the
    workers reported (default: the plan's). ``.write(out_dir)`` writes indicators.csv,
    ranking.csv, the figures and report.md of replica 0, and with more than one replica
    detection.csv and the ROC and spread figures, exactly as ``locogear study`` does. Raises
    ValueError if a run is missing or belongs to another study."""
    return _locogear.collect_study(plan, list(results), float(wall_s), jobs)

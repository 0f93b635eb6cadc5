"""fmpy checks of the LocomotiveTrack FMU (the Bo-Bo locomotive on Zhai's track, drives external).

Needs target/fmu/LocomotiveTrack.fmu (tools/build-fmus, which tools/test runs first).
"""

from pathlib import Path

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.validation import validate_fmu

FMU = Path(__file__).resolve().parents[2] / "target" / "fmu" / "LocomotiveTrack.fmu"


@pytest.fixture(scope="module")
def fmu():
    assert FMU.is_file(), f"{FMU} missing: run tools/build-fmus"
    return str(FMU)


def test_validate_fmu_finds_no_problem(fmu):
    assert validate_fmu(fmu) == []


def test_a_short_run_with_zero_inputs_stays_on_the_rail_at_speed(fmu):
    # All drive inputs at their start value 0 (as fmpy's simulate_ssp starts connections).
    result = simulate_fmu(
        fmu,
        stop_time=0.02,
        step_size=1e-3,
        output_interval=1e-3,
        output=["vehicle.speed", "wheel_rail[1].wheel_load", "motor[1].acc_z"],
    )
    assert np.all(np.isfinite(result["motor[1].acc_z"]))
    assert abs(result["vehicle.speed"][-1] - 100 / 3.6) < 0.05
    # Wheel load Q of one wheel: half the axle load of about 219 kN.
    assert np.all(result["wheel_rail[1].wheel_load"] > 0.5e5)

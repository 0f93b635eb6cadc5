"""fmpy checks of the GearTransmission FMU (one locomotive traction drive unit).

Needs target/fmu/GearTransmission.fmu (tools/build-fmus) and target/release/locogear (built by it):
the FMU under fmpy must reproduce the native Rust run of the same model (`locogear drive`) and
report the mesh stiffness of the stiffness engine (`locogear stiffness`).
"""

import csv
import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.validation import validate_fmu

ROOT = Path(__file__).resolve().parents[2]
FMU = ROOT / "target" / "fmu" / "GearTransmission.fmu"
LOCOGEAR = ROOT / "target" / "release" / "locogear"

OUTPUTS = [
    "gear_force_x",
    "gear_force_z",
    "gear_torque",
    "pinion_force_x",
    "pinion_force_z",
    "mesh_force",
    "mesh_stiffness",
    "dte",
    "pinion_angle",
    "pinion_speed",
]

# Prescribed rotation: gear at 44.4 rad/s (about 100 km/h on 0.625 m wheels), 2000 N.m, 1 s in
# communication steps of 0.1 ms (5 internal steps of 2e-5 s each).
OMEGA, TORQUE, DT, N = 44.4, 2000.0, 1e-4, 10000


@pytest.fixture(scope="module")
def fmu():
    assert FMU.is_file(), f"{FMU} missing: run tools/build-fmus"
    assert LOCOGEAR.is_file(), f"{LOCOGEAR} missing: run tools/build-fmus"
    return str(FMU)


def run_fmu(fmu, crack_depth_m=0.0, **kwargs):
    # Communication points as fmpy computes them (t_n = n dt) and the angle omega t_n at each, so
    # that fmpy's linear interpolation of the signal hits the samples exactly.
    t = np.array([i * DT for i in range(N + 1)])
    signal = np.zeros(N + 1, dtype=[("time", np.float64), ("gear_angle", np.float64)])
    signal["time"] = t
    signal["gear_angle"] = OMEGA * t
    start = {"gear_speed": OMEGA, "motor_torque": TORQUE, "crack.depth": crack_depth_m}
    return simulate_fmu(
        fmu,
        stop_time=N * DT,
        output_interval=DT,
        input=signal,
        start_values=start,
        output=OUTPUTS,
        **kwargs,
    )


def run_native(tmp_path, crack_depth_mm=0.0):
    out = tmp_path / "drive.csv"
    args = [str(LOCOGEAR), "drive", "--duration", "1", "--step", repr(DT)]
    args += ["--gear-speed", repr(OMEGA), "--motor-torque", repr(TORQUE)]
    args += ["--crack-depth", repr(crack_depth_mm), "--out", str(out)]
    subprocess.run(args, check=True, capture_output=True)
    with open(out, newline="") as f:
        rows = list(csv.reader(f))
    header = [h.split(" [")[0] for h in rows[0]]
    data = np.array(rows[1:], dtype=float)
    return {name: data[:, i] for i, name in enumerate(header)}


def test_validate_fmu_finds_no_problem(fmu):
    assert validate_fmu(fmu) == []


@pytest.mark.parametrize("crack_depth_mm", [0.0, 5.0])
def test_fmu_under_fmpy_equals_the_native_run(fmu, tmp_path, crack_depth_mm):
    result = run_fmu(fmu, crack_depth_m=crack_depth_mm * 1e-3)
    native = run_native(tmp_path, crack_depth_mm)
    assert len(result) == N + 1 == len(native["time"])
    assert np.array_equal(result["time"], native["time"])
    for name in OUTPUTS:
        scale = np.max(np.abs(native[name]))
        assert scale > 0.0, name
        err = np.max(np.abs(result[name] - native[name]))
        assert err <= 1e-9 * scale, f"{name}: max difference {err:e} of {scale:e}"
    # Steady rolling transmits the motor torque (docs/model.md section 4): r_b1 F averages to T_m once the
    # start transient has died out; r_b1 = m z1 cos(20 deg) / 2.
    rb1 = 0.5 * 0.010 * 23 * math.cos(math.radians(20.0))
    late = result["time"] > 0.2
    assert abs(rb1 * np.mean(result["mesh_force"][late]) - TORQUE) < 0.01 * TORQUE


def stiffness_engine(tmp_path, depth_mm):
    """The cracked table and summary of `locogear stiffness` (the FMU's default resolution)."""
    table = tmp_path / f"tvms_{depth_mm}.csv"
    out = subprocess.run(
        [str(LOCOGEAR), "stiffness", "--crack-depth", repr(depth_mm), "--format", "json",
         "--out", str(table)],
        check=True,
        capture_output=True,
        text=True,
    )
    summary = json.loads(out.stdout)
    with open(table, newline="") as f:
        rows = np.array(list(csv.reader(f))[1:], dtype=float)
    return summary, rows[:, 0], rows[:, 2]  # angle, cracked stiffness (column 1 is healthy)


def test_a_crack_set_through_start_values_lowers_the_mesh_stiffness_as_the_engine_predicts(
    fmu, tmp_path
):
    depth_mm = 6.0
    summary, angle, k_table = stiffness_engine(tmp_path, depth_mm)
    result = run_fmu(fmu, crack_depth_m=depth_mm * 1e-3)
    k = result["mesh_stiffness"]
    # The FMU reports the engine's table at its pinion angle: interpolate the printed table
    # (periodic over one revolution). The CSV prints shortest round-trip numbers (exact); the
    # bound of 2e-6 relative is the one of the former 7-digit CSV, kept.
    theta = np.mod(result["pinion_angle"], 2 * math.pi)
    k_engine = np.interp(
        theta, np.append(angle, 2 * math.pi), np.append(k_table, k_table[0])
    )
    assert np.max(np.abs(k - k_engine) / k_engine) < 2e-6
    # The crack lowers the stiffness below the healthy minimum, down to the engine's cracked
    # minimum (sampled every 1.3 deg of pinion rotation, close to but not below it).
    healthy = run_fmu(fmu)["mesh_stiffness"]
    assert np.min(healthy) >= summary["healthy_min"] * (1 - 1e-12)
    assert summary["cracked_min"] * (1 - 1e-12) <= np.min(k) < summary["healthy_min"]
    assert np.min(k) < summary["cracked_min"] * 1.01
    assert np.mean(k) < np.mean(healthy)


def test_an_out_of_range_crack_raises_and_the_log_names_it(fmu):
    messages = []

    def logger(component, instance_name, status, category, message):
        messages.append(message.decode())

    # Reference pinion at 45 deg: h_c / sin(nu) = 12.7 mm is the deepest admissible crack.
    with pytest.raises(Exception, match="fmi2ExitInitializationMode"):
        simulate_fmu(fmu, stop_time=0.01, start_values={"crack.depth": 0.02}, logger=logger)
    assert any("crack.depth" in m and "0.02" in m and "centre line" in m for m in messages), messages


def test_the_model_description_carries_display_units_and_the_crack_profile_enumeration(fmu):
    from fmpy import read_model_description

    md = read_model_description(fmu)
    by_name = {v.name: v for v in md.modelVariables}
    # SI values shown in the units engineers write (issue 14, item 3).
    assert by_name["crack.depth"].unit == "m"
    assert by_name["crack.depth"].displayUnit == "mm"
    assert by_name["crack.angle"].displayUnit == "deg"
    assert by_name["line_of_centres"].displayUnit == "deg"
    units = {u.name: u for u in md.unitDefinitions}
    mm = {d.name: d for d in units["m"].displayUnits}["mm"]
    assert mm.factor == 1000.0
    # crack.profile is an Enumeration of the type CrackProfile, set with fmi2SetInteger.
    profile = by_name["crack.profile"]
    assert profile.type == "Enumeration"
    assert profile.declaredType.name == "CrackProfile"
    items = {i.name: int(i.value) for i in profile.declaredType.items}
    assert items == {"uniform": 0, "parabolic": 1, "linear": 2}
    # The enumeration value reaches the model: a parabolic crack of the same depth is weaker than
    # a uniform one, so it lowers the mean stiffness less.
    uniform = run_fmu(fmu, crack_depth_m=0.005)
    parabolic = simulate_fmu(
        fmu,
        stop_time=N * DT,
        output_interval=DT,
        input=np.array(
            [(i * DT, OMEGA * i * DT) for i in range(N + 1)],
            dtype=[("time", np.float64), ("gear_angle", np.float64)],
        ),
        # The depth given in its display unit: fmpy converts (5, "mm") to 0.005 m through the
        # DisplayUnit's factor.
        start_values={"gear_speed": OMEGA, "motor_torque": TORQUE, "crack.depth": (5.0, "mm"),
                      "crack.profile": 1},
        output=["mesh_stiffness"],
    )
    assert np.mean(parabolic["mesh_stiffness"]) > np.mean(uniform["mesh_stiffness"])


def test_the_fmpy_example_with_inputs_shows_the_mesh_frequency(fmu):
    example = ROOT / "examples" / "fmpy_gear_transmission.py"
    out = subprocess.run(
        [sys.executable, str(example), fmu], check=True, capture_output=True, text=True
    ).stdout
    values = {}
    for line in out.splitlines():
        # "<what> <number> <unit>"; fmpy's own warnings (inputs not in the signal) are skipped.
        for key in ("mesh frequency", "largest mesh-force line", "mean mesh force"):
            if line.startswith(key + " "):
                values[key] = float(line.split()[-2])
    mesh = values["mesh frequency"]
    # z2 omega / 2 pi for the reference gear (120 teeth) at 44.4 rad/s.
    assert mesh == pytest.approx(120 * OMEGA / (2 * math.pi), abs=0.005)  # printed to 0.01 Hz
    # The largest line of the mesh force is the mesh frequency, within the resolution of the
    # 0.4 s analysed (2.5 Hz): the outputs are not zeros.
    assert abs(values["largest mesh-force line"] - mesh) <= 2.5
    # The mean mesh force carries the torque: r_b1 F = T_m.
    rb1 = 0.5 * 0.010 * 23 * math.cos(math.radians(20.0))
    assert abs(rb1 * values["mean mesh force"] - TORQUE) < 0.01 * TORQUE

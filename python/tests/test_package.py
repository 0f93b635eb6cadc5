"""The Python package against the CLI on the same inputs (issue 16): the mesh stiffness, a
simulate run and the indicators of `locogear analyze` must be the CLI's numbers bit for bit (the
CLI's files print every number in its shortest exact form: responses.csv, indicators.json, the
stiffness JSON summary; the stiffness CSV is compared at its printed precision), and bad input
raises ValueError with the CLI's message naming the field."""

import csv
import json
import pickle
import tomllib

import numpy as np
import pytest

import locogear

STIFFNESS_TOML = """
[crack]
depth_mm = 4.2
angle_deg = 40.0
length_pct = 70.0
profile = "parabolic"
tooth = 3

[table]
points_per_mesh = 64
slices = 20
"""

SCENARIO_TOML = """
duration_s = 0.6
sample_rate_hz = 10000.0
speed_kmh = 90.0

[irregularity]
seed = 7

[crack]
depth_mm = 4.0
"""


def read_responses(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    names = [cell.rsplit(" [", 1)[0] for cell in rows[0]]
    data = np.array([[float(v) for v in row] for row in rows[1:]])
    return {n: data[:, i] for i, n in enumerate(names)}


def sequential_mean(values):
    """`values.iter().sum::<f64>() / n` of TvmsTable::build, in the same order."""
    s = 0.0
    for v in values:
        s += float(v)
    return s / len(values)


def test_mesh_stiffness_equals_cli(cli, tmp_path):
    cfg = tmp_path / "stiffness.toml"
    cfg.write_text(STIFFNESS_TOML)
    r = cli("stiffness", "--config", cfg, "--out", tmp_path / "k.csv", "--format", "json")
    summary = json.loads(r.stdout)
    from_text = locogear.mesh_stiffness(STIFFNESS_TOML)
    from_dict = locogear.mesh_stiffness(tomllib.loads(STIFFNESS_TOML))
    from_kwargs = locogear.mesh_stiffness(
        crack=dict(depth_mm=4.2, angle_deg=40.0, length_pct=70.0, profile="parabolic", tooth=3),
        table=dict(points_per_mesh=64, slices=20))
    for k in (from_dict, from_kwargs):
        for key in ("angle_rad", "healthy_n_m", "cracked_n_m", "pairs_in_contact"):
            assert np.array_equal(k[key], from_text[key]), key
    k = from_text
    assert k["contact_ratio"] == summary["contact_ratio"]
    assert k["cracked_n_m"].min() == summary["cracked_min"]
    assert k["cracked_n_m"].max() == summary["cracked_max"]
    assert k["healthy_n_m"].min() == summary["healthy_min"]
    assert k["healthy_n_m"].max() == summary["healthy_max"]
    assert sequential_mean(k["cracked_n_m"]) == summary["cracked_mean"]
    assert sequential_mean(k["healthy_n_m"]) == summary["healthy_mean"]
    # The crack lowers the stiffness where the cracked tooth is in contact, nowhere else.
    assert summary["cracked_mean"] < summary["healthy_mean"]
    with open(tmp_path / "k.csv") as f:
        rows = list(csv.reader(f))[1:]
    assert len(rows) == len(k["angle_rad"]) == 23 * 64
    # Columns: angle, healthy, cracked, pairs; shortest round-trip numbers, so exactly equal.
    for row, a, h, s, p in zip(rows, k["angle_rad"], k["healthy_n_m"], k["cracked_n_m"], k["pairs_in_contact"]):
        assert float(row[0]) == a
        assert float(row[1]) == h
        assert float(row[2]) == s
        assert int(row[3]) == p


def test_simulate_and_analyze_equal_cli(cli, tmp_path):
    cfg = tmp_path / "scenario.toml"
    cfg.write_text(SCENARIO_TOML)
    cli("simulate", "--config", cfg, "--out", tmp_path / "run")
    ref = read_responses(tmp_path / "run" / "responses.csv")
    t, ch = locogear.simulate(SCENARIO_TOML)
    assert np.array_equal(t, ref["time"])
    assert set(ch) == set(ref) - {"time"} == set(locogear.channel_units())
    for name, samples in ch.items():
        assert np.array_equal(samples, ref[name]), name
    # The same scenario as a dict with keyword overrides.
    t2, ch2 = locogear.simulate({"irregularity": {"seed": 7}}, duration_s=0.6,
                                sample_rate_hz=10000, speed_kmh=90, crack={"depth_mm": 4.0})
    assert np.array_equal(t2, t)
    assert np.array_equal(ch2["motor[1].acc_z"], ch["motor[1].acc_z"])
    # A different seed is a different run (the comparison above could fail).
    _, ch3 = locogear.simulate(SCENARIO_TOML.replace("seed = 7", "seed = 8"))
    assert not np.array_equal(ch3["motor[1].acc_z"], ch["motor[1].acc_z"])

    for channel in ("motor[1].acc_z", "wheelset[1].acc_x"):
        out = tmp_path / channel.replace("[", "").replace("]", "")
        cli("analyze", "--in", tmp_path / "run" / "responses.csv", "--channel", channel,
            "--out", out)
        summary = json.loads((out / "indicators.json").read_text())
        # The CLI's sampling interval: the mean step of the CSV's time column.
        dt = (ref["time"][-1] - ref["time"][0]) / (len(ref["time"]) - 1)
        a = locogear.analyze(ch[channel], ch["drive[1].pinion_angle"], dt)
        assert summary["sample_interval_s"] == dt
        assert a["revolutions"] == summary["revolutions"] > 10
        assert a["points_per_rev"] == summary["points_per_rev"]
        assert a["mean_shaft_hz"] == summary["mean_shaft_hz"]
        assert list(a["indicators"]) == list(summary["indicators"])
        for name, value in summary["indicators"].items():
            assert a["indicators"][name] == value, (channel, name)


def test_bad_input_raises_value_error_with_the_cli_message(cli, tmp_path):
    def cli_error(*args):
        r = cli(*args, check=False)
        assert r.returncode == 2, r.stderr
        return r.stderr.strip()

    with pytest.raises(ValueError) as e:
        locogear.simulate(speed_kmh=500.0)
    assert "speed_kmh" in str(e.value)
    assert cli_error("simulate", "--speed", "500", "--out", tmp_path / "s") == f"error: {e.value}"

    with pytest.raises(ValueError) as e:
        locogear.mesh_stiffness(crack={"depth_mm": 50.0})
    assert "crack.depth_mm" in str(e.value)
    assert cli_error("stiffness", "--crack-depth", "50") == f"error: {e.value}"

    with pytest.raises(ValueError) as e:
        locogear.plan_study(cases=1)
    assert cli_error("study", "--cases", "1", "--out", tmp_path / "st") == f"error: {e.value}"
    with pytest.raises(ValueError) as e:
        locogear.plan_study(scenario="width", max_crack=50.0)
    assert cli_error("study", "--scenario", "width", "--max-crack", "50", "--out",
                     tmp_path / "st") == f"error: {e.value}"

    # Unknown keys: TOML text gives the parser's message, a dict names the dotted key.
    with pytest.raises(ValueError, match="crack.depthmm: unknown field `depthmm`"):
        locogear.simulate(crack={"depthmm": 4.0})
    with pytest.raises(ValueError, match="unknown field `depthmm`"):
        locogear.mesh_stiffness("[crack]\ndepthmm = 4.0\n")
    with pytest.raises(ValueError, match="duration_s: invalid type"):
        locogear.simulate(duration_s="long")
    with pytest.raises(ValueError, match="asa.angle_rad"):
        locogear.analyze(np.zeros(100), np.zeros(99), 1e-4)
    with pytest.raises(ValueError, match="index"):
        locogear.run_case(locogear.plan_study(cases=2, duration=0.5), 2)


def test_study_plan_run_collect_equals_cli(cli, tmp_path):
    # Two replicas with the realistic measurement chain (the CLI's default).
    flags = dict(cases=3, duration=0.6, seed=11, replicas=2)
    cli("study", "--cases", 3, "--duration", 0.6, "--seed", 11, "--replicas", 2,
        "--out", tmp_path / "cli")
    plan = locogear.plan_study(**flags)
    assert [c["index"] for c in plan.cases] == [0, 1, 2] and plan.cases[0]["depth_mm"] == 0.0
    assert plan.replicas == 2
    # Through pickle, as on a cluster: the plan as its TOML settings, results bit for bit.
    plan = pickle.loads(pickle.dumps(plan))
    runs = [(2, 1), (0, 0), (1, 1), (2, 0), (0, 1), (1, 0)]
    results = [pickle.loads(pickle.dumps(locogear.run_case(plan, i, r))) for i, r in runs]
    assert [(x.index, x.replica) for x in results] == runs
    # The replicas differ (their seeds do), so a replica mix-up could not pass unnoticed.
    assert results[1].indicators != results[4].indicators
    study = locogear.collect_study(plan, results, wall_s=1.0)
    study.write(tmp_path / "py")
    for name in ("indicators.csv", "ranking.csv", "detection.csv"):
        assert (tmp_path / "py" / name).read_bytes() == (tmp_path / "cli" / name).read_bytes()
    with pytest.raises(ValueError, match="results"):
        locogear.collect_study(plan, results[:5], wall_s=1.0)
    with pytest.raises(ValueError, match="replica"):
        locogear.run_case(plan, 0, 2)


def test_help_states_the_units():
    doc = locogear.simulate.__doc__
    for unit in ("[km/h]", "[s]", "[Hz]", "[m/s2]", "[N]", "[rad]"):
        assert unit in doc, unit

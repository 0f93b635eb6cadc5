"""fmpy cross-checks of locogear's co-simulation master (issue 5, docs/model.md sections 9 and 10).

Needs target/fmu/{GearTransmission,LocomotiveTrack}.fmu, systems/locomotive.ssp and
target/release/locogear (tools/build-fmus, which tools/test runs first).

- Replay: each FMU run alone under fmpy's simulate_fmu, fed the inputs the master recorded for it
  (`locogear cosim --record-fmu-io`), must reproduce the master's outputs for it. Both masters
  drive the same deterministic FMU code with the same inputs at the same communication points, so
  the only admissible difference is none at all; 1e-9 relative is the issue's bound.
- fmpy as the master: fmpy's simulate_ssp runs the same .ssp; it starts every connection at zero
  and exchanges after all steps (Jacobi with zero-order hold), which is `locogear cosim --algorithm
  jacobi --initial-inputs zero`: the main channels must agree point by point (issue 12: e < 1e-5).
"""

import csv
import json
import shutil
import subprocess
import zipfile
from pathlib import Path

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.ssp.simulation import simulate_ssp
from fmpy.ssp.ssd import Parameter, ParameterSet, read_ssd

ROOT = Path(__file__).resolve().parents[2]
FMU_DIR = ROOT / "target" / "fmu"
SSP = ROOT / "systems" / "locomotive.ssp"
LOCOGEAR = ROOT / "target" / "release" / "locogear"

CRACK_MM = 5.0
MAIN = {
    "LocomotiveTrack": ["wheelset[1].acc_z", "motor[1].acc_z"],
    "drive1": ["mesh_force"],
}


@pytest.fixture(scope="module")
def built():
    for path in (FMU_DIR / "GearTransmission.fmu", FMU_DIR / "LocomotiveTrack.fmu", SSP, LOCOGEAR):
        assert path.is_file(), f"{path} missing: run tools/build-fmus first"


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header = [h.split(" [")[0] for h in rows[0]]
    data = np.array(rows[1:], dtype=float)
    return {name: data[:, i] for i, name in enumerate(header)}


def run_master(out, stop, step, algorithm="jacobi", initial_inputs="exchanged"):
    io = out / "io"
    args = [str(LOCOGEAR), "cosim", "--ssp", str(SSP), "--stop", repr(stop), "--step", repr(step)]
    args += ["--algorithm", algorithm, "--crack-depth", repr(CRACK_MM)]
    args += ["--initial-inputs", initial_inputs]
    args += ["--sample-rate", repr(1.0 / step), "--out", str(out), "--record-fmu-io", str(io)]
    subprocess.run(args, check=True, capture_output=True)
    return io


@pytest.fixture(scope="module")
def replay_run(built, tmp_path_factory):
    # 2000 communication steps of 4e-5 s (two internal steps of 2e-5 s each): 0.08 s.
    step = 4e-5
    io = run_master(tmp_path_factory.mktemp("replay"), 0.08, step)
    return io, step


def replay(io, step, component, fmu_name, first_row=1):
    """Max relative error per output of the fmpy replay against the master, from row `first_row`.

    Row 0 (outputs right after initialisation) is compared separately: the master sets every
    connected input in Initialization Mode, from the outputs the FMUs report there, and fmpy's
    replay applies the inputs at t_0 before fmi2ExitInitializationMode."""
    inputs = read_csv(io / f"{component}.inputs.csv")
    outputs = read_csv(io / f"{component}.outputs.csv")
    start = json.loads((io / f"{component}.start.json").read_text())
    names = [n for n in inputs if n != "time"]
    assert names, f"no recorded inputs for {component}"
    signal = np.zeros(len(inputs["time"]), dtype=[("time", np.float64)] + [(n, np.float64) for n in names])
    for n in ["time"] + names:
        signal[n] = inputs[n]
    out_names = [n for n in outputs if n != "time"]
    # simulate_fmu sets input(t_n) before doStep(t_n, h), like the master's Jacobi order, and its
    # row at t_n holds the outputs after the step ending at t_n (row 0: after initialisation).
    result = simulate_fmu(
        str(FMU_DIR / fmu_name),
        fmi_type="CoSimulation",
        start_time=0.0,
        stop_time=float(inputs["time"][-1]),
        output_interval=step,
        start_values=start,
        input=signal,
        output=out_names,
    )
    assert len(result) == len(outputs["time"]), (len(result), len(outputs["time"]))
    np.testing.assert_allclose(result["time"], outputs["time"], rtol=0, atol=1e-12)
    errors = {}
    for n in out_names:
        a, b = result[n][first_row:], outputs[n][first_row:]
        errors[n] = float(np.max(np.abs(a - b)) / max(np.max(np.abs(b)), 1e-300))
    return errors, start


@pytest.mark.parametrize(
    "component,fmu_name",
    [("drive1", "GearTransmission.fmu"), ("LocomotiveTrack", "LocomotiveTrack.fmu")],
)
def test_fmpy_replay_reproduces_the_master(replay_run, component, fmu_name):
    io, step = replay_run
    errors, start = replay(io, step, component, fmu_name)
    if component == "drive1":
        assert start["crack.depth"] == pytest.approx(CRACK_MM * 1e-3), "drive1 must be the cracked drive"
    worst = max(errors, key=errors.get)
    print(f"{component}: {len(errors)} outputs, worst max relative error {errors[worst]:.3e} ({worst})")
    for name in MAIN[component]:
        assert name in errors, f"{component}.{name} not recorded"
    bad = {n: e for n, e in errors.items() if e > 1e-9}
    assert not bad, f"{component}: outputs differ from the master: {bad}"


def test_fmpy_replay_reproduces_the_master_after_initialisation(replay_run):
    io, step = replay_run
    errors, _ = replay(io, step, "drive1", "GearTransmission.fmu", first_row=0)
    bad = {n: e for n, e in errors.items() if e > 1e-9}
    assert not bad, f"drive1 outputs at t_0 differ from the master: {bad}"


def ssp_with_observed_outputs(tmp, extra):
    """A copy of the .ssp whose components also expose `extra` outputs as (unconnected) connectors:
    fmpy's simulate_ssp records connectors only. Dynamics and connections are unchanged."""
    copy = tmp / "observed.ssp"
    with zipfile.ZipFile(SSP) as src, zipfile.ZipFile(copy, "w", zipfile.ZIP_DEFLATED) as dst:
        for item in src.infolist():
            data = src.read(item.filename)
            if item.filename == "SystemStructure.ssd":
                text = data.decode()
                for component, names in extra.items():
                    head = f'name="{component}"'
                    at = text.index(head)
                    close = text.index("</ssd:Connectors>", at)
                    added = "".join(f'<ssd:Connector name="{n}" kind="output"/>' for n in names)
                    text = text[:close] + added + text[close:]
                data = text.encode()
            dst.writestr(item, data)
    return copy


def parameter_set(path):
    """The .ssd's parameter bindings (fmpy's simulate_ssp ignores them), as `component.variable`:
    the package is self-contained (the track window needs no length from the master), so these
    alone give the system `locogear cosim` runs."""
    ssd = read_ssd(str(path))
    values = {}
    for component in ssd.system.elements:
        for binding in component.parameterBindings:
            for bound in binding.parameterValues:
                for p in bound.parameters:
                    values[component.name + "." + p.name] = (p.type, p.value)
    parameters = ParameterSet(name="all")
    parameters.parameters = [Parameter(name=n, type=t, value=v) for n, (t, v) in values.items()]
    return parameters


def cracked_parameter_set(path):
    """The .ssd's parameter bindings with drive 1's crack of the master runs: the package is
    healthy by default and the master runs with --crack-depth CRACK_MM, so fmpy gets the same
    crack on drive 1."""
    parameters = parameter_set(path)
    parameters.parameters = [p for p in parameters.parameters if p.name != "drive1.crack.depth"]
    parameters.parameters.append(Parameter(name="drive1.crack.depth", type="Real", value=CRACK_MM * 1e-3))
    return parameters


def test_fmpy_simulate_ssp_agrees_with_the_jacobi_master(built, tmp_path):
    # The packaged .ssp run by fmpy's simulate_ssp with only its own parameter bindings (and drive
    # 1's crack of the master run) against `locogear cosim --algorithm jacobi --initial-inputs
    # zero`, the master's form of simulate_ssp's start (every connection 0 for the first step, no
    # exchange in Initialization Mode): the same system, so point by point the same signals
    # (issue 12: within 1e-5 RMS; both drive the same FMU code, so only rounding may differ).
    stop, step = 0.5, 2e-5
    run_master(tmp_path / "master", stop, step, initial_inputs="zero")
    master = read_csv(tmp_path / "master" / "responses.csv")
    observed = ssp_with_observed_outputs(tmp_path, MAIN)
    parameters = cracked_parameter_set(observed)
    result = simulate_ssp(
        str(observed), stop_time=stop, step_size=step, parameter_set=parameters
    )
    # fmpy labels a row with the step's start time; its values are those after the step.
    t_fmpy = result["time"] + step
    channels = {
        "wheelset[1].acc_z": "LocomotiveTrack.wheelset[1].acc_z",
        "motor[1].acc_z": "LocomotiveTrack.motor[1].acc_z",
        "drive[1].mesh_force": "drive1.mesh_force",
    }
    keys_fmpy = np.round(t_fmpy / step).astype(np.int64)
    keys_master = np.round(master["time"] / step).astype(np.int64)
    common, i_fmpy, i_master = np.intersect1d(keys_fmpy, keys_master, return_indices=True)
    assert len(common) > 0.9 * stop / step, "the two runs share too few samples"
    for name, path in channels.items():
        assert np.all(np.isfinite(result[path])), f"{path} not finite under fmpy"
        a = result[path][i_fmpy]
        b = master[name][i_master]
        rms_a, rms_b = np.sqrt(np.mean(a**2)), np.sqrt(np.mean(b**2))
        rel = abs(rms_a - rms_b) / rms_b
        e = np.sqrt(np.mean((a - b) ** 2)) / rms_b
        print(f"{name}: RMS fmpy {rms_a:.6g}, locogear {rms_b:.6g}, RMS difference {rel:.3e}, e {e:.3e}")
        assert e < 1e-5, f"{name}: fmpy simulate_ssp and locogear differ point by point by e = {e:.3e}"


def fmpy_jacobi_with_initial_exchange(ssp, stop, step, parameters):
    """fmpy's simulate_ssp loop (FMU2Slave, per-connector setReal/getReal, every component steps,
    then the connections are copied: Jacobi with zero-order hold), with one difference: the
    connections are exchanged in Initialization Mode, in dependency order (LocomotiveTrack's
    outputs to the drives, then the drives' outputs to LocomotiveTrack), from the outputs both
    FMUs report there (issue 11)."""
    import fmpy.ssp.simulation as S
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave
    from fmpy.ssp.ssd import find_components, find_connectors, get_connections

    ssd = read_ssd(str(ssp))
    S.add_path(ssd.system)
    components = find_components(ssd.system)
    connectors = find_connectors(ssd.system)
    connections = get_connections(ssd.system)
    unzipped = extract(str(ssp))
    for c in connectors:
        c.value = 0.0
    for comp in components:
        path = Path(unzipped) / comp.source
        comp.unzipdir = extract(str(path))
        md = read_model_description(str(path), validate=False)
        comp.variables = {v.name: v for v in md.modelVariables}
        comp.fmu = FMU2Slave(guid=md.guid, unzipDirectory=comp.unzipdir,
                             modelIdentifier=md.coSimulation.modelIdentifier, instanceName=comp.name)
        comp.fmu.instantiate()
        comp.fmu.setupExperiment(startTime=0.0)
        S.set_parameters(comp, parameters)
        comp.fmu.enterInitializationMode()

    def exchange(comp):
        for con in comp.connectors:
            if con.kind == "input":
                S.set_value(comp, con.name, con.value)
        for con in comp.connectors:
            if con.kind == "output":
                con.value = S.get_value(comp, con.name)
        for a, b in connections:
            b.value = a.value

    order = sorted(components, key=lambda c: c.name != "LocomotiveTrack")
    for comp in order + order:
        exchange(comp)
    for comp in components:
        comp.fmu.exitInitializationMode()
    rows, time = [], 0.0
    while time < stop - step / 2:
        for comp in components:
            S.do_step(comp, time, step)
        for a, b in connections:
            b.value = a.value
        rows.append([time] + [c.value for c in connectors])
        time += step
    for comp in components:
        S.free_fmu(comp)
    shutil.rmtree(unzipped, ignore_errors=True)
    data = np.array(rows)
    return data[:, 0], {c.path: data[:, 1 + i] for i, c in enumerate(connectors)}


def test_fmpy_jacobi_with_an_initial_exchange_is_the_jacobi_master(built, tmp_path):
    # 50 ms at the internal step (2500 steps): where simulate_ssp differs most (e about 12 % in
    # the first 10 ms), an initial exchange must leave only rounding (issues 12 and 17: 1e-5).
    stop, step = 0.05, 2e-5
    run_master(tmp_path / "master", stop, step)
    master = read_csv(tmp_path / "master" / "responses.csv")
    observed = ssp_with_observed_outputs(tmp_path, MAIN)
    time, values = fmpy_jacobi_with_initial_exchange(
        observed, stop, step, cracked_parameter_set(observed)
    )
    keys_fmpy = np.round((time + step) / step).astype(np.int64)
    keys_master = np.round(master["time"] / step).astype(np.int64)
    common, i_fmpy, i_master = np.intersect1d(keys_fmpy, keys_master, return_indices=True)
    assert len(common) > 0.9 * stop / step, "the two runs share too few samples"
    for name, path in {
        "wheelset[1].acc_z": "LocomotiveTrack.wheelset[1].acc_z",
        "motor[1].acc_z": "LocomotiveTrack.motor[1].acc_z",
        "drive[1].mesh_force": "drive1.mesh_force",
    }.items():
        a, b = values[path][i_fmpy], master[name][i_master]
        e = np.sqrt(np.mean((a - b) ** 2)) / np.sqrt(np.mean(b**2))
        print(f"{name}: e {e:.3e} over the first {stop} s")
        assert e < 1e-5, f"{name}: e = {e:.3e}"

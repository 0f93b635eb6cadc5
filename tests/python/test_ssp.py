"""fmpy's simulate_ssp against `locogear cosim --ssp` on general systems (issue 13 item 1).

- one component: the Oscillator FMU alone (target/fmu/Oscillator.fmu);
- two components: the Oscillator's position feeding the input of the C fixture lag
  (tests/fixtures/c_fmu, compiled here with the system C compiler).

Both masters run Jacobi at the same step (2^-6 s, exact in binary, so that fmpy's accumulated
`time += step` is the same grid as locogear's start + n h) over the same FMU code with the same
parameters (fmpy ignores the SSD's parameter bindings: they are passed as its parameter_set), so
they must agree to rounding; the issue's bound is 1e-9 relative, point by point
(e = rms(a - b) / rms(b) and the largest difference). fmpy starts every connection at 0 and labels
a row with the step's start time (its values are those after the step); the systems start with
the oscillator at position 0 (it moves from its initial velocity), so the two initial exchanges
agree.
"""

import csv
import subprocess
import zipfile
from pathlib import Path

import numpy as np
import pytest
from fmpy.ssp.simulation import simulate_ssp
from fmpy.ssp.ssd import Parameter, ParameterSet, read_ssd

ROOT = Path(__file__).resolve().parents[2]
OSCILLATOR = ROOT / "target" / "fmu" / "Oscillator.fmu"
LOCOGEAR = ROOT / "target" / "release" / "locogear"
FIXTURE = ROOT / "tests" / "fixtures" / "c_fmu"
STEP = 2.0**-6
STOP = 2.0

NAMESPACES = (
    'xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" '
    'xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" '
    'xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues"'
)


@pytest.fixture(scope="module")
def lag_fmu(tmp_path_factory):
    """The C fixture lag as an FMU (as tests/common/mod.rs builds it)."""
    for path in (OSCILLATOR, LOCOGEAR):
        assert path.is_file(), f"{path} missing: run tools/build-fmus first"
    out = tmp_path_factory.mktemp("lag")
    library = out / "first_order.so"
    subprocess.run(
        ["cc", "-shared", "-fPIC", "-O2", "-o", str(library), str(FIXTURE / "first_order.c"), "-lm"],
        check=True,
    )
    fmu = out / "FirstOrder.fmu"
    with zipfile.ZipFile(fmu, "w", zipfile.ZIP_DEFLATED) as z:
        z.write(FIXTURE / "modelDescription.xml", "modelDescription.xml")
        z.write(library, "binaries/linux64/first_order.so")
    return fmu


def parameters(name, values):
    rows = "".join(
        f'<ssv:Parameter name="{n}"><ssv:Real value="{v!r}"/></ssv:Parameter>' for n, v in values.items()
    )
    return (
        "<ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues>"
        f'<ssv:ParameterSet version="1.0" name="{name}"><ssv:Parameters>{rows}</ssv:Parameters>'
        "</ssv:ParameterSet></ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>"
    )


def component(name, source, connectors, values):
    conns = "".join(
        f'<ssd:Connector name="{n}" kind="{k}"><ssc:Real/></ssd:Connector>' for n, k in connectors
    )
    return (
        f'<ssd:Component name="{name}" type="application/x-fmu-sharedlibrary" source="{source}">'
        f"<ssd:Connectors>{conns}</ssd:Connectors>{parameters(name, values)}</ssd:Component>"
    )


def write_ssp(path, components, connections, files):
    links = "".join(
        f'<ssd:Connection startElement="{a}" startConnector="{b}" endElement="{c}" endConnector="{d}"/>'
        for a, b, c, d in connections
    )
    links = f"<ssd:Connections>{links}</ssd:Connections>" if links else ""
    ssd = (
        '<?xml version="1.0" encoding="UTF-8"?>\n'
        f'<ssd:SystemStructureDescription {NAMESPACES} version="1.0" name="general">'
        f'<ssd:System name="root"><ssd:Elements>{"".join(components)}</ssd:Elements>{links}'
        f'</ssd:System><ssd:DefaultExperiment startTime="0.0" stopTime="{STOP!r}"/>'
        "</ssd:SystemStructureDescription>\n"
    )
    with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr("SystemStructure.ssd", ssd)
        for name, source in files.items():
            z.write(source, name)
    return path


def parameter_set(path):
    ssd = read_ssd(str(path))
    parameters = ParameterSet(name="all")
    for component in ssd.system.elements:
        for binding in component.parameterBindings:
            for bound in binding.parameterValues:
                for p in bound.parameters:
                    parameters.parameters.append(
                        Parameter(name=component.name + "." + p.name, type=p.type, value=p.value)
                    )
    return parameters


def locogear_run(path, out, names):
    args = [str(LOCOGEAR), "cosim", "--ssp", str(path), "--algorithm", "jacobi"]
    args += ["--step", repr(STEP), "--out", str(out), "--record", *names]
    subprocess.run(args, check=True, capture_output=True)
    with open(out / "responses.csv", newline="") as f:
        rows = list(csv.reader(f))
    header = [h.split(" [")[0] for h in rows[0]]
    data = np.array(rows[1:], dtype=float)
    return {name: data[:, i] for i, name in enumerate(header)}


def compare(path, tmp_path, names):
    ours = locogear_run(path, tmp_path / "out", names)
    theirs = simulate_ssp(str(path), stop_time=STOP, step_size=STEP, parameter_set=parameter_set(path))
    steps = round(STOP / STEP)
    assert len(theirs) == steps and len(ours["time"]) == steps + 1
    # fmpy's row n (labelled t_n) holds the values after the step, locogear's row n + 1.
    assert np.allclose(theirs["time"] + STEP, ours["time"][1:], rtol=0, atol=1e-12)
    for name in names:
        a, b = np.asarray(theirs[name], dtype=float), ours[name][1:]
        e = np.sqrt(np.mean((a - b) ** 2)) / np.sqrt(np.mean(b**2))
        worst = np.max(np.abs(a - b)) / np.max(np.abs(b))
        print(f"{name}: e = {e:.3e}, max |fmpy - locogear| / max |locogear| = {worst:.3e}")
        assert np.max(np.abs(b)) > 1e-3, f"{name} must not be trivial"
        assert e <= 1e-9 and worst <= 1e-9, f"{name}: e = {e:.3e}, worst {worst:.3e}"


def oscillator(name):
    return component(
        name,
        "resources/Oscillator.fmu",
        [("body.position", "output"), ("body.velocity", "output")],
        {"initial.velocity": 0.5, "damper.damping": 0.4, "spring.stiffness": 40.0},
    )


def test_one_oscillator_agrees_with_fmpy(lag_fmu, tmp_path):
    path = write_ssp(
        tmp_path / "one.ssp", [oscillator("osc")], [], {"resources/Oscillator.fmu": OSCILLATOR}
    )
    compare(path, tmp_path, ["osc.body.position", "osc.body.velocity"])


def test_oscillator_feeding_the_lag_agrees_with_fmpy(lag_fmu, tmp_path):
    lag = component(
        "lag", "resources/FirstOrder.fmu", [("u", "input"), ("y", "output")], {"T": 0.1, "k": 2.0}
    )
    path = write_ssp(
        tmp_path / "two.ssp",
        [oscillator("osc"), lag],
        [("osc", "body.position", "lag", "u")],
        {"resources/Oscillator.fmu": OSCILLATOR, "resources/FirstOrder.fmu": lag_fmu},
    )
    compare(path, tmp_path, ["osc.body.position", "lag.y"])


# The 9-component system (issue 13 item 4): LocomotiveTrack + 4 TractionMotor + 4 GearTransmission
# as tools/build-fmus packages it. fmpy's simulate_ssp starts every connector at 0, exchanges
# nothing in Initialization Mode and feeds those zeros to the first step: locogear's
# `--initial-inputs zero` start convention (docs/cosimulation.md, "Start conventions"), compared
# here at the same algorithm (Jacobi) and step; the bound is 1e-5 relative, point by point.
MOTORS_SSP = ROOT / "systems" / "locomotive-motors.ssp"
MOTORS_STEP = 2e-5
MOTORS_STOP = 0.04
# Outputs that are not connectors (fmpy records connectors only), exposed by a copy of the package.
OBSERVED = {
    "LocomotiveTrack": ["wheelset[1].acc_z", "motor[1].acc_x", "motor[1].acc_z"],
    "drive1": ["mesh_force"],
}
MOTORS_COMPARED = [
    "LocomotiveTrack.wheelset[1].acc_z",
    "LocomotiveTrack.motor[1].acc_x",
    "LocomotiveTrack.motor[1].acc_z",
    "drive1.mesh_force",
    "drive1.pinion_force_z",
    "drive1.pinion_speed",
    "motor1.airgap_torque",
    "motor1.stator_frequency",
    "motor3.airgap_torque",
]


def with_observed_outputs(source, target, extra):
    """A copy of the package whose components also expose `extra` outputs as (unconnected)
    connectors; dynamics, connections and bindings are unchanged."""
    with zipfile.ZipFile(source) as src, zipfile.ZipFile(target, "w", zipfile.ZIP_DEFLATED) as dst:
        for item in src.infolist():
            data = src.read(item.filename)
            if item.filename == "SystemStructure.ssd":
                text = data.decode()
                for component, names in extra.items():
                    at = text.index(f'<ssd:Component name="{component}"')
                    close = text.index("</ssd:Connectors>", at)
                    added = "".join(f'<ssd:Connector name="{n}" kind="output"/>' for n in names)
                    text = text[:close] + added + text[close:]
                data = text.encode()
            dst.writestr(item, data)
    return target


def test_motors_system_agrees_with_fmpy_under_the_zero_start(tmp_path):
    for path in (MOTORS_SSP, LOCOGEAR):
        assert path.is_file(), f"{path} missing: run tools/build-fmus first"
    observed = with_observed_outputs(MOTORS_SSP, tmp_path / "observed.ssp", OBSERVED)
    out = tmp_path / "out"
    args = [str(LOCOGEAR), "cosim", "--ssp", str(observed), "--algorithm", "jacobi"]
    args += ["--initial-inputs", "zero", "--step", repr(MOTORS_STEP), "--stop", repr(MOTORS_STOP)]
    args += ["--out", str(out), "--record", *MOTORS_COMPARED]
    subprocess.run(args, check=True, capture_output=True)
    with open(out / "responses.csv", newline="") as f:
        rows = list(csv.reader(f))
    header = [h.split(" [")[0] for h in rows[0]]
    data = np.array(rows[1:], dtype=float)
    ours = {name: data[:, i] for i, name in enumerate(header)}
    theirs = simulate_ssp(
        str(observed),
        stop_time=MOTORS_STOP,
        step_size=MOTORS_STEP,
        parameter_set=parameter_set(observed),
    )
    # fmpy's row labelled t_n holds the values after the step from t_n: locogear's row at t_n + h.
    # Its time is accumulated (time += step), so rows are matched by their step index.
    keys_fmpy = np.round(theirs["time"] / MOTORS_STEP).astype(np.int64) + 1
    keys_ours = np.round(ours["time"] / MOTORS_STEP).astype(np.int64)
    common, i_fmpy, i_ours = np.intersect1d(keys_fmpy, keys_ours, return_indices=True)
    assert len(common) >= round(MOTORS_STOP / MOTORS_STEP) - 1, len(common)
    for name in MOTORS_COMPARED:
        a = np.asarray(theirs[name], dtype=float)[i_fmpy]
        b = ours[name][i_ours]
        e = np.sqrt(np.mean((a - b) ** 2)) / np.sqrt(np.mean(b**2))
        print(f"{name}: e = {e:.3e} over {len(common)} points")
        assert np.sqrt(np.mean(b**2)) > 0, f"{name} is trivial"
        assert e <= 1e-5, f"{name}: e = {e:.3e}"


def test_motors_system_zero_start_is_not_the_exchanged_one(tmp_path):
    """The comparison above is meaningful only if the start convention matters here: with the
    default (exchanged) start the first steps differ from fmpy's."""
    assert MOTORS_SSP.is_file(), f"{MOTORS_SSP} missing: run tools/build-fmus first"
    runs = {}
    for convention in ("zero", "exchanged"):
        out = tmp_path / convention
        args = [str(LOCOGEAR), "cosim", "--ssp", str(MOTORS_SSP), "--algorithm", "jacobi"]
        args += ["--initial-inputs", convention, "--step", repr(MOTORS_STEP), "--stop", "0.001"]
        args += ["--out", str(out), "--record", "drive1.mesh_force"]
        subprocess.run(args, check=True, capture_output=True)
        with open(out / "responses.csv", newline="") as f:
            rows = list(csv.reader(f))
        runs[convention] = np.array(rows[1:], dtype=float)[:, 1]
    zero, exchanged = runs["zero"], runs["exchanged"]
    # After the first step: the zero start fed the drive zero kinematics and torque.
    assert abs(zero[1] - exchanged[1]) > 1e-3 * abs(exchanged[1]), (zero[1], exchanged[1])

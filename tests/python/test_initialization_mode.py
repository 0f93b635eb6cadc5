"""Outputs in Initialization Mode under fmpy's low-level FMU2Slave (issue 11 item 1).

Needs target/fmu/{GearTransmission,LocomotiveTrack}.fmu (tools/build-fmus).

FMI 2.0 lets a master read the outputs between fmi2EnterInitializationMode and
fmi2ExitInitializationMode, and masters such as libcosim do. Both locogear FMUs report there the
outputs computed from the parameters and the inputs set so far: the static equilibrium the model
starts from. Every output read there must equal the same output read right after
fmi2ExitInitializationMode (1e-12 relative; in fact the numbers are identical), and the main ones
must not be the zeros of an unbuilt model.
"""

import shutil
from pathlib import Path

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

ROOT = Path(__file__).resolve().parents[2]
FMU_DIR = ROOT / "target" / "fmu"

# GearTransmission: a drive with torque, rolling at 44.4 rad/s (100 km/h on 0.625 m wheels), the
# two centres a little apart and moving differently.
GT_INPUTS = {
    "motor_torque": 2000.0,
    "gear_angle": 0.3,
    "gear_speed": 44.4,
    "gear_center_x": 1e-3,
    "gear_center_z": -2e-4,
    "gear_center_vx": 27.78,
    "gear_center_vz": 0.01,
    "pinion_center_x": 1.1e-3,
    "pinion_center_z": -3e-4,
    "pinion_center_vx": 27.781,
    "pinion_center_vz": -0.02,
}
# LocomotiveTrack: mesh loads of the size the drives give, different per drive.
LT_INPUTS = {
    f"drive[{k}].{name}": value * (1.0 + 0.1 * (k - 1))
    for k in range(1, 5)
    for name, value in [
        ("gear_force_x", 9000.0),
        ("gear_force_z", -3000.0),
        ("gear_torque", 5000.0),
        ("pinion_force_x", -9000.0),
        ("pinion_force_z", 3000.0),
    ]
}
# Parameters set before Initialization Mode (a small TVMS table keeps the test fast).
GT_START = {"table.points_per_mesh": 64, "table.slices": 4, "crack.depth": 0.005}


class Slave:
    def __init__(self, name):
        path = FMU_DIR / f"{name}.fmu"
        assert path.is_file(), f"{path} missing: run tools/build-fmus"
        self.md = read_model_description(str(path))
        self.dir = extract(str(path))
        self.vars = {v.name: v for v in self.md.modelVariables}
        self.fmu = FMU2Slave(
            guid=self.md.guid,
            unzipDirectory=self.dir,
            modelIdentifier=self.md.coSimulation.modelIdentifier,
            instanceName=name,
        )
        self.fmu.instantiate()
        self.fmu.setupExperiment(startTime=0.0)
        self.outputs = [v for v in self.md.modelVariables if v.causality == "output"]

    def set(self, values):
        for name, x in values.items():
            v = self.vars[name]
            if v.type == "Integer":
                self.fmu.setInteger([v.valueReference], [int(x)])
            else:
                self.fmu.setReal([v.valueReference], [float(x)])

    def read_outputs(self):
        return np.array(self.fmu.getReal([v.valueReference for v in self.outputs]))

    def value(self, values, name):
        return values[[v.name for v in self.outputs].index(name)]

    def close(self):
        self.fmu.terminate()
        self.fmu.freeInstance()
        shutil.rmtree(self.dir, ignore_errors=True)


CASES = [
    ("GearTransmission", GT_START, GT_INPUTS, ("mesh_force", 1e3)),
    ("GearTransmission", GT_START, {}, None),
    ("LocomotiveTrack", {}, LT_INPUTS, ("vehicle.speed", 27.0)),
    ("LocomotiveTrack", {}, {}, ("vehicle.speed", 27.0)),
]


@pytest.mark.parametrize("model,start,inputs,main", CASES, ids=["gt", "gt-no-inputs", "lt", "lt-no-inputs"])
def test_every_output_in_initialization_mode_is_the_one_after_it(model, start, inputs, main):
    s = Slave(model)
    try:
        s.set(start)
        s.fmu.enterInitializationMode()
        s.set(inputs)
        during = s.read_outputs()
        s.fmu.exitInitializationMode()
        after = s.read_outputs()
        assert np.all(np.isfinite(during))
        bad = [
            (v.name, a, b)
            for v, a, b in zip(s.outputs, during, after)
            if abs(a - b) > 1e-12 * max(abs(b), 1e-300)
        ]
        assert not bad, f"{model}: outputs in Initialization Mode differ from those after it: {bad[:5]}"
        if main is not None:
            name, floor = main
            # Before issue 11 these read 0 in Initialization Mode (mesh_force 20427 N and
            # vehicle.speed 27.78 m/s after it).
            assert s.value(during, name) > floor, (name, s.value(during, name))
    finally:
        s.close()


def test_a_parameter_set_after_an_initialization_mode_read_is_used():
    s = Slave("GearTransmission")
    try:
        s.set(GT_START)
        s.fmu.enterInitializationMode()
        s.set(GT_INPUTS)
        first = s.read_outputs()
        s.set({"crack.depth": 0.008})
        second = s.read_outputs()
        s.fmu.exitInitializationMode()
        after = s.read_outputs()
        np.testing.assert_array_equal(second, after)
        # The deeper crack lowers the mean mesh stiffness, so the pinion seats at another angle
        # (static deflection T / (r_b1 k_mean)).
        assert s.value(second, "pinion_angle") != s.value(first, "pinion_angle")
    finally:
        s.close()

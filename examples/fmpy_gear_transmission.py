"""GearTransmission.fmu under fmpy with inputs: the mesh shows in its outputs.

The gear (wheelset) turns at a prescribed speed (the `gear_angle` input follows omega t, the
`gear_speed` input is omega), the motor drives with a constant torque, and the pinion has a 5 mm
root crack. The mesh force then carries the mesh frequency z2 omega / (2 pi) (848 Hz at
44.4 rad/s, about 100 km/h on wheels of 0.625 m rolling radius) and the crack's once-per-pinion-
revolution impacts. Without inputs (every input at its start value 0) the drive stays at rest and
every output is 0.

    python examples/fmpy_gear_transmission.py [path/to/GearTransmission.fmu]

prints the mesh frequency, the largest line of the mesh-force spectrum and the mean mesh force.
"""

import math
import sys
from pathlib import Path

import numpy as np
from fmpy import simulate_fmu

GEAR_TEETH = 120  # z2 of the reference gear (docs/model.md section 3)
OMEGA = 44.4  # gear speed [rad/s]
TORQUE = 2000.0  # motor torque [N.m]
DT = 1e-4  # communication step and output interval [s]: 10 kHz resolves the 848 Hz mesh
STOP = 0.5  # [s]


def run(fmu):
    t = np.arange(0.0, STOP + DT / 2, DT)
    signal = np.array(list(zip(t, OMEGA * t)), dtype=[("time", float), ("gear_angle", float)])
    return simulate_fmu(
        str(fmu),
        stop_time=STOP,
        step_size=DT,
        output_interval=DT,
        input=signal,
        start_values={"gear_speed": OMEGA, "motor_torque": TORQUE, "crack.depth": 0.005},
        output=["mesh_force", "mesh_stiffness", "pinion_speed"],
    )


def mesh_line(result):
    """Mesh frequency [Hz], the largest spectral line of the mesh force [Hz] after the first
    0.1 s, and the mean mesh force [N]."""
    late = result["time"] >= 0.1
    force = result["mesh_force"][late]
    x = (force - force.mean()) * np.hanning(len(force))
    spectrum = np.abs(np.fft.rfft(x))
    freqs = np.fft.rfftfreq(len(x), DT)
    peak = float(freqs[1:][np.argmax(spectrum[1:])])
    return GEAR_TEETH * OMEGA / (2 * math.pi), peak, float(force.mean())


def main():
    fmu = Path(sys.argv[1]) if len(sys.argv) > 1 else Path("target/fmu/GearTransmission.fmu")
    mesh_hz, peak_hz, mean_force = mesh_line(run(fmu))
    print(f"mesh frequency {mesh_hz:.2f} Hz")
    print(f"largest mesh-force line {peak_hz:.2f} Hz")
    print(f"mean mesh force {mean_force:.1f} N")


if __name__ == "__main__":
    main()

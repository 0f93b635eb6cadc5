"""The packaged FMUs as a third-party tool receives them (target/fmu/*.fmu, tools/build-fmus).

- Portable, small binaries: every binaries/linux64/*.so needs no GLIBC symbol version above 2.17
  (the manylinux2014 floor: RHEL/CentOS 7 and everything newer) and is under 3 MB. The ELF
  version-needs table (.gnu.version_r) is read here directly, so no binutils are needed.
- The archive layout of FMI 2.0 ("FMU Distribution"): model.png at the root, the licence in
  documentation/licenses/ with license.txt as entry point.
- The layer's guards under fmpy's low-level FMU2Slave (independent of locogear's own importer):
  NaN on an input refused with fmi2Error and a log line naming it, a state restored afterwards
  runs on unchanged, and fmi2DoStep(0, 1e9) refused at once.
"""

import math
import os
import re
import shutil
import struct
import subprocess
import zipfile
from ctypes import byref
from pathlib import Path

import pytest
from fmpy import extract, read_model_description
from fmpy.validation import validate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import (
    FMU2Slave,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
)
from fmpy.logging import addLoggerProxy
from fmpy import calloc, free

ROOT = Path(__file__).resolve().parents[2]
FMU_DIR = ROOT / "target" / "fmu"
LOCOGEAR = ROOT / "target" / "release" / "locogear"


def fmu_list():
    """The model identifiers of `locogear fmu list` (the one FMU list, locogear::fmus::all())."""
    assert LOCOGEAR.is_file(), f"{LOCOGEAR} missing: run tools/build-fmus"
    listing = subprocess.run(
        [str(LOCOGEAR), "fmu", "list"], check=True, capture_output=True, text=True
    ).stdout
    return [line.split()[0] for line in listing.splitlines() if line.strip()]


MODELS = fmu_list()
# manylinux2014 (PEP 599): glibc 2.17.
MAX_GLIBC = (2, 17)
MAX_BYTES = 3 * 1024 * 1024


def fmu_path(model):
    path = FMU_DIR / f"{model}.fmu"
    assert path.is_file(), f"{path} missing: run tools/build-fmus"
    return path


def glibc_versions(elf: bytes):
    """The GLIBC_x.y[.z] versions an ELF64 little-endian shared library needs (.gnu.version_r)."""
    assert elf[:4] == b"\x7fELF" and elf[4] == 2 and elf[5] == 1, "ELF64 little-endian"
    (shoff,) = struct.unpack_from("<Q", elf, 0x28)
    shentsize, shnum = struct.unpack_from("<HH", elf, 0x3A)
    sections = [
        struct.unpack_from("<IIQQQQIIQQ", elf, shoff + i * shentsize) for i in range(shnum)
    ]
    SHT_GNU_VERNEED = 0x6FFFFFFE
    versions = set()
    found = False
    for _name, kind, _flags, _addr, offset, _size, link, info, _align, _entsize in sections:
        if kind != SHT_GNU_VERNEED:
            continue
        found = True
        strtab = sections[link][4]

        def string(at):
            end = elf.index(b"\0", strtab + at)
            return elf[strtab + at : end].decode()

        entry = offset
        for _ in range(info):  # sh_info: number of Verneed entries
            _ver, cnt, _file, aux, nxt = struct.unpack_from("<HHIII", elf, entry)
            a = entry + aux
            for _ in range(cnt):
                _hash, _flags2, _other, name, anext = struct.unpack_from("<IHHII", elf, a)
                versions.add(string(name))
                a += anext
            entry += nxt
    assert found, "no .gnu.version_r section: not a dynamically linked glibc binary?"
    return sorted(
        tuple(int(p) for p in v[len("GLIBC_") :].split("."))
        for v in versions
        if v.startswith("GLIBC_") and v[len("GLIBC_") :].replace(".", "").isdigit()
    )


@pytest.mark.parametrize("model", MODELS)
def test_binary_needs_at_most_glibc_2_17_and_is_under_3_mb(model):
    with zipfile.ZipFile(fmu_path(model)) as z:
        lib = z.read(f"binaries/linux64/{model}.so")
    assert len(lib) < MAX_BYTES, f"{model}.so is {len(lib)} bytes"
    versions = glibc_versions(lib)
    assert versions, "needs some GLIBC version (glibc-linked)"
    assert max(versions) <= MAX_GLIBC, f"{model}.so needs GLIBC_{max(versions)}"


def test_the_elf_reader_sees_the_newer_glibc_of_a_native_build():
    # The reader must be able to fail: the native build of LocomotiveTrack (target/release, the
    # library of the C tests) links against this machine's glibc, where hypot has been
    # GLIBC_2.35 since glibc 2.35. objdump, where present, must list the same versions.
    lib = ROOT / "target" / "release" / "liblocomotive_track_fmu.so"
    assert lib.is_file(), f"{lib} missing: run cargo build --release --workspace"
    versions = glibc_versions(lib.read_bytes())
    host = tuple(int(p) for p in os.confstr("CS_GNU_LIBC_VERSION").split()[1].split("."))
    if host >= (2, 35):
        assert max(versions) >= (2, 35), versions
    else:
        assert max(versions) <= host, versions
    if shutil.which("objdump"):
        dump = subprocess.run(
            ["objdump", "-T", str(lib)], check=True, capture_output=True, text=True
        ).stdout
        listed = {
            tuple(int(p) for p in m.split("."))
            for m in re.findall(r"\(GLIBC_([0-9.]+)\)", dump)
        }
        assert listed == set(versions), (listed, versions)


@pytest.mark.parametrize("model", MODELS)
def test_archive_has_the_icon_at_the_root_and_the_licence_under_documentation(model):
    with zipfile.ZipFile(fmu_path(model)) as z:
        names = z.namelist()
        png = z.read("model.png")
        licence = z.read("documentation/licenses/license.txt").decode()
    assert "model.png" in names
    # PNG signature, then the IHDR chunk: width, height.
    assert png[:8] == b"\x89PNG\r\n\x1a\n"
    width, height = struct.unpack(">II", png[16:24])
    assert (width, height) == (128, 128)
    assert "MIT License" in licence and licence == (ROOT / "LICENSE").read_text()


class Slave:
    """An FMU2Slave whose log lines are kept."""

    def __init__(self, model):
        path = fmu_path(model)
        self.md = read_model_description(str(path))
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.messages = []

        def log(_env, _name, status, _category, message):
            self.messages.append((status, message.decode()))

        self.callbacks = fmi2CallbackFunctions()
        self.callbacks.logger = fmi2CallbackLoggerTYPE(log)
        self.callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        self.callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        addLoggerProxy(byref(self.callbacks))
        self.fmu = FMU2Slave(
            guid=self.md.guid,
            unzipDirectory=extract(str(path)),
            modelIdentifier=self.md.coSimulation.modelIdentifier,
            instanceName=model,
        )
        self.fmu.instantiate(callbacks=self.callbacks)

    def start(self, **reals):
        self.fmu.setupExperiment(startTime=0.0)
        for name, x in reals.items():
            self.set(name, x)
        self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()

    def set(self, name, x):
        self.fmu.setReal([self.vr[name]], [x])

    def get(self, names):
        return self.fmu.getReal([self.vr[n] for n in names])

    def errors(self):
        return [m for s, m in self.messages if s == 3]

    def close(self):
        self.fmu.freeInstance()


def outputs(slave):
    return [v.name for v in slave.md.modelVariables if v.causality == "output"]


@pytest.mark.parametrize(
    "model,input_name,start",
    [
        (
            "GearTransmission",
            "gear_center_vx",
            {"gear_speed": 44.4, "motor_torque": 2000.0},
        ),
        ("LocomotiveTrack", "drive[1].gear_force_x", {}),
        ("TractionMotor", "torque_demand", {"torque_demand": 2070.0, "rotor_speed": 231.88}),
    ],
)
def test_nan_input_is_refused_and_a_restored_state_runs_on_unchanged(model, input_name, start):
    def begin():
        s = Slave(model)
        s.start(**start)
        return s

    h = 1e-3
    reference = begin()
    for k in range(5):
        reference.fmu.doStep(k * h, h)
    expected = reference.get(outputs(reference))
    reference.close()

    s = begin()
    for k in range(2):
        s.fmu.doStep(k * h, h)
    state = s.fmu.getFMUstate()
    before = s.get([input_name])
    with pytest.raises(FMICallException, match="fmi2SetReal"):
        s.set(input_name, float("nan"))
    errors = s.errors()
    assert len(errors) == 1 and input_name in errors[0] and "NaN" in errors[0], errors
    assert s.get([input_name]) == before, "nothing was written"
    # fmi2Error moved the instance to the error state: a step is refused until the state is
    # restored (FMI 2.0 section 2.1.3).
    with pytest.raises(FMICallException, match="fmi2DoStep"):
        s.fmu.doStep(2 * h, h)
    s.fmu.setFMUstate(state)
    s.set(input_name, before[0])
    for k in range(2, 5):
        s.fmu.doStep(k * h, h)
    assert s.get(outputs(s)) == expected
    s.fmu.freeFMUstate(state)
    s.close()


@pytest.mark.parametrize("model", MODELS)
def test_a_step_of_1e9_s_is_refused_at_once_naming_the_limit(model):
    s = Slave(model)
    start = {"gear_speed": 44.4} if model == "GearTransmission" else {}
    s.start(**start)
    assert s.get(["max_communication_step"]) == [1.0]
    with pytest.raises(FMICallException, match="fmi2DoStep"):
        s.fmu.doStep(0.0, 1e9)
    errors = s.errors()
    assert len(errors) == 1 and "max_communication_step = 1 s" in errors[0], errors
    s.close()


def test_traction_motor_validates_and_its_lag_matches_the_closed_form_under_fmpy():
    # fmpy's validator finds nothing; under fmpy's FMU2Slave the torque lag follows
    # T(t) = T_d + (T0 - T_d) exp(-t / tau) (docs/model.md section 13; tau = 5 ms by default),
    # the first step seating the lag at T0 (the start rule).
    path = fmu_path("TractionMotor")
    assert validate_fmu(str(path)) == []
    s = Slave("TractionMotor")
    t0, td, tau, h = 1000.0, 5000.0, 5e-3, 1e-4
    s.start(
        **{
            "inverter.ripple_6": 0.0,
            "inverter.ripple_12": 0.0,
            "torque_demand": t0,
            "rotor_speed": 200.0,
        }
    )
    s.fmu.doStep(0.0, h)
    assert s.get(["airgap_torque"]) == [t0]
    s.set("torque_demand", td)
    worst = 0.0
    for k in range(1, 100):
        s.fmu.doStep(k * h, h)
        exact = td + (t0 - td) * math.exp(-k * h / tau)
        worst = max(worst, abs(s.get(["airgap_torque"])[0] - exact))
    assert worst < 1e-9 * td, worst
    s.close()

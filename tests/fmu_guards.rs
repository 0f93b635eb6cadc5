//! The export layer's guards (src/fmi/limits.rs) on the real FMU models, through the in-process
//! harness (the very calls the C exports forward to): a non-finite Real input or parameter is
//! refused at fmi2SetReal naming it and nothing of the call is written; a step never reports
//! fmi2OK with a non-finite output; a communication step longer than `max_communication_step`
//! is refused at once. Refusals are fmi2Error, so the instance is in the error state (FMI 2.0
//! section 2.1.3) until fmi2SetFMUstate or fmi2Reset; from there it continues bit for bit as if
//! the bad call had not happened.

use locogear::fmi::ffi::*;
use locogear::fmi::limits::{MAX_STEP_NAME, MAX_STEP_VR};
use locogear::fmi::variables::resolve;
use locogear::fmi::{
    Causality, FmuModel, ModelError, ModelInfo, ModelLog, Phase, VarType, Variable,
};
use locogear::fmi_testing::harness::Harness;
use locogear::fmus::gear_transmission::{self as gt, GearTransmission};
use locogear::fmus::locomotive_track::LocomotiveTrack;
use locogear::fmus::oscillator::Oscillator;
use serde::{Deserialize, Serialize};

/// Value reference of GearTransmission's input `gear_center_vx` (follows x, z: see
/// locogear::fmus::gear_transmission::VR_GEAR_CENTER_X).
const GT_GEAR_CENTER_VX: u32 = gt::VR_GEAR_CENTER_X + 2;
/// Gear speed of the runs (rad/s), as in tests/gear_transmission_fmu.rs.
const OMEGA_G: f64 = 44.4;
/// Communication step (s).
const H: f64 = 1e-3;

fn vr_of<M: FmuModel>(name: &str) -> u32 {
    M::variables()
        .into_iter()
        .find(|v| v.name == name)
        .unwrap_or_else(|| panic!("{} has no variable {name}", M::MODEL_IDENTIFIER))
        .vr
}

fn real_outputs<M: FmuModel>() -> Vec<u32> {
    M::variables()
        .into_iter()
        .filter(|v| v.class.causality == Causality::Output && v.class.var_type == VarType::Real)
        .map(|v| v.vr)
        .collect()
}

/// The error lines of the log.
fn errors<M: FmuModel>(h: &Harness<M>) -> Vec<String> {
    h.log()
        .into_iter()
        .filter(|r| r.status == fmi2Error)
        .map(|r| r.message)
        .collect()
}

/// A GearTransmission with a small table (the guards do not need the defaults' resolution),
/// initialised with a constant rotation and 2 kN.m.
fn gear() -> Harness<GearTransmission> {
    let mut h = Harness::<GearTransmission>::new().expect("instantiate");
    assert_eq!(
        h.set_integer(&[gt::VR_POINTS_PER_MESH, gt::VR_SLICES], &[64, 4]),
        fmi2OK
    );
    gear_inputs(&mut h, 0.0);
    assert_eq!(h.initialize(0.0), fmi2OK, "{:?}", h.log());
    h
}

fn gear_inputs(h: &mut Harness<GearTransmission>, t: f64) {
    let vrs = [gt::VR_MOTOR_TORQUE, gt::VR_GEAR_ANGLE, gt::VR_GEAR_SPEED];
    assert_eq!(h.set_real(&vrs, &[2_000.0, OMEGA_G * t, OMEGA_G]), fmi2OK);
}

/// `n` steps of the gear from its time with the same inputs; the bits of every output after each.
fn gear_steps(h: &mut Harness<GearTransmission>, n: usize) -> Vec<Vec<u64>> {
    let outs = real_outputs::<GearTransmission>();
    (0..n)
        .map(|_| {
            let t = h.time();
            gear_inputs(h, t);
            assert_eq!(h.do_step(t, H), fmi2OK, "{:?}", h.log());
            let (s, v) = h.get_real(&outs);
            assert_eq!(s, fmi2OK);
            assert!(v.iter().all(|x| x.is_finite()), "{v:?}");
            v.iter().map(|x| x.to_bits()).collect()
        })
        .collect()
}

#[test]
fn gear_transmission_refuses_nan_on_gear_center_vx_and_continues_unchanged_after_restore() {
    let mut reference = gear();
    gear_steps(&mut reference, 5);
    let expected = gear_steps(&mut reference, 10);

    let mut h = gear();
    gear_steps(&mut h, 5);
    let (s, saved) = h.get_state();
    assert_eq!(s, fmi2OK);
    let (_, before) = h.get_real(&[gt::VR_MOTOR_TORQUE, GT_GEAR_CENTER_VX]);
    // A valid torque first, then NaN: the call is refused as a whole, the torque is not written.
    let status = h.set_real(
        &[gt::VR_MOTOR_TORQUE, GT_GEAR_CENTER_VX],
        &[9_999.0, f64::NAN],
    );
    assert_eq!(status, fmi2Error);
    let errs = errors(&h);
    assert_eq!(errs.len(), 1, "{errs:?}");
    assert!(
        errs[0].contains("fmi2SetReal")
            && errs[0].contains("gear_center_vx")
            && errs[0].contains("NaN"),
        "{errs:?}"
    );
    // fmi2Error: the error state of FMI 2.0 (getters still answer, nothing else does).
    assert_eq!(h.phase(), Phase::Error);
    let (s, after) = h.get_real(&[gt::VR_MOTOR_TORQUE, GT_GEAR_CENTER_VX]);
    assert_eq!(s, fmi2OK);
    assert_eq!(after, before, "the refused call wrote nothing");
    assert_eq!(h.do_step(h.time(), H), fmi2Error);
    // Back to the saved state, correct value: the trajectory of the run that never saw the NaN.
    assert_eq!(h.set_state(&saved), fmi2OK, "{:?}", h.log());
    assert_eq!(h.phase(), Phase::StepComplete);
    assert_eq!(h.set_real(&[GT_GEAR_CENTER_VX], &[0.0]), fmi2OK);
    assert_eq!(gear_steps(&mut h, 10), expected);
    assert_eq!(h.free_state(saved), fmi2OK);
    // The other centre velocities and +-inf are refused too.
    for (vr, x) in [
        (gt::VR_GEAR_CENTER_X + 3, f64::INFINITY),
        (gt::VR_PINION_CENTER_X + 2, f64::NEG_INFINITY),
        (gt::VR_PINION_CENTER_X + 3, f64::NAN),
    ] {
        let mut g = gear();
        assert_eq!(g.set_real(&[vr], &[x]), fmi2Error, "vr {vr} = {x}");
        assert_eq!(g.reset(), fmi2OK);
    }
}

#[test]
fn non_finite_parameters_are_refused_when_set() {
    let mut h = Harness::<GearTransmission>::new().unwrap();
    assert_eq!(h.set_real(&[gt::VR_CRACK_DEPTH], &[f64::NAN]), fmi2Error);
    assert!(errors(&h)[0].contains("crack"), "{:?}", h.log());
    let mut l = Harness::<LocomotiveTrack>::new().unwrap();
    let speed = locogear::fmus::locomotive_track::VR_SPEED;
    assert_eq!(l.set_real(&[speed], &[f64::INFINITY]), fmi2Error);
    assert!(errors(&l)[0].contains("inf"), "{:?}", l.log());
    // After fmi2Reset the instance starts from the defaults again.
    assert_eq!(l.reset(), fmi2OK);
    assert_eq!(l.set_real(&[speed], &[20.0]), fmi2OK);
}

#[test]
fn locomotive_track_refuses_nan_on_a_drive_input_and_continues_unchanged_after_restore() {
    let input = vr_of::<LocomotiveTrack>("drive[1].gear_force_x");
    let outs = real_outputs::<LocomotiveTrack>();
    let run = |h: &mut Harness<LocomotiveTrack>, n: usize| -> Vec<Vec<u64>> {
        (0..n)
            .map(|_| {
                let t = h.time();
                assert_eq!(h.set_real(&[input], &[1_000.0]), fmi2OK);
                assert_eq!(h.do_step(t, H), fmi2OK, "{:?}", h.log());
                let (s, v) = h.get_real(&outs);
                assert_eq!(s, fmi2OK);
                assert!(v.iter().all(|x| x.is_finite()));
                v.iter().map(|x| x.to_bits()).collect()
            })
            .collect()
    };
    let mut reference = Harness::<LocomotiveTrack>::new().unwrap();
    assert_eq!(reference.initialize(0.0), fmi2OK, "{:?}", reference.log());
    run(&mut reference, 3);
    let expected = run(&mut reference, 5);

    let mut h = Harness::<LocomotiveTrack>::new().unwrap();
    assert_eq!(h.initialize(0.0), fmi2OK);
    run(&mut h, 3);
    let (_, saved) = h.get_state();
    assert_eq!(h.set_real(&[input], &[f64::NAN]), fmi2Error);
    let errs = errors(&h);
    assert!(
        errs.len() == 1 && errs[0].contains("drive[1].gear_force_x"),
        "{errs:?}"
    );
    assert_eq!(h.phase(), Phase::Error);
    assert_eq!(h.set_state(&saved), fmi2OK);
    assert_eq!(run(&mut h, 5), expected);
    assert_eq!(h.free_state(saved), fmi2OK);
}

#[test]
fn a_huge_finite_torque_never_gives_fmi2ok_with_a_non_finite_output() {
    // 1e300 N.m is finite, so fmi2SetReal takes it; the mesh state overflows within a few steps.
    // Whatever the model does, a step that returns fmi2OK has finite outputs.
    let mut h = gear();
    let outs = real_outputs::<GearTransmission>();
    let mut refused = false;
    for _ in 0..50 {
        let t = h.time();
        assert_eq!(h.set_real(&[gt::VR_MOTOR_TORQUE], &[1e300]), fmi2OK);
        match h.do_step(t, H) {
            s if s == fmi2OK => {
                let (_, v) = h.get_real(&outs);
                assert!(v.iter().all(|x| x.is_finite()), "fmi2OK with {v:?}");
            }
            s => {
                assert_eq!(s, fmi2Error);
                assert!(!errors(&h).is_empty());
                refused = true;
                break;
            }
        }
    }
    assert!(refused, "1e300 N.m overflows the model within 50 steps");
}

/// A model whose output is its input times 1e300: finite inputs above 1.8e8 give an infinite
/// output, so it isolates the layer's output check from any check of a real model.
#[derive(Clone, Debug, Default, Serialize, Deserialize)]
struct Amplifier {
    u: f64,
    y: f64,
}

impl FmuModel for Amplifier {
    const MODEL_IDENTIFIER: &'static str = "Amplifier";
    fn info() -> ModelInfo {
        ModelInfo {
            name: "Amplifier",
            description: "y = 1e300 u after each step",
            documentation_html: "",
            version: "0",
            start_time_s: 0.0,
            stop_time_s: 1.0,
            step_size_s: 0.1,
        }
    }
    fn variables() -> Vec<Variable> {
        vec![
            Variable::input("u", 0),
            Variable::output("y", 1).depends_on(&[]),
        ]
    }
    fn new() -> Self {
        Self::default()
    }
    fn get_real(&self, vr: u32) -> Result<f64, ModelError> {
        match vr {
            0 => Ok(self.u),
            1 => Ok(self.y),
            _ => Err(ModelError::UnknownReference { kind: "Real", vr }),
        }
    }
    fn set_real(&mut self, vr: u32, x: f64) -> Result<(), ModelError> {
        match vr {
            0 => self.u = x,
            _ => return Err(ModelError::UnknownReference { kind: "Real", vr }),
        }
        Ok(())
    }
    fn exit_initialization_mode(&mut self, _: &mut dyn ModelLog) -> Result<(), ModelError> {
        Ok(())
    }
    fn do_step(&mut self, _: f64, _: f64, _: &mut dyn ModelLog) -> Result<(), ModelError> {
        self.y = self.u * 1e300;
        Ok(())
    }
}

#[test]
fn the_layer_turns_a_step_with_an_infinite_output_into_fmi2error_naming_it() {
    let mut h = Harness::<Amplifier>::new().unwrap();
    assert_eq!(h.initialize(0.0), fmi2OK);
    assert_eq!(h.set_real(&[0], &[2.0]), fmi2OK);
    assert_eq!(h.do_step(0.0, 0.1), fmi2OK);
    assert_eq!(h.get_real(&[1]).1, vec![2.0 * 1e300]);
    assert_eq!(h.set_real(&[0], &[1e10]), fmi2OK);
    assert_eq!(h.do_step(0.1, 0.1), fmi2Error);
    let errs = errors(&h);
    assert!(
        errs.len() == 1 && errs[0].contains("output y = inf"),
        "{errs:?}"
    );
    assert_eq!(h.phase(), Phase::Error);
}

/// fmi2DoStep(0, 1e9) on `M`: fmi2Error at once, naming the limit; a step at the limit is taken.
fn refuses_a_long_step<M: FmuModel>(setup: impl Fn(&mut Harness<M>)) {
    let mut h = Harness::<M>::new().unwrap();
    setup(&mut h);
    assert_eq!(h.initialize(0.0), fmi2OK, "{:?}", h.log());
    let (s, limit) = h.get_real(&[MAX_STEP_VR]);
    assert_eq!((s, limit[0]), (fmi2OK, M::MAX_COMMUNICATION_STEP_S));
    assert_eq!(h.do_step(0.0, 1e9), fmi2Error);
    let errs = errors(&h);
    assert!(
        errs.len() == 1 && errs[0].contains(MAX_STEP_NAME) && errs[0].contains("1000000000"),
        "{}: {errs:?}",
        M::MODEL_IDENTIFIER
    );
    assert_eq!(h.phase(), Phase::Error);
    assert_eq!(h.time(), 0.0, "nothing was computed");
}

#[test]
fn a_communication_step_of_1e9_s_is_refused_by_every_model() {
    refuses_a_long_step::<Oscillator>(|_| {});
    refuses_a_long_step::<GearTransmission>(|h| {
        assert_eq!(
            h.set_integer(&[gt::VR_POINTS_PER_MESH, gt::VR_SLICES], &[64, 4]),
            fmi2OK
        );
    });
    refuses_a_long_step::<LocomotiveTrack>(|_| {});
}

#[test]
fn max_communication_step_is_a_tunable_parameter_captured_with_the_state() {
    // The Oscillator is cheap: a 5 s step is allowed once the limit is raised between steps.
    let mut h = Harness::<Oscillator>::new().unwrap();
    assert_eq!(h.initialize(0.0), fmi2OK);
    assert_eq!(h.do_step(0.0, 1.0), fmi2OK, "a step at the default limit");
    let (_, state) = h.get_state();
    assert_eq!(h.set_real(&[MAX_STEP_VR], &[10.0]), fmi2OK);
    assert_eq!(h.do_step(1.0, 5.0), fmi2OK, "{:?}", h.log());
    // The saved state carries the old limit.
    assert_eq!(h.set_state(&state), fmi2OK);
    assert_eq!(h.get_real(&[MAX_STEP_VR]).1, vec![1.0]);
    assert_eq!(h.do_step(1.0, 5.0), fmi2Error);
    assert_eq!(h.free_state(state), fmi2OK);
    // A negative or non-finite limit is refused when set.
    for bad in [-1.0, f64::NAN, f64::INFINITY] {
        let mut o = Harness::<Oscillator>::new().unwrap();
        assert_eq!(o.set_real(&[MAX_STEP_VR], &[bad]), fmi2Error, "{bad}");
        assert!(errors(&o)[0].contains(MAX_STEP_NAME), "{:?}", o.log());
    }
    // It is declared in every model's table (so in its modelDescription and documentation).
    for table in [
        resolve::<Oscillator>().unwrap(),
        resolve::<GearTransmission>().unwrap(),
        resolve::<LocomotiveTrack>().unwrap(),
    ] {
        let v = table.iter().find(|r| r.var.vr == MAX_STEP_VR).unwrap();
        assert_eq!(v.var.name, MAX_STEP_NAME);
        assert_eq!(v.var.class.causality, Causality::Parameter);
        assert_eq!(v.var.unit.as_deref(), Some("s"));
    }
}

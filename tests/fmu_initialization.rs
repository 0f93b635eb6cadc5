//! Drop-in FMUs (issue 11 items 1 and 2): outputs in Initialization Mode, and a ModelStructure
//! that declares what each output really depends on.
//!
//! - Dependencies (in-process, through the export layer of `locogear::fmi_testing::harness`):
//!   every input of both FMUs is perturbed in Initialization Mode and after a step, and every
//!   parameter in Initialization Mode; an output that moves must declare the input (or parameter)
//!   in its InitialUnknowns (Initialization Mode) or Outputs (after a step) dependencies, and
//!   every declared dependency must move its output, but for the exceptions named in
//!   [`unmoved_exceptions`] (dependencies through a term that is zero at this operating point).
//! - The declared graph of the packaged locomotive system (`systems/locomotive.ssp`:
//!   LocomotiveTrack + 4 GearTransmission), as the importer parses it from the packaged
//!   modelDescriptions, has no algebraic loop (the old declaration of LocomotiveTrack's initial
//!   unknowns, "depends on everything", had one), and locogear's master exchanges it in
//!   two waves.
//! - A master that reads nothing after initialisation (plain Jacobi from the Initialization Mode
//!   outputs, as libcosim does) gives the first 50 ms of `locogear cosim --algorithm jacobi`.
//!
//! The system tests need the packages written by `tools/build-fmus`.

use std::collections::{BTreeMap, BTreeSet, HashMap};
use std::path::PathBuf;

use locogear::cosim::{CosimOptions, run_cosim};
use locogear::fmi::ffi::*;
use locogear::fmi::variables::Dependencies;
use locogear::fmi::{Causality, FmuModel, VarType, Variable};
use locogear::fmi_testing::harness::Harness;
use locogear::fmus::gear_transmission::{self as gt, GearTransmission};
use locogear::fmus::locomotive_track::{self as lt, LocomotiveTrack};
use locogear::master::model_description::ModelDescription;
use locogear::master::ssp::SspPackage;
use locogear::master::{
    Algorithm, FmuInstance, InitializationWave, InstanceOptions, System, initialization_waves,
};
use locogear::simulate::Scenario;

/// Output name -> names it moves with (inputs or parameters).
type Moves = BTreeMap<String, BTreeSet<String>>;

/// Whether an output moved: by more than 1e-9 of its size, so that a dependency that cancels in
/// the equations (e.g. the gear angle in the DTE of the seated pinion, which is placed so that
/// the DTE is the static deflection) and leaves only rounding does not count.
fn differs(a: f64, b: f64) -> bool {
    (a - b).abs() > 1e-9 * a.abs().max(b.abs())
}

fn outputs<M: FmuModel>() -> Vec<Variable> {
    M::variables()
        .into_iter()
        .filter(|v| v.class.causality == Causality::Output)
        .collect()
}

fn all_outputs<M: FmuModel>(h: &mut Harness<M>) -> Vec<f64> {
    let vrs: Vec<u32> = outputs::<M>().iter().map(|v| v.vr).collect();
    let (status, values) = h.get_real(&vrs);
    assert_eq!(status, fmi2OK, "{:?}", h.log());
    values
}

/// The declared dependencies (InitialUnknowns when `initial`, else Outputs), restricted to `keep`.
fn declared<M: FmuModel>(initial: bool, keep: &dyn Fn(&str) -> bool) -> Moves {
    outputs::<M>()
        .into_iter()
        .map(|v| {
            let deps = if initial {
                &v.initial_dependencies
            } else {
                &v.output_dependencies
            };
            let Dependencies::Only(names) = deps else {
                panic!("{}: dependencies not declared", v.name)
            };
            let kept = names.iter().filter(|n| keep(n)).cloned().collect();
            (v.name, kept)
        })
        .collect()
}

/// Which outputs move, exactly, when each input is moved by its step in `steps` and set back.
fn input_moves<M: FmuModel>(h: &mut Harness<M>, steps: &[(u32, f64)]) -> Moves {
    let names = outputs::<M>();
    let all = M::variables();
    let mut moves: Moves = names
        .iter()
        .map(|v| (v.name.clone(), BTreeSet::new()))
        .collect();
    let base = all_outputs(h);
    for &(vr, dx) in steps {
        let input = all.iter().find(|v| v.vr == vr).expect("input");
        let (status, x) = h.get_real(&[vr]);
        assert_eq!(status, fmi2OK);
        assert_eq!(h.set_real(&[vr], &[x[0] + dx]), fmi2OK, "{:?}", h.log());
        let moved = all_outputs(h);
        assert_eq!(h.set_real(&[vr], &[x[0]]), fmi2OK);
        assert_eq!(all_outputs(h), base, "setting {} back", input.name);
        for ((v, a), b) in names.iter().zip(&moved).zip(&base) {
            if differs(*a, *b) {
                moves
                    .get_mut(&v.name)
                    .expect("output")
                    .insert(input.name.clone());
            }
        }
    }
    moves
}

/// Declared dependencies that do not move their output at these operating points, with why.
///
/// LocomotiveTrack's displacements, spin speeds, contact forces and accelerations come from one
/// static and steady solve that reads every vehicle, track and contact parameter. At the
/// equilibrium most of them cancel: the suspension and contact forces balance the weight for any
/// stiffness, so an acceleration there is `M^-1 B u` (its own mass and the drive loads) plus the
/// irregularity under the wheels; the dampings multiply zero relative velocities. Which ones
/// cancel for which output is a property of the point, not of the structure that FMI's
/// dependencies describe, so for those outputs a declared parameter that does not move is not an
/// error; an output that moves with an undeclared parameter still is, and the kinematic outputs
/// (rolling and vertical velocities, the gear angle, the torque command) are checked exactly.
fn unmoved_exceptions(model: &str, output: &str, known: &str) -> Option<&'static str> {
    let steady_solve = !(output.ends_with(".motor_torque")
        || output.ends_with("_vx")
        || output.ends_with("_vz")
        || output.ends_with(".gear_angle")
        || output == "vehicle.speed");
    let parameter = lt::PARAMETERS.iter().any(|p| p.name == known);
    (model == "LocomotiveTrack" && steady_solve && parameter)
        .then_some("read by the steady solve, cancels at the equilibrium")
}

/// Every moved pair is declared; every declared pair moves, but for the named exceptions.
fn check(model: &str, what: &str, declared: &Moves, moved: &Moves) {
    let mut problems = Vec::new();
    for (output, deps) in declared {
        let got = &moved[output];
        for m in got.difference(deps) {
            problems.push(format!(
                "{output} moves with {m}, which it does not declare"
            ));
        }
        for d in deps.difference(got) {
            if unmoved_exceptions(model, output, d).is_none() {
                problems.push(format!("{output} declares {d}, but does not move with it"));
            }
        }
    }
    assert!(
        problems.is_empty(),
        "{model}, {what}:\n{}",
        problems.join("\n")
    );
}

fn is_input<M: FmuModel>(name: &str) -> bool {
    M::variables()
        .iter()
        .any(|v| v.name == name && v.class.causality == Causality::Input)
}

// ---------------------------------------------------------------------------- GearTransmission

const POINTS: i32 = 64;
const SLICES: i32 = 4;

/// A drive with some torque, rolling at 44.4 rad/s, the centres a little apart and moving
/// differently (so that the DTE rate, and with it the mesh damping, is not zero).
const GT_INPUTS: [(u32, f64); 11] = [
    (gt::VR_MOTOR_TORQUE, 2_000.0),
    (gt::VR_GEAR_ANGLE, 0.3),
    (gt::VR_GEAR_SPEED, 44.4),
    (gt::VR_GEAR_CENTER_X, 1e-3),
    (gt::VR_GEAR_CENTER_Z, -2e-4),
    (gt::VR_GEAR_CENTER_VX, 27.78),
    (gt::VR_GEAR_CENTER_VZ, 0.01),
    (gt::VR_PINION_CENTER_X, 1.1e-3),
    (gt::VR_PINION_CENTER_Z, -3e-4),
    (gt::VR_PINION_CENTER_VX, 27.781),
    (gt::VR_PINION_CENTER_VZ, -0.02),
];

/// The communication step of the checks after a step.
const GT_STEP_S: f64 = 1e-3;

/// [`GT_INPUTS`] as a master would give them `dt` later: each position (gear angle, centre
/// displacements) advanced by its velocity, the velocities and the torque held.
fn gt_inputs_after(dt: f64) -> Vec<(u32, f64)> {
    let value = |vr: u32| GT_INPUTS.iter().find(|(v, _)| *v == vr).expect("input").1;
    GT_INPUTS
        .iter()
        .map(|&(vr, x)| {
            let rate = match vr {
                gt::VR_GEAR_ANGLE => value(gt::VR_GEAR_SPEED),
                gt::VR_GEAR_CENTER_X => value(gt::VR_GEAR_CENTER_VX),
                gt::VR_GEAR_CENTER_Z => value(gt::VR_GEAR_CENTER_VZ),
                gt::VR_PINION_CENTER_X => value(gt::VR_PINION_CENTER_VX),
                gt::VR_PINION_CENTER_Z => value(gt::VR_PINION_CENTER_VZ),
                _ => 0.0,
            };
            (vr, x + rate * dt)
        })
        .collect()
}

/// Input steps: small against the backlash (about 0.1 mm along the line of action).
fn gt_steps() -> Vec<(u32, f64)> {
    GT_INPUTS
        .iter()
        .map(|&(vr, _)| {
            let dx = match vr {
                gt::VR_MOTOR_TORQUE => 50.0,
                gt::VR_GEAR_ANGLE => 1e-6,
                gt::VR_GEAR_SPEED => 0.1,
                gt::VR_GEAR_CENTER_VX | gt::VR_PINION_CENTER_VX => 1e-3,
                gt::VR_GEAR_CENTER_VZ | gt::VR_PINION_CENTER_VZ => 1e-3,
                _ => 1e-6,
            };
            (vr, dx)
        })
        .collect()
}

fn gt_in_init(set_params: &dyn Fn(&mut Harness<GearTransmission>)) -> Harness<GearTransmission> {
    let mut h = Harness::<GearTransmission>::new().expect("instantiate");
    assert_eq!(
        h.set_integer(&[gt::VR_POINTS_PER_MESH, gt::VR_SLICES], &[POINTS, SLICES]),
        fmi2OK
    );
    set_params(&mut h);
    assert_eq!(h.setup(0.0, None), fmi2OK);
    assert_eq!(h.enter_init(), fmi2OK);
    let (vrs, xs): (Vec<u32>, Vec<f64>) = GT_INPUTS.iter().copied().unzip();
    assert_eq!(h.set_real(&vrs, &xs), fmi2OK);
    h
}

#[test]
fn gear_transmission_outputs_in_initialization_mode_are_those_after_it() {
    let mut h = gt_in_init(&|_| {});
    let init = all_outputs(&mut h);
    let names = outputs::<GearTransmission>();
    let force = names.iter().position(|v| v.name == "mesh_force").unwrap();
    assert!(
        init[force] > 1e3,
        "mesh force in Initialization Mode: {}",
        init[force]
    );
    assert_eq!(h.exit_init(), fmi2OK);
    assert_eq!(all_outputs(&mut h), init);
    // A parameter set after an output was read in Initialization Mode is not lost.
    let mut h = gt_in_init(&|_| {});
    let _ = all_outputs(&mut h);
    assert_eq!(h.set_real(&[gt::VR_CRACK_DEPTH], &[0.008]), fmi2OK);
    let changed = all_outputs(&mut h);
    assert_eq!(h.exit_init(), fmi2OK);
    assert_eq!(all_outputs(&mut h), changed);
    let mut fresh = gt_in_init(&|h| {
        assert_eq!(h.set_real(&[gt::VR_CRACK_DEPTH], &[0.008]), fmi2OK);
    });
    assert_eq!(all_outputs(&mut fresh), changed);
}

#[test]
fn gear_transmission_declares_exactly_the_inputs_its_outputs_move_with() {
    let mut h = gt_in_init(&|_| {});
    let moved = input_moves(&mut h, &gt_steps());
    check(
        "GearTransmission",
        "inputs in Initialization Mode",
        &declared::<GearTransmission>(true, &is_input::<GearTransmission>),
        &moved,
    );
    assert_eq!(h.exit_init(), fmi2OK);
    assert_eq!(h.do_step(0.0, GT_STEP_S), fmi2OK);
    // A master sets the inputs of the new communication point before it reads or perturbs:
    // without that, the drive runs on its own extrapolation of the positions (position +
    // velocity x step), and restoring an input to its last set value would not restore that.
    let (vrs, xs): (Vec<u32>, Vec<f64>) = gt_inputs_after(GT_STEP_S).into_iter().unzip();
    assert_eq!(h.set_real(&vrs, &xs), fmi2OK, "{:?}", h.log());
    let moved = input_moves(&mut h, &gt_steps());
    check(
        "GearTransmission",
        "inputs after a step",
        &declared::<GearTransmission>(false, &is_input::<GearTransmission>),
        &moved,
    );
}

/// The coefficient that moves with `vr` so that dedendum = addendum + clearance still holds:
/// the dedendum with the addendum or the clearance, the clearance with the dedendum.
fn tooth_height_partner(vr: u32) -> Option<u32> {
    match vr {
        gt::VR_ADDENDUM_COEFF | gt::VR_CLEARANCE_COEFF => Some(gt::VR_DEDENDUM_COEFF),
        gt::VR_DEDENDUM_COEFF => Some(gt::VR_CLEARANCE_COEFF),
        _ => None,
    }
}

#[test]
fn gear_transmission_declares_exactly_the_parameters_its_initial_outputs_move_with() {
    // A part-width parabolic crack on the tooth in mesh at the gear angle 0 (where the pinion is
    // seated with its tooth 0 at the pitch point): with a healthy pinion, or a crack out of mesh,
    // the crack's angle, length, profile and tooth and the slices would move nothing.
    let cracked = |h: &mut Harness<GearTransmission>,
                   set: &dyn Fn(&mut Harness<GearTransmission>)| {
        assert_eq!(
            h.set_real(&[gt::VR_CRACK_DEPTH, gt::VR_CRACK_LENGTH], &[3e-3, 0.6]),
            fmi2OK
        );
        assert_eq!(h.set_integer(&[gt::VR_CRACK_PROFILE], &[1]), fmi2OK);
        set(h);
    };
    let in_mesh = |h: &mut Harness<GearTransmission>| {
        assert_eq!(h.set_real(&[gt::VR_GEAR_ANGLE], &[0.0]), fmi2OK);
    };
    let mut h = gt_in_init(&|h| cracked(h, &|_| {}));
    in_mesh(&mut h);
    let base = all_outputs(&mut h);
    let names = outputs::<GearTransmission>();
    let mut moved: Moves = names
        .iter()
        .map(|v| (v.name.clone(), BTreeSet::new()))
        .collect();
    for p in gt::PARAMETERS.iter() {
        let var = GearTransmission::variables()
            .into_iter()
            .find(|v| v.vr == p.vr)
            .unwrap();
        let defaults = GearTransmission::new();
        let set = |h: &mut Harness<GearTransmission>| match var.class.var_type {
            VarType::Real => {
                let x = defaults.get_real(p.vr).unwrap();
                let dx = if x == 0.0 { 1e-4 } else { 1e-3 * x };
                // Downwards from a default at the top of its range (crack.length = 1: the
                // whole face width).
                let dx = if p.max.is_some_and(|m| x + dx > m) {
                    -dx
                } else {
                    dx
                };
                assert_eq!(h.set_real(&[p.vr], &[x + dx]), fmi2OK, "{}", var.name);
                // The FMU refuses a dedendum that is not addendum + clearance (docs/model.md
                // section 1): the partner that keeps the rule moves by the same amount.
                if let Some(partner) = tooth_height_partner(p.vr) {
                    let y = defaults.get_real(partner).unwrap();
                    assert_eq!(h.set_real(&[partner], &[y + dx]), fmi2OK, "{}", var.name);
                }
            }
            _ => {
                let x = match p.vr {
                    gt::VR_POINTS_PER_MESH => POINTS,
                    gt::VR_SLICES => SLICES,
                    // The parabolic profile of the cracked base point.
                    gt::VR_CRACK_PROFILE => 1,
                    _ => defaults.get_integer(p.vr).unwrap(),
                };
                let step = if p.vr == gt::VR_CRACK_PROFILE || p.vr == gt::VR_CRACK_TOOTH {
                    if x > 0 { -1 } else { 1 }
                } else {
                    1
                };
                assert_eq!(h.set_integer(&[p.vr], &[x + step]), fmi2OK, "{}", var.name);
            }
        };
        let mut h = gt_in_init(&|h| cracked(h, &set));
        in_mesh(&mut h);
        let values = all_outputs(&mut h);
        for ((v, a), b) in names.iter().zip(&values).zip(&base) {
            if differs(*a, *b) {
                moved.get_mut(&v.name).unwrap().insert(var.name.clone());
            }
        }
    }
    let parameters = |n: &str| gt::PARAMETERS.iter().any(|p| p.name == n);
    check(
        "GearTransmission",
        "parameters in Initialization Mode",
        &declared::<GearTransmission>(true, &parameters),
        &moved,
    );
}

// ----------------------------------------------------------------------------- LocomotiveTrack

/// Drive loads of the size the drives give (about the steady traction), different per drive.
fn lt_inputs() -> Vec<(u32, f64)> {
    let mut v = Vec::new();
    for k in 0..4 {
        let base = lt::drive_vr(k);
        let s = 1.0 + 0.1 * k as f64;
        v.extend([
            (base, 9_000.0 * s),
            (base + 1, -3_000.0 * s),
            (base + 2, 5_000.0 * s),
            (base + 3, -9_000.0 * s),
            (base + 4, 3_000.0 * s),
        ]);
    }
    v
}

fn lt_in_init(set_params: &dyn Fn(&mut Harness<LocomotiveTrack>)) -> Harness<LocomotiveTrack> {
    let mut h = Harness::<LocomotiveTrack>::new().expect("instantiate");
    set_params(&mut h);
    assert_eq!(h.setup(0.0, None), fmi2OK);
    assert_eq!(h.enter_init(), fmi2OK);
    let (vrs, xs): (Vec<u32>, Vec<f64>) = lt_inputs().into_iter().unzip();
    assert_eq!(h.set_real(&vrs, &xs), fmi2OK);
    h
}

#[test]
fn locomotive_track_outputs_in_initialization_mode_are_those_after_it() {
    let mut h = lt_in_init(&|_| {});
    let init = all_outputs(&mut h);
    let names = outputs::<LocomotiveTrack>();
    let speed = names
        .iter()
        .position(|v| v.name == "vehicle.speed")
        .unwrap();
    // The default initial speed, 100 km/h.
    assert!((init[speed] - 100.0 / 3.6).abs() < 1e-9, "{}", init[speed]);
    assert_eq!(h.exit_init(), fmi2OK);
    assert_eq!(all_outputs(&mut h), init);
}

#[test]
fn locomotive_track_declares_exactly_the_inputs_and_parameters_its_outputs_move_with() {
    let steps: Vec<(u32, f64)> = lt_inputs().into_iter().map(|(vr, _)| (vr, 100.0)).collect();
    let mut h = lt_in_init(&|_| {});
    let moved = input_moves(&mut h, &steps);
    check(
        "LocomotiveTrack",
        "inputs in Initialization Mode",
        &declared::<LocomotiveTrack>(true, &is_input::<LocomotiveTrack>),
        &moved,
    );
    assert_eq!(h.exit_init(), fmi2OK);
    assert_eq!(h.do_step(0.0, 1e-4), fmi2OK);
    let moved = input_moves(&mut h, &steps);
    check(
        "LocomotiveTrack",
        "inputs after a step",
        &declared::<LocomotiveTrack>(false, &is_input::<LocomotiveTrack>),
        &moved,
    );
    // Parameters: each moved a little within its range, about a point where the speed
    // controller has an error to integrate (target 1 m/s above the initial speed), so that the
    // torque command's dependence on the internal step does not multiply zero.
    let target = LocomotiveTrack::new().get_real(lt::VR_SPEED).unwrap() + 1.0;
    let accelerating = |h: &mut Harness<LocomotiveTrack>| {
        assert_eq!(h.set_real(&[lt::VR_TARGET_SPEED], &[target]), fmi2OK);
    };
    let base = all_outputs(&mut lt_in_init(&accelerating));
    let names = outputs::<LocomotiveTrack>();
    let mut moved: Moves = names
        .iter()
        .map(|v| (v.name.clone(), BTreeSet::new()))
        .collect();
    for p in lt::PARAMETERS.iter() {
        let var = LocomotiveTrack::variables()
            .into_iter()
            .find(|v| v.vr == p.vr)
            .unwrap();
        let defaults = LocomotiveTrack::new();
        let mut h = lt_in_init(&|h| match var.class.var_type {
            VarType::Real => {
                accelerating(h);
                let x = match p.vr {
                    lt::VR_TARGET_SPEED => target,
                    _ => defaults.get_real(p.vr).unwrap(),
                };
                let x1 = match p.vr {
                    // 0 selects the travelling window: a full track instead.
                    lt::VR_TRACK_LENGTH => 200.0,
                    lt::VR_MODE_RATIO => 0.9 * x,
                    _ => x * (1.0 + 1e-3),
                };
                assert_eq!(h.set_real(&[p.vr], &[x1]), fmi2OK, "{}", var.name);
            }
            _ => {
                accelerating(h);
                let x = defaults.get_integer(p.vr).unwrap();
                // Upwards from a default at the bottom of its range (drive.reaction_from_input).
                let x1 = if p.min.is_some_and(|m| f64::from(x - 1) < m) {
                    x + 1
                } else {
                    x - 1
                };
                assert_eq!(h.set_integer(&[p.vr], &[x1]), fmi2OK, "{}", var.name);
            }
        });
        let values = all_outputs(&mut h);
        for ((v, a), b) in names.iter().zip(&values).zip(&base) {
            if differs(*a, *b) {
                moved.get_mut(&v.name).unwrap().insert(var.name.clone());
            }
        }
    }
    let parameters = |n: &str| lt::PARAMETERS.iter().any(|p| p.name == n);
    check(
        "LocomotiveTrack",
        "parameters in Initialization Mode",
        &declared::<LocomotiveTrack>(true, &parameters),
        &moved,
    );
}

// --------------------------------------------------------------------- the locomotive system

fn ssp() -> PathBuf {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("systems/locomotive.ssp");
    assert!(
        path.is_file(),
        "{} missing: run tools/build-fmus first",
        path.display()
    );
    path
}

/// Node: (component, variable). Edges: connections (output -> input) and, inside a component,
/// input -> output where the output depends on the input (`initial`: InitialUnknowns, else
/// Outputs; an omitted list: on every input). Returns a cycle if there is one.
fn find_loop(
    system: &System,
    initial: bool,
    structure: &dyn Fn(&str) -> ModelDescription,
) -> Option<Vec<(String, String)>> {
    let mut edges: HashMap<(String, String), Vec<(String, String)>> = HashMap::new();
    for c in system.connections() {
        let from = (c.from.component.clone(), c.from.variable.clone());
        let to = (c.to.component.clone(), c.to.variable.clone());
        edges.entry(from).or_default().push(to);
    }
    for name in system.component_names() {
        let md = structure(name);
        let unknowns = if initial {
            &md.model_structure.initial_unknowns
        } else {
            &md.model_structure.outputs
        };
        let inputs: Vec<usize> = md
            .variables
            .iter()
            .enumerate()
            .filter(|(_, v)| v.class.causality == locogear::master::Causality::Input)
            .map(|(i, _)| i + 1)
            .collect();
        for u in unknowns {
            let output = md.variables[u.index - 1].name.clone();
            let deps = u.dependencies.clone().unwrap_or_else(|| inputs.clone());
            for d in deps.into_iter().filter(|d| inputs.contains(d)) {
                let input = (name.to_string(), md.variables[d - 1].name.clone());
                edges
                    .entry(input)
                    .or_default()
                    .push((name.to_string(), output.clone()));
            }
        }
    }
    // Depth-first search with colours: 1 on the stack, 2 done.
    let mut colour: HashMap<(String, String), u8> = HashMap::new();
    let mut stack: Vec<(String, String)> = Vec::new();
    fn visit(
        n: &(String, String),
        edges: &HashMap<(String, String), Vec<(String, String)>>,
        colour: &mut HashMap<(String, String), u8>,
        stack: &mut Vec<(String, String)>,
    ) -> Option<Vec<(String, String)>> {
        match colour.get(n) {
            Some(1) => {
                let at = stack.iter().position(|s| s == n).unwrap_or(0);
                return Some(stack[at..].to_vec());
            }
            Some(_) => return None,
            None => {}
        }
        colour.insert(n.clone(), 1);
        stack.push(n.clone());
        for m in edges.get(n).into_iter().flatten() {
            if let Some(cycle) = visit(m, edges, colour, stack) {
                return Some(cycle);
            }
        }
        stack.pop();
        colour.insert(n.clone(), 2);
        None
    }
    let nodes: Vec<(String, String)> = edges.keys().cloned().collect();
    for n in &nodes {
        if let Some(cycle) = visit(n, &edges, &mut colour, &mut stack) {
            return Some(cycle);
        }
    }
    None
}

#[test]
fn the_declared_graph_of_the_locomotive_system_has_no_algebraic_loop() {
    let package = SspPackage::open(&ssp()).expect("open the .ssp");
    let system = package.load_system().expect("load the system");
    let parsed = |name: &str| system.fmu(name).unwrap().model_description().clone();
    let outputs = system
        .component_names()
        .iter()
        .map(|n| parsed(n).model_structure.outputs.len())
        .sum::<usize>();
    assert!(outputs > 100, "{outputs} outputs");
    for initial in [false, true] {
        assert_eq!(
            find_loop(&system, initial, &parsed),
            None,
            "initial: {initial}"
        );
    }
    // The test can fail: with LocomotiveTrack's initial unknowns "depending on everything" (the
    // declaration before issue 11) the drives and the track form a loop.
    let everything = |name: &str| {
        let mut md = parsed(name);
        if name == "LocomotiveTrack" {
            for u in &mut md.model_structure.initial_unknowns {
                u.dependencies = None;
            }
        }
        md
    };
    let cycle = find_loop(&system, true, &everything).expect("a loop");
    assert!(
        cycle.iter().any(|(c, _)| c == "LocomotiveTrack"),
        "{cycle:?}"
    );
    // locogear's master therefore exchanges in two waves: the track's outputs to the drives,
    // then the drives' mesh loads to the track.
    let names = system.component_names();
    let track = names.iter().position(|n| *n == "LocomotiveTrack").unwrap();
    let drives: Vec<usize> = (0..names.len()).filter(|&i| i != track).collect();
    assert_eq!(
        initialization_waves(&system),
        vec![
            InitializationWave {
                read: vec![track],
                write: drives.clone(),
            },
            InitializationWave {
                read: drives,
                write: vec![track],
            },
        ]
    );
}

/// Communication step of the 50 ms comparison (s): the internal step.
const STEP_S: f64 = 2e-5;
/// Compared span (s), as the issue states it.
const SPAN_S: f64 = 0.05;
/// Compared channels: (component, variable) in the plain master, channel of `locogear cosim`.
const CHANNELS: [(&str, &str, &str); 4] = [
    ("LocomotiveTrack", "wheelset[1].acc_z", "wheelset[1].acc_z"),
    ("LocomotiveTrack", "motor[1].acc_z", "motor[1].acc_z"),
    ("LocomotiveTrack", "carbody.acc_z", "carbody.acc_z"),
    ("drive1", "mesh_force", "drive[1].mesh_force"),
];

/// A master that reads nothing after initialisation, as libcosim: start values, Initialization
/// Mode, in it one read of every connected output and write of every connected input per
/// component (a fixed-point pass, in no particular order), fmi2ExitInitializationMode, then plain
/// Jacobi: step everything with the inputs as they are, read the outputs, set the inputs. Returns
/// the channels after each step.
fn plain_jacobi(system: &System, steps: usize) -> Vec<Vec<f64>> {
    let names = system.component_names();
    let mut instances: Vec<FmuInstance> = names
        .iter()
        .map(|n| {
            let mut i = system
                .fmu(n)
                .unwrap()
                .instantiate(n, InstanceOptions::default())
                .expect("instantiate");
            i.setup_experiment(None, 0.0, Some(SPAN_S)).unwrap();
            i
        })
        .collect();
    let at = |c: &str| names.iter().position(|n| *n == c).unwrap();
    for (var, value) in system.start_values() {
        instances[at(&var.component)]
            .set_value(&var.variable, value)
            .expect("start value");
    }
    let links: Vec<(usize, u32, usize, u32)> = system
        .connections()
        .iter()
        .map(|c| {
            let (f, t) = (at(&c.from.component), at(&c.to.component));
            let out = instances[f]
                .variable(&c.from.variable)
                .unwrap()
                .value_reference;
            let inp = instances[t]
                .variable(&c.to.variable)
                .unwrap()
                .value_reference;
            (f, out, t, inp)
        })
        .collect();
    let exchange = |instances: &mut Vec<FmuInstance>| {
        let values: Vec<f64> = links
            .iter()
            .map(|&(f, out, _, _)| {
                let mut x = [0.0];
                instances[f].get_real(&[out], &mut x).unwrap();
                x[0]
            })
            .collect();
        for (&(_, _, t, inp), x) in links.iter().zip(values) {
            instances[t].set_real(&[inp], &[x]).unwrap();
        }
    };
    for i in &mut instances {
        i.enter_initialization_mode().unwrap();
    }
    for _ in 0..names.len() {
        exchange(&mut instances);
    }
    for i in &mut instances {
        i.exit_initialization_mode().unwrap();
    }
    let probes: Vec<(usize, u32)> = CHANNELS
        .iter()
        .map(|(c, v, _)| (at(c), instances[at(c)].variable(v).unwrap().value_reference))
        .collect();
    let mut out = vec![Vec::with_capacity(steps); CHANNELS.len()];
    for n in 0..steps {
        let t = n as f64 * STEP_S;
        for i in &mut instances {
            i.do_step(t, STEP_S).unwrap();
        }
        for (series, &(c, vr)) in out.iter_mut().zip(&probes) {
            let mut x = [0.0];
            instances[c].get_real(&[vr], &mut x).unwrap();
            series.push(x[0]);
        }
        exchange(&mut instances);
    }
    out
}

#[test]
fn a_master_that_reads_nothing_after_initialisation_starts_as_locogear_cosim() {
    let steps = (SPAN_S / STEP_S).round() as usize;
    let options = CosimOptions {
        ssp: ssp(),
        step_s: STEP_S,
        algorithm: Algorithm::Jacobi,
        stop_s: SPAN_S,
        crack_depth_mm: None,
        sample_rate_hz: 1.0 / STEP_S,
        initial_inputs: Default::default(),
        scenario: Scenario::default(),
    };
    let reference = run_cosim(&options, &mut |_| {}).expect("locogear cosim");
    let package = SspPackage::open(&ssp()).expect("open the .ssp");
    let system = package.load_system().expect("load the system");
    let plain = plain_jacobi(&system, steps);
    let time = &reference.channels.time_s;
    assert_eq!(
        time.len(),
        steps + 1,
        "samples at every communication point"
    );
    for ((_, _, channel), a) in CHANNELS.iter().zip(&plain) {
        // Sample n of locogear cosim is at t_n = n H: after step n, as the plain master's a[n-1].
        let b = &reference.channels.get(channel).expect("channel")[1..];
        let rms = |x: &mut dyn Iterator<Item = f64>| {
            let (s, n) = x.fold((0.0, 0usize), |(s, n), v| (s + v * v, n + 1));
            (s / n as f64).sqrt()
        };
        let diff = rms(&mut a.iter().zip(b).map(|(x, y)| x - y));
        let e = diff / rms(&mut b.iter().copied());
        println!("{channel}: e = {e:.3e} over the first {SPAN_S} s");
        assert!(e < 1e-3, "{channel}: e = {e:.3e}");
    }
}

//! Co-simulation against the standalone solver (issues 5 and 17, docs/model.md sections 9 and 10,
//! docs/cosimulation.md): the
//! locomotive system of `systems/locomotive.ssp` (LocomotiveTrack + four GearTransmission FMUs,
//! coupled by locogear's master) and `locogear::simulate::run_scenario` (the monolithic solver)
//! run the same scenario, a 5 mm pinion root crack on drive 1.
//!
//! Both are the same equations integrated by the same explicit method (Zhai's, internal step
//! 2e-5 s), so the comparison is point by point: e = rms(co - standalone) / rms(standalone) over
//! the second half of the run, printed beside the relative difference of the RMS values.
//!
//! - The default algorithm (interpolated: drives first, LocomotiveTrack fed the polynomial
//!   through the drives' sub-step forces) is the monolithic step when the communication step H
//!   equals the internal step; above it, the only approximation left is the drives' linear
//!   extrapolation of the positions and velocities they are given, x + v tau + a tau^2 / 2, an
//!   O(H^3) input error over the step, so e must fall at third order (checked on 16e-5, 8e-5,
//!   4e-5 s) and stay under 1 % at 2e-5 and 8e-5 s (issue 17).
//! - Jacobi and Gauss–Seidel hold the exchanged values over the step (zero-order hold): first
//!   order in H (Kübler & Schiehlen 2000, "Two methods of simulator coupling", Math. Comput.
//!   Model. Dyn. Syst. 6; Arnold, Clauß & Schierz 2013, "Error analysis and error estimates for
//!   co-simulation in FMI"), with a one-step lag even at H = internal step. Their RMS values
//!   still converge (issue 5: under 2 % at the internal step), which is all they are asked here;
//!   their e is measured and documented (docs/cosimulation.md), not asserted.
//!
//! Needs the packages written by `tools/build-fmus` (tools/test builds them before cargo test).

use std::path::PathBuf;
use std::sync::OnceLock;

use locogear::cosim::{
    COMPARED_CHANNELS, CosimControl, CosimOptions, PointComparison, compare_channels,
    output_polynomial_degree, run_cosim, run_cosim_into, standalone_same_output,
};
use locogear::master::ssp::SspPackage;
use locogear::master::{Algorithm, RunConfig, Value, VarRef};
use locogear::signal::decimate::Decimator;
use locogear::simulate::{ChannelSink, Channels, Scenario, main_channel_stats, run_scenario};

/// Simulated time of the RMS tests (s): long enough for the crack to pass the mesh many times
/// (the pinion turns about 30 times a second at 100 km/h).
const STOP_S: f64 = 0.5;
/// Simulated time of the point-by-point goal (s), as issue 17 states it.
const GOAL_STOP_S: f64 = 2.0;
/// Crack depth on drive 1 (mm).
const CRACK_MM: f64 = 5.0;
/// Sample rate (Hz) of the RMS tests: a whole number of communication steps for every H tested
/// (1/(12500 * 8e-5) = 1).
const SAMPLE_HZ: f64 = 12_500.0;
/// Sample rate of the point-by-point goal (Hz): whole numbers of steps per sample at 2e-5 and
/// 8e-5 s (20 and 5), as in `locogear bench cosim`.
const GOAL_SAMPLE_HZ: f64 = 2_500.0;

fn ssp() -> PathBuf {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("systems/locomotive.ssp");
    assert!(
        path.is_file(),
        "{} missing: run tools/build-fmus first",
        path.display()
    );
    path
}

fn standalone(stop_s: f64, sample_hz: f64) -> Channels {
    let mut s = Scenario {
        duration_s: stop_s,
        sample_rate_hz: sample_hz,
        ..Scenario::default()
    };
    s.crack.depth_mm = CRACK_MM;
    run_scenario(&s, &mut |_| {})
        .expect("standalone run")
        .channels
}

fn cosim(step_s: f64, algorithm: Algorithm, stop_s: f64, sample_hz: f64) -> Channels {
    let options = CosimOptions {
        ssp: ssp(),
        step_s,
        algorithm,
        stop_s,
        crack_depth_mm: Some(CRACK_MM),
        sample_rate_hz: sample_hz,
        initial_inputs: Default::default(),
        scenario: Scenario::default(),
    };
    run_cosim(&options, &mut |_| {})
        .expect("co-simulation")
        .channels
}

/// The 2 s standalone run at every integration step (no decimation), shared by the tests of
/// this file.
fn goal_reference_raw() -> &'static Channels {
    static REFERENCE: OnceLock<Channels> = OnceLock::new();
    REFERENCE.get_or_init(|| standalone(GOAL_STOP_S, 1.0 / Scenario::default().step_s))
}

/// Samples per `interval_s` of `rate_hz` (a whole number in these tests).
fn whole(interval_s: f64, rate_hz: f64) -> usize {
    let n = interval_s * rate_hz;
    assert!(
        (n - n.round()).abs() < 1e-9,
        "{interval_s} s x {rate_hz} Hz = {n}"
    );
    n.round() as usize
}

/// Every `every`-th row of `raw` (from the first), through the anti-alias decimator by
/// `factor` (docs/model.md section 11.5).
///
/// The co-simulation and the standalone solver are compared through the same output path so
/// that e measures the coupling alone: both as the instantaneous values at the communication
/// points (every H), then the same filter. Their own decimated outputs are not comparable above
/// H = the internal step h: the standalone decimator sees every step, the co-simulation's only
/// every H, so the content between 1 / (2H) and 1 / (2h) passes the one filter differently from
/// the other (aliased on the coarser grid).
fn through_the_same_output(raw: &Channels, every: usize, factor: usize) -> Channels {
    let mut out = Channels {
        names: raw.names.clone(),
        units: raw.units.clone(),
        time_s: Vec::new(),
        data: vec![Vec::new(); raw.names.len()],
    };
    let mut decimator = Decimator::new(factor, raw.names.len()).expect("a valid factor");
    let mut row = vec![0.0; raw.names.len()];
    let mut emit = |t: f64, y: &[f64]| -> Result<(), ()> {
        out.push_row(t, y);
        Ok(())
    };
    for i in (0..raw.time_s.len()).step_by(every) {
        for (x, column) in row.iter_mut().zip(&raw.data) {
            *x = column[i];
        }
        decimator.push(raw.time_s[i], &row, &mut emit).unwrap();
    }
    decimator.finish(&mut emit).unwrap();
    out
}

/// The co-simulation at communication step `step_s` and the standalone run `raw_reference`
/// (every integration step), both through [`through_the_same_output`] to `hz`.
fn compared_through_the_same_output(
    step_s: f64,
    stop_s: f64,
    hz: f64,
    raw_reference: &Channels,
) -> Vec<PointComparison> {
    let internal = Scenario::default().step_s;
    let factor = whole(1.0 / hz, 1.0 / step_s);
    let co = through_the_same_output(
        &cosim(step_s, Algorithm::default(), stop_s, 1.0 / step_s),
        1,
        factor,
    );
    let reference = through_the_same_output(raw_reference, whole(step_s, 1.0 / internal), factor);
    compare(&co, &reference, stop_s)
}

fn compare(co: &Channels, reference: &Channels, stop_s: f64) -> Vec<PointComparison> {
    compare_channels(co, reference, &COMPARED_CHANNELS, 0.5 * stop_s).expect("comparable runs")
}

fn report(label: &str, c: &[PointComparison]) {
    for x in c {
        println!(
            "{label}: {:<20} e = {:.3e}, rms diff = {:.3e} of {:.3e}, |RMS difference| = {:.3e}",
            x.channel, x.e, x.rms_difference, x.rms_reference, x.rms_relative_difference
        );
    }
}

#[test]
fn default_algorithm_reproduces_the_standalone_signals_point_by_point() {
    assert_eq!(Algorithm::default(), Algorithm::Interpolated);
    let reference = goal_reference_raw();
    let internal = Scenario::default().step_s;
    for step in [internal, 4.0 * internal] {
        let c = compared_through_the_same_output(step, GOAL_STOP_S, GOAL_SAMPLE_HZ, reference);
        report(&format!("interpolated H = {step:e} s"), &c);
        for x in &c {
            // issue 17: e < 1 % at the internal step and at 4 times it
            assert!(x.e < 0.01, "H = {step:e} s: {} e = {:.3e}", x.channel, x.e);
        }
    }
}

#[test]
fn asking_the_drives_no_derivative_above_their_polynomial_degree_changes_nothing() {
    // A drive's output derivatives are those of the polynomial through its sub-step values
    // (docs/cosimulation.md): degree = sub-steps per communication step, zero above. The
    // interpolated master asks only up to that degree; asking every declared order (8) must give
    // the same run to the bit.
    let package = SspPackage::open(&ssp()).unwrap();
    let mut system = package.load_system().unwrap();
    let internal = Scenario::default().step_s;
    assert_eq!(output_polynomial_degree(&system, internal), Some(1));
    let step = 4.0 * internal;
    assert_eq!(output_polynomial_degree(&system, step), Some(4));
    let run = |system: &locogear::master::System, limit: Option<usize>| {
        let mut config = RunConfig::new(0.02, step, Algorithm::Interpolated);
        config.derivative_order_limit = limit;
        system.run(&config).unwrap().recording
    };
    let all_orders = run(&system, None);
    let limited = run(&system, output_polynomial_degree(&system, step));
    assert!(!all_orders.channels.is_empty());
    for (a, b) in all_orders.channels.iter().zip(&limited.channels) {
        assert_eq!(a.values, b.values, "{}", a.var);
    }
    // One order less than the degree is a different run: the limit is not a no-op.
    let short = run(&system, Some(3));
    let moved = all_orders
        .channels
        .iter()
        .zip(&short.channels)
        .any(|(a, b)| a.values != b.values);
    assert!(moved, "order 3 of 4 gave the same run");
    // A drive that sub-steps finer raises the degree.
    system
        .set_start(
            VarRef::new("drive2", "internal_step"),
            Value::Real(internal / 2.0),
        )
        .unwrap();
    assert_eq!(output_polynomial_degree(&system, step), Some(8));
}

#[test]
fn default_algorithm_error_falls_at_third_order_in_the_step() {
    // Steps above the internal one (at the internal step the scheme is exact up to rounding).
    // The drives follow LocomotiveTrack's positions along x + v tau + a tau^2 / 2: an O(H^3)
    // input error, so e must fall by about 2^3 per halving of H. Measured (1 s, last half):
    // 16e-5 -> 8e-5 s gives order 2.6, 8e-5 -> 4e-5 s order 4.3 (at 4e-5 s only one sub-step of
    // two is extrapolated), 3.5 over both: each halving must show at least order 2.5, and both
    // together 3 +- 0.75. 1 s instead of 2 s keeps the test short; 1250 Hz is a whole number of
    // steps per sample for all three steps.
    let stop = 1.0;
    let hz = 1_250.0;
    let internal = Scenario::default().step_s;
    let reference = standalone(stop, 1.0 / internal);
    let steps = [8.0 * internal, 4.0 * internal, 2.0 * internal];
    let errors: Vec<Vec<f64>> = steps
        .iter()
        .map(|&h| {
            let c = compared_through_the_same_output(h, stop, hz, &reference);
            report(&format!("interpolated H = {h:e} s"), &c);
            c.iter().map(|x| x.e).collect()
        })
        .collect();
    for (i, name) in COMPARED_CHANNELS.iter().enumerate() {
        for pair in errors.windows(2) {
            let order = (pair[0][i] / pair[1][i]).log2();
            println!("{name}: order {order:.2} on halving the step");
            assert!(
                order > 2.5,
                "{name}: e {:.3e} -> {:.3e} on halving the step is order {order:.2}",
                pair[0][i],
                pair[1][i]
            );
        }
        let overall = (errors[0][i] / errors[2][i]).log2() / 2.0;
        println!("{name}: order {overall:.2} over the three steps");
        assert!(
            (2.25..3.75).contains(&overall),
            "{name}: order {overall:.2} over the three steps, not 3"
        );
    }
}

fn relative_rms_differences(co: &Channels, reference: &Channels) -> [f64; 3] {
    let c = compare(co, reference, STOP_S);
    report("", &c);
    std::array::from_fn(|i| c[i].rms_relative_difference)
}

#[test]
fn cosimulation_converges_to_the_standalone_solver_as_the_step_falls() {
    let reference = standalone(STOP_S, SAMPLE_HZ);
    let internal_step = Scenario::default().step_s;
    let steps = [4.0 * internal_step, 2.0 * internal_step, internal_step];
    let mut combined = Vec::new();
    let mut per_channel: Vec<[f64; 3]> = Vec::new();
    for step in steps {
        println!("Jacobi H = {step:e} s");
        let d = relative_rms_differences(
            &cosim(step, Algorithm::Jacobi, STOP_S, SAMPLE_HZ),
            &reference,
        );
        per_channel.push(d);
        combined.push(d.iter().map(|x| x * x).sum::<f64>().sqrt());
        if step == internal_step {
            for (name, x) in COMPARED_CHANNELS.iter().zip(d) {
                assert!(
                    x < 0.02,
                    "Jacobi at the internal step: {name} RMS differs by {x:.3e}"
                );
            }
        }
    }
    println!("combined (root sum of squares) per step: {combined:?}");
    for pair in combined.windows(2) {
        assert!(
            pair[1] < pair[0],
            "the combined difference must fall with the communication step: {combined:?}"
        );
    }
    for pair in per_channel.windows(2) {
        for (i, name) in COMPARED_CHANNELS.iter().enumerate() {
            assert!(
                pair[1][i] < pair[0][i],
                "{name}: the difference must fall with the communication step: {per_channel:?}"
            );
        }
    }
}

#[test]
fn gauss_seidel_at_the_internal_step_matches_the_standalone_rms() {
    let reference = standalone(STOP_S, SAMPLE_HZ);
    let step = Scenario::default().step_s;
    println!("Gauss-Seidel H = {step:e} s");
    let d = relative_rms_differences(
        &cosim(step, Algorithm::GaussSeidel, STOP_S, SAMPLE_HZ),
        &reference,
    );
    for (name, x) in COMPARED_CHANNELS.iter().zip(d) {
        assert!(
            x < 0.02,
            "Gauss-Seidel at the internal step: {name} RMS differs by {x:.3e}"
        );
    }
}

#[test]
fn a_sample_rate_that_is_not_a_whole_number_of_steps_is_refused() {
    // 8e-5 s at 5 kHz is 2.5 steps per sample: it used to write every 3 steps (2.4e-4 s).
    let options = CosimOptions {
        ssp: ssp(),
        step_s: 8e-5,
        algorithm: Algorithm::default(),
        stop_s: 0.01,
        crack_depth_mm: None,
        sample_rate_hz: 5_000.0,
        initial_inputs: Default::default(),
        scenario: Scenario::default(),
    };
    let err = run_cosim(&options, &mut |_| {}).unwrap_err().to_string();
    assert!(
        err.contains("sample_rate_hz") && err.contains("2.5"),
        "{err}"
    );
    let options = CosimOptions {
        sample_rate_hz: 2_500.0,
        ..options
    };
    let run = run_cosim(&options, &mut |_| {}).unwrap();
    let dt: Vec<f64> = run
        .channels
        .time_s
        .windows(2)
        .map(|w| w[1] - w[0])
        .collect();
    assert!(dt.iter().all(|d| (d - 4e-4).abs() < 1e-12), "{dt:?}");
}

#[test]
fn a_co_simulation_hands_its_rows_over_as_it_runs() {
    // Bounded memory (issue 12 item 3): run_cosim_into hands every decimated row to the sink
    // while the run goes, each within the decimator's latency of its communication point (its
    // delay and the rest of its block of 4 M rows, Decimator::latency), so
    // nothing of the run piles up in the master or in the output path; a co-simulation that held
    // its responses until the end would have handed over no row at the first progress reports.
    // The rows and the summary statistics are those of the run held in memory, bit for bit.
    use std::cell::Cell;
    use std::rc::Rc;
    struct Counting {
        rows: Rc<Cell<usize>>,
        kept: Channels,
    }
    impl ChannelSink for Counting {
        fn push(&mut self, t: f64, row: &[f64]) -> std::io::Result<()> {
            self.rows.set(self.rows.get() + 1);
            self.kept.push_row(t, row);
            Ok(())
        }
    }
    let options = CosimOptions {
        ssp: ssp(),
        step_s: 2e-5,
        algorithm: Algorithm::default(),
        stop_s: 0.02,
        crack_depth_mm: Some(CRACK_MM),
        sample_rate_hz: 5_000.0,
        scenario: Scenario::default(),
        initial_inputs: Default::default(),
    };
    let (steps, factor) = (1000usize, 10usize);
    let latency = Decimator::new(factor, 1).unwrap().latency();
    let rows = Rc::new(Cell::new(0));
    let mut sink = Counting {
        rows: Rc::clone(&rows),
        kept: Channels::with_capacity(0),
    };
    let mut behind = Vec::new();
    let mut progress = |f: f64| {
        // After step n the points t_0..t_{n-1} have gone through the decimator (t_n goes next):
        // output k is out once input k M + latency is in.
        let n = (f * steps as f64).round() as usize;
        let due = if n > latency {
            (n - 1 - latency) / factor + 1
        } else {
            0
        };
        behind.push((n, due, rows.get()));
    };
    let run = run_cosim_into(&options, &CosimControl::default(), &mut progress, &mut sink).unwrap();
    assert_eq!(behind.len(), steps);
    for &(n, due, handed) in &behind {
        assert!(
            handed >= due,
            "after {n} steps {handed} rows handed over, {due} due"
        );
    }
    // 0.02 s at 5 kHz: t = 0 and 100 samples.
    assert_eq!(rows.get(), 101);
    let held = run_cosim(&options, &mut |_| {}).unwrap();
    assert_eq!(sink.kept.names, held.channels.names);
    let bits = |c: &Channels| -> Vec<u64> {
        c.time_s
            .iter()
            .chain(c.data.iter().flatten())
            .map(|x| x.to_bits())
            .collect()
    };
    assert_eq!(bits(&sink.kept), bits(&held.channels));
    assert_eq!(run.summary.channels, held.summary.channels);
    assert_eq!(run.summary.channels, main_channel_stats(&held.channels));
}

#[test]
fn the_library_output_path_of_a_comparison_is_this_file_s() {
    // locogear cosim --compare and bench cosim compare through cosim::SameOutput
    // (standalone_same_output for the standalone side): the same rows, bit for bit, as
    // through_the_same_output above, at a communication step of 4 internal steps.
    let stop = 0.1;
    let internal = Scenario::default().step_s;
    let mut scenario = Scenario {
        duration_s: stop,
        ..Scenario::default()
    };
    scenario.crack.depth_mm = CRACK_MM;
    let (library, _) =
        standalone_same_output(&scenario, 4.0 * internal, 5, &COMPARED_CHANNELS).unwrap();
    let here = through_the_same_output(&standalone(stop, 1.0 / internal), 4, 5);
    // The compared channels, in channel order.
    let mut names = library.names.clone();
    names.sort();
    let mut compared = COMPARED_CHANNELS.map(String::from).to_vec();
    compared.sort();
    assert_eq!(names, compared);
    // 0.1 s at 2.5 kHz: t = 0 and 250 samples.
    assert_eq!(library.time_s.len(), 251);
    assert_eq!(library.time_s, here.time_s);
    for name in COMPARED_CHANNELS {
        let (a, b) = (library.get(name).unwrap(), here.get(name).unwrap());
        assert!(
            a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits()),
            "{name}"
        );
    }
}

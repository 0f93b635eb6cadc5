//! `locogear bench master`: the cost of the general SSP master per component step against the
//! locomotive's own run (issue 13: not more than 5 % slower). Both run `systems/locomotive.ssp`
//! with the same algorithm, step and duration: the locomotive view (`cosim::run_cosim`, the
//! standalone solver's channels through the decimator, what `locogear cosim` runs on the
//! locomotive) and the general run (`cosim::run_system`, what `locogear cosim --ssp FILE --record
//! ...` runs, recording the same variables into a sink that keeps nothing). The cost per component
//! step is the stepping loop's wall time over (components x steps); the runs alternate so that the
//! machine's load falls on both alike, and the medians are printed with their ratio. A third
//! figure is the general run of the 9-component `systems/locomotive-motors.ssp`.

use std::path::Path;

use locogear::cosim::general::{open_system, prepare};
use locogear::cosim::{CosimControl, CosimOptions, SystemRunOptions, locomotive_view, run_cosim};
use locogear::master::{Algorithm, InitialInputs, Timings};
use locogear::simulate::{DiscardChannels, Scenario};

use super::median;
use crate::cli::BadInput;

fn per_component_step_us(t: &Timings) -> f64 {
    let steps: usize = t.components.iter().map(|c| c.steps).sum();
    1e6 * t.stepping_s / steps.max(1) as f64
}

fn general(ssp: &Path, duration_s: f64, algorithm: Algorithm) -> anyhow::Result<Timings> {
    let control = CosimControl::default();
    // The same variables as the locomotive view records, when the system has them.
    let (_package, system) = open_system(ssp, &control.unpack)?;
    let record = locomotive_view(&system)
        .map(|columns| columns.iter().map(|c| c.var.to_string()).collect())
        .unwrap_or_default();
    drop(system);
    let options = SystemRunOptions {
        ssp: ssp.to_path_buf(),
        step_s: Some(2e-5),
        stop_s: Some(duration_s),
        algorithm,
        sample_rate_hz: None,
        record,
        start_values: Vec::new(),
        initial_inputs: InitialInputs::Exchanged,
    };
    let summary = prepare(&options, &control)?.run(&control, &mut DiscardChannels, &mut |_| {})?;
    Ok(summary.result.timings)
}

/// Run the benchmark: `repeats` alternating runs of each path.
pub fn run(
    ssp: &Path,
    motors_ssp: &Path,
    duration_s: f64,
    repeats: usize,
    algorithm: Algorithm,
) -> anyhow::Result<()> {
    for f in [ssp, motors_ssp] {
        if !f.is_file() {
            return Err(BadInput(format!(
                "{} is missing: run tools/build-fmus first",
                f.display()
            ))
            .into());
        }
    }
    let options = CosimOptions {
        ssp: ssp.to_path_buf(),
        step_s: 2e-5,
        algorithm,
        stop_s: duration_s,
        crack_depth_mm: None,
        sample_rate_hz: 1e4,
        initial_inputs: InitialInputs::Exchanged,
        scenario: Scenario::default(),
    };
    let (mut view, mut gen_us, mut view_master, mut gen_master, mut nine) =
        (Vec::new(), Vec::new(), Vec::new(), Vec::new(), Vec::new());
    for _ in 0..repeats.max(1) {
        let v = run_cosim(&options, &mut |_| {})?.timings;
        view.push(per_component_step_us(&v));
        view_master.push(100.0 * v.master_share());
        let g = general(ssp, duration_s, algorithm)?;
        gen_us.push(per_component_step_us(&g));
        gen_master.push(100.0 * g.master_share());
        nine.push(per_component_step_us(&general(
            motors_ssp, duration_s, algorithm,
        )?));
    }
    let (v, g) = (median(view), median(gen_us));
    println!(
        "bench master: {algorithm}, step 2e-5 s, {duration_s} s simulated, {} alternating runs \
         each (medians; the machine's load is in every figure)",
        repeats.max(1)
    );
    println!(
        "  locomotive view  ({}): {v:.2} us per component step, master share {:.1} %",
        ssp.display(),
        median(view_master)
    );
    println!(
        "  general --ssp run ({}): {g:.2} us per component step, master share {:.1} %",
        ssp.display(),
        median(gen_master)
    );
    println!("  ratio general / view = {:.3} (goal <= 1.05)", g / v);
    println!(
        "  general --ssp run ({}, 9 components): {:.2} us per component step",
        motors_ssp.display(),
        median(nine)
    );
    Ok(())
}

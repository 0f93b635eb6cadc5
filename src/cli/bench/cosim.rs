//! `locogear bench cosim`: accuracy and wall time of the co-simulation (Rust master,
//! LocomotiveTrack + four GearTransmission FMUs loaded from `systems/locomotive.ssp`) against the
//! standalone solver on the same scenario, for each algorithm and communication step asked for.
//!
//! Accuracy is point by point, e = rms(co - standalone) / rms(standalone) over the last half of
//! the run on [`COMPARED_CHANNELS`] (docs/cosimulation.md), printed beside the RMS difference.
//! Both solvers go through the same output path ([`SameOutput`], as tests/cosim.rs): their
//! instantaneous values at the communication points, then one decimator to the output rate, so
//! that e holds no difference of sampling grid or filter.
//! Goal (issue 17): e < 1 % on the three channels at the internal step and at 4 times it, the
//! whole co-simulation within 1.3 times the standalone wall time (stretch: 0.1 %, 1.05 times).

use std::path::Path;
use std::time::Instant;

use locogear::cosim::{
    COMPARED_CHANNELS, CosimControl, CosimOptions, SameOutput, compare_channels,
    run_cosim_into_with_points, standalone_same_output,
};
use locogear::master::Algorithm;
use locogear::simulate::scenario::decimation_factor;
use locogear::simulate::{Channels, DiscardChannels, Scenario};

use crate::cli::BadInput;

/// Run the benchmark on the first `duration_s` seconds of the default scenario.
pub fn run(
    ssp: &Path,
    duration_s: f64,
    crack_depth_mm: f64,
    steps: &[f64],
    algorithms: &[Algorithm],
    sample_hz: f64,
) -> anyhow::Result<()> {
    if !ssp.is_file() {
        return Err(BadInput(format!(
            "{} is missing: run tools/build-fmus first",
            ssp.display()
        ))
        .into());
    }
    let mut scenario = Scenario {
        duration_s,
        sample_rate_hz: sample_hz,
        ..Scenario::default()
    };
    scenario.crack.depth_mm = crack_depth_mm;
    println!(
        "bench cosim: default scenario, {duration_s} s simulated, internal step {} s, crack \
         {crack_depth_mm} mm on drive 1, output at {sample_hz} Hz on both sides (the values at \
         the communication points through one decimator)",
        scenario.step_s
    );
    println!(
        "  e = rms(co - standalone) / rms(standalone) over t >= {} s; in brackets |RMS(co) - \
         RMS(standalone)| / RMS(standalone)",
        0.5 * duration_s
    );
    // The standalone run at each communication step's grid (a run per distinct step), timed.
    let mut standalone: Vec<(f64, Channels, f64)> = Vec::new();
    let mut goal_met = true;
    let mut stretch_met = true;
    for &step_s in steps {
        for &algorithm in algorithms {
            let options = CosimOptions {
                ssp: ssp.to_path_buf(),
                step_s,
                algorithm,
                stop_s: duration_s,
                crack_depth_mm: Some(crack_depth_mm),
                sample_rate_hz: sample_hz,
                initial_inputs: Default::default(),
                scenario: scenario.clone(),
            };
            let factor = decimation_factor("bench.sample_hz", sample_hz, step_s)?;
            if !standalone.iter().any(|(h, _, _)| *h == step_s) {
                let t0 = Instant::now();
                let (channels, summary) =
                    standalone_same_output(&scenario, step_s, factor, &COMPARED_CHANNELS)?;
                let wall_s = t0.elapsed().as_secs_f64();
                println!(
                    "  standalone on the grid of H = {step_s:.1e} s: {wall_s:.3} s wall (time loop \
                     {:.3} s, RTF {:.2})",
                    summary.wall_s, summary.real_time_factor
                );
                standalone.push((step_s, channels, wall_s));
            }
            let (reference, standalone_s) = standalone
                .iter()
                .find(|(h, _, _)| *h == step_s)
                .map(|(_, c, w)| (c, *w))
                .expect("just computed");
            let mut points = SameOutput::new(&COMPARED_CHANNELS, 1, factor)?;
            let t1 = Instant::now();
            let cosim = run_cosim_into_with_points(
                &options,
                &CosimControl::default(),
                &mut |_| {},
                &mut DiscardChannels,
                &mut points,
            )?;
            let cosim_s = t1.elapsed().as_secs_f64();
            let compared = compare_channels(
                &points.channels,
                reference,
                &COMPARED_CHANNELS,
                0.5 * duration_s,
            )?;
            let ratio = cosim_s / standalone_s;
            println!(
                "  {algorithm:<13} H = {step_s:.1e} s: wall {cosim_s:.3} s = {ratio:.3} x standalone \
                 (initialisation {:.3} s, master's share of the stepping {:.1} %)",
                cosim.timings.initialization_s,
                100.0 * cosim.timings.master_share()
            );
            for c in &cosim.timings.components {
                println!(
                    "      {:<16} fmi2DoStep {:.3} s, get/set {:.3} s over {} steps",
                    c.name, c.do_step_s, c.exchange_s, c.steps
                );
            }
            // What the FMUs' own steps cost, before any exchange: a floor for this split.
            let stepping_s: f64 = cosim.timings.components.iter().map(|c| c.do_step_s).sum();
            println!(
                "      the FMUs' fmi2DoStep calls alone: {stepping_s:.3} s = {:.3} x standalone \
                 (the exchange and the master come on top)",
                stepping_s / standalone_s
            );
            for c in &compared {
                println!(
                    "      {:<20} e = {:9.3e} ({:.2} %)  rms diff = {:.4e} of rms {:.4e}  [{:.2e}]",
                    c.channel,
                    c.e,
                    100.0 * c.e,
                    c.rms_difference,
                    c.rms_reference,
                    c.rms_relative_difference
                );
            }
            if algorithm == Algorithm::default() {
                let worst = compared.iter().map(|c| c.e).fold(0.0, f64::max);
                goal_met &= worst < 0.01 && ratio <= 1.3;
                stretch_met &= worst < 0.001 && ratio <= 1.05;
            }
        }
    }
    if algorithms.contains(&Algorithm::default()) {
        println!(
            "  goal for the default algorithm ({}): e < 1 % on the three channels and wall <= 1.3 x \
             standalone: {}; stretch (e < 0.1 %, <= 1.05 x): {}",
            Algorithm::default(),
            if goal_met { "met" } else { "NOT met" },
            if stretch_met { "met" } else { "not met" }
        );
    }
    Ok(())
}

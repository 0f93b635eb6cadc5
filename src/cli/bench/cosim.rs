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

use locogear::cosim::{
    COMPARED_CHANNELS, CosimControl, CosimOptions, SameOutput, compare_channels,
    run_cosim_into_with_points, standalone_same_output,
};
use locogear::master::Algorithm;
use locogear::simulate::scenario::decimation_factor;
use locogear::simulate::{DiscardChannels, Scenario};

use super::{median, timed};

/// Wall and thread CPU times of repeated runs (s).
#[derive(Default)]
struct Times {
    wall: Vec<f64>,
    cpu: Vec<f64>,
}

impl Times {
    fn push(&mut self, wall_s: f64, cpu_s: Option<f64>) {
        self.wall.push(wall_s);
        if let Some(c) = cpu_s {
            self.cpu.push(c);
        }
    }

    /// The median CPU time, when every run has one.
    fn cpu_median(&self) -> Option<f64> {
        (!self.cpu.is_empty() && self.cpu.len() == self.wall.len())
            .then(|| median(self.cpu.clone()))
    }

    fn cpu_text(&self) -> String {
        self.cpu_median()
            .map(|c| format!(" (CPU {c:.3} s)"))
            .unwrap_or_default()
    }

    /// Median CPU time over that of `reference`.
    fn cpu_ratio(&self, reference: &Times) -> Option<f64> {
        Some(self.cpu_median()? / reference.cpu_median()?)
    }
}

/// Run the benchmark on the first `duration_s` seconds of the default scenario, timing
/// `repeats` alternating runs of the standalone solver and of each co-simulation.
pub fn run(
    ssp: &Path,
    duration_s: f64,
    crack_depth_mm: f64,
    steps: &[f64],
    algorithms: &[Algorithm],
    sample_hz: f64,
    repeats: usize,
) -> anyhow::Result<()> {
    let mut scenario = Scenario {
        duration_s,
        sample_rate_hz: sample_hz,
        ..Scenario::default()
    };
    scenario.crack.depth_mm = crack_depth_mm;
    println!(
        "bench cosim: {}, default scenario, {duration_s} s simulated, internal step {} s, crack \
         {crack_depth_mm} mm on drive 1, output at {sample_hz} Hz on both sides (the values at \
         the communication points through one decimator); {repeats} alternating timed runs of \
         the standalone solver and each co-simulation, medians",
        ssp.display(),
        scenario.step_s
    );
    println!(
        "  e = rms(co - standalone) / rms(standalone) over t >= {} s; in brackets |RMS(co) - \
         RMS(standalone)| / RMS(standalone)",
        0.5 * duration_s
    );
    let mut goal_met = true;
    let mut stretch_met = true;
    for &step_s in steps {
        let factor = decimation_factor("bench.sample_hz", sample_hz, step_s)?;
        // The standalone reference on this step's grid, for e (and its first timing).
        let standalone_run =
            || standalone_same_output(&scenario, step_s, factor, &COMPARED_CHANNELS);
        let (reference, wall_s, cpu_s) = timed(standalone_run);
        let (reference, _) = reference?;
        let mut standalone = Times::default();
        standalone.push(wall_s, cpu_s);
        // Each co-simulation run is paired with the standalone run just before it (the first
        // with the reference run above).
        let mut reference_unpaired = true;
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
            let mut co = Times::default();
            let mut ratios = Vec::new();
            let mut last = None;
            for _ in 0..repeats {
                if !std::mem::take(&mut reference_unpaired) {
                    let (run, wall_s, cpu_s) = timed(standalone_run);
                    run?;
                    standalone.push(wall_s, cpu_s);
                }
                let mut points = SameOutput::new(&COMPARED_CHANNELS, 1, factor)?;
                let (cosim, wall_s, cpu_s) = timed(|| {
                    run_cosim_into_with_points(
                        &options,
                        &CosimControl::default(),
                        &mut |_| {},
                        &mut DiscardChannels,
                        &mut points,
                    )
                });
                co.push(wall_s, cpu_s);
                ratios.push(wall_s / standalone.wall[standalone.wall.len() - 1]);
                last = Some((cosim?, points));
            }
            let (cosim, points) = last.expect("at least one run");
            let compared = compare_channels(
                &points.channels,
                &reference,
                &COMPARED_CHANNELS,
                0.5 * duration_s,
            )?;
            let ratio = median(ratios.clone());
            let standalone_s = median(standalone.wall.clone());
            println!(
                "  standalone on the grid of H = {step_s:.1e} s: median wall {standalone_s:.3} s{} \
                 over {} runs",
                standalone.cpu_text(),
                standalone.wall.len()
            );
            println!(
                "  {algorithm:<13} H = {step_s:.1e} s: median wall {:.3} s{} = {ratio:.3} x \
                 standalone (median of {} paired ratios, {:.3} to {:.3}{}; initialisation {:.3} \
                 s, master's share of the stepping {:.1} %)",
                median(co.wall.clone()),
                co.cpu_text(),
                ratios.len(),
                ratios.iter().copied().fold(f64::INFINITY, f64::min),
                ratios.iter().copied().fold(0.0, f64::max),
                co.cpu_ratio(&standalone)
                    .map(|r| format!("; CPU {r:.3} x"))
                    .unwrap_or_default(),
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
                "      the FMUs' fmi2DoStep calls alone (last run): {stepping_s:.3} s = {:.3} x \
                 the median standalone run (the exchange and the master come on top)",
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

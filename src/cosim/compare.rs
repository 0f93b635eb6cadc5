//! Point-by-point comparison of a co-simulated channel with the standalone (monolithic) solver's:
//! e = rms(co - mono) / rms(mono) over the samples at common times in a window, beside the
//! difference of the RMS values |RMS(co) - RMS(mono)| / RMS(mono) that hides phase errors
//! (docs/cosimulation.md).

use serde::Serialize;

use crate::InputError;
use crate::signal::decimate::Decimator;
use crate::simulate::channels::channel_specs;
use crate::simulate::{ChannelSink, Channels, RunSummary, Scenario, SimError, run_scenario_into};

/// The channels on which the co-simulation is judged (docs/cosimulation.md): motor and axle-box
/// vertical accelerations of the cracked drive's axle and its mesh force.
pub const COMPARED_CHANNELS: [&str; 3] =
    ["motor[1].acc_z", "wheelset[1].acc_z", "drive[1].mesh_force"];

/// One channel compared over a window.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PointComparison {
    /// Channel name.
    pub channel: String,
    /// e = rms(co - mono) / rms(mono), point by point (-).
    pub e: f64,
    /// rms(co - mono), in the channel's unit.
    pub rms_difference: f64,
    /// rms(mono), in the channel's unit.
    pub rms_reference: f64,
    /// |RMS(co) - RMS(mono)| / RMS(mono) (-): blind to phase.
    pub rms_relative_difference: f64,
    /// Samples compared.
    pub samples: usize,
}

/// Why two recordings could not be compared.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum CompareError {
    /// A channel is missing from one side.
    #[error("channel {0} missing")]
    MissingChannel(String),
    /// Too few samples at common times in the window.
    #[error(
        "channel {channel}: only {common} of the reference's {reference} samples from t = {from_s} s \
         have a co-simulated sample at the same time (sample both at the same rate)"
    )]
    Misaligned {
        /// Channel.
        channel: String,
        /// Common samples found.
        common: usize,
        /// Reference samples in the window.
        reference: usize,
        /// Window start (s).
        from_s: f64,
    },
    /// The reference is identically zero in the window.
    #[error("channel {0}: the reference is zero in the window, e is undefined")]
    ZeroReference(String),
}

/// Compare channel `name` of `co` with `reference` over the samples with t >= `from_s` whose
/// times coincide (within 1e-9 s); every reference sample of the window must have a partner.
pub fn compare_channel(
    co: &Channels,
    reference: &Channels,
    name: &str,
    from_s: f64,
) -> Result<PointComparison, CompareError> {
    let missing = || CompareError::MissingChannel(name.to_string());
    let a = co.get(name).ok_or_else(missing)?;
    let b = reference.get(name).ok_or_else(missing)?;
    const SAME_TIME_S: f64 = 1e-9;
    let (mut i, mut j) = (0usize, 0usize);
    let (mut diff2, mut ref2, mut co2, mut n, mut window) = (0.0, 0.0, 0.0, 0usize, 0usize);
    while j < reference.time_s.len() {
        let tb = reference.time_s[j];
        if tb < from_s - SAME_TIME_S {
            j += 1;
            continue;
        }
        window += 1;
        while i < co.time_s.len() && co.time_s[i] < tb - SAME_TIME_S {
            i += 1;
        }
        if i < co.time_s.len() && (co.time_s[i] - tb).abs() <= SAME_TIME_S {
            let d = a[i] - b[j];
            diff2 += d * d;
            ref2 += b[j] * b[j];
            co2 += a[i] * a[i];
            n += 1;
        }
        j += 1;
    }
    if n == 0 || n < window {
        return Err(CompareError::Misaligned {
            channel: name.to_string(),
            common: n,
            reference: window,
            from_s,
        });
    }
    if ref2 == 0.0 {
        return Err(CompareError::ZeroReference(name.to_string()));
    }
    let count = n as f64;
    let (rms_d, rms_r, rms_c) = (
        (diff2 / count).sqrt(),
        (ref2 / count).sqrt(),
        (co2 / count).sqrt(),
    );
    Ok(PointComparison {
        channel: name.to_string(),
        e: rms_d / rms_r,
        rms_difference: rms_d,
        rms_reference: rms_r,
        rms_relative_difference: (rms_c - rms_r).abs() / rms_r,
        samples: n,
    })
}

/// [`compare_channel`] on each of `names`.
pub fn compare_channels(
    co: &Channels,
    reference: &Channels,
    names: &[&str],
    from_s: f64,
) -> Result<Vec<PointComparison>, CompareError> {
    names
        .iter()
        .map(|n| compare_channel(co, reference, n, from_s))
        .collect()
}

/// The common output path of a point-by-point comparison: a sink for the instantaneous rows of
/// one solver (every channel of [`channel_specs`], in that order) that keeps every `every`-th row
/// from the first, only the channels named, and passes them through one [`Decimator`] by
/// `factor`; the result stays in memory (a few channels at the output rate). Feeding the
/// co-simulation's communication points (`every` = 1) and the standalone solver's integration
/// steps (`every` = communication step / internal step) through the same path compares the
/// solvers, not two sampling grids or two filters (docs/cosimulation.md).
#[derive(Debug, Clone)]
pub struct SameOutput {
    every: usize,
    seen: usize,
    columns: Vec<usize>,
    row: Vec<f64>,
    decimator: Decimator,
    finished: bool,
    /// The decimated rows of the channels named.
    pub channels: Channels,
}

impl SameOutput {
    /// Keeps the channels of [`channel_specs`] named in `names` (in that order), every
    /// `every`-th row, decimated by `factor` (1..=[`crate::signal::decimate::MAX_FACTOR`]).
    pub fn new(names: &[&str], every: usize, factor: usize) -> Result<Self, InputError> {
        InputError::check_positive("compare every", every as f64)?;
        let specs = channel_specs();
        let columns: Vec<usize> = (0..specs.len())
            .filter(|&i| names.contains(&specs[i].0.as_str()))
            .collect();
        Ok(Self {
            every,
            seen: 0,
            row: vec![0.0; columns.len()],
            decimator: Decimator::new(factor, columns.len())?,
            finished: false,
            channels: Channels {
                names: columns.iter().map(|&i| specs[i].0.clone()).collect(),
                units: columns.iter().map(|&i| specs[i].1).collect(),
                time_s: Vec::new(),
                data: vec![Vec::new(); columns.len()],
            },
            columns,
        })
    }
}

impl SameOutput {
    /// The decimation factor of the output path.
    pub fn decimator_factor(&self) -> usize {
        self.decimator.factor()
    }
}

impl ChannelSink for SameOutput {
    fn push(&mut self, t: f64, row: &[f64]) -> std::io::Result<()> {
        let taken = self.seen % self.every == 0;
        self.seen += 1;
        if !taken {
            return Ok(());
        }
        for (x, &c) in self.row.iter_mut().zip(&self.columns) {
            *x = row[c];
        }
        let channels = &mut self.channels;
        self.decimator
            .push(t, &self.row, &mut |t, y| -> std::io::Result<()> {
                channels.push_row(t, y);
                Ok(())
            })
    }

    fn finish(&mut self) -> std::io::Result<()> {
        if std::mem::replace(&mut self.finished, true) {
            return Ok(());
        }
        let channels = &mut self.channels;
        self.decimator.finish(&mut |t, y| -> std::io::Result<()> {
            channels.push_row(t, y);
            Ok(())
        })
    }
}

/// How many internal steps of `scenario` one communication step `step_s` spans (a whole number,
/// else the two solvers have no common instants to compare).
pub fn internal_steps_per(step_s: f64, scenario: &Scenario) -> Result<usize, InputError> {
    let ratio = step_s / scenario.step_s;
    let whole = ratio.round();
    if whole < 1.0 || (ratio - whole).abs() > 1e-6 * whole {
        return Err(InputError::new(
            "cosim.step_s",
            step_s,
            format!(
                "must be a whole multiple of the standalone solver's step {} s to compare the \
                 two point by point",
                scenario.step_s
            ),
        ));
    }
    Ok(whole as usize)
}

/// The standalone run of `scenario` through the common output path of a comparison with a
/// co-simulation at communication step `step_s` whose output is decimated by `factor`: the
/// integration's instantaneous rows (output at 1 / internal step) at every communication point,
/// then one [`Decimator`] by `factor` ([`SameOutput`]), on the channels `names`.
pub fn standalone_same_output(
    scenario: &Scenario,
    step_s: f64,
    factor: usize,
    names: &[&str],
) -> Result<(Channels, RunSummary), SimError> {
    let every = internal_steps_per(step_s, scenario)?;
    let raw = Scenario {
        sample_rate_hz: 1.0 / scenario.step_s,
        ..scenario.clone()
    };
    let mut sink = SameOutput::new(names, every, factor)?;
    let summary = run_scenario_into(&raw, &mut |_| {}, &mut sink)?;
    sink.finish()?;
    Ok((sink.channels, summary))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn channels(time_s: Vec<f64>, x: Vec<f64>) -> Channels {
        Channels {
            names: vec!["x".into()],
            units: vec!["m"],
            time_s,
            data: vec![x],
        }
    }

    #[test]
    fn a_phase_shift_shows_in_e_and_not_in_the_rms() {
        // sin(t) against sin(t + phi): equal RMS, e = |2 sin(phi / 2)| for whole periods.
        let phi = 0.1f64;
        let t: Vec<f64> = (0..20_000).map(|i| i as f64 * 1e-3).collect();
        let tau = std::f64::consts::TAU;
        let mono = channels(t.clone(), t.iter().map(|t| (tau * t).sin()).collect());
        let co = channels(t.clone(), t.iter().map(|t| (tau * t + phi).sin()).collect());
        let c = compare_channel(&co, &mono, "x", 10.0).unwrap();
        assert!((c.e - 2.0 * (phi / 2.0).sin()).abs() < 1e-3, "{c:?}");
        assert!(c.rms_relative_difference < 1e-3, "{c:?}");
        assert_eq!(c.samples, 10_000);
    }

    #[test]
    fn samples_at_other_times_are_refused() {
        let mono = channels(vec![0.0, 1.0, 2.0], vec![1.0, 2.0, 3.0]);
        let co = channels(vec![0.0, 1.5, 2.0], vec![1.0, 2.0, 3.0]);
        assert!(matches!(
            compare_channel(&co, &mono, "x", 0.0),
            Err(CompareError::Misaligned { common: 2, .. })
        ));
        // a coarser reference inside a finer co-simulation is fine
        let fine = channels(vec![0.0, 0.5, 1.0, 1.5, 2.0], vec![1.0, 0.0, 2.0, 0.0, 3.0]);
        assert_eq!(compare_channel(&fine, &mono, "x", 0.0).unwrap().e, 0.0);
    }
}

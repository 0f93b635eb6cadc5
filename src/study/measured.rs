//! A case's channels through the measurement chain ([`crate::measurement`]): every vibration
//! channel through the accelerometer and the DAQ, the synchronous average with the tachometer
//! pulses (or, without a tachometer stage, with the simulated pinion angle at the DAQ's sample
//! times), then the same indicators as the noise-free path.
//!
//! Seeds: channel `c` draws its sensor noise from `stream_seed(seed, c)`, the tachometer its
//! jitter from `stream_seed(seed, TACHOMETER_STREAM)`; `seed` is the chain's seed plus the
//! replica number, so every case of a replica sees the same noise realisation (paired cases) and
//! every replica another one.

use super::StudyError;
use super::case::{ChannelResult, analysis_config, channel, channel_result};
use super::config::{StudyConfig, TACHOMETER_CHANNEL};
use crate::InputError;
use crate::measurement::stream_seed;
use crate::signal::{analyze_angle, analyze_asa, asa_from_pulse_train};
use crate::simulate::Channels;

/// Noise stream of the tachometer jitter.
pub(crate) const TACHOMETER_STREAM: u64 = 1 << 32;

/// ASA and indicators of every study channel as the chain measures them, after the transient.
pub(crate) fn analyse_measured(
    cfg: &StudyConfig,
    case: usize,
    run: &Channels,
) -> Result<Vec<ChannelResult>, StudyError> {
    let chain = &cfg.measurement;
    let n = run.time_s.len();
    if n < 2 {
        return Err(StudyError::case(
            case,
            InputError::new("duration_s", cfg.duration_s, "leaves fewer than 2 samples"),
        ));
    }
    let input_err = |source| StudyError::case(case, source);
    let fs_in = (n - 1) as f64 / (run.time_s[n - 1] - run.time_s[0]);
    let fs_out = chain.output_rate_hz(fs_in);
    let dt_out = 1.0 / fs_out;
    let angle = channel(run, TACHOMETER_CHANNEL)?;
    let pulses = match &chain.tachometer {
        Some(t) => Some(
            t.pulses(
                &run.time_s,
                angle,
                stream_seed(chain.seed, TACHOMETER_STREAM),
            )
            .map_err(input_err)?,
        ),
        None => None,
    };
    let acfg = analysis_config(cfg);
    cfg.channels
        .iter()
        .enumerate()
        .map(|(c, name)| {
            let measured = chain
                .measure(
                    channel(run, name)?,
                    fs_in,
                    stream_seed(chain.seed, c as u64),
                )
                .map_err(input_err)?;
            let first = ((cfg.transient_s - run.time_s[0]) * fs_out).ceil().max(0.0) as usize;
            if measured.len() < first + 2 {
                return Err(input_err(InputError::new(
                    "transient_s",
                    cfg.transient_s,
                    "leaves fewer than 2 measured samples to analyse",
                )));
            }
            let signal = &measured[first..];
            let start_s = run.time_s[0] + first as f64 * dt_out;
            let analysis = match &pulses {
                Some(p) => asa_from_pulse_train(
                    signal,
                    start_s,
                    dt_out,
                    &p.times_s,
                    p.pulses_per_rev,
                    p.first_pulse,
                    &acfg.asa,
                )
                .and_then(|asa| analyze_asa(asa, &acfg)),
                None => {
                    let at = |t: f64| interpolate(&run.time_s, angle, t);
                    let shaft: Vec<f64> = (0..signal.len())
                        .map(|i| at(start_s + i as f64 * dt_out))
                        .collect();
                    analyze_angle(signal, &shaft, dt_out, &acfg)
                }
            }
            .map_err(|source| StudyError::Analysis {
                case,
                channel: name.clone(),
                source,
            })?;
            Ok(channel_result(run, name, analysis))
        })
        .collect()
}

/// Linear interpolation of `y(x)` at `x0` (`x` increasing; clamped at the ends).
fn interpolate(x: &[f64], y: &[f64], x0: f64) -> f64 {
    let i = x.partition_point(|&v| v <= x0).clamp(1, x.len() - 1);
    let (xa, xb) = (x[i - 1], x[i]);
    y[i - 1] + (y[i] - y[i - 1]) * (x0 - xa) / (xb - xa)
}

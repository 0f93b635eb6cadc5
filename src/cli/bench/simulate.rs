//! `locogear bench simulate`: real-time factor of the default scenario on one core for runs of
//! several durations, DOFs, time per step, peak memory, and where the time goes.

use locogear::simulate::standalone::run_locomotive_into;
use locogear::simulate::{DiscardChannels, Scenario, build_locomotive};

use super::median;

/// Peak resident memory of this process (kB), `VmHWM` of `/proc/self/status`.
fn peak_memory_kb() -> Option<u64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    line.split_whitespace().nth(1)?.parse().ok()
}

/// CPU time this thread has run (s), the first field of `/proc/thread-self/schedstat` (ns): on a
/// shared machine the wall time includes waiting for a core, the CPU time does not.
fn thread_cpu_s() -> Option<f64> {
    let text = std::fs::read_to_string("/proc/thread-self/schedstat").ok()?;
    let ns: f64 = text.split_whitespace().next()?.parse().ok()?;
    Some(ns * 1e-9)
}

fn memory() -> String {
    match peak_memory_kb() {
        Some(kb) => format!("{:.1} MB", kb as f64 / 1024.0),
        None => "n/a (/proc/self/status)".into(),
    }
}

/// Least CPU time of a segment of [`timed_run`] (s).
const SEGMENT_CPU_S: f64 = 0.05;

/// CPU time per step of one run: over the time loop (from the first progress report to the end)
/// and per segment of at least [`SEGMENT_CPU_S`] of CPU time (between progress reports).
struct CpuPerStep {
    /// Whole time loop (us per step), or the wall time per step without a CPU clock.
    whole_us: f64,
    /// Median over the segments (us per step): robust against the other processes' bursts on a
    /// shared machine.
    median_segment_us: f64,
    /// Real-time factor on the thread's CPU time (NaN without a CPU clock).
    cpu_rtf: f64,
}

/// One run of `s` on one thread, its rows discarded; returns the summary and its CPU per step.
fn timed_run(s: &Scenario) -> anyhow::Result<(locogear::simulate::RunSummary, CpuPerStep)> {
    let (mut loco, start) = build_locomotive(s)?;
    let mut marks: Vec<(f64, f64)> = Vec::new();
    let r = run_locomotive_into(
        s,
        &mut loco,
        start,
        &mut |f| {
            // A segment ends at the first progress report after SEGMENT_CPU_S of CPU time (the
            // thread's CPU clock advances at the scheduler's ticks, a few ms apart).
            if let Some(cpu) = thread_cpu_s()
                && marks
                    .last()
                    .is_none_or(|&(_, last)| cpu - last >= SEGMENT_CPU_S)
            {
                marks.push((f, cpu));
            }
        },
        |_, _| None,
        &mut DiscardChannels,
    )?;
    let end = thread_cpu_s();
    let steps = r.steps as f64;
    let mut segments: Vec<f64> = marks
        .windows(2)
        .filter(|w| w[1].0 > w[0].0)
        .map(|w| (w[1].1 - w[0].1) / ((w[1].0 - w[0].0) * steps) * 1e6)
        .collect();
    let cpu = match (marks.first(), end) {
        (Some(&(f0, a)), Some(b)) if f0 < 1.0 => {
            if let Some(&(f_last, c)) = marks.last()
                && f_last < 1.0
                && b - c >= SEGMENT_CPU_S
            {
                segments.push((b - c) / ((1.0 - f_last) * steps) * 1e6);
            }
            CpuPerStep {
                whole_us: (b - a) / ((1.0 - f0) * steps) * 1e6,
                median_segment_us: if segments.is_empty() {
                    f64::NAN
                } else {
                    median(segments)
                },
                cpu_rtf: (1.0 - f0) * r.simulated_s / (b - a).max(1e-9),
            }
        }
        _ => CpuPerStep {
            whole_us: r.wall_s / steps * 1e6,
            median_segment_us: f64::NAN,
            cpu_rtf: f64::NAN,
        },
    };
    Ok((r, cpu))
}

/// Run the benchmark: for each duration, `repeats` runs of the default scenario of that duration
/// (outputs computed at the default rate and their statistics kept, the rows discarded, as
/// `simulate` streams them to disk), then the shortest run again on the longest run's
/// irregularity table (to tell the table's size from the run's length), then one profiled run of
/// the shortest.
pub fn run(repeats: usize, durations: &[f64]) -> anyhow::Result<()> {
    let base = Scenario::default();
    println!(
        "bench simulate: default scenario ({} km/h, class {}, step {} s, {} Hz output), track \
         model {:?}, one thread, vector loops {}",
        base.speed_kmh,
        base.irregularity.class,
        base.step_s,
        base.sample_rate_hz,
        base.track.model,
        locogear::simd::active_level()
    );
    // (duration, whole-loop and median-segment CPU per step)
    let mut per_step: Vec<(f64, f64, f64)> = Vec::new();
    for &duration_s in durations {
        let s = Scenario {
            duration_s,
            ..base.clone()
        };
        let (mut rtf, mut whole, mut segment, mut cpu_rtf) =
            (Vec::new(), Vec::new(), Vec::new(), Vec::new());
        let mut dofs = 0;
        for _ in 0..repeats.max(1) {
            let (r, cpu) = timed_run(&s)?;
            whole.push(cpu.whole_us);
            segment.push(cpu.median_segment_us);
            cpu_rtf.push(cpu.cpu_rtf);
            rtf.push(r.real_time_factor);
            dofs = r.dofs;
        }
        let (us, seg) = (median(whole), median(segment));
        per_step.push((duration_s, us, seg));
        println!(
            "  {duration_s:>6} s: real-time factor {:.2} on the wall clock (median of {}), {:.2} on \
             the thread's CPU time; {us:.2} us CPU per step ({seg:.2} median over segments of 50 ms CPU), \
             {dofs} DOFs ({} vehicle incl. pinions + {} track); peak memory so far {}",
            median(rtf.clone()),
            rtf.len(),
            median(cpu_rtf),
            locogear::vehicle::dofs::VEHICLE_DOFS,
            dofs - locogear::vehicle::dofs::VEHICLE_DOFS,
            memory()
        );
    }
    let shortest = per_step.iter().copied().min_by(|a, b| a.0.total_cmp(&b.0));
    let longest = per_step.iter().copied().max_by(|a, b| a.0.total_cmp(&b.0));
    if let (Some(first), Some(last)) = (shortest, longest) {
        println!(
            "  CPU cost per step of the longest run against the shortest: {:+.1} % over the \
             whole loop, {:+.1} % on the median segment (goal within 10 %)",
            100.0 * (last.1 / first.1 - 1.0),
            100.0 * (last.2 / first.2 - 1.0)
        );
        if last.0 > first.0 {
            // The shortest run again, its irregularity table as large as the longest run's
            // (the line covered is set by the run's length and the track's end margins; the
            // margins move the start along the line, not the window or its DOFs).
            let long = Scenario {
                duration_s: last.0,
                ..base.clone()
            };
            let length = |s: &Scenario| -> anyhow::Result<f64> {
                let v = s.validate()?;
                Ok(locogear::simulate::standalone::irregularity_length_m(
                    v.model(),
                    v.distance_m(),
                ))
            };
            let mut s = Scenario {
                duration_s: first.0,
                ..base.clone()
            };
            let missing = length(&long)? - length(&s)?;
            s.track.end_margin_m += 0.5 * missing.max(0.0);
            let (_, cpu) = timed_run(&s)?;
            println!(
                "  {} s run on the {} s run's irregularity table ({:.1} km): {:.2} us CPU per step \
                 ({:.2} median over segments of 50 ms CPU), {:+.1} % / {:+.1} % against the {} s run",
                first.0,
                last.0,
                length(&s)? / 1e3,
                cpu.whole_us,
                cpu.median_segment_us,
                100.0 * (cpu.whole_us / first.1 - 1.0),
                100.0 * (cpu.median_segment_us / first.2 - 1.0),
                first.0
            );
        }
    }
    let shortest = durations.iter().copied().fold(f64::INFINITY, f64::min);
    if shortest.is_finite() {
        let s = Scenario {
            duration_s: shortest,
            ..base
        };
        let (mut loco, start) = build_locomotive(&s)?;
        loco.core.set_profiling(true);
        let r = run_locomotive_into(
            &s,
            &mut loco,
            start,
            &mut |_| {},
            |_, _| None,
            &mut DiscardChannels,
        )?;
        let t = loco.core.timers().copied().unwrap_or_default();
        let parts = t.track_s + t.contact_s + t.vehicle_s + t.drives_s;
        let share = |x: f64| 100.0 * x / r.wall_s;
        println!(
            "  profiled {shortest} s run: track {:.0} %, contact {:.0} %, vehicle {:.0} %, drives \
             {:.0} %, integrator, window and loop {:.0} %",
            share(t.track_s),
            share(t.contact_s),
            share(t.vehicle_s),
            share(t.drives_s),
            share(r.wall_s - parts)
        );
    }
    println!("  peak memory (VmHWM): {}", memory());
    Ok(())
}

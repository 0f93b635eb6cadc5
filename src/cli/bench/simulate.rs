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

/// Run the benchmark: for each duration, `repeats` runs of the default scenario of that duration
/// (outputs computed at the default rate and their statistics kept, the rows discarded, as
/// `simulate` streams them to disk), then one profiled run of the shortest.
pub fn run(repeats: usize, durations: &[f64]) -> anyhow::Result<()> {
    let base = Scenario::default();
    println!(
        "bench simulate: default scenario ({} km/h, class {}, step {} s, {} Hz output), track \
         model {:?}, one thread",
        base.speed_kmh, base.irregularity.class, base.step_s, base.sample_rate_hz, base.track.model
    );
    let mut per_step = Vec::new();
    for &duration_s in durations {
        let s = Scenario {
            duration_s,
            ..base.clone()
        };
        let (mut rtf, mut us, mut cpu_rtf) = (Vec::new(), Vec::new(), Vec::new());
        let mut dofs = 0;
        for _ in 0..repeats.max(1) {
            let (mut loco, start) = build_locomotive(&s)?;
            // CPU time of the time loop only: from the first progress report (after 1/200 of
            // the steps; the initial state and the first steps before it are left out) to the end.
            let mut first: Option<(f64, Option<f64>)> = None;
            let r = run_locomotive_into(
                &s,
                &mut loco,
                start,
                &mut |f| {
                    if first.is_none() {
                        first = Some((f, thread_cpu_s()));
                    }
                },
                |_, _| false,
                &mut DiscardChannels,
            )?;
            match (first, thread_cpu_s()) {
                (Some((f0, Some(a))), Some(b)) if f0 < 1.0 => {
                    let (simulated, steps) =
                        ((1.0 - f0) * r.simulated_s, (1.0 - f0) * r.steps as f64);
                    cpu_rtf.push(simulated / (b - a).max(1e-9));
                    us.push((b - a) / steps * 1e6);
                }
                _ => us.push(r.wall_s / r.steps as f64 * 1e6),
            }
            rtf.push(r.real_time_factor);
            dofs = r.dofs;
        }
        let us = median(us);
        per_step.push(us);
        println!(
            "  {duration_s:>6} s: real-time factor {:.2} on the wall clock (median of {}), {:.2} on \
             the thread's CPU time; {us:.2} us CPU per step, {dofs} DOFs ({} vehicle incl. pinions + \
             {} track); peak memory so far {}",
            median(rtf.clone()),
            rtf.len(),
            if cpu_rtf.is_empty() {
                f64::NAN
            } else {
                median(cpu_rtf.clone())
            },
            locogear::vehicle::dofs::VEHICLE_DOFS,
            dofs - locogear::vehicle::dofs::VEHICLE_DOFS,
            memory()
        );
    }
    if let (Some(first), Some(last)) = (per_step.first(), per_step.last()) {
        println!(
            "  CPU cost per step of the longest run against the shortest: {:+.1} % (goal within 10 %)",
            100.0 * (last / first - 1.0)
        );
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
            |_, _| false,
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

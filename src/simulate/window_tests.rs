//! The moving track window against the full track it replaces (docs/model.md section 6).

use super::scenario::Scenario;
use super::standalone::{build_locomotive, run_locomotive};
use crate::track::TrackModelKind;

/// The 3 s scenario of the comparison: 100 km/h, class 6 irregularity (the default), 5 mm crack
/// on drive 1, 10 kHz output, on the track `model` with the window attenuation `attenuation`.
fn scenario(model: TrackModelKind, attenuation: f64) -> Scenario {
    let mut s = Scenario {
        duration_s: 3.0,
        sample_rate_hz: 10_000.0,
        ..Scenario::default()
    };
    s.crack.depth_mm = 5.0;
    s.track.model = model;
    s.track.window_attenuation = attenuation;
    s
}

const CHANNELS: [&str; 4] = [
    "wheel_rail[1].wheel_load",
    "wheelset[1].acc_z",
    "motor[1].acc_z",
    "drive[1].mesh_force",
];

/// The four channels over the last 2 s (after the first second).
fn run(s: &Scenario) -> (usize, Vec<Vec<f64>>) {
    let (mut loco, start) = build_locomotive(s).unwrap();
    let r = run_locomotive(s, &mut loco, start, &mut |_| {}, |_, _| None).unwrap();
    let skip = r.channels.time_s.iter().take_while(|&&t| t < 1.0).count();
    let signals = CHANNELS
        .iter()
        .map(|c| r.channels.get(c).unwrap()[skip..].to_vec())
        .collect();
    (r.summary.dofs, signals)
}

/// `rms(a - b) / rms(b)`, the mean removed from neither (forces carry their static part).
fn relative_rms(a: &[f64], b: &[f64]) -> f64 {
    let d: f64 = a.iter().zip(b).map(|(x, y)| (x - y) * (x - y)).sum();
    let r: f64 = b.iter().map(|y| y * y).sum();
    (d / r).sqrt()
}

/// `rms(a - b) / rms(b - mean b)`: the difference against the dynamic part only.
fn relative_rms_dynamic(a: &[f64], b: &[f64]) -> f64 {
    let mean = b.iter().sum::<f64>() / b.len() as f64;
    let d: f64 = a.iter().zip(b).map(|(x, y)| (x - y) * (x - y)).sum();
    let r: f64 = b.iter().map(|y| (y - mean) * (y - mean)).sum();
    (d / r).sqrt()
}

/// Frequency of the largest Hann-windowed amplitude of `x` (10 kHz) within `[lo, hi]` Hz.
fn peak_hz(x: &[f64], lo: f64, hi: f64) -> f64 {
    use rustfft::FftPlanner;
    use rustfft::num_complex::Complex64;
    let n = x.len();
    let mean = x.iter().sum::<f64>() / n as f64;
    let mut buf: Vec<Complex64> = x
        .iter()
        .enumerate()
        .map(|(i, v)| {
            let w = 0.5 - 0.5 * (std::f64::consts::TAU * i as f64 / n as f64).cos();
            Complex64::new((v - mean) * w, 0.0)
        })
        .collect();
    FftPlanner::new().plan_fft_forward(n).process(&mut buf);
    let df = 10_000.0 / n as f64;
    let (bin, _) = buf[..n / 2]
        .iter()
        .enumerate()
        .filter(|(i, _)| (lo..=hi).contains(&(*i as f64 * df)))
        .max_by(|a, b| a.1.norm().total_cmp(&b.1.norm()))
        .unwrap();
    bin as f64 * df
}

#[test]
fn the_window_reproduces_the_full_track_and_converges_with_its_margin() {
    // Reference: the full track of the run (about 138 m, 20 m beyond the vehicle at the start,
    // still 20 m ahead at the end). The window margins follow from the least-decaying rail wave
    // (TrackParams::window_margin_m); the criterion is e < 1 % on these channels.
    let (full_dofs, full) = run(&scenario(TrackModelKind::Full, 1e-3));
    let mut errors = Vec::new();
    for attenuation in [1e-1, 1e-2, 1e-3] {
        let (dofs, window) = run(&scenario(TrackModelKind::Window, attenuation));
        let e: Vec<f64> = window
            .iter()
            .zip(&full)
            .map(|(w, f)| relative_rms(w, f))
            .collect();
        let e_dyn: Vec<f64> = window
            .iter()
            .zip(&full)
            .map(|(w, f)| relative_rms_dynamic(w, f))
            .collect();
        println!(
            "attenuation {attenuation:e}: {dofs} DOFs (full {full_dofs}); e = {e:?}, \
             against the dynamic part {e_dyn:?}"
        );
        errors.push(e_dyn);
        if attenuation == 1e-3 {
            assert!(dofs < full_dofs, "window {dofs} DOFs, full {full_dofs}");
            for ((name, e), e_dyn) in CHANNELS.iter().zip(&e).zip(&errors[2]) {
                assert!(*e < 0.01, "{name}: e = {e:.3e}");
                // The forces' static part hides nothing: even against the dynamic part alone the
                // window stays within 1 %.
                assert!(
                    *e_dyn < 0.01,
                    "{name}: e against the dynamic part = {e_dyn:.3e}"
                );
            }
            // The 849 Hz mesh line (z2 f_axle = 120 x 7.074 Hz) and the crack's first pinion
            // sidebands (f_mesh +- 36.9 Hz) at the same frequencies on both tracks.
            let f_mesh = 120.0 * (100.0 / 3.6) / (std::f64::consts::TAU * 0.625);
            let f_pinion = f_mesh / 23.0;
            for (c, (w, f)) in window.iter().zip(&full).enumerate().skip(1) {
                for (lo, hi) in [
                    (f_mesh - 10.0, f_mesh + 10.0),
                    (f_mesh - f_pinion - 5.0, f_mesh - f_pinion + 5.0),
                    (f_mesh + f_pinion - 5.0, f_mesh + f_pinion + 5.0),
                ] {
                    let (pw, pf) = (peak_hz(w, lo, hi), peak_hz(f, lo, hi));
                    assert_eq!(pw, pf, "{}: peak in [{lo:.1}, {hi:.1}] Hz", CHANNELS[c]);
                }
            }
        }
    }
    // Longer margins, smaller differences: on every channel e falls from A = 1e-1 (margins about
    // 4 m) through 1e-2 (8 m) to 1e-3 (12 m).
    for (c, name) in CHANNELS.iter().enumerate() {
        let e: Vec<f64> = errors.iter().map(|e| e[c]).collect();
        assert!(
            e[2] < e[1] && e[1] < e[0],
            "{name}: e {e:?} for A = 1e-1, 1e-2, 1e-3"
        );
    }
}

#[test]
fn the_window_dofs_do_not_depend_on_the_duration() {
    // Built, not run: the model of a 60 s run has as many DOFs as that of a 1 s run on the
    // window; the full track grows with the distance (sanity check that the test can fail).
    let dofs = |model, duration_s| {
        let mut s = Scenario {
            duration_s,
            ..Scenario::default()
        };
        s.track.model = model;
        build_locomotive(&s).unwrap().0.dofs()
    };
    let (w1, w60) = (
        dofs(TrackModelKind::Window, 1.0),
        dofs(TrackModelKind::Window, 60.0),
    );
    let (f1, f60) = (
        dofs(TrackModelKind::Full, 1.0),
        dofs(TrackModelKind::Full, 60.0),
    );
    println!("window: {w1} DOFs (1 s), {w60} (60 s); full: {f1} (1 s), {f60} (60 s)");
    assert_eq!(w1, w60);
    assert!(f60 > 5 * f1 / 2, "full track: {f1} and {f60} DOFs");
    assert!(w1 < f1);
}

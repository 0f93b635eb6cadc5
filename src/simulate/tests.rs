//! Coupled-model checks: statics against the axle loads, gear mesh in the loop, errors.

use rustfft::FftPlanner;
use rustfft::num_complex::Complex64;

use super::assembly::{
    ExternalDriveLocomotive, LOCOMOTIVE_TRACK_START, MonolithicLocomotive, SimError,
};
use super::scenario::Scenario;
use super::standalone::{build_locomotive, build_locomotive_on, run_locomotive};
use super::track_model::{RigidTrack, TrackModel};
use crate::drive::{DriveInputs, DriveUnit, MeshState, MeshStiffness};
use crate::gear::TvmsTable;
use crate::integrate::{SecondOrderSystem, Zhai};
use crate::irregularity::IrregularityParams;
use crate::vehicle::DriveLoads;
use crate::vehicle::dofs::{self, AXLES, BODY_DOFS, Z};
use crate::vehicle::params::GRAVITY_M_S2;

/// Hann-windowed amplitude spectrum of `x` sampled at `rate` Hz: (bin spacing, amplitudes).
fn spectrum(x: &[f64], rate: f64) -> (f64, Vec<f64>) {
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
    (
        rate / n as f64,
        buf[..n / 2]
            .iter()
            .map(|c| c.norm() * 4.0 / n as f64)
            .collect(),
    )
}

/// Largest amplitude within `width` Hz of `f`.
fn amplitude_near(df: f64, amp: &[f64], f: f64, width: f64) -> f64 {
    let lo = ((f - width) / df).floor().max(0.0) as usize;
    let hi = (((f + width) / df).ceil() as usize).min(amp.len() - 1);
    amp[lo..=hi].iter().copied().fold(0.0, f64::max)
}

/// At rest, without traction, on the Hertz contacts: the normal forces equal the axle loads from
/// the masses, W/4 each (symmetric locomotive, see vehicle::tests), and the model run at rest
/// keeps them (the initial state is an equilibrium of the dynamic equations).
fn check_rest_loads<T: TrackModel, K: MeshStiffness>(
    s: &Scenario,
    loco: &mut MonolithicLocomotive<T, K>,
    start: f64,
) -> [f64; AXLES] {
    loco.core.coupler_force_n = 0.0;
    let weight = s.vehicle.total_mass_kg() * GRAVITY_M_S2;
    let at_rest = Scenario {
        speed_kmh: 0.0,
        sample_rate_hz: 1000.0,
        ..s.clone()
    };
    let r = run_locomotive(&at_rest, loco, start, &mut |_| {}, |_, _| None).unwrap();
    let total: f64 = r.summary.static_axle_loads_n.iter().sum();
    // Two wheels per wheelset: the wheel load Q is half the axle load.
    for (q, p) in r
        .summary
        .static_wheel_loads_q_n
        .iter()
        .zip(&r.summary.static_axle_loads_n)
    {
        assert!(
            (2.0 * q - p).abs() <= 1e-12 * p,
            "Q {q} N of axle load {p} N"
        );
    }
    assert!(
        (total - weight).abs() < 1e-9 * weight,
        "{total} vs {weight}"
    );
    for k in 1..=AXLES {
        let p = r
            .channels
            .get(&format!("wheel_rail[{k}].wheel_load"))
            .unwrap();
        // At rest every wheel carries an eighth of the weight (four axles of two wheels).
        for &x in p {
            assert!(
                (x - weight / 8.0).abs() < 1e-6 * weight,
                "wheelset {k}: wheel load {x} N vs {} N",
                weight / 8.0
            );
        }
    }
    r.summary.static_axle_loads_n
}

#[test]
fn wheel_loads_at_rest_equal_the_axle_loads_and_stay_there() {
    let s = Scenario {
        irregularity: IrregularityParams::none(),
        duration_s: 0.2,
        ..Scenario::default()
    };
    // On the Zhai track (the default) ...
    let (mut loco, start) = build_locomotive(&s).unwrap();
    let zhai = check_rest_loads(&s, &mut loco, start);
    // ... the track deflects under the wheels (down, positive in the track), and the rail at
    // each wheel sits where the Hertz compression of the axle load puts the wheel.
    let init = loco.initial_state(0.0, 0.0).unwrap();
    let track_u = &init.u[LOCOMOTIVE_TRACK_START..];
    let x = *loco.core.wheel_origin_m();
    for (k, &xk) in x.iter().enumerate() {
        // The wheel's line position in the track's own coordinate (the window's, by default).
        let track = loco.core.track();
        let local = track.window_frame().map_or(xk, |w| w.to_local(xk));
        let z_r = track.track().rail_displacement(track_u, local).unwrap();
        let dz = loco.core.contact().wheelset_static_compression_m(zhai[k]);
        let wheel_down = -init.u[dofs::wheelset(k) + Z];
        println!(
            "wheelset {}: load {:.1} N, rail {z_r:.4e} m, Hertz {dz:.4e} m",
            k + 1,
            zhai[k]
        );
        assert!(z_r > 0.0, "rail deflection {z_r} m must be downward");
        assert!(
            (wheel_down - z_r - dz).abs() < 1e-12,
            "{wheel_down} vs {z_r} + {dz}"
        );
    }
    // ... and on the rigid track (vehicle alone).
    let (mut rigid, start) = build_locomotive_on(&s, RigidTrack, 20.0).unwrap();
    check_rest_loads(&s, &mut rigid, start);
}

/// A 1 s run at 100 km/h on the Zhai track: `motor[1].acc_z` after the first 0.1 s (start-up of
/// the mesh vibration), sampled at 10 kHz.
fn gear_run_signal(crack_depth_mm: f64, irregularity: IrregularityParams) -> Vec<f64> {
    let mut s = Scenario {
        duration_s: 1.0,
        sample_rate_hz: 10_000.0,
        irregularity,
        ..Scenario::default()
    };
    s.crack.depth_mm = crack_depth_mm;
    let (mut loco, start) = build_locomotive(&s).unwrap();
    let r = run_locomotive(&s, &mut loco, start, &mut |_| {}, |_, _| None).unwrap();
    let acc = r.channels.get("motor[1].acc_z").unwrap();
    acc[1000..].to_vec()
}

/// Amplitude spectrum of `motor[1].acc_z` (see [`gear_run_signal`]).
fn gear_run(crack_depth_mm: f64, irregularity: IrregularityParams) -> (f64, Vec<f64>) {
    spectrum(&gear_run_signal(crack_depth_mm, irregularity), 10_000.0)
}

/// Frequency of the largest amplitude within `[lo, hi]` Hz (the DC bin excluded).
fn peak_frequency(df: f64, amp: &[f64], lo: f64, hi: f64) -> f64 {
    let (bin, _) = amp
        .iter()
        .enumerate()
        .skip(1)
        .filter(|(i, _)| (lo..=hi).contains(&(*i as f64 * df)))
        .max_by(|a, b| a.1.total_cmp(b.1))
        .unwrap();
    bin as f64 * df
}

#[test]
fn motor_vibration_peaks_at_the_mesh_frequency_and_a_crack_adds_pinion_sidebands() {
    // Mesh frequency z2 f_axle = 120 x 7.074 Hz = 848.8 Hz at 100 km/h on R = 0.625 m
    // (docs/model.md section 11: axle 7.07 Hz, pinion 36.9 Hz, mesh about 849 Hz). All runs on the
    // Zhai track of the default scenario.
    let v = 100.0 / 3.6;
    let f_axle = v / (std::f64::consts::TAU * 0.625);
    let f_mesh = 120.0 * f_axle;
    let f_pinion = f_mesh / 23.0;
    // Smooth rail: the mesh is the only excitation, the largest peak of the whole spectrum is at
    // the mesh frequency.
    let (df, smooth) = gear_run(0.0, IrregularityParams::none());
    let f_peak = peak_frequency(df, &smooth, 0.0, f64::INFINITY);
    println!("smooth rail: largest motor[1].acc_z peak at {f_peak:.1} Hz (mesh {f_mesh:.1} Hz)");
    assert!(
        (500.0..=2000.0).contains(&f_peak) && (f_peak - f_mesh).abs() <= 2.0 * df,
        "largest peak at {f_peak} Hz, mesh frequency {f_mesh} Hz"
    );
    // Class 6 irregularity (the default): the rail excites the low-frequency modes too (the
    // motor's vertical mode on its nose spring near 30 Hz), and between 500 Hz and 2 kHz the
    // largest peak is the mesh frequency.
    let rough = IrregularityParams::default();
    assert_eq!(rough.class, 6);
    let (df, healthy) = gear_run(0.0, rough.clone());
    let f_band = peak_frequency(df, &healthy, 500.0, 2000.0);
    // The mesh line stands far above the rail's broadband excitation in that band.
    let mut band: Vec<f64> = (0..healthy.len())
        .filter(|&i| (500.0..=2000.0).contains(&(i as f64 * df)))
        .map(|i| healthy[i])
        .collect();
    band.sort_by(f64::total_cmp);
    let median = band[band.len() / 2];
    let mesh_line = amplitude_near(df, &healthy, f_mesh, 2.0 * df);
    assert!(
        mesh_line > 20.0 * median,
        "mesh {mesh_line} vs band median {median}"
    );
    let f_all = peak_frequency(df, &healthy, 0.0, f64::INFINITY);
    println!(
        "class 6: largest peak in 500-2000 Hz at {f_band:.1} Hz ({:.3e} m/s2), overall at {f_all:.1} \
         Hz ({:.3e} m/s2)",
        amplitude_near(df, &healthy, f_band, 0.0),
        amplitude_near(df, &healthy, f_all, 0.0)
    );
    assert!(
        (f_band - f_mesh).abs() <= 2.0 * df,
        "largest peak in 500-2000 Hz at {f_band} Hz, mesh frequency {f_mesh} Hz"
    );
    // A cracked pinion (5 mm, drive 1) adds sidebands spaced by the pinion rotation frequency
    // that the healthy run lacks. On the smooth rail they stand out in the plain spectrum:
    let (_, smooth_cracked) = gear_run(5.0, IrregularityParams::none());
    for order in [-2.0, -1.0, 1.0, 2.0] {
        let f = f_mesh + order * f_pinion;
        let a_healthy = amplitude_near(df, &smooth, f, 2.0 * df);
        let a_cracked = amplitude_near(df, &smooth_cracked, f, 2.0 * df);
        println!(
            "smooth sideband {f:.1} Hz: healthy {a_healthy:.3e}, cracked {a_cracked:.3e} m/s2"
        );
        assert!(
            a_cracked > 5.0 * a_healthy,
            "sideband at {f:.1} Hz: cracked {a_cracked} vs healthy {a_healthy}"
        );
    }
    // (On the class 6 track the rail's own excitation modulates the mesh as well and fills the
    // plain spectrum of a 1 s record around it at the level of these sidebands, about 3e-2 m/s2 at
    // 23 +- 1 pinion orders; a 33-revolution synchronous average does not yet separate them
    // either: the crack's signature there is a matter for the ASA indicators of the study.)
}

#[test]
fn bad_scenarios_name_the_field() {
    let cases: [(&str, Scenario); 5] = [
        (
            "speed_kmh",
            Scenario {
                speed_kmh: f64::NAN,
                ..Scenario::default()
            },
        ),
        (
            "duration_s",
            Scenario {
                duration_s: -1.0,
                ..Scenario::default()
            },
        ),
        (
            "step_s",
            Scenario {
                // Above Zhai's limit 2 / omega_max for the stiffest mode (about 4.3e-4 s).
                step_s: 5e-4,
                sample_rate_hz: 1000.0,
                ..Scenario::default()
            },
        ),
        (
            "sample_rate_hz",
            Scenario {
                sample_rate_hz: 1e6,
                ..Scenario::default()
            },
        ),
        (
            "drives",
            Scenario {
                drives: vec![],
                ..Scenario::default()
            },
        ),
    ];
    for (field, s) in cases {
        let short = Scenario {
            duration_s: if s.duration_s > 0.0 {
                0.01
            } else {
                s.duration_s
            },
            ..s
        };
        let err = super::run_scenario(&short, &mut |_| {}).unwrap_err();
        match err {
            SimError::Input(e) => assert_eq!(e.field, field, "{e}"),
            other => panic!("{field}: unexpected {other}"),
        }
    }
    let unknown = Scenario::from_toml("speed_kmh = 80\nspeed_mph = 50\n").unwrap_err();
    assert!(unknown.to_string().contains("speed_mph"), "{unknown}");
}

#[test]
fn a_non_finite_state_reports_time_and_dof() {
    let s = Scenario {
        duration_s: 0.01,
        ..Scenario::default()
    };
    let (mut loco, start) = build_locomotive(&s).unwrap();
    let t_bad = 0.005;
    let target = dofs::motor(2) + Z;
    let err = run_locomotive(&s, &mut loco, start, &mut |_| {}, |t, u| {
        ((t - t_bad).abs() < 0.5 * s.step_s).then(|| {
            let mut u = u.to_vec();
            u[target] = f64::NAN;
            u
        })
    })
    .unwrap_err();
    match err {
        SimError::NonFinite { time_s, dof, .. } => {
            assert!((time_s - t_bad).abs() < 2.0 * s.step_s, "{time_s}");
            assert_eq!(dof, "motor[3].z");
        }
        other => panic!("unexpected {other}"),
    }
}

/// The four pinion equations of the drive units with the vehicle side held (the drive units of a
/// co-simulation, run natively).
struct Pinions {
    units: [DriveUnit<TvmsTable>; AXLES],
    inputs: [DriveInputs; AXLES],
    torque_nm: f64,
    mesh: [MeshState; AXLES],
}

impl SecondOrderSystem for Pinions {
    type Error = std::convert::Infallible;
    fn dofs(&self) -> usize {
        AXLES
    }
    fn accelerations(
        &mut self,
        _t: f64,
        u: &[f64],
        v: &[f64],
        a: &mut [f64],
    ) -> Result<(), Self::Error> {
        for k in 0..AXLES {
            self.mesh[k] = self.units[k].mesh(u[k], v[k], &self.inputs[k]);
            a[k] = self.units[k].pinion_acceleration(self.torque_nm, &self.mesh[k]);
        }
        Ok(())
    }
}

#[test]
fn external_drives_fed_by_drive_units_reproduce_the_monolithic_locomotive() {
    // The LocomotiveTrack assembly (drive loads as inputs) driven every step by four drive units
    // integrated on their own (the pinions), with the loads refreshed at each new state, is the
    // monolithic locomotive term by term: same states to rounding on the Zhai track with class 6
    // irregularity and traction.
    let s = Scenario {
        duration_s: 0.05,
        ..Scenario::default()
    };
    let (mut loco, _) = build_locomotive(&s).unwrap();
    let torque = -loco.core.coupler_force_n * s.vehicle.wheel_radius_m
        / (AXLES as f64 * loco.drives[0].ratio());
    let init = loco.initial_state(s.speed_m_s(), torque).unwrap();
    let dt = s.step_s;
    let mut mono = Zhai::new(&mut loco, dt, 0.0, &init.u, &init.v).unwrap();

    let split_u: Vec<f64> = [&init.u[..BODY_DOFS], &init.u[LOCOMOTIVE_TRACK_START..]].concat();
    let split_v: Vec<f64> = [&init.v[..BODY_DOFS], &init.v[LOCOMOTIVE_TRACK_START..]].concat();
    let mut ext = ExternalDriveLocomotive::new(loco.core.clone());
    let vehicle = loco.core.vehicle().clone();
    let inputs_at = |u: &[f64], v: &[f64]| -> [DriveInputs; AXLES] {
        std::array::from_fn(|k| vehicle.drive_inputs(k, u, v, torque))
    };
    let mut pinions = Pinions {
        units: loco.drives.clone(),
        inputs: inputs_at(&split_u, &split_v),
        torque_nm: torque,
        mesh: [MeshState::default(); AXLES],
    };
    let pinion_u = &init.u[BODY_DOFS..LOCOMOTIVE_TRACK_START];
    let pinion_v = &init.v[BODY_DOFS..LOCOMOTIVE_TRACK_START];
    let mut zp = Zhai::new(&mut pinions, dt, 0.0, pinion_u, pinion_v).unwrap();
    ext.drive_loads = std::array::from_fn(|k| DriveLoads::from_mesh(&pinions.mesh[k], torque));
    let mut zv = Zhai::new(&mut ext, dt, 0.0, &split_u, &split_v).unwrap();

    let steps = (s.duration_s / dt).round() as usize;
    let mut worst: f64 = 0.0;
    for _ in 0..steps {
        mono.step(&mut loco).unwrap();
        zv.step(&mut ext).unwrap();
        zp.step(&mut pinions).unwrap();
        // Communication point: the drives see the new vehicle state, the vehicle the new loads.
        pinions.inputs = inputs_at(zv.u(), zv.v());
        zp.refresh_accelerations(&mut pinions).unwrap();
        ext.drive_loads = std::array::from_fn(|k| DriveLoads::from_mesh(&pinions.mesh[k], torque));
        zv.refresh_accelerations(&mut ext).unwrap();

        let (mu, mv) = (mono.u(), mono.v());
        let pairs = (0..BODY_DOFS)
            .map(|i| (mu[i], zv.u()[i], mv[i], zv.v()[i]))
            .chain((0..AXLES).map(|k| (mu[BODY_DOFS + k], zp.u()[k], mv[BODY_DOFS + k], zp.v()[k])))
            .chain((BODY_DOFS..zv.u().len()).map(|i| {
                let j = i + AXLES;
                (mu[j], zv.u()[i], mv[j], zv.v()[i])
            }));
        for (a, b, va, vb) in pairs {
            worst = worst
                .max((a - b).abs() / a.abs().max(1e-9))
                .max((va - vb).abs() / va.abs().max(1e-6));
        }
    }
    println!("largest relative difference over {steps} steps: {worst:e}");
    assert!(worst <= 1e-12, "{worst}");
    // And the motor really vibrates at the mesh (the comparison is not of a state at rest).
    let a_motor = mono.a()[dofs::motor(0) + Z];
    assert!(a_motor.abs() > 1e-3, "{a_motor}");
}

/// The crack is checked at the edge together with the gear it cracks (no table is built): a depth
/// beyond the limit `h_c / sin(nu)` of the reference pinion (about 10 mm at 45 deg, see
/// `gear::crack`) and a tooth index beyond the 23 pinion teeth are named with value and limit.
#[test]
fn validation_checks_the_crack_against_its_gear() {
    let mut s = Scenario::default();
    s.crack.depth_mm = 50.0;
    let e = s.validate().unwrap_err();
    assert_eq!(e.field, "crack.depth_mm", "{e}");
    assert!(
        e.value.contains("50") && e.limit.contains("must be <"),
        "{e}"
    );
    let mut s = Scenario::default();
    s.crack.tooth = 23;
    let e = s.validate().unwrap_err();
    assert_eq!(
        (e.field.as_str(), e.value.as_str()),
        ("crack.tooth", "23"),
        "{e}"
    );
    assert!(e.limit.contains("< 23"), "{e}");
}

/// The model is checked without the run settings (what the LocomotiveTrack FMU builds), and the
/// run settings are checked on their own.
#[test]
fn model_and_run_settings_are_checked_apart() {
    let no_run = Scenario {
        duration_s: f64::NAN,
        step_s: -1.0,
        sample_rate_hz: 0.0,
        ..Scenario::default()
    };
    let model = super::scenario::Model::new(&no_run).unwrap();
    assert_eq!(
        model.wheel_span_m(),
        super::standalone::build_vehicle(&model)
            .unwrap()
            .wheelset_positions_from_rear_m()[0]
    );
    assert_eq!(no_run.validate().unwrap_err().field, "duration_s");
    let e = super::scenario::RunSettings::new(1.0, 1e-4, 2e4).unwrap_err();
    assert_eq!(e.field, "sample_rate_hz", "{e}");
    let v = Scenario::default().validate().unwrap();
    assert_eq!(v.run().step_s(), super::scenario::REFERENCE_STEP_S);
    assert_eq!(v.distance_m(), 100.0 / 3.6 * 10.0);
}

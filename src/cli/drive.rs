//! `locogear drive`: one traction drive unit run natively with a prescribed gear rotation at
//! constant speed and a constant motor torque, through the very model code of the
//! GearTransmission FMU ([`GearTransmission`], called directly, without the C layer).
//!
//! The communication loop reproduces what an FMI master such as fmpy does: communication points
//! `t_n = n step`, the gear angle input set to `omega t_n` before each step, the step
//! `h = t_{n+1} - t_n`, and the outputs recorded after each step, so that its CSV equals the FMU's
//! results under fmpy (tests/python/test_gear_transmission.py).

use std::io::Write;
use std::path::PathBuf;

use anyhow::Context;
use locogear::InputError;
use locogear::fmi::{FmuModel, ModelError, NullLog};
use locogear::fmus::gear_transmission::{
    GearTransmission, OUTPUT_NAMES, OUTPUT_UNITS, VR_CRACK_DEPTH, VR_GEAR_ANGLE, VR_GEAR_FORCE_X,
    VR_GEAR_SPEED, VR_MESH_FORCE, VR_MOTOR_TORQUE, VR_POINTS_PER_MESH, VR_SLICES, to_fmu,
};
use locogear::simulate::channels::number_text;

/// Arguments of `locogear drive`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Simulated time [s].
    #[arg(long, default_value_t = 1.0, allow_hyphen_values = true)]
    pub duration: f64,
    /// Communication step [s] (the internal step is the FMU's `internal_step`, 2e-5 s). The
    /// outputs are the FMU's values at the communication points (no filter), so the default
    /// 1e-4 s (10 kHz, Nyquist 5 kHz) resolves the mesh (849 Hz at the default speed) and its
    /// harmonics up to the fifth; a warning says when a step cannot resolve the third.
    #[arg(long, default_value_t = 1e-4, allow_hyphen_values = true)]
    pub step: f64,
    /// Gear (wheelset) speed [rad/s]; 44.4 rad/s is about 100 km/h on wheels of 0.625 m rolling
    /// radius (1.25 m diameter).
    #[arg(long, default_value_t = 44.4, allow_hyphen_values = true)]
    pub gear_speed: f64,
    /// Motor torque [N.m].
    #[arg(long, default_value_t = 2000.0, allow_hyphen_values = true)]
    pub motor_torque: f64,
    /// Root crack depth on pinion tooth 0 [mm] (0 = healthy).
    #[arg(
        long,
        value_name = "MM",
        default_value_t = 0.0,
        allow_hyphen_values = true
    )]
    pub crack_depth: f64,
    /// TVMS table points per mesh period (FMU parameter table.points_per_mesh).
    #[arg(long, value_name = "N")]
    pub points: Option<i32>,
    /// Strips across the face width (FMU parameter table.slices).
    #[arg(long, value_name = "N")]
    pub slices: Option<i32>,
    /// Write `time [s]` and the FMU's outputs (`name [unit]`) at every communication point.
    #[arg(long, value_name = "FILE.csv")]
    pub out: Option<PathBuf>,
}

fn model_error(e: ModelError) -> anyhow::Error {
    match e {
        ModelError::Input(i) => anyhow::Error::new(i),
        other => anyhow::Error::new(other),
    }
}

/// The configured model, initialised (inputs set before the end of initialisation).
fn initialised(args: &Args) -> anyhow::Result<GearTransmission> {
    let mut m = GearTransmission::new();
    m.set_real(VR_CRACK_DEPTH, to_fmu(VR_CRACK_DEPTH, args.crack_depth))
        .map_err(model_error)?;
    if let Some(p) = args.points {
        m.set_integer(VR_POINTS_PER_MESH, p).map_err(model_error)?;
    }
    if let Some(s) = args.slices {
        m.set_integer(VR_SLICES, s).map_err(model_error)?;
    }
    m.set_real(VR_MOTOR_TORQUE, args.motor_torque)
        .map_err(model_error)?;
    m.set_real(VR_GEAR_SPEED, args.gear_speed)
        .map_err(model_error)?;
    m.set_real(VR_GEAR_ANGLE, 0.0).map_err(model_error)?;
    m.exit_initialization_mode(&mut NullLog)
        .map_err(model_error)?;
    Ok(m)
}

fn outputs(m: &GearTransmission) -> anyhow::Result<Vec<f64>> {
    (0..OUTPUT_NAMES.len() as u32)
        .map(|i| m.get_real(VR_GEAR_FORCE_X + i).map_err(model_error))
        .collect()
}

/// Run the command.
pub fn run(args: Args) -> anyhow::Result<()> {
    InputError::check_positive("--duration", args.duration)?;
    InputError::check_range("--step", args.step, 1e-7, args.duration)?;
    for (name, x) in [
        ("--gear-speed", args.gear_speed),
        ("--motor-torque", args.motor_torque),
    ] {
        if !x.is_finite() {
            return Err(InputError::new(name, x, "must be finite").into());
        }
    }
    let mut m = initialised(&args)?;
    if let Some(warning) = step_warning(&args) {
        eprintln!("warning: {warning}");
    }
    let steps = (args.duration / args.step).round().max(1.0) as u64;
    let mut rows = vec![(0.0, outputs(&m)?)];
    let mut fmu_time = 0.0;
    let mut mean_force = 0.0;
    for n in 0..steps {
        // As fmpy: t_n = start + n step, the input applied at t_n, h = t_{n+1} - t_n, and the
        // export layer's fmi2DoStep advancing from the FMU time to t_n + h.
        let tc = n as f64 * args.step;
        let next = (n + 1) as f64 * args.step;
        m.set_real(VR_GEAR_ANGLE, args.gear_speed * tc)
            .map_err(model_error)?;
        let target = tc + (next - tc);
        m.do_step(fmu_time, target - fmu_time, &mut NullLog)
            .map_err(model_error)?;
        fmu_time = target;
        let out = outputs(&m)?;
        if n >= steps / 2 {
            mean_force += out[(VR_MESH_FORCE - VR_GEAR_FORCE_X) as usize];
        }
        rows.push((next, out));
    }
    mean_force /= (steps - steps / 2) as f64;
    if let Some(path) = &args.out {
        write_csv(path, &rows)?;
    }
    let rb1 = m.unit().map_or(f64::NAN, |u| u.base_radii_m().0);
    println!(
        "drive unit: {steps} steps of {} s; mean mesh force over the second half {mean_force:.6e} N, \
         r_b1 F = {:.6e} N.m for a motor torque of {} N.m",
        args.step,
        rb1 * mean_force,
        args.motor_torque
    );
    Ok(())
}

/// A warning when the communication points cannot resolve the third mesh harmonic with its
/// first-order sidebands: `(3 + 1 / z_pinion) f_m` above the Nyquist frequency `1 / (2 step)`,
/// with the mesh frequency `f_m = z_gear |gear_speed| / (2 pi)`
/// (the reference gear pair's teeth: `drive` sets no tooth counts).
fn step_warning(args: &Args) -> Option<String> {
    let gear = locogear::gear::GearPairParams::default();
    let f_mesh = f64::from(gear.gear_teeth) * args.gear_speed.abs() / std::f64::consts::TAU;
    let needed_hz = (3.0 + 1.0 / f64::from(gear.pinion_teeth.max(1))) * f_mesh;
    let nyquist_hz = 0.5 / args.step;
    (nyquist_hz < needed_hz).then(|| {
        format!(
            "--step {} s samples the outputs at {} Hz (Nyquist {nyquist_hz:.0} Hz), but the mesh \
             frequency is {f_mesh:.1} Hz and its third harmonic with sidebands reaches \
             {needed_hz:.0} Hz: they alias; use --step {:.1e} or shorter",
            args.step,
            1.0 / args.step,
            0.5 / needed_hz
        )
    })
}

fn write_csv(path: &PathBuf, rows: &[(f64, Vec<f64>)]) -> anyhow::Result<()> {
    let file =
        std::fs::File::create(path).with_context(|| format!("cannot create {}", path.display()))?;
    let mut w = std::io::BufWriter::new(file);
    let header: Vec<String> = std::iter::once("time [s]".to_string())
        .chain(
            OUTPUT_NAMES
                .iter()
                .zip(OUTPUT_UNITS)
                .map(|(n, u)| format!("{n} [{u}]")),
        )
        .collect();
    writeln!(w, "{}", header.join(","))?;
    for (t, values) in rows {
        // The shortest text that reads back to the same f64, in scientific form when tiny or huge.
        let line: Vec<String> = std::iter::once(number_text(*t))
            .chain(values.iter().copied().map(number_text))
            .collect();
        writeln!(w, "{}", line.join(","))?;
    }
    w.flush()?;
    Ok(())
}

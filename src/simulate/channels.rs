//! The measured output channels (names and units: docs/model.md section 9) and their recording.

use std::io::Write as _;

use super::assembly::MonolithicLocomotive;
use super::track_model::TrackModel;
use crate::drive::MeshStiffness;
use crate::vehicle::dofs::{self, AXLES, BOGIES, CARBODY, ROT, X, Z};

/// Names and units of every channel, in recording order.
pub fn channel_specs() -> Vec<(String, &'static str)> {
    let mut s: Vec<(String, &'static str)> = vec![
        ("carbody.acc_z".into(), "m/s2"),
        ("carbody.acc_x".into(), "m/s2"),
        ("carbody.acc_pitch".into(), "rad/s2"),
    ];
    for j in 1..=BOGIES {
        s.push((format!("bogie[{j}].acc_z"), "m/s2"));
        s.push((format!("bogie[{j}].acc_pitch"), "rad/s2"));
    }
    for k in 1..=AXLES {
        s.push((format!("wheelset[{k}].acc_z"), "m/s2"));
        s.push((format!("wheelset[{k}].acc_x"), "m/s2"));
        s.push((format!("motor[{k}].acc_z"), "m/s2"));
        s.push((format!("motor[{k}].acc_x"), "m/s2"));
        s.push((format!("wheel_rail[{k}].normal_force"), "N"));
        s.push((format!("wheel_rail[{k}].creep_force"), "N"));
        s.push((format!("drive[{k}].mesh_force"), "N"));
        s.push((format!("drive[{k}].mesh_stiffness"), "N/m"));
        s.push((format!("drive[{k}].dte"), "m"));
        s.push((format!("drive[{k}].pinion_angle"), "rad"));
        s.push((format!("drive[{k}].pinion_speed"), "rad/s"));
        s.push((format!("drive[{k}].gear_angle"), "rad"));
        s.push((format!("drive[{k}].gear_speed"), "rad/s"));
        s.push((format!("drive[{k}].motor_torque"), "N.m"));
    }
    s.push(("vehicle.speed".into(), "m/s"));
    s.push(("vehicle.position".into(), "m"));
    s
}

/// Recorded channels: one column per channel, sampled at the output rate.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Channels {
    /// Channel names (the structured convention of docs/model.md section 9).
    pub names: Vec<String>,
    /// Units, one per channel.
    pub units: Vec<&'static str>,
    /// Sample times (s).
    pub time_s: Vec<f64>,
    /// `data[c][i]`: channel `c` at `time_s[i]`.
    pub data: Vec<Vec<f64>>,
}

impl Channels {
    /// Empty channels with room for `samples` samples each.
    pub fn with_capacity(samples: usize) -> Self {
        let specs = channel_specs();
        Self {
            names: specs.iter().map(|(n, _)| n.clone()).collect(),
            units: specs.iter().map(|(_, u)| *u).collect(),
            time_s: Vec::with_capacity(samples),
            data: (0..specs.len())
                .map(|_| Vec::with_capacity(samples))
                .collect(),
        }
    }

    /// The samples of the channel named `name`.
    pub fn get(&self, name: &str) -> Option<&[f64]> {
        let i = self.names.iter().position(|n| n == name)?;
        Some(&self.data[i])
    }

    /// Appends one sample of every channel from the state `(u, v, a)` at `t`; `start_position_m`
    /// is the car body's track position at zero displacement.
    pub fn record<T: TrackModel, K: MeshStiffness>(
        &mut self,
        t: f64,
        system: &MonolithicLocomotive<T, K>,
        u: &[f64],
        v: &[f64],
        a: &[f64],
        start_position_m: f64,
    ) {
        let mut row = Vec::with_capacity(self.names.len());
        sample_row(system, u, v, a, start_position_m, &mut row);
        self.push_row(t, &row);
    }

    /// Appends one row (`row[c]` for channel `c`, in [`channel_specs`] order) at `t`.
    pub fn push_row(&mut self, t: f64, row: &[f64]) {
        self.time_s.push(t);
        for (column, &x) in self.data.iter_mut().zip(row) {
            column.push(x);
        }
    }
}

/// Where a run puts its samples, one row at a time: in memory ([`Channels`]), streamed to a file
/// ([`CsvChannelWriter`]), or nowhere ([`DiscardChannels`], for benchmarks).
pub trait ChannelSink {
    /// Take the row of every channel (in [`channel_specs`] order) at time `t` \[s\].
    fn push(&mut self, t: f64, row: &[f64]) -> std::io::Result<()>;
    /// Called once after the last row (flush a file).
    fn finish(&mut self) -> std::io::Result<()> {
        Ok(())
    }
}

impl ChannelSink for Channels {
    fn push(&mut self, t: f64, row: &[f64]) -> std::io::Result<()> {
        self.push_row(t, row);
        Ok(())
    }
}

/// A sink that keeps nothing (the run's statistics are still computed on the way).
#[derive(Debug, Clone, Copy, Default)]
pub struct DiscardChannels;

impl ChannelSink for DiscardChannels {
    fn push(&mut self, _t: f64, _row: &[f64]) -> std::io::Result<()> {
        Ok(())
    }
}

/// `responses.csv` written as the run produces it: `time [s]` then every channel as
/// `name [unit]`, one row per sample, so that a run of any length holds one row in memory.
#[derive(Debug)]
pub struct CsvChannelWriter<W: std::io::Write> {
    out: std::io::BufWriter<W>,
    line: String,
}

impl<W: std::io::Write> CsvChannelWriter<W> {
    /// Writes the header line for `names` and `units` to `out`.
    pub fn new(out: W, names: &[String], units: &[&str]) -> std::io::Result<Self> {
        let mut out = std::io::BufWriter::with_capacity(1 << 16, out);
        let mut line = String::from("time [s]");
        for (name, unit) in names.iter().zip(units) {
            line.push_str(&format!(",{name} [{unit}]"));
        }
        line.push('\n');
        out.write_all(line.as_bytes())?;
        Ok(Self { out, line })
    }

    /// The same columns for all channels of [`channel_specs`].
    pub fn with_all_channels(out: W) -> std::io::Result<Self> {
        let specs = channel_specs();
        let names: Vec<String> = specs.iter().map(|(n, _)| n.clone()).collect();
        let units: Vec<&str> = specs.iter().map(|(_, u)| *u).collect();
        Self::new(out, &names, &units)
    }
}

impl<W: std::io::Write> ChannelSink for CsvChannelWriter<W> {
    fn push(&mut self, t: f64, row: &[f64]) -> std::io::Result<()> {
        use std::fmt::Write;
        self.line.clear();
        // Writing into a String cannot fail.
        let _ = write!(self.line, "{t}");
        for x in row {
            let _ = write!(self.line, ",{x}");
        }
        self.line.push('\n');
        self.out.write_all(self.line.as_bytes())
    }

    fn finish(&mut self) -> std::io::Result<()> {
        self.out.flush()
    }
}

/// Fills `row` with one sample of every channel (in [`channel_specs`] order) from the state
/// `(u, v, a)`; `start_position_m` is the car body's track position at zero displacement.
pub fn sample_row<T: TrackModel, K: MeshStiffness>(
    system: &MonolithicLocomotive<T, K>,
    u: &[f64],
    v: &[f64],
    a: &[f64],
    start_position_m: f64,
    row: &mut Vec<f64>,
) {
    row.clear();
    let contact = system.core.last_contact();
    let mesh = system.last_mesh();
    let mut push = |x: f64| row.push(x);
    push(a[CARBODY + Z]);
    push(a[CARBODY + X]);
    push(a[CARBODY + ROT]);
    for j in 0..BOGIES {
        push(a[dofs::bogie(j) + Z]);
        push(a[dofs::bogie(j) + ROT]);
    }
    for k in 0..AXLES {
        let w = dofs::wheelset(k);
        let m = dofs::motor(k);
        push(a[w + Z]);
        push(a[w + X]);
        push(a[m + Z]);
        push(a[m + X]);
        push(contact.forces[k].normal_n);
        push(contact.forces[k].creep_n);
        push(mesh[k].force_n);
        push(mesh[k].stiffness_n_m);
        push(mesh[k].dte_m);
        push(u[dofs::pinion(k)]);
        push(v[dofs::pinion(k)]);
        push(u[w + ROT]);
        push(v[w + ROT]);
        push(system.motor_torque_nm[k]);
    }
    push(v[CARBODY + X]);
    push(start_position_m + u[CARBODY + X]);
}

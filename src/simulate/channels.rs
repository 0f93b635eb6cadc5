//! The measured output channels (names and units: docs/model.md section 9) and their recording.

use std::io::Write as _;

use super::assembly::MonolithicLocomotive;
use super::track_model::TrackModel;
use crate::InputError;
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
        // Wheel load Q: the vertical wheel-rail force on one wheel (the wheelset's total over its
        // contacts; the model's two wheels carry the same load, docs/model.md section 6).
        s.push((format!("wheel_rail[{k}].wheel_load"), "N"));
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
}

impl<W: std::io::Write> ChannelSink for CsvChannelWriter<W> {
    fn push(&mut self, t: f64, row: &[f64]) -> std::io::Result<()> {
        self.line.clear();
        push_number(&mut self.line, t);
        for &x in row {
            self.line.push(',');
            push_number(&mut self.line, x);
        }
        self.line.push('\n');
        self.out.write_all(self.line.as_bytes())
    }

    fn finish(&mut self) -> std::io::Result<()> {
        self.out.flush()
    }
}

/// Longest text [`push_number`] writes for a finite `f64` \[characters\]: sign, 17 significant
/// digits, the point and a three-digit exponent (`-1.2345678901234567e-308`).
pub const MAX_NUMBER_CHARS: usize = 24;

/// Appends `x` as the shortest text that parses back to exactly `x`: positional for
/// `1e-4 <= |x| < 1e15` and zero, scientific otherwise, so that `5.88e-15` is
/// `5.8831272400917125e-15`, not `0.0000000000000058831272400917125`. At most
/// [`MAX_NUMBER_CHARS`] characters. The text is that of Rust's `Display` (positional) and
/// `LowerExp` (scientific) of `f64`; the shortest digits come from Ryu (the `ryu` crate, Adams,
/// "Ryu: fast float-to-string conversion", PLDI 2018), several times faster than `core::fmt`,
/// whose layout (`1.0`, `0.00001`, `1e16`) is rewritten here to the one above without
/// allocating.
pub fn push_number(out: &mut String, x: f64) {
    if !x.is_finite() {
        use std::fmt::Write;
        // Writing into a String cannot fail.
        let _ = write!(out, "{x}");
        return;
    }
    let mut buffer = ryu::Buffer::new();
    let text = buffer.format_finite(x);
    let a = x.abs();
    if a == 0.0 || (1e-4..1e15).contains(&a) {
        // Ryu writes these positionally too, integers with a trailing `.0` that Display omits.
        out.push_str(text.strip_suffix(".0").unwrap_or(text));
    } else if text.contains('e') {
        // Ryu's scientific form is LowerExp's (`1e-7`, `1.5e20`, `-2.5e-300`).
        out.push_str(text);
    } else {
        // 1e-5 <= |x| < 1e-4 and 1e15 <= |x| < 1e16, which Ryu writes positionally
        // (`0.0000123`, `1234567890123456.0`): the significant digits and the exponent.
        let (sign, body) = match text.strip_prefix('-') {
            Some(body) => ("-", body),
            None => ("", text),
        };
        let point = body.find('.').unwrap_or(body.len());
        let digits = body.bytes().filter(|&c| c != b'.');
        let leading_zeros = digits.clone().take_while(|&c| c == b'0').count();
        let exponent = point as i32 - 1 - leading_zeros as i32;
        let mut significant = [0u8; 17];
        let mut len = 0;
        for c in digits.skip(leading_zeros) {
            if len < significant.len() {
                significant[len] = c;
                len += 1;
            }
        }
        while len > 1 && significant[len - 1] == b'0' {
            len -= 1;
        }
        out.push_str(sign);
        out.push(significant[0] as char);
        if len > 1 {
            out.push('.');
            for &c in &significant[1..len] {
                out.push(c as char);
            }
        }
        use std::fmt::Write;
        let _ = write!(out, "e{exponent}");
    }
}

/// The shortest round-trip text of `x` ([`push_number`]).
pub fn number_text(x: f64) -> String {
    let mut s = String::new();
    push_number(&mut s, x);
    s
}

/// Other names of recorded channels, as railway engineers call them: `(alias, channel)` with
/// `{k}` the axle 1..=4. The axle-box acceleration is the wheelset's (the model's axle box moves
/// with its wheelset, docs/model.md section 5).
pub(crate) const CHANNEL_ALIASES: [(&str, &str); 2] = [
    ("axlebox[{k}].acc_z", "wheelset[{k}].acc_z"),
    ("axlebox[{k}].acc_x", "wheelset[{k}].acc_x"),
];

/// The recorded channel that `name` stands for: `name` itself, or the channel of which it is an
/// alias ([`CHANNEL_ALIASES`]), e.g. `axlebox[1].acc_z` -> `wheelset[1].acc_z`.
pub fn canonical_channel_name(name: &str) -> String {
    for k in 1..=AXLES {
        for (alias, channel) in CHANNEL_ALIASES {
            if name == alias.replace("{k}", &k.to_string()) {
                return channel.replace("{k}", &k.to_string());
            }
        }
    }
    name.to_string()
}

/// Whether `name` matches the glob `pattern`: `*` any run of characters, `?` one character,
/// everything else (brackets too) literally, so `motor[*].acc_z` matches `motor[1].acc_z`.
pub(crate) fn glob_matches(pattern: &str, name: &str) -> bool {
    let (p, n): (Vec<char>, Vec<char>) = (pattern.chars().collect(), name.chars().collect());
    // Iterative matcher with one backtrack point (the last `*`).
    let (mut i, mut j) = (0, 0);
    let mut star: Option<(usize, usize)> = None;
    while j < n.len() {
        if i < p.len() && (p[i] == '?' || p[i] == n[j]) {
            i += 1;
            j += 1;
        } else if i < p.len() && p[i] == '*' {
            star = Some((i, j));
            i += 1;
        } else if let Some((si, sj)) = star {
            i = si + 1;
            j = sj + 1;
            star = Some((si, sj + 1));
        } else {
            return false;
        }
    }
    p[i..].iter().all(|&c| c == '*')
}

/// The indices into `names` selected by `patterns` (channel names, their aliases, or globs over
/// either), in `names` order without repeats. A pattern that selects nothing is refused with the
/// list of valid names.
pub fn select_channels(names: &[String], patterns: &[String]) -> Result<Vec<usize>, InputError> {
    let mut keep = vec![false; names.len()];
    for pattern in patterns {
        let canonical = canonical_channel_name(pattern);
        let mut any = false;
        for (i, name) in names.iter().enumerate() {
            let by_alias = CHANNEL_ALIASES.iter().any(|(alias, channel)| {
                (1..=AXLES).any(|k| {
                    let ks = k.to_string();
                    channel.replace("{k}", &ks) == *name
                        && glob_matches(pattern, &alias.replace("{k}", &ks))
                })
            });
            if *name == canonical || glob_matches(pattern, name) || by_alias {
                keep[i] = true;
                any = true;
            }
        }
        if !any {
            let aliases: Vec<&str> = CHANNEL_ALIASES.iter().map(|(a, _)| *a).collect();
            return Err(InputError::new(
                "channels",
                pattern,
                format!(
                    "matches no channel; valid names (globs with * and ? allowed, aliases {}): {}",
                    aliases.join(", "),
                    names.join(", ")
                ),
            ));
        }
    }
    Ok((0..names.len()).filter(|&i| keep[i]).collect())
}

/// A sink that passes only the columns `columns` (indices into the full row) on to `inner`.
#[derive(Debug)]
pub struct SelectedChannels<S> {
    /// The sink that receives the selected columns.
    pub inner: S,
    columns: Vec<usize>,
    row: Vec<f64>,
}

impl<S: ChannelSink> SelectedChannels<S> {
    /// Forwards the columns `columns` of every row to `inner`.
    pub fn new(inner: S, columns: Vec<usize>) -> Self {
        let row = Vec::with_capacity(columns.len());
        Self {
            inner,
            columns,
            row,
        }
    }
}

impl<S: ChannelSink> ChannelSink for SelectedChannels<S> {
    fn push(&mut self, t: f64, row: &[f64]) -> std::io::Result<()> {
        self.row.clear();
        self.row.extend(self.columns.iter().map(|&c| row[c]));
        self.inner.push(t, &self.row)
    }

    fn finish(&mut self) -> std::io::Result<()> {
        self.inner.finish()
    }
}

impl Channels {
    /// Only the channels `columns` (indices, e.g. from [`select_channels`]), in that order.
    #[cfg(feature = "tools")]
    pub(crate) fn select(&self, columns: &[usize]) -> Channels {
        Channels {
            names: columns.iter().map(|&c| self.names[c].clone()).collect(),
            units: columns.iter().map(|&c| self.units[c]).collect(),
            time_s: self.time_s.clone(),
            data: columns.iter().map(|&c| self.data[c].clone()).collect(),
        }
    }
}

/// Fills `row` with one sample of every channel (in [`channel_specs`] order) from the state
/// `(u, v, a)`; `start_position_m` is the car body's track position at zero displacement.
pub(crate) fn sample_row<T: TrackModel, K: MeshStiffness>(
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
    let contacts = system.core.contact().contacts_per_wheelset();
    // In groups of fixed size (one capacity check per group, not per channel).
    row.extend_from_slice(&[a[CARBODY + Z], a[CARBODY + X], a[CARBODY + ROT]]);
    for j in 0..BOGIES {
        row.extend_from_slice(&[a[dofs::bogie(j) + Z], a[dofs::bogie(j) + ROT]]);
    }
    for k in 0..AXLES {
        let w = dofs::wheelset(k);
        let m = dofs::motor(k);
        row.extend_from_slice(&[
            a[w + Z],
            a[w + X],
            a[m + Z],
            a[m + X],
            contact.forces[k].normal_n / contacts,
            contact.forces[k].creep_n,
            mesh[k].force_n,
            mesh[k].stiffness_n_m,
            mesh[k].dte_m,
            u[dofs::pinion(k)],
            v[dofs::pinion(k)],
            u[w + ROT],
            v[w + ROT],
            system.motor_torque_nm[k],
        ]);
    }
    row.extend_from_slice(&[v[CARBODY + X], start_position_m + u[CARBODY + X]]);
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The layout of [`push_number`] from core::fmt's shortest digits (the implementation before
    /// Ryu, an independent formatter).
    fn std_text(x: f64) -> String {
        let a = x.abs();
        if a == 0.0 || (1e-4..1e15).contains(&a) || !a.is_finite() {
            format!("{x}")
        } else {
            format!("{x:e}")
        }
    }

    /// [`number_text`] against core::fmt's [`std_text`]: the same layout and the same number of
    /// digits (both shortest), each reading back to `x` bit for bit. The last digit may differ
    /// where two shortest texts are equally near `x` (`1128227752583691.25` is `...6912e15` or
    /// `...6913e15`): Ryu and core::fmt break that tie differently.
    fn assert_same_shortest_text(x: f64) {
        let (text, reference) = (number_text(x), std_text(x));
        assert_eq!(text.len(), reference.len(), "{text} vs {reference}");
        assert_eq!(
            text.split_once('e').map(|p| p.1),
            reference.split_once('e').map(|p| p.1)
        );
        assert_eq!(text.find('.'), reference.find('.'), "{text} vs {reference}");
        for t in [&text, &reference] {
            assert_eq!(t.parse::<f64>().unwrap().to_bits(), x.to_bits(), "{t}");
        }
    }

    #[test]
    fn numbers_are_written_as_their_shortest_round_trip_text() {
        // The value of issue 14, and edge cases of the positional / scientific switch.
        assert_eq!(
            number_text(5.8831272400917125e-15),
            "5.8831272400917125e-15"
        );
        assert_eq!(number_text(0.0), "0");
        assert_eq!(number_text(-0.25), "-0.25");
        assert_eq!(number_text(1e-4), "0.0001");
        assert_eq!(number_text(9.9e-5), "9.9e-5");
        assert_eq!(number_text(1e15), "1e15");
        assert_eq!(number_text(211_000.5), "211000.5");
        // Every value parses back to the same bits, and no text is longer than the bound; a
        // deterministic spread over magnitudes 1e-300..1e300 and both signs (xorshift bits).
        let mut state = 0x9e37_79b9_7f4a_7c15_u64;
        let mut longest = 0;
        for i in 0..200_000 {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            let mantissa = (state >> 11) as f64 / (1u64 << 53) as f64;
            let exponent = (i % 601) - 300;
            let sign = if state & 1 == 0 { 1.0 } else { -1.0 };
            let x = sign * (1.0 + mantissa) * 10f64.powi(exponent);
            let text = number_text(x);
            assert_same_shortest_text(x);
            assert_eq!(
                text.parse::<f64>().unwrap().to_bits(),
                x.to_bits(),
                "{text}"
            );
            longest = longest.max(text.len());
        }
        assert!(longest <= MAX_NUMBER_CHARS, "{longest}");
        // Where Ryu's own layout differs from core::fmt's (integers, 1e-5..1e-4, 1e15..1e16).
        for x in [
            1.0,
            -3.0,
            1e14,
            123_456.0,
            1e-5,
            -1.25e-5,
            9.999_999_999_999_999e-5,
            1e15,
            -1.234_567_890_123_456_7e15,
            9.999_999_999_999_998e15,
            1e16,
            2.5e16,
            -0.0,
        ] {
            assert_eq!(number_text(x), std_text(x), "{x:e}");
        }
        for x in [f64::MIN_POSITIVE, -f64::MAX, 5e-324, 1.0 / 3.0] {
            assert_eq!(number_text(x), std_text(x), "{x:e}");
            let text = number_text(x);
            assert_eq!(text.parse::<f64>().unwrap(), x);
            assert!(text.len() <= MAX_NUMBER_CHARS, "{text}");
        }
    }

    #[test]
    fn globs_treat_brackets_literally() {
        assert!(glob_matches("motor[*].acc_z", "motor[1].acc_z"));
        assert!(glob_matches("motor[?].acc_*", "motor[4].acc_x"));
        assert!(!glob_matches("motor[*].acc_z", "motor[1].acc_x"));
        assert!(glob_matches("*", "vehicle.speed"));
        assert!(glob_matches("*.acc_z", "carbody.acc_z"));
        assert!(!glob_matches("motor1", "motor[1]"));
        assert!(glob_matches("a*b*c", "axxbyyc"));
        assert!(!glob_matches("a*b*c", "axxbyy"));
    }

    #[test]
    fn channels_are_selected_by_name_alias_and_glob_and_unknown_names_are_refused() {
        let names: Vec<String> = channel_specs().into_iter().map(|(n, _)| n).collect();
        let pick = |p: &[&str]| {
            let p: Vec<String> = p.iter().map(|s| s.to_string()).collect();
            select_channels(&names, &p)
                .map(|ix| ix.iter().map(|&i| names[i].clone()).collect::<Vec<_>>())
        };
        assert_eq!(
            pick(&["motor[*].acc_z"]).unwrap(),
            (1..=4)
                .map(|k| format!("motor[{k}].acc_z"))
                .collect::<Vec<_>>()
        );
        // An alias selects its channel; repeats are written once, in recording order.
        assert_eq!(
            pick(&[
                "drive[1].pinion_angle",
                "axlebox[1].acc_z",
                "wheelset[1].acc_z"
            ])
            .unwrap(),
            vec![
                "wheelset[1].acc_z".to_string(),
                "drive[1].pinion_angle".to_string()
            ]
        );
        assert_eq!(pick(&["axlebox[*].acc_x"]).unwrap().len(), 4);
        let err = pick(&["motor[1].acc_y"]).unwrap_err().to_string();
        assert!(
            err.contains("channels") && err.contains("motor[1].acc_y"),
            "{err}"
        );
        assert!(
            err.contains("motor[1].acc_z") && err.contains("vehicle.position"),
            "{err}"
        );
        assert_eq!(
            canonical_channel_name("axlebox[3].acc_z"),
            "wheelset[3].acc_z"
        );
        assert_eq!(canonical_channel_name("motor[3].acc_z"), "motor[3].acc_z");
    }

    #[test]
    fn a_selection_writes_only_its_columns() {
        let names = ["a".to_string(), "b".to_string(), "c".to_string()];
        let mut sink = SelectedChannels::new(Channels::default(), vec![0, 2]);
        sink.inner.names = vec![names[0].clone(), names[2].clone()];
        sink.inner.data = vec![Vec::new(), Vec::new()];
        sink.push(0.5, &[1.0, 2.0, 3.0]).unwrap();
        assert_eq!(sink.inner.data, vec![vec![1.0], vec![3.0]]);
        assert_eq!(sink.inner.time_s, vec![0.5]);
    }
}

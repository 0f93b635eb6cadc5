//! FMU state snapshots and their byte form for fmi2SerializeFMUstate / fmi2DeSerializeFMUstate.
//!
//! Layout (little-endian):
//! `magic "LGFMI2ST"` (8) | format version u16 | identifier length u16 | model identifier |
//! GUID length u16 | GUID | payload length u64 | FNV-1a 64 checksum of everything before it and
//! of the payload u64 | payload (postcard encoding of [`Snapshot`]).
//! Truncated bytes, another model's bytes, another format version or a damaged payload are
//! refused with a [`StateBytesError`] naming what does not match.

use serde::{Deserialize, Serialize};

use super::hash::{fnv1a, fnv1a_continue};
use super::state_machine::Phase;

/// First eight bytes of every serialised state.
pub(crate) const MAGIC: [u8; 8] = *b"LGFMI2ST";
/// Current format version.
pub(crate) const FORMAT_VERSION: u16 = 2;

/// Everything `fmi2SetFMUstate` restores: the model, the FMU time and state-machine state, the
/// stop time and whether the model asked to terminate. Logging settings and callbacks belong to
/// the host and are not part of it.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub(crate) struct Snapshot<M> {
    /// The model (its own state, parameters and inputs).
    pub model: M,
    /// State-machine state when captured.
    pub phase: Phase,
    /// FMU time, s.
    pub time: f64,
    /// Stop time given to fmi2SetupExperiment, s.
    pub stop_time: Option<f64>,
    /// The model stopped itself (fmi2Terminated status).
    pub terminated: bool,
    /// The layer's `max_communication_step`, s.
    pub max_step_s: f64,
}

/// Why serialised bytes were refused.
#[derive(Debug, PartialEq, thiserror::Error)]
pub(crate) enum StateBytesError {
    /// Fewer bytes than the header or the announced payload.
    #[error("serialized state truncated: {got} bytes, need {need}")]
    Truncated {
        /// Bytes given.
        got: usize,
        /// Bytes needed.
        need: usize,
    },
    /// The bytes do not start with the locogear magic.
    #[error("not a locogear FMU state (bad magic)")]
    BadMagic,
    /// Written by another format version.
    #[error("serialized state format version {0} is not supported (expected {FORMAT_VERSION})")]
    Version(u16),
    /// Written by another model or another variable table.
    #[error("serialized state belongs to {found}, this FMU is {expected}")]
    ForeignModel {
        /// This FMU's identifier and GUID.
        expected: String,
        /// The bytes' identifier and GUID.
        found: String,
    },
    /// Bytes after the announced payload.
    #[error("serialized state has {0} trailing bytes")]
    Trailing(usize),
    /// Checksum mismatch: the bytes are damaged.
    #[error("serialized state checksum mismatch (damaged bytes)")]
    Checksum,
    /// The payload does not decode.
    #[error("serialized state payload does not decode: {0}")]
    Payload(String),
}

/// Encode a snapshot of model `id` with GUID `guid`.
pub(crate) fn encode<M: Serialize>(
    s: &Snapshot<M>,
    id: &str,
    guid: &str,
) -> Result<Vec<u8>, String> {
    let payload = postcard::to_allocvec(s).map_err(|e| e.to_string())?;
    let mut out = Vec::with_capacity(payload.len() + 96);
    out.extend_from_slice(&MAGIC);
    out.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
    for text in [id, guid] {
        let len = u16::try_from(text.len()).map_err(|_| "identifier too long".to_string())?;
        out.extend_from_slice(&len.to_le_bytes());
        out.extend_from_slice(text.as_bytes());
    }
    out.extend_from_slice(&(payload.len() as u64).to_le_bytes());
    let sum = fnv1a_continue(fnv1a(&out), &payload);
    out.extend_from_slice(&sum.to_le_bytes());
    out.extend_from_slice(&payload);
    Ok(out)
}

/// A cursor over the header that reports truncation instead of panicking.
struct Reader<'a> {
    bytes: &'a [u8],
    pos: usize,
}

impl<'a> Reader<'a> {
    fn take(&mut self, n: usize) -> Result<&'a [u8], StateBytesError> {
        let need = self.pos + n;
        let got = self.bytes.len();
        let s = self
            .bytes
            .get(self.pos..need)
            .ok_or(StateBytesError::Truncated { got, need })?;
        self.pos = need;
        Ok(s)
    }
    fn u16(&mut self) -> Result<u16, StateBytesError> {
        let b = self.take(2)?;
        Ok(u16::from_le_bytes([b[0], b[1]]))
    }
    fn u64(&mut self) -> Result<u64, StateBytesError> {
        let mut a = [0u8; 8];
        a.copy_from_slice(self.take(8)?);
        Ok(u64::from_le_bytes(a))
    }
}

/// Decode bytes written by [`encode`] for model `id` with GUID `guid`.
pub(crate) fn decode<M: for<'de> Deserialize<'de>>(
    bytes: &[u8],
    id: &str,
    guid: &str,
) -> Result<Snapshot<M>, StateBytesError> {
    let mut r = Reader { bytes, pos: 0 };
    if r.take(MAGIC.len())? != MAGIC {
        return Err(StateBytesError::BadMagic);
    }
    let version = r.u16()?;
    if version != FORMAT_VERSION {
        return Err(StateBytesError::Version(version));
    }
    let id_len = r.u16()? as usize;
    let found_id = r.take(id_len)?;
    let guid_len = r.u16()? as usize;
    let found_guid = r.take(guid_len)?;
    if found_id != id.as_bytes() || found_guid != guid.as_bytes() {
        return Err(StateBytesError::ForeignModel {
            expected: format!("{id} {guid}"),
            found: format!(
                "{} {}",
                String::from_utf8_lossy(found_id),
                String::from_utf8_lossy(found_guid)
            ),
        });
    }
    let len = usize::try_from(r.u64()?).unwrap_or(usize::MAX);
    let header_end = r.pos;
    let sum = r.u64()?;
    let payload = r.take(len)?;
    if r.pos != bytes.len() {
        return Err(StateBytesError::Trailing(bytes.len() - r.pos));
    }
    if fnv1a_continue(fnv1a(&bytes[..header_end]), payload) != sum {
        return Err(StateBytesError::Checksum);
    }
    postcard::from_bytes(payload).map_err(|e| StateBytesError::Payload(e.to_string()))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn snap() -> Snapshot<Vec<f64>> {
        Snapshot {
            model: vec![1.0, f64::INFINITY, -0.0, f64::MIN_POSITIVE],
            phase: Phase::StepComplete,
            time: 0.125,
            stop_time: Some(2.0),
            terminated: false,
            max_step_s: 0.5,
        }
    }

    #[test]
    fn round_trip_is_bit_exact_and_damage_is_refused() {
        let bytes = encode(&snap(), "M", "{g}").unwrap();
        let back: Snapshot<Vec<f64>> = decode(&bytes, "M", "{g}").unwrap();
        let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(&back.model), bits(&snap().model));
        assert_eq!(back.time.to_bits(), 0.125f64.to_bits());
        for cut in [0, 7, 12, bytes.len() - 1] {
            let e = decode::<Vec<f64>>(&bytes[..cut], "M", "{g}").unwrap_err();
            assert!(matches!(e, StateBytesError::Truncated { .. }), "{cut}: {e}");
        }
        let e = decode::<Vec<f64>>(&bytes, "Other", "{g}").unwrap_err();
        assert!(matches!(e, StateBytesError::ForeignModel { .. }));
        let mut damaged = bytes.clone();
        *damaged.last_mut().unwrap() ^= 0x40;
        assert_eq!(
            decode::<Vec<f64>>(&damaged, "M", "{g}").unwrap_err(),
            StateBytesError::Checksum
        );
        let mut extra = bytes;
        extra.push(0);
        assert_eq!(
            decode::<Vec<f64>>(&extra, "M", "{g}").unwrap_err(),
            StateBytesError::Trailing(1)
        );
    }
}

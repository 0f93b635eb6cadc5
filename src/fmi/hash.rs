//! FNV-1a hashing (Fowler, Noll, Vo; 64-bit variant, offset basis 0xcbf29ce484222325,
//! prime 0x100000001b3) for the GUID and the checksum of serialised states. Not cryptographic:
//! it detects changed tables and damaged bytes, it does not resist forgery.

use super::model::FmuModel;
use super::variables::resolve;

const OFFSET: u64 = 0xcbf2_9ce4_8422_2325;
const PRIME: u64 = 0x0000_0100_0000_01b3;

/// FNV-1a 64 of `bytes`, continuing from `state` (start with [`fnv1a`]).
pub(crate) fn fnv1a_continue(mut state: u64, bytes: &[u8]) -> u64 {
    for &b in bytes {
        state ^= u64::from(b);
        state = state.wrapping_mul(PRIME);
    }
    state
}

/// FNV-1a 64 of `bytes`.
pub(crate) fn fnv1a(bytes: &[u8]) -> u64 {
    fnv1a_continue(OFFSET, bytes)
}

/// The GUID of model `M`: a hash of its identifier and its resolved variable table (names,
/// value references, types, causality, variability, initial, units, ranges, start values,
/// dependencies), formatted as `{8-4-4-4-12}`. Any change of the table changes the GUID, and the
/// modelDescription.xml and the binary compute it from the same table.
pub fn guid<M: FmuModel>() -> String {
    let table = match resolve::<M>() {
        Ok(t) => format!("{t:?}"),
        Err(e) => e.to_string(),
    };
    let text = format!("{}\n{}", M::MODEL_IDENTIFIER, table);
    let hi = fnv1a(text.as_bytes());
    // Second half: the same text with a distinct prefix, so the 128 bits are not two copies.
    let lo = fnv1a_continue(fnv1a(b"locogear-guid"), text.as_bytes());
    format!(
        "{{{:08x}-{:04x}-{:04x}-{:04x}-{:012x}}}",
        hi >> 32,
        (hi >> 16) & 0xffff,
        hi & 0xffff,
        lo >> 48,
        lo & 0xffff_ffff_ffff
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fnv1a_reference_vectors() {
        // Test vectors from the FNV reference (IETF draft-eastlake-fnv, FNV-1a 64):
        // "" -> cbf29ce484222325, "a" -> af63dc4c8601ec8c, "foobar" -> 85944171f73967e8.
        assert_eq!(fnv1a(b""), 0xcbf29ce484222325);
        assert_eq!(fnv1a(b"a"), 0xaf63dc4c8601ec8c);
        assert_eq!(fnv1a(b"foobar"), 0x85944171f73967e8);
    }
}

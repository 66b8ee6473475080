//! FMU states: what an instance's future depends on, and its byte format.
//!
//! A [`Snapshot`] holds values only (no pointers), so its bytes restore the same future in
//! another instance or another process. The byte format is
//!
//! ```text
//! magic "PDFMUST\0" | format version u16 LE | GUID length u16 LE | GUID | payload length u32 LE
//! | payload (postcard-encoded Snapshot) | first 8 bytes of SHA-256 over everything before
//! ```
//!
//! so that truncated, corrupted or foreign bytes (another model, another format) are refused.

use std::sync::OnceLock;

use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};

/// Magic bytes at the start of every serialized state.
pub const MAGIC: &[u8; 8] = b"PDFMUST\0";
/// Version of the byte format; bumped whenever [`Snapshot`] changes.
pub const FORMAT_VERSION: u16 = 8; // 8: input derivatives per cell of a profile
const CHECKSUM_LEN: usize = 8;

/// Everything the instance's future depends on. Logging settings are not part of it: they
/// belong to the master's session.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Snapshot {
    /// Life-cycle state bits.
    pub state: u8,
    /// Whether the particle or the cloud is loaded from the start values (not yet from
    /// fmi2Instantiate or fmi2Reset until initialization loads it; then `position`, `velocity`
    /// and `cloud` are unused). Added in format version 5.
    pub loaded: bool,
    /// Every input's and parameter's value, by value reference (outputs' slots unused).
    pub values: Vec<f64>,
    /// Particle position \[m\]. Added in format version 3, with `velocity` and `steps` (they
    /// were among `values` before).
    pub position: [f64; 3],
    /// Particle velocity \[m/s\].
    pub velocity: [f64; 3],
    /// Internal steps accepted in the last fmi2DoStep.
    pub steps: u64,
    /// Time derivatives of the fluid velocity inputs \[m/s²\], where the master gave them.
    pub input_derivatives: Vec<Option<f64>>,
    /// Start time \[s\].
    pub start_time: f64,
    /// Current time \[s\].
    pub time: f64,
    /// Stop time \[s\], if defined.
    pub stop_time: Option<f64>,
    /// The master's tolerance from fmi2SetupExperiment, if given.
    pub master_tolerance: Option<f64>,
    /// The integrator's next step size.
    pub solver_next_step: Option<f64>,
    /// The acceleration velocity Verlet carries into its next step \[m/s²\] (the force at the
    /// last half-step velocity over the mass); `None` before the first step and for every
    /// other method. Added in format version 2.
    pub solver_carried_acceleration: Option<[f64; 3]>,
    /// The parcels, in a cloud scene (each with its own step size and carried acceleration).
    /// Added in format version 4.
    pub cloud: Option<super::cloud::Cloud>,
}

/// An FMU state the instance holds for the master, with its serialized bytes once a master
/// asked for them (fmi2SerializedFMUstateSize and then fmi2SerializeFMUstate encode it once).
pub struct HeldState {
    /// The state.
    pub(super) snapshot: Snapshot,
    /// Its bytes, once encoded.
    pub(super) bytes: OnceLock<Vec<u8>>,
}

impl HeldState {
    /// `snapshot`, not encoded yet.
    pub(super) fn new(snapshot: Snapshot) -> Self {
        HeldState { snapshot, bytes: OnceLock::new() }
    }
}

fn checksum(bytes: &[u8]) -> [u8; CHECKSUM_LEN] {
    let digest = Sha256::digest(bytes);
    let mut out = [0; CHECKSUM_LEN];
    out.copy_from_slice(&digest[..CHECKSUM_LEN]);
    out
}

/// The bytes of `snapshot`, for model `guid`.
pub fn encode(snapshot: &Snapshot, guid: &str) -> Vec<u8> {
    let mut out = Vec::new();
    out.extend_from_slice(MAGIC);
    out.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
    out.extend_from_slice(&(guid.len() as u16).to_le_bytes());
    out.extend_from_slice(guid.as_bytes());
    // The payload goes straight behind its length, which is filled in once it is known.
    let length_at = out.len();
    out.extend_from_slice(&[0; 4]);
    let mut out = postcard::to_extend(snapshot, out).expect("a snapshot of plain values always encodes");
    let payload = (out.len() - length_at - 4) as u32;
    out[length_at..length_at + 4].copy_from_slice(&payload.to_le_bytes());
    let sum = checksum(&out);
    out.extend_from_slice(&sum);
    out
}

/// Reads bytes from the front of `bytes`.
struct Reader<'a>(&'a [u8]);

impl<'a> Reader<'a> {
    fn take(&mut self, n: usize, what: &str) -> Result<&'a [u8], String> {
        if self.0.len() < n {
            return Err(format!("truncated: {what} needs {n} more bytes, {} left", self.0.len()));
        }
        let (head, tail) = self.0.split_at(n);
        self.0 = tail;
        Ok(head)
    }

    fn u16(&mut self, what: &str) -> Result<u16, String> {
        Ok(u16::from_le_bytes(self.take(2, what)?.try_into().expect("2 bytes")))
    }

    fn u32(&mut self, what: &str) -> Result<u32, String> {
        Ok(u32::from_le_bytes(self.take(4, what)?.try_into().expect("4 bytes")))
    }
}

/// The snapshot in `bytes`, if they are a whole, uncorrupted state of model `guid`.
pub fn decode(bytes: &[u8], guid: &str) -> Result<Snapshot, String> {
    let mut r = Reader(bytes);
    if r.take(MAGIC.len(), "the magic bytes")? != MAGIC {
        return Err("not a serialized ParticleDrag state (wrong magic bytes)".into());
    }
    let version = r.u16("the format version")?;
    if version != FORMAT_VERSION {
        return Err(format!("format version {version}; this FMU reads version {FORMAT_VERSION}"));
    }
    let guid_len = r.u16("the GUID length")? as usize;
    let theirs = r.take(guid_len, "the GUID")?;
    let payload_len = r.u32("the payload length")? as usize;
    let payload = r.take(payload_len, "the payload")?;
    let body_len = bytes.len() - r.0.len();
    let sum = r.take(CHECKSUM_LEN, "the checksum")?;
    if !r.0.is_empty() {
        return Err(format!("{} unexpected bytes after the checksum", r.0.len()));
    }
    if sum != checksum(&bytes[..body_len]) {
        return Err("checksum mismatch: the bytes are corrupted".into());
    }
    if theirs != guid.as_bytes() {
        return Err(format!("the state belongs to model {} but this FMU is {guid}", String::from_utf8_lossy(theirs)));
    }
    let (snapshot, rest) =
        postcard::take_from_bytes::<Snapshot>(payload).map_err(|e| format!("undecodable payload: {e}"))?;
    if !rest.is_empty() {
        return Err(format!("{} unexpected bytes after the payload", rest.len()));
    }
    Ok(snapshot)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> Snapshot {
        Snapshot {
            state: 4,
            loaded: true,
            values: vec![1.0, -2.5, f64::MIN_POSITIVE, 3e300],
            position: [0.5, -0.0, 1e-300],
            velocity: [2.0, 0.0, -1.0],
            steps: 7,
            input_derivatives: vec![None, Some(1.0), Some(-1.0)],
            start_time: 0.0,
            time: 0.25,
            stop_time: Some(1.0),
            master_tolerance: None,
            solver_next_step: Some(0.003),
            solver_carried_acceleration: Some([-9.5, -0.0, 5e-324]),
            cloud: None,
        }
    }

    #[test]
    fn round_trips_bit_for_bit() {
        let s = sample();
        assert_eq!(decode(&encode(&s, "{g}"), "{g}").unwrap(), s);
    }

    #[test]
    fn refuses_every_truncation_and_every_flipped_byte() {
        let bytes = encode(&sample(), "{g}");
        for n in 0..bytes.len() {
            assert!(decode(&bytes[..n], "{g}").is_err(), "truncated to {n}");
        }
        for i in 0..bytes.len() {
            let mut bad = bytes.clone();
            bad[i] ^= 0x10;
            assert!(decode(&bad, "{g}").is_err(), "flipped byte {i}");
        }
        let mut longer = bytes.clone();
        longer.push(0);
        assert!(decode(&longer, "{g}").is_err());
    }

    #[test]
    fn holds_the_carried_force_bit_for_bit() {
        let bits = |a: Option<[f64; 3]>| a.map(|a| a.map(f64::to_bits));
        let mut seen = Vec::new();
        for carried in
            [None, Some([-9.5, -0.0, 5e-324]), Some([0.0, 1e300, -0.1]), Some([0.1, 0.2, 0.30000000000000004])]
        {
            let s = Snapshot { solver_carried_acceleration: carried, ..sample() };
            let bytes = encode(&s, "{g}");
            assert_eq!(bits(decode(&bytes, "{g}").unwrap().solver_carried_acceleration), bits(carried));
            assert!(!seen.contains(&bytes), "{carried:?} encodes like another carried force");
            seen.push(bytes);
        }
    }

    #[test]
    fn refuses_the_previous_format_version() {
        // Version-2 bytes kept the motion among the values: re-stamped with the previous version
        // and a valid checksum, the bytes must be refused for their version, not misread.
        let mut bytes = encode(&sample(), "{g}");
        bytes[MAGIC.len()..MAGIC.len() + 2].copy_from_slice(&(FORMAT_VERSION - 1).to_le_bytes());
        let body = bytes.len() - CHECKSUM_LEN;
        let sum = checksum(&bytes[..body]);
        bytes[body..].copy_from_slice(&sum);
        let err = decode(&bytes, "{g}").unwrap_err();
        assert!(err.contains(&format!("format version {}", FORMAT_VERSION - 1)), "{err}");
    }

    #[test]
    fn refuses_a_state_of_another_model() {
        let bytes = encode(&sample(), "{other}");
        let err = decode(&bytes, "{mine}").unwrap_err();
        assert!(err.contains("{other}"), "{err}");
    }
}

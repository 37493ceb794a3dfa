//! The byte image of an FMU state: what fmi2GetFMUstate keeps and fmi2SerializeFMUstate writes.
//!
//! Self-contained and versioned, so that it restores into a fresh instance of the same model in
//! another process. Little-endian throughout:
//!
//! | offset | size | field |
//! |---|---|---|
//! | 0 | 8 | magic `FMI2SNAP` |
//! | 8 | 2 | format version, `1` |
//! | 10 | 2 | `a`: length of the model identifier |
//! | 12 | a | model identifier (UTF-8) |
//! | 12+a | 2 | `g`: length of the GUID |
//! | 14+a | g | GUID (UTF-8) |
//! | h=14+a+g | 1 | layer state code (see [`State::code`]) |
//! | h+1 | 1 | flags: bit 0 = the model asked to terminate (fmi2Terminated) |
//! | h+2 | 8 | time (f64) |
//! | h+10 | 8 | start time (f64) |
//! | h+18 | 8 | last successful time (f64) |
//! | h+26 | 8 | `n`: payload length (u64) |
//! | h+34 | n | payload: the model's `save_state()` bytes |
//! | h+34+n | 4 | CRC-32 (IEEE) of every byte before it |
//!
//! Logging settings are not part of the state: they belong to the master's current session.

use crate::state::State;
use thiserror::Error;

/// First bytes of every image.
pub const MAGIC: [u8; 8] = *b"FMI2SNAP";
/// The format version this layer writes and reads.
pub const FORMAT_VERSION: u16 = 1;

/// The layer's own part of an FMU state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LayerState {
    /// Where the instance was in the state machine.
    pub state: State,
    /// Whether the model had asked the master to stop (`fmi2Terminated`).
    pub terminated: bool,
    /// The instance's current communication point, s.
    pub time: f64,
    /// The start time given to fmi2SetupExperiment, s.
    pub start_time: f64,
    /// Where the last step that ended ended, s (the early stop of a discarded step).
    pub last_successful_time: f64,
}

/// Why an image was refused.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
pub enum SnapshotError {
    /// The image ends before its header or its declared payload length.
    #[error("serialized FMU state is truncated: {len} bytes, at least {needed} needed")]
    Truncated {
        /// Bytes given.
        len: usize,
        /// Bytes the part read so far requires.
        needed: usize,
    },
    /// The image does not start with [`MAGIC`]: not written by this layer.
    #[error("not a serialized FMU state of this layer (magic bytes differ)")]
    BadMagic,
    /// The image was written in a format version other than [`FORMAT_VERSION`].
    #[error(
        "serialized FMU state has format version {found}, this FMU reads version {FORMAT_VERSION}"
    )]
    WrongVersion {
        /// The image's format version.
        found: u16,
    },
    /// Bytes follow the checksum (the size the master passed is larger than the image).
    #[error("serialized FMU state has {extra} trailing bytes after its checksum")]
    TrailingBytes {
        /// How many.
        extra: usize,
    },
    /// The CRC-32 of the image does not match the one stored in it: the bytes were altered.
    #[error("serialized FMU state is corrupt: checksum {found:#010x}, expected {expected:#010x}")]
    Checksum {
        /// CRC-32 stored in the image.
        found: u32,
        /// CRC-32 of the bytes before it.
        expected: u32,
    },
    /// The image is intact but was saved by another FMU (model identifier or GUID differ).
    #[error(
        "serialized FMU state belongs to model '{model_identifier}' with GUID '{guid}', \
         not to this FMU"
    )]
    OtherModel {
        /// The model identifier stored in the image.
        model_identifier: String,
        /// The GUID stored in the image.
        guid: String,
    },
    /// A field of an image with a valid checksum is out of range (state code, flags, lengths);
    /// the text names the field.
    #[error("serialized FMU state is corrupt: {0}")]
    Corrupt(&'static str),
}

/// Append the image of (`layer`, `payload`) for model (`model_identifier`, `guid`) to `out`.
pub fn encode(
    model_identifier: &str,
    guid: &str,
    layer: &LayerState,
    payload: &[u8],
    out: &mut Vec<u8>,
) {
    let start = out.len();
    out.extend_from_slice(&MAGIC);
    out.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
    put_str(out, model_identifier);
    put_str(out, guid);
    out.push(layer.state.code());
    out.push(u8::from(layer.terminated));
    out.extend_from_slice(&layer.time.to_le_bytes());
    out.extend_from_slice(&layer.start_time.to_le_bytes());
    out.extend_from_slice(&layer.last_successful_time.to_le_bytes());
    out.extend_from_slice(&(payload.len() as u64).to_le_bytes());
    out.extend_from_slice(payload);
    let crc = crc32fast::hash(&out[start..]);
    out.extend_from_slice(&crc.to_le_bytes());
}

/// Check an image and split it into the layer state and the model's payload.
///
/// # Errors
/// Any [`SnapshotError`]: truncated, not an image, other version, corrupt, other model.
pub fn decode<'a>(
    bytes: &'a [u8],
    model_identifier: &str,
    guid: &str,
) -> Result<(LayerState, &'a [u8]), SnapshotError> {
    let mut r = Reader { bytes, pos: 0 };
    let magic = r.take(MAGIC.len())?;
    if magic != MAGIC {
        return Err(SnapshotError::BadMagic);
    }
    let found = r.u16()?;
    if found != FORMAT_VERSION {
        return Err(SnapshotError::WrongVersion { found });
    }
    let id_len = usize::from(r.u16()?);
    let id = r.take(id_len)?;
    let guid_len = usize::from(r.u16()?);
    let image_guid = r.take(guid_len)?;
    let code = r.u8()?;
    let flags = r.u8()?;
    let time = r.f64()?;
    let start_time = r.f64()?;
    let last_successful_time = r.f64()?;
    let n = usize::try_from(r.u64()?).map_err(|_| SnapshotError::Corrupt("payload length"))?;
    let payload = r.take(n)?;
    let body_len = r.pos;
    let crc = u32::from_le_bytes(
        r.take(4)?
            .try_into()
            .map_err(|_| SnapshotError::Corrupt("checksum"))?,
    );
    if r.pos != bytes.len() {
        return Err(SnapshotError::TrailingBytes {
            extra: bytes.len() - r.pos,
        });
    }
    let expected = crc32fast::hash(&bytes[..body_len]);
    if crc != expected {
        return Err(SnapshotError::Checksum {
            found: crc,
            expected,
        });
    }
    if id != model_identifier.as_bytes() || image_guid != guid.as_bytes() {
        return Err(SnapshotError::OtherModel {
            model_identifier: String::from_utf8_lossy(id).into_owned(),
            guid: String::from_utf8_lossy(image_guid).into_owned(),
        });
    }
    let state = State::from_code(code).ok_or(SnapshotError::Corrupt("state code"))?;
    if flags > 1 {
        return Err(SnapshotError::Corrupt("flags"));
    }
    let layer = LayerState {
        state,
        terminated: flags == 1,
        time,
        start_time,
        last_successful_time,
    };
    Ok((layer, payload))
}

fn put_str(out: &mut Vec<u8>, s: &str) {
    // Identifiers and GUIDs are short; a longer one is cut at 65535 bytes (still compared whole
    // on decode, so a cut one would be refused, never mistaken).
    let bytes = &s.as_bytes()[..s.len().min(usize::from(u16::MAX))];
    out.extend_from_slice(&(bytes.len() as u16).to_le_bytes());
    out.extend_from_slice(bytes);
}

struct Reader<'a> {
    bytes: &'a [u8],
    pos: usize,
}

impl<'a> Reader<'a> {
    fn take(&mut self, n: usize) -> Result<&'a [u8], SnapshotError> {
        let end = self
            .pos
            .checked_add(n)
            .filter(|&e| e <= self.bytes.len())
            .ok_or(SnapshotError::Truncated {
                len: self.bytes.len(),
                needed: self.pos.saturating_add(n),
            })?;
        let s = &self.bytes[self.pos..end];
        self.pos = end;
        Ok(s)
    }
    fn array<const N: usize>(&mut self) -> Result<[u8; N], SnapshotError> {
        self.take(N)?
            .try_into()
            .map_err(|_| SnapshotError::Corrupt("field"))
    }
    fn u8(&mut self) -> Result<u8, SnapshotError> {
        Ok(self.array::<1>()?[0])
    }
    fn u16(&mut self) -> Result<u16, SnapshotError> {
        Ok(u16::from_le_bytes(self.array()?))
    }
    fn u64(&mut self) -> Result<u64, SnapshotError> {
        Ok(u64::from_le_bytes(self.array()?))
    }
    fn f64(&mut self) -> Result<f64, SnapshotError> {
        Ok(f64::from_le_bytes(self.array()?))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> (LayerState, Vec<u8>) {
        let layer = LayerState {
            state: State::StepComplete,
            terminated: false,
            time: 1.25,
            start_time: 0.5,
            last_successful_time: 1.25,
        };
        let mut out = Vec::new();
        encode("M", "{g}", &layer, &[1, 2, 3], &mut out);
        (layer, out)
    }

    #[test]
    fn round_trip() {
        let (layer, bytes) = sample();
        let (back, payload) = decode(&bytes, "M", "{g}").expect("decodes");
        assert_eq!(back, layer);
        assert_eq!(payload, &[1, 2, 3]);
    }

    #[test]
    fn layout_matches_the_documented_table() {
        let (_, bytes) = sample();
        // 8 magic + 2 version + (2+1) id + (2+3) guid + 1 + 1 + 3*8 + 8 + 3 payload + 4 crc
        assert_eq!(bytes.len(), 8 + 2 + 3 + 5 + 2 + 24 + 8 + 3 + 4);
        assert_eq!(&bytes[..8], b"FMI2SNAP");
        assert_eq!(&bytes[8..10], &[1, 0]);
        let body = bytes.len() - 4;
        assert_eq!(bytes[body..], crc32fast::hash(&bytes[..body]).to_le_bytes());
    }

    #[test]
    fn every_single_flipped_byte_is_refused() {
        let (_, bytes) = sample();
        for i in 0..bytes.len() {
            let mut b = bytes.clone();
            b[i] ^= 0x10;
            assert!(decode(&b, "M", "{g}").is_err(), "flip at {i} accepted");
        }
    }

    #[test]
    fn every_truncation_is_refused() {
        let (_, bytes) = sample();
        for n in 0..bytes.len() {
            assert!(
                decode(&bytes[..n], "M", "{g}").is_err(),
                "prefix {n} accepted"
            );
        }
    }
}

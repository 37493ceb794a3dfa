//! The model's own part of an FMU state (the payload that [`crate::snapshot`] frames): one
//! little-endian writer and one checked reader shared by every FMU, so that each FMU's
//! `save_state` / `restore_state` lists its fields and nothing else.
//!
//! The reader never panics on foreign bytes: reading past the end, a number that is not finite
//! where the model stores only finite ones, a flag that is not 0 or 1 and text that is not UTF-8
//! are each a [`PayloadError`] naming the byte where it happened.

use thiserror::Error;

/// Why a payload was refused; `at` is the offset of the offending field in the payload.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Error)]
pub enum PayloadError {
    /// A field runs past the end of the bytes (cut short, or a length field that lies).
    #[error("truncated at byte {at}")]
    Truncated {
        /// Where the field that did not fit starts.
        at: usize,
    },
    /// A number read with [`PayloadReader::f64`] is NaN or infinite.
    #[error("the number at byte {at} is not finite")]
    NonFinite {
        /// Where the number starts.
        at: usize,
    },
    /// A flag byte is neither 0 (false) nor 1 (true).
    #[error("byte {at} is not a boolean")]
    Flag {
        /// Where the flag is.
        at: usize,
    },
    /// A text field's bytes are not UTF-8.
    #[error("the text at byte {at} is not UTF-8")]
    Text {
        /// Where the text's bytes start (after its length).
        at: usize,
    },
    /// Bytes remain after the last field ([`PayloadReader::finish`]).
    #[error("{extra} bytes left over")]
    Trailing {
        /// How many bytes follow the last field.
        extra: usize,
    },
}

/// Why a fixed-size model image was refused before its fields were read
/// ([`PayloadReader::fixed_image`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Error)]
pub enum ImageError {
    /// The image is not of the format's size.
    #[error("expected {expected} bytes, got {got}")]
    Length {
        /// The format's size.
        expected: usize,
        /// The size given.
        got: usize,
    },
    /// The first byte is not the format's version.
    #[error("unknown format version {0}")]
    Version(u8),
}

/// Appends fields to a payload, little-endian: numbers as their IEEE bytes, flags as one byte
/// 0 / 1, text as a u32 byte length and its UTF-8.
#[derive(Debug, Default)]
pub struct PayloadWriter(Vec<u8>);

impl PayloadWriter {
    /// An empty payload with room for `capacity` bytes (the model's fixed length, where it has one).
    pub fn with_capacity(capacity: usize) -> Self {
        Self(Vec::with_capacity(capacity))
    }
    /// One byte (a format version, a code).
    pub fn u8(&mut self, x: u8) {
        self.0.push(x);
    }
    /// A boolean as one byte, 0 or 1.
    pub fn flag(&mut self, b: bool) {
        self.0.push(u8::from(b));
    }
    /// An i32 (an Integer variable, a count).
    pub fn i32(&mut self, x: i32) {
        self.0.extend_from_slice(&x.to_le_bytes());
    }
    /// A u64.
    pub fn u64(&mut self, x: u64) {
        self.0.extend_from_slice(&x.to_le_bytes());
    }
    /// A u128.
    pub fn u128(&mut self, x: u128) {
        self.0.extend_from_slice(&x.to_le_bytes());
    }
    /// An f64, any value.
    pub fn f64(&mut self, x: f64) {
        self.0.extend_from_slice(&x.to_le_bytes());
    }
    /// Each of `xs` as an f64, in order.
    pub fn f64s(&mut self, xs: &[f64]) {
        for &x in xs {
            self.f64(x);
        }
    }
    /// Raw bytes of a fixed-size field (a key): the reader must know their number.
    pub fn bytes(&mut self, b: &[u8]) {
        self.0.extend_from_slice(b);
    }
    /// Text: its byte length as a u32, then its UTF-8 (cut at 4 GiB, far beyond any model text).
    pub fn text(&mut self, s: &str) {
        let len = u32::try_from(s.len()).unwrap_or(u32::MAX);
        self.u32(len);
        self.0.extend_from_slice(&s.as_bytes()[..len as usize]);
    }
    fn u32(&mut self, x: u32) {
        self.0.extend_from_slice(&x.to_le_bytes());
    }
    /// Bytes written so far.
    pub fn len(&self) -> usize {
        self.0.len()
    }
    /// Whether nothing is written yet.
    pub fn is_empty(&self) -> bool {
        self.0.is_empty()
    }
    /// The payload.
    pub fn into_bytes(self) -> Vec<u8> {
        self.0
    }
}

/// Reads the fields of a payload in the order [`PayloadWriter`] wrote them, checking each.
#[derive(Debug)]
pub struct PayloadReader<'a> {
    bytes: &'a [u8],
    at: usize,
}

impl<'a> PayloadReader<'a> {
    /// A reader at the first byte of `bytes`.
    pub fn new(bytes: &'a [u8]) -> Self {
        Self { bytes, at: 0 }
    }
    /// A reader of a model's fixed-size image: `bytes` must be `len` long (`len` at least 1) and
    /// start with the format's `version`; the reader is past that byte.
    ///
    /// # Errors
    /// [`ImageError::Length`] for another size, then [`ImageError::Version`] for another version.
    pub fn fixed_image(bytes: &'a [u8], len: usize, version: u8) -> Result<Self, ImageError> {
        if bytes.len() != len {
            return Err(ImageError::Length {
                expected: len,
                got: bytes.len(),
            });
        }
        match bytes.first() {
            Some(&v) if v == version => Ok(Self { bytes, at: 1 }),
            Some(&v) => Err(ImageError::Version(v)),
            None => Err(ImageError::Length {
                expected: len,
                got: 0,
            }),
        }
    }
    /// The offset of the next field (for a model's own errors that name a byte).
    pub fn position(&self) -> usize {
        self.at
    }
    /// The next `n` bytes.
    pub fn take(&mut self, n: usize) -> Result<&'a [u8], PayloadError> {
        let end = self
            .at
            .checked_add(n)
            .filter(|&e| e <= self.bytes.len())
            .ok_or(PayloadError::Truncated { at: self.at })?;
        let s = &self.bytes[self.at..end];
        self.at = end;
        Ok(s)
    }
    /// The next `N` bytes as an array (a fixed-size field).
    pub fn array<const N: usize>(&mut self) -> Result<[u8; N], PayloadError> {
        let mut a = [0u8; N];
        a.copy_from_slice(self.take(N)?);
        Ok(a)
    }
    /// One byte.
    pub fn u8(&mut self) -> Result<u8, PayloadError> {
        Ok(self.array::<1>()?[0])
    }
    /// A flag: 0 is false, 1 is true, anything else is refused.
    pub fn flag(&mut self) -> Result<bool, PayloadError> {
        let at = self.at;
        match self.u8()? {
            0 => Ok(false),
            1 => Ok(true),
            _ => Err(PayloadError::Flag { at }),
        }
    }
    /// An i32.
    pub fn i32(&mut self) -> Result<i32, PayloadError> {
        Ok(i32::from_le_bytes(self.array()?))
    }
    /// A u64.
    pub fn u64(&mut self) -> Result<u64, PayloadError> {
        Ok(u64::from_le_bytes(self.array()?))
    }
    /// A u128.
    pub fn u128(&mut self) -> Result<u128, PayloadError> {
        Ok(u128::from_le_bytes(self.array()?))
    }
    /// A finite f64: for the fields a model only ever stores finite (states, parameters).
    pub fn f64(&mut self) -> Result<f64, PayloadError> {
        let at = self.at;
        let x = self.f64_any()?;
        if x.is_finite() {
            Ok(x)
        } else {
            Err(PayloadError::NonFinite { at })
        }
    }
    /// An f64 of any value: for fields that may legally be NaN or infinite (published outputs).
    pub fn f64_any(&mut self) -> Result<f64, PayloadError> {
        Ok(f64::from_le_bytes(self.array()?))
    }
    /// Finite f64s into every element of `out`.
    pub fn fill(&mut self, out: &mut [f64]) -> Result<(), PayloadError> {
        for x in out {
            *x = self.f64()?;
        }
        Ok(())
    }
    /// f64s of any value into every element of `out`.
    pub fn fill_any(&mut self, out: &mut [f64]) -> Result<(), PayloadError> {
        for x in out {
            *x = self.f64_any()?;
        }
        Ok(())
    }
    /// Text written by [`PayloadWriter::text`].
    pub fn text(&mut self) -> Result<String, PayloadError> {
        let len = u32::from_le_bytes(self.array()?) as usize;
        let at = self.at;
        let raw = self.take(len)?;
        String::from_utf8(raw.to_vec()).map_err(|_| PayloadError::Text { at })
    }
    /// The end of the payload: refused when bytes remain.
    pub fn finish(self) -> Result<(), PayloadError> {
        match self.bytes.len() - self.at {
            0 => Ok(()),
            extra => Err(PayloadError::Trailing { extra }),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> Vec<u8> {
        let mut w = PayloadWriter::default();
        w.u8(3);
        w.f64s(&[1.5, -2.25]);
        w.flag(true);
        w.i32(-7);
        w.text("rotor");
        w.f64(f64::NAN);
        w.into_bytes()
    }

    #[test]
    fn reads_back_what_was_written() {
        let b = sample();
        // 1 + 2 * 8 + 1 + 4 + (4 + 5) + 8 bytes.
        assert_eq!(b.len(), 39);
        let mut r = PayloadReader::new(&b);
        assert_eq!(r.u8(), Ok(3));
        let mut xs = [0.0; 2];
        r.fill(&mut xs).unwrap();
        assert_eq!(xs, [1.5, -2.25]);
        assert_eq!(r.flag(), Ok(true));
        assert_eq!(r.i32(), Ok(-7));
        assert_eq!(r.text().as_deref(), Ok("rotor"));
        assert!(r.f64_any().unwrap().is_nan());
        assert_eq!(r.finish(), Ok(()));
    }

    #[test]
    fn names_the_byte_of_each_refusal() {
        let b = sample();
        let mut r = PayloadReader::new(&b[..30]);
        r.take(30).unwrap();
        assert_eq!(r.u8(), Err(PayloadError::Truncated { at: 30 }));

        let mut r = PayloadReader::new(&b);
        r.take(31).unwrap();
        assert_eq!(r.f64(), Err(PayloadError::NonFinite { at: 31 }));

        let mut bad = b.clone();
        bad[17] = 2;
        let mut r = PayloadReader::new(&bad);
        r.take(17).unwrap();
        assert_eq!(r.flag(), Err(PayloadError::Flag { at: 17 }));

        let mut bad = b.clone();
        bad[26] = 0xff;
        let mut r = PayloadReader::new(&bad);
        r.take(22).unwrap();
        assert_eq!(r.text(), Err(PayloadError::Text { at: 26 }));

        // A length field beyond the bytes is a truncation, not an allocation of 4 GiB.
        let mut bad = b.clone();
        bad[22..26].copy_from_slice(&u32::MAX.to_le_bytes());
        let mut r = PayloadReader::new(&bad);
        r.take(22).unwrap();
        assert_eq!(r.text(), Err(PayloadError::Truncated { at: 26 }));

        let mut r = PayloadReader::new(&b);
        r.take(38).unwrap();
        assert_eq!(r.finish(), Err(PayloadError::Trailing { extra: 1 }));
    }

    #[test]
    fn a_fixed_image_is_checked_for_its_size_then_its_version() {
        let b = sample();
        let mut r = PayloadReader::fixed_image(&b, 39, 3).unwrap();
        assert_eq!(r.position(), 1);
        let mut xs = [0.0; 2];
        r.fill(&mut xs).unwrap();
        assert_eq!(xs, [1.5, -2.25]);
        let short = PayloadReader::fixed_image(&b[..38], 39, 3).map(|r| r.position());
        assert_eq!(
            short,
            Err(ImageError::Length {
                expected: 39,
                got: 38
            })
        );
        let empty = PayloadReader::fixed_image(&[], 39, 3).map(|r| r.position());
        assert_eq!(
            empty,
            Err(ImageError::Length {
                expected: 39,
                got: 0
            })
        );
        let other = PayloadReader::fixed_image(&b, 39, 4).map(|r| r.position());
        assert_eq!(other, Err(ImageError::Version(3)));
        assert_eq!(
            ImageError::Length {
                expected: 39,
                got: 38
            }
            .to_string(),
            "expected 39 bytes, got 38"
        );
        assert_eq!(
            ImageError::Version(3).to_string(),
            "unknown format version 3"
        );
    }
}

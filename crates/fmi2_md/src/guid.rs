//! The GUID: a UUID derived from the SHA-256 of the TOML bytes, so any change to the table
//! (variables, units, attributes) changes the GUID, and the same bytes always give the same GUID.

use sha2::{Digest, Sha256};

/// `{xxxxxxxx-xxxx-8xxx-yxxx-xxxxxxxxxxxx}`: the first 128 bits of SHA-256(bytes), with the
/// version nibble set to 8 (RFC 9562 custom UUID) and the RFC variant bits `10`.
#[must_use]
pub fn guid_from_bytes(bytes: &[u8]) -> String {
    let digest = Sha256::digest(bytes);
    let mut b = [0u8; 16];
    b.copy_from_slice(&digest[..16]);
    b[6] = (b[6] & 0x0f) | 0x80;
    b[8] = (b[8] & 0x3f) | 0x80;
    let h: String = b.iter().map(|x| format!("{x:02x}")).collect();
    format!(
        "{{{}-{}-{}-{}-{}}}",
        &h[0..8],
        &h[8..12],
        &h[12..16],
        &h[16..20],
        &h[20..32]
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sha256_prefix_of_abc() {
        // SHA-256("abc") = ba7816bf 8f01cfea 414140de 5dae2223 b00361a3 96177a9c b410ff61 f20015ad
        // (FIPS 180-2 example); byte 6 0xcf -> 0x8f (version 8), byte 8 0x41 -> 0x81 (variant 10).
        assert_eq!(
            guid_from_bytes(b"abc"),
            "{ba7816bf-8f01-8fea-8141-40de5dae2223}"
        );
    }

    #[test]
    fn stable_and_sensitive() {
        let a = guid_from_bytes(b"vr = 1\n");
        assert_eq!(a, guid_from_bytes(b"vr = 1\n"));
        assert_ne!(a, guid_from_bytes(b"vr = 2\n"));
        assert_eq!(a.len(), 38);
    }
}

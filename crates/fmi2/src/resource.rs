//! `fmuResourceLocation` (a URI) to a local folder.
//!
//! Masters disagree on the spelling: `file:/p`, `file:///p`, `file:////p` (ecos),
//! `file://localhost/p`, with or without a trailing slash, percent-encoded or not. All of them
//! mean the local folder `/p`. Anything unusable (NULL, empty, another scheme or host, a folder
//! that does not exist) is `None`, never an error: a model without resources may not need them.

use percent_encoding::percent_decode_str;
use std::path::PathBuf;

/// The local path a resource-location URI names, whether or not it exists.
#[must_use]
pub fn uri_to_path(uri: &str) -> Option<PathBuf> {
    let uri = uri.trim();
    let scheme_len = "file:".len();
    if uri.len() < scheme_len || !uri[..scheme_len].eq_ignore_ascii_case("file:") {
        return None;
    }
    let rest = &uri[scheme_len..];
    let path = if let Some(after) = rest.strip_prefix("//") {
        // `file://host/p`: the authority ends at the next slash; only a local host is usable.
        // `file:///p` and `file:////p` have an empty authority.
        let slash = after.find('/')?;
        let (host, path) = after.split_at(slash);
        if !(host.is_empty() || host.eq_ignore_ascii_case("localhost")) {
            return None;
        }
        path
    } else if rest.starts_with('/') {
        rest
    } else {
        return None;
    };
    let bytes: Vec<u8> = percent_decode_str(path).collect();
    // Collapse the leading slashes of `file:////p` and drop trailing ones (bytes, not text: a
    // Linux path need not be UTF-8).
    let start = bytes.iter().position(|&b| b != b'/').unwrap_or(bytes.len());
    let end = bytes
        .iter()
        .rposition(|&b| b != b'/')
        .map_or(start, |i| i + 1);
    let mut out = PathBuf::from("/");
    if start < end {
        out.push(bytes_to_path(bytes[start..end].to_vec()));
    }
    Some(out)
}

/// The usable resources folder for `fmi2Instantiate`'s `fmuResourceLocation`.
#[must_use]
pub fn resource_dir(location: Option<&str>) -> Option<PathBuf> {
    let path = uri_to_path(location?)?;
    path.is_dir().then_some(path)
}

#[cfg(unix)]
fn bytes_to_path(bytes: Vec<u8>) -> PathBuf {
    use std::os::unix::ffi::OsStringExt;
    PathBuf::from(std::ffi::OsString::from_vec(bytes))
}

#[cfg(not(unix))]
fn bytes_to_path(bytes: Vec<u8>) -> PathBuf {
    PathBuf::from(String::from_utf8_lossy(&bytes).into_owned())
}

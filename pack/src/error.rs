//! Why packing failed; each variant reads as a one-line reason.

use std::path::PathBuf;

#[derive(Debug, thiserror::Error)]
pub enum PackError {
    #[error("{0}")]
    ModelDescription(#[from] fmi2_md::MdError),
    #[error("cannot read {path}: {source}")]
    Read {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error("cannot write {path}: {source}")]
    Write {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error("zip {path}: {source}")]
    Zip {
        path: PathBuf,
        source: zip::result::ZipError,
    },
    #[error("cannot run `{command}`: {source}")]
    Spawn {
        command: String,
        source: std::io::Error,
    },
    #[error("`{command}` failed ({status})")]
    CommandFailed { command: String, status: String },
    #[error("`cargo metadata` output not understood: {0}")]
    Metadata(String),
    #[error("no cdylib for `{crate_name}` at {path} (build it, or drop --skip-build)")]
    MissingBinary { crate_name: String, path: PathBuf },
    #[error("{path} does not contain GUID {guid} of modelDescription/{id}.toml: the binary is stale (rebuild it, or drop --skip-build)")]
    StaleBinary {
        path: PathBuf,
        guid: String,
        id: String,
    },
    #[error("{origin}: {source}")]
    SystemParse {
        origin: String,
        source: Box<toml::de::Error>,
    },
    #[error("{origin}: {message}")]
    System { origin: String, message: String },
    #[error("writing XML: {0}")]
    Xml(String),
    #[error("generating resource {what}: {message}")]
    Resource { what: String, message: String },
    #[error("--only {0}: no FMU or system of that name")]
    UnknownSelection(String),
}

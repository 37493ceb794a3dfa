//! One `.fmu`: modelDescription.xml from the table, the renamed cdylib, resources, documentation.

use crate::resources::generated_resources;
use crate::zipper::Archive;
use crate::{docs, PackError};
use fmi2_md::ModelDescription;
use std::path::{Path, PathBuf};

/// The licence files every FMU carries (the standard's `documentation/licenses/`): the project's
/// MIT licence and the notices of the data compiled in with it.
const LICENSES: [(&str, &str); 2] = [
    ("license.txt", include_str!("../../LICENSE")),
    (
        "THIRD-PARTY-NOTICES.md",
        include_str!("../../THIRD-PARTY-NOTICES.md"),
    ),
];

/// Where the inputs of one FMU are.
#[derive(Debug, Clone)]
pub struct FmuSources {
    pub md: ModelDescription,
    /// The release cdylib (`lib<crate>.so`).
    pub binary: PathBuf,
    /// The FMU crate's folder, e.g. `fmus/<crate>/` (optional `resources/` and
    /// `documentation/fragment.html` below it).
    pub crate_dir: PathBuf,
    /// Where resource generators keep what is costly to recompute (`target/pack-cache`).
    pub cache_dir: PathBuf,
}

/// What was written.
#[derive(Debug, Clone)]
pub struct FmuSummary {
    pub path: PathBuf,
    pub variables: usize,
    pub resources: usize,
    pub bytes: u64,
}

/// Zip paths, FMI 2.0 layout: the binary without cargo's `lib` prefix.
/// The FMI version of an archive. One binary serves both (it exports the fmi2 and the fmi3
/// functions); the versions differ in the model description and the binary's folder.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FmiVersion {
    /// FMI 2.0: `dist/<id>.fmu`, `binaries/linux64/`.
    V2,
    /// FMI 3.0: `dist/fmi3/<id>.fmu`, `binaries/x86_64-linux/`.
    V3,
}

impl FmiVersion {
    /// Both versions, in the order the packer writes them.
    pub const ALL: [FmiVersion; 2] = [FmiVersion::V2, FmiVersion::V3];

    /// The platform folder under `binaries/` (FMI 2.0 section 2.4, FMI 3.0 section 2.5.1).
    #[must_use]
    pub fn platform(self) -> &'static str {
        match self {
            FmiVersion::V2 => "linux64",
            FmiVersion::V3 => "x86_64-linux",
        }
    }

    /// The archive's folder below the dist folder: FMI 3.0 FMUs go to `fmi3/` under the same
    /// file names.
    #[must_use]
    pub fn subfolder(self) -> &'static str {
        match self {
            FmiVersion::V2 => "",
            FmiVersion::V3 => "fmi3",
        }
    }

    /// `"2.0"` or `"3.0"`.
    #[must_use]
    pub fn number(self) -> &'static str {
        match self {
            FmiVersion::V2 => "2.0",
            FmiVersion::V3 => "3.0",
        }
    }

    fn model_description_xml(self, md: &ModelDescription) -> Result<String, fmi2_md::MdError> {
        match self {
            FmiVersion::V2 => fmi2_md::xml::model_description_xml(md),
            FmiVersion::V3 => fmi2_md::xml3::model_description_xml(md),
        }
    }
}

/// The binary's path inside an archive of `version`.
#[must_use]
pub fn binary_entry(model_identifier: &str, version: FmiVersion) -> String {
    format!("binaries/{}/{model_identifier}.so", version.platform())
}

/// Writes `<dist>/<modelIdentifier>.fmu`.
///
/// # Errors
/// A missing binary, unreadable inputs, or a write failure.
pub fn write_fmu(
    src: &FmuSources,
    dist: &Path,
    version: FmiVersion,
) -> Result<FmuSummary, PackError> {
    let id = &src.md.model.model_identifier;
    let binary = std::fs::read(&src.binary).map_err(|_| PackError::MissingBinary {
        crate_name: src.md.model.crate_name.clone(),
        path: src.binary.clone(),
    })?;
    // The binary compiles the GUID in (generated from the same table); finding it proves the
    // binary and the XML about to be written belong together.
    let guid = src.md.guid.as_bytes();
    if !binary.windows(guid.len()).any(|w| w == guid) {
        return Err(PackError::StaleBinary {
            path: src.binary.clone(),
            guid: src.md.guid.clone(),
            id: id.clone(),
        });
    }
    let path = dist.join(version.subfolder()).join(format!("{id}.fmu"));
    let mut zip = Archive::create(&path)?;
    zip.add(
        "modelDescription.xml",
        version.model_description_xml(&src.md)?.as_bytes(),
    )?;
    zip.add_executable(&binary_entry(id, version), &binary)?;

    let mut resources = 0;
    let res_dir = src.crate_dir.join("resources");
    if res_dir.is_dir() {
        resources += zip.add_dir(&res_dir, "resources/")?;
    }
    for (name, bytes) in generated_resources(&src.md, &src.cache_dir)? {
        zip.add(&format!("resources/{name}"), &bytes)?;
        resources += 1;
    }

    let fragment_path = src.crate_dir.join("documentation").join("fragment.html");
    let fragment = if fragment_path.is_file() {
        Some(
            std::fs::read_to_string(&fragment_path).map_err(|source| PackError::Read {
                path: fragment_path.clone(),
                source,
            })?,
        )
    } else {
        None
    };
    zip.add(
        "documentation/index.html",
        docs::index_html(&src.md, fragment.as_deref(), version)?.as_bytes(),
    )?;
    for (name, text) in LICENSES {
        zip.add(&format!("documentation/licenses/{name}"), text.as_bytes())?;
    }
    let path = zip.finish()?;
    let bytes = std::fs::metadata(&path).map(|m| m.len()).unwrap_or(0);
    Ok(FmuSummary {
        path,
        variables: src.md.variables.len(),
        resources,
        bytes,
    })
}

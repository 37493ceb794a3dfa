//! Writing zip archives: `/` paths, deflate, a fixed timestamp so the same inputs give the same
//! bytes, and a check that no path is written twice.

use crate::PackError;
use std::collections::BTreeSet;
use std::io::Write;
use std::path::{Path, PathBuf};
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, DateTime, ZipWriter};

/// An archive being written to a file.
pub struct Archive {
    path: PathBuf,
    zip: ZipWriter<std::fs::File>,
    names: BTreeSet<String>,
}

impl Archive {
    /// Creates (or replaces) the archive at `path`, creating its folder.
    ///
    /// # Errors
    /// The file cannot be created.
    pub fn create(path: &Path) -> Result<Self, PackError> {
        if let Some(dir) = path.parent() {
            std::fs::create_dir_all(dir).map_err(|source| PackError::Write {
                path: dir.to_owned(),
                source,
            })?;
        }
        let file = std::fs::File::create(path).map_err(|source| PackError::Write {
            path: path.to_owned(),
            source,
        })?;
        Ok(Self {
            path: path.to_owned(),
            zip: ZipWriter::new(file),
            names: BTreeSet::new(),
        })
    }

    fn options(unix_mode: u32) -> SimpleFileOptions {
        SimpleFileOptions::default()
            .compression_method(CompressionMethod::Deflated)
            .last_modified_time(DateTime::default())
            .unix_permissions(unix_mode)
    }

    fn zip_err(&self, source: zip::result::ZipError) -> PackError {
        PackError::Zip {
            path: self.path.clone(),
            source,
        }
    }

    /// Adds a file under `name` (a `/`-separated path inside the archive).
    ///
    /// # Errors
    /// The name is already used, or writing fails.
    pub fn add(&mut self, name: &str, bytes: &[u8]) -> Result<(), PackError> {
        self.add_with_mode(name, bytes, 0o644)
    }

    /// Adds an executable file (a shared library).
    ///
    /// # Errors
    /// As [`Self::add`].
    pub fn add_executable(&mut self, name: &str, bytes: &[u8]) -> Result<(), PackError> {
        self.add_with_mode(name, bytes, 0o755)
    }

    fn add_with_mode(&mut self, name: &str, bytes: &[u8], mode: u32) -> Result<(), PackError> {
        debug_assert!(!name.contains('\\'));
        if !self.names.insert(name.to_owned()) {
            return Err(self.zip_err(zip::result::ZipError::InvalidArchive(
                "the same path is written twice".into(),
            )));
        }
        self.zip
            .start_file(name, Self::options(mode))
            .map_err(|e| self.zip_err(e))?;
        self.zip
            .write_all(bytes)
            .map_err(|source| PackError::Write {
                path: self.path.clone(),
                source,
            })
    }

    /// Adds every file below `dir` under the archive folder `prefix` (sorted, `/` separators).
    ///
    /// # Errors
    /// A file cannot be read, or as [`Self::add`].
    pub fn add_dir(&mut self, dir: &Path, prefix: &str) -> Result<usize, PackError> {
        let mut files = Vec::new();
        collect_files(dir, &mut files)?;
        files.sort();
        for f in &files {
            let rel = f.strip_prefix(dir).unwrap_or(f);
            let name = rel
                .components()
                .map(|c| c.as_os_str().to_string_lossy().into_owned())
                .collect::<Vec<_>>()
                .join("/");
            let bytes = std::fs::read(f).map_err(|source| PackError::Read {
                path: f.clone(),
                source,
            })?;
            self.add(&format!("{prefix}{name}"), &bytes)?;
        }
        Ok(files.len())
    }

    /// Writes the central directory and closes the file.
    ///
    /// # Errors
    /// Writing fails.
    pub fn finish(self) -> Result<PathBuf, PackError> {
        let path = self.path.clone();
        self.zip.finish().map_err(|source| PackError::Zip {
            path: path.clone(),
            source,
        })?;
        Ok(path)
    }
}

fn collect_files(dir: &Path, out: &mut Vec<PathBuf>) -> Result<(), PackError> {
    let entries = std::fs::read_dir(dir).map_err(|source| PackError::Read {
        path: dir.to_owned(),
        source,
    })?;
    for e in entries {
        let e = e.map_err(|source| PackError::Read {
            path: dir.to_owned(),
            source,
        })?;
        let p = e.path();
        if p.is_dir() {
            collect_files(&p, out)?;
        } else {
            out.push(p);
        }
    }
    Ok(())
}

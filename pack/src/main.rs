//! `cargo run --release --bin pack`: builds every FMU crate in release and writes
//! `dist/<modelIdentifier>.fmu` and `dist/<System>.ssp`.

use clap::Parser;
use fmi2_md::ModelDescription;
use pack::cargo::{build_release, cdylib_path, workspace};
use pack::fmu::{write_fmu, FmiVersion, FmuSources};
use pack::stamp::Stamp;
use pack::system::load_system;
use pack::PackError;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// Build the spanmorph FMUs and SSP systems into dist/.
#[derive(Debug, Parser)]
#[command(name = "pack", version)]
struct Args {
    /// Use the release cdylibs already built instead of running `cargo build --release`.
    #[arg(long)]
    skip_build: bool,
    /// Pack only these FMUs (modelIdentifier) or systems (name); repeatable.
    #[arg(long, value_name = "ID")]
    only: Vec<String>,
    /// Output folder, relative to the workspace root unless absolute.
    #[arg(long, default_value = "dist")]
    dist: PathBuf,
}

fn tomls_in(dir: &Path) -> Result<Vec<PathBuf>, PackError> {
    if !dir.is_dir() {
        return Ok(Vec::new());
    }
    let mut v: Vec<PathBuf> = std::fs::read_dir(dir)
        .map_err(|source| PackError::Read {
            path: dir.to_owned(),
            source,
        })?
        .filter_map(Result::ok)
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    v.sort();
    Ok(v)
}

fn run(args: &Args) -> Result<(), PackError> {
    let ws = workspace()?;
    let dist = ws.root.join(&args.dist);
    let stamp = Stamp::for_checkout(&ws.root);
    let mds = tomls_in(&ws.root.join("modelDescription"))?
        .iter()
        .map(|p| ModelDescription::from_path(p).map(|md| stamp.apply(&md)))
        .collect::<Result<Vec<_>, _>>()?;
    let systems = tomls_in(&ws.root.join("systems"))?
        .iter()
        .map(|p| load_system(p, &mds))
        .collect::<Result<Vec<_>, _>>()?;
    let selected = |name: &str| args.only.is_empty() || args.only.iter().any(|o| o == name);
    for o in &args.only {
        let known = mds.iter().any(|m| &m.model.model_identifier == o)
            || systems.iter().any(|s| &s.name == o);
        if !known {
            return Err(PackError::UnknownSelection(o.clone()));
        }
    }

    for md in mds.iter().filter(|m| selected(&m.model.model_identifier)) {
        let crate_name = &md.model.crate_name;
        if !args.skip_build {
            build_release(&ws, crate_name)?;
        }
        let sources = FmuSources {
            md: md.clone(),
            binary: cdylib_path(&ws.target_dir, crate_name),
            crate_dir: ws.package_dir(crate_name)?.to_owned(),
            cache_dir: ws.target_dir.join("pack-cache"),
        };
        for version in FmiVersion::ALL {
            let summary = write_fmu(&sources, &dist, version)?;
            println!(
                "{}: FMI {}, {} variables, {} resource file(s), GUID {}, {} bytes",
                summary.path.display(),
                version.number(),
                summary.variables,
                summary.resources,
                md.guid,
                summary.bytes
            );
        }
    }
    for sys in systems.iter().filter(|s| selected(&s.name)) {
        let summary = pack::ssp::write_ssp(sys, &dist, &dist)?;
        println!(
            "{}: {} component(s), {} connection(s), {} parameter set(s)",
            summary.path.display(),
            summary.components,
            summary.connections,
            summary.parameter_sets
        );
    }
    Ok(())
}

fn main() -> ExitCode {
    let args = Args::parse();
    match run(&args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            // One line: multi-line validation reports are joined.
            let msg = e.to_string().replace('\n', " ");
            eprintln!("pack: error: {msg}");
            ExitCode::FAILURE
        }
    }
}

//! One file per subcommand; each exposes `Args` (clap) and `run(Args) -> anyhow::Result<()>`.

use std::process::ExitCode;

pub mod analyze;
pub mod bench;
pub mod cosim;
pub mod drive;
pub mod fmu_files;
pub mod fmu_info;
pub mod interrupt;
pub mod limits;
pub mod plot;
pub mod simulate;
pub mod stiffness;
pub mod study;

/// Exit code for bad user input (same as clap's usage errors).
pub const EXIT_BAD_INPUT: u8 = 2;

/// Marks an error as caused by the user's input (bad file, bad flag combination), so that the
/// command exits with code 2 rather than 1.
#[derive(Debug, thiserror::Error)]
#[error("{0}")]
pub struct BadInput(pub String);

/// Whether `e` is an FMU or SSP package that the importer refused (a bad archive, entry,
/// modelDescription, binary or system structure): the user's input, not a failure of locogear.
fn is_refused_package(e: &(dyn std::error::Error + 'static)) -> bool {
    use locogear::master::ssp::SspError;
    use locogear::master::{FmuError, LibraryError};
    // SspError::Fmu holds its cause boxed: the chain shows the Box.
    let fmu = e
        .downcast_ref::<FmuError>()
        .or_else(|| e.downcast_ref::<Box<FmuError>>().map(|b| &**b));
    if let Some(e) = fmu {
        return matches!(
            e,
            FmuError::Archive(_)
                | FmuError::MissingModelDescription { .. }
                | FmuError::ModelDescription { .. }
                | FmuError::UnsupportedFmiVersion { .. }
                | FmuError::NotCoSimulation { .. }
                | FmuError::MissingBinary { .. }
                | FmuError::LibraryOutsidePackage { .. }
                | FmuError::Library(LibraryError::MissingFunction { .. })
        );
    }
    if let Some(e) = e.downcast_ref::<SspError>() {
        return !matches!(e, SspError::Master(_) | SspError::Fmu { .. });
    }
    e.is::<locogear::master::ArchiveError>()
}

/// Print the error chain and map it to the process exit code: 128 + the signal for a run
/// stopped by SIGINT or SIGTERM ([`interrupt::Interrupted`]); 2 for bad input
/// ([`locogear::InputError`], [`BadInput`], TOML parse errors, a refused FMU or SSP); 1 otherwise.
pub fn exit_code(result: anyhow::Result<()>) -> ExitCode {
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(err) => {
            eprintln!("error: {err:#}");
            if let Some(stopped) = err.downcast_ref::<interrupt::Interrupted>() {
                return ExitCode::from(stopped.exit_code());
            }
            let bad_input = err.chain().any(|e| {
                e.is::<locogear::InputError>()
                    || e.is::<BadInput>()
                    || e.is::<toml::de::Error>()
                    || is_refused_package(e)
            });
            if bad_input {
                ExitCode::from(EXIT_BAD_INPUT)
            } else {
                ExitCode::FAILURE
            }
        }
    }
}

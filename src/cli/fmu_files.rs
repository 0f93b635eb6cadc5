//! `locogear fmu ...`: the FMU files generated from the variable tables, and the list of the FMUs
//! ([`locogear::fmus::all`]) that `tools/build-fmus` builds.

use std::path::PathBuf;

use anyhow::Context;
use clap::Subcommand;

use crate::cli::BadInput;
use locogear::fmi::package::write_fmu;
use locogear::fmi::registry::RegisteredModel;
use locogear::fmus::{all, find};

/// What to generate.
#[derive(Subcommand, Debug)]
pub enum FmuCommand {
    /// Write <out-dir>/<ID>.xml, the modelDescription of one model (all models without ID).
    ModelDescription {
        /// Model identifier, e.g. Oscillator.
        id: Option<String>,
        /// Directory of the checked-in descriptions.
        #[arg(long, default_value = "modelDescription")]
        out_dir: PathBuf,
    },
    /// Package <out-dir>/<ID>.fmu from the built shared library of the model.
    Package {
        /// Model identifier.
        id: String,
        /// The built cdylib (e.g. target/release/liboscillator_fmu.so).
        #[arg(long)]
        library: PathBuf,
        /// Licence text to ship.
        #[arg(long, default_value = "LICENSE")]
        licence: PathBuf,
        /// Output directory.
        #[arg(long, default_value = "target/fmu")]
        out_dir: PathBuf,
    },
    /// List the FMUs, one line each: `<ID> <cargo package> <library file>` (read by
    /// tools/build-fmus).
    List,
    /// Write the locomotive system package (SystemStructure.ssd + LocomotiveTrack.fmu +
    /// GearTransmission.fmu) from the built FMUs; drive 1 healthy unless --crack-depth is given.
    /// With --motors the 9-component system instead (also TractionMotor.fmu: a motor between
    /// each drive's torque command and its gear drive).
    System {
        /// Folder holding LocomotiveTrack.fmu and GearTransmission.fmu (and TractionMotor.fmu).
        #[arg(long, default_value = "target/fmu")]
        fmu_dir: PathBuf,
        /// The package to write. Default: systems/locomotive.ssp, with --motors
        /// systems/locomotive-motors.ssp.
        #[arg(long)]
        out: Option<PathBuf>,
        /// Crack depth on drive 1's pinion (mm) in the package's parameter set (default 0: healthy).
        #[arg(long, default_value_t = DEFAULT_SYSTEM_CRACK_MM)]
        crack_depth: f64,
        /// Write LocomotiveTrack + 4 TractionMotor + 4 GearTransmission (docs/model.md section
        /// 13.4) instead of LocomotiveTrack + 4 GearTransmission.
        #[arg(long)]
        motors: bool,
    },
}

/// Crack depth (mm) of drive 1 in the shipped system: healthy, as `locogear simulate` and
/// `locogear cosim` default to (issue 14: one default crack for both solvers); pass
/// `--crack-depth` here or to `cosim` for a cracked drive 1.
pub const DEFAULT_SYSTEM_CRACK_MM: f64 = 0.0;

/// Arguments of `locogear fmu`.
#[derive(clap::Args, Debug)]
pub struct Args {
    #[command(subcommand)]
    command: FmuCommand,
}

fn model(id: &str) -> anyhow::Result<RegisteredModel> {
    let known: Vec<_> = all().iter().map(|f| f.id()).collect();
    find(id).map(|f| f.model).ok_or_else(|| {
        BadInput(format!(
            "unknown FMU model {id:?}; known: {}",
            known.join(", ")
        ))
        .into()
    })
}

fn write_system(
    fmu_dir: &std::path::Path,
    out: &std::path::Path,
    crack_depth_mm: f64,
    motors: bool,
) -> anyhow::Result<()> {
    use locogear::cosim::locomotive_ssp::{GEAR_FMU, LOCOMOTIVE_FMU, MOTOR_FMU};
    locogear::InputError::check_non_negative("crack_depth_mm", crack_depth_mm)?;
    let build = if motors {
        locogear::cosim::locomotive_ssp::locomotive_motors_system
    } else {
        locogear::cosim::locomotive_system
    };
    let ssd = build(
        &locogear::simulate::Scenario::default(),
        locogear::fmus::gear_transmission::to_fmu(
            locogear::fmus::gear_transmission::VR_CRACK_DEPTH,
            crack_depth_mm,
        ),
    );
    let loco = fmu_dir.join("LocomotiveTrack.fmu");
    let gear = fmu_dir.join("GearTransmission.fmu");
    let motor = fmu_dir.join("TractionMotor.fmu");
    let mut files = vec![(LOCOMOTIVE_FMU, &loco), (GEAR_FMU, &gear)];
    if motors {
        files.push((MOTOR_FMU, &motor));
    }
    for (_, f) in &files {
        if !f.is_file() {
            return Err(BadInput(format!(
                "{} is missing: run tools/build-fmus first",
                f.display()
            ))
            .into());
        }
    }
    if let Some(parent) = out.parent() {
        std::fs::create_dir_all(parent)
            .with_context(|| format!("creating {}", parent.display()))?;
    }
    let files: Vec<(&str, &std::path::Path)> =
        files.iter().map(|(name, f)| (*name, f.as_path())).collect();
    locogear::master::ssp::write_ssp(out, &ssd, &files)?;
    println!("wrote {}", out.display());
    Ok(())
}

/// Run the subcommand.
pub fn run(args: Args) -> anyhow::Result<()> {
    match args.command {
        FmuCommand::List => {
            for f in all() {
                println!("{} {} {}", f.id(), f.cargo_package, f.library_file());
            }
        }
        FmuCommand::ModelDescription { id, out_dir } => {
            let chosen = match id {
                Some(id) => vec![model(&id)?],
                None => all().into_iter().map(|f| f.model).collect(),
            };
            std::fs::create_dir_all(&out_dir)
                .with_context(|| format!("creating {}", out_dir.display()))?;
            for m in chosen {
                let xml = (m.model_description)().map_err(anyhow::Error::msg)?;
                let path = out_dir.join(format!("{}.xml", m.id));
                std::fs::write(&path, xml)
                    .with_context(|| format!("writing {}", path.display()))?;
                println!("wrote {}", path.display());
            }
        }
        FmuCommand::Package {
            id,
            library,
            licence,
            out_dir,
        } => {
            let m = model(&id)?;
            let out = out_dir.join(format!("{id}.fmu"));
            write_fmu(&m, &library, &licence, &out)?;
            println!("wrote {}", out.display());
        }
        FmuCommand::System {
            fmu_dir,
            out,
            crack_depth,
            motors,
        } => {
            let out = out.unwrap_or_else(|| {
                PathBuf::from(if motors {
                    "systems/locomotive-motors.ssp"
                } else {
                    "systems/locomotive.ssp"
                })
            });
            write_system(&fmu_dir, &out, crack_depth, motors)?
        }
    }
    Ok(())
}

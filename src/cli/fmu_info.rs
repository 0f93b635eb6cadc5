//! `locogear fmu-info FILE.fmu`: load an FMI 2.0 Co-Simulation FMU with locogear's importer and
//! print its modelDescription summary (a user-facing check that an FMU loads). Given an `.ssp`
//! package instead, it lists the package's components and loads every FMU in it.

use std::path::{Path, PathBuf};

use locogear::master::ssp::SspPackage;
use locogear::master::{Causality, Fmu, UnpackBudget, VarRef};

use super::BadInput;
use super::interrupt::Interrupt;
use super::limits::UnpackArgs;

/// Arguments of `fmu-info`.
#[derive(clap::Args)]
pub struct Args {
    /// The .fmu file (or an .ssp package: its components are listed and their FMUs loaded).
    pub fmu: PathBuf,
    #[command(flatten)]
    pub unpack: UnpackArgs,
}

/// Whether `path` is a zip with a SystemStructure.ssd and no modelDescription.xml (reads the
/// archive's directory only).
fn is_ssp_package(path: &Path) -> bool {
    let Ok(file) = std::fs::File::open(path) else {
        return false;
    };
    let Ok(zip) = zip::ZipArchive::new(std::io::BufReader::new(file)) else {
        return false;
    };
    zip.index_for_name("SystemStructure.ssd").is_some()
        && zip.index_for_name("modelDescription.xml").is_none()
}

/// The components of an SSP package (every FMU loaded as `cosim` loads them), its connections
/// (with the unit conversion the master applies) and the inputs no connection feeds (they keep
/// their start value), and the Gauss–Seidel order.
fn ssp_info(path: &Path, budget: &UnpackBudget, interrupt: &Interrupt) -> anyhow::Result<()> {
    let package = SspPackage::open_with(path, budget)?;
    let ssd = &package.ssd.system;
    let system = package.load_system()?;
    interrupt.check()?;
    println!(
        "{} is an SSP package (system {:?}): all {} components load ({} connections)",
        path.display(),
        ssd.name,
        ssd.components.len(),
        ssd.connections.len()
    );
    println!();
    println!(
        "{:<20} {:<24} {:<40} connectors",
        "component", "model", "source"
    );
    for c in &ssd.components {
        let model = system
            .fmu(&c.name)
            .map_or("-", |f| f.model_description().model_name.as_str());
        println!(
            "{:<20} {:<24} {:<40} {}",
            c.name,
            model,
            c.source,
            c.connectors.len()
        );
    }
    println!();
    println!("connections (output -> input):");
    for c in system.connections() {
        let unit = |v: &VarRef| system.unit_of(v).map_or("-".to_string(), |u| u.name);
        let conversion = system.conversion(&c.to).map_or(String::new(), |k| {
            format!("  converted: x {} + {}", k.scale, k.offset)
        });
        println!(
            "  {} [{}] -> {} [{}]{conversion}",
            c.from,
            unit(&c.from),
            c.to,
            unit(&c.to)
        );
    }
    println!();
    println!("unconnected inputs (they keep their start value):");
    let mut none = true;
    for name in system.component_names() {
        let Some(fmu) = system.fmu(name) else {
            continue;
        };
        for v in &fmu.model_description().variables {
            let var = VarRef::new(name, v.name.clone());
            if v.class.causality != Causality::Input
                || system.connections().iter().any(|c| c.to == var)
            {
                continue;
            }
            none = false;
            let start = system
                .start_values()
                .iter()
                .find(|(s, _)| *s == var)
                .map(|(_, value)| value.clone())
                .or_else(|| v.start.clone())
                .map_or("-".to_string(), |x| x.to_string());
            println!("  {var} = {start}");
        }
    }
    if none {
        println!("  (none)");
    }
    println!();
    println!(
        "Gauss-Seidel order: {}",
        system.gauss_seidel_order().join(", ")
    );
    Ok(())
}

/// Load the FMU (unpack, parse, dlopen, resolve all 34 functions) and print its summary.
pub fn run(args: Args) -> anyhow::Result<()> {
    if args.fmu.is_dir() {
        return Err(BadInput(format!(
            "{}: is a directory; fmu-info takes an .fmu file (or an .ssp package)",
            args.fmu.display()
        ))
        .into());
    }
    if !args.fmu.is_file() {
        return Err(BadInput(format!("{}: no such file", args.fmu.display())).into());
    }
    // Installed before anything is unpacked, so that no folder can outlive a signal.
    let interrupt = Interrupt::install()?;
    let budget = args.unpack.budget();
    if is_ssp_package(&args.fmu) {
        return ssp_info(&args.fmu, &budget, &interrupt);
    }
    let fmu = Fmu::load_in(&args.fmu, &args.fmu, &budget)?;
    interrupt.check()?;
    let md = fmu.model_description();
    println!("model        {}", md.model_name);
    println!("FMI version  {}", md.fmi_version);
    println!("GUID         {}", md.guid);
    if let Some(tool) = &md.generation_tool {
        println!("generated by {tool}");
    }
    if let Some(cs) = &md.co_simulation {
        println!("identifier   {}", cs.model_identifier);
        println!(
            "capabilities variable step {}, get/set state {}, serialize state {}",
            cs.can_handle_variable_communication_step_size,
            cs.can_get_and_set_fmu_state,
            cs.can_serialize_fmu_state
        );
    }
    if let Some(de) = &md.default_experiment {
        let show = |v: Option<f64>| v.map_or("-".to_string(), |v| v.to_string());
        println!(
            "experiment   start {} s, stop {} s, step {} s",
            show(de.start_time_s),
            show(de.stop_time_s),
            show(de.step_size_s)
        );
    }
    println!(
        "library      {} (all 34 FMI 2.0 functions resolved)",
        fmu.library_path().display()
    );
    let categories: Vec<&str> = md.log_categories.iter().map(|c| c.name.as_str()).collect();
    println!("log          {}", categories.join(", "));
    println!();
    println!(
        "{:<40} {:>6} {:<20} {:<10} {:<8} {:<10} start",
        "variable", "vr", "causality", "variability", "type", "unit"
    );
    for v in &md.variables {
        println!(
            "{:<40} {:>6} {:<20} {:<10} {:<8} {:<10} {}",
            v.name,
            v.value_reference,
            v.class.causality.name(),
            v.class.variability.name(),
            v.class.var_type.name(),
            v.unit.as_deref().unwrap_or("-"),
            v.start
                .as_ref()
                .map_or("-".to_string(), ToString::to_string)
        );
    }
    Ok(())
}

//! The `locogear` command: thin CLI edge over the library (argument parsing, files, exit codes).

mod cli;

use std::process::ExitCode;

use clap::{Parser, Subcommand};

/// Gear tooth root crack detection in locomotive vibration.
#[derive(Parser)]
#[command(name = "locogear", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Time-varying mesh stiffness of the (cracked) pinion-gear pair.
    Stiffness(cli::stiffness::Args),
    /// Synchronous average and condition indicators of one channel of a response CSV.
    Analyze(cli::analyze::Args),
    /// Speed figures (medians over repeated runs).
    Bench(cli::bench::Args),
    /// Load an FMI 2.0 Co-Simulation FMU and print its modelDescription summary.
    FmuInfo(cli::fmu_info::Args),
    /// FMU files: modelDescription.xml, packaging.
    Fmu(cli::fmu_files::Args),
    /// Co-simulation of the locomotive system (.ssp: LocomotiveTrack + 4 GearTransmission FMUs).
    Cosim(cli::cosim::Args),
    /// Monolithic locomotive-track run of a scenario: responses.csv and summary.json.
    Simulate(cli::simulate::Args),
    /// Crack-propagation study: indicators against crack size, ranking, figures, report.
    Study(cli::study::Args),
    /// Time signals and spectra in Hz of a response CSV, mesh frequency and sidebands marked.
    Plot(cli::plot::Args),
    /// One drive unit natively (the GearTransmission model) with prescribed gear rotation.
    Drive(cli::drive::Args),
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Stiffness(args) => cli::stiffness::run(args),
        Command::Analyze(args) => cli::analyze::run(args),
        Command::Bench(args) => cli::bench::run(args),
        Command::FmuInfo(args) => cli::fmu_info::run(args),
        Command::Fmu(args) => cli::fmu_files::run(args),
        Command::Simulate(args) => cli::simulate::run(args),
        Command::Study(args) => cli::study::run(args),
        Command::Drive(args) => cli::drive::run(args),
        Command::Cosim(args) => cli::cosim::run(args),
        Command::Plot(args) => cli::plot::run(args),
    };
    cli::exit_code(result)
}

//! # locogear
//!
//! Gear tooth root crack detection in locomotive vibration, after Chen, Zhai and Wang,
//! "Vibration feature evolution of locomotive with tooth root crack propagation of gear
//! transmission system", Mechanical Systems and Signal Processing 115 (2019) 29-44.
//!
//! One folder per physical subsystem:
//! - [`gear`]: involute spur geometry, potential-energy mesh stiffness, the tooth root crack, TVMS table.
//! - [`drive`]: one traction drive unit (rotor + pinion, mesh law with backlash and damping).
//! - [`vehicle`]: Bo-Bo locomotive bodies, suspensions, traction, coupler resistance.
//! - [`motor`]: the inverter-fed traction motor (characteristic, torque-control lag, inverter torque ripple).
//! - [`track`]: Zhai's vertical ballasted track (modal rail, sleepers, ballast, subgrade).
//! - [`contact`]: Hertz normal contact and Kalker/Shen-Hedrick-Elkins creep.
//! - [`irregularity`]: American track spectrum vertical profiles.
//! - [`integrate`]: Zhai's explicit two-step integrator.
//! - [`simd`]: the run-time choice of the hot loops' vector width (same bits either way).
//! - [`signal`]: angular synchronous averaging, derived signals, condition indicators.
//! - [`measurement`]: accelerometer, DAQ and tachometer between the simulation and the indicators.
//! - [`simulate`]: the coupled locomotive-track model and the standalone solver.
//! - [`study`]: crack-propagation sweeps.
//! - [`fmi`]: the generic FMI 2.0 Co-Simulation export layer (models know nothing of C; it names no model).
//! - [`fmus`]: the FMUs locogear builds, one folder per model, and the one list of them.
//! - `fmi_testing` (feature `fmi-testing`, on by default): the in-process FMU test harness and the
//!   bench model.
//! - [`master`]: FMU importer and co-simulation master.
//! - [`fmi2_schema`]: the FMI 2.0 vocabulary (causality, variability, initial, base types,
//!   values and the legal combinations) that the exporter and the importer share.
//! - [`plot`]: PNG line plots shared by the commands.
//!
//! Feature `tools` (on by default) adds everything beside the physics and the FMI export layer:
//! [`master`], [`cosim`], [`study`], [`measurement`], [`plot`], the FMU packaging and
//! modelDescription writing in [`fmi`], [`fmus::all`] and the CLI. The FMU crates build the
//! library without it (docs/architecture.md section 1).

pub mod contact;
#[cfg(feature = "tools")]
pub mod cosim;
pub mod drive;
pub mod error;
pub mod fmi;
pub mod fmi2_schema;
#[cfg(feature = "fmi-testing")]
pub mod fmi_testing;
pub mod fmus;
pub mod gear;
pub mod integrate;
pub mod irregularity;
#[cfg(feature = "tools")]
pub mod master;
#[cfg(feature = "tools")]
pub mod measurement;
pub mod motor;
#[cfg(feature = "tools")]
pub mod plot;
pub mod signal;
pub mod simd;
pub mod simulate;
#[cfg(feature = "tools")]
pub mod study;
pub mod track;
pub mod vehicle;

pub use error::InputError;

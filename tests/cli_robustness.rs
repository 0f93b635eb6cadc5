//! The command line under a careless user (issue 10): signals clean the temporary folders and end
//! with 130 / 143, size-like flags have limits, a bad crack depth is refused by every command,
//! errors say each thing once, and `cosim` runs outside the repository.
//!
//! The co-simulation tests need the packages written by `tools/build-fmus` (tools/test builds
//! them before cargo test).

use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

fn repo() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

fn system_ssp() -> PathBuf {
    let path = repo().join("systems/locomotive.ssp");
    assert!(
        path.is_file(),
        "{} missing: run tools/build-fmus first",
        path.display()
    );
    path
}

/// `locogear ARGS` in `cwd` with a private TMPDIR.
fn locogear_in(exe: &Path, cwd: &Path, tmp: &Path, args: &[&str]) -> Output {
    Command::new(exe)
        .args(args)
        .current_dir(cwd)
        .env("TMPDIR", tmp)
        .env_remove("LOCOGEAR_FMU_DIR")
        .output()
        .expect("run locogear")
}

fn locogear(args: &[&str]) -> Output {
    let tmp = tempfile::tempdir().unwrap();
    let out = locogear_in(
        Path::new(env!("CARGO_BIN_EXE_locogear")),
        repo(),
        tmp.path(),
        args,
    );
    assert_empty(tmp.path());
    out
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn assert_empty(dir: &Path) {
    let left: Vec<_> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    assert!(
        left.is_empty(),
        "left behind in {}: {left:?}",
        dir.display()
    );
}

/// Starts a long co-simulation, waits (bounded polling of the file system) until it has unpacked
/// into its private TMPDIR, sends `signal` and returns its exit status once it ends.
fn interrupted_cosim(signal: &str) -> (Option<i32>, String) {
    let ssp = system_ssp();
    interrupted(
        &["cosim", "--ssp", ssp.to_str().unwrap(), "--stop", "20"],
        signal,
    )
}

/// `locogear ARGS --out DIR` (a command that co-simulates), interrupted by `signal` once it has
/// unpacked FMUs into its private TMPDIR; checks that the folders are gone and DIR was not
/// written, and returns the exit status and stderr.
fn interrupted(args: &[&str], signal: &str) -> (Option<i32>, String) {
    let tmp = tempfile::tempdir().unwrap();
    let out = tempfile::tempdir().unwrap();
    let out_dir = out.path().join("run");
    let mut child = Command::new(env!("CARGO_BIN_EXE_locogear"))
        .args(args)
        .current_dir(repo())
        .arg("--out")
        .arg(&out_dir)
        .env("TMPDIR", tmp.path())
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .expect("spawn locogear cosim");
    let deadline = Instant::now() + Duration::from_secs(60);
    let unpacked = || {
        std::fs::read_dir(tmp.path())
            .unwrap()
            .filter_map(Result::ok)
            .any(|e| e.file_name().to_string_lossy().starts_with("locogear-fmu-"))
    };
    while !unpacked() {
        assert!(Instant::now() < deadline, "no temporary folder after 60 s");
        assert!(child.try_wait().unwrap().is_none(), "{args:?} ended early");
        std::thread::sleep(Duration::from_millis(5));
    }
    let status = Command::new("kill")
        .args([signal, &child.id().to_string()])
        .status()
        .expect("kill");
    assert!(status.success());
    let deadline = Instant::now() + Duration::from_secs(60);
    let status = loop {
        if let Some(status) = child.try_wait().unwrap() {
            break status;
        }
        if Instant::now() > deadline {
            child.kill().unwrap();
            panic!("{args:?} did not stop within 60 s of {signal}");
        }
        std::thread::sleep(Duration::from_millis(5));
    };
    let mut message = String::new();
    std::io::Read::read_to_string(&mut child.stderr.take().unwrap(), &mut message).unwrap();
    assert_empty(tmp.path());
    assert!(!out_dir.exists(), "an interrupted run wrote {out_dir:?}");
    (status.code(), message)
}

#[test]
fn sigterm_removes_the_temporary_folders_and_exits_143() {
    let (code, message) = interrupted_cosim("-TERM");
    assert_eq!(code, Some(143), "{message}");
    assert!(message.contains("stopped by SIGTERM"), "{message}");
}

#[test]
fn sigint_removes_the_temporary_folders_and_exits_130() {
    let (code, message) = interrupted_cosim("-INT");
    assert_eq!(code, Some(130), "{message}");
    assert!(message.contains("stopped by SIGINT"), "{message}");
}

#[test]
fn sigint_stops_a_cosim_study_and_removes_its_temporary_folders() {
    // Two long cases on one thread: the signal comes while the first co-simulates; the study
    // stops at the next communication step (its FMU folders deleted), starts no other case and
    // writes nothing.
    let ssp = system_ssp();
    let (code, message) = interrupted(
        &[
            "study",
            "--system",
            ssp.to_str().unwrap(),
            "--cases",
            "2",
            "--replicas",
            "1",
            "--jobs",
            "1",
            "--duration",
            "30",
        ],
        "-INT",
    );
    assert_eq!(code, Some(130), "{message}");
    assert!(message.contains("stopped by SIGINT"), "{message}");
}

#[test]
fn size_like_flags_have_limits_named_in_the_error_and_the_help() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let out_s = out.to_str().unwrap();
    // Refused before the input file is even read.
    let r = locogear(&[
        "analyze",
        "--in",
        "missing.csv",
        "--channel",
        "motor[1].acc_z",
        "--points-per-rev",
        "1073741824",
        "--out",
        out_s,
    ]);
    assert_eq!(r.status.code(), Some(2), "{}", stderr(&r));
    assert_eq!(
        stderr(&r).trim(),
        "error: invalid input: asa.points_per_rev = 1073741824: must be a power of two within 8..=65536"
    );
    for (args, needle) in [
        (
            vec!["stiffness", "--points", "1000000"],
            "table.points_per_mesh = 1000000",
        ),
        (
            vec!["stiffness", "--slices", "100000"],
            "table.slices = 100000",
        ),
        (
            vec!["study", "--cases", "1000000", "--out", out_s],
            "cases = 1000000: must be within 2..=100",
        ),
        (vec!["study", "--jobs", "0", "--out", out_s], "jobs = 0"),
        (
            vec!["bench", "stiffness", "--lookups", "100000000000"],
            "outside the limits 1 to 100000000",
        ),
        (
            vec![
                "analyze",
                "--in",
                "x",
                "--channel",
                "y",
                "--teeth",
                "99999",
                "--out",
                out_s,
            ],
            "outside the limits 1 to 1000",
        ),
    ] {
        let r = locogear(&args);
        assert_eq!(r.status.code(), Some(2), "{args:?}: {}", stderr(&r));
        assert!(stderr(&r).contains(needle), "{args:?}: {}", stderr(&r));
    }
    assert!(!out.exists());
    for (command, needle) in [
        ("analyze", "8 to 65536"),
        ("stiffness", "64 to 100000"),
        ("study", "2 to 100"),
        ("study", "capped"),
    ] {
        let help = String::from_utf8_lossy(&locogear(&[command, "--help"]).stdout).into_owned();
        assert!(
            help.contains(needle),
            "{command} --help lacks {needle:?}: {help}"
        );
    }
}

#[test]
fn jobs_above_the_core_count_are_capped_with_a_warning() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("study");
    let r = locogear(&[
        "study",
        "--cases",
        "2",
        "--duration",
        "0.3",
        "--transient",
        "0.1",
        "--jobs",
        "100000",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(r.status.success(), "{}", stderr(&r));
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    assert!(
        stderr(&r).contains(&format!(
            "warning: --jobs 100000 is more than the {cores} available cores; using {cores}"
        )),
        "{}",
        stderr(&r)
    );
    let stdout = String::from_utf8_lossy(&r.stdout);
    assert!(stdout.contains(&format!("{cores} jobs")), "{stdout}");
}

#[test]
fn a_negative_or_nan_crack_depth_is_refused_by_every_command() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let out_s = out.to_str().unwrap();
    let ssp = system_ssp();
    for (depth, shown) in [("-1", "-1"), ("nan", "NaN")] {
        let r = locogear(&[
            "simulate",
            "--duration",
            "0.01",
            "--crack-depth",
            depth,
            "--out",
            out_s,
        ]);
        assert_eq!(r.status.code(), Some(2), "{}", stderr(&r));
        assert_eq!(
            stderr(&r).trim(),
            format!("error: invalid input: crack.depth_mm = {shown}: must be finite and >= 0")
        );
        let r = locogear(&["stiffness", "--crack-depth", depth]);
        assert_eq!(r.status.code(), Some(2), "{}", stderr(&r));
        assert!(stderr(&r).contains(&format!("crack.depth_mm = {shown}")));
        let r = locogear(&[
            "cosim",
            "--ssp",
            ssp.to_str().unwrap(),
            "--crack-depth",
            depth,
            "--out",
            out_s,
        ]);
        assert_eq!(r.status.code(), Some(2), "{}", stderr(&r));
        assert!(
            stderr(&r).contains(&format!(
                "crack_depth_mm = {shown}: must be finite and >= 0"
            )),
            "{}",
            stderr(&r)
        );
    }
    assert!(!out.exists(), "no output on bad input");
}

#[test]
fn a_study_that_cannot_write_says_so_once() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("a-file");
    std::fs::write(&file, "x").unwrap();
    let r = locogear(&["study", "--out", file.to_str().unwrap()]);
    assert_eq!(r.status.code(), Some(2), "{}", stderr(&r));
    assert_eq!(
        stderr(&r).trim(),
        format!(
            "error: --out {}: exists and is not a directory",
            file.display()
        )
    );
    // Below a file: the study runs, then the folder cannot be made; the cause appears once.
    let below = file.join("study");
    let r = locogear(&[
        "study",
        "--cases",
        "2",
        "--duration",
        "0.3",
        "--transient",
        "0.1",
        "--out",
        below.to_str().unwrap(),
    ]);
    assert_eq!(r.status.code(), Some(1), "{}", stderr(&r));
    // Off a terminal the study reports its progress a line per run on stderr; the error is the
    // one line after them.
    let text = stderr(&r);
    let errors: Vec<&str> = text
        .lines()
        .filter(|l| !l.starts_with("study depth "))
        .collect();
    assert_eq!(
        errors,
        [format!(
            "error: cannot write {}: Not a directory (os error 20)",
            below.display()
        )],
        "{text}"
    );
}

#[test]
fn cosim_runs_outside_the_repository() {
    let cwd = tempfile::tempdir().unwrap();
    let tmp = tempfile::tempdir().unwrap();
    system_ssp();
    let exe = Path::new(env!("CARGO_BIN_EXE_locogear"));
    let args = ["cosim", "--stop", "0.01", "--out", "run"];
    // Found next to the executable (target/release/../../systems/locomotive.ssp).
    let r = locogear_in(exe, cwd.path(), tmp.path(), &args);
    assert!(r.status.success(), "{}", stderr(&r));
    assert!(cwd.path().join("run/responses.csv").is_file());
    assert_empty(tmp.path());

    // An installed binary with nothing around it: the error says how to get a system.
    let bin = tempfile::tempdir().unwrap();
    let installed = bin.path().join("locogear");
    std::fs::copy(exe, &installed).unwrap();
    let r = locogear_in(&installed, cwd.path(), tmp.path(), &args);
    assert_eq!(r.status.code(), Some(2), "{}", stderr(&r));
    let message = stderr(&r);
    for needle in [
        "no locomotive system found",
        "./systems/locomotive.ssp",
        "$LOCOGEAR_FMU_DIR (not set)",
        "Pass --ssp FILE",
        "set LOCOGEAR_FMU_DIR",
        "tools/build-fmus",
    ] {
        assert!(message.contains(needle), "{needle:?} not in {message}");
    }

    // With LOCOGEAR_FMU_DIR naming the installed FMUs, the system is built on the fly (in the
    // command's own temporary folder, removed afterwards).
    let fmus = repo().join("target/fmu");
    let r = Command::new(&installed)
        .args(["cosim", "--stop", "0.01", "--out", "run2"])
        .current_dir(cwd.path())
        .env("TMPDIR", tmp.path())
        .env("LOCOGEAR_FMU_DIR", &fmus)
        .output()
        .unwrap();
    assert!(r.status.success(), "{}", stderr(&r));
    assert!(stderr(&r).contains("built from"), "{}", stderr(&r));
    assert!(cwd.path().join("run2/responses.csv").is_file());
    assert_empty(tmp.path());
}

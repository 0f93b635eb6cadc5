// Shared by the FMU crates' C tests (`#[path = "../../c_program_support.rs"] mod ...;`): builds
// the crate's tests/c_program.c against fmu/include/locogear_fmi2.h (the cbindgen header that
// tools/build-fmus checks against src/fmi/exports.rs) and fmpy's fmi2Functions.h
// (a conflicting declaration fails the build), links the crate's shared library, runs it and
// returns the numbers it prints on stdout.

use std::path::{Path, PathBuf};
use std::process::Command;

/// fmpy's copy of the FMI 2.0 C headers (fmi2Functions.h, fmi2FunctionTypes.h, ...).
fn fmi2_headers() -> PathBuf {
    let python = std::env::var("LOCOGEAR_PYTHON").unwrap_or_else(|_| "python3".into());
    let out = Command::new(&python)
        .args([
            "-c",
            "import fmpy, os; print(os.path.join(os.path.dirname(fmpy.__file__), 'c-code'))",
        ])
        .output()
        .unwrap_or_else(|e| {
            panic!("running {python}: {e} (set LOCOGEAR_PYTHON to the venv of tools/test)")
        });
    assert!(
        out.status.success(),
        "fmpy is not importable by {python}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let dir = PathBuf::from(String::from_utf8_lossy(&out.stdout).trim());
    assert!(
        dir.join("fmi2Functions.h").is_file(),
        "{} has no fmi2Functions.h",
        dir.display()
    );
    dir
}

/// The directory holding the crate's cdylib `lib<name>.so` (built by cargo before the tests).
fn library_dir(name: &str) -> PathBuf {
    let file = format!("lib{name}.so");
    let exe = std::env::current_exe().unwrap();
    let deps = exe.parent().unwrap();
    [deps, deps.parent().unwrap()]
        .into_iter()
        .find(|d| d.join(&file).is_file())
        .map(Path::to_path_buf)
        .unwrap_or_else(|| panic!("{file} next to the test binary"))
}

/// Compiles `<manifest_dir>/tests/c_program.c` with `-D<guid_macro>="<guid>"` and the header in
/// `include_dir`, links `lib<library>.so`, runs it, and returns the numbers of its whitespace-separated stdout with
/// its stderr (where the logger callback prints).
pub fn build_and_run(
    manifest_dir: &str,
    include_dir: &str,
    library: &str,
    guid_macro: &str,
    guid: &str,
) -> (Vec<f64>, String) {
    let dir = tempfile::tempdir().unwrap();
    let exe = dir.path().join("c_program");
    let lib_dir = library_dir(library);
    let include = Path::new(include_dir);
    assert!(include.join("locogear_fmi2.h").is_file());
    let cc = std::env::var("CC").unwrap_or_else(|_| "cc".into());
    let build = Command::new(&cc)
        .args(["-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic"])
        .arg(format!("-D{guid_macro}=\"{guid}\""))
        .arg("-I")
        .arg(fmi2_headers())
        .arg("-I")
        .arg(include)
        .arg(Path::new(manifest_dir).join("tests/c_program.c"))
        .arg("-L")
        .arg(&lib_dir)
        .arg(format!("-Wl,-rpath,{}", lib_dir.display()))
        .arg(format!("-l{library}"))
        .arg("-o")
        .arg(&exe)
        .output()
        .expect("a C compiler (cc)");
    assert!(
        build.status.success(),
        "C build failed:\n{}",
        String::from_utf8_lossy(&build.stderr)
    );
    let run = Command::new(&exe).output().unwrap();
    let stderr = String::from_utf8_lossy(&run.stderr).into_owned();
    assert!(
        run.status.success(),
        "C program failed ({:?}):\n{stderr}",
        run.status.code()
    );
    let fields = String::from_utf8_lossy(&run.stdout)
        .split_whitespace()
        .map(|s| s.parse().unwrap())
        .collect();
    (fields, stderr)
}

//! Writes a `.fmu`: a zip (deflate entries, paths without a leading `./`) with
//! modelDescription.xml, the icon model.png, binaries/linux64/<ID>.so, documentation/index.html
//! and the licence (documentation/licenses/license.txt).

use std::io::Write;
use std::path::Path;

use zip::CompressionMethod;
use zip::write::SimpleFileOptions;

use super::registry::RegisteredModel;

/// Why packaging failed.
#[derive(Debug, thiserror::Error)]
pub enum PackageError {
    /// Reading an input or writing the archive failed.
    #[error("{path}: {source}")]
    Io {
        /// File concerned.
        path: String,
        /// Cause.
        source: std::io::Error,
    },
    /// The zip writer failed.
    #[error("zip: {0}")]
    Zip(#[from] zip::result::ZipError),
    /// The model's description or documentation could not be generated.
    #[error("{0}")]
    Model(String),
}

fn read(path: &Path) -> Result<Vec<u8>, PackageError> {
    std::fs::read(path).map_err(|source| PackageError::Io {
        path: path.display().to_string(),
        source,
    })
}

/// Where the licence goes: FMI 2.0 (section "FMU Distribution", the archive layout) puts the
/// licences in `documentation/licenses/`, with `license.{txt,html}` as their entry point.
pub(crate) const LICENCE_ENTRY: &str = "documentation/licenses/license.txt";

/// Side of the `model.png` icon at the archive root, pixels.
pub(crate) const ICON_SIZE_PX: u32 = 128;

/// The FMU icon of model `m` (PNG bytes): a gear wheel over the model identifier.
pub(crate) fn icon(m: &RegisteredModel) -> Result<Vec<u8>, PackageError> {
    let dir = tempfile::tempdir().map_err(|source| PackageError::Io {
        path: std::env::temp_dir().display().to_string(),
        source,
    })?;
    let path = dir.path().join("model.png");
    crate::plot::save_icon_png(&path, m.id, 12, ICON_SIZE_PX)
        .map_err(|e| PackageError::Model(e.to_string()))?;
    read(&path)
}

/// The archive entries of model `m`: (path inside the FMU, bytes).
pub(crate) fn entries(
    m: &RegisteredModel,
    shared_library: &Path,
    licence: &Path,
) -> Result<Vec<(String, Vec<u8>)>, PackageError> {
    let md = (m.model_description)().map_err(PackageError::Model)?;
    let doc = (m.documentation)().map_err(PackageError::Model)?;
    Ok(vec![
        ("modelDescription.xml".into(), md.into_bytes()),
        ("model.png".into(), icon(m)?),
        (
            format!("binaries/linux64/{}.so", m.id),
            read(shared_library)?,
        ),
        ("documentation/index.html".into(), doc.into_bytes()),
        (LICENCE_ENTRY.into(), read(licence)?),
    ])
}

/// Write `out` (the `.fmu`) for model `m` from its built shared library and the licence text.
pub fn write_fmu(
    m: &RegisteredModel,
    shared_library: &Path,
    licence: &Path,
    out: &Path,
) -> Result<(), PackageError> {
    let items = entries(m, shared_library, licence)?;
    let io = |source| PackageError::Io {
        path: out.display().to_string(),
        source,
    };
    if let Some(dir) = out.parent() {
        std::fs::create_dir_all(dir).map_err(io)?;
    }
    let file = std::fs::File::create(out).map_err(io)?;
    let mut zip = zip::ZipWriter::new(file);
    let opts = SimpleFileOptions::default()
        .compression_method(CompressionMethod::Deflated)
        .unix_permissions(0o644);
    for (name, bytes) in items {
        zip.start_file(name, opts)?;
        zip.write_all(&bytes).map_err(io)?;
    }
    zip.finish()?;
    Ok(())
}

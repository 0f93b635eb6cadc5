//! Safe unpacking of FMU and SSP archives into a private temporary folder.
//!
//! An FMU is a zip file from an untrusted source. Every entry name is checked before anything is
//! written: absolute paths, `..` components and symbolic links are refused (each with its own
//! error). Every entry's declared compression ratio is checked before it is written, and the bytes
//! actually inflated are counted against one [`UnpackBudget`] that a command shares between an SSP
//! package and every FMU in it, so that an archive whose headers lie about its sizes (a zip bomb)
//! is stopped while it expands, and many archives together cannot fill the disk either.

use std::fs;
use std::io::{self, Read, Write};
use std::path::{Component, Path, PathBuf};
use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};

use tempfile::TempDir;

/// Default [`UnpackLimits::max_total_bytes`] in MiB (locogear's own system of five FMUs unpacks
/// to about 60 MB).
pub const DEFAULT_MAX_UNPACK_MIB: u64 = 256;

/// Default [`UnpackLimits::max_ratio`]: deflate cannot compress better than about 1032:1, and
/// real binaries and data compress 2:1 to 20:1.
pub(crate) const DEFAULT_MAX_RATIO: u64 = 1000;

/// Limits applied while unpacking.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct UnpackLimits {
    /// Largest total number of bytes the archives sharing one [`UnpackBudget`] may expand to,
    /// all entries of all of them together.
    pub max_total_bytes: u64,
    /// Largest number of entries of one archive.
    pub max_entries: usize,
    /// Largest ratio uncompressed size / compressed size of one entry, declared or actual.
    pub max_ratio: u64,
}

impl Default for UnpackLimits {
    /// [`DEFAULT_MAX_UNPACK_MIB`] (256 MiB), 100,000 entries and [`DEFAULT_MAX_RATIO`] (1000:1):
    /// far above any real FMU (locogear's are a few MB), far below what would fill a disk.
    fn default() -> Self {
        Self {
            max_total_bytes: DEFAULT_MAX_UNPACK_MIB << 20,
            max_entries: 100_000,
            max_ratio: DEFAULT_MAX_RATIO,
        }
    }
}

/// The bytes one command may unpack, shared by every archive it opens (an SSP package and each
/// FMU in it). Cheap to clone: clones count against the same total.
#[derive(Debug, Clone)]
pub struct UnpackBudget {
    limits: UnpackLimits,
    used_bytes: Arc<AtomicU64>,
}

impl UnpackBudget {
    /// A fresh budget of `limits.max_total_bytes`.
    pub fn new(limits: UnpackLimits) -> Self {
        Self {
            limits,
            used_bytes: Arc::new(AtomicU64::new(0)),
        }
    }

    /// The limits.
    pub fn limits(&self) -> &UnpackLimits {
        &self.limits
    }

    /// Bytes written so far by every archive of this budget.
    pub(crate) fn used_bytes(&self) -> u64 {
        self.used_bytes.load(Ordering::SeqCst)
    }

    fn remaining_bytes(&self) -> u64 {
        self.limits
            .max_total_bytes
            .saturating_sub(self.used_bytes())
    }

    fn charge(&self, bytes: u64) {
        self.used_bytes.fetch_add(bytes, Ordering::SeqCst);
    }
}

impl Default for UnpackBudget {
    fn default() -> Self {
        Self::new(UnpackLimits::default())
    }
}

/// Why an archive could not be unpacked.
#[derive(Debug, thiserror::Error)]
pub enum ArchiveError {
    /// The file could not be opened or read, or the folder could not be written.
    #[error("cannot read or write {path}")]
    Io {
        /// File or folder concerned.
        path: PathBuf,
        /// Underlying error.
        source: io::Error,
    },
    /// The file is not a readable zip archive.
    #[error("{path}: not a valid zip archive")]
    Zip {
        /// The archive.
        path: PathBuf,
        /// Underlying error.
        source: zip::result::ZipError,
    },
    /// An entry name is absolute (`/x`, `\x`, `C:x`).
    #[error("{archive}: entry {entry:?} has an absolute path; refused")]
    AbsolutePath {
        /// The archive.
        archive: PathBuf,
        /// The entry name as stored.
        entry: String,
    },
    /// An entry name has a `..` component.
    #[error("{archive}: entry {entry:?} has a '..' component (escapes the folder); refused")]
    ParentComponent {
        /// The archive.
        archive: PathBuf,
        /// The entry name as stored.
        entry: String,
    },
    /// An entry is a symbolic link.
    #[error("{archive}: entry {entry:?} is a symbolic link; refused")]
    Symlink {
        /// The archive.
        archive: PathBuf,
        /// The entry name as stored.
        entry: String,
    },
    /// An entry name is not valid UTF-8 or contains a NUL.
    #[error("{archive}: entry name {entry:?} is not a plain UTF-8 path; refused")]
    BadName {
        /// The archive.
        archive: PathBuf,
        /// The entry name, lossily decoded.
        entry: String,
    },
    /// The archive expands past what is left of [`UnpackLimits::max_total_bytes`].
    #[error(
        "{archive}: entry {entry:?} expands past the unpack limit of {} MiB ({limit_bytes} bytes, \
         shared by every archive the command unpacks, {used_before_bytes} bytes used before this \
         archive); refused as a possible zip bomb",
        limit_bytes >> 20
    )]
    TooLarge {
        /// The archive.
        archive: PathBuf,
        /// Entry being inflated when the limit was reached.
        entry: String,
        /// The limit.
        limit_bytes: u64,
        /// Bytes the budget had spent on earlier archives.
        used_before_bytes: u64,
    },
    /// An entry's uncompressed size is more than [`UnpackLimits::max_ratio`] times its compressed
    /// size.
    #[error(
        "{archive}: entry {entry:?} inflates {size_bytes} bytes from {compressed_bytes}, a ratio \
         above the limit of {limit}:1; refused as a zip bomb"
    )]
    TooCompressed {
        /// The archive.
        archive: PathBuf,
        /// The entry.
        entry: String,
        /// Uncompressed size (declared, or inflated so far when the header lies).
        size_bytes: u64,
        /// Compressed size.
        compressed_bytes: u64,
        /// The limit.
        limit: u64,
    },
    /// The archive has more entries than [`UnpackLimits::max_entries`].
    #[error("{archive}: {entries} entries, more than the limit of {limit}; refused")]
    TooManyEntries {
        /// The archive.
        archive: PathBuf,
        /// Number of entries.
        entries: usize,
        /// The limit.
        limit: usize,
    },
}

/// Checks an entry name and turns it into a relative path made of normal components only.
fn checked_relative_path(archive: &Path, name: &str) -> Result<PathBuf, ArchiveError> {
    let refuse_absolute = || ArchiveError::AbsolutePath {
        archive: archive.to_path_buf(),
        entry: name.to_string(),
    };
    if name.contains('\0') {
        return Err(ArchiveError::BadName {
            archive: archive.to_path_buf(),
            entry: name.to_string(),
        });
    }
    let bytes = name.as_bytes();
    let has_drive = bytes.len() >= 2 && bytes[1] == b':' && bytes[0].is_ascii_alphabetic();
    if name.starts_with('/') || name.starts_with('\\') || has_drive {
        return Err(refuse_absolute());
    }
    let mut relative = PathBuf::new();
    // Zip names use '/', but some Windows tools write '\': treat both as separators.
    for part in name.split(['/', '\\']) {
        match Path::new(part).components().next() {
            None => {}
            Some(Component::CurDir) => {}
            Some(Component::ParentDir) => {
                return Err(ArchiveError::ParentComponent {
                    archive: archive.to_path_buf(),
                    entry: name.to_string(),
                });
            }
            Some(Component::Normal(_)) => relative.push(part),
            Some(Component::RootDir | Component::Prefix(_)) => return Err(refuse_absolute()),
        }
    }
    Ok(relative)
}

/// Unpacks `archive` into a new private temporary folder (mode 0700, deleted when the returned
/// [`TempDir`] is dropped), with a budget of its own.
pub fn unpack(archive: &Path, limits: &UnpackLimits) -> Result<TempDir, ArchiveError> {
    unpack_with(archive, archive, &UnpackBudget::new(*limits))
}

/// Unpacks `archive` as [`unpack`] does, counting the bytes against `budget`; errors name the
/// archive `shown` (e.g. `system.ssp/resources/x.fmu` for an FMU unpacked from a package).
pub(crate) fn unpack_with(
    archive: &Path,
    shown: &Path,
    budget: &UnpackBudget,
) -> Result<TempDir, ArchiveError> {
    let limits = budget.limits();
    let io_err = |path: &Path| {
        let path = path.to_path_buf();
        move |source| ArchiveError::Io { path, source }
    };
    let zip_err = |source| ArchiveError::Zip {
        path: shown.to_path_buf(),
        source,
    };
    let file = fs::File::open(archive).map_err(io_err(shown))?;
    let mut zip = zip::ZipArchive::new(io::BufReader::new(file)).map_err(zip_err)?;
    if zip.len() > limits.max_entries {
        return Err(ArchiveError::TooManyEntries {
            archive: shown.to_path_buf(),
            entries: zip.len(),
            limit: limits.max_entries,
        });
    }
    let dir = tempfile::Builder::new()
        .prefix("locogear-fmu-")
        .tempdir()
        .map_err(io_err(&std::env::temp_dir()))?;
    let used_before_bytes = budget.used_bytes();
    for index in 0..zip.len() {
        let mut entry = zip.by_index(index).map_err(zip_err)?;
        let name =
            String::from_utf8(entry.name_raw().to_vec()).map_err(|e| ArchiveError::BadName {
                archive: shown.to_path_buf(),
                entry: String::from_utf8_lossy(e.as_bytes()).into_owned(),
            })?;
        let relative = checked_relative_path(shown, &name)?;
        if entry.is_symlink() {
            return Err(ArchiveError::Symlink {
                archive: shown.to_path_buf(),
                entry: name,
            });
        }
        let target = dir.path().join(&relative);
        if entry.is_dir() {
            fs::create_dir_all(&target).map_err(io_err(&target))?;
            continue;
        }
        let compressed = entry.compressed_size();
        let ratio_limit_bytes = compressed.saturating_mul(limits.max_ratio);
        let too_compressed = |size_bytes| ArchiveError::TooCompressed {
            archive: shown.to_path_buf(),
            entry: name.clone(),
            size_bytes,
            compressed_bytes: compressed,
            limit: limits.max_ratio,
        };
        let too_large = || ArchiveError::TooLarge {
            archive: shown.to_path_buf(),
            entry: name.clone(),
            limit_bytes: limits.max_total_bytes,
            used_before_bytes,
        };
        // The declared sizes first, before anything is written...
        if entry.size() > ratio_limit_bytes {
            return Err(too_compressed(entry.size()));
        }
        let remaining = budget.remaining_bytes();
        if entry.size() > remaining {
            return Err(too_large());
        }
        if let Some(parent) = target.parent() {
            fs::create_dir_all(parent).map_err(io_err(parent))?;
        }
        let mut out = fs::File::create(&target).map_err(io_err(&target))?;
        // ...then the bytes actually inflated, since the declared size may lie: read at most one
        // byte past the smaller of the two limits.
        let allowed = remaining.min(ratio_limit_bytes);
        let written =
            io::copy(&mut (&mut entry).take(allowed + 1), &mut out).map_err(|e| {
                match e.kind() {
                    io::ErrorKind::InvalidData => zip_err(zip::result::ZipError::Io(e)),
                    _ => ArchiveError::Io {
                        path: target.clone(),
                        source: e,
                    },
                }
            })?;
        budget.charge(written);
        if written > ratio_limit_bytes {
            return Err(too_compressed(written));
        }
        if written > remaining {
            return Err(too_large());
        }
        out.flush().map_err(io_err(&target))?;
    }
    Ok(dir)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn check(name: &str) -> Result<PathBuf, ArchiveError> {
        checked_relative_path(Path::new("a.fmu"), name)
    }

    #[test]
    fn entry_names_are_classified() {
        assert_eq!(
            check("binaries/linux64/x.so").unwrap(),
            PathBuf::from("binaries/linux64/x.so")
        );
        assert_eq!(
            check("./modelDescription.xml").unwrap(),
            PathBuf::from("modelDescription.xml")
        );
        assert!(matches!(
            check("/etc/passwd"),
            Err(ArchiveError::AbsolutePath { .. })
        ));
        assert!(matches!(
            check("\\evil"),
            Err(ArchiveError::AbsolutePath { .. })
        ));
        assert!(matches!(
            check("C:evil"),
            Err(ArchiveError::AbsolutePath { .. })
        ));
        assert!(matches!(
            check("a/../../evil"),
            Err(ArchiveError::ParentComponent { .. })
        ));
        assert!(matches!(
            check("a\\..\\evil"),
            Err(ArchiveError::ParentComponent { .. })
        ));
        // A name that merely contains dots is fine.
        assert!(check("resources/..data").is_ok());
    }
}

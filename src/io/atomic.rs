//! Reading text files, and atomic file writes (a temporary file in the same folder,
//! then a rename).
//!
//! A reader of the output, or a process killed while writing it, sees either the old file
//! or the whole new one, never a truncated file. Each write has its own temporary file,
//! `.NAME.PID.XXXXXX.tmp` beside `NAME` (the writing process's id, then random letters
//! and digits from `tempfile`), so that threads of one process (the Python API, `bench`)
//! writing the same output do not collide: the last rename wins and the file is one
//! writer's whole content. After the rename the folder is synced too (on Unix), so that
//! the new name survives a power cut. A process killed (SIGKILL) in the middle of a write
//! leaves its temporary file behind.

use crate::error::{Error, Result};
use std::io::{BufWriter, Seek, SeekFrom, Write};
use std::path::{Path, PathBuf};
use tempfile::NamedTempFile;

/// Write `bytes` to `path` so that readers see either the old file or the whole new one,
/// never a truncated file.
///
/// ```
/// let dir = std::env::temp_dir().join(format!("pathmodes-doc-{}", std::process::id()));
/// std::fs::create_dir_all(&dir).unwrap();
/// let file = dir.join("out.json");
/// pathmodes::io::write_atomic(&file, b"{}").unwrap();
/// assert_eq!(std::fs::read(&file).unwrap(), b"{}");
/// # std::fs::remove_dir_all(&dir).unwrap();
/// ```
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    let mut file = AtomicFile::create(path)?;
    file.write_all(bytes).map_err(|source| Error::Io {
        path: path.to_path_buf(),
        source,
    })?;
    file.commit()
}

/// An output file written in place of `path` at a temporary path beside it, for writers
/// that stream (e.g. MCAP, which also seeks): it is [`Write`] and [`Seek`];
/// [`AtomicFile::commit`] puts it in place, dropping it uncommitted removes it.
///
/// ```
/// use std::io::Write;
/// let dir = std::env::temp_dir().join(format!("pathmodes-doc-af-{}", std::process::id()));
/// std::fs::create_dir_all(&dir).unwrap();
/// let path = dir.join("big.bin");
/// let mut out = pathmodes::io::AtomicFile::create(&path).unwrap();
/// out.write_all(b"partial").unwrap();
/// assert!(!path.exists(), "nothing at the path until the commit");
/// out.commit().unwrap();
/// assert_eq!(std::fs::read(&path).unwrap(), b"partial");
/// let abandoned = pathmodes::io::AtomicFile::create(&dir.join("gone.bin")).unwrap();
/// drop(abandoned);
/// assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 1, "no temporary file is left");
/// # std::fs::remove_dir_all(&dir).unwrap();
/// ```
pub struct AtomicFile {
    path: PathBuf,
    /// The temporary file; `None` once committed. Dropping a `NamedTempFile` removes it.
    file: Option<BufWriter<NamedTempFile>>,
}

impl AtomicFile {
    /// Start writing the file that will be at `path`.
    pub fn create(path: &Path) -> Result<Self> {
        let file = temporary_file(path).map_err(|source| Error::Io {
            path: path.to_path_buf(),
            source,
        })?;
        Ok(Self {
            path: path.to_path_buf(),
            file: Some(BufWriter::new(file)),
        })
    }

    /// The path the file will have once committed.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Flush, sync to disk, rename the file into place and sync its folder.
    pub fn commit(mut self) -> Result<()> {
        let io = |source| Error::Io {
            path: self.path.clone(),
            source,
        };
        let Some(writer) = self.file.take() else {
            return Ok(());
        };
        // On an error the temporary file is dropped, which removes it.
        let file = writer.into_inner().map_err(|e| io(e.into_error()))?;
        file.as_file().sync_all().map_err(io)?;
        file.persist(&self.path).map_err(|e| io(e.error))?;
        sync_folder(&folder(&self.path)).map_err(io)
    }

    fn writer(&mut self) -> std::io::Result<&mut BufWriter<NamedTempFile>> {
        self.file
            .as_mut()
            .ok_or_else(|| std::io::Error::other("the file was already committed"))
    }
}

impl Write for AtomicFile {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        self.writer()?.write(buf)
    }

    fn flush(&mut self) -> std::io::Result<()> {
        self.writer()?.flush()
    }
}

impl Seek for AtomicFile {
    fn seek(&mut self, pos: SeekFrom) -> std::io::Result<u64> {
        self.writer()?.seek(pos)
    }
}

/// The folder of `path` (`.` for a bare file name).
fn folder(path: &Path) -> PathBuf {
    match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
        _ => PathBuf::from("."),
    }
}

/// A new, uniquely named `.NAME.PID.XXXXXX.tmp` in the folder of `path`: hidden, named
/// after the output and the process (which one left it, if it is killed), and created
/// with the permissions a plain `File::create` gives (the umask's), not `tempfile`'s
/// owner-only default, since it becomes the output.
fn temporary_file(path: &Path) -> std::io::Result<NamedTempFile> {
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "out".into());
    let prefix = format!(".{name}.{}.", std::process::id());
    let mut builder = tempfile::Builder::new();
    builder.prefix(&prefix).suffix(".tmp");
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        builder.permissions(std::fs::Permissions::from_mode(0o666));
    }
    builder.tempfile_in(folder(path))
}

/// Sync the folder `dir`, so that a rename into it is on disk. Only Unix can open a
/// folder as a file; file systems that cannot sync folders are left as they are.
fn sync_folder(dir: &Path) -> std::io::Result<()> {
    #[cfg(unix)]
    match std::fs::File::open(dir).and_then(|d| d.sync_all()) {
        Err(e)
            if matches!(
                e.kind(),
                std::io::ErrorKind::InvalidInput | std::io::ErrorKind::Unsupported
            ) => {}
        other => return other,
    }
    #[cfg(not(unix))]
    let _ = dir;
    Ok(())
}

/// The text of the file at `path`, with the path in the error.
pub(crate) fn read_text(path: &Path) -> Result<String> {
    std::fs::read_to_string(path).map_err(|source| {
        // Bytes that are not text are bad input (exit code 3), not an I/O failure.
        if source.kind() == std::io::ErrorKind::InvalidData {
            Error::Parse {
                path: path.to_path_buf(),
                message: "not UTF-8 text".into(),
            }
        } else {
            Error::Io {
                path: path.to_path_buf(),
                source,
            }
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn threads_writing_one_path_at_once_all_succeed_and_leave_one_whole_file() {
        let dir = std::env::temp_dir().join(format!("pathmodes-atomic-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("out.bin");
        // Big enough that the writes overlap in time; each writer's bytes are its number.
        const LEN: usize = 1 << 20;
        let writers = 8u8;
        let barrier = std::sync::Barrier::new(usize::from(writers));
        std::thread::scope(|s| {
            let handles: Vec<_> = (0..writers)
                .map(|i| {
                    let (path, barrier) = (&path, &barrier);
                    s.spawn(move || {
                        barrier.wait();
                        write_atomic(path, &vec![i; LEN])
                    })
                })
                .collect();
            for h in handles {
                h.join().unwrap().unwrap();
            }
        });
        let bytes = std::fs::read(&path).unwrap();
        assert_eq!(bytes.len(), LEN, "the file is one writer's whole content");
        assert!(
            bytes.iter().all(|&b| b == bytes[0]),
            "the file mixes writers"
        );
        let left: Vec<_> = std::fs::read_dir(&dir).unwrap().collect();
        assert_eq!(left.len(), 1, "no temporary file is left: {left:?}");
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn a_file_in_a_missing_folder_is_an_io_error_naming_the_output() {
        let path = std::env::temp_dir().join("pathmodes-no-such-folder/out.json");
        let e = write_atomic(&path, b"{}").unwrap_err();
        assert!(
            matches!(&e, Error::Io { path: p, .. } if p == &path),
            "{e:?}"
        );
    }

    #[cfg(unix)]
    #[test]
    fn the_output_gets_the_permissions_of_a_plain_create() {
        use std::os::unix::fs::PermissionsExt;
        let dir = std::env::temp_dir().join(format!("pathmodes-perm-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let plain = dir.join("plain");
        std::fs::write(&plain, b"x").unwrap();
        let atomic = dir.join("atomic");
        write_atomic(&atomic, b"x").unwrap();
        let mode = |p: &Path| std::fs::metadata(p).unwrap().permissions().mode() & 0o777;
        assert_eq!(mode(&atomic), mode(&plain));
        std::fs::remove_dir_all(&dir).unwrap();
    }
}

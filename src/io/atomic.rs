//! Reading text files, and atomic file writes (a temporary file in the same folder,
//! then a rename).
//!
//! A reader of the output, or a process killed while writing it, sees either the old file
//! or the whole new one, never a truncated file. A process killed (SIGKILL) in the middle
//! of a write leaves its temporary file behind, named `.NAME.PID.tmp` beside `NAME`.

use crate::error::{Error, Result};
use std::fs::File;
use std::io::{BufWriter, Seek, SeekFrom, Write};
use std::path::{Path, PathBuf};

/// Write `bytes` to `path` so that readers see either the old file or the whole new one,
/// never a truncated file.
///
/// ```
/// let dir = std::env::temp_dir().join(format!("pathmodes-doc-{}", std::process::id()));
/// std::fs::create_dir_all(&dir).unwrap();
/// let file = dir.join("out.json");
/// pathmodes::io::write_atomic(&file, b"{}").unwrap();
/// assert_eq!(std::fs::read(&file).unwrap(), b"{}");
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
/// ```
pub struct AtomicFile {
    path: PathBuf,
    tmp: PathBuf,
    file: Option<BufWriter<File>>,
}

impl AtomicFile {
    /// Start writing the file that will be at `path`.
    pub fn create(path: &Path) -> Result<Self> {
        let tmp = temporary_path(path);
        let file = File::create(&tmp).map_err(|source| Error::Io {
            path: path.to_path_buf(),
            source,
        })?;
        Ok(Self {
            path: path.to_path_buf(),
            tmp,
            file: Some(BufWriter::new(file)),
        })
    }

    /// The path the file will have once committed.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Flush, sync to disk and rename the file into place.
    pub fn commit(mut self) -> Result<()> {
        let io = |source| Error::Io {
            path: self.path.clone(),
            source,
        };
        let Some(writer) = self.file.take() else {
            return Ok(());
        };
        let result = (|| {
            let file = writer.into_inner().map_err(|e| e.into_error())?;
            file.sync_all()?;
            drop(file);
            std::fs::rename(&self.tmp, &self.path)
        })();
        if result.is_err() {
            let _ = std::fs::remove_file(&self.tmp);
        }
        result.map_err(io)
    }

    fn writer(&mut self) -> std::io::Result<&mut BufWriter<File>> {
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

impl Drop for AtomicFile {
    fn drop(&mut self) {
        if self.file.take().is_some() {
            let _ = std::fs::remove_file(&self.tmp);
        }
    }
}

/// `.NAME.PID.tmp` in the folder of `path`: hidden, named after the output and the
/// process writing it (so that concurrent writers do not collide).
fn temporary_path(path: &Path) -> PathBuf {
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
        _ => PathBuf::from("."),
    };
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "out".into());
    dir.join(format!(".{name}.{}.tmp", std::process::id()))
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

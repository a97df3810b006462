//! The path-database reader (`pathmodes compress` input: JSON lines or our MCAP) on
//! arbitrary bytes: records (each a path or a reported error) or an error, never a panic.
//! The reader takes a file, so each input is written to one scratch file first.
#![no_main]

use libfuzzer_sys::fuzz_target;
use std::path::PathBuf;
use std::sync::OnceLock;

fn scratch() -> &'static PathBuf {
    static FILE: OnceLock<PathBuf> = OnceLock::new();
    FILE.get_or_init(|| {
        std::env::temp_dir().join(format!("pathmodes-fuzz-db-{}.jsonl", std::process::id()))
    })
}

fuzz_target!(|data: &[u8]| {
    if std::fs::write(scratch(), data).is_ok() {
        let _ = pathmodes::io::read_path_database(scratch());
    }
});

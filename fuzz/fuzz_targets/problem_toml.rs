//! The problem-file reader on arbitrary bytes: it must return a problem or an error,
//! never panic, hang or overflow its stack.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        // Relative mesh and scene files are looked up next to a file that does not exist.
        let _ = pathmodes::io::parse_problem(text, "fuzz-input/problem.toml".as_ref());
    }
});

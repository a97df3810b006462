//! The result reader (`pathmodes run --json` output, read back by `render` and `export`)
//! on arbitrary bytes: a result or an error, never a panic.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        let _ = pathmodes::io::parse_json::<pathmodes::ModeSet>(
            text,
            "fuzz-input/result.json".as_ref(),
        );
    }
});

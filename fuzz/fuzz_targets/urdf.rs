//! The URDF reader on arbitrary bytes: a robot or an error, never a panic. Mesh files the
//! input names are resolved against a folder that has none, so they are reported missing.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        let _ = pathmodes::robot::Robot::from_urdf_str(text, "fuzz-input".as_ref());
    }
});

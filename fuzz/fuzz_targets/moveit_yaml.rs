//! The MoveIt planning-scene reader on arbitrary bytes: it must return obstacles or an
//! error, never panic, hang or overflow its stack.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        let _ = pathmodes::io::parse_moveit_scene(text, "fuzz-input/scene.yaml".as_ref());
    }
});

//! Ctrl-C (SIGINT) and SIGTERM as a flag that long work polls, so that it stops early and
//! still writes what it found.

use signal_hook::consts::{SIGINT, SIGTERM};
use std::sync::atomic::AtomicBool;
use std::sync::{Arc, OnceLock};

/// Exit code of a second Ctrl-C, which ends the process at once (128 + SIGINT).
const HARD_EXIT: i32 = 130;

/// The process's interrupt flag: false until the first SIGINT or SIGTERM, then true. A
/// second signal ends the process at once (exit code 130), in case writing the results
/// hangs. The handlers are installed on the first call; later calls return the same flag.
///
/// Commands hand the flag to [`pathmodes::Estimator::with_interrupt`] (or poll it between
/// units of their own work) and, when it is raised, write their outputs with
/// `"termination": "interrupted"` and return [`pathmodes::Error::Interrupted`].
pub fn install() -> Arc<AtomicBool> {
    static FLAG: OnceLock<Arc<AtomicBool>> = OnceLock::new();
    FLAG.get_or_init(|| {
        let flag = Arc::new(AtomicBool::new(false));
        for signal in [SIGINT, SIGTERM] {
            // The shutdown must be registered first: it fires only once the flag is set,
            // that is on the second signal.
            let registered =
                signal_hook::flag::register_conditional_shutdown(signal, HARD_EXIT, flag.clone())
                    .and_then(|_| signal_hook::flag::register(signal, flag.clone()));
            if let Err(e) = registered {
                eprintln!("warning: Ctrl-C will end the process without saving results ({e})");
            }
        }
        flag
    })
    .clone()
}

/// Whether the flag has been raised.
pub fn raised(flag: &AtomicBool) -> bool {
    flag.load(std::sync::atomic::Ordering::Relaxed)
}

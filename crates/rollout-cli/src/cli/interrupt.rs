//! Interrupted runs leave no staging folder behind: the staging folders of unfinished outputs
//! are registered here, and on SIGINT or SIGTERM a watcher thread removes them before the
//! program exits (with 128 + the signal number, as a shell reports a killed program).
//! Folders left by a process that died without running it (SIGKILL, power loss) are removed
//! by the next run writing beside them ([`remove_stale`]).

use std::fs;
use std::path::{Path, PathBuf};
use std::sync::{Mutex, MutexGuard, Once};

/// Staging folders of the outputs being written.
static STAGING: Mutex<Vec<PathBuf>> = Mutex::new(Vec::new());
/// Installs the signal watcher once.
static WATCHER: Once = Once::new();

fn staging() -> MutexGuard<'static, Vec<PathBuf>> {
    STAGING
        .lock()
        .unwrap_or_else(|poisoned| poisoned.into_inner())
}

/// Starts the thread that cleans up on SIGINT/SIGTERM (once per process).
fn install_watcher() {
    WATCHER.call_once(|| {
        use signal_hook::consts::{SIGINT, SIGTERM};
        // Without a watcher (the signals cannot be hooked) an interrupted run leaves its
        // folder to the stale-folder cleanup of the next run.
        if let Ok(mut signals) = signal_hook::iterator::Signals::new([SIGINT, SIGTERM]) {
            std::thread::spawn(move || {
                if let Some(signal) = signals.forever().next() {
                    for dir in staging().iter() {
                        let _ = fs::remove_dir_all(dir);
                    }
                    std::process::exit(128 + signal);
                }
            });
        }
    });
}

/// Registers a staging folder to remove if the program is interrupted.
pub fn register(dir: &Path) {
    install_watcher();
    staging().push(dir.to_path_buf());
}

/// Forgets a staging folder (committed or discarded).
pub fn unregister(dir: &Path) {
    staging().retain(|d| d != dir);
}

/// Holds off the interrupt cleanup while `f` runs (a commit moving files into place is not
/// cut in the middle: the signal is handled when it returns).
pub fn uninterrupted<T>(f: impl FnOnce() -> T) -> T {
    let _held = staging();
    f()
}

/// Removes the staging folders `.NAME.partial-PID` in `parent` whose process is no longer
/// running (checked through `/proc`; where there is no `/proc` nothing is removed).
pub fn remove_stale(parent: &Path, name: &str) {
    let proc_fs = Path::new("/proc");
    if !proc_fs.join("self").exists() {
        return;
    }
    let prefix = format!(".{name}.partial-");
    let Ok(entries) = fs::read_dir(parent) else {
        return;
    };
    for entry in entries.flatten() {
        let file_name = entry.file_name();
        let Some(pid) = file_name
            .to_str()
            .and_then(|n| n.strip_prefix(&prefix))
            .and_then(|p| p.parse::<u32>().ok())
        else {
            continue;
        };
        if pid != std::process::id() && !proc_fs.join(pid.to_string()).exists() {
            let _ = fs::remove_dir_all(entry.path());
        }
    }
}

//! Standard output that tolerates a closed pipe: `rollout run | head -1` ends quietly instead
//! of panicking when `head` stops reading.

use super::CliError;
use std::fmt::Arguments;
use std::io::{ErrorKind, Write};

/// Writes `args` to stdout. A reader that went away (broken pipe) becomes
/// [`CliError::closed_pipe`], which ends the program quietly; any other failure is an output
/// error.
pub fn write(args: Arguments<'_>) -> Result<(), CliError> {
    let mut out = std::io::stdout().lock();
    out.write_fmt(args)
        .and_then(|()| out.flush())
        .map_err(|e| match e.kind() {
            ErrorKind::BrokenPipe => CliError::closed_pipe(),
            _ => CliError::io(std::path::Path::new("<stdout>"), e),
        })
}

/// `print!` that returns the closed-pipe or output error to the caller (`?` it).
macro_rules! out {
    ($($arg:tt)*) => {
        $crate::cli::stdout::write(format_args!($($arg)*))
    };
}

/// `println!` that returns the closed-pipe or output error to the caller (`?` it).
macro_rules! outln {
    () => {
        $crate::cli::stdout::write(format_args!("\n"))
    };
    ($($arg:tt)*) => {
        $crate::cli::stdout::write(format_args!("{}\n", format_args!($($arg)*)))
    };
}

pub(crate) use {out, outln};

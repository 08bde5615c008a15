//! Standard output: commands build their text, `main` writes it once at the end. A closed pipe
//! (`smclab … | head`) ends the output quietly; any other failure to write is an error.

use crate::fail::Fail;
use std::io::Write;

/// Appends one formatted line to a `String`.
macro_rules! outln {
    ($out:expr) => {
        $out.push('\n')
    };
    ($out:expr, $($t:tt)*) => {{
        $out.push_str(&format!($($t)*));
        $out.push('\n');
    }};
}
pub(crate) use outln;

/// Writes `text` to stdout. A broken pipe is not an error: the reader has all it wanted.
pub fn write_stdout(text: &str) -> Result<(), Fail> {
    let mut stdout = std::io::stdout().lock();
    match stdout
        .write_all(text.as_bytes())
        .and_then(|()| stdout.flush())
    {
        Ok(()) => Ok(()),
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Ok(()),
        Err(e) => Err(Fail::output(format!("writing the standard output: {e}"))),
    }
}

/// Refuses to work for nobody. Rust's runtime replaces a closed stdout (`smclab run >&-`) with
/// `/dev/null` opened read-write before `main`, so every write "succeeds" and the output is
/// lost; that is recognised here (Linux: `/proc/self/fd*/1`). A shell's `>/dev/null` opens it
/// write-only and is left alone. (A parent that passes `/dev/null` opened read-write, as
/// Python's `subprocess.DEVNULL` does, looks the same and is refused too.)
pub fn check_stdout_open() -> Result<(), Fail> {
    let Ok(target) = std::fs::read_link("/proc/self/fd/1") else {
        return Ok(());
    };
    if target != std::path::Path::new("/dev/null") {
        return Ok(());
    }
    let Ok(info) = std::fs::read_to_string("/proc/self/fdinfo/1") else {
        return Ok(());
    };
    let flags = info
        .lines()
        .find_map(|l| l.strip_prefix("flags:"))
        .and_then(|f| u32::from_str_radix(f.trim(), 8).ok());
    // O_ACCMODE = 3, O_RDWR = 2 on Linux.
    if flags.is_some_and(|f| f & 3 == 2) {
        return Err(Fail::output(
            "the standard output is closed, or is /dev/null opened for reading and writing \
(as Python's subprocess.DEVNULL and node's stdio 'ignore' pass it): the results would be lost \
(to discard them on purpose, redirect it write-only: `>/dev/null`)",
        ));
    }
    Ok(())
}

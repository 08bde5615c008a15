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

/// Refuses to work for nobody: a standard output that was closed when the process started
/// (`smclab run >&-`) is an error, since everything written would be lost. Rust's runtime
/// replaces a closed stdout by `/dev/null` opened read-write before `main`, which looks exactly
/// like the `/dev/null` a parent passes on purpose (a shell's `>/dev/null`, Python's
/// `subprocess.DEVNULL`, node's stdio `'ignore'`), so the descriptor is looked at before that
/// ([`probe::stdout_was_closed`]); any `/dev/null` is a reader that wants nothing and is fine.
pub fn check_stdout_open() -> Result<(), Fail> {
    if probe::stdout_was_closed() {
        return Err(Fail::output(
            "the standard output is closed: the results would be lost \
(to discard them on purpose, redirect it to /dev/null)",
        ));
    }
    Ok(())
}

#[cfg(unix)]
#[allow(unsafe_code)]
mod probe {
    use std::sync::atomic::{AtomicBool, Ordering};

    static CLOSED: AtomicBool = AtomicBool::new(false);

    /// Runs before `main` (and before Rust's runtime reopens closed standard descriptors):
    /// records whether descriptor 1 was closed. Only EBADF counts; any open file is left to
    /// the final write, whose failure is an error.
    // SAFETY: no Rust runtime state is touched; `fcntl(F_GETFD)` on a plain integer descriptor
    // reads its flags and has no other effect, and the atomic store needs no initialisation.
    #[ctor::ctor(unsafe)]
    fn look_at_stdout() {
        let r = unsafe { libc::fcntl(libc::STDOUT_FILENO, libc::F_GETFD) };
        let closed = r == -1 && std::io::Error::last_os_error().raw_os_error() == Some(libc::EBADF);
        CLOSED.store(closed, Ordering::Relaxed);
    }

    pub fn stdout_was_closed() -> bool {
        CLOSED.load(Ordering::Relaxed)
    }
}

#[cfg(not(unix))]
mod probe {
    /// Elsewhere a closed stdout is left to the final write.
    pub fn stdout_was_closed() -> bool {
        false
    }
}

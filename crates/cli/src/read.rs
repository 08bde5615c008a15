//! Reading an input file with a size cap: the file type is checked before the file is opened
//! (opening a FIFO blocks until someone writes), the size before it is read, and the read
//! itself stops one byte past the cap, so neither `/dev/zero`, a FIFO nor a 50 MB file costs
//! more than the cap in memory or a moment in time.

use std::io::Read;
use std::path::Path;

/// Largest file read, in bytes (2 MiB, the web tuner's import limit).
pub const MAX_FILE_BYTES: u64 = 2 * 1024 * 1024;

/// The text of the regular file at `path`, at most `cap` bytes; the error says why not.
pub fn read_capped(path: &Path, cap: u64) -> Result<String, String> {
    // Follows symbolic links: what counts is what would be opened.
    let meta = std::fs::metadata(path).map_err(|e| e.to_string())?;
    if !meta.is_file() {
        return Err(not_regular(&meta));
    }
    if meta.len() > cap {
        return Err(too_big(meta.len(), cap));
    }
    let file = std::fs::File::open(path).map_err(|e| e.to_string())?;
    // The path may have been swapped between the two looks: check what was opened.
    let opened = file.metadata().map_err(|e| e.to_string())?;
    if !opened.is_file() {
        return Err(not_regular(&opened));
    }
    // The file may also grow: read one byte past the cap at most.
    let mut bytes = Vec::with_capacity(opened.len().min(cap) as usize + 1);
    file.take(cap + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| e.to_string())?;
    if bytes.len() as u64 > cap {
        return Err(format!(
            "grew past the {cap}-byte limit ({}) while it was read",
            human(cap)
        ));
    }
    String::from_utf8(bytes).map_err(|e| format!("not UTF-8 text: {e}"))
}

fn too_big(len: u64, cap: u64) -> String {
    format!(
        "{len} bytes is larger than the {cap}-byte limit ({}): not read",
        human(cap)
    )
}

fn human(bytes: u64) -> String {
    if bytes.is_multiple_of(1024 * 1024) {
        format!("{} MiB", bytes / (1024 * 1024))
    } else {
        format!("{bytes} bytes")
    }
}

fn not_regular(meta: &std::fs::Metadata) -> String {
    format!(
        "not a regular file ({}): only files are read",
        kind(&meta.file_type())
    )
}

fn kind(ft: &std::fs::FileType) -> &'static str {
    if ft.is_dir() {
        return "a directory";
    }
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt;
        if ft.is_fifo() {
            return "a FIFO";
        }
        if ft.is_char_device() {
            return "a character device";
        }
        if ft.is_block_device() {
            return "a block device";
        }
        if ft.is_socket() {
            return "a socket";
        }
    }
    "not a file"
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn the_cap_counts_bytes_exactly() {
        let dir = std::env::temp_dir().join(format!("smclab-read-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let p = dir.join("ten.txt");
        std::fs::write(&p, "0123456789").unwrap();
        assert_eq!(read_capped(&p, 10).as_deref(), Ok("0123456789"));
        let e = read_capped(&p, 9).unwrap_err();
        assert!(
            e.contains("10 bytes is larger than the 9-byte limit"),
            "{e}"
        );
        let e = read_capped(&dir, 9).unwrap_err();
        assert!(e.contains("a directory"), "{e}");
        std::fs::write(&p, [0xff, 0xfe]).unwrap();
        assert!(read_capped(&p, 10).unwrap_err().contains("UTF-8"));
        std::fs::remove_dir_all(&dir).unwrap();
    }
}

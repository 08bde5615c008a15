//! The QR code of a share link, as a matrix of modules (no UI): the `qrcode` crate encodes, at
//! error-correction level M (15 % of the code may be unreadable: a projector's glare, a phone
//! at an angle), falling back to level L for links too long for M. Drawn by
//! `ui::qr_window::qr_widget`; [`QrMatrix::luma`] renders it to pixels (the tests decode those).

use qrcode::{EcLevel, QrCode};

/// Modules of white border on each side: the quiet zone the QR standard asks for.
pub const QUIET: usize = 4;

/// A QR code: `width × width` modules, row by row, `true` = dark.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct QrMatrix {
    width: usize,
    dark: Vec<bool>,
    /// The error-correction level used: 'M', or 'L' for a long link.
    pub level: char,
}

impl QrMatrix {
    /// The QR code of `text`, or why there is none (too long: the message gives the length).
    pub fn new(text: &str) -> Result<QrMatrix, String> {
        let (code, level) = QrCode::with_error_correction_level(text, EcLevel::M)
            .map(|c| (c, 'M'))
            .or_else(|_| QrCode::with_error_correction_level(text, EcLevel::L).map(|c| (c, 'L')))
            .map_err(|e| {
                format!(
                    "no QR code for this link: {e} ({} bytes; a QR code holds at most 2953)",
                    text.len()
                )
            })?;
        Ok(QrMatrix {
            width: code.width(),
            dark: code
                .to_colors()
                .into_iter()
                .map(|c| c == qrcode::Color::Dark)
                .collect(),
            level,
        })
    }

    /// Modules per side, without the quiet zone.
    pub fn width(&self) -> usize {
        self.width
    }

    /// Is the module at column `x`, row `y` dark? (false outside the code: the quiet zone.)
    pub fn dark(&self, x: usize, y: usize) -> bool {
        x < self.width && y < self.width && self.dark[y * self.width + x]
    }

    /// The runs of dark modules of row `y`: `(first column, length)`, so a painter draws one
    /// rectangle per run rather than per module.
    pub fn runs(&self, y: usize) -> Vec<(usize, usize)> {
        let mut out = Vec::new();
        let mut x = 0;
        while x < self.width {
            if self.dark(x, y) {
                let start = x;
                while x < self.width && self.dark(x, y) {
                    x += 1;
                }
                out.push((start, x - start));
            } else {
                x += 1;
            }
        }
        out
    }

    /// Greyscale pixels (0 black, 255 white), `scale` pixels per module, with the quiet zone:
    /// returns the side in pixels and the pixels row by row.
    pub fn luma(&self, scale: usize) -> (usize, Vec<u8>) {
        let side = (self.width + 2 * QUIET) * scale;
        let mut px = vec![255u8; side * side];
        for y in 0..side {
            for x in 0..side {
                let (mx, my) = (
                    (x / scale).wrapping_sub(QUIET),
                    (y / scale).wrapping_sub(QUIET),
                );
                if self.dark(mx, my) {
                    px[y * side + x] = 0;
                }
            }
        }
        (side, px)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_short_link_is_a_small_code_with_finder_patterns() {
        let m = QrMatrix::new("http://127.0.0.1:8080/#v=1&preset=paper").unwrap();
        assert_eq!(m.level, 'M');
        assert!(
            m.width() >= 21 && (m.width() - 21).is_multiple_of(4),
            "{}",
            m.width()
        );
        // The top-left finder pattern: a dark 7×7 ring, a light ring, a dark 3×3 centre.
        assert!((0..7).all(|i| m.dark(i, 0) && m.dark(0, i) && m.dark(6, i)));
        assert!(!m.dark(1, 1) && m.dark(3, 3) && !m.dark(7, 7));
        assert!(!m.dark(m.width(), 0), "outside the code is light");
        let runs: usize = (0..m.width())
            .map(|y| m.runs(y).iter().map(|r| r.1).sum::<usize>())
            .sum();
        let dark = (0..m.width())
            .flat_map(|y| (0..m.width()).map(move |x| (x, y)))
            .filter(|&(x, y)| m.dark(x, y))
            .count();
        assert_eq!(runs, dark, "the runs cover every dark module");
    }

    #[test]
    fn a_link_too_long_is_refused_with_its_length() {
        let e = QrMatrix::new(&"x".repeat(4000)).unwrap_err();
        assert!(
            e.contains("4000 bytes") && e.contains("at most 2953"),
            "{e}"
        );
    }
}

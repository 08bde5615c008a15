//! The order a sweep computes its cells in, coarse to fine, so that a map fills in
//! progressively: first the cell (0, 0), then every s-th cell of the grid in both directions for
//! s = the largest power of two below the grid's size, then every s/2-th not yet computed, …,
//! down to every cell. And the contiguous slices of that order a batch scheduler runs as
//! shards.

use super::error::{ErrorKind, SweepError};
use std::ops::Range;

/// A cell of the grid: the x and y value indices.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct GridCell {
    pub ix: usize,
    pub iy: usize,
}

/// Every cell of an nx × ny grid exactly once, coarse to fine: level by level (strides
/// s₀ = the largest power of two < max(nx, ny), then s₀/2, …, 1), each level's new cells row by
/// row. After the level of stride s, every cell whose indices are both multiples of s is done.
pub fn coarse_to_fine(nx: usize, ny: usize) -> Vec<GridCell> {
    let mut out = Vec::with_capacity(nx * ny);
    if nx == 0 || ny == 0 {
        return out;
    }
    let mut s = 1;
    while s * 2 < nx.max(ny) {
        s *= 2;
    }
    let top = s;
    loop {
        for iy in (0..ny).step_by(s) {
            for ix in (0..nx).step_by(s) {
                let done_coarser = s < top && ix.is_multiple_of(2 * s) && iy.is_multiple_of(2 * s);
                if !done_coarser {
                    out.push(GridCell { ix, iy });
                }
            }
        }
        if s == 1 {
            return out;
        }
        s /= 2;
    }
}

/// One shard of a job: the I-th of N contiguous slices (1-based).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Shard {
    pub index: usize,
    pub count: usize,
}

impl Shard {
    /// The whole job.
    pub const ALL: Shard = Shard { index: 1, count: 1 };

    /// Reads `I/N` (1 ≤ I ≤ N), e.g. `3/8`.
    pub fn parse(field: &str, text: &str) -> Result<Shard, SweepError> {
        let bad = || SweepError::new(field, ErrorKind::Shard(text.to_string()));
        let (i, n) = text.split_once('/').ok_or_else(bad)?;
        let num = |t: &str| {
            (!t.is_empty() && t.len() <= 9 && t.bytes().all(|b| b.is_ascii_digit()))
                .then(|| t.parse::<usize>().ok())
                .flatten()
        };
        match (num(i), num(n)) {
            (Some(index), Some(count)) if index >= 1 && index <= count => {
                Ok(Shard { index, count })
            }
            _ => Err(bad()),
        }
    }

    /// The positions of this shard in a list of `len` items: [⌊(I−1)·len/N⌋, ⌊I·len/N⌋).
    /// The N shards' ranges are disjoint and, in order, cover 0..len.
    pub fn range(self, len: usize) -> Range<usize> {
        let at = |k: usize| (k as u128 * len as u128 / self.count as u128) as usize;
        at(self.index - 1)..at(self.index)
    }
}

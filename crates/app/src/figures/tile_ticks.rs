//! Ticks of an axis of tiles (the gain map: tile i spans [i, i + 1], its label the swept value at
//! its centre): about six, evenly every `step` tiles from the first, and always the last tile's,
//! where the range the user typed ends. The last one takes the place of the even tick before it
//! where the two would be closer than half a step (so 8 tiles by 2 are 0, 2, 4, 7, not 0, 2, 4,
//! 6, 7). No two ticks are closer than the labels need; each mark's `step_size` is the distance
//! to its nearest neighbour, which egui_plot compares with the axis' label spacing.

use egui_plot::{GridInput, GridMark};

/// The most ticks an axis gets.
const MOST: usize = 6;

/// The spacer of an axis of `n` tiles drawn over `len` points, labels at least `min_gap` apart.
pub fn tile_spacer(n: usize, len: f32, min_gap: f32) -> impl Fn(GridInput) -> Vec<GridMark> {
    let per_tile = len / n.max(1) as f32;
    let fit = ((min_gap / per_tile.max(1e-3)).ceil() as usize).max(1);
    let tiles = tick_tiles(n, fit);
    move |_| marks(&tiles)
}

/// The tiles that get a tick: every `step` ≥ `fit` from 0, the last tile among them.
pub fn tick_tiles(n: usize, fit: usize) -> Vec<usize> {
    let Some(last) = n.checked_sub(1) else {
        return Vec::new();
    };
    let step = n.div_ceil(MOST).max(fit).max(1);
    let mut t: Vec<usize> = (0..=last).step_by(step).collect();
    let end = t.last().copied().unwrap_or(0);
    if end != last {
        // The last tile is `last - end` < step after the last even tick: beside it when that is
        // more than half a step (and room enough for a label), else in its place (then a step
        // and more after the one before).
        if 2 * (last - end) > step && last - end >= fit {
            t.push(last);
        } else if t.len() > 1 {
            t.pop();
            t.push(last);
        } else if last >= fit {
            t.push(last);
        }
    }
    t
}

fn marks(tiles: &[usize]) -> Vec<GridMark> {
    (0..tiles.len())
        .map(|i| {
            let before = i.checked_sub(1).map(|j| tiles[i] - tiles[j]);
            let after = tiles.get(i + 1).map(|t| t - tiles[i]);
            let gap = match (before, after) {
                (Some(b), Some(a)) => b.min(a),
                (Some(g), None) | (None, Some(g)) => g,
                (None, None) => 1,
            };
            GridMark {
                value: tiles[i] as f64 + 0.5,
                step_size: gap as f64,
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn spaced(n: usize, len: f32, gap: f32) -> Vec<GridMark> {
        tile_spacer(n, len, gap)(GridInput {
            bounds: (0.0, n as f64),
            base_step_size: 1.0,
        })
    }

    #[test]
    fn the_first_and_the_last_tile_are_labelled_and_the_rest_evenly() {
        assert_eq!(tick_tiles(8, 2), vec![0, 2, 4, 7]);
        assert_eq!(tick_tiles(8, 1), vec![0, 2, 4, 7]);
        assert_eq!(tick_tiles(32, 1), vec![0, 6, 12, 18, 24, 31]);
        assert_eq!(tick_tiles(64, 7), vec![0, 11, 22, 33, 44, 55, 63]);
        assert_eq!(tick_tiles(64, 10), vec![0, 11, 22, 33, 44, 63]);
        assert_eq!(tick_tiles(6, 1), vec![0, 1, 2, 3, 4, 5]);
        assert_eq!(tick_tiles(2, 1), vec![0, 1]);
        assert_eq!(tick_tiles(1, 1), vec![0]);
        assert_eq!(tick_tiles(0, 1), Vec::<usize>::new());
        // No room for two labels: the first alone.
        assert_eq!(tick_tiles(3, 5), vec![0]);
        assert_eq!(tick_tiles(8, 7), vec![0, 7]);
    }

    #[test]
    fn labelled_ticks_are_never_closer_than_their_labels_need() {
        for n in 1..=256 {
            for len in [100.0f32, 150.0, 210.0, 520.0, 900.0] {
                for gap in [30.0f32, 50.0] {
                    let m = spaced(n, len, gap);
                    assert!(!m.is_empty() && m.len() <= MOST + 1, "{n} {len}: {m:?}");
                    assert_eq!(m[0].value, 0.5);
                    let px = len / n as f32;
                    for w in m.windows(2) {
                        let d = (w[1].value - w[0].value) as f32 * px;
                        assert!(d >= gap * 0.999, "{n} tiles over {len}: {d} apart");
                    }
                    for g in &m {
                        assert!(g.value > 0.0 && g.value < n as f64);
                        // egui_plot draws a label where step_size spans its label spacing.
                        assert!(m.len() == 1 || g.step_size as f32 * px >= gap * 0.999);
                    }
                    // The last tile is labelled whenever two labels fit.
                    if px * (n - 1) as f32 >= gap {
                        assert_eq!(m.last().map(|g| g.value), Some(n as f64 - 0.5), "{n} {len}");
                    }
                }
            }
        }
    }
}

//! The Pareto front of points to minimise in both coordinates (tracking error, chattering): a
//! point is on it when no other point is at least as good in both and better in one.

/// The indices of the points on the front, by increasing x. Points with a coordinate that is
/// not finite are never on it. O(n log n): sorted by x (then y), a point is on the front when
/// its y is below every y before it.
pub fn front(points: &[[f64; 2]]) -> Vec<usize> {
    let mut idx: Vec<usize> = (0..points.len())
        .filter(|&i| points[i].iter().all(|v| v.is_finite()))
        .collect();
    idx.sort_by(|&a, &b| {
        points[a][0]
            .total_cmp(&points[b][0])
            .then(points[a][1].total_cmp(&points[b][1]))
    });
    let mut out = Vec::new();
    let mut best_y = f64::INFINITY;
    for i in idx {
        if points[i][1] < best_y {
            best_y = points[i][1];
            out.push(i);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The definition, checked pair by pair (O(n²)).
    fn dominated(p: &[[f64; 2]], i: usize) -> bool {
        p.iter().enumerate().any(|(j, q)| {
            j != i && q[0] <= p[i][0] && q[1] <= p[i][1] && (q[0] < p[i][0] || q[1] < p[i][1])
        })
    }

    #[test]
    fn the_front_is_the_points_nothing_dominates() {
        let p = [
            [1.0, 5.0],
            [2.0, 3.0],
            [3.0, 4.0],
            [4.0, 1.0],
            [2.5, 3.0],
            [f64::NAN, 0.0],
        ];
        assert_eq!(front(&p), [0, 1, 3]);
        // Pseudo-random clouds against the definition (duplicates: one of them is kept).
        let mut x = 12345u64;
        for _ in 0..20 {
            let pts: Vec<[f64; 2]> = (0..60)
                .map(|_| {
                    x = x
                        .wrapping_mul(6364136223846793005)
                        .wrapping_add(1442695040888963407);
                    [((x >> 40) % 50) as f64, ((x >> 20) % 50) as f64]
                })
                .collect();
            let f = front(&pts);
            for i in 0..pts.len() {
                let on = f.contains(&i);
                let dup_kept = f.iter().any(|&k| k != i && pts[k] == pts[i]);
                assert_eq!(
                    on || dup_kept,
                    !dominated(&pts, i),
                    "point {i}: {:?}",
                    pts[i]
                );
            }
        }
    }
}

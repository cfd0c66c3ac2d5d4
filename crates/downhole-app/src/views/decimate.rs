//! Min/max decimation of a trace for plotting, so a long trace draws as fast as a short one
//! and no peak is lost.

/// Min/max decimation for plotting: the points `(t, v)` (in time order) between `t0` and
/// `t1` are bucketed into `columns` equal time columns, and each column keeps its minimum
/// and its maximum, in the order they occurred. Long traces then draw as fast as short ones
/// and no peak is lost.
pub fn decimate(
    points: impl Iterator<Item = (f64, f64)>,
    t0: f64,
    t1: f64,
    columns: usize,
) -> Vec<[f64; 2]> {
    let columns = columns.max(1);
    let width = (t1 - t0).max(1e-12);
    let mut out = Vec::with_capacity(2 * columns + 2);
    // (column, (t, min), (t, max)) of the column being filled.
    type Column = (usize, (f64, f64), (f64, f64));
    let mut cur: Option<Column> = None;
    let flush = |out: &mut Vec<[f64; 2]>, lo: (f64, f64), hi: (f64, f64)| {
        if lo == hi {
            out.push([lo.0, lo.1]);
        } else if lo.0 <= hi.0 {
            out.push([lo.0, lo.1]);
            out.push([hi.0, hi.1]);
        } else {
            out.push([hi.0, hi.1]);
            out.push([lo.0, lo.1]);
        }
    };
    for (t, v) in points {
        if t < t0 || t > t1 || !v.is_finite() {
            continue;
        }
        let col = (((t - t0) / width) * columns as f64) as usize;
        match &mut cur {
            Some((c, lo, hi)) if *c == col => {
                if v < lo.1 {
                    *lo = (t, v);
                }
                if v > hi.1 {
                    *hi = (t, v);
                }
            }
            _ => {
                if let Some((_, lo, hi)) = cur.take() {
                    flush(&mut out, lo, hi);
                }
                cur = Some((col, (t, v), (t, v)));
            }
        }
    }
    if let Some((_, lo, hi)) = cur {
        flush(&mut out, lo, hi);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn decimation_keeps_extremes_and_bounds_size() {
        let pts: Vec<(f64, f64)> =
            (0..100_000).map(|i| (i as f64 * 1e-4, (i as f64 * 0.01).sin())).collect();
        let d = decimate(pts.iter().copied(), 0.0, 10.0, 500);
        assert!(d.len() <= 1000, "{}", d.len());
        let max = d.iter().map(|p| p[1]).fold(f64::MIN, f64::max);
        let min = d.iter().map(|p| p[1]).fold(f64::MAX, f64::min);
        assert!(max > 0.9999 && min < -0.9999);
        assert!(d.windows(2).all(|w| w[0][0] <= w[1][0]), "time order kept");
        let few = decimate([(1.0, 2.0), (2.0, f64::NAN), (20.0, 1.0)].into_iter(), 0.0, 10.0, 5);
        assert_eq!(few, vec![[1.0, 2.0]]);
    }
}

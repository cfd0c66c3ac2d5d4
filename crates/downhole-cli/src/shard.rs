//! `--shard K/N`: one share of a sweep's cells, for batch engines (Slurm job arrays, GNU
//! parallel, ...).
//!
//! The cells, in the sweep's row order (`--y` outer, `--x` inner), are cut into `N`
//! contiguous blocks of nearly equal size: shard `K` (1-based) computes cells
//! `floor((K−1)·M/N) .. floor(K·M/N)` of the `M` cells (end exclusive). Every shard writes the
//! same header as the unsharded sweep, so the header of any shard followed by the data rows
//! of shards `1..N` in order is byte for byte the unsharded CSV:
//!
//! ```sh
//! { head -n 1 map.1.csv; for k in $(seq N); do tail -n +2 map.$k.csv; done; } > map.csv
//! ```
//!
//! A shard may be empty (header only) when `N` exceeds the number of cells.

use crate::error::{CliError, CliResult};
use crate::grid::MAX_CELLS;
use std::ops::Range;

/// One share of a sweep: shard `k` of `n` (1 ≤ k ≤ n).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shard {
    /// This shard's number, 1-based.
    pub k: usize,
    /// The number of shards.
    pub n: usize,
}

impl Shard {
    /// The indices (in row order) of this shard's cells among `total` cells.
    pub fn range(self, total: usize) -> Range<usize> {
        // total ≤ MAX_CELLS and n ≤ MAX_CELLS: the products fit in u64.
        let at = |i: usize| ((i as u64 * total as u64) / self.n as u64) as usize;
        at(self.k - 1)..at(self.k)
    }
}

/// Parse the value of `--shard`: `K/N` with `1 ≤ K ≤ N ≤` [`MAX_CELLS`].
pub fn parse_shard(text: &str) -> CliResult<Shard> {
    let form = format!("expected K/N with 1 <= K <= N <= {MAX_CELLS}, e.g. --shard 2/8");
    let bad = |why: String| CliError::Input(format!("--shard '{text}': {why} ({form})"));
    let Some((k, n)) = text.split_once('/') else {
        return Err(bad("missing '/'".into()));
    };
    let number = |what: &str, t: &str| -> CliResult<usize> {
        let t = t.trim();
        if t.is_empty() || !t.bytes().all(|b| b.is_ascii_digit()) {
            return Err(bad(format!("{what} '{t}' is not a whole number")));
        }
        t.parse::<usize>().map_err(|_| bad(format!("{what} = {t} is too large")))
    };
    let (k, n) = (number("K", k)?, number("N", n)?);
    if n == 0 || n > MAX_CELLS {
        return Err(bad(format!("N = {n} is outside the allowed range 1 to {MAX_CELLS}")));
    }
    if k == 0 || k > n {
        return Err(bad(format!("K = {k} is outside the allowed range 1 to N = {n}")));
    }
    Ok(Shard { k, n })
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    #[test]
    fn parses_valid_shards() {
        assert_eq!(parse_shard("1/1").unwrap(), Shard { k: 1, n: 1 });
        assert_eq!(parse_shard("3/8").unwrap(), Shard { k: 3, n: 8 });
        assert_eq!(parse_shard("8/8").unwrap(), Shard { k: 8, n: 8 });
    }

    #[test]
    fn rejects_bad_shards() {
        for bad in [
            "",
            "3",
            "0/3",
            "4/3",
            "1/0",
            "0/0",
            "a/3",
            "1/b",
            "-1/3",
            "1/-3",
            "1.5/3",
            "1/3/5",
            "/3",
            "1/",
            "99999999999999999999999/3",
            "1/2000000",
        ] {
            let e = parse_shard(bad).unwrap_err();
            assert_eq!(e.exit_code(), 2);
            let text = e.to_string();
            assert!(!text.contains('\n'), "{bad}: {text}");
            assert!(text.contains(&format!("'{bad}'")), "{bad}: {text}");
            assert!(text.contains("K/N"), "{bad}: {text}");
        }
    }

    #[test]
    fn small_cases() {
        let ranges: Vec<_> = (1..=3).map(|k| Shard { k, n: 3 }.range(7)).collect();
        assert_eq!(ranges, [0..2, 2..4, 4..7]);
        let ranges: Vec<_> = (1..=4).map(|k| Shard { k, n: 4 }.range(2)).collect();
        assert_eq!(ranges, [0..0, 0..1, 1..1, 1..2]);
    }

    proptest! {
        #[test]
        fn shards_tile_the_cells(total in 0usize..5000, n in 1usize..100) {
            let mut next = 0;
            for k in 1..=n {
                let r = Shard { k, n }.range(total);
                prop_assert_eq!(r.start, next);
                prop_assert!(r.end >= r.start);
                // Nearly equal sizes: they differ by at most one.
                prop_assert!(r.len() <= total / n + 1);
                next = r.end;
            }
            prop_assert_eq!(next, total);
        }
    }
}

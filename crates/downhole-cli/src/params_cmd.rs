//! `downhole params`: the parameter table (name, default, unit, range, meaning), as aligned
//! text, Markdown or JSON, then the well's keys, which derive `k_tors` and `j_bha`.

use crate::cli::{ParamsArgs, ParamsFormat};
use crate::error::{CliError, CliResult};
use downhole_model::{PARAM_SPECS, ParamSpec, WELL_SPECS};
use serde::Serialize;

/// A number as the table shows it: plain for ordinary magnitudes, scientific otherwise
/// (`2.1e11`, `1e-4`).
pub fn fmt_num(v: f64) -> String {
    let a = v.abs();
    if v != 0.0 && !(1e-3..1e5).contains(&a) { format!("{v:e}") } else { format!("{v}") }
}

/// One row of the table: a parameter, or a key of the well (also the JSON of one entry).
#[derive(Serialize)]
struct Row {
    name: &'static str,
    default: f64,
    unit: &'static str,
    min: f64,
    max: f64,
    meaning: String,
    group: &'static str,
}

/// What a well key's meaning adds: what it is for.
const WELL_NOTE: &str = "; a well key: with the others it derives k_tors and j_bha";

/// The row of `s`, its meaning followed by `note`.
fn row<T>(s: &ParamSpec<T>, note: &str) -> Row {
    Row {
        name: s.name,
        default: s.default,
        unit: s.unit,
        min: s.min,
        max: s.max,
        meaning: format!("{}{note}", s.meaning),
        group: s.group.title(),
    }
}

/// Every row: the parameters, then the well's keys.
fn rows() -> Vec<Row> {
    let params = PARAM_SPECS.iter().map(|s| row(s, ""));
    params.chain(WELL_SPECS.iter().map(|s| row(s, WELL_NOTE))).collect()
}

/// The columns of one table row.
fn cells(s: &Row) -> [String; 5] {
    [
        s.name.to_owned(),
        fmt_num(s.default),
        s.unit.to_owned(),
        format!("{} to {}", fmt_num(s.min), fmt_num(s.max)),
        s.meaning.clone(),
    ]
}

const HEADINGS: [&str; 5] = ["name", "default", "unit", "range", "meaning"];

/// The aligned plain-text table.
pub fn table() -> String {
    let rows: Vec<[String; 5]> = rows().iter().map(cells).collect();
    let mut widths = HEADINGS.map(str::len);
    for r in &rows {
        for (w, c) in widths.iter_mut().zip(r) {
            *w = (*w).max(c.chars().count());
        }
    }
    let line = |cols: &[String]| {
        let mut s = String::new();
        for (i, (c, w)) in cols.iter().zip(widths).enumerate() {
            if i + 1 == cols.len() {
                s.push_str(c);
            } else {
                s.push_str(&format!("{c:<w$}  "));
            }
        }
        s.trim_end().to_owned()
    };
    let mut out = line(&HEADINGS.map(str::to_owned));
    out.push('\n');
    out.push_str(&line(&widths.map(|w| "-".repeat(w))));
    out.push('\n');
    for r in &rows {
        out.push_str(&line(r));
        out.push('\n');
    }
    out
}

/// The Markdown table.
pub fn markdown() -> String {
    let mut out =
        String::from("| name | default | unit | range | meaning |\n|---|---|---|---|---|\n");
    for s in &rows() {
        let [n, d, u, r, m] = cells(s);
        out.push_str(&format!("| `{n}` | {d} | {u} | {r} | {m} |\n"));
    }
    out
}

/// The JSON array.
pub fn json() -> CliResult<String> {
    serde_json::to_string_pretty(&rows())
        .map_err(|e| CliError::Io(format!("cannot format the table: {e}")))
}

/// Execute `downhole params`.
pub fn execute(args: &ParamsArgs) -> CliResult<()> {
    let text = match args.format {
        ParamsFormat::Table => table(),
        ParamsFormat::Markdown => markdown(),
        ParamsFormat::Json => json()? + "\n",
    };
    print!("{text}");
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers() {
        assert_eq!(fmt_num(210e9), "2.1e11");
        assert_eq!(fmt_num(1e-4), "1e-4");
        assert_eq!(fmt_num(0.0), "0");
        assert_eq!(fmt_num(0.2159), "0.2159");
        assert_eq!(fmt_num(7850.0), "7850");
    }
}

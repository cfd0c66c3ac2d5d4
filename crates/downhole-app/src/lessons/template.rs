//! A lesson's texts with the measured numbers in: `{name}`, `{name:.N}` (N decimals),
//! `{name:%}` (a share in percent, no decimals).

use crate::lessons::vars::{Value, Vars};

/// One placeholder: the name and how to show it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Format {
    Plain,
    Decimals(usize),
    Percent,
}

/// Split `{...}` into (name, format), or say what is wrong.
fn placeholder(inner: &str) -> Result<(&str, Format), String> {
    let (name, spec) = inner.split_once(':').unwrap_or((inner, ""));
    let format = match spec {
        "" => Format::Plain,
        "%" => Format::Percent,
        s => match s.strip_prefix('.').and_then(|d| d.parse().ok()) {
            Some(d) if d <= 6 => Format::Decimals(d),
            _ => return Err(format!("'{{{inner}}}': the format is .N (0 to 6) or %")),
        },
    };
    Ok((name.trim(), format))
}

/// Check every placeholder of `text` against the names of `known`.
pub fn check(text: &str, known: &Vars) -> Result<(), String> {
    fill_with(text, known).map(|_| ())
}

/// `text` with its placeholders filled from `vars` (an unknown name is left as written).
pub fn fill(text: &str, vars: &Vars) -> String {
    fill_with(text, vars).unwrap_or_else(|_| text.to_owned())
}

fn fill_with(text: &str, vars: &Vars) -> Result<String, String> {
    let mut out = String::with_capacity(text.len() + 16);
    let mut rest = text;
    while let Some(open) = rest.find('{') {
        out.push_str(&rest[..open]);
        let after = &rest[open + 1..];
        let close = after.find('}').ok_or_else(|| format!("an unclosed '{{' in '{text}'"))?;
        let (name, format) = placeholder(&after[..close])?;
        let value = vars.get(name).ok_or_else(|| format!("unknown name '{name}' in '{text}'"))?;
        match (value, format) {
            (Value::Text(s), _) => out.push_str(s),
            (Value::Num(x), Format::Plain) => out.push_str(&format!("{x}")),
            (Value::Num(x), Format::Decimals(d)) => out.push_str(&format!("{x:.d$}")),
            (Value::Num(x), Format::Percent) => out.push_str(&format!("{:.0} %", 100.0 * x)),
        }
        rest = &after[close + 1..];
    }
    out.push_str(rest);
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn placeholders_quote_the_numbers() {
        let v = Vars::example();
        assert_eq!(fill("{wob_kn:.0} kN at {rpm} rpm", &v), "100 kN at 60 rpm");
        assert_eq!(fill("{clearance_mm:.1} mm", &v), "25.4 mm");
        assert_eq!(fill("{bit_stick_fraction:%}", &v), "0 %");
        assert_eq!(fill("state: {lateral_state}", &v), "state: at rest");
        assert!(check("{nope}", &v).unwrap_err().contains("'nope'"));
        assert!(check("{rpm:x}", &v).unwrap_err().contains(".N"));
        assert!(check("{rpm", &v).unwrap_err().contains("unclosed"));
        assert!(check("no placeholders", &v).is_ok());
    }
}

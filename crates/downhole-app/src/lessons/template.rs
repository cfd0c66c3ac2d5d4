//! A lesson's texts with the measured numbers in: `{name}`, `{name:.N}` (N decimals),
//! `{name:%}` (a share in percent, no decimals), `{name:u}` (a length, force or torque in the
//! display units, with its unit), `{name:side}` (a wall angle β in degrees, as the picture
//! shows it looking downhole: "4° right of the low side"), and `{80 kN}` (a quantity written in the text, shown in the
//! display units: "80 kN" or "18 klbf"). A text never writes a unit of length, force or
//! torque after a number itself: the field-units trainee would read SI.

use crate::lessons::vars::{Value, Vars};
use crate::units::Quantity;

/// One placeholder: the name and how to show it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Format {
    Plain,
    Decimals(usize),
    Percent,
    /// In the display units, with the unit.
    Unit,
    /// A wall angle from the low side (°), in words, looking downhole.
    Side,
}

/// A `{NUMBER UNIT}` placeholder: the quantity and its value in the model unit.
fn literal(inner: &str) -> Option<Result<(Quantity, f64), String>> {
    let (number, unit) = inner.trim().split_once(' ')?;
    let value: f64 = number.parse().ok()?;
    Some(
        Quantity::of_unit(unit.trim()).map(|(q, to_model)| (q, value * to_model)).ok_or_else(
            || format!("'{{{inner}}}': '{unit}' is not a unit of length, force or torque"),
        ),
    )
}

/// Split `{...}` into (name, format), or say what is wrong.
fn placeholder(inner: &str) -> Result<(&str, Format), String> {
    let (name, spec) = inner.split_once(':').unwrap_or((inner, ""));
    let format = match spec {
        "" => Format::Plain,
        "%" => Format::Percent,
        "u" => Format::Unit,
        "side" => Format::Side,
        s => match s.strip_prefix('.').and_then(|d| d.parse().ok()) {
            Some(d) if d <= 6 => Format::Decimals(d),
            _ => return Err(format!("'{{{inner}}}': the format is .N (0 to 6), %, u or side")),
        },
    };
    Ok((name.trim(), format))
}

/// Check every placeholder of `text` against the names of `known`, and that no number in
/// it is written with a unit of length, force or torque (which would not follow the display
/// units: write `{80 kN}` or `{name:u}`).
pub fn check(text: &str, known: &Vars) -> Result<(), String> {
    fill_with(text, known)?;
    if let Some(written) = hard_coded_quantity(text) {
        return Err(format!(
            "'{written}' in '{text}' does not follow the display units: write {{{written}}} or \
             quote a name with {{name:u}}"
        ));
    }
    Ok(())
}

/// The first "NUMBER UNIT" outside placeholders whose unit is a length, force or torque.
fn hard_coded_quantity(text: &str) -> Option<String> {
    let mut outside = String::with_capacity(text.len());
    let mut depth = 0usize;
    for ch in text.chars() {
        match ch {
            '{' => depth += 1,
            '}' => {
                depth = depth.saturating_sub(1);
                outside.push(' ');
            }
            _ if depth == 0 => outside.push(ch),
            _ => {}
        }
    }
    let words: Vec<&str> = outside.split_whitespace().collect();
    words.windows(2).find_map(|w| {
        let number = w[0].trim_start_matches(['(', '±', '~']);
        let unit = w[1].trim_end_matches([',', '.', ';', ':', ')', '!', '?']);
        (number.parse::<f64>().is_ok() && Quantity::of_unit(unit).is_some())
            .then(|| format!("{number} {unit}"))
    })
}

/// `text` with its `{NUMBER UNIT}` quantities shown in `units`: for texts that quote no
/// measured name (the quiz's story and the steps of its procedures).
pub fn quantities(text: &str, units: crate::units::Units) -> String {
    fill(text, &Vars::default().with_units(units))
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
        let inner = &after[..close];
        if let Some(q) = literal(inner) {
            let (quantity, value) = q?;
            out.push_str(&vars.units().text(quantity, value));
            rest = &after[close + 1..];
            continue;
        }
        let (name, format) = placeholder(inner)?;
        let value = vars.get(name).ok_or_else(|| format!("unknown name '{name}' in '{text}'"))?;
        match (value, format) {
            (Value::Text(s), _) => out.push_str(s),
            (Value::Num(x), Format::Unit) => {
                let (quantity, to_model) = Vars::quantity(name).ok_or_else(|| {
                    format!("'{{{inner}}}': '{name}' is not a length, force or torque")
                })?;
                out.push_str(&vars.units().text(quantity, x * to_model));
            }
            (Value::Num(x), Format::Plain) => out.push_str(&format!("{x}")),
            (Value::Num(x), Format::Decimals(d)) => out.push_str(&format!("{x:.d$}")),
            (Value::Num(x), Format::Percent) => out.push_str(&format!("{:.0} %", 100.0 * x)),
            (Value::Num(x), Format::Side) => {
                out.push_str(&crate::views::downhole_view::from_low_side(x));
            }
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
        // β < 0 is drawn on the right, looking downhole.
        let fan = |deg: f64| {
            let mut v = Vars::example();
            v.set_num("fan_center_deg", deg);
            fill("centred {fan_center_deg:side}", &v)
        };
        assert_eq!(fan(-4.2), "centred 4° right of the low side");
        assert_eq!(fan(12.0), "centred 12° left of the low side");
        assert_eq!(fan(0.1), "centred at the low side");
        assert!(check("{nope}", &v).unwrap_err().contains("'nope'"));
        assert!(check("{rpm:x}", &v).unwrap_err().contains(".N"));
        assert!(check("{rpm", &v).unwrap_err().contains("unclosed"));
        assert!(check("no placeholders", &v).is_ok());
    }

    /// A quantity placeholder follows the display units; a number of another kind refuses it.
    #[test]
    fn quantities_follow_the_display_units() {
        let si = Vars::example();
        let field = Vars::example().with_units(crate::units::Units::Field);
        assert_eq!(fill("{clearance_mm:u}", &si), "25.4 mm");
        assert_eq!(fill("{clearance_mm:u}", &field), "1.00 in");
        assert_eq!(fill("{wob_kn:u}", &si), "100 kN");
        assert_eq!(fill("{wob_kn:u}", &field), "22 klbf");
        assert_eq!(fill("{span:u}", &field), "39 ft");
        assert_eq!(fill("at least {80 kN}", &field), "at least 18 klbf");
        assert_eq!(fill("at least {80 kN}", &si), "at least 80 kN");
        assert!(check("{rpm:u}", &si).unwrap_err().contains("not a length"));
        assert!(check("{80 furlongs}", &si).unwrap_err().contains("'furlongs'"));
        // A unit written by hand would not follow the display units.
        for bad in ["keep 80 kN on the bit", "a sag of (12.5 mm)", "at 850 N·m."] {
            assert!(check(bad, &si).unwrap_err().contains("display units"), "{bad}");
        }
        assert!(check("at 60 rpm, 30°, 5 s and {80 kN}", &si).is_ok());
    }
}

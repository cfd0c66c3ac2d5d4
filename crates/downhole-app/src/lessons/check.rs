//! A lesson's live check: conditions `name op value` on the [`Vars`] of the moment, all of
//! which must hold for a while.

use crate::lessons::vars::{Value, Vars};

/// A comparison.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Op {
    /// `<`
    Lt,
    /// `<=`
    Le,
    /// `>`
    Gt,
    /// `>=`
    Ge,
    /// `==`
    Eq,
    /// `!=`
    Ne,
}

/// The right-hand side of a condition.
#[derive(Clone, Debug, PartialEq)]
pub enum Rhs {
    /// A number.
    Num(f64),
    /// A state's name.
    Text(String),
}

/// One condition, `name op value`.
#[derive(Clone, Debug, PartialEq)]
pub struct Condition {
    /// The variable's name ([`Vars`]).
    pub name: String,
    /// The comparison.
    pub op: Op,
    /// What it is compared with.
    pub rhs: Rhs,
}

impl Condition {
    /// Read `text`, e.g. `wob_kn >= 80` or `lateral_state == forward whirl`, checking the
    /// name against `known` (a number must go with a numeric name, a state's name with a
    /// state). The error says what is wrong.
    pub fn parse(text: &str, known: &Vars) -> Result<Self, String> {
        let ops = [
            ("<=", Op::Le),
            (">=", Op::Ge),
            ("==", Op::Eq),
            ("!=", Op::Ne),
            ("<", Op::Lt),
            (">", Op::Gt),
        ];
        let (at, sym, op) = ops
            .iter()
            .filter_map(|&(sym, op)| text.find(sym).map(|at| (at, sym, op)))
            .min_by_key(|(at, _, _)| *at)
            .ok_or_else(|| {
                format!("condition '{text}' has no comparison (<, <=, >, >=, ==, !=)")
            })?;
        let name = text[..at].trim().to_owned();
        let value = text[at + sym.len()..].trim();
        let rhs = match known.get(&name) {
            None => return Err(format!("condition '{text}': unknown name '{name}'")),
            Some(Value::Num(_)) => Rhs::Num(
                value
                    .parse()
                    .map_err(|_| format!("condition '{text}': '{value}' is not a number"))?,
            ),
            Some(Value::Text(_)) => {
                if !matches!(op, Op::Eq | Op::Ne) {
                    return Err(format!("condition '{text}': a state compares with == or !="));
                }
                let states = state_names(&name);
                if !states.contains(&value) {
                    return Err(format!(
                        "condition '{text}': '{value}' is not a state (one of {})",
                        states.join(", ")
                    ));
                }
                Rhs::Text(value.to_owned())
            }
        };
        Ok(Self { name, op, rhs })
    }

    /// Whether it holds for `vars` (false when a number is not finite).
    pub fn holds(&self, vars: &Vars) -> bool {
        match (vars.get(&self.name), &self.rhs) {
            (Some(Value::Num(x)), Rhs::Num(v)) => {
                x.is_finite()
                    && match self.op {
                        Op::Lt => x < *v,
                        Op::Le => x <= *v,
                        Op::Gt => x > *v,
                        Op::Ge => x >= *v,
                        Op::Eq => x == *v,
                        Op::Ne => x != *v,
                    }
            }
            (Some(Value::Text(s)), Rhs::Text(t)) => match self.op {
                Op::Eq => s == t,
                _ => s != t,
            },
            _ => false,
        }
    }
}

fn state_names(name: &str) -> Vec<&'static str> {
    if name == "lateral_state" {
        downhole_model::LateralState::ALL.iter().map(|s| s.as_str()).collect()
    } else {
        downhole_model::TorsionalState::ALL.iter().map(|s| s.as_str()).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn conditions_read_and_hold_as_written() {
        let v = Vars::example();
        let c = Condition::parse("wob_kn >= 100", &v).expect("valid");
        assert_eq!((c.name.as_str(), c.op, &c.rhs), ("wob_kn", Op::Ge, &Rhs::Num(100.0)));
        assert!(c.holds(&v), "default WOB is 100 kN");
        assert!(!Condition::parse("wob_kn > 100", &v).expect("valid").holds(&v));
        assert!(Condition::parse("rpm<=60", &v).expect("valid").holds(&v));
        let s = Condition::parse("lateral_state == at rest", &v).expect("valid");
        assert!(s.holds(&v), "a default window is at rest");
        assert!(!Condition::parse("lateral_state != at rest", &v).expect("valid").holds(&v));
        // NaN (no critical speed) never meets a condition.
        assert!(!Condition::parse("critical_rpm >= 0", &v).expect("valid").holds(&v));
        for (bad, why) in [
            ("wob >= 1", "unknown name 'wob'"),
            ("wob_kn 80", "no comparison"),
            ("wob_kn >= lots", "not a number"),
            ("lateral_state >= 1", "== or !="),
            ("lateral_state == creeping", "not a state"),
        ] {
            let e = Condition::parse(bad, &v).unwrap_err();
            assert!(e.contains(why), "{bad}: {e}");
        }
    }
}

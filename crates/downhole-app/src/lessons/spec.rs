//! The lessons as written in `assets/lessons.toml`, read and checked once.

use std::collections::BTreeMap;
use std::sync::OnceLock;

use serde::Deserialize;

use crate::lessons::check::Condition;
use crate::lessons::template;
use crate::lessons::vars::Vars;

/// The lessons file, compiled in.
pub const LESSONS_TOML: &str = include_str!("../../../../assets/lessons.toml");

/// Where a lesson starts.
#[derive(Clone, Debug, Default, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct LessonStart {
    /// A preset's id (defaults when absent).
    #[serde(default)]
    pub preset: Option<String>,
    /// `rest` (default) or `steady`.
    #[serde(default)]
    pub from: Option<String>,
    /// Parameters set after the preset, by public name.
    #[serde(default)]
    pub set: BTreeMap<String, f64>,
}

/// The question asked before the learner acts.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Prediction {
    /// The question.
    pub question: String,
    /// The choices.
    pub choices: Vec<String>,
    /// The index of the answer the model bears out.
    pub expected: usize,
    /// What the lesson says after any answer.
    pub reply: String,
}

/// One instruction and its live check.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Step {
    /// The instruction (may quote numbers).
    #[serde(rename = "do")]
    pub instruction: String,
    /// Conditions, all of which must hold.
    pub when: Vec<String>,
    /// How long they must hold together (simulated seconds).
    pub hold_s: f64,
    /// The explanation, filled with the numbers measured when the check is met.
    pub then: String,
    /// The conditions, read (filled when the lesson is compiled after loading).
    #[serde(skip)]
    pub conditions: Vec<Condition>,
}

/// One lesson.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Lesson {
    /// Short name (`?lesson=ID`).
    pub id: String,
    /// Title in the menu.
    pub title: String,
    /// The goal, one sentence.
    pub goal: String,
    /// Where it starts.
    pub start: LessonStart,
    /// The prediction question.
    pub prediction: Prediction,
    /// The instructions, in order.
    #[serde(rename = "step")]
    pub steps: Vec<Step>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct LessonFile {
    lesson: Vec<Lesson>,
}

impl Lesson {
    /// Read the conditions and check every name, text and reference; the error names the
    /// lesson.
    fn compile(&mut self, known: &Vars) -> Result<(), String> {
        let id = self.id.clone();
        let err = |e: String| format!("lesson '{id}': {e}");
        if let Some(p) = &self.start.preset
            && downhole_model::preset(p).is_none()
        {
            return Err(err(format!("unknown preset '{p}'")));
        }
        if let Some(f) = &self.start.from
            && downhole_model::Start::from_name(f).is_none()
        {
            return Err(err(format!("start from '{f}' is not rest or steady")));
        }
        crate::lessons::run::start_case(self)?;
        let pr = &self.prediction;
        for text in [&self.goal, &pr.question, &pr.reply].into_iter().chain(&pr.choices) {
            template::check(text, known).map_err(err)?;
        }
        if pr.choices.len() < 2 || pr.expected >= pr.choices.len() {
            return Err(err("the prediction needs two choices or more and an expected one".into()));
        }
        if self.steps.is_empty() {
            return Err(err("a lesson needs a step".into()));
        }
        for s in &mut self.steps {
            if !(s.hold_s.is_finite() && s.hold_s >= 0.0) {
                return Err(err(format!("hold_s = {} is not a time", s.hold_s)));
            }
            s.conditions = s
                .when
                .iter()
                .map(|c| Condition::parse(c, known))
                .collect::<Result<_, _>>()
                .map_err(err)?;
            if s.conditions.is_empty() {
                return Err(err("a step needs a condition".into()));
            }
            template::check(&s.instruction, known).map_err(err)?;
            template::check(&s.then, known).map_err(err)?;
        }
        Ok(())
    }
}

/// Read and check a lessons file.
pub fn parse(text: &str) -> Result<Vec<Lesson>, String> {
    let mut file: LessonFile = toml::from_str(text).map_err(|e| format!("lessons: {e}"))?;
    let known = Vars::example();
    for l in &mut file.lesson {
        l.compile(&known)?;
    }
    for (i, l) in file.lesson.iter().enumerate() {
        if file.lesson[..i].iter().any(|m| m.id == l.id) {
            return Err(format!("lesson id '{}' appears twice", l.id));
        }
    }
    Ok(file.lesson)
}

/// Every built-in lesson (an error in the file leaves none, and the app says so).
pub fn all() -> &'static [Lesson] {
    static LESSONS: OnceLock<Vec<Lesson>> = OnceLock::new();
    LESSONS.get_or_init(|| match parse(LESSONS_TOML) {
        Ok(l) => l,
        Err(e) => {
            log::error!("{e}");
            Vec::new()
        }
    })
}

/// The built-in lesson called `id`.
pub fn find(id: &str) -> Option<&'static Lesson> {
    all().iter().find(|l| l.id == id)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_built_in_lessons_read_and_check() {
        let lessons = parse(LESSONS_TOML).unwrap_or_else(|e| panic!("{e}"));
        assert!((6..=8).contains(&lessons.len()), "{} lessons", lessons.len());
        assert_eq!(all().len(), lessons.len());
        assert!(find("hysteresis").is_some());
    }

    #[test]
    fn a_broken_lesson_is_named_with_what_is_wrong() {
        let good = LESSONS_TOML;
        for (from, to, why) in [
            ("\"wob_kn >= 80\"", "\"wob_kn >= eighty\"", "not a number"),
            ("preset = \"horizontal\"", "preset = \"sideways\"", "unknown preset 'sideways'"),
            ("{max_bit_rpm:.0}", "{max_speed:.0}", "unknown name 'max_speed'"),
            ("expected = 2", "expected = 7", "expected one"),
            ("hold_s = 5", "hold_s = -5", "not a time"),
        ] {
            let bad = good.replacen(from, to, 1);
            assert_ne!(bad, good, "{from}");
            let e = parse(&bad).unwrap_err();
            assert!(e.contains(why) && e.contains("lesson '"), "{from}: {e}");
        }
        assert!(parse("[[lesson]]\nid = 1").unwrap_err().starts_with("lessons:"));
    }
}

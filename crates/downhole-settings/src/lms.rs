//! Reporting to a learning management system (issue 22, in progress): the SCORM 1.2 and
//! SCORM 2004 (4th edition) data-model elements the app writes, and their values in each
//! standard's own formats. Pure functions on plain data; the API calls themselves (finding
//! `API` / `API_1484_11`, `LMSSetValue` / `SetValue`, commits) belong to the app's web
//! platform.
//!
//! Each report is a list of `(element, value)` pairs, in the order they are to be set, then
//! committed. Times are seconds of wall-clock time in the session.

/// Which SCORM standard the LMS speaks (`?lms=scorm12` or `?lms=scorm2004`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Standard {
    /// SCORM 1.2: the API object `API`, elements under `cmi.core.`.
    Scorm12,
    /// SCORM 2004 4th edition: the API object `API_1484_11`.
    Scorm2004,
}

/// The mastery score when the LMS gives none (a share of the quiz's points).
pub const DEFAULT_MASTERY: f64 = 0.7;

impl Standard {
    /// The standard named by the query's `lms` value, or the error naming it and the two
    /// allowed values.
    pub fn parse(value: &str) -> Result<Self, String> {
        match value {
            "scorm12" => Ok(Self::Scorm12),
            "scorm2004" => Ok(Self::Scorm2004),
            other => Err(format!(
                "URL: lms '{}' is not scorm12 or scorm2004 (the results are not being recorded)",
                crate::url::clip(other)
            )),
        }
    }

    /// The name of the API object the standard's LMS provides.
    pub const fn api_name(self) -> &'static str {
        match self {
            Self::Scorm12 => "API",
            Self::Scorm2004 => "API_1484_11",
        }
    }

    /// A session's length in the standard's format: `HHHH:MM:SS.SS` (1.2's CMITimespan) or
    /// ISO 8601 `PT#H#M#S` (2004's timeinterval), to the hundredth of a second. A negative
    /// or non-finite length is zero.
    pub fn session_time(self, seconds: f64) -> String {
        let cs = if seconds.is_finite() && seconds > 0.0 {
            (seconds * 100.0).round().min(9999.0 * 360_000.0) as u64
        } else {
            0
        };
        let (h, m, s, c) = (cs / 360_000, cs / 6000 % 60, cs / 100 % 60, cs % 100);
        match self {
            Self::Scorm12 => format!("{h:04}:{m:02}:{s:02}.{c:02}"),
            Self::Scorm2004 => {
                let mut out = String::from("PT");
                if h > 0 {
                    out.push_str(&format!("{h}H"));
                }
                if m > 0 {
                    out.push_str(&format!("{m}M"));
                }
                if c > 0 {
                    out.push_str(&format!("{s}.{c:02}S"));
                } else if s > 0 || (h == 0 && m == 0) {
                    out.push_str(&format!("{s}S"));
                }
                out
            }
        }
    }

    /// What to set when the learner starts: the attempt is under way.
    pub fn started(self) -> Vec<(String, String)> {
        match self {
            Self::Scorm12 => vec![pair("cmi.core.lesson_status", "incomplete")],
            Self::Scorm2004 => vec![pair("cmi.completion_status", "incomplete")],
        }
    }

    /// What to set when a lesson's goal is met.
    pub fn lesson_completed(self) -> Vec<(String, String)> {
        match self {
            Self::Scorm12 => vec![pair("cmi.core.lesson_status", "completed")],
            Self::Scorm2004 => vec![pair("cmi.completion_status", "completed")],
        }
    }

    /// What to set when the quiz has ended with `points` of `max_points`: the score (raw,
    /// min and max as a percentage; 2004 also scaled, 0 to 1) and passed or failed against
    /// `mastery` (a share, [`DEFAULT_MASTERY`] unless the LMS says otherwise).
    pub fn quiz_result(self, points: u32, max_points: u32, mastery: f64) -> Vec<(String, String)> {
        let share = if max_points == 0 { 0.0 } else { f64::from(points) / f64::from(max_points) };
        let share = share.clamp(0.0, 1.0);
        let passed = if share >= mastery { "passed" } else { "failed" };
        let raw = decimal(100.0 * share);
        match self {
            Self::Scorm12 => vec![
                pair("cmi.core.score.raw", &raw),
                pair("cmi.core.score.min", "0"),
                pair("cmi.core.score.max", "100"),
                pair("cmi.core.lesson_status", passed),
            ],
            Self::Scorm2004 => vec![
                pair("cmi.score.scaled", &decimal(share)),
                pair("cmi.score.raw", &raw),
                pair("cmi.score.min", "0"),
                pair("cmi.score.max", "100"),
                pair("cmi.completion_status", "completed"),
                pair("cmi.success_status", passed),
            ],
        }
    }

    /// Where the learner is and what to resume (the app's own text, kept short), with the
    /// exit that tells the LMS the attempt may be resumed.
    pub fn suspend(self, location: &str, data: &str) -> Vec<(String, String)> {
        match self {
            Self::Scorm12 => vec![
                pair("cmi.core.lesson_location", &truncate(location, 255)),
                pair("cmi.suspend_data", &truncate(data, 4096)),
                pair("cmi.core.exit", "suspend"),
            ],
            Self::Scorm2004 => vec![
                pair("cmi.location", &truncate(location, 1000)),
                pair("cmi.suspend_data", &truncate(data, 64_000)),
                pair("cmi.exit", "suspend"),
            ],
        }
    }

    /// The session time, set at the end of a session.
    pub fn session_end(self, seconds: f64) -> Vec<(String, String)> {
        let element = match self {
            Self::Scorm12 => "cmi.core.session_time",
            Self::Scorm2004 => "cmi.session_time",
        };
        vec![pair(element, &self.session_time(seconds))]
    }

    /// Interaction `n` of the quiz: question `question`'s answer, the dysfunction `named` and
    /// the action `action` (their ids), `right` or not, answered `at_s` seconds into the
    /// session after `latency_s` seconds of thought.
    pub fn interaction(
        self,
        n: usize,
        question: usize,
        (named, action): (&str, &str),
        right: bool,
        (at_s, latency_s): (f64, f64),
    ) -> Vec<(String, String)> {
        let e = |field: &str| format!("cmi.interactions.{n}.{field}");
        match self {
            Self::Scorm12 => vec![
                (e("id"), format!("quiz_q{question}")),
                (e("type"), "choice".to_owned()),
                (e("student_response"), format!("{},{}", identifier(named), identifier(action))),
                (e("result"), if right { "correct" } else { "wrong" }.to_owned()),
                (e("time"), clock_time(at_s)),
                (e("latency"), self.session_time(latency_s)),
            ],
            Self::Scorm2004 => vec![
                (e("id"), format!("urn:downhole:quiz:q{question}")),
                (e("type"), "choice".to_owned()),
                (e("learner_response"), format!("{}[,]{}", identifier(named), identifier(action))),
                (e("result"), if right { "correct" } else { "incorrect" }.to_owned()),
                (e("latency"), self.session_time(latency_s)),
            ],
        }
    }
}

/// One entry of a package's table of contents: an item the LMS lists and launches.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Item {
    /// The item's id in the manifest (letters, digits, `_` and `-`).
    pub id: String,
    /// Its title in the LMS's table of contents.
    pub title: String,
    /// What the app opens, as the query after `lms=…`: `lesson=ID` or `quiz=SEED`.
    pub query: String,
    /// Whether a score is reported (the quiz): the mastery score goes with it.
    pub scored: bool,
}

/// Escape text for an XML attribute or element.
fn xml(text: &str) -> String {
    text.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;")
}

impl Standard {
    /// The package's `imsmanifest.xml`: one item per entry of `items`, each launching
    /// `index.html` with `?lms=…&` and its query (relative paths only), listing `files` (the
    /// bundle's, relative to the package root); `mastery` is the quiz's passing share.
    pub fn manifest(self, items: &[Item], files: &[String], mastery: f64) -> String {
        let (lms, head, meta) = match self {
            Self::Scorm12 => (
                "scorm12",
                "xmlns=\"http://www.imsproject.org/xsd/imscp_rootv1p1p2\" \
                 xmlns:adlcp=\"http://www.adlnet.org/xsd/adlcp_rootv1p2\" \
                 xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" \
                 xsi:schemaLocation=\"http://www.imsproject.org/xsd/imscp_rootv1p1p2 \
                 imscp_rootv1p1p2.xsd http://www.adlnet.org/xsd/adlcp_rootv1p2 adlcp_rootv1p2.xsd\"",
                "<schema>ADL SCORM</schema><schemaversion>1.2</schemaversion>",
            ),
            Self::Scorm2004 => (
                "scorm2004",
                "xmlns=\"http://www.imsglobal.org/xsd/imscp_v1p1\" \
                 xmlns:adlcp=\"http://www.adlnet.org/xsd/adlcp_v1p3\" \
                 xmlns:adlseq=\"http://www.adlnet.org/xsd/adlseq_v1p3\" \
                 xmlns:adlnav=\"http://www.adlnet.org/xsd/adlnav_v1p3\" \
                 xmlns:imsss=\"http://www.imsglobal.org/xsd/imsss\" \
                 xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" \
                 xsi:schemaLocation=\"http://www.imsglobal.org/xsd/imscp_v1p1 imscp_v1p1.xsd \
                 http://www.adlnet.org/xsd/adlcp_v1p3 adlcp_v1p3.xsd \
                 http://www.adlnet.org/xsd/adlseq_v1p3 adlseq_v1p3.xsd \
                 http://www.adlnet.org/xsd/adlnav_v1p3 adlnav_v1p3.xsd \
                 http://www.imsglobal.org/xsd/imsss imsss_v1p0.xsd\"",
                "<schema>ADL SCORM</schema><schemaversion>2004 4th Edition</schemaversion>",
            ),
        };
        let mut out = format!(
            "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<manifest identifier=\"downhole_{lms}\" \
             version=\"1\" {head}>\n  <metadata>{meta}</metadata>\n  <organizations \
             default=\"downhole\">\n    <organization identifier=\"downhole\">\n      \
             <title>Downhole: drill-string motion lab</title>\n"
        );
        for it in items {
            let params = xml(&format!("?lms={lms}&{}", it.query));
            out.push_str(&format!(
                "      <item identifier=\"{}\" identifierref=\"app\" parameters=\"{params}\">\n        \
                 <title>{}</title>\n",
                xml(&it.id),
                xml(&it.title)
            ));
            if it.scored {
                match self {
                    Self::Scorm12 => out.push_str(&format!(
                        "        <adlcp:masteryscore>{}</adlcp:masteryscore>\n",
                        decimal(100.0 * mastery)
                    )),
                    Self::Scorm2004 => out.push_str(&format!(
                        "        <imsss:sequencing><imsss:objectives><imsss:primaryObjective \
                         objectiveID=\"{}\" satisfiedByMeasure=\"true\"><imsss:minNormalizedMeasure>{}\
                         </imsss:minNormalizedMeasure></imsss:primaryObjective></imsss:objectives>\
                         </imsss:sequencing>\n",
                        xml(&it.id),
                        decimal(mastery)
                    )),
                }
            }
            out.push_str("      </item>\n");
        }
        let kind = match self {
            Self::Scorm12 => "adlcp:scormtype",
            Self::Scorm2004 => "adlcp:scormType",
        };
        out.push_str(&format!(
            "    </organization>\n  </organizations>\n  <resources>\n    <resource \
             identifier=\"app\" type=\"webcontent\" {kind}=\"sco\" href=\"index.html\">\n"
        ));
        for f in files {
            out.push_str(&format!("      <file href=\"{}\"/>\n", xml(f)));
        }
        out.push_str("    </resource>\n  </resources>\n</manifest>\n");
        out
    }
}

fn pair(element: &str, value: &str) -> (String, String) {
    (element.to_owned(), value.to_owned())
}

/// A number as the data models write a real: up to four decimals, no trailing zeros.
fn decimal(v: f64) -> String {
    let s = format!("{v:.4}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s.is_empty() || s == "-0" { "0".to_owned() } else { s.to_owned() }
}

/// At most `max` characters of `text` (the data models' limits are in characters).
fn truncate(text: &str, max: usize) -> String {
    text.chars().take(max).collect()
}

/// An id as both standards take it in a choice response: letters, digits and `_` only.
fn identifier(id: &str) -> String {
    id.chars().map(|c| if c.is_ascii_alphanumeric() { c } else { '_' }).collect()
}

/// Seconds into the session as 1.2's CMITime `HH:MM:SS` (wrapping at 24 h).
fn clock_time(seconds: f64) -> String {
    let s = if seconds.is_finite() && seconds > 0.0 { seconds as u64 % 86_400 } else { 0 };
    format!("{:02}:{:02}:{:02}", s / 3600, s / 60 % 60, s % 60)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_manifest_lists_every_item_with_relative_launches() {
        let items = [
            Item {
                id: "lesson_depth".into(),
                title: "Depth & rpm".into(),
                query: "lesson=depth".into(),
                scored: false,
            },
            Item {
                id: "quiz".into(),
                title: "Crew quiz".into(),
                query: "quiz=7".into(),
                scored: true,
            },
        ];
        let files = ["index.html".to_owned(), "downhole-app_bg.wasm".to_owned()];
        let m = Standard::Scorm12.manifest(&items, &files, DEFAULT_MASTERY);
        assert!(m.contains("parameters=\"?lms=scorm12&amp;lesson=depth\""), "{m}");
        assert!(m.contains("<title>Depth &amp; rpm</title>"), "{m}");
        assert!(m.contains("<adlcp:masteryscore>70</adlcp:masteryscore>"), "{m}");
        assert!(m.contains("adlcp:scormtype=\"sco\" href=\"index.html\""), "{m}");
        assert!(!m.contains("http://127") && !m.contains("href=\"/"), "relative paths only");
        let m = Standard::Scorm2004.manifest(&items, &files, DEFAULT_MASTERY);
        assert!(m.contains("<schemaversion>2004 4th Edition</schemaversion>"), "{m}");
        assert!(m.contains("<imsss:minNormalizedMeasure>0.7</imsss:minNormalizedMeasure>"), "{m}");
        assert!(m.contains("adlcp:scormType=\"sco\""), "{m}");
        assert_eq!(m.matches("<item ").count(), 2);
        assert_eq!(m.matches("<file href=").count(), 2);
    }

    #[test]
    fn session_times_in_each_standards_format() {
        use Standard::{Scorm12, Scorm2004};
        for (s, v12, v2004) in [
            (0.0, "0000:00:00.00", "PT0S"),
            (65.5, "0000:01:05.50", "PT1M5.50S"),
            (3600.0, "0001:00:00.00", "PT1H"),
            (3723.456, "0001:02:03.46", "PT1H2M3.46S"),
            (f64::NAN, "0000:00:00.00", "PT0S"),
            (-4.0, "0000:00:00.00", "PT0S"),
        ] {
            assert_eq!(Scorm12.session_time(s), v12, "{s}");
            assert_eq!(Scorm2004.session_time(s), v2004, "{s}");
        }
        // 1.2's hours have at most four digits.
        assert_eq!(Scorm12.session_time(1e12), "9999:00:00.00");
    }

    #[test]
    fn a_quiz_score_is_raw_min_max_and_scaled_against_the_mastery() {
        let r = Standard::Scorm12.quiz_result(7, 9, DEFAULT_MASTERY);
        assert_eq!(r[0], pair("cmi.core.score.raw", "77.7778"));
        assert_eq!(r[3], pair("cmi.core.lesson_status", "passed"));
        let r = Standard::Scorm2004.quiz_result(6, 9, DEFAULT_MASTERY);
        assert_eq!(r[0], pair("cmi.score.scaled", "0.6667"));
        assert_eq!(r[5], pair("cmi.success_status", "failed"));
        assert_eq!(Standard::Scorm2004.quiz_result(0, 0, 0.7)[0].1, "0");
        assert_eq!(Standard::Scorm12.quiz_result(9, 9, 0.7)[0].1, "100");
    }

    #[test]
    fn statuses_and_interactions_per_standard() {
        assert_eq!(Standard::Scorm12.started()[0].0, "cmi.core.lesson_status");
        assert_eq!(
            Standard::Scorm2004.lesson_completed()[0],
            pair("cmi.completion_status", "completed")
        );
        let i =
            Standard::Scorm12.interaction(0, 1, ("stick-slip", "raise_rpm"), true, (75.2, 12.0));
        assert!(i.contains(&pair("cmi.interactions.0.student_response", "stick_slip,raise_rpm")));
        assert!(i.contains(&pair("cmi.interactions.0.time", "00:01:15")));
        let i = Standard::Scorm2004.interaction(2, 3, ("whirl", "lower_rpm"), false, (0.0, 1.5));
        assert!(i.contains(&pair("cmi.interactions.2.result", "incorrect")));
        assert!(i.contains(&pair("cmi.interactions.2.learner_response", "whirl[,]lower_rpm")));
        assert!(i.contains(&pair("cmi.interactions.2.latency", "PT1.50S")));
        let long = "x".repeat(5000);
        assert_eq!(Standard::Scorm12.suspend("l", &long)[1].1.len(), 4096);
        assert!(Standard::parse("scorm3").unwrap_err().contains("'scorm3'"));
    }
}

//! What the app reports to the outside world (the `window.downhole` JS API on the web),
//! written every frame: the live run's [`Status`] and the regime map's [`MapStatus`], each
//! with the JSON text the API returns. Plain Rust, tested natively.

use downhole_model::{Params, WELL_SPECS, Well, torsional_period_s};

/// What the app reports every frame.
#[derive(Clone, Debug, Default)]
pub struct Status {
    /// Simulated time (s).
    pub t: f64,
    /// Parameters in use (updated at once by an accepted `set`).
    pub params: Params,
    /// The well the string comes from (`None`: the presets' string or one set by hand).
    pub well: Option<Well>,
    /// Lateral state label (MODEL.md spelling).
    pub lateral_state: String,
    /// Torsional state label (MODEL.md spelling).
    pub torsional_state: String,
    /// Motion phase label.
    pub motion_phase: String,
    /// Frames per second (smoothed).
    pub fps: f64,
    /// Simulated seconds per wall-clock second (smoothed).
    pub realtime_factor: f64,
    /// Whether the clock is stopped.
    pub paused: bool,
    /// The notices currently shown.
    pub notices: Vec<String>,
    /// Physics time per frame (ms, smoothed; 0 in test mode).
    pub physics_ms: f64,
    /// UI time per frame (ms, smoothed, without rendering; 0 in test mode).
    pub ui_ms: f64,
    /// The numerical failure that stopped the run (the model's text), if any.
    pub failure: Option<String>,
    /// Frames rendered so far.
    pub frames: u64,
    /// The view shown (`lab` or `driller`).
    pub view: &'static str,
    /// Whether the downhole views are on screen (always in the lab view).
    pub revealed: bool,
    /// Whether the live view is yielding the CPU to a map computing on workers.
    pub yielding: bool,
}

/// Escape a string for JSON.
fn json_str(s: &str) -> String {
    let mut o = String::with_capacity(s.len() + 2);
    o.push('"');
    for c in s.chars() {
        match c {
            '"' => o.push_str("\\\""),
            '\\' => o.push_str("\\\\"),
            '\n' => o.push_str("\\n"),
            '\r' => o.push_str("\\r"),
            '\t' => o.push_str("\\t"),
            c if (c as u32) < 0x20 => o.push_str(&format!("\\u{:04x}", c as u32)),
            c => o.push(c),
        }
    }
    o.push('"');
    o
}

/// A finite number for JSON (`null` otherwise).
fn json_num(v: f64) -> String {
    if v.is_finite() { format!("{v}") } else { "null".to_owned() }
}

/// A well as JSON: `{"depth_m":…,"pipe_od_m":…,"pipe_id_m":…,"bha_length_m":…}`, or `null`.
fn well_json(well: Option<&Well>) -> String {
    let Some(w) = well else { return "null".to_owned() };
    let keys: Vec<String> =
        WELL_SPECS.iter().map(|s| format!("\"{}\":{}", s.name, json_num(s.get(w)))).collect();
    format!("{{{}}}", keys.join(","))
}

impl Status {
    /// The status as a JSON object string.
    pub fn to_json(&self) -> String {
        let notices: Vec<String> = self.notices.iter().map(|n| json_str(n)).collect();
        format!(
            "{{\"t\":{},\"alpha_deg\":{},\"wob_kn\":{},\"rpm\":{},\"lateral_state\":{},\
             \"torsional_state\":{},\"motion_phase\":{},\"fps\":{},\"realtime_factor\":{},\
             \"paused\":{},\"notices\":[{}],\"physics_ms\":{},\"ui_ms\":{},\"failure\":{},\
             \"frames\":{},\"view\":{},\"revealed\":{},\"yielding\":{},\"well\":{},\
             \"torsional_period_s\":{}}}",
            json_num(self.t),
            json_num(self.params.alpha_deg),
            json_num(self.params.wob_kn),
            json_num(self.params.rpm),
            json_str(&self.lateral_state),
            json_str(&self.torsional_state),
            json_str(&self.motion_phase),
            json_num(self.fps),
            json_num(self.realtime_factor),
            self.paused,
            notices.join(","),
            json_num(self.physics_ms),
            json_num(self.ui_ms),
            self.failure.as_deref().map(json_str).unwrap_or_else(|| "null".to_owned()),
            self.frames,
            json_str(if self.view.is_empty() { "lab" } else { self.view }),
            self.revealed,
            self.yielding,
            well_json(self.well.as_ref()),
            json_num(torsional_period_s(&self.params))
        )
    }
}

/// The regime map as `window.downhole.map_status()` reports it, once a map exists.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct MapStatus {
    /// Share of the map computed, 0 to 1.
    pub progress: f64,
    /// Cells in the map.
    pub cells: usize,
    /// Cells with a result.
    pub done: usize,
    /// Wall time from Start to the last cell (or to now while running), s.
    pub elapsed_s: f64,
    /// Wall time spent computing cells on the UI thread, s.
    pub compute_s: f64,
    /// Whether cells are being computed.
    pub running: bool,
    /// Web Workers (or threads) computing cells.
    pub workers: usize,
    /// The x axis's parameter name.
    pub x: &'static str,
    /// The y axis's parameter name.
    pub y: &'static str,
    /// Cells per row (the x axis's length).
    pub columns: usize,
    /// Every cell's label (lateral state, `pending` or `failed`), row by row from the bottom.
    pub lateral: Vec<&'static str>,
}

/// The JSON text of `map_status()`: `{"progress":…,"cells":…,"done":…,"elapsed_s":…,
/// "compute_s":…,"running":…,"workers":…,"x":…,"y":…,"columns":…,"lateral":[…]}`, or
/// `{"progress":null}` without a map.
pub fn map_status_json(map: Option<&MapStatus>) -> String {
    let Some(m) = map else { return "{\"progress\":null}".to_owned() };
    // One string, not one allocation per cell.
    let mut lateral = String::with_capacity(m.lateral.len() * 12);
    for (i, label) in m.lateral.iter().enumerate() {
        lateral.push_str(if i == 0 { "\"" } else { ",\"" });
        lateral.push_str(label);
        lateral.push('"');
    }
    format!(
        "{{\"progress\":{},\"cells\":{},\"done\":{},\"elapsed_s\":{},\
         \"compute_s\":{},\"running\":{},\"workers\":{},\"x\":\"{}\",\
         \"y\":\"{}\",\"columns\":{},\"lateral\":[{}]}}",
        m.progress,
        m.cells,
        m.done,
        m.elapsed_s,
        m.compute_s,
        m.running,
        m.workers,
        m.x,
        m.y,
        m.columns,
        lateral
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn status_json_has_the_contract_fields() {
        let s = Status {
            t: 1.5,
            lateral_state: "stick-slip".into(),
            torsional_state: "bit stick-slip".into(),
            motion_phase: "creeping".into(),
            notices: vec!["bad \"x\"\n".into()],
            fps: f64::NAN,
            frames: 7,
            ..Status::default()
        };
        let j = s.to_json();
        assert!(j.starts_with("{\"t\":1.5,\"alpha_deg\":90,\"wob_kn\":100,\"rpm\":60,"), "{j}");
        assert!(j.contains("\"lateral_state\":\"stick-slip\""));
        assert!(j.contains("\"notices\":[\"bad \\\"x\\\"\\n\"]"), "{j}");
        assert!(j.contains("\"fps\":null"));
        assert!(j.contains("\"paused\":false") && j.contains("\"frames\":7,"));
        assert!(j.contains("\"view\":\"lab\",\"revealed\":false,\"yielding\":false,"), "{j}");
        assert!(j.ends_with(",\"well\":null,\"torsional_period_s\":4.990743330735958}"), "{j}");
        let w = Status { well: Some(Well::default()), ..Status::default() };
        let j = w.to_json();
        assert!(j.contains(",\"well\":{\"depth_m\":3220,\"pipe_od_m\":0.127,"), "{j}");
        assert!(j.contains("\"failure\":null,"), "{j}");
        assert!(j.contains("\"physics_ms\":0,\"ui_ms\":0,"), "{j}");
        let f = Status { failure: Some("the \"state\"".into()), ..Status::default() };
        assert!(f.to_json().contains("\"failure\":\"the \\\"state\\\"\","), "{}", f.to_json());
    }

    #[test]
    fn map_status_json_has_the_contract_fields() {
        assert_eq!(map_status_json(None), "{\"progress\":null}");
        let m = MapStatus {
            progress: 0.5,
            cells: 4,
            done: 2,
            elapsed_s: 1.25,
            compute_s: 0.0,
            running: true,
            workers: 2,
            x: "alpha_deg",
            y: "rpm",
            columns: 2,
            lateral: vec!["pure rotation", "failed", "pending", "pending"],
        };
        assert_eq!(
            map_status_json(Some(&m)),
            "{\"progress\":0.5,\"cells\":4,\"done\":2,\"elapsed_s\":1.25,\"compute_s\":0,\
             \"running\":true,\"workers\":2,\"x\":\"alpha_deg\",\"y\":\"rpm\",\"columns\":2,\
             \"lateral\":[\"pure rotation\",\"failed\",\"pending\",\"pending\"]}"
        );
    }
}

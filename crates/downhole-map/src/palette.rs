//! The one colour table of the regime states: the app's map window and the CLI's PNG map
//! read the same (Okabe–Ito, colour-blind safe).

use downhole_model::LateralState;

/// An sRGB colour.
pub type Rgb = [u8; 3];

/// One fixed colour per lateral state, in [`LateralState::ALL`] order.
pub const LATERAL_COLORS: [(LateralState, Rgb); 8] = [
    (LateralState::AtRest, [0x00, 0x9E, 0x73]), // bluish green
    (LateralState::PureRotation, [0x56, 0xB4, 0xE9]), // sky blue
    (LateralState::ForwardWhirl, [0x00, 0x72, 0xB2]), // blue
    (LateralState::BackwardWhirl, [0xD5, 0x5E, 0x00]), // vermillion
    // The eighth and last Okabe–Ito colour: a large orbit that does not go round.
    (LateralState::LateralVibration, [0x00, 0x00, 0x00]), // black
    (LateralState::Tumbling, [0xE6, 0x9F, 0x00]),         // orange
    (LateralState::StickSlip, [0xCC, 0x79, 0xA7]),        // reddish purple
    (LateralState::Sliding, [0xF0, 0xE4, 0x42]),          // yellow
];

/// The colour of a cell whose run failed (diverged, or parameters rejected).
pub const FAILED_COLOR: Rgb = [0x99, 0x99, 0x99];

/// The fill colour of a cell: its lateral state's, or [`FAILED_COLOR`] for `None`.
pub fn lateral_color(state: Option<LateralState>) -> Rgb {
    match state {
        Some(s) => LATERAL_COLORS.iter().find(|(l, _)| *l == s).map_or(FAILED_COLOR, |c| c.1),
        None => FAILED_COLOR,
    }
}

/// Black or white, whichever reads better on `fill` (the torsional marks drawn in a cell).
pub fn marker_color(fill: Rgb) -> Rgb {
    let luma = 299 * u32::from(fill[0]) + 587 * u32::from(fill[1]) + 114 * u32::from(fill[2]);
    if luma < 110_000 { [0xFF; 3] } else { [0x00; 3] }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_distinct_colour_per_state_in_state_order() {
        for (k, s) in LateralState::ALL.into_iter().enumerate() {
            assert_eq!(LATERAL_COLORS[k].0, s, "table in LateralState::ALL order");
        }
        let mut all: Vec<Rgb> = LATERAL_COLORS.iter().map(|c| c.1).collect();
        all.push(FAILED_COLOR);
        let n = all.len();
        all.sort_unstable();
        all.dedup();
        assert_eq!(all.len(), n, "every colour differs");
    }

    #[test]
    fn marks_are_white_on_dark_fills_and_black_on_light_ones() {
        assert_eq!(marker_color(lateral_color(Some(LateralState::ForwardWhirl))), [0xFF; 3]);
        assert_eq!(marker_color(lateral_color(Some(LateralState::Sliding))), [0; 3]);
        let black = lateral_color(Some(LateralState::LateralVibration));
        assert_eq!(marker_color(black), [0xFF; 3], "white marks on the black fill");
    }
}

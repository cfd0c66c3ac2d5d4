//! One Okabe–Ito colour per quantity, the same in every view (colour-blind safe).

use egui::Color32;

/// Bit: bit torque and bit speed (orange).
pub const BIT: Color32 = Color32::from_rgb(0xE6, 0x9F, 0x00);
/// Drill string: string torque (blue).
pub const STRING: Color32 = Color32::from_rgb(0x00, 0x72, 0xB2);
/// Wall friction: wall torque, friction force, wall wear (vermillion).
pub const WALL: Color32 = Color32::from_rgb(0xD5, 0x5E, 0x00);
/// Top drive: motor torque and top-drive speed (grey).
pub const TOP_DRIVE: Color32 = Color32::from_rgb(0x99, 0x99, 0x99);
/// Lateral motion: rotor centre, trail, phase portrait (bluish green).
pub const LATERAL: Color32 = Color32::from_rgb(0x00, 0x9E, 0x73);
/// Normal force (reddish purple).
pub const NORMAL: Color32 = Color32::from_rgb(0xCC, 0x79, 0xA7);
/// Fan region of the window metrics (sky blue).
pub const FAN: Color32 = Color32::from_rgb(0x56, 0xB4, 0xE9);
/// Warnings and notices (yellow).
pub const NOTICE: Color32 = Color32::from_rgb(0xF0, 0xE4, 0x42);

/// A quantity's colour for *text*: as is on a dark background; darkened on a light one, where
/// the pale Okabe–Ito hues (orange, sky blue, green) are too faint to read from a distance.
pub fn text(c: Color32, dark: bool) -> Color32 {
    if dark {
        c
    } else {
        let d = |v: u8| (f32::from(v) * 0.62) as u8;
        Color32::from_rgb(d(c.r()), d(c.g()), d(c.b()))
    }
}

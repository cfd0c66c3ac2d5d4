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

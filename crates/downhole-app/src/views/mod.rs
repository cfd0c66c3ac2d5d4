//! The views of the play area: the cross-section ([`mod@cross_section`], custom painter), the
//! phase portrait ([`mod@phase_portrait`]) and the torque / speed traces ([`traces`], egui_plot,
//! decimated by [`decimate`]). Each takes the data it draws (the [`crate::lab::Lab`], the
//! display units and its options) and only draws: the choices around it (projection, trace
//! window, clearance exaggeration) are the control panel's. Each also names its node in the
//! accessibility tree with a one-line summary of what it shows ([`summary`]), and the fading
//! trails stand still when the user asked for less motion ([`reduced_motion`]). Every picture
//! of the hole (the cross-section, the orbit) puts the model's x and y on screen through one
//! mapping, [`downhole_view`]: looking downhole, high side up, +x to the viewer's left.

pub mod cross_section;
pub mod decimate;
pub mod downhole_view;
pub mod mud_pulse;
pub mod phase_portrait;
pub mod rig_floor;
mod shapes;
pub mod summary;
pub mod traces;

pub use cross_section::{CrossOptions, cross_section, fan_percentiles};
pub use mud_pulse::mud_pulse_readout;
pub use phase_portrait::{PORTRAIT_TAIL_S, Projection, phase_portrait, portrait_axis_labels};
pub use rig_floor::{TREND_WINDOW_S, surface_readings, surface_trends};
pub use traces::{TRACE_WINDOWS, TraceSet, torque_axis_label, torque_trace};

/// Where the reduced-motion preference is kept in egui's memory.
fn motion_id() -> egui::Id {
    egui::Id::unique("downhole_reduced_motion")
}

/// Whether the user asked for less motion (`prefers-reduced-motion` on the web): no centre
/// trail in the cross-section and no fading tail in the phase portrait.
pub fn reduced_motion(ctx: &egui::Context) -> bool {
    ctx.data(|d| d.get_temp::<bool>(motion_id())).unwrap_or(false)
}

/// Set the reduced-motion preference (the app's style does, from the platform).
pub fn set_reduced_motion(ctx: &egui::Context, on: bool) {
    ctx.data_mut(|d| d.insert_temp(motion_id(), on));
}

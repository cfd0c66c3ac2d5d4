//! The views of the play area: the cross-section ([`mod@cross_section`], custom painter), the
//! phase portrait ([`mod@phase_portrait`]) and the torque / speed traces ([`traces`], egui_plot,
//! decimated by [`decimate`]). Each takes the data it draws (the [`crate::lab::Lab`], the
//! display units and its options) and only draws: the choices around it (projection, trace
//! window, clearance exaggeration) are the control panel's.

pub mod cross_section;
pub mod decimate;
pub mod mud_pulse;
pub mod phase_portrait;
pub mod rig_floor;
mod shapes;
pub mod traces;

pub use cross_section::{CrossOptions, cross_section, fan_percentiles};
pub use mud_pulse::mud_pulse_readout;
pub use phase_portrait::{PORTRAIT_TAIL_S, Projection, phase_portrait, portrait_axis_labels};
pub use rig_floor::{TREND_WINDOW_S, surface_readings, surface_trends};
pub use traces::{TRACE_WINDOWS, TraceSet, torque_axis_label, torque_trace};

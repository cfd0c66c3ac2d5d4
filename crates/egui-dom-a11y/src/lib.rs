//! # egui-dom-a11y
//!
//! Screen readers see and operate an egui app that draws to a `<canvas>`: egui builds an
//! AccessKit tree of every widget each frame, eframe's web runner drops it, and this crate
//! keeps a set of transparent DOM elements over the canvas in step with it.
//!
//! - [`Mirror`] is the pure core: an AccessKit [`TreeUpdate`](egui::accesskit::TreeUpdate)
//!   in, a list of [`DomOp`]s out (create, set an attribute, the text, the value, the bounds,
//!   the child order, remove, the focus); a [`DomEvent`] on a mirrored element in, the
//!   AccessKit [`ActionRequest`](egui::accesskit::ActionRequest) it stands for out. It has no
//!   DOM and is tested natively.
//! - [`element()`] maps one node: buttons are `<button>`s (with `aria-pressed` when they
//!   toggle), sliders `<input type=range>` with `min`, `max`, `step`, the value and
//!   `aria-valuetext`, drag values `<input type=number>`, check boxes and radio buttons
//!   native inputs, text fields `<input>` / `<textarea>`, labels `<span>`s holding their
//!   text, combo boxes `<button role=combobox>`, everything else a `<div>` with its ARIA
//!   role. Children of a leaf element (a button, an input, a label) follow it in its
//!   container instead of nesting inside it.
//! - [`DomA11yPlugin`] is an [`egui::Plugin`]: `setup` turns AccessKit on,
//!   `output_hook` feeds the frame's tree update to the mirror and the operations to a
//!   [`Host`], `input_hook` turns the host's DOM events into
//!   [`egui::Event::AccessKitActionRequest`]s (egui's widgets take `Click`, `Focus` and
//!   `SetValue`) and keeps the app focused while the DOM focus is on a mirrored element.
//! - [`Recorder`] is a host without a DOM for tests (of this crate and of an app).
//! - With the `web` feature, `web::WebHost` is the host on a page (how focus works there
//!   is described in the `web` module). Without it the crate has no web dependency.
//!
//! The crate knows nothing of the app that uses it.
//!
//! ## What this design follows
//!
//! - egui 0.37's `Context::end_pass` (the full `TreeUpdate` every frame, with the focused
//!   node), its `Plugin` trait (`input_hook`, `output_hook`) and eframe's web `AppRunner`,
//!   whose `handle_platform_output` leaves `accesskit_update` unused; its keyboard listeners
//!   sit on the canvas only, so keys on a focused mirrored element reach that element.
//! - The public plugin `Spodeian/egui-web-accesskit` (README and `src/lib.rs`, `src/mapper.rs`
//!   read): the same plugin shape without forking eframe, a platform-independent mapper with
//!   DOM operations tested natively, `pointer-events: none` elements at the widgets' bounds,
//!   and `RawInput::focused` kept true while a mirrored element has the focus. This crate is
//!   a smaller design of its own: it diffs whole snapshots instead of using
//!   `accesskit_consumer`, and keeps the keyboard on the canvas.
//! - Flutter's web engine (the comment of its view's DOM structure: a `flt-semantics` host
//!   beside the scene, one element per semantics node, placed over what it stands for).
//! - The `aria-activedescendant` pattern of the Ply engine's web plugin (the canvas keeps the
//!   keyboard focus, `role="application"`, and names the focused hidden element), and Qt for
//!   WebAssembly's accessibility backend (a "shadowing" HTML element per UI element); both
//!   read only in excerpts.
//!
//! Measured in headless Chromium 156 (`Accessibility.getFullAXTree`): the canvas's
//! `aria-activedescendant` resolves to the mirrored element although it is a sibling of the
//! canvas, not a descendant; a range input focused by assistive technology moves its slider
//! with the arrow keys, and Tab then moves the DOM focus to the next mirrored control, with
//! egui's focus following.

pub mod element;
pub mod mirror;
pub mod plugin;
pub mod recorder;
#[cfg(feature = "web")]
pub mod web;

pub use element::{Element, Tag, ValueKind, element};
pub use mirror::{DomEvent, DomOp, Mirror};
pub use plugin::{DomA11yPlugin, Host};
pub use recorder::Recorder;

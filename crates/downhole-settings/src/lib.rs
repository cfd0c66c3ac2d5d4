//! Downhole's settings as text: everything the app reads from outside (the address, the saved
//! settings, a case file the user opens), and the units it shows numbers in. Pure functions on plain data, no UI and
//! no platform code, so that they are tested, fuzzed and mutation-tested natively without
//! building egui (`docs/TESTING.md`).
//!
//! - [`case_file`]: the case file (parameters, preset and well as TOML or JSON), read and
//!   written for the CLI and the app;
//! - [`lms`]: what is reported to a learning management system (SCORM 1.2 and 2004 data
//!   model elements and their formats; issue 22, in progress);
//! - [`url`]: the URL query, read and written in this one place (parameters, preset, display
//!   keys, `test_hooks`, the origins allowed to embed the app);
//! - [`saved`]: the settings saved in the browser (`localStorage["downhole.v1"]`);
//! - [`units`]: the display units (SI or oilfield) and every conversion the app shows;
//! - [`view`]: which screen is shown (the lab or the driller's view);
//! - [`fuzz_bodies`]: the bodies and invariants of the fuzz targets `url_query` and
//!   `saved_settings` (`fuzz/`), shared with the stable test `tests/untrusted_inputs.rs`.
//!
//! Conventions: parameters are in the model's units (`downhole_model::PARAM_SPECS` names
//! each key, its unit and its range); every notice for bad input is one line that names the
//! key, the value and the allowed range.

pub mod case_file;
pub mod fuzz_bodies;
pub mod lms;
pub mod saved;
pub mod units;
pub mod url;
pub mod view;

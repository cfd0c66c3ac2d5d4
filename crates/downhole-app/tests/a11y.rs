//! Accessibility of the app natively (egui_kittest): the keyboard alone reaches and operates
//! the controls, the views carry their text alternatives in the accessibility tree, and the
//! DOM mirror built from that tree holds the controls the web page exposes.

use downhole_app::{AppOptions, DownholeApp};
use egui::accesskit::Role;
use egui_dom_a11y::{DomA11yPlugin, DomEvent, DomOp, Recorder, Tag};
use egui_kittest::Harness;
use egui_kittest::kittest::{NodeT, Queryable};

/// Model steps per frame in test mode: 10 ms of simulated time at the default dt.
const STEPS: u64 = 100;

fn harness() -> Harness<'static, DownholeApp> {
    Harness::builder().with_size([1280.0, 720.0]).build_eframe(move |cc| {
        DownholeApp::new(
            &cc.egui_ctx,
            AppOptions { fixed_steps_per_frame: Some(STEPS), ..Default::default() },
        )
    })
}

/// The name of the focused widget (its label, or its value for a label), if any.
fn focused(h: &Harness<'_, DownholeApp>) -> Option<String> {
    let node = h.query_by(|n| n.is_focused())?;
    node.accesskit_node().label().or_else(|| node.accesskit_node().value())
}

/// Press Tab until the widget named `name` has the focus; the names passed on the way.
fn tab_to(h: &mut Harness<'_, DownholeApp>, name: &str) -> Vec<String> {
    let mut passed = Vec::new();
    for _ in 0..80 {
        h.key_press(egui::Key::Tab);
        h.run_steps(1);
        let now = focused(h).unwrap_or_default();
        if now == name {
            return passed;
        }
        passed.push(now);
    }
    panic!("Tab never reached {name:?}; it passed {passed:?}");
}

#[test]
fn tab_and_enter_alone_pause_play_and_move_a_slider() {
    let mut h = harness();
    h.run_steps(2);
    assert!(!h.state().lab.paused);
    // The first stop of the keyboard is the first control of the top bar.
    let before = tab_to(&mut h, "Pause");
    assert!(before.is_empty(), "Pause is the first control, not after {before:?}");
    h.key_press(egui::Key::Enter);
    h.run_steps(2);
    assert!(h.state().lab.paused, "Enter on the focused Pause pauses");
    let t = h.state().lab.time();
    h.run_steps(3);
    assert_eq!(h.state().lab.time(), t, "time stands still");
    // The button now says Play and keeps the focus: Enter again plays.
    assert_eq!(focused(&h).as_deref(), Some("Play"));
    h.key_press(egui::Key::Enter);
    h.run_steps(2);
    assert!(!h.state().lab.paused, "Enter on Play plays");

    // On through the top bar: Enter picks the field units.
    let mut passed = tab_to(&mut h, "Field");
    h.key_press(egui::Key::Enter);
    h.run_steps(2);
    assert_eq!(h.state().settings.units, downhole_app::units::Units::Field, "Enter on Field");
    // And on to the first slider of the panel, in reading order.
    passed.push("Field".to_owned());
    passed.extend(tab_to(&mut h, "Inclination"));
    for name in ["Reset", "Preset", "SI", "Field", "Map", "Export"] {
        assert!(passed.iter().any(|p| p == name), "Tab passes {name}: {passed:?}");
    }
    let pos = |n: &str| passed.iter().position(|p| p == n);
    assert!(pos("Reset") < pos("Map"), "left to right: {passed:?}");
    let a0 = h.state().lab.params().alpha_deg;
    h.key_press(egui::Key::ArrowLeft);
    h.run_steps(2);
    assert_eq!(h.state().lab.params().alpha_deg, a0 - 1.0, "Left moves the focused slider");
}

#[test]
fn the_views_and_the_state_are_in_the_accessibility_tree() {
    let mut h = harness();
    h.run_steps(30);
    // Before a second of motion the label says the run is starting, then it names the state.
    assert!(!h.state().lab.states_named());
    let starting = h
        .query_by(|n| n.role() == Role::Label && n.value().is_some_and(|v| v.starts_with("STATE")));
    assert_eq!(starting.and_then(|n| n.value()).as_deref(), Some("STATE: starting"));
    while !h.state().lab.states_named() {
        h.run_steps(10);
    }
    h.run_steps(2);
    let lat = h.state().lab.lateral_state().as_str().to_owned();
    let state = format!("STATE: {lat}");
    let found = h
        .query_by(|n| n.role() == Role::Label && n.value().is_some_and(|v| v.starts_with("STATE")));
    let shown = found.and_then(|n| n.value());
    assert_eq!(shown.as_deref(), Some(state.as_str()), "the state label is a text node");
    for start in ["Cross-section looking downhole: ", "Phase portrait, ", "Traces over the last "] {
        let node = h
            .query_by(move |n| {
                n.role() == Role::Image && n.label().is_some_and(|l| l.starts_with(start))
            })
            .unwrap_or_else(|| panic!("no image described as {start:?}"));
        let label = node.accesskit_node().label().unwrap_or_default();
        assert!(label.len() > start.len() + 10, "a summary, not just a title: {label}");
    }
}

/// Invariant: a screen reader hears which wall the collar climbs, as the picture shows it
/// (looking downhole, β < 0 is the right wall): in the horizontal case after 15 s the
/// cross-section's node names the right wall, and never the left one.
#[test]
fn the_cross_section_names_the_wall_the_collar_climbs() {
    let mut h = harness();
    h.run_steps(2);
    h.state_mut().lab.advance_steps(150_000);
    h.run_steps(2);
    assert!(h.state().lab.metrics().fan_center_deg < 0.0, "the fan leans to β < 0");
    let node = h
        .query_by(|n| {
            n.role() == Role::Image
                && n.label().is_some_and(|l| l.starts_with("Cross-section looking downhole: "))
        })
        .expect("the cross-section's node");
    let label = node.accesskit_node().label().unwrap_or_default();
    assert!(label.contains("climbing the right wall, looking downhole"), "{label}");
    assert!(!label.contains("left wall"), "{label}");
}

#[test]
fn the_dom_mirror_of_the_app_holds_named_controls_and_sets_a_slider() {
    let rec = Recorder::default();
    let r = rec.clone();
    let mut h = Harness::builder().with_size([1280.0, 720.0]).build_eframe(move |cc| {
        cc.egui_ctx.add_plugin(DomA11yPlugin::new(r));
        DownholeApp::new(
            &cc.egui_ctx,
            AppOptions { fixed_steps_per_frame: Some(STEPS), ..Default::default() },
        )
    });
    h.run_steps(3);
    let plugin = h.ctx.plugin::<DomA11yPlugin>();
    let named = |tag: Tag, name: &str| {
        let p = plugin.lock();
        let m = p.mirror();
        rec.ops()
            .iter()
            .filter_map(|op| match op {
                DomOp::Create { id, tag: t } if *t == tag => Some(*id),
                _ => None,
            })
            .find(|id| m.element(*id).is_some_and(|e| e.name() == Some(name)))
            .map(|id| m.dom_id(id))
    };
    for (name, max) in [("Inclination", "90"), ("WOB", "400"), ("Rotary speed", "300")] {
        let id = named(Tag::Input, name).unwrap_or_else(|| panic!("no slider {name}"));
        let p = plugin.lock();
        let node = p.mirror().node_of(&id).expect("ours");
        let el = p.mirror().element(node).expect("shown");
        let attr = |k: &str| el.attrs.iter().find(|(a, _)| *a == k).map(|(_, v)| v.clone());
        assert_eq!(attr("type").as_deref(), Some("range"), "{name}");
        assert_eq!(attr("min").as_deref(), Some("0"), "{name}");
        assert_eq!(attr("max").as_deref(), Some(max), "{name}");
    }
    for name in ["Pause", "Step", "Reset", "SI", "Field", "Map", "Export", "Share link"] {
        assert!(named(Tag::Button, name).is_some(), "no button {name}");
    }
    for name in ["Preset", "speed"] {
        let id = named(Tag::Button, name).unwrap_or_else(|| panic!("no combo box {name}"));
        let p = plugin.lock();
        let el = p.mirror().node_of(&id).and_then(|n| p.mirror().element(n)).expect("shown");
        assert!(el.attrs.contains(&("role", "combobox".to_owned())), "{name}: {el:?}");
        assert!(el.text.as_deref().is_some_and(|t| !t.is_empty()), "{name} shows its value");
    }
    let rpm = named(Tag::Input, "Rotary speed").expect("slider");
    rec.push_event(&rpm, DomEvent::Input("150".into()));
    h.run_steps(3);
    assert_eq!(h.state().lab.params().rpm, 150.0, "the mirrored input set the parameter");
}

#[test]
fn the_help_lists_every_shortcut_from_the_keyboard() {
    let mut h = harness();
    h.run_steps(2);
    h.key_press(egui::Key::F1);
    h.run_steps(2);
    assert!(h.state().ui_state().show_help, "F1 opens the help");
    for (key, what) in downhole_app::app::help::SHORTCUTS {
        let shown =
            |s: &str| h.query_all_by(|n| n.value().is_some_and(|v| v == s)).next().is_some();
        assert!(shown(key) && shown(what), "the help lists {key}: {what}");
    }
}

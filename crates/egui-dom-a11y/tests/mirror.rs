//! The core against real egui frames: what a small UI becomes in the DOM, what changes from
//! one frame to the next, and DOM events driving the widgets through the plugin.

use egui::accesskit::{Node, NodeId, Role, TreeId, TreeInfo, TreeUpdate};
use egui_dom_a11y::{DomA11yPlugin, DomEvent, DomOp, Mirror, Recorder, Tag};

/// The widgets of the test UI and what they hold.
#[derive(Clone, Debug, Default)]
struct Model {
    value: f64,
    clicks: u32,
    checked: bool,
    text: String,
    show_extra: bool,
}

fn ui(ui: &mut egui::Ui, m: &mut Model) {
    ui.label("STATE: steady");
    if ui.button("Pause").clicked() {
        m.clicks += 1;
    }
    ui.add(egui::Slider::new(&mut m.value, 0.0..=90.0).text("Inclination").step_by(1.0));
    ui.checkbox(&mut m.checked, "wall wear");
    ui.text_edit_singleline(&mut m.text);
    if m.show_extra {
        ui.label("extra");
    }
}

/// One egui frame with AccessKit on; returns its tree update.
fn frame(ctx: &egui::Context, m: &mut Model, events: Vec<egui::Event>) -> TreeUpdate {
    let input = egui::RawInput { events, ..Default::default() };
    let mut out = ctx.run_ui(input, |u| ui(u, m));
    let update = out.platform_output.accesskit_update.take().expect("AccessKit is on");
    out.drop_without_applying_deltas();
    update
}

fn ctx() -> egui::Context {
    let ctx = egui::Context::default();
    ctx.enable_accesskit();
    ctx
}

/// A context, the model, a mirror and the operations of its first update (the second egui
/// frame: the first lays out).
fn start(m: Model) -> (egui::Context, Model, Mirror, Vec<DomOp>) {
    let (ctx, mut m) = (ctx(), m);
    let mut mirror = Mirror::new("a11y-");
    frame(&ctx, &mut m, vec![]);
    let ops = mirror.update(&frame(&ctx, &mut m, vec![]));
    (ctx, m, mirror, ops)
}

/// The node whose element was created with `tag` and has this text or `aria-label`.
fn find(mirror: &Mirror, ops: &[DomOp], tag: Tag, name: &str) -> NodeId {
    ops.iter()
        .filter_map(|op| match op {
            DomOp::Create { id, tag: t } if *t == tag => Some(*id),
            _ => None,
        })
        .find(|id| {
            let el = mirror.element(*id).expect("shown");
            el.text.as_deref() == Some(name)
                || el.attrs.iter().any(|(k, v)| *k == "aria-label" && v == name)
        })
        .unwrap_or_else(|| panic!("no {tag:?} named {name:?} in {ops:#?}"))
}

fn attr<'a>(mirror: &'a Mirror, id: NodeId, name: &str) -> Option<&'a str> {
    let el = mirror.element(id)?;
    el.attrs.iter().find(|(k, _)| *k == name).map(|(_, v)| v.as_str())
}

#[test]
fn a_small_ui_becomes_native_elements_with_names_values_and_ranges() {
    let (_ctx, _m, mirror, ops) = start(Model { value: 30.0, ..Default::default() });

    let label = find(&mirror, &ops, Tag::Span, "STATE: steady");
    assert!(mirror.element(label).is_some());
    let button = find(&mirror, &ops, Tag::Button, "Pause");
    assert_eq!(attr(&mirror, button, "type"), Some("button"));
    let slider = find(&mirror, &ops, Tag::Input, "Inclination");
    assert_eq!(attr(&mirror, slider, "type"), Some("range"));
    assert_eq!(attr(&mirror, slider, "min"), Some("0"));
    assert_eq!(attr(&mirror, slider, "max"), Some("90"));
    assert_eq!(attr(&mirror, slider, "step"), Some("1"));
    assert!(ops.contains(&DomOp::SetValue { id: slider, value: "30".into() }), "{ops:#?}");
    let check = find(&mirror, &ops, Tag::Input, "wall wear");
    assert_eq!(attr(&mirror, check, "type"), Some("checkbox"));
    assert!(ops.contains(&DomOp::SetChecked { id: check, checked: false }));
    // Every created element is placed: it has bounds over its widget.
    for op in &ops {
        if let DomOp::Create { id, .. } = op {
            assert!(
                ops.iter().any(|o| matches!(o, DomOp::SetBounds { id: b, .. } if b == id)),
                "element {id:?} is not placed"
            );
        }
    }
    // The root's child list holds the widgets (directly or in containers).
    assert!(ops.iter().any(|o| matches!(o, DomOp::SetChildren { parent: None, .. })));
    assert_eq!(mirror.dom_id(button), format!("a11y-{}", button.0));
    assert_eq!(mirror.node_of(&mirror.dom_id(button)), Some(button));
    assert_eq!(mirror.node_of("other-1"), None);
    assert_eq!(mirror.node_of("a11y-x"), None);
}

#[test]
fn an_unchanged_frame_changes_nothing_and_a_change_changes_only_it() {
    let (ctx, mut m, mut mirror, first) = start(Model::default());
    assert!(!first.is_empty());
    assert_eq!(mirror.update(&frame(&ctx, &mut m, vec![])), vec![], "a still UI is quiet");

    m.value = 45.0;
    let ops = mirror.update(&frame(&ctx, &mut m, vec![]));
    assert!(ops.iter().any(|o| matches!(o, DomOp::SetValue { value, .. } if value == "45")));
    assert!(!ops.iter().any(|o| matches!(o, DomOp::Create { .. } | DomOp::Remove { .. })));

    m.show_extra = true;
    let ops = mirror.update(&frame(&ctx, &mut m, vec![]));
    let extra = find(&mirror, &ops, Tag::Span, "extra");
    assert!(
        ops.iter()
            .any(|o| matches!(o, DomOp::SetChildren { children, .. } if children.contains(&extra))),
        "the new label is placed in a container: {ops:#?}"
    );
    m.show_extra = false;
    let ops = mirror.update(&frame(&ctx, &mut m, vec![]));
    assert!(ops.contains(&DomOp::Remove { id: extra }), "{ops:#?}");
    assert!(mirror.element(extra).is_none());
}

#[test]
fn egui_focus_is_reported_and_follows_tab() {
    let (ctx, mut m, mut mirror, _) = start(Model::default());
    let tab = egui::Event::Key {
        key: egui::Key::Tab,
        physical_key: None,
        pressed: true,
        repeat: false,
        modifiers: egui::Modifiers::NONE,
    };
    frame(&ctx, &mut m, vec![tab]);
    let ops = mirror.update(&frame(&ctx, &mut m, vec![]));
    let focused = ops.iter().find_map(|o| match o {
        DomOp::SetFocus { id } => Some(*id),
        _ => None,
    });
    let id = focused.flatten().expect("Tab focuses a widget");
    assert_eq!(mirror.element(id).map(|e| e.tag), Some(Tag::Button), "the first is Pause");
}

#[test]
fn dom_events_become_action_requests_and_bad_input_is_dropped() {
    let (_ctx, _m, mirror, ops) = start(Model::default());
    let slider = find(&mirror, &ops, Tag::Input, "Inclination");
    let button = find(&mirror, &ops, Tag::Button, "Pause");
    let label = find(&mirror, &ops, Tag::Span, "STATE: steady");

    let r = mirror.action(slider, &DomEvent::Input(" 60 ".into())).expect("a number");
    assert_eq!(r.action, egui::accesskit::Action::SetValue);
    assert_eq!(r.data, Some(egui::accesskit::ActionData::NumericValue(60.0)));
    for bad in ["", "abc", "NaN", "inf", "1e999"] {
        assert_eq!(mirror.action(slider, &DomEvent::Input(bad.into())), None, "{bad:?}");
    }
    assert_eq!(
        mirror.action(button, &DomEvent::Click).map(|r| r.action),
        Some(egui::accesskit::Action::Click)
    );
    assert_eq!(mirror.action(label, &DomEvent::Input("x".into())), None, "a label takes no value");
    assert_eq!(mirror.action(NodeId(u64::MAX), &DomEvent::Click), None, "an unknown node");
}

#[test]
fn malformed_trees_do_not_panic() {
    let mut mirror = Mirror::new("a11y-");
    let (root, a, b) = (NodeId(1), NodeId(2), NodeId(3));
    let mut r = Node::new(Role::Window);
    r.set_children(vec![a, a, NodeId(99)]);
    let mut na = Node::new(Role::Button);
    na.set_children(vec![b]);
    let mut nb = Node::new(Role::GenericContainer);
    nb.set_children(vec![root, a]);
    let update = TreeUpdate {
        nodes: vec![(root, r), (a, na), (b, nb)],
        tree: Some(TreeInfo::new(root)),
        tree_id: TreeId::ROOT,
        focus: NodeId(42),
    };
    let ops = mirror.update(&update);
    assert_eq!(mirror.len(), 2, "a cycle and a repeated or missing child are taken once: {ops:#?}");
    // An update without a tree and an unknown root change nothing.
    let empty = TreeUpdate { nodes: vec![], tree: None, tree_id: TreeId::ROOT, focus: root };
    assert_eq!(mirror.update(&empty), vec![]);
    let mut fresh = Mirror::new("x");
    assert_eq!(fresh.update(&empty), vec![]);
    assert!(fresh.is_empty());
}

#[test]
fn the_plugin_drives_widgets_from_dom_events() {
    let ctx = egui::Context::default();
    let rec = Recorder::default();
    ctx.add_plugin(DomA11yPlugin::new(rec.clone()));
    let mut m = Model::default();
    let run = |m: &mut Model| {
        let out = ctx.run_ui(egui::RawInput::default(), |u| ui(u, m));
        assert!(out.platform_output.accesskit_update.is_some(), "left for other consumers");
        out.drop_without_applying_deltas();
    };
    run(&mut m);
    run(&mut m);
    let ops = rec.ops();
    let mirror_of = |tag, name: &str| {
        let p = ctx.plugin::<DomA11yPlugin>();
        let guard = p.lock();
        let id = find(guard.mirror(), &ops, tag, name);
        guard.mirror().dom_id(id)
    };
    let (button, slider, text) = (
        mirror_of(Tag::Button, "Pause"),
        mirror_of(Tag::Input, "Inclination"),
        ops.iter()
            .find_map(|o| match o {
                DomOp::SetAttr { id, name: "type", value } if value == "text" => Some(*id),
                _ => None,
            })
            .map(|id| format!("a11y-{}", id.0))
            .expect("a text field"),
    );
    for (id, event) in [
        (button.as_str(), DomEvent::Click),
        (slider.as_str(), DomEvent::Input("72".into())),
        (text.as_str(), DomEvent::Input("hello".into())),
        ("a11y-12345", DomEvent::Click),
        ("not-ours", DomEvent::Click),
    ] {
        rec.push_event(id, event);
    }
    run(&mut m);
    run(&mut m);
    assert_eq!(m.clicks, 1, "the click pressed the button");
    assert_eq!(m.value, 72.0, "the input set the slider");
    assert_eq!(m.text, "hello", "the input set the text");

    DomA11yPlugin::announce(&ctx, "State now: whirl");
    assert_eq!(rec.said(), vec!["State now: whirl".to_owned()]);
    DomA11yPlugin::announce(&egui::Context::default(), "nobody hears this");
}

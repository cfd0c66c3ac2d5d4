//! The thin web layer (feature `web`): a [`Host`] that carries out the [`DomOp`]s on real
//! elements over the canvas and reports what happens to them.
//!
//! - The mirror's root is a `<div data-egui-dom-a11y>` placed right after the canvas, kept
//!   over the canvas's box (`position: fixed`, its client rect read every frame that changes
//!   something), transparent (`opacity: 0`) and `pointer-events: none`, so the mouse and touch
//!   still reach the canvas and nothing shows, while every element keeps real bounds (a
//!   screen reader's highlight and touch exploration land on the widget under it).
//! - Events are delegated to the root: `click`, `input`, `change` and `focusin` become
//!   [`DomEvent`]s for the element's node, and egui is asked to repaint to take them.
//! - Focus: the canvas keeps the DOM focus while the keyboard drives egui (Tab, arrows,
//!   Enter on the canvas, all handled by egui as before); it carries `role="application"` and
//!   `aria-activedescendant` naming the element of egui's focused widget, so a screen reader
//!   follows egui's focus. When assistive technology moves the DOM focus onto a mirrored
//!   element itself (a screen reader's browse mode entering a slider, say), the focus stays
//!   there: the element's native keyboard behaviour (arrows on a range input, Enter or Space
//!   on a button) produces the DOM events above, egui is told the widget is focused, and
//!   later egui focus changes move the DOM focus with them.
//! - The polite live region is a separate visually hidden `<div aria-live="polite">` after the
//!   root; [`Host::announce`] replaces its text.

use std::cell::RefCell;
use std::collections::HashMap;
use std::rc::Rc;

use egui::accesskit::NodeId;
use wasm_bindgen::JsCast;
use wasm_bindgen::prelude::*;
use web_sys::{Document, Element, HtmlElement, HtmlInputElement, HtmlTextAreaElement};

use crate::mirror::{DomEvent, DomOp, Mirror};
use crate::plugin::{DomA11yPlugin, Host};

/// The CSS of the mirror: every element absolutely placed, transparent, not hit by the
/// pointer, text clipped to its box.
const STYLE: &str = "\
[data-egui-dom-a11y]{position:fixed;left:0;top:0;width:0;height:0;opacity:0;\
pointer-events:none;overflow:hidden;z-index:0}\
[data-egui-dom-a11y] *{position:absolute;margin:0;padding:0;border:0;box-sizing:border-box;\
background:transparent;color:transparent;font:12px sans-serif;white-space:pre;\
overflow:hidden;pointer-events:none;min-width:0;min-height:0}\
[data-egui-dom-a11y] div{overflow:visible}\
[data-egui-dom-a11y-live]{position:fixed;width:1px;height:1px;overflow:hidden;\
clip-path:inset(50%);white-space:nowrap;left:0;top:0}";

type Events = Rc<RefCell<Vec<(String, DomEvent)>>>;

/// The DOM side, kept on the page's thread.
struct Dom {
    document: Document,
    canvas: HtmlElement,
    style: HtmlElement,
    root: HtmlElement,
    live: HtmlElement,
    elements: HashMap<NodeId, Element>,
    events: Events,
    /// The last canvas box the root was placed on.
    placed: (f64, f64, f64, f64),
    _listeners: Vec<Closure<dyn FnMut(web_sys::Event)>>,
}

thread_local! {
    static DOM: RefCell<Option<Dom>> = const { RefCell::new(None) };
}

/// A [`Host`] on the page: mirrors into the DOM next to the canvas with id `canvas_id`.
#[derive(Debug)]
pub struct WebHost {
    canvas_id: String,
}

impl WebHost {
    /// A host for the canvas with this id.
    pub fn new(canvas_id: &str) -> Self {
        Self { canvas_id: canvas_id.to_owned() }
    }
}

fn html(document: &Document, tag: &str) -> Option<HtmlElement> {
    document.create_element(tag).ok()?.dyn_into::<HtmlElement>().ok()
}

/// The id of the mirrored element an event happened on (its target or an ancestor).
fn target_id(event: &web_sys::Event) -> Option<(String, Element)> {
    let target = event.target()?.dyn_into::<Element>().ok()?;
    let el = target.closest(&format!("[id^=\"{}\"]", DomA11yPlugin::ID_PREFIX)).ok()??;
    Some((el.id(), el))
}

/// The `value` of an `<input>` or `<textarea>`.
fn value_of(el: &Element) -> Option<String> {
    if let Some(i) = el.dyn_ref::<HtmlInputElement>() {
        return Some(i.value());
    }
    el.dyn_ref::<HtmlTextAreaElement>().map(HtmlTextAreaElement::value)
}

impl Dom {
    fn mount(canvas_id: &str, ctx: &egui::Context) -> Option<Self> {
        let document = web_sys::window()?.document()?;
        let canvas = document.get_element_by_id(canvas_id)?.dyn_into::<HtmlElement>().ok()?;
        let parent = canvas.parent_node()?;
        let style = html(&document, "style")?;
        style.set_text_content(Some(STYLE));
        let root = html(&document, "div")?;
        root.set_attribute("data-egui-dom-a11y", "").ok()?;
        let live = html(&document, "div")?;
        live.set_attribute("data-egui-dom-a11y-live", "").ok()?;
        live.set_attribute("aria-live", "polite").ok()?;
        live.set_attribute("aria-atomic", "true").ok()?;
        let next = canvas.next_sibling();
        for n in [&style, &root, &live] {
            parent.insert_before(n, next.as_ref()).ok()?;
        }
        if !canvas.has_attribute("role") {
            canvas.set_attribute("role", "application").ok()?;
        }
        let events: Events = Rc::default();
        let mut listeners = Vec::new();
        for name in ["click", "input", "change", "focusin"] {
            let (events, ctx) = (events.clone(), ctx.clone());
            let f = Closure::<dyn FnMut(web_sys::Event)>::new(move |e: web_sys::Event| {
                let Some((id, el)) = target_id(&e) else { return };
                let event = match e.type_().as_str() {
                    "click" => DomEvent::Click,
                    "focusin" => DomEvent::Focus,
                    _ => match value_of(&el) {
                        Some(v) => DomEvent::Input(v),
                        None => return,
                    },
                };
                events.borrow_mut().push((id, event));
                ctx.request_repaint();
            });
            root.add_event_listener_with_callback(name, f.as_ref().unchecked_ref()).ok()?;
            listeners.push(f);
        }
        Some(Self {
            document,
            canvas,
            style,
            root,
            live,
            elements: HashMap::new(),
            events,
            placed: (f64::NAN, 0.0, 0.0, 0.0),
            _listeners: listeners,
        })
    }

    /// Keep the root over the canvas's box.
    fn place_root(&mut self) {
        let r = self.canvas.get_bounding_client_rect();
        let now = (r.left(), r.top(), r.width(), r.height());
        if now != self.placed {
            self.placed = now;
            let s = self.root.style();
            for (k, v) in [("left", now.0), ("top", now.1), ("width", now.2), ("height", now.3)] {
                let _ = s.set_property(k, &format!("{v}px"));
            }
        }
    }

    fn has_focus(&self) -> bool {
        self.document.active_element().is_some_and(|a| self.root.contains(Some(&a)))
    }

    fn apply(&mut self, mirror: &Mirror, ops: &[DomOp]) {
        self.place_root();
        let dpr = web_sys::window().map_or(1.0, |w| w.device_pixel_ratio()).max(0.1);
        for op in ops {
            self.apply_one(mirror, op, dpr);
        }
    }

    fn apply_one(&mut self, mirror: &Mirror, op: &DomOp, dpr: f64) {
        let el = |id: &NodeId| self.elements.get(id);
        match op {
            DomOp::Create { id, tag } => {
                if let Ok(e) = self.document.create_element(tag.name()) {
                    e.set_id(&mirror.dom_id(*id));
                    self.elements.insert(*id, e);
                }
            }
            DomOp::Remove { id } => {
                if let Some(e) = self.elements.remove(id) {
                    e.remove();
                }
            }
            DomOp::SetAttr { id, name, value } => {
                if let Some(e) = el(id) {
                    let _ = e.set_attribute(name, value);
                }
            }
            DomOp::RemoveAttr { id, name } => {
                if let Some(e) = el(id) {
                    let _ = e.remove_attribute(name);
                }
            }
            DomOp::SetText { id, text } => {
                if let Some(e) = el(id) {
                    e.set_text_content(Some(text));
                }
            }
            DomOp::SetValue { id, value } => {
                if let Some(e) = el(id) {
                    if let Some(i) = e.dyn_ref::<HtmlInputElement>() {
                        i.set_value(value);
                    } else if let Some(t) = e.dyn_ref::<HtmlTextAreaElement>() {
                        t.set_value(value);
                    }
                }
            }
            DomOp::SetChecked { id, checked } => {
                if let Some(i) = el(id).and_then(|e| e.dyn_ref::<HtmlInputElement>()) {
                    i.set_checked(*checked);
                }
            }
            DomOp::SetBounds { id, rect } => {
                if let Some(h) = el(id).and_then(|e| e.dyn_ref::<HtmlElement>()) {
                    let r = rect.map_or((0.0, 0.0, 0.0, 0.0), |r| {
                        (r.x0 / dpr, r.y0 / dpr, r.width() / dpr, r.height() / dpr)
                    });
                    let s = h.style();
                    for (k, v) in [("left", r.0), ("top", r.1), ("width", r.2), ("height", r.3)] {
                        let _ = s.set_property(k, &format!("{v:.1}px"));
                    }
                }
            }
            DomOp::SetChildren { parent, children } => {
                let p: &Element = match parent {
                    None => &self.root,
                    Some(id) => match el(id) {
                        Some(p) => p,
                        None => return,
                    },
                };
                for c in children {
                    if let Some(c) = el(c) {
                        let _ = p.append_child(c);
                    }
                }
            }
            DomOp::SetFocus { id } => {
                let target = id.and_then(|id| el(&id).map(|e| (mirror.dom_id(id), e.clone())));
                match &target {
                    Some((dom_id, _)) => {
                        let _ = self.canvas.set_attribute("aria-activedescendant", dom_id);
                    }
                    None => {
                        let _ = self.canvas.remove_attribute("aria-activedescendant");
                    }
                }
                // The DOM focus follows egui's only while it is already on the mirror.
                if self.has_focus()
                    && let Some((_, e)) = target
                    && let Some(h) = e.dyn_ref::<HtmlElement>()
                {
                    let _ = h.focus();
                }
            }
        }
    }
}

/// Take the mirror out of the page (e.g. when the app has stopped and its canvas is replaced
/// by a message): its elements, the live region and the canvas's attributes go; later
/// operations do nothing.
pub fn unmount() {
    if let Some(dom) = DOM.with(|d| d.borrow_mut().take()) {
        for el in [&dom.style, &dom.root, &dom.live] {
            el.remove();
        }
        let _ = dom.canvas.remove_attribute("aria-activedescendant");
    }
}

impl Host for WebHost {
    fn setup(&mut self, ctx: &egui::Context) {
        let dom = Dom::mount(&self.canvas_id, ctx);
        if dom.is_none() {
            log::warn!("egui-dom-a11y: no canvas #{} to mirror over", self.canvas_id);
        }
        DOM.with(|d| *d.borrow_mut() = dom);
    }

    fn apply(&mut self, mirror: &Mirror, ops: &[DomOp]) {
        DOM.with(|d| {
            if let Some(dom) = d.borrow_mut().as_mut() {
                dom.apply(mirror, ops);
            }
        });
    }

    fn take_events(&mut self) -> Vec<(String, DomEvent)> {
        DOM.with(|d| d.borrow().as_ref().map(|dom| dom.events.take()).unwrap_or_default())
    }

    fn has_focus(&self) -> bool {
        DOM.with(|d| d.borrow().as_ref().is_some_and(Dom::has_focus))
    }

    fn announce(&mut self, text: &str) {
        DOM.with(|d| {
            if let Some(dom) = d.borrow().as_ref() {
                dom.live.set_text_content(Some(text));
            }
        });
    }
}

//! The pure core: AccessKit tree updates in, DOM operations out ([`Mirror::update`]); DOM
//! events in, AccessKit action requests out ([`Mirror::action`]). No DOM here, so all of it is
//! tested natively; the web layer only carries out the [`DomOp`]s.

use std::collections::{HashMap, HashSet};

use egui::accesskit::{
    Action, ActionData, ActionRequest, Affine, Node, NodeId, Rect, Role, TreeId, TreeUpdate,
};

use crate::element::{Element, Tag, ValueKind, element, tag_of};

/// One change to the mirrored DOM. Ids are AccessKit node ids; the web layer names the
/// element of node `id` [`Mirror::dom_id`].
#[derive(Clone, Debug, PartialEq)]
pub enum DomOp {
    /// Create the (detached) element of `id`.
    Create {
        /// The node.
        id: NodeId,
        /// Its element's tag.
        tag: Tag,
    },
    /// Remove the element of `id` from the DOM and forget it.
    Remove {
        /// The node.
        id: NodeId,
    },
    /// Set an attribute.
    SetAttr {
        /// The node.
        id: NodeId,
        /// The attribute.
        name: &'static str,
        /// Its text.
        value: String,
    },
    /// Remove an attribute.
    RemoveAttr {
        /// The node.
        id: NodeId,
        /// The attribute.
        name: &'static str,
    },
    /// Set the element's text content (only on leaf elements: it replaces the children).
    SetText {
        /// The node.
        id: NodeId,
        /// The text.
        text: String,
    },
    /// Set the `value` property of an `<input>` or `<textarea>`.
    SetValue {
        /// The node.
        id: NodeId,
        /// The value as text.
        value: String,
    },
    /// Set the `checked` property of a check box or radio button.
    SetChecked {
        /// The node.
        id: NodeId,
        /// Checked or not.
        checked: bool,
    },
    /// Place the element: `rect` is relative to its DOM parent's origin, in the tree's
    /// coordinates (divide by the device pixel ratio for CSS pixels). `None`: no bounds known
    /// (the element is put at its parent's origin with no size).
    SetBounds {
        /// The node.
        id: NodeId,
        /// Where, relative to the parent.
        rect: Option<Rect>,
    },
    /// Make these elements, in this order, the children of `parent` (`None`: the mirror's
    /// own root element). Children that were elsewhere move.
    SetChildren {
        /// The container.
        parent: Option<NodeId>,
        /// Its children in order.
        children: Vec<NodeId>,
    },
    /// The node the application has focused now (`None`: none, or the root).
    SetFocus {
        /// The focused node.
        id: Option<NodeId>,
    },
}

/// Something that happened to a mirrored element in the DOM (what assistive technology, or
/// the keyboard on a mirrored element, did).
#[derive(Clone, Debug, PartialEq)]
pub enum DomEvent {
    /// `click` (also Enter or Space on a `<button>`).
    Click,
    /// `focus`: the element got the DOM focus.
    Focus,
    /// `input` or `change` with the element's `value` now.
    Input(String),
}

/// What the DOM has for one node.
#[derive(Clone, Debug, PartialEq)]
struct Shown {
    element: Element,
    /// Relative to the DOM parent's origin.
    rel: Option<Rect>,
    /// Where its children are measured from (absolute).
    origin: (f64, f64),
    /// The DOM children of a container (empty for a leaf).
    children: Vec<NodeId>,
}

/// Keeps a DOM mirror in step with an AccessKit tree.
#[derive(Debug)]
pub struct Mirror {
    prefix: String,
    nodes: HashMap<NodeId, Node>,
    root: Option<NodeId>,
    focus: Option<NodeId>,
    shown: HashMap<NodeId, Shown>,
    root_children: Vec<NodeId>,
    shown_focus: Option<NodeId>,
}

/// Everything the walk from the root found this frame.
#[derive(Default)]
struct Walk {
    order: Vec<NodeId>,
    next: HashMap<NodeId, Shown>,
    root_children: Vec<NodeId>,
}

impl Mirror {
    /// A mirror whose elements get DOM ids `prefix` + the node id.
    pub fn new(prefix: &str) -> Self {
        Self {
            prefix: prefix.to_owned(),
            nodes: HashMap::new(),
            root: None,
            focus: None,
            shown: HashMap::new(),
            root_children: Vec::new(),
            shown_focus: None,
        }
    }

    /// The DOM id of the element of `id`.
    pub fn dom_id(&self, id: NodeId) -> String {
        format!("{}{}", self.prefix, id.0)
    }

    /// The node whose element has DOM id `dom_id`, if it is one of ours.
    pub fn node_of(&self, dom_id: &str) -> Option<NodeId> {
        let n: u64 = dom_id.strip_prefix(&self.prefix)?.parse().ok()?;
        self.shown.contains_key(&NodeId(n)).then_some(NodeId(n))
    }

    /// How many elements the mirror shows now.
    pub fn len(&self) -> usize {
        self.shown.len()
    }

    /// Whether the mirror shows nothing.
    pub fn is_empty(&self) -> bool {
        self.shown.is_empty()
    }

    /// The element shown for `id`, if any.
    pub fn element(&self, id: NodeId) -> Option<&Element> {
        self.shown.get(&id).map(|s| &s.element)
    }

    /// Apply a tree update (full or incremental, as AccessKit defines them: listed nodes are
    /// new or replaced, nodes no longer reachable from the root are gone) and return the DOM
    /// operations that bring the mirror in step: creations and changed properties first (in
    /// tree order), then the child lists that changed (parents before children), then the
    /// removals, then the focus.
    pub fn update(&mut self, update: &TreeUpdate) -> Vec<DomOp> {
        if let Some(tree) = &update.tree {
            self.root = Some(tree.root);
        }
        for (id, node) in &update.nodes {
            self.nodes.insert(*id, node.clone());
        }
        self.focus = Some(update.focus);
        let walk = self.walk();
        self.nodes.retain(|id, _| walk.next.contains_key(id) || Some(*id) == self.root);
        let mut ops = Vec::new();
        let mut fresh = HashSet::new();
        for id in &walk.order {
            let new = &walk.next[id];
            match self.shown.get(id) {
                Some(old) if old.element.tag == new.element.tag => diff(*id, old, new, &mut ops),
                old => {
                    if old.is_some() {
                        ops.push(DomOp::Remove { id: *id });
                    }
                    fresh.insert(*id);
                    ops.push(DomOp::Create { id: *id, tag: new.element.tag });
                    diff(*id, &blank(new.element.tag), new, &mut ops);
                }
            }
        }
        let moved = |list: &[NodeId]| list.iter().any(|c| fresh.contains(c));
        if walk.root_children != self.root_children || moved(&walk.root_children) {
            ops.push(DomOp::SetChildren { parent: None, children: walk.root_children.clone() });
        }
        for id in &walk.order {
            let new = &walk.next[id];
            let old_children = self.shown.get(id).map(|s| s.children.as_slice());
            let changed = fresh.contains(id) && !new.children.is_empty()
                || old_children.is_some_and(|c| c != new.children.as_slice())
                || moved(&new.children);
            if changed && new.element.tag == Tag::Div {
                ops.push(DomOp::SetChildren { parent: Some(*id), children: new.children.clone() });
            }
        }
        let mut gone: Vec<NodeId> =
            self.shown.keys().filter(|id| !walk.next.contains_key(id)).copied().collect();
        gone.sort_by_key(|id| id.0);
        ops.extend(gone.into_iter().map(|id| DomOp::Remove { id }));
        let focus = self.focus.filter(|f| Some(*f) != self.root && walk.next.contains_key(f));
        if focus != self.shown_focus || focus.is_some_and(|f| fresh.contains(&f)) {
            ops.push(DomOp::SetFocus { id: focus });
            self.shown_focus = focus;
        }
        self.shown = walk.next;
        self.root_children = walk.root_children;
        ops
    }

    /// Walk the tree from the root in order: each node's element, its place and its DOM
    /// children. A node reached twice (a malformed tree) is taken once, where first met.
    fn walk(&self) -> Walk {
        let mut walk = Walk::default();
        let Some(root) = self.root.and_then(|r| self.nodes.get(&r).map(|n| (r, n))) else {
            return walk;
        };
        let to_root = root.1.transform().copied().unwrap_or(Affine::IDENTITY);
        let origin = root
            .1
            .bounds()
            .map(|b| to_root.transform_rect_bbox(b))
            .map_or((0.0, 0.0), |r| (r.x0, r.y0));
        let mut seen = HashSet::from([root.0]);
        let mut list = Vec::new();
        self.visit(root.1, to_root, origin, &mut seen, &mut walk, &mut list);
        walk.root_children = list;
        walk
    }

    /// Visit the children of `parent` (whose descendants live in the container whose child
    /// list is `list` and whose origin is `origin`), recording each child in `walk`.
    fn visit(
        &self,
        parent: &Node,
        to_root: Affine,
        origin: (f64, f64),
        seen: &mut HashSet<NodeId>,
        walk: &mut Walk,
        list: &mut Vec<NodeId>,
    ) {
        // The text runs of a label or a text field are its text already.
        let parent_has_text = !matches!(parent.role(), Role::Window | Role::GenericContainer)
            && tag_of(parent.role()).is_leaf();
        for &id in parent.children() {
            let Some(node) = self.nodes.get(&id) else { continue };
            if node.role() == Role::TextRun && parent_has_text || !seen.insert(id) {
                continue;
            }
            let mut el = element(node, to_root);
            let labels: Vec<&str> = node
                .labelled_by()
                .iter()
                .filter_map(|l| self.nodes.get(l))
                .filter_map(|n| n.value().or(n.label()))
                .collect();
            el.name_if_unnamed(labels.join(" "));
            let rel = el.rect.map(|r| {
                Rect::new(r.x0 - origin.0, r.y0 - origin.1, r.x1 - origin.0, r.y1 - origin.1)
            });
            let own_origin = el.rect.map_or(origin, |r| (r.x0, r.y0));
            let child_transform = to_root * node.transform().copied().unwrap_or(Affine::IDENTITY);
            list.push(id);
            walk.order.push(id);
            let leaf = el.tag.is_leaf();
            walk.next
                .insert(id, Shown { element: el, rel, origin: own_origin, children: Vec::new() });
            if leaf {
                // The children of a leaf follow it in the same container.
                self.visit(node, child_transform, origin, seen, walk, list);
            } else {
                let mut children = Vec::new();
                self.visit(node, child_transform, own_origin, seen, walk, &mut children);
                if let Some(s) = walk.next.get_mut(&id) {
                    s.children = children;
                }
            }
        }
    }

    /// The action request a DOM event on the element of `id` stands for, if the node takes it:
    /// a click → `Click`, a focus → `Focus`, an input → `SetValue` (a number for sliders and
    /// spin buttons: text that is not a finite number is dropped).
    pub fn action(&self, id: NodeId, event: &DomEvent) -> Option<ActionRequest> {
        let el = &self.shown.get(&id)?.element;
        let (action, data) = match event {
            DomEvent::Click if el.clickable => (Action::Click, None),
            DomEvent::Focus if el.focusable => (Action::Focus, None),
            DomEvent::Input(text) => match el.value_kind? {
                ValueKind::Numeric => {
                    let v: f64 = text.trim().parse().ok().filter(|v: &f64| v.is_finite())?;
                    (Action::SetValue, Some(ActionData::NumericValue(v)))
                }
                ValueKind::Text => {
                    (Action::SetValue, Some(ActionData::Value(text.as_str().into())))
                }
            },
            _ => return None,
        };
        Some(ActionRequest { action, target_tree: TreeId::ROOT, target_node: id, data })
    }
}

/// What a freshly created element has: nothing.
fn blank(tag: Tag) -> Shown {
    Shown {
        element: Element {
            tag,
            attrs: Vec::new(),
            text: None,
            value: None,
            checked: None,
            rect: None,
            value_kind: None,
            clickable: false,
            focusable: false,
        },
        rel: Some(Rect::new(f64::NAN, 0.0, 0.0, 0.0)),
        origin: (0.0, 0.0),
        children: Vec::new(),
    }
}

/// The operations that turn `old` into `new` (both of node `id`, same tag).
fn diff(id: NodeId, old: &Shown, new: &Shown, ops: &mut Vec<DomOp>) {
    let (o, n) = (&old.element, &new.element);
    for (name, value) in &n.attrs {
        if !o.attrs.iter().any(|(k, v)| k == name && v == value) {
            ops.push(DomOp::SetAttr { id, name, value: value.clone() });
        }
    }
    for (name, _) in &o.attrs {
        if !n.attrs.iter().any(|(k, _)| k == name) {
            ops.push(DomOp::RemoveAttr { id, name });
        }
    }
    if n.text != o.text {
        ops.push(DomOp::SetText { id, text: n.text.clone().unwrap_or_default() });
    }
    if let Some(v) = n.value.as_ref().filter(|_| n.value != o.value) {
        ops.push(DomOp::SetValue { id, value: v.clone() });
    }
    if let Some(c) = n.checked.filter(|_| n.checked != o.checked) {
        ops.push(DomOp::SetChecked { id, checked: c });
    }
    // NaN in the blank's rect makes a fresh element always placed.
    let same = match (old.rel, new.rel) {
        (Some(a), Some(b)) => a == b,
        (None, None) => true,
        _ => false,
    };
    if !same {
        ops.push(DomOp::SetBounds { id, rect: new.rel });
    }
}

//! One AccessKit node as one DOM element: which tag, which ARIA attributes, which text or
//! value, where. Pure data, no DOM: [`element`] maps a node, [`Element`] is what the web layer
//! creates and [`crate::Mirror`] diffs from one frame to the next.

use egui::accesskit::{Action, Affine, Live, Node, Rect, Role, Toggled};

/// The HTML element a node becomes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Tag {
    /// `<div>`: containers and every role without a native element (with an ARIA `role`).
    Div,
    /// `<span>`: a text label (its text is the element's text).
    Span,
    /// `<button>`: buttons, toggle buttons, combo boxes, menu items, tabs.
    Button,
    /// `<input>`: sliders (`type=range`), spin buttons (`type=number`), check boxes, radio
    /// buttons and single-line text fields.
    Input,
    /// `<textarea>`: a multi-line text field.
    TextArea,
}

impl Tag {
    /// The tag name for `document.createElement`.
    pub fn name(self) -> &'static str {
        match self {
            Tag::Div => "div",
            Tag::Span => "span",
            Tag::Button => "button",
            Tag::Input => "input",
            Tag::TextArea => "textarea",
        }
    }

    /// An element that holds no child elements: its text (a label, a button's name) or its
    /// native content (an input) would be wrong with elements inside. The children of such a
    /// node are placed after it in its container instead.
    pub fn is_leaf(self) -> bool {
        !matches!(self, Tag::Div)
    }
}

/// What text a DOM `input` event on the element carries, and so which action it becomes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ValueKind {
    /// A number (a slider, a spin button): `SetValue` with `NumericValue`.
    Numeric,
    /// Text (a text field): `SetValue` with `Value`.
    Text,
}

/// One node as a DOM element.
#[derive(Clone, Debug, PartialEq)]
pub struct Element {
    /// The element's tag.
    pub tag: Tag,
    /// Its attributes, sorted by name (the `id` is not among them: the web layer sets it from
    /// the node id).
    pub attrs: Vec<(&'static str, String)>,
    /// Its text content (labels, buttons), or `None` to leave it without text.
    pub text: Option<String>,
    /// The live `value` property of an `<input>` or `<textarea>`.
    pub value: Option<String>,
    /// The live `checked` property of a check box or radio button.
    pub checked: Option<bool>,
    /// Where the node is, in the tree's coordinates (physical pixels for egui: its root
    /// carries the pixels-per-point scale), with every ancestor's transform applied.
    pub rect: Option<Rect>,
    /// What an `input` event on it means, if it takes a value.
    pub value_kind: Option<ValueKind>,
    /// It takes the `Click` action (a DOM `click` becomes one).
    pub clickable: bool,
    /// It takes the `Focus` action (a DOM `focus` becomes one).
    pub focusable: bool,
}

impl Element {
    /// The accessible name it has of its own: `aria-label`, or the text of a label or of a
    /// button (not of a combo box, whose text is its value).
    pub fn name(&self) -> Option<&str> {
        let attr =
            |name: &str| self.attrs.iter().find(|(k, _)| *k == name).map(|(_, v)| v.as_str());
        let by_content = matches!(self.tag, Tag::Span | Tag::Button) && attr("role").is_none();
        let text = self.text.as_deref().filter(|_| by_content);
        attr("aria-label").or(text).filter(|s| !s.is_empty())
    }

    /// Name it `name` when it has no name of its own (a control named by a label next to it,
    /// AccessKit's `labelled_by`).
    pub fn name_if_unnamed(&mut self, name: String) {
        if self.name().is_some() || name.is_empty() {
            return;
        }
        if matches!(self.tag, Tag::Span | Tag::Button) && self.text.is_none() {
            self.text = Some(name);
        } else {
            self.attrs.push(("aria-label", name));
            self.attrs.sort_by_key(|(k, _)| *k);
        }
    }
}

/// The tag of a node of this role.
pub fn tag_of(role: Role) -> Tag {
    role_map(role).0
}

/// Tag, ARIA role and `<input>` type of an AccessKit role.
fn role_map(role: Role) -> (Tag, Option<&'static str>, Option<&'static str>) {
    use Role as R;
    match role {
        R::Button | R::DefaultButton | R::DisclosureTriangle => (Tag::Button, None, None),
        R::ComboBox | R::EditableComboBox => (Tag::Button, Some("combobox"), None),
        R::MenuItem | R::MenuListOption => (Tag::Button, Some("menuitem"), None),
        R::MenuItemCheckBox => (Tag::Button, Some("menuitemcheckbox"), None),
        R::MenuItemRadio => (Tag::Button, Some("menuitemradio"), None),
        R::Tab => (Tag::Button, Some("tab"), None),
        R::CheckBox => (Tag::Input, None, Some("checkbox")),
        R::Switch => (Tag::Input, Some("switch"), Some("checkbox")),
        R::RadioButton => (Tag::Input, None, Some("radio")),
        R::Slider => (Tag::Input, None, Some("range")),
        R::SpinButton => (Tag::Input, None, Some("number")),
        R::TextInput | R::DateInput | R::DateTimeInput | R::TimeInput => {
            (Tag::Input, None, Some("text"))
        }
        R::SearchInput => (Tag::Input, None, Some("search")),
        R::EmailInput => (Tag::Input, None, Some("email")),
        R::UrlInput => (Tag::Input, None, Some("url")),
        R::PhoneNumberInput => (Tag::Input, None, Some("tel")),
        R::NumberInput => (Tag::Input, None, Some("number")),
        R::PasswordInput => (Tag::Input, None, Some("password")),
        R::MultilineTextInput => (Tag::TextArea, None, None),
        R::Label | R::TextRun => (Tag::Span, None, None),
        _ => (Tag::Div, div_role(role), None),
    }
}

/// The ARIA role of a node mirrored as a `<div>` (`None`: a generic container).
fn div_role(role: Role) -> Option<&'static str> {
    use Role as R;
    Some(match role {
        R::Heading => "heading",
        R::Link => "link",
        R::Image | R::Canvas => "img",
        R::ProgressIndicator => "progressbar",
        R::Meter => "meter",
        R::Window | R::Dialog => "dialog",
        R::AlertDialog => "alertdialog",
        R::Alert => "alert",
        R::Status => "status",
        R::Log => "log",
        R::Timer => "timer",
        R::Tooltip => "tooltip",
        R::Menu | R::MenuListPopup => "menu",
        R::MenuBar => "menubar",
        R::ListBox => "listbox",
        R::ListBoxOption => "option",
        R::List => "list",
        R::ListItem => "listitem",
        R::TabList => "tablist",
        R::TabPanel => "tabpanel",
        R::Group | R::RadioGroup => "group",
        R::Toolbar => "toolbar",
        R::Table | R::Grid => "table",
        R::Row => "row",
        R::Cell | R::GridCell => "cell",
        R::ColumnHeader => "columnheader",
        R::RowHeader => "rowheader",
        R::Splitter => "separator",
        R::ScrollBar => "scrollbar",
        R::Tree => "tree",
        R::TreeItem => "treeitem",
        R::Article => "article",
        R::Region => "region",
        R::Navigation => "navigation",
        R::Main => "main",
        R::Banner => "banner",
        R::ContentInfo => "contentinfo",
        R::Complementary => "complementary",
        R::Form => "form",
        R::Note => "note",
        R::Figure => "figure",
        R::Math => "math",
        R::Term => "term",
        R::Definition => "definition",
        R::Paragraph => "paragraph",
        _ => return None,
    })
}

/// A number as attribute text: no trailing `.0`, nothing for a non-finite value.
pub fn number_text(v: f64) -> Option<String> {
    v.is_finite().then(|| {
        let s = format!("{v}");
        s.strip_suffix(".0").map(str::to_owned).unwrap_or(s)
    })
}

fn tristate(t: Toggled) -> &'static str {
    match t {
        Toggled::True => "true",
        Toggled::False => "false",
        Toggled::Mixed => "mixed",
    }
}

/// Map one node, with the accumulated transform of its ancestors, to its element.
pub fn element(node: &Node, to_root: Affine) -> Element {
    let role = node.role();
    let (tag, aria_role, input_type) = role_map(role);
    let mut attrs: Vec<(&'static str, String)> = Vec::new();
    let mut put = |k: &'static str, v: String| attrs.push((k, v));
    if let Some(r) = aria_role {
        put("role", r.to_owned());
    }
    if let Some(t) = input_type {
        put("type", t.to_owned());
    }
    if tag == Tag::Button {
        put("type", "button".to_owned());
    }
    let label = node.label().filter(|s| !s.is_empty());
    let value_text = node.value().filter(|s| !s.is_empty());
    let numeric = node.numeric_value().and_then(number_text);
    // The name: the text of a label or a button, `aria-label` otherwise.
    let mut text = None;
    match tag {
        Tag::Span => text = value_text.or(label).map(str::to_owned),
        Tag::Button => {
            // A combo box is named by its label and shows its value (the selected item).
            if aria_role == Some("combobox") {
                if let Some(l) = label {
                    put("aria-label", l.to_owned());
                }
                text = value_text.or(label).map(str::to_owned);
            } else {
                text = label.or(value_text).map(str::to_owned);
            }
        }
        Tag::Input | Tag::TextArea | Tag::Div => {
            if let Some(l) = label {
                put("aria-label", l.to_owned());
            }
        }
    }
    let value_kind = match (tag, input_type) {
        (Tag::Input, Some("range" | "number")) => Some(ValueKind::Numeric),
        (Tag::Input, Some("checkbox" | "radio")) => None,
        (Tag::Input | Tag::TextArea, _) => Some(ValueKind::Text),
        _ => None,
    };
    let mut value = None;
    match value_kind {
        Some(ValueKind::Numeric) => {
            for (k, v) in [("min", node.min_numeric_value()), ("max", node.max_numeric_value())] {
                if let Some(s) = v.and_then(number_text) {
                    put(k, s);
                }
            }
            put("step", node.numeric_value_step().and_then(number_text).unwrap_or("any".into()));
            if let Some(v) = value_text {
                put("aria-valuetext", v.to_owned());
            }
            value = numeric.clone();
        }
        Some(ValueKind::Text) => value = Some(node.value().unwrap_or_default().to_owned()),
        None => {}
    }
    if tag == Tag::Div && matches!(aria_role, Some("progressbar" | "meter" | "scrollbar")) {
        let range = [
            ("aria-valuenow", node.numeric_value()),
            ("aria-valuemin", node.min_numeric_value()),
            ("aria-valuemax", node.max_numeric_value()),
        ];
        for (k, v) in range {
            if let Some(s) = v.and_then(number_text) {
                put(k, s);
            }
        }
    }
    if tag == Tag::Div && value_text.is_some() && label.is_none() && node.children().is_empty() {
        // A leaf without a label but with a value (e.g. an image described by its value).
        put("aria-label", value_text.unwrap_or_default().to_owned());
    }
    let mut checked = None;
    if let Some(t) = node.toggled() {
        match (tag, input_type) {
            (Tag::Input, Some("checkbox" | "radio")) => {
                checked = Some(t == Toggled::True);
                if t == Toggled::Mixed {
                    put("aria-checked", "mixed".to_owned());
                }
            }
            (_, _) if matches!(aria_role, Some("menuitemcheckbox" | "menuitemradio")) => {
                put("aria-checked", tristate(t).to_owned());
            }
            (_, _) if matches!(aria_role, Some("option" | "tab")) => {
                put("aria-selected", (t == Toggled::True).to_string());
            }
            (Tag::Button, _) if aria_role.is_none() => put("aria-pressed", tristate(t).to_owned()),
            _ => {}
        }
    }
    if let Some(s) = node.is_selected() {
        put("aria-selected", s.to_string());
    }
    if let Some(e) = node.is_expanded() {
        put("aria-expanded", e.to_string());
    }
    if let Some(d) = node.description().filter(|s| !s.is_empty()) {
        put("aria-description", d.to_owned());
    }
    if let Some(p) = node.placeholder().filter(|s| !s.is_empty()) {
        put("placeholder", p.to_owned());
    }
    if let Some(k) = node.keyboard_shortcut().filter(|s| !s.is_empty()) {
        put("aria-keyshortcuts", k.to_owned());
    }
    if let Some(l) = node.level().filter(|_| aria_role == Some("heading")) {
        put("aria-level", l.to_string());
    }
    match node.live() {
        Some(Live::Polite) => put("aria-live", "polite".to_owned()),
        Some(Live::Assertive) => put("aria-live", "assertive".to_owned()),
        _ => {}
    }
    if node.is_modal() {
        put("aria-modal", "true".to_owned());
    }
    if node.is_hidden() {
        put("hidden", String::new());
    }
    let native_control = matches!(tag, Tag::Button | Tag::Input | Tag::TextArea);
    if node.is_disabled() {
        put(if native_control { "disabled" } else { "aria-disabled" }, "true".to_owned());
    }
    if node.is_read_only() && value_kind.is_some() {
        put("readonly", String::new());
    }
    let focusable = node.supports_action(Action::Focus);
    if focusable && !native_control {
        put("tabindex", "-1".to_owned());
    }
    attrs.sort_by_key(|(k, _)| *k);
    attrs.dedup_by_key(|(k, _)| *k);
    let own = to_root * node.transform().copied().unwrap_or(Affine::IDENTITY);
    let rect = node.bounds().map(|b| own.transform_rect_bbox(b));
    Element {
        tag,
        attrs,
        text,
        value,
        checked,
        rect,
        value_kind,
        clickable: node.supports_action(Action::Click),
        focusable,
    }
}

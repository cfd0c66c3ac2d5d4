//! The egui side: a [`egui::Plugin`] that turns AccessKit on, hands every frame's tree update
//! to a [`Mirror`] and its [`DomOp`]s to a [`Host`] (the DOM on the web, a recorder in
//! tests), and feeds what the host saw happen in the DOM back to egui as
//! [`egui::Event::AccessKitActionRequest`]s.

use egui::accesskit::NodeId;
use egui::mutex::Mutex;

use crate::mirror::{DomEvent, DomOp, Mirror};

/// Where the DOM operations go and the DOM events come from.
pub trait Host: Send + 'static {
    /// Called once when the plugin is added (the host may keep `ctx` to ask for a repaint
    /// when a DOM event arrives).
    fn setup(&mut self, ctx: &egui::Context);
    /// Carry out one frame's operations, in order.
    fn apply(&mut self, mirror: &Mirror, ops: &[DomOp]);
    /// The DOM events that arrived since the last call, by element id (as
    /// [`Mirror::dom_id`] made them).
    fn take_events(&mut self) -> Vec<(String, DomEvent)>;
    /// Whether a mirrored element has the DOM focus now (then the app counts as focused,
    /// although its canvas is not).
    fn has_focus(&self) -> bool;
    /// Say `text` in the polite live region.
    fn announce(&mut self, text: &str);
}

/// The plugin: register it with `ctx.add_plugin(DomA11yPlugin::new(host))`.
pub struct DomA11yPlugin {
    mirror: Mirror,
    host: Mutex<Box<dyn Host>>,
}

impl DomA11yPlugin {
    /// DOM ids of the mirrored elements start with this.
    pub const ID_PREFIX: &'static str = "a11y-";

    /// A plugin sending its operations to `host`.
    pub fn new(host: impl Host) -> Self {
        Self { mirror: Mirror::new(Self::ID_PREFIX), host: Mutex::new(Box::new(host)) }
    }

    /// The mirror (what the DOM shows).
    pub fn mirror(&self) -> &Mirror {
        &self.mirror
    }

    /// Say `text` through the polite live region of the plugin registered on `ctx`; nothing
    /// when none is.
    pub fn announce(ctx: &egui::Context, text: &str) {
        if let Some(p) = ctx.plugin_opt::<Self>() {
            p.lock().host.lock().announce(text);
        }
    }
}

impl egui::Plugin for DomA11yPlugin {
    fn debug_name(&self) -> &'static str {
        "egui_dom_a11y"
    }

    fn setup(&mut self, ctx: &egui::Context) {
        ctx.enable_accesskit();
        self.host.lock().setup(ctx);
    }

    fn input_hook(&mut self, _ctx: &egui::Context, input: &mut egui::RawInput) {
        let mut host = self.host.lock();
        if host.has_focus() {
            // The DOM focus is on a mirrored element, not on the canvas: egui is still the
            // focused app (its focus ring shows, its widgets take the actions).
            input.focused = true;
            input.events.retain(|e| !matches!(e, egui::Event::WindowFocused(false)));
        }
        for (dom_id, event) in host.take_events() {
            let request =
                self.mirror.node_of(&dom_id).and_then(|id: NodeId| self.mirror.action(id, &event));
            if let Some(r) = request {
                input.events.push(egui::Event::AccessKitActionRequest(r));
            }
        }
    }

    fn output_hook(&mut self, ctx: &egui::Context, output: &mut egui::FullOutput) {
        // A pass egui will discard and run again: wait for the one that is shown.
        if output.platform_output.requested_discard()
            && output.platform_output.num_completed_passes < ctx.options(|o| o.max_passes.get())
        {
            return;
        }
        // Read, not taken: another consumer (egui_kittest, a native adapter) may want it.
        if let Some(update) = &output.platform_output.accesskit_update {
            let ops = self.mirror.update(update);
            if !ops.is_empty() {
                self.host.lock().apply(&self.mirror, &ops);
            }
        }
    }
}

//! A well in the page's address: `?depth_m=4500` opens the app on that well's string, the
//! address keeps the well (not the `k_tors` and `j_bha` it derives), and a string set by hand
//! in the advanced panel is a custom one, whose address carries `k_tors` instead.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use downhole_app::app::Action;
use downhole_app::{AppOptions, DownholeApp};
use downhole_model::Well;
use egui_kittest::Harness;

fn harness(query: &str) -> Harness<'static, DownholeApp> {
    let query = query.to_owned();
    Harness::builder().with_size([1280.0, 720.0]).build_eframe(move |cc| {
        DownholeApp::new(
            &cc.egui_ctx,
            AppOptions { query, fixed_steps_per_frame: Some(10), ..Default::default() },
        )
    })
}

#[test]
fn the_address_carries_the_well_until_the_string_is_set_by_hand() {
    let mut h = harness("?preset=horizontal&depth_m=4500&bha_length_m=150");
    h.run_steps(2);
    let mut w = Well::default();
    w.set("depth_m", 4500.0).unwrap();
    w.set("bha_length_m", 150.0).unwrap();
    assert!(h.state().session().notices.is_empty(), "{:?}", h.state().session().notices);
    assert_eq!(h.state().lab.well(), Some(&w));
    assert_eq!(h.state().lab.params().k_tors, w.torsion(h.state().lab.params()).k_tors);
    let q = h.state().page_query();
    assert!(q.contains("depth_m=4500&bha_length_m=150") && !q.contains("k_tors"), "{q}");
    let ctx = h.ctx.clone();
    h.state_mut().apply(&ctx, [Action::SetParam("k_tors", 250.0)]);
    h.run_steps(1);
    let q = h.state().page_query();
    assert!(q.contains("k_tors=250") && !q.contains("depth_m"), "{q}");
    // A well the model cannot use is named, and the app opens on its own string.
    let h = harness("?depth_m=600&bha_length_m=700");
    let notices = h.state().session().notices.join(" ");
    assert!(notices.contains("bha_length_m < depth_m"), "{notices}");
    assert_eq!(h.state().lab.well(), None);
}

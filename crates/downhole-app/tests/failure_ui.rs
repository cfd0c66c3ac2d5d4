//! UI test of the numerical-failure path with egui_kittest (no snapshot): extreme but valid
//! parameters make the collar sink through the wall; the app stops, shows the banner with
//! the model's likely cause and a Reset button, reports it in the status, and keeps working.

use downhole_app::{AppOptions, DownholeApp};
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;

#[test]
fn extreme_parameters_stop_the_run_with_a_banner_and_reset_clears_it() {
    let mut h = Harness::builder().with_size([1280.0, 720.0]).build_eframe(|cc| {
        DownholeApp::new(
            &cc.egui_ctx,
            AppOptions {
                query: "k_wall=100000&wob_kn=400".to_owned(),
                fixed_steps_per_frame: Some(100),
                ..Default::default()
            },
        )
    });
    let mut frames = 0;
    while h.state().lab.failure().is_none() && frames < 300 {
        h.run_steps(1);
        frames += 1;
    }
    let why = h.state().lab.failure().expect("the run fails within 3 s").to_owned();
    assert!(why.contains("k_wall"), "{why}");
    h.run_steps(2);
    assert!(h.state().lab.paused);
    let t = h.state().lab.time();
    h.get_by_label_contains("numerical failure");
    h.get_by_label_contains("Likely cause: the collar penetrated the wall");
    let status = h.state().shared().borrow().status.to_json();
    assert!(status.contains("\"failure\":\"the collar penetrated"), "{status}");
    h.run_steps(3);
    assert_eq!(h.state().lab.time(), t, "no stepping after a failure");

    // The banner's Reset (the last of the Reset buttons): back to t = 0, failure cleared.
    let resets: Vec<_> = h.get_all_by_label("Reset").collect();
    assert_eq!(resets.len(), 2, "top bar and banner");
    resets[resets.len() - 1].click();
    h.run_steps(2);
    assert_eq!(h.state().lab.failure(), None);
    assert_eq!(h.state().lab.time(), 0.0);
    assert!(h.state().shared().borrow().status.to_json().contains("\"failure\":null"));
    assert!(h.query_by_label_contains("numerical failure").is_none());
}

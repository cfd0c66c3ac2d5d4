//! A well in the page's address: `?depth_m=4500` opens the app on that well's string, the
//! address keeps the well (not the `k_tors` and `j_bha` it derives), and a string set by hand
//! in the advanced panel is a custom one, whose address carries `k_tors` instead.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use downhole_app::app::Action;
use downhole_app::{AppOptions, DownholeApp};
use downhole_model::Well;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;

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

/// The what-if, set with the Well section's actions: 4 500 m, 5½ in pipe, 8 in
/// collars in a 12¼ in hole, 1.4 SG mud.
fn drillers_case(h: &mut Harness<'static, DownholeApp>) {
    use downhole_model::{BIT_SIZES, COLLAR_SIZES, DRILL_PIPE_SIZES};
    let pipe = DRILL_PIPE_SIZES.iter().find(|s| s.od_in == "5½").unwrap();
    let collars = COLLAR_SIZES.iter().find(|s| s.od_in == "8").unwrap();
    let bit = BIT_SIZES.iter().find(|b| b.name_in == "12¼").unwrap();
    let ctx = h.ctx.clone();
    h.state_mut().apply(
        &ctx,
        [
            Action::SetWellKey("depth_m", 4500.0),
            Action::SetPipe(pipe.od_m, pipe.id_m),
            Action::SetBit(bit.d_m),
            Action::SetCollars(collars.od_m, collars.id_m),
            Action::SetParam("rho_mud", 1400.0),
        ],
    );
    h.run_steps(1);
    let errors = &h.state().session().param_errors;
    assert!(errors.is_empty(), "{errors:?}");
}

/// Invariant: a case saved by the app, run by the CLI's `downhole run --scenario`, gives the
/// summary of the app's own case for the same run, identical but for `steps_per_second`.
#[test]
fn a_case_saved_by_the_app_runs_in_the_cli_with_the_same_summary() {
    use clap::Parser;
    use downhole_cli::cli::{Cli, Command};
    use downhole_cli::run_cmd::{SummaryJson, run};
    use downhole_model::{BatchRun, Integrator, Start};

    let dir = tempfile::tempdir().unwrap();
    let export_dir = dir.path().to_owned();
    let mut h = Harness::builder().with_size([1280.0, 720.0]).build_eframe(move |cc| {
        DownholeApp::new(
            &cc.egui_ctx,
            AppOptions {
                query: "?preset=horizontal".to_owned(),
                fixed_steps_per_frame: Some(10),
                export_dir: Some(export_dir),
                ..Default::default()
            },
        )
    });
    h.run_steps(1);
    drillers_case(&mut h);
    let case = h.state().case();
    assert!(case.well.is_some_and(|w| w.depth_m == 4500.0), "{case:?}");
    let ctx = h.ctx.clone();
    h.state_mut().apply(&ctx, [Action::SaveCase]);
    let file = dir.path().join("downhole-case.toml");
    assert!(h.state().session().action_note.contains("downhole-case.toml"));
    let text = std::fs::read_to_string(&file).unwrap();
    assert!(text.contains("[well]\ndepth_m = 4500.0"), "{text}");

    // The CLI, given the file.
    let csv = dir.path().join("run.csv");
    let argv = ["downhole", "run", "--scenario", file.to_str().unwrap(), "--duration", "20"];
    let cli =
        Cli::try_parse_from(argv.into_iter().chain(["--summary", "--out", csv.to_str().unwrap()]))
            .unwrap();
    let Command::Run(args) = cli.command else { panic!("run") };
    // The file gives the CLI the app's case, bit for bit.
    let read = downhole_cli::run_cmd::run_case(&args.sources, &args.operation).unwrap();
    assert_eq!((read.params, read.well), (case.params, case.well));
    let from_file: serde_json::Value = serde_json::from_str(&run(&args).unwrap().unwrap()).unwrap();

    // The same run of the app's case.
    let batch = BatchRun::new(&case.params, 20.0, 10, Integrator::Rk4).unwrap();
    let summary = batch.finish(|_| {}).unwrap();
    let cli_case = downhole_cli::scenario::Case { params: case.params, well: case.well };
    let json =
        SummaryJson::new(&summary, &cli_case, Integrator::Rk4, Start::Rest, Default::default());
    // Both read from their text by the same parser (serde_json's reading of a float is not
    // always the nearest one: compare the texts, not one text with exact values).
    let from_app: serde_json::Value =
        serde_json::from_str(&serde_json::to_string_pretty(&json).unwrap()).unwrap();
    let strip = |mut v: serde_json::Value| {
        v.as_object_mut().unwrap().remove("steps_per_second");
        v
    };
    assert_eq!(strip(from_file), strip(from_app));
}

/// A bad case file changes nothing and says what is wrong, as the CLI does; a good one is
/// applied whole.
#[test]
fn an_opened_case_is_applied_whole_or_not_at_all() {
    use downhole_app::app::case_files::case_action;
    use downhole_app::platform::OpenedFile;
    let mut h = harness("?preset=horizontal");
    h.run_steps(1);
    let before = h.state().case();
    let ctx = h.ctx.clone();
    for (name, text, want) in [
        ("a.toml", "rpm = 120\nwob_kn = 900\n", "'wob_kn' = 900"),
        ("b.toml", "k_tors = 300\n[well]\ndepth_m = 4000\n", "both set the string's torsion"),
        ("c.json", "{\"rpm\": \"fast\"}", "is a string, expected a number"),
        ("d.txt", "rpm = 1", "unsupported extension"),
    ] {
        let file = OpenedFile { name: name.to_owned(), text: Ok(text.to_owned()) };
        let e = case_action(&file).unwrap_err();
        assert!(e.starts_with(&format!("case file '{name}'")) && e.contains(want), "{e}");
        assert_eq!(h.state().case(), before, "nothing changed");
    }
    let file = OpenedFile {
        name: "deep.toml".to_owned(),
        text: Ok("preset = \"horizontal\"\nrpm = 90\n[well]\ndepth_m = 6000\n".to_owned()),
    };
    let action = case_action(&file).unwrap();
    h.state_mut().apply(&ctx, [action]);
    let case = h.state().case();
    assert_eq!((case.params.rpm, case.well.map(|w| w.depth_m)), (90.0, Some(6000.0)));
}

/// The Well section open, in field units, on the what-if: look at it.
#[test]
fn the_well_section_in_field_units() {
    let mut h = harness("?preset=horizontal");
    h.state_mut().settings.units = downhole_app::units::Units::Field;
    h.run_steps(1);
    drillers_case(&mut h);
    h.get_by_label("Well and string").click();
    h.run_steps(3);
    h.snapshot("well_section");
}

/// Invariant: the BHA's inertia follows the collars chosen in the Well section, also from
/// the presets' string (which becomes the default well's), and a soft-torque drive follows
/// a change of depth (it is tuned to the string).
#[test]
fn the_string_follows_the_collars_and_the_soft_drive_follows_the_string() {
    use downhole_model::{COLLAR_SIZES, DriveTuning};
    let mut h = harness("?preset=horizontal");
    h.run_steps(1);
    let j0 = h.state().lab.params().j_bha;
    let c = COLLAR_SIZES.iter().find(|s| s.od_in == "8").unwrap();
    let ctx = h.ctx.clone();
    h.state_mut().apply(&ctx, [Action::SetCollars(c.od_m, c.id_m)]);
    h.run_steps(1);
    let j = h.state().lab.params().j_bha;
    assert!(j > 1.5 * j0, "8 in collars: j_bha {j0} -> {j}");
    assert_eq!(h.state().lab.well(), Some(&Well::default()));
    h.state_mut().apply(
        &ctx,
        [Action::SetDrive(DriveTuning::SoftTorque), Action::SetWellKey("depth_m", 6000.0)],
    );
    h.run_steps(1);
    let lab = &h.state().lab;
    assert_eq!(DriveTuning::of_for(lab.params(), lab.well()), Some(DriveTuning::SoftTorque));
    let (kp, ki) = DriveTuning::SoftTorque.gains_for(lab.params(), lab.well());
    assert_eq!((lab.params().kp, lab.params().ki), (kp, ki));
}

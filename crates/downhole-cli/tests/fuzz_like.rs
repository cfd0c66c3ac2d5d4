//! The fuzz targets' checks over random inputs on stable Rust (proptest), so they run in
//! every test run even where cargo-fuzz (nightly) is not available: random bytes, and
//! near-valid scenario texts built from real keys with odd values.

use downhole_cli::fuzz_bodies;
use downhole_model::PARAM_SPECS;
use proptest::prelude::*;

fn near_valid_scenario() -> impl Strategy<Value = String> {
    let key = prop::sample::select(PARAM_SPECS.iter().map(|s| s.name).collect::<Vec<_>>());
    let value = prop_oneof![
        any::<f64>().prop_map(|v| format!("{v}")),
        Just("nan".to_owned()),
        Just("inf".to_owned()),
        Just("\"12\"".to_owned()),
        Just("[1, 2]".to_owned()),
        Just("{ a = 1 }".to_owned()),
        (-1e3..1e3f64).prop_map(|v| format!("{v:e}")),
        "[a-z0-9.+-]{0,12}",
    ];
    prop::collection::vec((key, value), 0..8)
        .prop_map(|kv| kv.into_iter().map(|(k, v)| format!("{k} = {v}\n")).collect::<String>())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, ..ProptestConfig::default() })]

    #[test]
    fn scenario_parser_survives_random_bytes(data in prop::collection::vec(any::<u8>(), 0..256)) {
        fuzz_bodies::scenario_text(&data);
    }

    #[test]
    fn scenario_parser_survives_near_valid_text(text in near_valid_scenario()) {
        fuzz_bodies::scenario_text(text.as_bytes());
        let json: String = format!(
            "{{{}}}",
            text.lines()
                .filter_map(|l| l.split_once(" = "))
                .map(|(k, v)| format!("\"{k}\": {v}"))
                .collect::<Vec<_>>()
                .join(", ")
        );
        fuzz_bodies::scenario_text(json.as_bytes());
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, ..ProptestConfig::default() })]

    /// 264 bytes of parameters, then the integrator (RK4, Dormand–Prince, BDF) and its
    /// tolerance ([`fuzz_bodies::decode_run`]).
    #[test]
    fn integrator_survives_random_valid_parameter_sets(
        data in prop::collection::vec(any::<u8>(), 264),
        integrator in 0..3u8,
        rtol in any::<u8>(),
    ) {
        let mut data = data;
        data.extend([integrator, rtol]);
        fuzz_bodies::integrate_params(&data);
    }
}

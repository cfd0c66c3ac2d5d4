//! MODEL.md 6.4: the fixed-step RK4 integrator is fourth-order on a smooth case: halving the
//! step divides the global error by about 2⁴ = 16.
#![allow(clippy::unwrap_used, clippy::expect_used)] // test code: a panic is a failure

mod common;
use downhole_model::{Model, Rk4, State, Stepper};

fn integrate(model: &Model, start: State, t_end: f64, h: f64) -> State {
    let n = (t_end / h).round() as u64;
    let f = |s: &State| model.rhs(s);
    let mut rk = Rk4::new(0.0, start, h);
    for _ in 0..n {
        rk.step(&f).unwrap();
    }
    rk.state()
}

fn distance(a: &State, b: &State) -> f64 {
    // Scale lateral metres to the clearance and angles to radians so both count.
    let (a, b) = (a.to_array(), b.to_array());
    let scale = [40.0, 40.0, 1.0, 1.0, 4.0, 4.0, 0.1, 0.1, 1.0];
    a.iter().zip(b.iter()).zip(scale).map(|((x, y), s)| ((x - y) * s).abs()).fold(0.0, f64::max)
}

#[test]
fn global_error_falls_with_the_fourth_power_of_the_step() {
    // Smooth: off the wall (vertical), bit off, no quadratic drag; rotation, unbalance,
    // PI drive, fluid damping and swirl on.
    let p = common::params(&[
        ("alpha_deg", 0.0),
        ("wob_kn", 0.0),
        ("drag_cd", 0.0),
        ("fluid_swirl", 0.2),
    ]);
    let model = Model::new(&p);
    let start = State { x: 0.004, vy: 0.02, phi_dot: 6.0, theta_dot: 6.5, ..State::default() };
    let t_end = 2.0;
    let reference = integrate(&model, start, t_end, 1.25e-3 / 8.0);
    let hs = [0.02, 0.01, 0.005];
    let errors: Vec<f64> =
        hs.iter().map(|&h| distance(&integrate(&model, start, t_end, h), &reference)).collect();
    for w in errors.windows(2) {
        let order = (w[0] / w[1]).log2();
        assert!((3.7..=4.3).contains(&order), "observed order {order:.2}, errors {errors:?}");
    }
}

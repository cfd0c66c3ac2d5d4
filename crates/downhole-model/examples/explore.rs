//! Print the section-5 metrics of a run: `cargo run --release --example explore -- alpha rpm wob [secs]`.
use downhole_model::*;
fn main() {
    let a: Vec<f64> = std::env::args().skip(1).map(|s| s.parse().unwrap()).collect();
    let mut p = Params::default();
    if a.len() >= 3 {
        p.alpha_deg = a[0];
        p.rpm = a[1];
        p.wob_kn = a[2];
    }
    let dur = a.get(3).copied().unwrap_or(30.0);
    for kv in std::env::var("SET").unwrap_or_default().split(',').filter(|s| !s.is_empty()) {
        let (k, v) = kv.split_once('=').unwrap();
        p.set(k, v.parse().unwrap()).unwrap();
    }
    let mut sim = Simulation::new(p).unwrap();
    let n = (dur / p.dt).round() as u64;
    let mut w = MetricsWindow::new(100_000);
    let mut tr = PhaseTracker::new(sim.model().derived.gravity_load);
    let mut counts = [0usize; 5];
    let mut maxpen: f64 = 0.0;
    let t0 = std::time::Instant::now();
    for i in 0..n {
        sim.step();
        let s = sim.sample();
        counts[tr.update(&s).index()] += 1;
        maxpen = maxpen.max(s.penetration);
        if i >= n / 2 && i % 10 == 0 {
            w.push(&s);
        }
        if i % 10000 == 0 {
            eprintln!(
                "t={:.1} y={:.4} x={:.4} beta={:.1} Fn={:.0} slip={:.3} pd={:.2} td={:.2}",
                s.t,
                s.state.y,
                s.state.x,
                s.beta_deg(),
                s.normal_force,
                s.slip_velocity,
                s.state.phi_dot,
                s.state.theta_dot
            );
        }
    }
    let el = t0.elapsed().as_secs_f64();
    let m = w.metrics();
    println!(
        "{m:#?}\nlateral={} torsional={} maxpen={:.2}mm phases={:?} steps/s={:.0}",
        m.lateral_state(),
        m.torsional_state(),
        maxpen * 1e3,
        counts,
        n as f64 / el
    );
}

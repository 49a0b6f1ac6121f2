//! A particle drifting through the vortex field for 20 minutes, RK4 with
//! dt = 5 s, printed once a minute. Usage: cargo run --example drift
use undertow::{plugin_path, Plugin};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let plugin = Plugin::open(plugin_path("vortex"))?;
    let model = plugin.create(r#"{"seed": 42, "time_evolution": "smooth"}"#)?;
    let velocity = |p: [f64; 3], t: f64| -> Result<[f64; 3], undertow::Error> { Ok(model.current(t, &[p])?.0[0]) };
    let (mut p, dt) = ([120.0, -40.0, -2.0], 5.0);
    println!("{:>6} {:>10} {:>10} {:>8}", "t [s]", "x [m]", "y [m]", "|V| [m/s]");
    for step in 0..=240 {
        let t = step as f64 * dt;
        let v = velocity(p, t)?;
        if step % 12 == 0 {
            println!("{:6.0} {:10.2} {:10.2} {:8.4}", t, p[0], p[1], (v[0] * v[0] + v[1] * v[1]).sqrt());
        }
        let add = |a: [f64; 3], k: [f64; 3], h: f64| [a[0] + h * k[0], a[1] + h * k[1], a[2] + h * k[2]];
        let k1 = v;
        let k2 = velocity(add(p, k1, dt / 2.0), t + dt / 2.0)?;
        let k3 = velocity(add(p, k2, dt / 2.0), t + dt / 2.0)?;
        let k4 = velocity(add(p, k3, dt), t + dt)?;
        for i in 0..3 {
            p[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
    }
    Ok(())
}

use std::sync::{Arc, Mutex};

use undertow::{plugin_path, Outcome, Plugin, WaveCondition};

#[test]
fn uniform_returns_its_vector_and_discards_bad_points() {
    let p = Plugin::open(plugin_path("uniform")).unwrap();
    assert_eq!(p.id, "undertow.uniform");
    let m = p.create(r#"{"velocity": [0.5, -0.25, 0.0]}"#).unwrap();
    let (v, o) = m.current(0.0, &[[1.0, 2.0, -3.0], [f64::NAN, 0.0, 0.0]]).unwrap();
    assert_eq!(o, Outcome::Discard);
    assert_eq!(v[0], [0.5, -0.25, 0.0]);
    assert!(v[1][0].is_nan());
    assert!(m.last_message().contains("non-finite"));
}

#[test]
fn errors_carry_the_plugin_message() {
    let p = Plugin::open(plugin_path("vortex")).unwrap();
    let e = p.create(r#"{"vortices": 3}"#).err().unwrap();
    assert_eq!(e.status, undertow_sys::ENV_ERROR);
    assert!(e.message.contains("'vortices' is unknown"), "{}", e.message);
    let m = p.create("{}").unwrap();
    let e = m.current(f64::INFINITY, &[[0.0, 0.0, 0.0]]).err().unwrap();
    assert!(e.message.contains("not finite"), "{}", e.message);
    assert!(m.wave(0.0, &undertow_sys::env_body_state { orientation: [1.0, 0.0, 0.0, 0.0], ..Default::default() }).is_err());
    assert!(Plugin::open("/no/such/plugin.so").is_err());
}

#[test]
fn log_closure_lives_with_the_model_and_gradient_is_divergence_free() {
    let lines = Arc::new(Mutex::new(Vec::<String>::new()));
    let sink = lines.clone();
    let p = Plugin::open(plugin_path("vortex")).unwrap();
    let m = p
        .create_with_log(r#"{"seed": 3}"#, Some(move |_level: i32, msg: &str| sink.lock().unwrap().push(msg.to_string())))
        .unwrap();
    assert!(lines.lock().unwrap().iter().any(|l| l.contains("vortex field")));
    let g = m.current_gradient(10.0, &[[15.0, -40.0, -5.0], [300.0, 200.0, -30.0]]).unwrap();
    for row in g {
        assert_eq!(row[0] + row[3], 0.0);
    }
}

#[test]
fn a_model_is_shared_across_threads() {
    let p = Plugin::open(plugin_path("vortex")).unwrap();
    let m = Arc::new(p.create("{}").unwrap());
    let reference = m.current(5.0, &[[100.0, 50.0, -5.0]]).unwrap().0;
    let handles: Vec<_> = (0..4)
        .map(|_| {
            let m = m.clone();
            std::thread::spawn(move || m.current(5.0, &[[100.0, 50.0, -5.0]]).unwrap().0)
        })
        .collect();
    for h in handles {
        assert_eq!(h.join().unwrap(), reference);
    }
}

#[test]
fn wave_calls_of_interface_1_2() {
    let p = Plugin::open(plugin_path("waves")).unwrap();
    let m = p.create(r#"{"strips": 20}"#).unwrap();
    let c = WaveCondition { omega: 1.5, heading: std::f64::consts::FRAC_PI_2, speed: 0.0, submergence: 2.0 };
    let (x, _) = m.wave_transfer(&c).unwrap();
    let total = x[undertow_sys::ENV_WAVE_TERM_TOTAL];
    // The total is the sum of the terms, mode by mode.
    for mode in 0..6 {
        let sum: f64 = (0..3).map(|t| x[t][mode].0).sum();
        assert!((sum - total[mode].0).abs() <= 1e-9 * (1.0 + total[mode].0.abs()));
    }
    assert!(total[1].0.hypot(total[1].1) > 0.0, "beam seas push sideways");
    let r = m.wave_radiation(&c).unwrap();
    assert!(r.added_mass[2][2] > 0.0 && r.damping[2][2] >= 0.0);
    let h = m.wave_impulse_response(2.0, 0.1, 16).unwrap();
    assert_eq!(h.kernel.len(), 16);
    assert!(h.added_mass_inf[2][2] > 0.0);
    let (v, a, _) = m.wave_kinematics(0.0, &[[0.0, 0.0, -2.0]]).unwrap();
    assert!(v[0].iter().chain(a[0].iter()).all(|x| x.is_finite()));
    let bad = WaveCondition { submergence: -1.0, ..c };
    assert!(m.wave_transfer(&bad).is_err());
    // A plugin without waves says so with its message.
    let u = Plugin::open(plugin_path("uniform")).unwrap().create("{}").unwrap();
    assert!(u.wave_transfer(&c).is_err());
}

#[test]
fn mean_wave_load_of_interface_1_3() {
    // The small sphere's limit 2 pi rho g a^3 k^2 e^(-2kf) (docs/waves.md).
    let p = Plugin::open(plugin_path("waves")).unwrap();
    let m = p.create(r#"{"mesh": "builtin:sphere"}"#).unwrap();
    let (a, f, k) = (0.1f64, 1.0f64, 1.0f64);
    let c = WaveCondition { omega: (9.81 * k).sqrt(), heading: 0.4, speed: 0.0, submergence: f };
    let load = m.wave_mean_load(&c).unwrap();
    let limit = 2.0 * std::f64::consts::PI * 1025.0 * 9.81 * a.powi(3) * k * k * (-2.0 * k * f).exp();
    assert!((load[2] / limit - 1.0).abs() < 0.02, "{} against {}", load[2], limit);
    let u = Plugin::open(plugin_path("uniform")).unwrap().create("{}").unwrap();
    assert!(u.wave_mean_load(&c).is_err());
}

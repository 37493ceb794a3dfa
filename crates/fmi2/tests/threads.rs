//! Instances share nothing: two instances driven from two threads give the same results as one
//! driven alone, and an instance can move between threads (libcosim instantiates on one thread
//! and steps on another).
mod common;
use common::*;
use fmi2::types::fmi2Status;

/// Step `n` times by 1 ms, re-setting the (constant) input as a master would every step.
fn drive(fmu: &Fmu<Lag>, u: f64, n: u32) -> (f64, Vec<String>) {
    let h = 0.001;
    for k in 0..n {
        assert_eq!(fmu.set_real(vr::U, u), fmi2Status::Ok);
        assert_eq!(fmu.step(f64::from(k) * h, h), fmi2Status::Ok);
    }
    (fmu.get_real(vr::Y).unwrap(), fmu.errors())
}

#[test]
fn two_instances_on_two_threads_are_independent() {
    let n = 2000;
    let make = |name: &str, tau: f64, u: f64| {
        let fmu = Fmu::<Lag>::new(name);
        assert_eq!(fmu.set_real(vr::TAU, tau), fmi2Status::Ok);
        fmu.init(0.0);
        assert_eq!(fmu.set_real(vr::U, u), fmi2Status::Ok);
        fmu
    };
    // Created here, stepped on other threads.
    let a = make("a", 0.2, 1.0);
    let b = make("b", 0.7, -2.0);
    let ta = std::thread::spawn(move || {
        let r = drive(&a, 1.0, n);
        // Provoke a refusal: it must be logged to a's collector only, with a's name.
        assert_eq!(a.step(99.0, 0.1), fmi2Status::Error);
        (r, a)
    });
    let tb = std::thread::spawn(move || (drive(&b, -2.0, n), b));
    let ((ya, ea), a) = ta.join().unwrap();
    let ((yb, eb), b) = tb.join().unwrap();
    assert!(ea.is_empty() && eb.is_empty());
    // Step response at t = 2 s: u (1 - e^(-t/tau)); the model integrates exactly, so 1e-12
    // covers the round-off of 2000 steps.
    let ea_ = 1.0 * (1.0 - (-2.0f64 / 0.2).exp());
    let eb_ = -2.0 * (1.0 - (-2.0f64 / 0.7).exp());
    assert!((ya - ea_).abs() < 1e-12, "{ya} vs {ea_}");
    assert!((yb - eb_).abs() < 1e-12, "{yb} vs {eb_}");
    let ra = a.records();
    assert!(ra.iter().any(
        |r| r.instance_name == "a" && r.message.contains("fmi2DoStep: communication point 99")
    ));
    assert!(ra.iter().all(|r| r.instance_name == "a"));
    assert!(b.records().iter().all(|r| r.instance_name == "b"));
    assert!(b.errors().is_empty(), "a's refusal reached b's logger");
}

//! The basic co-simulation loop against the closed-form solution of the lag.
mod common;
use common::*;
use fmi2::types::fmi2Status;
use fmi2::State;

#[test]
fn lag_follows_its_closed_form_response() {
    let fmu = Fmu::<Lag>::new("smoke");
    assert_eq!(fmu.set_real(vr::TAU, 0.25), fmi2Status::Ok);
    assert_eq!(fmu.set_real(vr::GAIN, 2.0), fmi2Status::Ok);
    fmu.init(0.0);
    assert_eq!(fmu.state(), State::StepComplete);
    assert_eq!(fmu.set_real(vr::U, 1.0), fmi2Status::Ok);
    let h = 0.01;
    for k in 0..100 {
        assert_eq!(fmu.step(f64::from(k) * h, h), fmi2Status::Ok);
    }
    // Step response of 2 / (0.25 s + 1) at t = 1 s: 2 (1 - e^-4). The model integrates exactly,
    // so only round-off separates them (1e-12 covers 100 products of exponentials).
    let expected = 2.0 * (1.0 - (-4.0f64).exp());
    let y = fmu.get_real(vr::Y).unwrap();
    assert!((y - expected).abs() < 1e-12, "y = {y}, expected {expected}");
    assert_eq!(fmu.get_integer(vr::STEPS), Ok(100));
    assert_eq!(
        fmu.get_string(vr::STATUS).as_deref(),
        Ok("lag after 100 steps")
    );
    assert_eq!(fmu.terminate(), fmi2Status::Ok);
    assert_eq!(fmu.state(), State::Terminated);
    assert!(fmu.errors().is_empty(), "{:?}", fmu.errors());
}

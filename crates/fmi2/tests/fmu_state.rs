//! FMU state: get/set round trip, serialisation into a fresh instance (in this process and in
//! another one), bit-identical replay, and refusal of corrupt, truncated, other-version and
//! other-model bytes.
mod common;
use common::*;
use fmi2::snapshot::{self, LayerState};
use fmi2::types::*;
use fmi2::{ffi, Model, State};
use std::ptr;

/// Drive an initialised lag with a varying input for `n` steps of `h` from `t0`; returns the
/// outputs after each step (as bits, to compare exactly).
fn run(fmu: &Fmu<Lag>, t0: f64, h: f64, n: u32) -> Vec<u64> {
    let mut out = Vec::new();
    for k in 0..n {
        let t = t0 + f64::from(k) * h;
        assert_eq!(fmu.set_real(vr::U, (3.0 * t).sin()), fmi2Status::Ok);
        assert_eq!(fmu.step(t, h), fmi2Status::Ok, "{:?}", fmu.errors());
        out.push(fmu.get_real(vr::Y).unwrap().to_bits());
    }
    out
}

fn prepared(name: &str) -> Fmu<Lag> {
    let fmu = Fmu::<Lag>::new(name);
    assert_eq!(fmu.set_real(vr::TAU, 0.3), fmi2Status::Ok);
    assert_eq!(fmu.set_real(vr::Y0, 0.7), fmi2Status::Ok);
    assert_eq!(fmu.set_string(vr::LABEL, "saved"), fmi2Status::Ok);
    fmu.init(0.0);
    run(&fmu, 0.0, 0.01, 25);
    fmu
}

#[test]
fn get_set_round_trip_replays_bit_identically() {
    let fmu = prepared("rt");
    let s = fmu.get_state();
    let first = run(&fmu, 0.25, 0.01, 40);
    assert_eq!(fmu.set_state(s), fmi2Status::Ok);
    assert_eq!(fmu.last_successful_time(), Ok(0.25));
    let again = run(&fmu, 0.25, 0.01, 40);
    assert_eq!(first, again);
    assert_eq!(fmu.free_state(s), fmi2Status::Ok);
}

#[test]
fn the_state_is_a_deep_copy() {
    let fmu = prepared("deep");
    let s = fmu.get_state();
    let bytes_before = fmu.serialize(s);
    run(&fmu, 0.25, 0.01, 5);
    assert_eq!(fmu.set_string(vr::LABEL, "changed later"), fmi2Status::Ok);
    assert_eq!(
        fmu.serialize(s),
        bytes_before,
        "the saved state changed with the instance"
    );
    assert_eq!(fmu.set_state(s), fmi2Status::Ok);
    assert_eq!(fmu.get_string(vr::LABEL).as_deref(), Ok("saved"));
    fmu.free_state(s);
}

#[test]
fn get_fmu_state_overwrites_a_given_handle() {
    let fmu = prepared("over");
    let mut s = fmu.get_state();
    run(&fmu, 0.25, 0.01, 5);
    let s_before = s;
    assert_eq!(
        unsafe { ffi::get_fmu_state::<Lag>(fmu.c, &mut s) },
        fmi2Status::Ok
    );
    assert_eq!(s, s_before, "the same handle is reused");
    assert_eq!(fmu.set_state(s), fmi2Status::Ok);
    assert_eq!(fmu.last_successful_time(), Ok(0.3));
    fmu.free_state(s);
}

#[test]
fn free_fmu_state_accepts_null_and_nulls_the_handle() {
    let fmu = prepared("free");
    unsafe {
        assert_eq!(
            ffi::free_fmu_state::<Lag>(fmu.c, ptr::null_mut()),
            fmi2Status::Ok
        );
        let mut null: fmi2FMUstate = ptr::null_mut();
        assert_eq!(ffi::free_fmu_state::<Lag>(fmu.c, &mut null), fmi2Status::Ok);
        let mut s = fmu.get_state();
        assert_eq!(ffi::free_fmu_state::<Lag>(fmu.c, &mut s), fmi2Status::Ok);
        assert!(s.is_null());
        assert_eq!(
            ffi::set_fmu_state::<Lag>(fmu.c, ptr::null_mut()),
            fmi2Status::Error
        );
    }
}

#[test]
fn a_pointer_that_is_not_a_state_is_refused() {
    let fmu = prepared("notastate");
    let mut junk = [0u64; 8];
    let s: fmi2FMUstate = junk.as_mut_ptr().cast();
    assert_eq!(fmu.set_state(s), fmi2Status::Error);
    assert!(fmu.logged(&["fmi2SetFMUstate", "not an FMU state of this FMU"]));
}

#[test]
fn serialized_state_restores_into_a_fresh_instance() {
    let fmu = prepared("ser");
    let s = fmu.get_state();
    let bytes = fmu.serialize(s);
    let expected = run(&fmu, 0.25, 0.01, 40);
    fmu.free_state(s);

    let fresh = Fmu::<Lag>::new("fresh");
    let s2 = fresh.deserialize(&bytes).expect("deserialises");
    assert_eq!(fresh.set_state(s2), fmi2Status::Ok);
    assert_eq!(fresh.state(), State::StepComplete);
    assert_eq!(fresh.get_string(vr::LABEL).as_deref(), Ok("saved"));
    assert_eq!(run(&fresh, 0.25, 0.01, 40), expected);
    fresh.free_state(s2);
}

#[test]
fn serialize_checks_its_size_argument() {
    let fmu = prepared("size");
    let s = fmu.get_state();
    let n = fmu.serialize(s).len();
    let mut buf = vec![0u8; n + 1];
    unsafe {
        assert_eq!(
            ffi::serialize_fmu_state::<Lag>(fmu.c, s, buf.as_mut_ptr().cast(), n - 1),
            fmi2Status::Error
        );
        assert_eq!(
            ffi::serialize_fmu_state::<Lag>(fmu.c, s, buf.as_mut_ptr().cast(), n + 1),
            fmi2Status::Error
        );
        assert_eq!(
            ffi::serialize_fmu_state::<Lag>(fmu.c, s, ptr::null_mut(), n),
            fmi2Status::Error
        );
    }
    fmu.free_state(s);
}

fn good_bytes() -> Vec<u8> {
    let fmu = prepared("bytes");
    let s = fmu.get_state();
    let b = fmu.serialize(s);
    fmu.free_state(s);
    b
}

#[test]
fn every_flipped_byte_is_refused_with_a_log_line() {
    let bytes = good_bytes();
    let fmu = Fmu::<Lag>::new("corrupt");
    let mut by_checksum = 0;
    for i in 0..bytes.len() {
        let mut b = bytes.clone();
        b[i] ^= 0x01;
        fmu.log.clear();
        assert_eq!(fmu.deserialize(&b), Err(fmi2Status::Error), "flip at {i}");
        assert!(
            fmu.logged(&["fmi2DeSerializeFMUstate", "serialized FMU state"]),
            "flip at {i}"
        );
        by_checksum += usize::from(fmu.logged(&["corrupt: checksum"]));
    }
    // Flips in the payload, the times and the checksum itself can only be caught by the CRC.
    assert!(
        by_checksum > bytes.len() / 2,
        "{by_checksum} of {}",
        bytes.len()
    );
    assert_eq!(
        fmu.state(),
        State::Instantiated,
        "refusals leave the instance as it was"
    );
}

#[test]
fn every_truncation_is_refused() {
    let bytes = good_bytes();
    let fmu = Fmu::<Lag>::new("trunc");
    for n in 0..bytes.len() {
        assert_eq!(
            fmu.deserialize(&bytes[..n]),
            Err(fmi2Status::Error),
            "{n} bytes"
        );
    }
    assert!(fmu.logged(&["truncated"]));
    let mut longer = bytes.clone();
    longer.push(0);
    assert_eq!(fmu.deserialize(&longer), Err(fmi2Status::Error));
    assert!(fmu.logged(&["trailing bytes"]));
}

#[test]
fn another_format_version_is_refused() {
    let mut bytes = good_bytes();
    bytes[8..10].copy_from_slice(&2u16.to_le_bytes());
    let body = bytes.len() - 4;
    let crc = crc32(&bytes[..body]);
    bytes[body..].copy_from_slice(&crc.to_le_bytes());
    let fmu = Fmu::<Lag>::new("version");
    assert_eq!(fmu.deserialize(&bytes), Err(fmi2Status::Error));
    assert!(
        fmu.logged(&["format version 2", "reads version 1"]),
        "{:?}",
        fmu.errors()
    );
}

#[test]
fn another_models_state_is_refused() {
    let other = Fmu::<OtherLag>::new("other");
    other.init(0.0);
    let s = other.get_state();
    let bytes = other.serialize(s);
    other.free_state(s);
    let fmu = Fmu::<Lag>::new("mine");
    assert_eq!(fmu.deserialize(&bytes), Err(fmi2Status::Error));
    assert!(
        fmu.logged(&["belongs to model 'OtherLag'", "{other-guid}"]),
        "{:?}",
        fmu.errors()
    );
    // And the other way round, through the layer's encoder with a different GUID only.
    let layer = LayerState {
        state: State::StepComplete,
        terminated: false,
        time: 0.0,
        start_time: 0.0,
        last_successful_time: 0.0,
    };
    let mut same_id = Vec::new();
    snapshot::encode(
        Lag::MODEL_IDENTIFIER,
        "{another-build}",
        &layer,
        &[],
        &mut same_id,
    );
    assert_eq!(fmu.deserialize(&same_id), Err(fmi2Status::Error));
}

/// CRC-32 (IEEE 802.3, reflected, polynomial 0xEDB88320), written out bit by bit here so the
/// test does not check the layer's checksum with the layer's own crate.
fn crc32(data: &[u8]) -> u32 {
    let mut crc = 0xFFFF_FFFFu32;
    for &b in data {
        crc ^= u32::from(b);
        for _ in 0..8 {
            crc = if crc & 1 != 0 {
                (crc >> 1) ^ 0xEDB8_8320
            } else {
                crc >> 1
            };
        }
    }
    !crc
}

#[test]
fn the_checksum_is_standard_crc32() {
    // Check value of CRC-32/ISO-HDLC for "123456789" (published in every CRC catalogue).
    assert_eq!(crc32(b"123456789"), 0xCBF4_3926);
    let bytes = good_bytes();
    let body = bytes.len() - 4;
    assert_eq!(bytes[body..], crc32(&bytes[..body]).to_le_bytes());
}

// ------------------------------------------------------------------ another process

const CHILD_ENV: &str = "FMI2_TEST_STATE_FILE";

/// Runs only when started by `restores_in_another_process`: restores the state from the file,
/// replays, and writes the outputs next to it.
#[test]
#[ignore = "child half of restores_in_another_process"]
fn child_restores_state_from_file() {
    let Ok(path) = std::env::var(CHILD_ENV) else {
        return;
    };
    let bytes = std::fs::read(&path).unwrap();
    let fmu = Fmu::<Lag>::new("child");
    let s = fmu.deserialize(&bytes).expect("deserialises in the child");
    assert_eq!(fmu.set_state(s), fmi2Status::Ok);
    let out: Vec<String> = run(&fmu, 0.25, 0.01, 40)
        .iter()
        .map(u64::to_string)
        .collect();
    std::fs::write(format!("{path}.out"), out.join("\n")).unwrap();
}

#[test]
fn restores_in_another_process() {
    let fmu = prepared("parent");
    let s = fmu.get_state();
    let bytes = fmu.serialize(s);
    fmu.free_state(s);
    let expected: Vec<String> = run(&fmu, 0.25, 0.01, 40)
        .iter()
        .map(u64::to_string)
        .collect();
    let dir = temp_dir("state");
    let file = dir.join("state.bin");
    std::fs::write(&file, &bytes).unwrap();
    let status = std::process::Command::new(std::env::current_exe().unwrap())
        .args([
            "--ignored",
            "--exact",
            "child_restores_state_from_file",
            "--test-threads=1",
        ])
        .env(CHILD_ENV, &file)
        .status()
        .unwrap();
    assert!(status.success());
    let got = std::fs::read_to_string(dir.join("state.bin.out")).unwrap();
    assert_eq!(got, expected.join("\n"));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn an_earlier_state_recovers_an_instance_from_the_error_state() {
    // FMI 2.0 section 2.1.3: after fmi2Error a master may restart from a state saved earlier.
    let fmu = prepared("recover");
    let s = fmu.get_state();
    let expected = run(&fmu, 0.25, 0.01, 10);
    assert_eq!(fmu.set_state(s), fmi2Status::Ok);
    assert_eq!(fmu.set_real(vr::U, f64::NAN), fmi2Status::Error);
    assert_eq!(fmu.state(), State::Error);
    let mut again: fmi2FMUstate = ptr::null_mut();
    let refused = unsafe { ffi::get_fmu_state::<Lag>(fmu.c, &mut again) };
    assert_eq!(
        refused,
        fmi2Status::Error,
        "a state taken in Error is of no use"
    );
    assert_eq!(fmu.set_state(s), fmi2Status::Ok);
    assert_eq!(fmu.state(), State::StepComplete);
    assert_eq!(run(&fmu, 0.25, 0.01, 10), expected);
    fmu.free_state(s);
}

#[test]
fn instances_and_states_can_move_between_threads() {
    fn assert_send<T: Send>() {}
    assert_send::<fmi2::Instance<Lag>>();
    assert_send::<fmi2::Logger>();
}

#[test]
fn get_fmu_state_refuses_to_overwrite_something_that_is_not_a_state() {
    let fmu = prepared("overwrite-junk");
    let mut junk = [0u64; 8];
    let mut s: fmi2FMUstate = junk.as_mut_ptr().cast();
    assert_eq!(
        unsafe { ffi::get_fmu_state::<Lag>(fmu.c, &mut s) },
        fmi2Status::Error
    );
    assert!(fmu.logged(&["fmi2GetFMUstate", "not an FMU state of this FMU"]));
    assert_eq!(junk, [0u64; 8], "the foreign memory was not written");
    assert_eq!(
        unsafe { ffi::get_fmu_state::<Lag>(fmu.c, ptr::null_mut()) },
        fmi2Status::Error
    );
}

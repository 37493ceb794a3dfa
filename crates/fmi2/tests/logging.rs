//! Logging: categories, loggingOn, fmi2SetDebugLogging, and what reaches the master's callback.
mod common;
use common::*;
use fmi2::types::*;
use fmi2::{ffi, Model};
use std::ffi::CString;
use std::ptr;

fn set_logging(fmu: &Fmu<Lag>, on: bool, categories: &[&str]) -> fmi2Status {
    let owned: Vec<CString> = categories
        .iter()
        .map(|c| CString::new(*c).unwrap())
        .collect();
    let ptrs: Vec<fmi2String> = owned.iter().map(|c| c.as_ptr()).collect();
    let p = if ptrs.is_empty() {
        ptr::null()
    } else {
        ptrs.as_ptr()
    };
    unsafe { ffi::set_debug_logging::<Lag>(fmu.c, i32::from(on), ptrs.len(), p) }
}

#[test]
fn every_call_carries_the_environment_instance_name_category_and_status() {
    let fmu = Fmu::<Lag>::new("named instance");
    fmu.init(0.0);
    assert_eq!(fmu.step(1.0, 0.1), fmi2Status::Error);
    let recs = fmu.records();
    // Records only arrive here if the layer passed this collector as componentEnvironment.
    let r = recs
        .iter()
        .find(|r| r.message.contains("fmi2DoStep: communication point"))
        .expect("logged");
    assert_eq!(r.instance_name, "named instance");
    assert_eq!(r.category, "logStatusError");
    assert_eq!(r.status, fmi2Status::Error as i32);
    // The event logged by the model at exit_initialization, with loggingOn true.
    let e = recs
        .iter()
        .find(|r| r.category == "logEvents")
        .expect("event logged");
    assert_eq!(e.status, fmi2Status::Ok as i32);
    assert!(e.message.contains("initialised at x = 0"));
}

#[test]
fn percent_signs_arrive_verbatim() {
    let fmu = Fmu::<Lag>::new("pct");
    fmu.init(0.0);
    // A vr-free way to put '%' into a message: the label goes into no message, so use an
    // unknown log category name, which the refusal quotes.
    assert_eq!(set_logging(&fmu, true, &["100%s%d%n"]), fmi2Status::Error);
    assert!(
        fmu.logged(&["unknown log category '100%s%d%n'"]),
        "{:?}",
        fmu.records()
    );
}

#[test]
fn logging_off_silences_events_but_not_errors() {
    let fmu = Fmu::<Lag>::with("quiet", Lag::GUID, None, false).unwrap();
    fmu.init(0.0);
    assert!(!fmu.records().iter().any(|r| r.category == "logEvents"));
    assert!(!fmu.records().iter().any(|r| r.category == "logAll"));
    assert_eq!(fmu.step(5.0, 0.1), fmi2Status::Error);
    assert!(fmu.logged(&["fmi2DoStep"]), "errors are always explained");
}

#[test]
fn set_debug_logging_with_no_categories_switches_all() {
    let fmu = Fmu::<Lag>::new("all");
    assert_eq!(set_logging(&fmu, false, &[]), fmi2Status::Ok);
    fmu.log.clear();
    fmu.init(0.0);
    assert_eq!(fmu.step(5.0, 0.1), fmi2Status::Error);
    assert!(fmu.records().is_empty(), "{:?}", fmu.records());
    assert_eq!(fmu.reset(), fmi2Status::Ok);
    assert_eq!(set_logging(&fmu, true, &[]), fmi2Status::Ok);
    fmu.init(0.0);
    assert!(fmu.records().iter().any(|r| r.category == "logEvents"));
    assert!(
        fmu.logged(&["fmi2ExitInitializationMode in state InitializationMode"]),
        "verbose: every call is named"
    );
    assert!(fmu
        .records()
        .iter()
        .filter(|r| r.category == "logAll")
        .all(|r| r.status == 0));
}

#[test]
fn set_debug_logging_with_a_list_switches_only_those() {
    let fmu = Fmu::<Lag>::with("list", Lag::GUID, None, false).unwrap();
    assert_eq!(set_logging(&fmu, true, &["logEvents"]), fmi2Status::Ok);
    fmu.init(0.0);
    assert!(fmu.records().iter().any(|r| r.category == "logEvents"));
    assert!(!fmu.records().iter().any(|r| r.category == "logAll"));
    assert_eq!(
        set_logging(&fmu, false, &["logStatusError", "logEvents"]),
        fmi2Status::Ok
    );
    fmu.log.clear();
    assert_eq!(fmu.step(5.0, 0.1), fmi2Status::Error);
    assert!(fmu.records().is_empty());
}

#[test]
fn unknown_or_null_categories_are_errors_and_change_nothing() {
    let fmu = Fmu::<Lag>::new("bad");
    assert_eq!(
        set_logging(&fmu, false, &["logEvents", "logBogus"]),
        fmi2Status::Error
    );
    assert!(fmu.logged(&[
        "fmi2SetDebugLogging",
        "unknown log category 'logBogus'",
        "logAll"
    ]));
    fmu.log.clear();
    fmu.init(0.0);
    assert!(
        fmu.records().iter().any(|r| r.category == "logEvents"),
        "logEvents was not switched off by the refused call"
    );
    unsafe {
        assert_eq!(
            ffi::set_debug_logging::<Lag>(fmu.c, 1, 2, ptr::null()),
            fmi2Status::Error
        );
        let list = [c"logAll".as_ptr(), ptr::null()];
        assert_eq!(
            ffi::set_debug_logging::<Lag>(fmu.c, 1, 2, list.as_ptr()),
            fmi2Status::Error
        );
    }
    assert!(fmu.logged(&["categories[1] is NULL"]));
}

#[test]
fn the_reused_message_buffer_never_leaks_an_earlier_message() {
    let log = fmi2_test_logger::LogCollector::new();
    let logger = fmi2::Logger::new(Some(c_logger()), log.as_env(), "buf", true);
    logger.event("a long first message, longer than the next");
    logger.event("short");
    logger.log_fmt(fmi2::LogCategory::All, format_args!("n = {}", 42));
    logger.warning("nul\0inside %s");
    let msgs: Vec<_> = log
        .records()
        .into_iter()
        .map(|r| (r.category, r.message))
        .collect();
    assert_eq!(
        msgs,
        [
            (
                "logEvents".to_owned(),
                "a long first message, longer than the next".to_owned()
            ),
            ("logEvents".to_owned(), "short".to_owned()),
            ("logAll".to_owned(), "n = 42".to_owned()),
            (
                "logStatusWarning".to_owned(),
                "nul\u{fffd}inside %s".to_owned()
            ),
        ]
    );
}

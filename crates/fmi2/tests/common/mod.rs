//! Test harness: drives a model through the generic `ffi` functions with a real variadic C logger
//! that collects messages.
#![allow(dead_code)]

pub mod model;

use fmi2::types::*;
use fmi2::{ffi, Instance, Model, State};
use fmi2_test_logger::{LogCollector, LogRecord};
use std::ffi::{c_char, CStr, CString};
use std::marker::PhantomData;
use std::ptr;

#[allow(unused_imports)]
pub use model::{vr, Lag, OtherLag, FAIL_INSTANTIATE, GUID};

/// The collecting C logger, typed as the layer's `fmi2CallbackLogger`.
pub fn c_logger() -> fmi2CallbackLogger {
    // SAFETY: identical C signature; `fmi2Status` is a C enum, passed as an int.
    unsafe {
        std::mem::transmute::<fmi2_test_logger::CLogger, fmi2CallbackLogger>(
            fmi2_test_logger::logger(),
        )
    }
}

/// One instance of `M` with its own collector and callback struct.
pub struct Fmu<M: Model> {
    pub log: Box<LogCollector>,
    pub callbacks: Box<fmi2CallbackFunctions>,
    pub c: fmi2Component,
    _m: PhantomData<M>,
}

// The component is driven by one thread at a time; moving it between threads is what masters do.
unsafe impl<M: Model> Send for Fmu<M> {}

pub fn callbacks_for(log: &LogCollector) -> fmi2CallbackFunctions {
    fmi2CallbackFunctions {
        logger: Some(c_logger()),
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: log.as_env(),
    }
}

impl<M: Model> Fmu<M> {
    /// Instantiate with `name`, the model's GUID, no resources, `loggingOn` true.
    pub fn new(name: &str) -> Self {
        Self::with(name, M::GUID, None, true).expect("instantiates")
    }

    /// Instantiate; `None` if fmi2Instantiate returned NULL.
    pub fn with(name: &str, guid: &str, resources: Option<&str>, logging_on: bool) -> Option<Self> {
        let log = Box::new(LogCollector::new());
        let callbacks = Box::new(callbacks_for(&log));
        let name = CString::new(name).unwrap();
        let guid = CString::new(guid).unwrap();
        let res = resources.map(|r| CString::new(r).unwrap());
        let c = unsafe {
            ffi::instantiate::<M>(
                name.as_ptr(),
                FMI2_CO_SIMULATION,
                guid.as_ptr(),
                res.as_ref().map_or(ptr::null(), |r| r.as_ptr()),
                &*callbacks,
                FMI2_FALSE,
                i32::from(logging_on),
            )
        };
        (!c.is_null()).then(|| Fmu {
            log,
            callbacks,
            c,
            _m: PhantomData,
        })
    }

    pub fn inst(&self) -> &Instance<M> {
        unsafe { &*self.c.cast::<Instance<M>>() }
    }

    pub fn state(&self) -> State {
        self.inst().state()
    }

    pub fn setup(&self, start: f64) -> fmi2Status {
        unsafe { ffi::setup_experiment::<M>(self.c, FMI2_FALSE, 0.0, start, FMI2_FALSE, 0.0) }
    }
    pub fn enter(&self) -> fmi2Status {
        unsafe { ffi::enter_initialization_mode::<M>(self.c) }
    }
    pub fn exit(&self) -> fmi2Status {
        unsafe { ffi::exit_initialization_mode::<M>(self.c) }
    }
    /// Setup at `start`, enter and exit initialisation.
    pub fn init(&self, start: f64) {
        assert_eq!(self.setup(start), fmi2Status::Ok);
        assert_eq!(self.enter(), fmi2Status::Ok);
        assert_eq!(self.exit(), fmi2Status::Ok);
    }
    pub fn step(&self, t: f64, h: f64) -> fmi2Status {
        unsafe { ffi::do_step::<M>(self.c, t, h, FMI2_FALSE) }
    }
    pub fn terminate(&self) -> fmi2Status {
        unsafe { ffi::terminate::<M>(self.c) }
    }
    pub fn reset(&self) -> fmi2Status {
        unsafe { ffi::reset::<M>(self.c) }
    }

    pub fn get_real(&self, vr: u32) -> Result<f64, fmi2Status> {
        let mut v = [f64::NAN];
        let s = unsafe { ffi::get_real::<M>(self.c, [vr].as_ptr(), 1, v.as_mut_ptr()) };
        if s == fmi2Status::Ok {
            Ok(v[0])
        } else {
            Err(s)
        }
    }
    pub fn set_real(&self, vr: u32, value: f64) -> fmi2Status {
        unsafe { ffi::set_real::<M>(self.c, [vr].as_ptr(), 1, [value].as_ptr()) }
    }
    pub fn get_integer(&self, vr: u32) -> Result<i32, fmi2Status> {
        let mut v = [i32::MIN];
        let s = unsafe { ffi::get_integer::<M>(self.c, [vr].as_ptr(), 1, v.as_mut_ptr()) };
        if s == fmi2Status::Ok {
            Ok(v[0])
        } else {
            Err(s)
        }
    }
    pub fn set_integer(&self, vr: u32, value: i32) -> fmi2Status {
        unsafe { ffi::set_integer::<M>(self.c, [vr].as_ptr(), 1, [value].as_ptr()) }
    }
    pub fn get_boolean(&self, vr: u32) -> Result<bool, fmi2Status> {
        let mut v = [-1];
        let s = unsafe { ffi::get_boolean::<M>(self.c, [vr].as_ptr(), 1, v.as_mut_ptr()) };
        if s == fmi2Status::Ok {
            Ok(v[0] != 0)
        } else {
            Err(s)
        }
    }
    pub fn set_boolean(&self, vr: u32, value: fmi2Boolean) -> fmi2Status {
        unsafe { ffi::set_boolean::<M>(self.c, [vr].as_ptr(), 1, [value].as_ptr()) }
    }
    pub fn get_string(&self, vr: u32) -> Result<String, fmi2Status> {
        let mut v: [*const c_char; 1] = [ptr::null()];
        let s = unsafe { ffi::get_string::<M>(self.c, [vr].as_ptr(), 1, v.as_mut_ptr()) };
        if s == fmi2Status::Ok {
            Ok(unsafe { CStr::from_ptr(v[0]) }
                .to_string_lossy()
                .into_owned())
        } else {
            Err(s)
        }
    }
    pub fn set_string(&self, vr: u32, value: &str) -> fmi2Status {
        let v = CString::new(value).unwrap();
        unsafe { ffi::set_string::<M>(self.c, [vr].as_ptr(), 1, [v.as_ptr()].as_ptr()) }
    }

    /// fmi2GetFMUstate into a new handle.
    pub fn get_state(&self) -> fmi2FMUstate {
        let mut s: fmi2FMUstate = ptr::null_mut();
        assert_eq!(
            unsafe { ffi::get_fmu_state::<M>(self.c, &mut s) },
            fmi2Status::Ok
        );
        s
    }
    pub fn set_state(&self, s: fmi2FMUstate) -> fmi2Status {
        unsafe { ffi::set_fmu_state::<M>(self.c, s) }
    }
    pub fn free_state(&self, mut s: fmi2FMUstate) -> fmi2Status {
        unsafe { ffi::free_fmu_state::<M>(self.c, &mut s) }
    }
    /// fmi2SerializedFMUstateSize + fmi2SerializeFMUstate.
    pub fn serialize(&self, s: fmi2FMUstate) -> Vec<u8> {
        let mut n = 0usize;
        assert_eq!(
            unsafe { ffi::serialized_fmu_state_size::<M>(self.c, s, &mut n) },
            fmi2Status::Ok
        );
        let mut buf = vec![0u8; n];
        let st = unsafe { ffi::serialize_fmu_state::<M>(self.c, s, buf.as_mut_ptr().cast(), n) };
        assert_eq!(st, fmi2Status::Ok);
        buf
    }
    /// fmi2DeSerializeFMUstate into a new handle.
    pub fn deserialize(&self, bytes: &[u8]) -> Result<fmi2FMUstate, fmi2Status> {
        let mut s: fmi2FMUstate = ptr::null_mut();
        let st = unsafe {
            ffi::de_serialize_fmu_state::<M>(self.c, bytes.as_ptr().cast(), bytes.len(), &mut s)
        };
        if st == fmi2Status::Ok {
            Ok(s)
        } else {
            Err(st)
        }
    }

    pub fn last_successful_time(&self) -> Result<f64, fmi2Status> {
        let mut v = f64::NAN;
        let s = unsafe { ffi::get_real_status::<M>(self.c, FMI2_LAST_SUCCESSFUL_TIME, &mut v) };
        if s == fmi2Status::Ok {
            Ok(v)
        } else {
            Err(s)
        }
    }
    pub fn terminated_status(&self) -> Result<bool, fmi2Status> {
        let mut v = -1;
        let s = unsafe { ffi::get_boolean_status::<M>(self.c, FMI2_TERMINATED, &mut v) };
        if s == fmi2Status::Ok {
            Ok(v != 0)
        } else {
            Err(s)
        }
    }

    pub fn records(&self) -> Vec<LogRecord> {
        self.log.records()
    }
    /// True if some logged message contains every one of `needles`.
    pub fn logged(&self, needles: &[&str]) -> bool {
        self.records()
            .iter()
            .any(|r| needles.iter().all(|n| r.message.contains(n)))
    }
    pub fn errors(&self) -> Vec<String> {
        self.records()
            .into_iter()
            .filter(|r| r.category == "logStatusError")
            .map(|r| r.message)
            .collect()
    }
}

impl<M: Model> Drop for Fmu<M> {
    fn drop(&mut self) {
        unsafe { ffi::free_instance::<M>(self.c) };
    }
}

/// A fresh folder under the system temp dir, unique to this process and `tag`.
pub fn temp_dir(tag: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("fmi2-test-{}-{tag}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

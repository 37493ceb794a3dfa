//! Layer overhead: ns per (fmi2SetReal + fmi2DoStep + fmi2GetReal) through the generic `ffi`
//! functions on a trivial model (one input, one output, `y = u` per step).

// `criterion_group!` defines `pub fn benches` without a doc comment.
#![allow(missing_docs)]

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use fmi2::types::{
    fmi2CallbackFunctions, fmi2CallbackLogger, fmi2Status, FMI2_CO_SIMULATION, FMI2_FALSE,
};
use fmi2::{
    ffi, Causality, Initial, InstanceContext, Logger, Model, ModelError, StepOutcome, VarType,
    Variability, Variable,
};
use std::ptr;

struct Echo {
    u: f64,
    y: f64,
}

static VARIABLES: &[Variable] = &[
    Variable {
        name: "u",
        vr: 0,
        ty: VarType::Real,
        causality: Causality::Input,
        variability: Variability::Continuous,
        initial: Initial::Exact,
    },
    Variable {
        name: "y",
        vr: 1,
        ty: VarType::Real,
        causality: Causality::Output,
        variability: Variability::Continuous,
        initial: Initial::Calculated,
    },
];

impl Model for Echo {
    const MODEL_IDENTIFIER: &'static str = "Echo";
    const GUID: &'static str = "{echo}";
    const VARIABLES: &'static [Variable] = VARIABLES;
    fn instantiate(_: &InstanceContext, _: &Logger) -> Result<Self, ModelError> {
        Ok(Echo { u: 0.0, y: 0.0 })
    }
    fn get_real(&self, vr: u32) -> Result<f64, ModelError> {
        Ok(if vr == 0 { self.u } else { self.y })
    }
    fn set_real(&mut self, _: u32, value: f64, _: &Logger) -> Result<(), ModelError> {
        self.u = value;
        Ok(())
    }
    fn exit_initialization(&mut self, _: &Logger) -> Result<(), ModelError> {
        Ok(())
    }
    fn do_step(&mut self, _: f64, _: f64, _: &Logger) -> StepOutcome {
        self.y = self.u;
        StepOutcome::Complete
    }
    fn save_state(&self) -> Vec<u8> {
        Vec::new()
    }
    fn restore_state(&mut self, _: &[u8]) -> Result<(), ModelError> {
        Ok(())
    }
}

fn overhead(c: &mut Criterion) {
    let callbacks = fmi2CallbackFunctions {
        // SAFETY: same C signature; fmi2Status is passed as the C enum's int.
        logger: Some(unsafe {
            std::mem::transmute::<fmi2_test_logger::CLogger, fmi2CallbackLogger>(
                fmi2_test_logger::logger(),
            )
        }),
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: ptr::null_mut(),
    };
    unsafe {
        let comp = ffi::instantiate::<Echo>(
            c"bench".as_ptr(),
            FMI2_CO_SIMULATION,
            c"{echo}".as_ptr(),
            ptr::null(),
            &callbacks,
            FMI2_FALSE,
            FMI2_FALSE,
        );
        assert!(!comp.is_null());
        assert_eq!(
            ffi::setup_experiment::<Echo>(comp, 0, 0.0, 0.0, 0, 0.0),
            fmi2Status::Ok
        );
        assert_eq!(ffi::enter_initialization_mode::<Echo>(comp), fmi2Status::Ok);
        assert_eq!(ffi::exit_initialization_mode::<Echo>(comp), fmi2Status::Ok);
        let h = 0.01;
        let mut t = 0.0;
        let vr_u = [0u32];
        let vr_y = [1u32];
        let mut y = [0.0f64];
        c.bench_function("set_real + do_step + get_real", |b| {
            b.iter(|| {
                let u = [black_box(t)];
                let s1 = ffi::set_real::<Echo>(comp, vr_u.as_ptr(), 1, u.as_ptr());
                let s2 = ffi::do_step::<Echo>(comp, t, h, 0);
                let s3 = ffi::get_real::<Echo>(comp, vr_y.as_ptr(), 1, y.as_mut_ptr());
                t += h;
                black_box((s1, s2, s3, y[0]))
            });
        });
        ffi::free_instance::<Echo>(comp);
    }
}

criterion_group!(benches, overhead);
criterion_main!(benches);

//! The FMI loop the benches time, written once: reset, configure, initialize at t = 0, then
//! `steps` fmi2DoStep calls each followed by one fmi2GetReal of the outputs, as a master runs an
//! FMU. Included with `#[path = "support/fmi_loop.rs"] mod fmi_loop;`.

use std::time::Instant;

use fmi_sys::fmi2::*;
use particle_drag_fmu::fmi2::*;

/// Asserts fmi2OK.
pub fn ok(status: fmi2Status, what: &str) {
    assert_eq!(status, fmi2Status_fmi2OK, "{what}");
}

/// One run of the live instance `c`: fmi2Reset, `configure` (which sets parameters through the
/// C API), fmi2SetupExperiment and initialization at t = 0, then `steps` communication steps of
/// `step` seconds, each followed by reading `outputs` into `values`. Returns the seconds of the
/// step loop alone.
///
/// # Safety
/// `c` must be a live instance of this library, and `values` as long as `outputs`.
pub unsafe fn timed_run(
    c: fmi2Component,
    configure: impl FnOnce(fmi2Component),
    steps: usize,
    step: f64,
    outputs: &[fmi2ValueReference],
    values: &mut [f64],
) -> f64 {
    assert_eq!(outputs.len(), values.len(), "one value per output");
    // SAFETY: the caller guarantees a live instance; the arrays have the lengths passed.
    unsafe {
        ok(fmi2Reset(c), "fmi2Reset");
        configure(c);
        ok(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), "fmi2SetupExperiment");
        ok(fmi2EnterInitializationMode(c), "fmi2EnterInitializationMode");
        ok(fmi2ExitInitializationMode(c), "fmi2ExitInitializationMode");
        let start = Instant::now();
        for k in 0..steps {
            ok(fmi2DoStep(c, k as f64 * step, step, 1), "fmi2DoStep");
            ok(fmi2GetReal(c, outputs.as_ptr(), values.len(), values.as_mut_ptr()), "fmi2GetReal");
            std::hint::black_box(&*values);
        }
        start.elapsed().as_secs_f64()
    }
}

//! The FMU's reference results (fmi-ls-ref, draft 1.0.0-alpha.1, as the Modelica Reference-FMUs
//! carry them): `extra/org.fmi-standard.fmi-ls-ref/fmi-ls-manifest.xml`, one `Related` entry per
//! file, and `<Name>_out.csv`, the outputs of the default experiment.
//!
//! The run goes through the model's own safe `Instance`, with the calls fmpy's `simulate_fmu`
//! makes (setup from the default experiment's start time, initialization, a step from each
//! communication point start + k·step to the next) and the start values of the scene;
//! `tests/python/test_reference_results.py` replays it with fmpy from the FMU and compares. A
//! cloud of more than [`PER_PARCEL_UP_TO`] parcels leaves its per-parcel outputs out (10⁴
//! parcels would be megabytes); its aggregates stay.

use std::sync::Arc;

use particle_drag_fmu::description::DEFAULT_EXPERIMENT;
use particle_drag_fmu::model::variables::{BaseType, Causality};
use particle_drag_fmu::model::{Failure, Instance, LogCategory, LogSink, Status};

use crate::Loaded;

/// The folder of the layered standard in the archive.
pub const FOLDER: &str = "extra/org.fmi-standard.fmi-ls-ref";

/// Clouds of up to this many parcels keep their per-parcel outputs in the reference results.
pub const PER_PARCEL_UP_TO: usize = 100;

/// Drops the run's log: a refused call is an error of its own.
struct Quiet;
impl LogSink for Quiet {
    fn log(&self, _: Status, _: LogCategory, _: &str) {}
}

/// The archive entries of the reference results of `scene`.
pub fn entries(scene: &Loaded) -> Result<Vec<(String, Vec<u8>)>, String> {
    let csv = format!("{}_out.csv", scene.name());
    let manifest = format!(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n\
         <fmiReferences\n    xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\"\n    \
         xmlns:fmi-ls=\"http://fmi-standard.org/fmi-ls-manifest\"\n    \
         fmi-ls:fmi-ls-name=\"org.fmi-standard.fmi-ls-ref\"\n    fmi-ls:fmi-ls-version=\"1.0.0-alpha.1\">\n    \
         <Related type=\"text/csv\" source=\"{csv}\" role=\"result\" description=\"Outputs of the default experiment\"/>\n\
         </fmiReferences>\n"
    );
    Ok(vec![
        (format!("{FOLDER}/fmi-ls-manifest.xml"), manifest.into_bytes()),
        (format!("{FOLDER}/{csv}"), default_experiment_csv(scene)?.into_bytes()),
    ])
}

/// A number of the default experiment.
fn experiment(key: &str) -> f64 {
    DEFAULT_EXPERIMENT.iter().find(|(k, _)| *k == key).and_then(|(_, v)| v.parse().ok()).expect("a number")
}

/// The outputs of `scene`'s default experiment as CSV: a header of quoted names (`"time"`
/// first), then one row per communication point, each number written so that it reads back to
/// the same bits.
pub fn default_experiment_csv(scene: &Loaded) -> Result<String, String> {
    let layout = &scene.layout;
    let per_parcel = layout.parcels() <= PER_PARCEL_UP_TO;
    let outputs: Vec<(u32, String, BaseType)> = layout
        .all()
        .enumerate()
        .filter(|(vr, v)| {
            v.causality == Causality::Output
                && (per_parcel || layout.entry(*vr as u32).is_some_and(|e| e.parcel.is_none()))
        })
        .map(|(vr, v)| (vr as u32, v.name.clone(), v.base))
        .collect();
    let fail = |what: &'static str| {
        move |e: Failure| format!("{}: the default experiment's {what} failed: {}", scene.name(), e.message)
    };
    let (start, stop, step) = (experiment("startTime"), experiment("stopTime"), experiment("stepSize"));
    let mut instance = Instance::new(Arc::new(layout.clone()), scene.description.guid.clone(), false, Box::new(Quiet));
    instance.setup_experiment(None, start, Some(stop)).map_err(fail("fmi2SetupExperiment"))?;
    instance.enter_initialization_mode().map_err(fail("initialization"))?;
    instance.exit_initialization_mode().map_err(fail("initialization"))?;
    let mut csv = String::from("\"time\"");
    for (_, name, _) in &outputs {
        csv.push_str(&format!(",\"{name}\""));
    }
    csv.push('\n');
    let steps = ((stop - start) / step).round() as usize;
    // The communication points as fmpy's simulate_fmu makes them: t_k = start + k·step, each step
    // from one to the next (so its size is their difference, not `step` to the bit).
    let point = |k: usize| start + k as f64 * step;
    for k in 0..=steps {
        if k > 0 {
            let (t, next) = (point(k - 1), point(k));
            instance.do_step(t, next - t).map_err(fail("fmi2DoStep"))?;
        }
        csv.push_str(&format!("{:?}", point(k)));
        for (vr, _, base) in &outputs {
            let value = match base {
                BaseType::Real => {
                    let mut out = [0.0];
                    instance.get_real(&[*vr], &mut out).map_err(fail("fmi2GetReal"))?;
                    format!("{:?}", out[0])
                }
                BaseType::Boolean => {
                    let mut out = [false];
                    instance.get_boolean(&[*vr], &mut out).map_err(fail("fmi2GetBoolean"))?;
                    (out[0] as u8).to_string()
                }
                _ => {
                    let mut out = [0];
                    instance.get_integer(&[*vr], &mut out).map_err(fail("fmi2GetInteger"))?;
                    out[0].to_string()
                }
            };
            csv.push(',');
            csv.push_str(&value);
        }
        csv.push('\n');
    }
    Ok(csv)
}

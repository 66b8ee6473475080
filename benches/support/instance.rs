//! A scene's instance driven through the safe Rust API, for the benches that time clouds without
//! the C ABI. Included with `#[path = "support/instance.rs"] mod instance;`.

use std::sync::Arc;

use particle_drag_fmu::description::Description;
use particle_drag_fmu::model::layout::Layout;
use particle_drag_fmu::model::{Instance, LogCategory, LogSink, Status};
use particle_drag_fmu::scene::Scene;

/// Drops every message.
struct Quiet;
impl LogSink for Quiet {
    fn log(&self, _: Status, _: LogCategory, _: &str) {}
}

/// An initialized instance of the scene `text`.
pub fn instance(text: &str) -> Instance {
    let layout = Arc::new(Layout::build(&Scene::parse("bench.toml", text).unwrap()).unwrap());
    let mut i = Instance::new(Arc::clone(&layout), Description::guid_of(&layout), false, Box::new(Quiet));
    i.setup_experiment(None, 0.0, None).unwrap();
    i.enter_initialization_mode().unwrap();
    i.exit_initialization_mode().unwrap();
    i
}

/// The median of `x`.
pub fn median(mut x: Vec<f64>) -> f64 {
    x.sort_by(f64::total_cmp);
    x[x.len() / 2]
}

//! An instance driven through the safe Rust API (no C ABI), for the tests that run scenes.

#![allow(dead_code)] // each test crate uses the helpers it needs

use std::sync::Arc;

use particle_drag_fmu::description::Description;
use particle_drag_fmu::model::layout::Layout;
use particle_drag_fmu::model::{Instance, LogCategory, LogSink, Status};
use particle_drag_fmu::scene::Scene;

/// Every integration method, by its scene name.
pub const METHODS: [&str; 7] = [
    "exponential_rosenbrock",
    "exponential_euler",
    "velocity_verlet",
    "explicit_euler",
    "rk4",
    "dopri5",
    "exponential_rosenbrock_43",
];

/// Drops every message.
pub struct Quiet;
impl LogSink for Quiet {
    fn log(&self, _: Status, _: LogCategory, _: &str) {}
}

/// An initialized instance of the scene `text`.
pub fn instance(text: &str) -> Instance {
    let layout = Arc::new(Layout::build(&Scene::parse("test.toml", text).unwrap()).unwrap());
    let guid = Description::of(&layout).guid;
    let mut i = Instance::new(layout, guid, false, Box::new(Quiet));
    i.setup_experiment(None, 0.0, None).unwrap();
    i.enter_initialization_mode().unwrap();
    i.exit_initialization_mode().unwrap();
    i
}

/// The value reference of `name`.
pub fn vr(i: &Instance, name: &str) -> u32 {
    i.layout().find(name).unwrap_or_else(|| panic!("no variable {name}"))
}

/// The Real `name` now.
pub fn get(i: &mut Instance, name: &str) -> f64 {
    let vr = vr(i, name);
    let mut out = [0.0];
    i.get_real(&[vr], &mut out).unwrap();
    out[0]
}

/// The Integer `name` now.
pub fn get_integer(i: &mut Instance, name: &str) -> i32 {
    let vr = vr(i, name);
    let mut out = [0];
    i.get_integer(&[vr], &mut out).unwrap();
    out[0]
}

/// Sets the Real `name`.
pub fn set(i: &mut Instance, name: &str, value: f64) {
    let vr = vr(i, name);
    i.set_real(&[vr], &[value]).unwrap();
}

/// `steps` steps of `h`, each returning fmi2OK.
pub fn run(i: &mut Instance, steps: usize, h: f64) {
    for _ in 0..steps {
        let t = i.last_successful_time();
        assert_eq!(i.do_step(t, h).unwrap(), Status::Ok);
    }
}

/// The vector `stem.x|y|z` now.
pub fn vector(i: &mut Instance, stem: &str) -> [f64; 3] {
    ["x", "y", "z"].map(|c| get(i, &format!("{stem}.{c}")))
}

/// Every Real of `i` now, as bits.
pub fn every_real(i: &mut Instance) -> Vec<u64> {
    let layout = i.layout().clone();
    let vrs: Vec<u32> = (0..layout.len() as u32)
        .filter(|&vr| layout.variable(vr).unwrap().base == particle_drag_fmu::model::variables::BaseType::Real)
        .collect();
    let mut out = vec![0.0; vrs.len()];
    i.get_real(&vrs, &mut out).unwrap();
    out.iter().map(|x| x.to_bits()).collect()
}

//! # particle-drag-fmu
//!
//! A solid sphere moving through a fluid under Schiller–Naumann drag (and whatever other effects
//! a scene calls for), packaged as an FMI 2.0 Co-Simulation FMU. The default FMU has model
//! identifier `ParticleDrag`; every scene FMU holds the same library under its own name.
//!
//! The crate is layered so that each layer can be tested on its own, and each uses only the
//! layers above it in this list:
//!
//! * [`physics`]: the drag laws, particle and fluid properties, and every effect linearised into
//!   one force contract ([`physics::Forces`]). Pure functions, no FMI types.
//! * [`solver`]: integration methods that advance a particle state over one interval, the
//!   step-size controller and the statistics they report; [`solver::batch`] runs exponential Euler
//!   across parcels in vector lanes, with the instruction set chosen at run time.
//! * [`scene`]: the scene file (TOML) and its checks, with errors that name the file, the line
//!   and the key; [`scene::sampling`] the seeded draws of a cloud.
//! * [`model`]: the variable layout built from a scene ([`model::layout`], its quantities declared
//!   in one table), the FMI 2.0 life-cycle state machine, the [`model::Body`] an instance moves (one
//!   particle or a cloud), the instance's own threads ([`model::workers`]) and the safe
//!   [`model::Instance`] API, which returns `Result`s.
//! * [`description`] and [`docs`]: `modelDescription.xml`, its GUID ([`description::guid`]) and
//!   the documentation, generated from a layout.
//! * [`fmi2`]: the 34 exported `extern "C"` functions, each a thin shim that catches panics,
//!   checks the call against the state machine and delegates to [`model::Instance`].

// Every public item says what it is: the docs are part of the product (docs.rs, the FMU's
// documentation), and a gate keeps them from going missing.
#![deny(missing_docs)]

pub mod decimal;
pub mod description;
pub mod docs;
pub mod fmi2;
pub mod model;
pub mod physics;
pub mod scene;
pub mod solver;

/// The FMI model identifier: the name of the shared library inside the `.fmu`.
pub const MODEL_IDENTIFIER: &str = "ParticleDrag";

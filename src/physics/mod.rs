//! The physics of one rigid sphere in a uniform fluid.
//!
//! Everything here is a pure function of plain numbers: no FMI types, no state machine, no
//! allocation. Units are SI throughout (m, s, kg).

pub mod drag;
pub mod effects;
pub mod fluid;
pub mod particle;
pub mod vector;

pub use drag::{DragEvaluation, DragLaw, DragModel};
pub use effects::{EffectKind, Forces, Linearised};
pub use fluid::Fluid;
pub use particle::Particle;
pub use vector::{Vec3, safe_norm};

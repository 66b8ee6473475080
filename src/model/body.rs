//! What an instance moves: one particle, or a cloud of parcels (or nothing yet, before the start
//! values are loaded). One type with the cases, so that code that needs one of them matches on it
//! rather than expecting a side field to be set.

use crate::solver::State;

use super::cloud::Cloud;

/// The moving part of an instance's state.
#[derive(Clone, Debug, PartialEq)]
pub enum Body {
    /// Not loaded yet: from fmi2Instantiate (or fmi2Reset) to the first read of an output in
    /// initialization mode, or fmi2ExitInitializationMode, which load it from the start values
    /// set by then. So instantiating a cloud scene costs nothing that grows with the cloud, and a
    /// master that sets parameters before initializing has the cloud drawn once, from them.
    Unloaded,
    /// A one-particle scene: the particle's position and velocity.
    Particle(State),
    /// A cloud scene: every parcel (boxed: a cloud's buffers are many times a particle's state).
    Cloud(Box<Cloud>),
}

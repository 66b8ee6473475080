//! What an instance moves: one particle, or a cloud of parcels. One type with the two cases, so
//! that code that needs one of them matches on it rather than expecting a side field to be set.

use crate::solver::State;

use super::cloud::Cloud;

/// The moving part of an instance's state.
#[derive(Clone, Debug, PartialEq)]
pub enum Body {
    /// A one-particle scene: the particle's position and velocity.
    Particle(State),
    /// A cloud scene: every parcel (boxed: a cloud's buffers are many times a particle's state).
    Cloud(Box<Cloud>),
}

//! What an integration cost.

/// Counters of one call to [`super::Method::advance`].
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Stats {
    /// Internal steps accepted.
    pub accepted: u64,
    /// Internal steps rejected by the error control.
    pub rejected: u64,
    /// Evaluations of the drag law.
    pub drag_evaluations: u64,
}

impl Stats {
    /// Attempts made: accepted plus rejected.
    pub fn attempts(&self) -> u64 {
        self.accepted + self.rejected
    }
}

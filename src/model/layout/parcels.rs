//! The per-parcel variables of a cloud: one template per quantity and component, not one
//! [`Variable`] per parcel, so that a layout's size does not grow with the cloud.

use super::Variable;

/// One per-parcel quantity of a cloud: `count` parcels × its components, from `first` on.
#[derive(Clone, Debug, PartialEq)]
pub(super) struct ParcelBlock {
    pub(super) first: u32,
    pub(super) count: u32,
    /// One variable per component, its name with `#` where the parcel's number (from 1) goes.
    pub(super) templates: Vec<Variable>,
}

/// One per-parcel variable of every parcel, for the docs.
#[derive(Clone, Copy, Debug)]
pub struct ParcelTemplate<'a> {
    /// The variable, its name with `#` for the parcel's number.
    pub variable: &'a Variable,
    /// Value reference of parcel 1's.
    pub first: u32,
    /// Parcels.
    pub count: usize,
    /// Value references from one parcel's to the next's.
    pub stride: usize,
}

impl ParcelTemplate<'_> {
    /// `particle[i].…` with the range of i.
    pub fn name(&self) -> String {
        self.variable.name.replacen('#', &format!("i = 1..{}", self.count), 1)
    }

    /// The value references, as a formula.
    pub fn references(&self) -> String {
        if self.stride == 1 {
            format!("{} + (i - 1)", self.first)
        } else {
            format!("{} + {}*(i - 1)", self.first, self.stride)
        }
    }
}

/// `template`'s name for parcel `i` (from 0): `particle[i+1].…`.
pub(super) fn parcel_name(template: &str, i: usize) -> String {
    template.replacen('#', &(i + 1).to_string(), 1)
}

/// `template` as the variable of parcel `i`.
pub(super) fn named(template: &Variable, i: usize) -> Variable {
    Variable {
        name: parcel_name(&template.name, i),
        description: parcel_name(&template.description, i),
        ..template.clone()
    }
}

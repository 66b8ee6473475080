//! The variable layout built from a scene: which variables the FMU has, in which order, with
//! which value references, and what each one stands for.
//!
//! A [`Layout`] is built once per scene ([`Layout::build`]). Every variable names the
//! [`Quantity`] it holds and its component, so the getters, the setters, the checks, the model
//! description and the docs all dispatch on the quantity: there is no fallback arm that would
//! silently answer 0 for a variable nobody wired up. A quantity of three components occupies three
//! consecutive value references, `offset + component`; [`Layout::vr`] gives the offset.
//!
//! The order is fixed: fluid inputs, particle parameters, effect parameters, solver parameters,
//! outputs. For the default scene it is the order the FMU has always had, so its value references
//! and its model description do not change.

mod builder;
mod parcels;
mod quantity;

use std::borrow::Cow;
use std::ops::Range;

use crate::physics::{DragLaw, EffectKind};
use crate::scene::{CloudScene, Domain, Profile};

use super::variables::{BaseType, Causality, Initial, Unit, Variability};
use parcels::{ParcelBlock, named, parcel_name};

pub use parcels::ParcelTemplate;
pub use quantity::{Computed, Quantity};

/// One model variable.
#[derive(Clone, Debug, PartialEq)]
pub struct Variable {
    /// Structured name, e.g. `fluid.velocity.x`.
    pub name: String,
    /// What it means, for the model description and the docs.
    pub description: String,
    /// What it holds.
    pub quantity: Quantity,
    /// Which component of a vector quantity (0 for scalars).
    pub component: usize,
    /// Base type.
    pub base: BaseType,
    /// Causality.
    pub causality: Causality,
    /// Variability.
    pub variability: Variability,
    /// `initial` attribute (`None` for inputs, which must not have one).
    pub initial: Option<Initial>,
    /// Start value (`None` for calculated outputs; Booleans as 0/1).
    pub start: Option<f64>,
    /// Unit (Real variables only).
    pub unit: Option<Unit>,
    /// Accepted values.
    pub domain: Domain,
    /// For outputs: the value references of the inputs and parameters the value is computed
    /// from. The `Outputs` dependencies are the inputs among them; `InitialUnknowns` lists all.
    pub depends_on: Vec<u32>,
}

/// The variables of one scene.
#[derive(Clone, Debug, PartialEq)]
pub struct Layout {
    /// The model name (modelIdentifier).
    pub name: String,
    /// The model description's `description`.
    pub description: String,
    /// The drag law (fixed by the scene, not a parameter).
    pub drag: DragLaw,
    /// The effects the scene declares (switchable or not), in [`EffectKind`] order.
    pub effects: Vec<EffectVariables>,
    /// The cloud, in a cloud scene: what its parcels are drawn from.
    pub cloud: Option<CloudScene>,
    /// The fluid's cells, in a scene with `[fluid.profile]`: then the fluid inputs are per cell.
    pub profile: Option<Profile>,
    /// Every variable but the per-parcel ones, indexed by value reference.
    pub variables: Vec<Variable>,
    /// The per-parcel variables, after all the others: value reference
    /// `first + parcel·components + component`.
    blocks: Vec<ParcelBlock>,
    /// The value reference of each quantity's first component, by [`Quantity`] position.
    offsets: [Option<u32>; Quantity::ALL.len()],
    /// The value references of the inputs, in order: what every doStep checks (the parameters and
    /// outputs, most of the variables, need no check there).
    inputs: Vec<u32>,
}

/// One effect the scene declares, and the value references of its variables.
#[derive(Clone, Debug, PartialEq)]
pub struct EffectVariables {
    /// Which.
    pub kind: EffectKind,
    /// Its `<effect>.enabled` parameter, if the scene makes it switchable.
    pub switch: Option<u32>,
    /// Its parameters' components, one after another ([`crate::physics::effects::Effect::from_values`]'s order).
    pub parameters: Range<u32>,
}

/// Where a value reference points: a variable, and the parcel (from 0) for a per-parcel one.
#[derive(Clone, Copy, Debug)]
pub struct Entry<'a> {
    /// The variable (for a per-parcel one, its template: the name holds `#`).
    pub variable: &'a Variable,
    /// The parcel, for a per-parcel variable.
    pub parcel: Option<usize>,
}

impl Layout {
    /// Whether the scene declares the effect `kind`.
    pub fn has_effect(&self, kind: EffectKind) -> bool {
        self.effects.iter().any(|e| e.kind == kind)
    }

    /// The value reference of `quantity`'s first component, if the scene has it (never for a
    /// [`Quantity::shared`] one).
    pub fn vr(&self, quantity: Quantity) -> Option<u32> {
        self.offsets[quantity.index()]
    }

    /// The value references of the inputs (never per parcel), in order.
    pub fn inputs(&self) -> &[u32] {
        &self.inputs
    }

    /// The number of cells of the fluid inputs: the profile's, or 1 for a uniform fluid.
    pub fn cells(&self) -> usize {
        self.profile.as_ref().map_or(1, |p| p.cells)
    }

    /// Number of variables (value references 0..len).
    pub fn len(&self) -> usize {
        self.variables.len() + self.blocks.iter().map(|b| b.count as usize * b.templates.len()).sum::<usize>()
    }

    /// Whether the layout has no variable (never: every scene has the fluid inputs).
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Parcels in the cloud (0 in a one-particle scene).
    pub fn parcels(&self) -> usize {
        self.cloud.as_ref().map_or(0, |c| c.count)
    }

    /// Where `vr` points, without building a per-parcel variable's name: what the getters and
    /// setters need.
    pub fn entry(&self, vr: u32) -> Option<Entry<'_>> {
        if let Some(variable) = self.variables.get(vr as usize) {
            return Some(Entry { variable, parcel: None });
        }
        let block = self.blocks.iter().rev().find(|b| b.first <= vr)?;
        let offset = (vr - block.first) as usize;
        let components = block.templates.len();
        let parcel = offset / components;
        (parcel < block.count as usize)
            .then(|| Entry { variable: &block.templates[offset % components], parcel: Some(parcel) })
    }

    /// The variable with value reference `vr` (a per-parcel one named for its parcel).
    pub fn variable(&self, vr: u32) -> Option<Cow<'_, Variable>> {
        let entry = self.entry(vr)?;
        Some(match entry.parcel {
            None => Cow::Borrowed(entry.variable),
            Some(i) => Cow::Owned(named(entry.variable, i)),
        })
    }

    /// The name of `vr`'s variable.
    pub fn name_of(&self, vr: u32) -> Option<String> {
        let entry = self.entry(vr)?;
        Some(match entry.parcel {
            None => entry.variable.name.clone(),
            Some(i) => parcel_name(&entry.variable.name, i),
        })
    }

    /// Every variable in value-reference order.
    pub fn all(&self) -> impl Iterator<Item = Cow<'_, Variable>> {
        let parcels = self.blocks.iter().flat_map(|b| {
            (0..b.count as usize).flat_map(move |i| b.templates.iter().map(move |t| Cow::Owned(named(t, i))))
        });
        self.variables.iter().map(Cow::Borrowed).chain(parcels)
    }

    /// The per-parcel variables, one per quantity and component.
    pub fn parcel_templates(&self) -> impl Iterator<Item = ParcelTemplate<'_>> {
        self.blocks.iter().flat_map(|b| {
            b.templates.iter().enumerate().map(move |(c, variable)| ParcelTemplate {
                variable,
                first: b.first + c as u32,
                count: b.count as usize,
                stride: b.templates.len(),
            })
        })
    }

    /// The value reference of `quantity`, component `c`, of parcel `i` (from 0), if the scene has
    /// it.
    pub fn parcel_vr(&self, quantity: Quantity, i: usize, c: usize) -> Option<u32> {
        self.vr(quantity).map(|first| first + (i * quantity.components() + c) as u32)
    }

    /// The value reference of the variable named `name`.
    pub fn find(&self, name: &str) -> Option<u32> {
        if let Some(i) = self.variables.iter().position(|v| v.name == name) {
            return Some(i as u32);
        }
        // `particle[i].…`: look the template up, then the parcel.
        let rest = name.strip_prefix("particle[")?;
        let (number, tail) = rest.split_once(']')?;
        let i: usize = number.parse::<usize>().ok().filter(|i| *i >= 1 && number == i.to_string())?;
        let template = format!("particle[#]{tail}");
        self.blocks.iter().find_map(|b| {
            let c = b.templates.iter().position(|t| t.name == template)?;
            (i <= b.count as usize).then(|| b.first + ((i - 1) * b.templates.len() + c) as u32)
        })
    }

    /// Every unit the variables use, in the order of `<UnitDefinitions>`.
    pub fn units(&self) -> Vec<Unit> {
        let templates = self.blocks.iter().flat_map(|b| b.templates.iter());
        let used: Vec<Option<Unit>> = self.variables.iter().chain(templates).map(|v| v.unit).collect();
        Unit::ALL.into_iter().filter(|u| used.contains(&Some(*u))).collect()
    }
}

#[cfg(test)]
mod tests;

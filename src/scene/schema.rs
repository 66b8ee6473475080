//! The scene file as written: TOML read through serde, every key optional but `model.name`,
//! unknown keys refused, every number kept with its place in the file for the checks that
//! follow ([`super::Scene::parse`]).

use std::collections::BTreeMap;

use serde::Deserialize;
use toml::Spanned;

/// A number with its byte span in the file.
pub type Number = Spanned<f64>;
/// A 3-vector `[x, y, z]` with its byte span in the file.
pub type Vector = Spanned<[f64; 3]>;

/// The whole file.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SceneFile {
    /// `[model]`: names the FMU.
    pub model: ModelSection,
    /// `[fluid]`: start values of the fluid inputs.
    #[serde(default)]
    pub fluid: FluidSection,
    /// `[particle]`: start values of the particle parameters (not with `[cloud]`).
    pub particle: Option<Spanned<ParticleSection>>,
    /// `[cloud]`: many parcels instead of the one particle.
    pub cloud: Option<Spanned<super::cloud::CloudSection>>,
    /// `[solver]`: start values of the solver parameters.
    #[serde(default)]
    pub solver: SolverSection,
    /// `[effects.*]`: what acts on the particle besides drag, and which drag law.
    #[serde(default)]
    pub effects: EffectTables,
    /// `[outputs]`: which outputs the FMU has.
    pub outputs: Option<Spanned<OutputsSection>>,
}

/// `[model]`.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ModelSection {
    /// The model name: the modelIdentifier, the shared library's name and the `.fmu`'s name.
    pub name: Spanned<String>,
    /// One line for the model description's `description` attribute.
    pub description: Option<String>,
}

/// `[fluid]`.
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FluidSection {
    /// ρf \[kg/m³\].
    pub density: Option<Number>,
    /// μf \[Pa·s\].
    pub viscosity: Option<Number>,
    /// u_f \[m/s\].
    pub velocity: Option<Vector>,
    /// `[fluid.profile]`: the fluid per cell along one axis of the cloud's domain.
    pub profile: Option<Spanned<super::profile::ProfileSection>>,
}

/// `[particle]`.
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ParticleSection {
    /// r \[m\].
    pub radius: Option<Number>,
    /// ρp \[kg/m³\].
    pub density: Option<Number>,
    /// Position at the start time \[m\].
    pub initial_position: Option<Vector>,
    /// Velocity at the start time \[m/s\].
    pub initial_velocity: Option<Vector>,
}

/// `[solver]`.
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SolverSection {
    /// An item name of the `SolverMethod` enumeration.
    pub method: Option<Spanned<String>>,
    /// Relative tolerance of the error-controlled methods.
    pub tolerance: Option<Number>,
    /// Internal step of the fixed-step methods \[s\]; 0 = one per communication step.
    pub step: Option<Number>,
}

/// One `[effects.<name>]` table: its keys and values, each with its place in the file. What
/// the keys may be is the effect's to say ([`super::effects`]).
pub type EffectTable = BTreeMap<Spanned<String>, Spanned<toml::Value>>;

/// `[effects]`: one optional table per effect, by name.
pub type EffectTables = BTreeMap<Spanned<String>, Spanned<EffectTable>>;

/// `[outputs]`: the groups of outputs the FMU has. Without the table every output is there;
/// with it, exactly the ones listed.
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OutputsSection {
    /// Of `position`, `velocity`, `drag_force`, `reynolds` (per parcel in a cloud scene).
    #[serde(default)]
    pub particle: Vec<Spanned<String>>,
    /// Of `steps`.
    #[serde(default)]
    pub solver: Vec<Spanned<String>>,
    /// Of the cloud aggregates ([`super::CLOUD_OUTPUTS`]; cloud scenes only).
    pub cloud: Option<Spanned<Vec<Spanned<String>>>>,
}

//! Scenes: which effects act on the particle, with which start values, and which outputs the
//! FMU has — read from a TOML file.
//!
//! A scene is parsed in two stages. [`schema`] reads the TOML through serde (unknown keys and
//! wrong types are refused there, with the line and the key), and [`Scene::parse`] turns it
//! into a [`Scene`]: defaults filled in, names looked up, and the rules between effects checked
//! (buoyancy needs gravity). The start values keep their place in the file, so that the model
//! layout built from the scene ([`crate::model::layout`]) can check each one against the domain
//! of its variable and name the line of a value it refuses.
//!
//! The scene the default `ParticleDrag.fmu` is built from is [`DEFAULT_SCENE`].

mod boundary;
pub mod cloud;
mod domain;
pub mod effects;
mod error;
pub mod forms;
pub mod injection;
pub mod profile;
pub mod sampling;
pub mod schema;

use std::ops::Range;

pub use boundary::{CloudDomain, Face, WallLaw};
pub use cloud::CloudScene;
pub use domain::Domain;
pub use effects::{DeclaredEffect, Effects};
pub use error::SceneError;
use error::Source;
pub use forms::{ScalarSpec, VectorSpec};
pub use injection::{InjectionPlace, InjectionScene, InjectionVelocity, ParcelRate};
pub use profile::{Interpolation, Profile};

use crate::solver::MethodKind;

/// The scene of the default `ParticleDrag.fmu`: drag, with gravity and buoyancy switchable by
/// parameters and off at the start, every output.
pub const DEFAULT_SCENE: &str = include_str!("../../examples/scenes/particle-drag.toml");

/// The file name under which [`DEFAULT_SCENE`] is reported.
pub const DEFAULT_SCENE_FILE: &str = "examples/scenes/particle-drag.toml";

/// A value from the scene, with its byte span in the file (`None` for a default).
#[derive(Clone, Debug, PartialEq)]
pub struct Located<T> {
    /// The value.
    pub value: T,
    /// Where it is written, if it is.
    pub span: Option<Range<usize>>,
}

impl<T> Located<T> {
    fn new(value: Option<toml::Spanned<T>>, default: T) -> Self {
        match value {
            Some(v) => {
                let span = Some(v.span());
                Located { value: v.into_inner(), span }
            }
            None => Located { value: default, span: None },
        }
    }
}

/// Start values of the fluid inputs.
#[derive(Clone, Debug, PartialEq)]
pub struct FluidStart {
    /// ρf \[kg/m³\] (default 1.2: air).
    pub density: Located<f64>,
    /// μf \[Pa·s\] (default 1.8e-5: air).
    pub viscosity: Located<f64>,
    /// u_f \[m/s\] (default at rest).
    pub velocity: Located<[f64; 3]>,
    /// The fluid per cell along one axis of the domain (`[fluid.profile]`), if the scene has
    /// one: then the fluid inputs are per cell, and their start values are the profile's.
    pub profile: Option<Profile>,
}

/// Start values of the particle parameters.
#[derive(Clone, Debug, PartialEq)]
pub struct ParticleStart {
    /// r \[m\] (default 50 µm).
    pub radius: Located<f64>,
    /// ρp \[kg/m³\] (default 2650: quartz sand).
    pub density: Located<f64>,
    /// Position at the start time \[m\] (default the origin).
    pub initial_position: Located<[f64; 3]>,
    /// Velocity at the start time \[m/s\] (default at rest).
    pub initial_velocity: Located<[f64; 3]>,
}

/// Start values of the solver parameters.
#[derive(Clone, Debug, PartialEq)]
pub struct SolverStart {
    /// The integration method (default exponential_rosenbrock).
    pub method: MethodKind,
    /// Relative tolerance (default 1e-9).
    pub tolerance: Located<f64>,
    /// Fixed internal step \[s\] (default 0: one per communication step).
    pub step: Located<f64>,
}

/// The cloud aggregates a scene asks for.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub struct CloudOutputs {
    /// `cloud.count`.
    pub count: bool,
    /// `cloud.mass`.
    pub mass: bool,
    /// `cloud.mean_position.x|y|z`.
    pub mean_position: bool,
    /// `cloud.mean_velocity.x|y|z`.
    pub mean_velocity: bool,
    /// `cloud.max_reynolds`.
    pub max_reynolds: bool,
    /// `cloud.force_on_fluid.x|y|z`.
    pub force_on_fluid: bool,
    /// `cloud.force_coefficient`.
    pub force_coefficient: bool,
    /// `cloud.escaped_count`, `cloud.escaped_mass`, per face, `cloud.mean_residence_time`.
    pub escaped: bool,
    /// `outlet.<face>.mass_flow` for each face of `cloud.domain.faces` (only where listed).
    pub outlets: bool,
    /// `wall.<face>.deposited_mass` for each wall that deposits.
    pub walls: bool,
}

/// The outputs a scene asks for. In a cloud scene the particle outputs are per parcel.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Outputs {
    /// `particle.position.x|y|z`.
    pub position: bool,
    /// `particle.velocity.x|y|z`.
    pub velocity: bool,
    /// `particle.drag_force.x|y|z`.
    pub drag_force: bool,
    /// `particle.reynolds`.
    pub reynolds: bool,
    /// `solver.steps`.
    pub solver_steps: bool,
    /// The cloud aggregates (none in a one-particle scene).
    pub cloud: CloudOutputs,
}

impl Outputs {
    /// Every output of a one-particle scene: what a scene without an `[outputs]` table has.
    pub const ALL: Outputs = Outputs {
        position: true,
        velocity: true,
        drag_force: true,
        reynolds: true,
        solver_steps: true,
        cloud: CloudOutputs {
            count: false,
            mass: false,
            mean_position: false,
            mean_velocity: false,
            max_reynolds: false,
            force_on_fluid: false,
            force_coefficient: false,
            escaped: false,
            outlets: false,
            walls: false,
        },
    };
}

/// A cloud of more parcels than this has no per-parcel outputs unless the scene lists them.
pub const PER_PARCEL_OUTPUTS_UP_TO: usize = 100;

/// The names the `[outputs]` table takes, per group.
pub const PARTICLE_OUTPUTS: [&str; 4] = ["position", "velocity", "drag_force", "reynolds"];
/// The names the `[outputs]` table takes in `solver`.
pub const SOLVER_OUTPUTS: [&str; 1] = ["steps"];
/// The names the `[outputs]` table takes in `cloud` (`escaped` needs a `[cloud.domain]`,
/// `outlets` its `faces`, `walls` a wall that deposits). `outlets` is there only where listed: a scene without an `[outputs]`
/// table has every other one.
pub const CLOUD_OUTPUTS: [&str; 10] = [
    "count",
    "mass",
    "mean_position",
    "mean_velocity",
    "max_reynolds",
    "force_on_fluid",
    "force_coefficient",
    "escaped",
    "outlets",
    "walls",
];

/// A checked scene.
#[derive(Clone, Debug, PartialEq)]
pub struct Scene {
    /// The file it came from, for messages.
    pub file: String,
    /// The TOML text as written; it travels in the FMU as `resources/scene.toml`.
    pub text: String,
    /// The model name (modelIdentifier).
    pub name: String,
    /// The model description's `description`, if the scene gives one.
    pub description: Option<String>,
    /// Fluid start values.
    pub fluid: FluidStart,
    /// Particle start values (one-particle scenes).
    pub particle: ParticleStart,
    /// The cloud, in a cloud scene.
    pub cloud: Option<CloudScene>,
    /// Solver start values.
    pub solver: SolverStart,
    /// The effects.
    pub effects: Effects,
    /// The outputs.
    pub outputs: Outputs,
}

/// `name` as an item of `items`, or an error listing them.
fn item<T: Copy>(
    source: &Source,
    key: &str,
    value: Option<toml::Spanned<String>>,
    default: T,
    items: &[T],
    name: impl Fn(T) -> &'static str,
) -> Result<T, SceneError> {
    let Some(value) = value else { return Ok(default) };
    items.iter().copied().find(|&i| name(i) == value.get_ref()).ok_or_else(|| {
        let known: Vec<&str> = items.iter().map(|&i| name(i)).collect();
        source.error(
            Some(value.span()),
            key,
            format!("unknown value \"{}\" (one of: {})", value.get_ref(), known.join(", ")),
        )
    })
}

/// Whether `name` can be a modelIdentifier: a C identifier (it names the library's symbols'
/// file and the `.fmu`).
fn is_identifier(name: &str) -> bool {
    let mut chars = name.chars();
    chars.next().is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '_')
}

/// The `[outputs]` table: the groups and names it lists, checked; without the table every
/// output (a cloud of more than [`PER_PARCEL_OUTPUTS_UP_TO`] parcels: none per parcel).
fn outputs(
    source: &Source,
    raw: Option<toml::Spanned<schema::OutputsSection>>,
    cloud: Option<&CloudScene>,
) -> Result<Outputs, SceneError> {
    let all_cloud = |c: &CloudScene| CloudOutputs {
        count: true,
        mass: true,
        mean_position: true,
        mean_velocity: true,
        max_reynolds: true,
        force_on_fluid: true,
        force_coefficient: true,
        escaped: c.domain.is_some(),
        outlets: false,
        walls: c.domain.as_ref().is_some_and(|d| d.deposit_walls().next().is_some()),
    };
    let Some(table) = raw else {
        return Ok(match cloud {
            None => Outputs::ALL,
            Some(c) => {
                let per_parcel = c.count <= PER_PARCEL_OUTPUTS_UP_TO;
                Outputs {
                    position: per_parcel,
                    velocity: per_parcel,
                    drag_force: per_parcel,
                    reynolds: per_parcel,
                    solver_steps: true,
                    cloud: all_cloud(c),
                }
            }
        });
    };
    let table_span = table.span();
    let table = table.into_inner();
    let listed = |group: &str, names: &[toml::Spanned<String>], known: &[&str]| {
        for n in names {
            if !known.contains(&n.get_ref().as_str()) {
                return Err(source.error(
                    Some(n.span()),
                    &format!("outputs.{group}"),
                    format!("unknown output \"{}\" (one of: {})", n.get_ref(), known.join(", ")),
                ));
            }
        }
        Ok(names.iter().map(|n| n.get_ref().clone()).collect::<Vec<String>>())
    };
    let particle_names = listed("particle", &table.particle, &PARTICLE_OUTPUTS)?;
    let solver_names = listed("solver", &table.solver, &SOLVER_OUTPUTS)?;
    let cloud_names = match (&table.cloud, cloud) {
        (None, None) => Vec::new(),
        (None, Some(c)) => {
            let all = all_cloud(c);
            let implied =
                |n: &&&str| (**n != "escaped" || all.escaped) && (**n != "walls" || all.walls) && **n != "outlets";
            CLOUD_OUTPUTS.iter().filter(implied).map(|n| n.to_string()).collect()
        }
        (Some(names), None) => {
            return Err(source.error(Some(names.span()), "outputs.cloud", "cloud outputs need a [cloud] table"));
        }
        (Some(names), Some(c)) => {
            let names = listed("cloud", names.get_ref(), &CLOUD_OUTPUTS)?;
            if let Some(n) = table.cloud.as_ref().and_then(|t| t.get_ref().iter().find(|n| n.get_ref() == "escaped"))
                && c.domain.is_none()
            {
                return Err(source.error(
                    Some(n.span()),
                    "outputs.cloud",
                    "\"escaped\" needs a [cloud.domain] to escape from",
                ));
            }
            if let Some(n) = table.cloud.as_ref().and_then(|t| t.get_ref().iter().find(|n| n.get_ref() == "outlets"))
                && c.domain.as_ref().is_none_or(|d| d.faces.is_empty())
            {
                return Err(source.error(
                    Some(n.span()),
                    "outputs.cloud",
                    "\"outlets\" needs cloud.domain.faces: the faces whose mass flow is an output",
                ));
            }
            if let Some(n) = table.cloud.as_ref().and_then(|t| t.get_ref().iter().find(|n| n.get_ref() == "walls"))
                && c.domain.as_ref().is_none_or(|d| d.deposit_walls().next().is_none())
            {
                return Err(source.error(
                    Some(n.span()),
                    "outputs.cloud",
                    "\"walls\" needs a cloud.domain.walls entry that deposits",
                ));
            }
            names
        }
    };
    if particle_names.is_empty() && solver_names.is_empty() && cloud_names.is_empty() {
        return Err(source.error(
            Some(table_span),
            "outputs",
            "lists no output: an FMU needs at least one (leave the table out for every output)",
        ));
    }
    let particle = |name: &str| particle_names.iter().any(|n| n == name);
    let solver = |name: &str| solver_names.iter().any(|n| n == name);
    let in_cloud = |name: &str| cloud_names.iter().any(|n| n == name);
    Ok(Outputs {
        position: particle("position"),
        velocity: particle("velocity"),
        drag_force: particle("drag_force"),
        reynolds: particle("reynolds"),
        solver_steps: solver("steps"),
        cloud: CloudOutputs {
            count: in_cloud("count"),
            mass: in_cloud("mass"),
            mean_position: in_cloud("mean_position"),
            mean_velocity: in_cloud("mean_velocity"),
            max_reynolds: in_cloud("max_reynolds"),
            force_on_fluid: in_cloud("force_on_fluid"),
            force_coefficient: in_cloud("force_coefficient"),
            escaped: in_cloud("escaped"),
            outlets: in_cloud("outlets"),
            walls: in_cloud("walls"),
        },
    })
}

impl Scene {
    /// The scene in `text`, read from `file` (named in every error).
    pub fn parse(file: &str, text: &str) -> Result<Scene, SceneError> {
        let source = Source { file, text };
        let raw: schema::SceneFile = toml::from_str(text).map_err(|e| source.toml_error(&e))?;

        let name = raw.model.name;
        if !is_identifier(name.get_ref()) {
            return Err(source.error(
                Some(name.span()),
                "model.name",
                format!("\"{}\" is not a C identifier (letters, digits, _; not starting with a digit)", name.get_ref()),
            ));
        }

        let f = raw.fluid;
        let mut fluid = FluidStart {
            density: Located::new(f.density, 1.2),
            viscosity: Located::new(f.viscosity, 1.8e-5),
            velocity: Located::new(f.velocity, [0.0; 3]),
            profile: None,
        };
        if let (Some(p), Some(_)) = (&raw.particle, &raw.cloud) {
            return Err(source.error(
                Some(p.span()),
                "particle",
                "a cloud scene gives its parcels in [cloud]: remove the [particle] table",
            ));
        }
        let cloud = raw.cloud.map(|c| cloud::parse(&source, c)).transpose()?;
        if let Some(p) = f.profile {
            let uniform =
                profile::Uniform { velocity: &fluid.velocity, density: &fluid.density, viscosity: &fluid.viscosity };
            let domain = cloud.as_ref().and_then(|c| c.domain.as_ref());
            fluid.profile = Some(profile::parse(&source, p, domain, uniform)?);
        }
        let p = raw.particle.map(|p| p.into_inner()).unwrap_or_default();
        let particle = ParticleStart {
            radius: Located::new(p.radius, 50e-6),
            density: Located::new(p.density, 2650.0),
            initial_position: Located::new(p.initial_position, [0.0; 3]),
            initial_velocity: Located::new(p.initial_velocity, [0.0; 3]),
        };
        let s = raw.solver;
        let solver = SolverStart {
            method: item(
                &source,
                "solver.method",
                s.method,
                MethodKind::ExponentialRosenbrock,
                &MethodKind::ALL,
                |m| m.name(),
            )?,
            tolerance: Located::new(s.tolerance, 1e-9),
            step: Located::new(s.step, 0.0),
        };

        let effects = effects::effects(&source, raw.effects)?;

        let outputs = outputs(&source, raw.outputs, cloud.as_ref())?;

        Ok(Scene {
            file: file.to_string(),
            text: text.to_string(),
            name: name.into_inner(),
            description: raw.model.description,
            fluid,
            particle,
            cloud,
            solver,
            effects,
            outputs,
        })
    }

    /// The scene of the default `ParticleDrag.fmu`.
    pub fn default_scene() -> Scene {
        Scene::parse(DEFAULT_SCENE_FILE, DEFAULT_SCENE).expect("the default scene is valid (a test checks it)")
    }

    /// An error about `key` at `span` of this scene's file.
    pub fn error(&self, span: Option<Range<usize>>, key: &str, message: impl Into<String>) -> SceneError {
        Source { file: &self.file, text: &self.text }.error(span, key, message)
    }
}

#[cfg(test)]
mod tests;

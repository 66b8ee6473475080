//! The effects besides drag, one file each, behind one interface ([`Effect`]).
//!
//! The contract is OpenFOAM's (`ParticleForces`, `forceSuSp`): each effect adds to one force
//! balance ([`Balance`]) an explicit force Su, a change of the drag's implicit coefficient Sp or
//! an added mass, and says what it puts on the fluid besides the drag's reaction. The integrators
//! never see the effects: they read the [`Linearised`] balance. Dispatch is static (the list in
//! [`effects!`] below expands into plain `if let` code), so a cloud's lanes and the bit-for-bit
//! reproducibility are untouched by how many effects exist.
//!
//! An effect also declares, as plain data ([`Spec`]), what the rest of the crate needs to offer
//! it: its scene table `[effects.<key>]` and that table's keys, the FMU parameters they start,
//! whether it can be switched by a Boolean parameter, which other effect it needs and which
//! outputs its parameters change. The scene reader, the model layout and the docs read the
//! specs; none of them names an effect. Adding one (say Saffman lift) is a new file here and
//! its line in [`effects!`].
//!
//! | effect | file | implicit Sp | explicit Su | added mass | on the fluid |
//! |---|---|---|---|---|---|
//! | slip correction | [`slip_correction`] | k(\|w\|) ÷ Cc | | | (through the drag) |
//! | gravity | [`gravity`] | | m·g | | |
//! | buoyancy | [`buoyancy`] | | −ρf·V·g | | |
//! | pressure gradient | [`pressure_gradient`] | | ρf·V·a_f | | −ρf·V·a_f |
//! | added mass | [`added_mass`] | | C·ρf·V·a_f | C·ρf·V | −C·ρf·V·(a_f − dv/dt) |

pub mod added_mass;
pub mod buoyancy;
pub mod gravity;
pub mod pressure_gradient;
pub mod slip_correction;

pub use added_mass::AddedMass;
pub use buoyancy::Buoyancy;
pub use gravity::Gravity;
pub use pressure_gradient::PressureGradient;
pub use slip_correction::SlipCorrection;

use super::{DragLaw, DragModel, Fluid, Particle, Vec3};

/// What an effect declares about itself for the scene, the FMU's variables and the docs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Spec {
    /// The scene table `[effects.<key>]`, and the prefix of the effect's variables.
    pub key: &'static str,
    /// Its name in a sentence ("added mass").
    pub title: &'static str,
    /// The force, as a formula in ASCII (for messages and docs).
    pub formula: &'static str,
    /// Its parameters, in the order of their variables.
    pub parameters: &'static [ParameterSpec],
    /// Whether the scene may declare a Boolean parameter `<key>.enabled`, and its descriptions.
    pub switch: Option<SwitchSpec>,
    /// The key of the effect without which this one cannot be declared.
    pub needs: Option<&'static str>,
    /// Whether it reads the fluid acceleration Du_f/Dt (the scene then has `fluid.acceleration.*`).
    pub uses_fluid_acceleration: bool,
    /// Whether its parameters change the drag force (an output's dependency).
    pub changes_drag: bool,
    /// Whether its parameters change the force on the fluid beyond the drag.
    pub changes_fluid_force: bool,
}

/// One parameter of an effect: a scene key and the FMU parameter it starts.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ParameterSpec {
    /// The key in `[effects.<effect>]`.
    pub key: &'static str,
    /// The variable's name; a vector's components get `.x|.y|.z`.
    pub variable: &'static str,
    /// 1 for a scalar, 3 for a vector.
    pub components: usize,
    /// The start value when the scene gives none (a scalar's is the first component).
    pub default: [f64; 3],
    /// The unit's symbol as `<UnitDefinitions>` writes it ("m", "m/s2", "1").
    pub unit: &'static str,
    /// The values the parameter accepts.
    pub accepts: Accepts,
    /// The variable's description; a vector's `{c}` is replaced by the component's name.
    pub description: &'static str,
}

/// The values an effect parameter accepts (all finite).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Accepts {
    /// Every finite value.
    Finite,
    /// Finite and ≥ 0.
    NonNegative,
}

/// The descriptions of an effect's `<key>.enabled` parameter, by its start value.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SwitchSpec {
    /// When it starts on.
    pub on: &'static str,
    /// When it starts off.
    pub off: &'static str,
}

/// One particle in the fluid over one step: what an effect's contribution depends on.
#[derive(Clone, Copy, Debug)]
pub struct Context<'a> {
    /// The particle.
    pub particle: &'a Particle,
    /// The fluid.
    pub fluid: &'a Fluid,
    /// The fluid acceleration a_f = Du_f/Dt over the step \[m/s²\].
    pub fluid_acceleration: Vec3,
}

impl Context<'_> {
    /// ρf/ρp: an explicit force per unit particle mass is this times the same force per unit
    /// mass of displaced fluid.
    pub fn density_ratio(&self) -> f64 {
        self.fluid.density / self.particle.density
    }

    /// ρf·V \[kg\], the mass of the fluid the particle displaces.
    pub fn displaced_mass(&self) -> f64 {
        self.fluid.density * self.particle.volume()
    }
}

/// The force balance per unit particle mass as the effects build it; [`Balance::finish`]
/// turns it into the [`Linearised`] form.
///
/// It keeps the factors apart (the weight's factor, the fluid acceleration's coefficient, the
/// added mass), and multiplies them only at the end, so that a drag-only or
/// gravity-and-buoyancy model's arithmetic is what it was before effects existed
/// (g·(1 − ρf/ρp), never m·g/m) and the default FMU's trajectories stay the same to the bit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Balance {
    /// The drag law, folded for this particle and fluid.
    pub drag: DragModel,
    /// g, if gravity acts \[m/s²\].
    pub gravity: Option<Vec3>,
    /// The share of g that acts on the particle (1 − ρf/ρp with buoyancy).
    pub weight_factor: f64,
    /// The explicit force per unit particle mass is this times a_f (ρf/ρp for the pressure
    /// gradient, C·ρf/ρp for added mass).
    pub fluid_acceleration_factor: f64,
    /// Mass the fluid adds to the particle, if any: (per unit particle mass, in kg).
    pub added_mass: Option<(f64, f64)>,
}

impl Balance {
    /// Drag alone, by `law`.
    pub fn new(law: DragLaw, particle: &Particle, fluid: &Fluid) -> Balance {
        let mut drag = DragModel::new(particle, fluid);
        drag.law = law;
        Balance { drag, gravity: None, weight_factor: 1.0, fluid_acceleration_factor: 0.0, added_mass: None }
    }

    /// Adds `per_unit_mass` (of the particle) and `kg` to the mass the particle accelerates.
    pub fn add_mass(&mut self, per_unit_mass: f64, kg: f64) {
        self.added_mass = Some(match self.added_mass {
            None => (per_unit_mass, kg),
            Some((ratio, mass)) => (ratio + per_unit_mass, mass + kg),
        });
    }

    /// The balance as the integrators read it: with the effective mass m_e = m + m_added, the
    /// slip w = v − u_f obeys dw/dt = −(k/m_e)·w + a, a = ΣSu/m_e − a_f; the effects took the
    /// fluid's acceleration `fluid_acceleration`, and `along` is the rate at which the fluid
    /// velocity the particle sees changes (the same in a uniform fluid).
    #[inline]
    pub fn finish(self, particle: &Particle, fluid_acceleration: Vec3, along: Vec3) -> Linearised {
        let mut drag = self.drag;
        // g·1 is g to the bit, so gravity without buoyancy is unchanged by the factor.
        let mut specific = self.gravity.map_or_else(Vec3::zeros, |g| g * self.weight_factor);
        if self.fluid_acceleration_factor != 0.0 {
            specific += self.fluid_acceleration_factor * fluid_acceleration;
        }
        // The particle's own part of the added mass, −C·ρf·V·dv/dt, is implicit: it makes the
        // mass m_e, never a difference of the particle velocity.
        if let Some((ratio, mass)) = self.added_mass {
            specific /= 1.0 + ratio;
            drag.inverse_mass = 1.0 / (particle.mass() + mass);
        }
        Linearised { drag, forcing: specific - along }
    }
}

/// The forces of one communication step in the form the integrators use.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Linearised {
    /// The drag law, with the slip correction folded into its Stokes coefficient and 1/m_e as
    /// its inverse mass.
    pub drag: DragModel,
    /// The constant part of the slip acceleration, a = ΣSu/m_e − a_f \[m/s²\].
    pub forcing: Vec3,
}

/// One effect on the particle besides drag.
pub trait Effect: Copy {
    /// What it declares for the scene, the variables and the docs.
    const SPEC: Spec;

    /// The effect with its parameters' current values, the components of
    /// [`Spec::parameters`] one after another.
    fn from_values(values: &[f64]) -> Self;

    /// Adds its contribution to `balance`.
    fn linearise(&self, context: &Context, balance: &mut Balance);

    /// What it puts on the fluid besides the drag's reaction \[N\], for one particle whose
    /// velocity changes at `acceleration`; `None` for nothing.
    fn fluid_force(&self, context: &Context, acceleration: Vec3) -> Option<Vec3> {
        let _ = (context, acceleration);
        None
    }
}

/// The list of effects, in the order in which a scene declares their variables and they are
/// summed: [`Forces`] and [`EffectKind`] are generated from it.
macro_rules! effects {
    ($($(#[$doc:meta])* $field:ident: $Type:ident,)*) => {
        /// The effects acting on the particle, with their parameters as they are now.
        #[derive(Clone, Copy, Debug, PartialEq)]
        pub struct Forces {
            /// The drag law (drag always acts).
            pub drag: DragLaw,
            $($(#[$doc])* pub $field: Option<$Type>,)*
        }

        /// Names one effect.
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
        pub enum EffectKind {
            $($(#[$doc])* $Type,)*
        }

        impl EffectKind {
            /// Every effect, in the list's order.
            pub const ALL: [EffectKind; [$(EffectKind::$Type),*].len()] = [$(EffectKind::$Type),*];

            /// What the effect declares.
            pub const fn spec(self) -> &'static Spec {
                match self {
                    $(EffectKind::$Type => &<$Type as Effect>::SPEC,)*
                }
            }
        }

        impl Forces {
            /// Drag alone, by `law`.
            pub const fn drag(law: DragLaw) -> Forces {
                Forces { drag: law, $($field: None,)* }
            }

            /// Whether the effect `kind` acts.
            pub fn has(&self, kind: EffectKind) -> bool {
                match kind {
                    $(EffectKind::$Type => self.$field.is_some(),)*
                }
            }

            /// Adds the effect `kind` with its parameters' values (see [`Effect::from_values`]).
            #[inline]
            pub fn add(&mut self, kind: EffectKind, values: &[f64]) {
                match kind {
                    $(EffectKind::$Type => self.$field = Some($Type::from_values(values)),)*
                }
            }

            /// Every effect's contribution to the balance of `context`.
            #[inline]
            fn contribute(&self, context: &Context, balance: &mut Balance) {
                $(if let Some(e) = &self.$field {
                    e.linearise(context, balance);
                })*
            }

            /// The force on the fluid beyond the drag's reaction, added to `on_fluid`.
            fn add_fluid_forces(&self, context: &Context, acceleration: Vec3, on_fluid: &mut Vec3) {
                $(if let Some(f) = self.$field.as_ref().and_then(|e| e.fluid_force(context, acceleration)) {
                    *on_fluid += f;
                })*
            }
        }
    };
}

effects! {
    /// m·g.
    gravity: Gravity,
    /// −ρf·V·g (with gravity).
    buoyancy: Buoyancy,
    /// ρf·V·a_f.
    pressure_gradient: PressureGradient,
    /// C·ρf·V·(a_f − dv/dt).
    added_mass: AddedMass,
    /// The drag divided by the Cunningham factor.
    slip_correction: SlipCorrection,
}

impl EffectKind {
    /// The effect whose scene table is `[effects.<key>]`.
    pub fn from_key(key: &str) -> Option<EffectKind> {
        EffectKind::ALL.into_iter().find(|k| k.spec().key == key)
    }

    /// The number of components of all its parameters together.
    pub fn components(self) -> usize {
        self.spec().parameters.iter().map(|p| p.components).sum()
    }
}

/// The most components an effect's parameters have together (gravity's vector).
pub const MAX_COMPONENTS: usize = 3;

impl Forces {
    /// Drag alone, Schiller–Naumann, as the LAMMPS fix applies it.
    pub const DRAG_ONLY: Forces = Forces::drag(DragLaw::SchillerNaumann);

    /// The forces on `particle` in `fluid`, whose velocity changes at `fluid_acceleration`
    /// (a_f \[m/s²\]) over the step, linearised as the module documentation says.
    #[inline]
    pub fn linearise(&self, particle: &Particle, fluid: &Fluid, fluid_acceleration: Vec3) -> Linearised {
        self.linearise_along(particle, fluid, fluid_acceleration, fluid_acceleration)
    }

    /// [`Forces::linearise`] where the fluid velocity the particle sees changes at another rate
    /// than the fluid's own acceleration: in a fluid that varies in space, the effects take the
    /// fluid's own, Du/Dt = ∂u/∂t + (u·∇)u (`own`), and the slip the rate along the particle's
    /// path, ∂u/∂t + (v·∇)u (`along`).
    pub fn linearise_along(&self, particle: &Particle, fluid: &Fluid, own: Vec3, along: Vec3) -> Linearised {
        let context = Context { particle, fluid, fluid_acceleration: own };
        let mut balance = Balance::new(self.drag, particle, fluid);
        self.contribute(&context, &mut balance);
        balance.finish(particle, own, along)
    }

    /// The forces on `particle` in `fluid` that are not exchanged with the fluid \[N\]: its weight
    /// and buoyancy, m·g·(1 − ρf/ρp) (m·g without buoyancy, nothing without gravity). Every
    /// other force on it, the drag, the pressure gradient and the added mass, the fluid feels
    /// back ([`Forces::coupled`]).
    pub fn body_force(&self, particle: &Particle, fluid: &Fluid) -> Vec3 {
        let context = Context { particle, fluid, fluid_acceleration: Vec3::zeros() };
        let mut balance = Balance::new(self.drag, particle, fluid);
        self.contribute(&context, &mut balance);
        balance.gravity.map_or_else(Vec3::zeros, |g| g * (balance.weight_factor * particle.mass()))
    }

    /// The forces on one particle that the fluid feels back \[N\] (the force on the fluid is
    /// minus this): `drag`, the drag on the particle, plus each effect's share
    /// ([`Effect::fluid_force`]) for a particle whose velocity changes at `acceleration`.
    pub fn coupled(
        &self,
        particle: &Particle,
        fluid: &Fluid,
        fluid_acceleration: Vec3,
        drag: Vec3,
        acceleration: Vec3,
    ) -> Vec3 {
        let context = Context { particle, fluid, fluid_acceleration };
        let mut coupled = drag;
        self.add_fluid_forces(&context, acceleration, &mut coupled);
        coupled
    }
}

#[cfg(test)]
mod tests;

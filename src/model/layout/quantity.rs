//! The quantities a variable can hold: one table ([`quantities!`]) from which the enum, the
//! list of all of them, their component counts and whether (and how) the FMU computes them are
//! derived, so that none of these can fall out of step with another.

use crate::scene::Face;

/// Declares [`Quantity`] from one table. Each row is the quantity's doc, its name, its number of
/// components (3 for a vector, 1 for a scalar) and how the FMU computes it: a [`Computed`] for
/// an output, `None` for an input or a parameter (the instance holds the value last set).
macro_rules! quantities {
    ($($(#[$doc:meta])* $name:ident: $components:literal, $computed:expr;)*) => {
        /// What a variable holds. Vector quantities have three components (x, y, z).
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
        pub enum Quantity {
            $($(#[$doc])* $name,)*
        }

        impl Quantity {
            /// Every quantity, in table order (a quantity's [`Quantity::index`] is its position).
            pub const ALL: [Quantity; [$(Quantity::$name),*].len()] = [$(Quantity::$name),*];

            /// How the quantity is computed, for an output; `None` for an input or a parameter.
            /// Every dispatch on outputs goes through this, so a new quantity says in its row what
            /// it is.
            pub const fn computed(self) -> Option<Computed> {
                match self {
                    $(Quantity::$name => $computed,)*
                }
            }

            /// Number of components: 3 for vectors, 1 for scalars.
            pub const fn components(self) -> usize {
                match self {
                    $(Quantity::$name => $components,)*
                }
            }
        }
    };
}

quantities! {
    /// Input: fluid velocity u_f \[m/s\].
    FluidVelocity: 3, None;
    /// Input: fluid density ρf \[kg/m³\].
    FluidDensity: 1, None;
    /// Input: fluid viscosity μf \[Pa·s\].
    FluidViscosity: 1, None;
    /// Input: fluid acceleration Du_f/Dt \[m/s²\] (scenes with pressure gradient or added mass).
    FluidAcceleration: 3, None;
    /// Parameter: particle radius r \[m\].
    ParticleRadius: 1, None;
    /// Parameter: particle density ρp \[kg/m³\].
    ParticleDensity: 1, None;
    /// Parameter: position at the start time \[m\].
    InitialPosition: 3, None;
    /// Parameter: velocity at the start time \[m/s\].
    InitialVelocity: 3, None;
    /// Parameter: whether an effect acts (`<effect>.enabled`, a switchable effect). Every
    /// effect's variables share the `Effect*` quantities: the layout's list of declared effects
    /// says which are whose ([`super::EffectVariables`]).
    EffectSwitch: 1, None;
    /// Parameter: a scalar parameter of an effect.
    EffectScalar: 1, None;
    /// Parameter: a vector parameter of an effect.
    EffectVector: 3, None;
    /// Parameter: the integration method (enumeration `SolverMethod`).
    SolverMethod: 1, None;
    /// Parameter: relative tolerance of the error-controlled methods.
    SolverTolerance: 1, None;
    /// Parameter: internal step of the fixed-step methods \[s\].
    SolverStep: 1, None;
    /// Output: particle position \[m\].
    Position: 3, Some(Computed::Position);
    /// Output: particle velocity \[m/s\].
    Velocity: 3, Some(Computed::Velocity);
    /// Output: drag force on the particle \[N\].
    DragForce: 3, Some(Computed::DragForce);
    /// Output: particle Reynolds number.
    Reynolds: 1, Some(Computed::Reynolds);
    /// Output: internal steps of the last communication step (over the whole cloud in a cloud
    /// scene).
    SolverSteps: 1, Some(Computed::SolverSteps);
    /// Parameter: real particles per parcel \[1\].
    CloudParcelSize: 1, None;
    /// Parameter: the one radius of every parcel \[m\].
    CloudRadius: 1, None;
    /// Parameter: median of the log-normal radius \[m\].
    CloudRadiusMedian: 1, None;
    /// Parameter: geometric standard deviation of the log-normal radius \[1\].
    CloudRadiusSpread: 1, None;
    /// Parameter: lower bound of the uniform radius \[m\].
    CloudRadiusMin: 1, None;
    /// Parameter: upper bound of the uniform radius \[m\].
    CloudRadiusMax: 1, None;
    /// Parameter: the one density of every parcel \[kg/m³\].
    CloudDensity: 1, None;
    /// Parameter: median of the log-normal density \[kg/m³\].
    CloudDensityMedian: 1, None;
    /// Parameter: geometric standard deviation of the log-normal density \[1\].
    CloudDensitySpread: 1, None;
    /// Parameter: lower bound of the uniform density \[kg/m³\].
    CloudDensityMin: 1, None;
    /// Parameter: upper bound of the uniform density \[kg/m³\].
    CloudDensityMax: 1, None;
    /// Parameter: the one initial position of every parcel \[m\].
    CloudInitialPosition: 3, None;
    /// Parameter: the one initial velocity of every parcel \[m/s\].
    CloudInitialVelocity: 3, None;
    /// Parameter: the reflecting walls' normal restitution \[1\].
    WallRestitution: 1, None;
    /// Parameter: the reflecting walls' tangential friction \[1\].
    WallFriction: 1, None;
    /// Parameter: threads of the instance's own pool for a cloud's step and sums (0: one per core).
    CloudThreads: 1, None;
    /// Calculated parameter, per parcel: its radius \[m\].
    ParcelRadius: 1, Some(Computed::ParcelRadius);
    /// Calculated parameter, per parcel: its density \[kg/m³\].
    ParcelDensity: 1, Some(Computed::ParcelDensity);
    /// Output, per parcel: position \[m\].
    ParcelPosition: 3, Some(Computed::ParcelPosition);
    /// Output, per parcel: velocity \[m/s\].
    ParcelVelocity: 3, Some(Computed::ParcelVelocity);
    /// Output, per parcel: drag force on one of its particles \[N\].
    ParcelDragForce: 3, Some(Computed::ParcelDragForce);
    /// Output, per parcel: Reynolds number.
    ParcelReynolds: 1, Some(Computed::ParcelReynolds);
    /// Output: parcels in the cloud (not escaped).
    CloudCount: 1, Some(Computed::CloudCount);
    /// Output: mass of the real particles in the cloud \[kg\].
    CloudMass: 1, Some(Computed::CloudMass);
    /// Output: mass-weighted mean position \[m\].
    CloudMeanPosition: 3, Some(Computed::CloudMeanPosition);
    /// Output: mass-weighted mean velocity \[m/s\].
    CloudMeanVelocity: 3, Some(Computed::CloudMeanVelocity);
    /// Output: the largest parcel Reynolds number.
    CloudMaxReynolds: 1, Some(Computed::CloudMaxReynolds);
    /// Output: the force of the cloud on the fluid \[N\].
    CloudForceOnFluid: 3, Some(Computed::CloudForceOnFluid);
    /// Output: Σ parcel_size·k·(1 + α) \[kg/s\], the drag's implicit coefficient.
    CloudForceCoefficient: 1, Some(Computed::CloudForceCoefficient);
    /// Output: parcels that left the domain.
    CloudEscapedCount: 1, Some(Computed::CloudEscapedCount);
    /// Output: mass that left the domain \[kg\].
    CloudEscapedMass: 1, Some(Computed::CloudEscapedMass);
    /// Output: mass that left through the west face (x = min) \[kg\].
    EscapedWest: 1, Some(Computed::EscapedThrough(Face::West));
    /// Output: mass that left through the east face (x = max) \[kg\].
    EscapedEast: 1, Some(Computed::EscapedThrough(Face::East));
    /// Output: mass that left through the south face (y = min) \[kg\].
    EscapedSouth: 1, Some(Computed::EscapedThrough(Face::South));
    /// Output: mass that left through the north face (y = max) \[kg\].
    EscapedNorth: 1, Some(Computed::EscapedThrough(Face::North));
    /// Output: mass that left through the bottom face (z = min) \[kg\].
    EscapedBottom: 1, Some(Computed::EscapedThrough(Face::Bottom));
    /// Output: mass that left through the top face (z = max) \[kg\].
    EscapedTop: 1, Some(Computed::EscapedThrough(Face::Top));
    /// Output: mass-weighted mean residence time of the escaped mass \[s\].
    CloudMeanResidenceTime: 1, Some(Computed::CloudMeanResidenceTime);
    /// Output: mass flow out through the west face over the last step \[kg/s\].
    OutletWest: 1, Some(Computed::OutletMassFlow(Face::West));
    /// Output: mass flow out through the east face over the last step \[kg/s\].
    OutletEast: 1, Some(Computed::OutletMassFlow(Face::East));
    /// Output: mass flow out through the south face over the last step \[kg/s\].
    OutletSouth: 1, Some(Computed::OutletMassFlow(Face::South));
    /// Output: mass flow out through the north face over the last step \[kg/s\].
    OutletNorth: 1, Some(Computed::OutletMassFlow(Face::North));
    /// Output: mass flow out through the bottom face over the last step \[kg/s\].
    OutletBottom: 1, Some(Computed::OutletMassFlow(Face::Bottom));
    /// Output: mass flow out through the top face over the last step \[kg/s\].
    OutletTop: 1, Some(Computed::OutletMassFlow(Face::Top));
    /// Output: mass deposited on the west wall \[kg\].
    DepositedWest: 1, Some(Computed::Deposited(Face::West));
    /// Output: mass deposited on the east wall \[kg\].
    DepositedEast: 1, Some(Computed::Deposited(Face::East));
    /// Output: mass deposited on the south wall \[kg\].
    DepositedSouth: 1, Some(Computed::Deposited(Face::South));
    /// Output: mass deposited on the north wall \[kg\].
    DepositedNorth: 1, Some(Computed::Deposited(Face::North));
    /// Output: mass deposited on the bottom wall \[kg\].
    DepositedBottom: 1, Some(Computed::Deposited(Face::Bottom));
    /// Output: mass deposited on the top wall \[kg\].
    DepositedTop: 1, Some(Computed::Deposited(Face::Top));
    /// Input: the feed's mass flow of real particles \[kg/s\] (a scene with an injection).
    InletMassFlow: 1, None;
    /// Parameter: the real mass one injected parcel stands for \[kg\].
    InletParcelMass: 1, None;
    /// Parameter: injected parcels per second \[1/s\].
    InletParcelRate: 1, None;
    /// Parameter: the one radius of every injected parcel \[m\].
    InletRadius: 1, None;
    /// Parameter: median of the injected parcels' log-normal radius \[m\].
    InletRadiusMedian: 1, None;
    /// Parameter: geometric standard deviation of the injected log-normal radius \[1\].
    InletRadiusSpread: 1, None;
    /// Parameter: lower bound of the injected uniform radius \[m\].
    InletRadiusMin: 1, None;
    /// Parameter: upper bound of the injected uniform radius \[m\].
    InletRadiusMax: 1, None;
    /// Parameter: the one density of every injected parcel \[kg/m³\].
    InletDensity: 1, None;
    /// Parameter: median of the injected parcels' log-normal density \[kg/m³\].
    InletDensityMedian: 1, None;
    /// Parameter: geometric standard deviation of the injected log-normal density \[1\].
    InletDensitySpread: 1, None;
    /// Parameter: lower bound of the injected uniform density \[kg/m³\].
    InletDensityMin: 1, None;
    /// Parameter: upper bound of the injected uniform density \[kg/m³\].
    InletDensityMax: 1, None;
    /// Parameter: the one point where parcels are injected \[m\].
    InletPosition: 3, None;
    /// Parameter: the one velocity injected parcels start with \[m/s\].
    InletVelocity: 3, None;
    /// Parameter: the injected parcels' slip over the fluid velocity \[m/s\].
    InletSlip: 3, None;
    /// Output: mass of the real particles injected so far \[kg\].
    InletInjectedMass: 1, Some(Computed::InletInjectedMass);
    /// Output: mass the feed brought while every slot was taken \[kg\].
    InletRefusedMass: 1, Some(Computed::InletRefusedMass);
    /// Output: mass fed but not yet injected: less than one parcel's \[kg\].
    InletPendingMass: 1, Some(Computed::InletPendingMass);
    /// Output: mass of the real particles in the domain \[kg\] (as `cloud.mass`, named for the
    /// plant's mass balance).
    CloudHoldup: 1, Some(Computed::CloudMass);
    /// Output, per size class (the component is the class): mass flow out through the west face
    /// over the last step \[kg/s\].
    OutletClassWest: 1, Some(Computed::OutletClassFlow(Face::West));
    /// Output, per size class (the component is the class): mass flow out through the east face
    /// over the last step \[kg/s\].
    OutletClassEast: 1, Some(Computed::OutletClassFlow(Face::East));
    /// Output, per size class (the component is the class): mass flow out through the south face
    /// over the last step \[kg/s\].
    OutletClassSouth: 1, Some(Computed::OutletClassFlow(Face::South));
    /// Output, per size class (the component is the class): mass flow out through the north face
    /// over the last step \[kg/s\].
    OutletClassNorth: 1, Some(Computed::OutletClassFlow(Face::North));
    /// Output, per size class (the component is the class): mass flow out through the bottom face
    /// over the last step \[kg/s\].
    OutletClassBottom: 1, Some(Computed::OutletClassFlow(Face::Bottom));
    /// Output, per size class (the component is the class): mass flow out through the top face
    /// over the last step \[kg/s\].
    OutletClassTop: 1, Some(Computed::OutletClassFlow(Face::Top));
    /// Output: mass-weighted mean residence time of the mass that left through the west face \[s\].
    OutletResidenceWest: 1, Some(Computed::OutletResidence(Face::West));
    /// Output: mass-weighted mean residence time of the mass that left through the east face \[s\].
    OutletResidenceEast: 1, Some(Computed::OutletResidence(Face::East));
    /// Output: mass-weighted mean residence time of the mass that left through the south face \[s\].
    OutletResidenceSouth: 1, Some(Computed::OutletResidence(Face::South));
    /// Output: mass-weighted mean residence time of the mass that left through the north face \[s\].
    OutletResidenceNorth: 1, Some(Computed::OutletResidence(Face::North));
    /// Output: mass-weighted mean residence time of the mass that left through the bottom face \[s\].
    OutletResidenceBottom: 1, Some(Computed::OutletResidence(Face::Bottom));
    /// Output: mass-weighted mean residence time of the mass that left through the top face \[s\].
    OutletResidenceTop: 1, Some(Computed::OutletResidence(Face::Top));
    /// Output, per residence-time class (the component is the class): mass that left through the
    /// west face \[kg\].
    OutletResidenceMassWest: 1, Some(Computed::OutletResidenceMass(Face::West));
    /// Output, per residence-time class (the component is the class): mass that left through the
    /// east face \[kg\].
    OutletResidenceMassEast: 1, Some(Computed::OutletResidenceMass(Face::East));
    /// Output, per residence-time class (the component is the class): mass that left through the
    /// south face \[kg\].
    OutletResidenceMassSouth: 1, Some(Computed::OutletResidenceMass(Face::South));
    /// Output, per residence-time class (the component is the class): mass that left through the
    /// north face \[kg\].
    OutletResidenceMassNorth: 1, Some(Computed::OutletResidenceMass(Face::North));
    /// Output, per residence-time class (the component is the class): mass that left through the
    /// bottom face \[kg\].
    OutletResidenceMassBottom: 1, Some(Computed::OutletResidenceMass(Face::Bottom));
    /// Output, per residence-time class (the component is the class): mass that left through the
    /// top face \[kg\].
    OutletResidenceMassTop: 1, Some(Computed::OutletResidenceMass(Face::Top));
    /// Output, per cell of the fluid profile (the component is the cell): parcels in the cell.
    CellCount: 1, Some(Computed::CellCount);
    /// Output, per cell of the fluid profile (the component is the cell): mass of the real
    /// particles in the cell \[kg\].
    CellHoldup: 1, Some(Computed::CellHoldup);
    /// Output, per cell of the fluid profile (component `3·k + c`): the force of the cell's
    /// parcels on its fluid \[N\].
    CellForceOnFluid: 3, Some(Computed::CellForceOnFluid);
    /// Output, per cell of the fluid profile (the component is the cell): the drag's implicit
    /// coefficient of the cell's parcels \[kg/s\].
    CellForceCoefficient: 1, Some(Computed::CellForceCoefficient);
    /// Output, per cell of the fluid profile (component `3·k + c`): the momentum the gas of the
    /// cell received from the parcels over the last step, divided by the step \[N\].
    CellMomentumSource: 3, Some(Computed::CellMomentumSource);
}

/// The outputs the FMU computes (from the motion, the inputs and the parameters); every other
/// quantity is an input or a parameter and holds the value last set.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Computed {
    /// [`Quantity::Position`].
    Position,
    /// [`Quantity::Velocity`].
    Velocity,
    /// [`Quantity::DragForce`].
    DragForce,
    /// [`Quantity::Reynolds`].
    Reynolds,
    /// [`Quantity::SolverSteps`].
    SolverSteps,
    /// [`Quantity::ParcelRadius`].
    ParcelRadius,
    /// [`Quantity::ParcelDensity`].
    ParcelDensity,
    /// [`Quantity::ParcelPosition`].
    ParcelPosition,
    /// [`Quantity::ParcelVelocity`].
    ParcelVelocity,
    /// [`Quantity::ParcelDragForce`].
    ParcelDragForce,
    /// [`Quantity::ParcelReynolds`].
    ParcelReynolds,
    /// [`Quantity::CloudCount`].
    CloudCount,
    /// [`Quantity::CloudMass`].
    CloudMass,
    /// [`Quantity::CloudMeanPosition`].
    CloudMeanPosition,
    /// [`Quantity::CloudMeanVelocity`].
    CloudMeanVelocity,
    /// [`Quantity::CloudMaxReynolds`].
    CloudMaxReynolds,
    /// [`Quantity::CloudForceOnFluid`].
    CloudForceOnFluid,
    /// [`Quantity::CloudForceCoefficient`].
    CloudForceCoefficient,
    /// [`Quantity::CloudEscapedCount`].
    CloudEscapedCount,
    /// [`Quantity::CloudEscapedMass`].
    CloudEscapedMass,
    /// The `Escaped*` quantities: the mass that left through one face.
    EscapedThrough(Face),
    /// [`Quantity::CloudMeanResidenceTime`].
    CloudMeanResidenceTime,
    /// The `Outlet*` quantities: the mass flow out through one face over the last step.
    OutletMassFlow(Face),
    /// The `Deposited*` quantities: the mass deposited on one wall.
    Deposited(Face),
    /// [`Quantity::InletInjectedMass`].
    InletInjectedMass,
    /// [`Quantity::InletRefusedMass`].
    InletRefusedMass,
    /// [`Quantity::InletPendingMass`].
    InletPendingMass,
    /// The `OutletClass*` quantities: one face's outflow over the last step in one size class.
    OutletClassFlow(Face),
    /// The `OutletResidence*` quantities: the mean residence time of what left through one face.
    OutletResidence(Face),
    /// The `OutletResidenceMass*` quantities: what left through one face in one residence-time
    /// class.
    OutletResidenceMass(Face),
    /// [`Quantity::CellCount`].
    CellCount,
    /// [`Quantity::CellHoldup`].
    CellHoldup,
    /// [`Quantity::CellForceOnFluid`].
    CellForceOnFluid,
    /// [`Quantity::CellForceCoefficient`].
    CellForceCoefficient,
    /// [`Quantity::CellMomentumSource`].
    CellMomentumSource,
}

impl Quantity {
    /// The escaped-mass output of `face`.
    pub const fn escaped_through(face: Face) -> Quantity {
        match face {
            Face::West => Quantity::EscapedWest,
            Face::East => Quantity::EscapedEast,
            Face::South => Quantity::EscapedSouth,
            Face::North => Quantity::EscapedNorth,
            Face::Bottom => Quantity::EscapedBottom,
            Face::Top => Quantity::EscapedTop,
        }
    }

    /// Whether several variables hold this quantity: the effects', which the layout's list of
    /// declared effects places ([`super::Layout::effects`]), never [`super::Layout::vr`].
    pub const fn shared(self) -> bool {
        matches!(self, Quantity::EffectSwitch | Quantity::EffectScalar | Quantity::EffectVector)
    }

    /// The outlet mass-flow output of `face`.
    pub const fn outlet_mass_flow(face: Face) -> Quantity {
        match face {
            Face::West => Quantity::OutletWest,
            Face::East => Quantity::OutletEast,
            Face::South => Quantity::OutletSouth,
            Face::North => Quantity::OutletNorth,
            Face::Bottom => Quantity::OutletBottom,
            Face::Top => Quantity::OutletTop,
        }
    }

    /// The per-size-class outflow output of `face`.
    pub const fn outlet_class_flow(face: Face) -> Quantity {
        match face {
            Face::West => Quantity::OutletClassWest,
            Face::East => Quantity::OutletClassEast,
            Face::South => Quantity::OutletClassSouth,
            Face::North => Quantity::OutletClassNorth,
            Face::Bottom => Quantity::OutletClassBottom,
            Face::Top => Quantity::OutletClassTop,
        }
    }

    /// The mean residence time output of `face`.
    pub const fn outlet_residence(face: Face) -> Quantity {
        match face {
            Face::West => Quantity::OutletResidenceWest,
            Face::East => Quantity::OutletResidenceEast,
            Face::South => Quantity::OutletResidenceSouth,
            Face::North => Quantity::OutletResidenceNorth,
            Face::Bottom => Quantity::OutletResidenceBottom,
            Face::Top => Quantity::OutletResidenceTop,
        }
    }

    /// The per-residence-class mass output of `face`.
    pub const fn outlet_residence_mass(face: Face) -> Quantity {
        match face {
            Face::West => Quantity::OutletResidenceMassWest,
            Face::East => Quantity::OutletResidenceMassEast,
            Face::South => Quantity::OutletResidenceMassSouth,
            Face::North => Quantity::OutletResidenceMassNorth,
            Face::Bottom => Quantity::OutletResidenceMassBottom,
            Face::Top => Quantity::OutletResidenceMassTop,
        }
    }

    /// The deposited-mass output of the wall `face`.
    pub const fn deposited_on(face: Face) -> Quantity {
        match face {
            Face::West => Quantity::DepositedWest,
            Face::East => Quantity::DepositedEast,
            Face::South => Quantity::DepositedSouth,
            Face::North => Quantity::DepositedNorth,
            Face::Bottom => Quantity::DepositedBottom,
            Face::Top => Quantity::DepositedTop,
        }
    }

    /// The cloud's radius parameters, in the order the scalar forms give them: one value,
    /// median, geometric standard deviation, min, max.
    pub const CLOUD_RADIUS: [Quantity; 5] = [
        Quantity::CloudRadius,
        Quantity::CloudRadiusMedian,
        Quantity::CloudRadiusSpread,
        Quantity::CloudRadiusMin,
        Quantity::CloudRadiusMax,
    ];
    /// The cloud's density parameters, as [`Quantity::CLOUD_RADIUS`].
    pub const CLOUD_DENSITY: [Quantity; 5] = [
        Quantity::CloudDensity,
        Quantity::CloudDensityMedian,
        Quantity::CloudDensitySpread,
        Quantity::CloudDensityMin,
        Quantity::CloudDensityMax,
    ];
    /// The injected parcels' radius parameters, as [`Quantity::CLOUD_RADIUS`].
    pub const INLET_RADIUS: [Quantity; 5] = [
        Quantity::InletRadius,
        Quantity::InletRadiusMedian,
        Quantity::InletRadiusSpread,
        Quantity::InletRadiusMin,
        Quantity::InletRadiusMax,
    ];
    /// The injected parcels' density parameters, as [`Quantity::CLOUD_RADIUS`].
    pub const INLET_DENSITY: [Quantity; 5] = [
        Quantity::InletDensity,
        Quantity::InletDensityMedian,
        Quantity::InletDensitySpread,
        Quantity::InletDensityMin,
        Quantity::InletDensityMax,
    ];

    /// The quantity's position in [`Quantity::ALL`] (declaration order, which a test holds).
    pub const fn index(self) -> usize {
        self as usize
    }
}

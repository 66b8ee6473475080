//! The attributes a model variable has in FMI 2.0: base type, causality, variability, initial,
//! unit. Which variables a model has is its scene's [`super::layout::Layout`].

/// Base type of a variable, as in `<ScalarVariable>`'s child element.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BaseType {
    /// `<Real>`: `f64`.
    Real,
    /// `<Integer>`: `i32`.
    Integer,
    /// `<Boolean>`.
    Boolean,
    /// `<Enumeration declaredType="SolverMethod">`, read and written as Integer. The model has
    /// one enumeration type, [`ENUMERATION_TYPE`], whose items are
    /// [`crate::solver::MethodKind::ALL`].
    Enumeration,
}

/// The name of the model's one enumeration type.
pub const ENUMERATION_TYPE: &str = "SolverMethod";

impl BaseType {
    /// The element name in the model description.
    pub const fn element(self) -> &'static str {
        match self {
            BaseType::Real => "Real",
            BaseType::Integer => "Integer",
            BaseType::Boolean => "Boolean",
            BaseType::Enumeration => "Enumeration",
        }
    }

    /// The base type of the fmi2Get/Set functions that access it.
    pub const fn access(self) -> BaseType {
        match self {
            BaseType::Enumeration => BaseType::Integer,
            other => other,
        }
    }
}

/// FMI 2.0 causality.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    /// Set by the user before initialization.
    Parameter,
    /// Set by the master, also between steps.
    Input,
    /// Computed by the FMU.
    Output,
    /// Computed by the FMU from parameters (and the scene) at initialization; never set.
    CalculatedParameter,
}

/// FMI 2.0 variability.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variability {
    /// Constant after initialization.
    Fixed,
    /// Changes only at communication points (Integer and Boolean outputs).
    Discrete,
    /// May change continuously.
    Continuous,
}

/// FMI 2.0 `initial` attribute.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Initial {
    /// The start value is the value.
    Exact,
    /// Computed by the FMU during initialization.
    Calculated,
}

/// Units of the model, with their SI base-unit exponents.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Unit {
    /// m
    Metre,
    /// m/s
    MetrePerSecond,
    /// m/s2
    MetrePerSecondSquared,
    /// kg/m3
    KilogramPerCubicMetre,
    /// Pa.s
    PascalSecond,
    /// N
    Newton,
    /// s
    Second,
    /// 1 (dimensionless)
    One,
    /// kg
    Kilogram,
    /// kg/s
    KilogramPerSecond,
    /// 1/s
    PerSecond,
}

impl Unit {
    /// Every unit, in the order of `<UnitDefinitions>`.
    /// (The cloud's units come last, so that a one-particle scene's description keeps its order.)
    pub const ALL: [Unit; 11] = [
        Unit::Second,
        Unit::Metre,
        Unit::MetrePerSecond,
        Unit::MetrePerSecondSquared,
        Unit::KilogramPerCubicMetre,
        Unit::PascalSecond,
        Unit::Newton,
        Unit::One,
        Unit::Kilogram,
        Unit::KilogramPerSecond,
        Unit::PerSecond,
    ];

    /// The unit whose symbol is `symbol`.
    pub fn from_symbol(symbol: &str) -> Option<Unit> {
        Unit::ALL.into_iter().find(|u| u.symbol() == symbol)
    }

    /// The unit's name in the model description.
    pub const fn symbol(self) -> &'static str {
        match self {
            Unit::Metre => "m",
            Unit::MetrePerSecond => "m/s",
            Unit::MetrePerSecondSquared => "m/s2",
            Unit::KilogramPerCubicMetre => "kg/m3",
            Unit::PascalSecond => "Pa.s",
            Unit::Newton => "N",
            Unit::Second => "s",
            Unit::One => "1",
            Unit::Kilogram => "kg",
            Unit::KilogramPerSecond => "kg/s",
            Unit::PerSecond => "1/s",
        }
    }

    /// Exponents of the SI base units, as `<BaseUnit>` attributes (zeros left out).
    pub const fn base_exponents(self) -> &'static [(&'static str, i32)] {
        match self {
            Unit::Metre => &[("m", 1)],
            Unit::MetrePerSecond => &[("m", 1), ("s", -1)],
            Unit::MetrePerSecondSquared => &[("m", 1), ("s", -2)],
            Unit::KilogramPerCubicMetre => &[("kg", 1), ("m", -3)],
            Unit::PascalSecond => &[("kg", 1), ("m", -1), ("s", -1)],
            Unit::Newton => &[("kg", 1), ("m", 1), ("s", -2)],
            Unit::Second => &[("s", 1)],
            Unit::One => &[],
            Unit::Kilogram => &[("kg", 1)],
            Unit::KilogramPerSecond => &[("kg", 1), ("s", -1)],
            Unit::PerSecond => &[("s", -1)],
        }
    }
}

pub use crate::scene::Domain;

//! `[effects.*]`: which effects act, read against what each effect declares of itself
//! ([`crate::physics::effects::Spec`]). Nothing here names an effect but drag, whose table
//! chooses the law.

use std::ops::Range;

use toml::Spanned;

use super::error::Source;
use super::schema::EffectTables;
use super::{Located, SceneError, item};
use crate::physics::effects::{EffectKind, Spec};
use crate::physics::{DragLaw, Forces};

/// The effects a scene calls for. Drag always acts; everything else only where declared.
#[derive(Clone, Debug, PartialEq)]
pub struct Effects {
    /// The drag law.
    pub drag: DragLaw,
    /// The other effects, in [`EffectKind`] order.
    pub declared: Vec<DeclaredEffect>,
}

/// One effect the scene declares, with its start values.
#[derive(Clone, Debug, PartialEq)]
pub struct DeclaredEffect {
    /// Which.
    pub kind: EffectKind,
    /// The start value of its `<key>.enabled` parameter, when the scene makes it switchable.
    pub switch: Option<bool>,
    /// Start values of its parameters, in [`Spec::parameters`] order, one value per component.
    pub parameters: Vec<Located<Vec<f64>>>,
}

impl Effects {
    /// Drag alone, by `law`.
    pub fn drag(law: DragLaw) -> Effects {
        Effects { drag: law, declared: Vec::new() }
    }

    /// The declaration of `kind`, if the scene has it.
    pub fn get(&self, kind: EffectKind) -> Option<&DeclaredEffect> {
        self.declared.iter().find(|d| d.kind == kind)
    }

    /// Whether the scene declares `kind`.
    pub fn has(&self, kind: EffectKind) -> bool {
        self.get(kind).is_some()
    }

    /// The forces as the start values set them: each declared effect whose switch starts on
    /// (or, with `every_switch_on`, each declared effect), with its parameters' start values.
    pub fn forces(&self, every_switch_on: bool) -> Forces {
        let mut forces = Forces::drag(self.drag);
        for d in self.declared.iter().filter(|d| every_switch_on || d.switch != Some(false)) {
            let values: Vec<f64> = d.parameters.iter().flat_map(|p| p.value.iter().copied()).collect();
            forces.add(d.kind, &values);
        }
        forces
    }

    /// Whether the scene needs the fluid acceleration Du_f/Dt (inputs `fluid.acceleration.*`).
    pub fn needs_fluid_acceleration(&self) -> bool {
        self.declared.iter().any(|d| d.kind.spec().uses_fluid_acceleration)
    }
}

/// The `[effects]` tables read against the effects' specs.
pub(super) fn effects(source: &Source, tables: EffectTables) -> Result<Effects, SceneError> {
    let mut drag = DragLaw::SchillerNaumann;
    let mut declared: Vec<(DeclaredEffect, Range<usize>)> = Vec::new();
    for (name, table) in tables {
        let (span, table) = (table.span(), table.into_inner());
        if name.get_ref() == "drag" {
            drag = drag_law(source, table)?;
            continue;
        }
        let Some(kind) = EffectKind::from_key(name.get_ref()) else {
            let known: Vec<String> = std::iter::once("drag")
                .chain(EffectKind::ALL.iter().map(|k| k.spec().key))
                .map(|k| format!("`{k}`"))
                .collect();
            return Err(source.error(
                Some(name.span()),
                &format!("effects.{}", name.get_ref()),
                format!("unknown field `{}`, expected one of {}", name.get_ref(), known.join(", ")),
            ));
        };
        declared.push((declared_effect(source, kind, table)?, span));
    }
    // The tables come sorted by name; the effects are declared in their list's order.
    declared.sort_by_key(|(d, _)| d.kind);
    for (d, span) in &declared {
        let spec = d.kind.spec();
        if let Some(needed) = spec.needs
            && !declared.iter().any(|(other, _)| other.kind.spec().key == needed)
        {
            return Err(source.error(
                Some(span.clone()),
                &format!("effects.{}", spec.key),
                format!("{} ({}) needs {needed}: add an [effects.{needed}] table", spec.title, spec.formula),
            ));
        }
    }
    let declared = declared.into_iter().map(|(d, _)| d).collect();
    Ok(Effects { drag, declared })
}

/// `[effects.drag]`: its one key, `law`.
fn drag_law(source: &Source, table: super::schema::EffectTable) -> Result<DragLaw, SceneError> {
    let mut law = None;
    for (key, value) in table {
        if key.get_ref() != "law" {
            return Err(unknown_key(source, "drag", &key, &["law"]));
        }
        law = Some(Spanned::new(value.span(), typed::<String>(source, "effects.drag.law", value)?.value));
    }
    item(source, "effects.drag.law", law, DragLaw::SchillerNaumann, &DragLaw::ALL, DragLaw::name)
}

/// One effect's table: its parameters and, if the effect allows one, its switch.
fn declared_effect(
    source: &Source,
    kind: EffectKind,
    table: super::schema::EffectTable,
) -> Result<DeclaredEffect, SceneError> {
    let spec: &Spec = kind.spec();
    let mut parameters: Vec<Located<Vec<f64>>> =
        spec.parameters.iter().map(|p| Located { value: p.default[..p.components].to_vec(), span: None }).collect();
    let mut switch = None;
    for (key, value) in table {
        let full = format!("effects.{}.{}", spec.key, key.get_ref());
        if key.get_ref() == "enabled" && spec.switch.is_some() {
            switch = Some(typed::<bool>(source, &full, value)?.value);
            continue;
        }
        let Some(i) = spec.parameters.iter().position(|p| p.key == key.get_ref()) else {
            let mut known: Vec<&str> = spec.parameters.iter().map(|p| p.key).collect();
            if spec.switch.is_some() {
                known.push("enabled");
            }
            return Err(unknown_key(source, spec.key, &key, &known));
        };
        parameters[i] = if spec.parameters[i].components == 3 {
            let v = typed::<[f64; 3]>(source, &full, value)?;
            Located { value: v.value.to_vec(), span: v.span }
        } else {
            let v = typed::<f64>(source, &full, value)?;
            Located { value: vec![v.value], span: v.span }
        };
    }
    Ok(DeclaredEffect { kind, switch, parameters })
}

/// `value` as a `T`, or an error naming `key`.
fn typed<T: serde::de::DeserializeOwned>(
    source: &Source,
    key: &str,
    value: Spanned<toml::Value>,
) -> Result<Located<T>, SceneError> {
    let span = value.span();
    match value.into_inner().try_into::<T>() {
        Ok(v) => Ok(Located { value: v, span: Some(span) }),
        Err(e) => Err(source.error(Some(span), key, e.to_string().trim().to_string())),
    }
}

/// A key that `[effects.<effect>]` does not have.
fn unknown_key(source: &Source, effect: &str, key: &Spanned<String>, known: &[&str]) -> SceneError {
    let expected = if known.is_empty() {
        format!("[effects.{effect}] has no keys")
    } else {
        let known: Vec<String> = known.iter().map(|k| format!("`{k}`")).collect();
        format!("expected one of {}", known.join(", "))
    };
    source.error(
        Some(key.span()),
        &format!("effects.{effect}.{}", key.get_ref()),
        format!("unknown field `{}`, {expected}", key.get_ref()),
    )
}

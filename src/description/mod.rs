//! `modelDescription.xml`, generated from a scene's variable layout.
//!
//! fmi-schema 0.8's own writer emits the FMI 2.0 elements in an order the XSD rejects (and
//! empty `<InitialUnknowns/>`), so the XML is written here with quick-xml, in XSD order:
//! CoSimulation, UnitDefinitions, TypeDefinitions, LogCategories, DefaultExperiment,
//! ModelVariables, ModelStructure. A test parses it back with fmi-schema (the typed round trip)
//! and `fmpy validate` checks it against the standard.
//!
//! The GUID ([`guid`]) is a hash of a canonical form of the layout, so it is the same for every
//! build of the same scene and changes whenever a variable or an effect does; fmi2Instantiate
//! computes it from the FMU's `resources/scene.toml` (without rendering this XML) and refuses a
//! GUID that differs.

pub mod guid;

use std::io;
use std::sync::{Arc, OnceLock};

use quick_xml::Writer;

use crate::model::LogCategory;
use crate::model::layout::{Layout, Variable};
use crate::model::variables::{BaseType, Causality, ENUMERATION_TYPE, Initial, Variability};
use crate::scene::Scene;
use crate::solver::MethodKind;

/// The `<CoSimulation>` capability flags. Each one is true only where the behaviour is
/// implemented and tested.
pub const CO_SIMULATION_FLAGS: &[(&str, &str)] = &[
    ("needsExecutionTool", "false"),
    ("canHandleVariableCommunicationStepSize", "true"),
    ("canInterpolateInputs", "true"),
    ("maxOutputDerivativeOrder", "1"),
    ("canRunAsynchronuously", "false"),
    ("canBeInstantiatedOnlyOncePerProcess", "false"),
    ("canNotUseMemoryManagementFunctions", "true"),
    ("canGetAndSetFMUstate", "true"),
    ("canSerializeFMUstate", "true"),
    ("providesDirectionalDerivative", "false"),
];

/// The default experiment: 1 s in communication steps of 10 ms.
pub const DEFAULT_EXPERIMENT: &[(&str, &str)] = &[("startTime", "0.0"), ("stopTime", "1.0"), ("stepSize", "0.01")];

/// Formats a number as an xs:double that reads back to the same `f64`.
fn number(value: f64) -> String {
    format!("{value:?}")
}

fn causality(c: Causality) -> &'static str {
    match c {
        Causality::Parameter => "parameter",
        Causality::Input => "input",
        Causality::Output => "output",
        Causality::CalculatedParameter => "calculatedParameter",
    }
}

fn variability(v: Variability) -> &'static str {
    match v {
        Variability::Fixed => "fixed",
        Variability::Discrete => "discrete",
        Variability::Continuous => "continuous",
    }
}

fn initial(i: Initial) -> &'static str {
    match i {
        Initial::Exact => "exact",
        Initial::Calculated => "calculated",
    }
}

/// 1-based indices (as ModelStructure counts) of `deps`, space-separated and ascending.
fn indices(deps: impl Iterator<Item = usize>) -> String {
    let mut list: Vec<usize> = deps.map(|i| i + 1).collect();
    list.sort_unstable();
    list.iter().map(|i| i.to_string()).collect::<Vec<_>>().join(" ")
}

fn write_variable(w: &mut Writer<Vec<u8>>, vr: usize, v: &Variable) -> io::Result<()> {
    let vr = vr.to_string();
    let mut e = w.create_element("ScalarVariable").with_attributes([
        ("name", v.name.as_str()),
        ("valueReference", vr.as_str()),
        ("description", v.description.as_str()),
        ("causality", causality(v.causality)),
        ("variability", variability(v.variability)),
    ]);
    if let Some(i) = v.initial {
        e = e.with_attribute(("initial", initial(i)));
    }
    e.write_inner_content(|w| {
        let tag = v.base.element();
        let mut attrs: Vec<(&str, String)> = Vec::new();
        if v.base == BaseType::Enumeration {
            attrs.push(("declaredType", ENUMERATION_TYPE.to_string()));
        }
        if let Some(unit) = v.unit {
            attrs.push(("unit", unit.symbol().to_string()));
        }
        let (min, max) = v.domain.bounds();
        let as_text = |x: f64| if v.base == BaseType::Real { number(x) } else { format!("{}", x as i64) };
        if let Some(min) = min {
            attrs.push(("min", as_text(min)));
        }
        if let Some(max) = max {
            attrs.push(("max", as_text(max)));
        }
        if let Some(start) = v.start {
            let text = match v.base {
                BaseType::Boolean => (if start != 0.0 { "true" } else { "false" }).to_string(),
                _ => as_text(start),
            };
            attrs.push(("start", text));
        }
        w.create_element(tag).with_attributes(attrs.iter().map(|(k, v)| (*k, v.as_str()))).write_empty()?;
        Ok(())
    })?;
    Ok(())
}

fn write_unknowns(w: &mut Writer<Vec<u8>>, layout: &Layout, tag: &str, inputs_only: bool) -> io::Result<()> {
    w.create_element(tag).write_inner_content(|w| {
        for (i, v) in layout.all().enumerate() {
            let listed = match v.causality {
                Causality::Output => true,
                // InitialUnknowns lists the calculated parameters too (FMI 2.0, 2.2.8).
                Causality::CalculatedParameter => !inputs_only,
                Causality::Input | Causality::Parameter => false,
            };
            if !listed {
                continue;
            }
            let deps = v
                .depends_on
                .iter()
                .filter(|&&d| !inputs_only || layout.variables[d as usize].causality == Causality::Input)
                // (Dependencies are never per-parcel variables, which come after all others.)
                .map(|&d| d as usize);
            let index = (i + 1).to_string();
            w.create_element("Unknown")
                .with_attributes([("index", index.as_str()), ("dependencies", indices(deps).as_str())])
                .write_empty()?;
        }
        Ok(())
    })?;
    Ok(())
}

/// Renders the description of `layout` with `guid`.
fn render(layout: &Layout, guid: &str) -> io::Result<String> {
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    w.get_mut().extend_from_slice(b"<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    let generation_tool = format!("particle-drag-fmu {}", env!("CARGO_PKG_VERSION"));
    w.create_element("fmiModelDescription")
        .with_attributes([
            ("fmiVersion", "2.0"),
            ("modelName", layout.name.as_str()),
            ("guid", guid),
            ("description", layout.description.as_str()),
            ("version", env!("CARGO_PKG_VERSION")),
            ("generationTool", generation_tool.as_str()),
            ("variableNamingConvention", "structured"),
            ("numberOfEventIndicators", "0"),
        ])
        .write_inner_content(|w| {
            w.create_element("CoSimulation")
                .with_attribute(("modelIdentifier", layout.name.as_str()))
                .with_attributes(CO_SIMULATION_FLAGS.iter().copied())
                .write_empty()?;
            w.create_element("UnitDefinitions").write_inner_content(|w| {
                for unit in layout.units() {
                    w.create_element("Unit").with_attribute(("name", unit.symbol())).write_inner_content(|w| {
                        let exps: Vec<(&str, String)> =
                            unit.base_exponents().iter().map(|(b, e)| (*b, e.to_string())).collect();
                        w.create_element("BaseUnit")
                            .with_attributes(exps.iter().map(|(k, v)| (*k, v.as_str())))
                            .write_empty()?;
                        Ok(())
                    })?;
                }
                Ok(())
            })?;
            w.create_element("TypeDefinitions").write_inner_content(|w| {
                w.create_element("SimpleType").with_attribute(("name", ENUMERATION_TYPE)).write_inner_content(|w| {
                    w.create_element("Enumeration").write_inner_content(|w| {
                        for m in MethodKind::ALL {
                            let value = (m as u32).to_string();
                            w.create_element("Item")
                                .with_attributes([
                                    ("name", m.name()),
                                    ("value", value.as_str()),
                                    ("description", m.description()),
                                ])
                                .write_empty()?;
                        }
                        Ok(())
                    })?;
                    Ok(())
                })?;
                Ok(())
            })?;
            w.create_element("LogCategories").write_inner_content(|w| {
                for c in LogCategory::ALL {
                    w.create_element("Category")
                        .with_attributes([("name", c.name()), ("description", c.description())])
                        .write_empty()?;
                }
                Ok(())
            })?;
            w.create_element("DefaultExperiment").with_attributes(DEFAULT_EXPERIMENT.iter().copied()).write_empty()?;
            w.create_element("ModelVariables").write_inner_content(|w| {
                for (vr, v) in layout.all().enumerate() {
                    write_variable(w, vr, &v)?;
                }
                Ok(())
            })?;
            w.create_element("ModelStructure").write_inner_content(|w| {
                write_unknowns(w, layout, "Outputs", true)?;
                write_unknowns(w, layout, "InitialUnknowns", false)
            })?;
            Ok(())
        })?;
    let mut text = String::from_utf8(w.into_inner()).expect("the writer writes UTF-8");
    text.push('\n');
    Ok(text)
}

/// A scene's model description and the GUID that is its hash.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Description {
    /// The GUID: a content hash of the description, checked by fmi2Instantiate.
    pub guid: String,
    /// The complete `modelDescription.xml`.
    pub xml: String,
}

impl Description {
    /// The description of `layout`.
    pub fn of(layout: &Layout) -> Description {
        let guid = Self::guid_of(layout);
        let xml = render(layout, &guid).expect("writing to memory cannot fail");
        Description { guid, xml }
    }

    /// The GUID of `layout`'s description, without rendering the XML that carries it (all
    /// fmi2Instantiate needs to check a scene): [`guid::guid_of`].
    pub fn guid_of(layout: &Layout) -> String {
        guid::guid_of(layout)
    }
}

/// The default scene's layout and description, built once.
fn default() -> &'static (Arc<Layout>, Description) {
    static CELL: OnceLock<(Arc<Layout>, Description)> = OnceLock::new();
    CELL.get_or_init(|| {
        let layout = Layout::build(&Scene::default_scene()).expect("the default scene builds (a test checks it)");
        let description = Description::of(&layout);
        (Arc::new(layout), description)
    })
}

/// The default scene's variable layout.
pub fn default_layout() -> &'static Arc<Layout> {
    &default().0
}

/// The GUID of the default `ParticleDrag.fmu`.
pub fn guid() -> &'static str {
    &default().1.guid
}

/// The default `ParticleDrag.fmu`'s `modelDescription.xml`.
pub fn model_description() -> &'static str {
    &default().1.xml
}

//! The generated modelDescription.xml: typed round trip through fmi-schema, the checked-in
//! copy, the README's variable table and the GUID.

use fmi_schema::fmi2::{self as schema, Fmi2ModelDescription, ScalarVariableElement};
use particle_drag_fmu::description::{CO_SIMULATION_FLAGS, guid, model_description};
use particle_drag_fmu::docs::variable_table_markdown;
use particle_drag_fmu::model::LogCategory;
use particle_drag_fmu::model::variables::{BaseType, Causality, Initial, Unit, VARIABLES, Variability};

fn parsed() -> Fmi2ModelDescription {
    fmi_schema::deserialize(model_description()).expect("fmi-schema parses the generated description")
}

fn root_file(name: &str) -> String {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(name);
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

#[test]
fn parses_back_to_the_variable_table() {
    let md = parsed();
    assert_eq!(md.fmi_version, "2.0");
    assert_eq!(md.guid, guid());
    let cs = md.co_simulation.as_ref().expect("a CoSimulation element");
    assert_eq!(cs.model_identifier, particle_drag_fmu::MODEL_IDENTIFIER);
    assert_eq!(cs.can_handle_variable_communication_step_size, Some(true));
    assert_eq!(cs.can_get_and_set_fmu_state, Some(true));
    assert_eq!(cs.can_serialize_fmu_state, Some(true));
    assert_eq!(md.model_variables.variables.len(), VARIABLES.len());
    for (vr, (sv, v)) in md.model_variables.variables.iter().zip(VARIABLES).enumerate() {
        assert_eq!(sv.name, v.name);
        assert_eq!(sv.value_reference as usize, vr, "{}", v.name);
        assert_eq!(sv.description.as_deref(), Some(v.description));
        let causality = match v.causality {
            Causality::Parameter => schema::Causality::Parameter,
            Causality::Input => schema::Causality::Input,
            Causality::Output => schema::Causality::Output,
        };
        assert_eq!(sv.causality, causality, "{}", v.name);
        let variability = match v.variability {
            Variability::Fixed => schema::Variability::Fixed,
            Variability::Discrete => schema::Variability::Discrete,
            Variability::Continuous => schema::Variability::Continuous,
        };
        assert_eq!(sv.variability, Some(variability), "{}", v.name);
        let initial = v.initial.map(|i| match i {
            Initial::Exact => schema::Initial::Exact,
            Initial::Calculated => schema::Initial::Calculated,
        });
        assert_eq!(sv.initial, initial, "{}", v.name);
        match (&sv.elem, v.base) {
            (ScalarVariableElement::Real(r), BaseType::Real) => assert_eq!(r.start, v.start, "{}", v.name),
            (ScalarVariableElement::Integer(i), BaseType::Integer) => {
                assert_eq!(i.start.map(f64::from), v.start, "{}", v.name)
            }
            (ScalarVariableElement::Boolean(b), BaseType::Boolean) => {
                assert_eq!(b.start, v.start.map(|s| s != 0.0), "{}", v.name)
            }
            // fmi-schema 0.8 keeps no attributes of <Enumeration>; the pytest suite checks them.
            (ScalarVariableElement::Enumeration, BaseType::Enumeration) => {}
            (other, base) => panic!("{}: element {other:?} for a {base:?}", v.name),
        }
    }
}

#[test]
fn model_structure_lists_every_output_with_its_dependencies() {
    let md = parsed();
    let outputs: Vec<usize> =
        VARIABLES.iter().enumerate().filter(|(_, v)| v.causality == Causality::Output).map(|(i, _)| i + 1).collect();
    let listed: Vec<usize> = md.model_structure.outputs.unknowns.iter().map(|u| u.index as usize).collect();
    assert_eq!(listed, outputs);
    let initial: Vec<usize> = md.model_structure.initial_unknowns.unknowns.iter().map(|u| u.index as usize).collect();
    assert_eq!(initial, outputs);
    for u in &md.model_structure.outputs.unknowns {
        let v = &VARIABLES[u.index as usize - 1];
        for d in &u.dependencies {
            assert_eq!(VARIABLES[*d as usize - 1].causality, Causality::Input, "{} depends on a non-input", v.name);
        }
    }
    for u in &md.model_structure.initial_unknowns.unknowns {
        let v = &VARIABLES[u.index as usize - 1];
        let want: std::collections::BTreeSet<u32> = v.depends_on.iter().map(|d| *d as u32 + 1).collect();
        let got: std::collections::BTreeSet<u32> = u.dependencies.iter().copied().collect();
        assert_eq!(got, want, "{}", v.name);
    }
}

#[test]
fn units_and_log_categories_are_declared() {
    let md = parsed();
    let units = &md.unit_definitions.as_ref().expect("UnitDefinitions").units;
    let names: Vec<_> = units.iter().map(|u| u.name.as_str()).collect();
    let want: Vec<_> = Unit::ALL.iter().map(|u| u.symbol()).collect();
    assert_eq!(names, want);
    let newton = units.iter().find(|u| u.name == "N").and_then(|u| u.base_unit.as_ref()).expect("N has a BaseUnit");
    assert_eq!((newton.kg, newton.m, newton.s), (Some(1), Some(1), Some(-2)));
    let categories: Vec<_> =
        md.log_categories.as_ref().expect("LogCategories").categories.iter().map(|c| c.name.clone()).collect();
    let want: Vec<_> = LogCategory::ALL.iter().map(|c| c.name().to_string()).collect();
    assert_eq!(categories, want);
}

#[test]
fn elements_are_in_the_order_of_the_fmi2_xsd() {
    let xml = model_description();
    let order = [
        "<CoSimulation",
        "<UnitDefinitions>",
        "<LogCategories>",
        "<DefaultExperiment",
        "<ModelVariables>",
        "<ModelStructure>",
        "<Outputs>",
        "<InitialUnknowns>",
    ];
    let positions: Vec<usize> =
        order.iter().map(|tag| xml.find(tag).unwrap_or_else(|| panic!("{tag} missing"))).collect();
    assert!(positions.windows(2).all(|w| w[0] < w[1]), "{positions:?}");
    for (flag, value) in CO_SIMULATION_FLAGS {
        assert!(xml.contains(&format!("{flag}=\"{value}\"")), "{flag}");
    }
}

#[test]
fn checked_in_copy_equals_the_generated_description() {
    assert_eq!(
        root_file("modelDescription/modelDescription.xml"),
        model_description(),
        "modelDescription/modelDescription.xml is stale: run `cargo xtask description`"
    );
}

#[test]
fn readme_variable_table_equals_the_generated_one() {
    assert!(
        root_file("README.md").contains(&variable_table_markdown()),
        "README.md's variable table is stale: paste the output of `cargo xtask variables`"
    );
}

#[test]
fn guid_is_a_content_hash() {
    let g = guid();
    assert_eq!(g.len(), 38);
    assert!(g.starts_with('{') && g.ends_with('}'));
    // The GUID is the hash of the description rendered without it: recompute it here.
    let unsigned = model_description().replacen(g, "", 1);
    use sha2::Digest;
    let digest = sha2::Sha256::digest(unsigned.as_bytes());
    let hex: String = digest[..4].iter().map(|b| format!("{b:02x}")).collect();
    assert_eq!(&g[1..9], hex);
}

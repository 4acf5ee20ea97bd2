//! For every FMU of the registry: the committed copy of its model description
//! (`modelDescription/modelDescription.xml` for WheelRail, `modelDescription/<id>.xml` for the
//! others) is what its variables table generates, it reads back through `fmi-schema`'s typed
//! FMI 2.0 model, and it is consistent with the table (indices, units, enumerations,
//! ModelStructure).

mod fmi_host;

use std::collections::HashSet;
use std::str::FromStr;

use fmi_host::fmus::{cases, Case};
use fmi_schema::fmi2::{Causality as XmlCausality, Fmi2ModelDescription, Initial, ScalarVariableElement, Variability as XmlVariability};
use wheelrail::fmi::model_description::{format_real, LOG_CATEGORIES};
use wheelrail::fmi::table::{Causality, VarType, Variability};
use wheelrail::fmus::committed_model_description;

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

/// 1-based index of a variable in `<ModelVariables>`.
fn index(case: Case, value_reference: u32) -> Option<usize> {
    case.variables().iter().position(|v| v.value_reference == value_reference).map(|i| i + 1)
}

#[test]
fn committed_model_descriptions_are_what_the_tables_generate() {
    for case in cases() {
        let path = committed_model_description(case.id());
        let committed = std::fs::read_to_string(format!("{ROOT}/{path}")).unwrap_or_else(|e| panic!("{path} is committed: {e}"));
        let generated = case.fmu.model_description_xml();
        if committed != generated {
            let line = committed.lines().zip(generated.lines()).position(|(a, b)| a != b).map_or(0, |i| i + 1);
            panic!(
                "{path} differs from what {}'s variables table generates (first at line {line}).\n\
                 Regenerate it with\n    cargo run -p fmu-build -- --write-model-description\nand commit it.",
                case.id()
            );
        }
    }
}

#[test]
fn every_committed_model_description_belongs_to_a_registered_fmu() {
    let expected: HashSet<String> = cases().iter().map(|c| committed_model_description(c.id())).collect();
    for entry in std::fs::read_dir(format!("{ROOT}/modelDescription")).unwrap() {
        let name = entry.unwrap().file_name().into_string().unwrap();
        let path = format!("modelDescription/{name}");
        assert!(expected.contains(&path), "{path} is the model description of no FMU of src/fmus/mod.rs");
    }
}

#[test]
fn guids_are_deterministic_well_formed_and_one_per_fmu() {
    let mut seen = HashSet::new();
    for case in cases() {
        let g = case.fmu.guid();
        assert_eq!(g.len(), 38, "{g}");
        let parts: Vec<&str> = g.trim_start_matches('{').trim_end_matches('}').split('-').collect();
        assert_eq!(parts.iter().map(|p| p.len()).collect::<Vec<_>>(), vec![8, 4, 4, 4, 12]);
        assert!(parts.iter().all(|p| p.chars().all(|c| c.is_ascii_hexdigit())));
        let xml = case.fmu.model_description_xml();
        assert_eq!(xml, case.fmu.model_description_xml());
        assert!(xml.contains(&format!("guid=\"{g}\"")));
        assert!(seen.insert(g.to_owned()), "{}: GUID {g} is another FMU's", case.id());
    }
}

#[test]
fn model_descriptions_read_back_through_fmi_schema() {
    for case in cases() {
        let identity = case.fmu.identity();
        let variables = case.variables();
        let xml = case.fmu.model_description_xml();
        let md = Fmi2ModelDescription::from_str(&xml).unwrap_or_else(|e| panic!("{case:?}: fmi-schema parses the generated file: {e}"));
        assert_eq!(md.fmi_version, "2.0");
        assert_eq!(md.model_name, identity.model_name);
        assert_eq!(md.guid, case.fmu.guid());
        assert_eq!(md.variable_naming_convention.as_deref(), Some("structured"));
        let cs = md.co_simulation.as_ref().expect("CoSimulation");
        assert_eq!(cs.model_identifier, identity.model_identifier);
        assert_eq!(cs.can_handle_variable_communication_step_size, Some(true));
        assert_eq!(cs.can_get_and_set_fmu_state, Some(true));
        assert_eq!(cs.can_serialize_fmu_state, Some(true));
        assert_eq!(cs.can_not_use_memory_management_functions, Some(true));
        assert_eq!(cs.can_be_instantiated_only_once_per_process, Some(false));
        // The derivative capabilities as the identity and the table declare them (SPEC §10).
        let capabilities = identity.capabilities;
        assert_eq!(cs.can_interpolate_inputs, Some(capabilities.interpolates_inputs));
        assert_eq!(cs.max_output_derivative_order, Some(u32::from(capabilities.output_derivatives)));
        let directional = case.fmu.dependencies().iter().any(|d| !d.is_empty());
        assert_eq!(cs.provides_directional_derivative, Some(directional));
        assert!(md.model_exchange.is_none());
        let de = md.default_experiment.as_ref().expect("DefaultExperiment");
        let expected = identity.default_experiment;
        assert_eq!(
            (de.start_time, de.stop_time, de.step_size),
            (Some(expected.start_time), Some(expected.stop_time), Some(expected.step_size))
        );
        let categories: Vec<&str> = md.log_categories.as_ref().unwrap().categories.iter().map(|c| c.name.as_str()).collect();
        assert_eq!(categories, LOG_CATEGORIES.iter().map(|(n, _)| *n).collect::<Vec<_>>());

        let units = md.unit_definitions.as_ref().expect("UnitDefinitions");
        assert_eq!(units.units.len(), case.fmu.units().len());

        assert_eq!(md.model_variables.variables.len(), variables.len());
        for (sv, v) in md.model_variables.variables.iter().zip(variables) {
            assert_eq!(sv.name, v.name);
            assert_eq!(sv.value_reference, v.value_reference);
            assert_eq!(sv.description.as_deref(), Some(v.description), "{}: every variable has a description", v.name);
            assert!(!v.description.is_empty());
            let (causality, initial) = match v.causality {
                Causality::Parameter => (XmlCausality::Parameter, Some(Initial::Exact)),
                Causality::Input => (XmlCausality::Input, None),
                Causality::Output => (XmlCausality::Output, Some(Initial::Calculated)),
            };
            assert_eq!(sv.causality, causality, "{}", v.name);
            assert_eq!(sv.initial, initial, "{}", v.name);
            let variability = match v.variability {
                Variability::Fixed => XmlVariability::Fixed,
                Variability::Discrete => XmlVariability::Discrete,
                Variability::Continuous => XmlVariability::Continuous,
            };
            assert_eq!(sv.variability, Some(variability), "{}", v.name);
            match (&sv.elem, v.ty) {
                (ScalarVariableElement::Real(real), VarType::Real) => {
                    let start = if v.causality == Causality::Output { None } else { v.start.map(|s| s.as_f64()) };
                    assert_eq!(real.start, start, "{}: start read back exactly", v.name);
                }
                (ScalarVariableElement::Integer(int), VarType::Integer) => {
                    assert_eq!(int.start.map(f64::from), v.start.map(|s| s.as_f64()), "{}", v.name);
                }
                (ScalarVariableElement::Boolean(b), VarType::Boolean) => {
                    let start = if v.causality == Causality::Output { None } else { v.start.map(|s| s.as_f64() != 0.0) };
                    assert_eq!(b.start, start, "{}", v.name);
                }
                (ScalarVariableElement::Enumeration, VarType::Enumeration(_)) => {}
                (elem, ty) => panic!("{}: element {elem:?} for type {ty:?}", v.name),
            }
        }

        let outputs: Vec<u32> =
            variables.iter().filter(|v| v.causality == Causality::Output).map(|v| index(case, v.value_reference).unwrap() as u32).collect();
        let listed: Vec<u32> = md.model_structure.outputs.unknowns.iter().map(|u| u.index).collect();
        assert_eq!(listed, outputs, "ModelStructure/Outputs: every output, 1-based, in order");
        // Each output's direct dependencies, 1-based and ordered; an input for each, its kind
        // given for each.
        let declared = case.fmu.dependencies();
        for u in &md.model_structure.outputs.unknowns {
            let expected: Vec<u32> = declared[u.index as usize - 1].iter().map(|(j, _)| *j as u32 + 1).collect();
            assert_eq!(u.dependencies, expected, "{}: dependencies of output {}", case.id(), u.index);
            assert!(u.dependencies.windows(2).all(|w| w[0] < w[1]), "ordered");
            assert!(u.dependencies.iter().all(|&j| variables[j as usize - 1].causality == Causality::Input));
            assert_eq!(u.dependencies_kind.len(), u.dependencies.len());
        }
        let initial: Vec<u32> = md.model_structure.initial_unknowns.unknowns.iter().map(|u| u.index).collect();
        assert_eq!(initial, outputs, "InitialUnknowns: the outputs (initial=calculated)");
        assert!(md.model_structure.derivatives.unknowns.is_empty());
        assert!(outputs.iter().all(|&i| i >= 1 && i as usize <= variables.len()));
    }
}

#[test]
fn the_tables_are_consistent_with_what_the_xml_declares() {
    for case in cases() {
        let variables = case.variables();
        let names: HashSet<&str> = variables.iter().map(|v| v.name).collect();
        assert_eq!(names.len(), variables.len(), "unique names");
        let vrs: HashSet<u32> = variables.iter().map(|v| v.value_reference).collect();
        assert_eq!(vrs.len(), variables.len(), "unique value references");
        let units: HashSet<&str> = case.fmu.units().iter().map(|u| u.name).collect();
        let xml = case.fmu.model_description_xml();
        for v in variables {
            match v.ty {
                VarType::Real => {
                    let unit = v.unit.unwrap_or_else(|| panic!("{}: every Real has a unit", v.name));
                    assert!(units.contains(unit), "{}: unit {unit} is declared in UnitDefinitions", v.name);
                }
                VarType::Enumeration(e) => {
                    assert!(case.fmu.enum_types().iter().any(|t| t.name == e.name), "{}: type {} declared", v.name, e.name);
                    assert!(xml.contains(&format!("<Enumeration declaredType=\"{}\"", e.name)));
                }
                _ => {}
            }
            if let (Some(min), Some(max)) = (v.min, v.max) {
                assert!(min <= max, "{}", v.name);
            }
            if v.causality != Causality::Output {
                let start = v.start.unwrap_or_else(|| panic!("{}: parameters and inputs have a start", v.name)).as_f64();
                assert!(v.min.is_none_or(|m| start >= m) && v.max.is_none_or(|m| start <= m), "{}: start within range", v.name);
            }
            // A generated per-wheel row is named for its index: wheel[index + 1].…, or per side of a
            // wheelset wheelset[index / 2 + 1].left.… (even index) or .right.… (odd); a row without
            // an index in its name borrows another table's row (its index is its place there).
            if v.index > 0 && v.name.contains('[') {
                let side = if v.index % 2 == 0 { "left" } else { "right" };
                let per_side = format!("wheelset[{}].{side}.", v.index / 2 + 1);
                let per_wheelset = format!("wheelset[{}].", v.index + 1);
                let named = if v.name.contains(".left.") || v.name.contains(".right.") {
                    v.name.starts_with(&per_side)
                } else if v.name.starts_with("wheelset[") {
                    v.name.starts_with(&per_wheelset)
                } else {
                    v.name.contains(&format!("[{}]", v.index + 1))
                };
                assert!(named, "{}: index {}", v.name, v.index);
            }
        }
        for ty in case.fmu.enum_types() {
            assert!(xml.contains(&format!("<SimpleType name=\"{}\">", ty.name)));
            for item in ty.items {
                assert!(xml.contains(&format!("<Item name=\"{}\" value=\"{}\"", item.name, item.value)));
            }
        }
    }
}

#[test]
fn the_wheelrail_fmu_keeps_its_identity() {
    let case = fmi_host::fmus::case("WheelRail");
    let xml = case.fmu.model_description_xml();
    assert!(xml.contains(r#"<DefaultExperiment startTime="0" stopTime="0.02" stepSize="0.0001"/>"#));
    assert_eq!(case.fmu.identity().model_name, "WheelRail");
    assert_eq!(committed_model_description("WheelRail"), "modelDescription/modelDescription.xml");
}

#[test]
fn reals_are_written_so_they_read_back_to_the_same_bits() {
    for x in [0.0, 1e-4, 2.346e-5, 9.0e10, 115.2e6, 0.39, 61128.6, -1.0, 1e-8, 165.96e3, 0.1 + 0.2] {
        assert_eq!(format_real(x).parse::<f64>().unwrap().to_bits(), x.to_bits(), "{x}");
    }
}

#[test]
fn documentation_lists_every_variable() {
    for case in cases() {
        let html = case.fmu.documentation_html();
        for v in case.variables() {
            assert!(html.contains(&format!("<code>{}</code>", v.name)), "{}", v.name);
        }
        assert!(html.contains(case.fmu.guid()));
        assert!(html.contains(&format!("<h1>{}</h1>", case.fmu.identity().model_name)));
    }
}

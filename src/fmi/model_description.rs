//! `modelDescription.xml` (and the FMU's `documentation/index.html`) generated from an FMU's
//! identity ([`Identity`]) and its variables table (the rows of [`super::table::Variables`]);
//! the same generator for every FMU.
//!
//! ## Why not everything through `fmi-schema`
//! The typed FMI 2.0 structs of `fmi-schema` 0.8 write the elements they model completely, and
//! this generator uses them for those: `<CoSimulation>`, `<Category>`, `<Unit>`/`<BaseUnit>` and
//! `<DefaultExperiment>`. They cannot express the rest of what this FMU needs, so that part is
//! written here by hand (with the same attribute escaping):
//! - `ScalarVariable/Real` has no `unit`, `min` or `max` attribute (only `declaredType`,
//!   `start`, `derivative`, `reinit`), and `Integer` no `min`/`max`;
//! - `ScalarVariable/Enumeration` is a unit variant: no `declaredType` (required by the
//!   standard) and no `start`;
//! - `SimpleType/Enumeration` cannot hold its `<Item>`s;
//! - `Unknown` drops an empty `dependencies` list, but `dependencies=""` ("depends on no
//!   input": no direct feedthrough) is what the outputs of this FMU must say.
//!
//! A test parses the generated file back with `fmi-schema`'s `Fmi2ModelDescription`, so the
//! hand-written part is still checked against the typed schema.
//!
//! ## GUID
//! The GUID is a 128-bit FNV-1a digest of the model description rendered with an empty GUID,
//! formatted as `{8-4-4-4-12}` ([`guid_of`]). Every row of the table (names, value references,
//! types, units, starts, ranges, descriptions), the units, the enumerations, the FMU's identity
//! and the crate version enter the file and hence the digest; nothing else does (no date), so
//! two builds of the same table give the same GUID and the same file, and two FMUs (two
//! tables or identities) different GUIDs. fmi2Instantiate picks the FMU whose GUID its
//! `fmuGUID` argument is ([`super::fmu::select`]).

use std::fmt::Write as _;

use fmi_schema::fmi2 as schema;

use super::adapter::{DependencyKind, Identity};
use super::table::{Causality, EnumType, Unit, Value, VarType, Variability, Variable};

/// Log categories declared in `<LogCategories>` and accepted by fmi2SetDebugLogging, with
/// their descriptions (`logEvents`: the FMU's own, [`Identity::log_events`]).
pub const LOG_CATEGORIES: &[(&str, &str)] = &[
    ("logStatusError", "Calls that return fmi2Error or fmi2Fatal, with the reason (always logged)"),
    ("logStatusWarning", "Calls that return fmi2Warning"),
    ("logCalls", "Every fmi2 call, with its arguments"),
    ("logEvents", "State-machine transitions"),
];

/// 128-bit FNV-1a digest (a fingerprint, not a cryptographic hash).
pub fn fnv1a_128(bytes: &[u8]) -> u128 {
    const OFFSET: u128 = 0x6c62272e07bb014262b821756295c58d;
    const PRIME: u128 = 0x0000000001000000000000000000013B;
    bytes.iter().fold(OFFSET, |h, &b| (h ^ u128::from(b)).wrapping_mul(PRIME))
}

/// The GUID of a model description rendered with an empty GUID,
/// `{xxxxxxxx-xxxx-xxxx-xxxx-xxxxxxxxxxxx}`.
pub fn guid_of(model_description_without_guid: &str) -> String {
    let h = fnv1a_128(model_description_without_guid.as_bytes());
    let hex = format!("{h:032x}");
    format!("{{{}-{}-{}-{}-{}}}", &hex[0..8], &hex[8..12], &hex[12..16], &hex[16..20], &hex[20..32])
}

/// XML attribute escaping.
fn esc(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            c => out.push(c),
        }
    }
    out
}

/// A real number as an `xs:double` that reads back to the same bits: the shortest
/// round-trip form, with an exponent for very small and very large magnitudes.
pub fn format_real(x: f64) -> String {
    let a = x.abs();
    if x == 0.0 {
        "0".into()
    } else if (1e-3..1e7).contains(&a) {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}

/// One element written by `fmi-schema` (a macro, so this crate need not name `hard_xml`).
macro_rules! fragment {
    ($value:expr) => {
        fmi_schema::serialize($value, true).expect("fmi-schema writes its own types")
    };
}

fn unit_element(unit: &Unit) -> String {
    if unit.m_half {
        // FMI 2.0 BaseUnit exponents are integers, so N/m^1.5 = kg·m^-0.5·s^-2 has no exact
        // BaseUnit. Declaring kg=1, m=-1, s=-2 would tell importers a wrong dimension (and let
        // them silently convert to N/m); a unit without BaseUnit is allowed by the schema and
        // simply means "no conversion known", which is the truth.
        let unit = schema::Fmi2Unit { name: unit.name.into(), base_unit: None, display_unit: vec![] };
        return format!(
            "    <!-- {} = kg.m^-0.5.s^-2: no integer BaseUnit exists, so none is declared -->\n    {}\n",
            unit.name,
            fragment!(&unit)
        );
    }
    let exp = |e: i32| if e == 0 { None } else { Some(e) };
    let base = schema::BaseUnit { kg: exp(unit.kg), m: exp(unit.m), s: exp(unit.s), ..Default::default() };
    let unit = schema::Fmi2Unit { name: unit.name.into(), base_unit: Some(base), display_unit: vec![] };
    format!("    {}\n", fragment!(&unit))
}

fn causality<A>(v: &Variable<A>) -> &'static str {
    match v.causality {
        Causality::Parameter => "parameter",
        Causality::Input => "input",
        Causality::Output => "output",
    }
}

fn variability<A>(v: &Variable<A>) -> &'static str {
    match v.variability {
        Variability::Fixed => "fixed",
        Variability::Discrete => "discrete",
        Variability::Continuous => "continuous",
    }
}

/// `initial` per FMI 2.0 Table 4.1: parameters are set by the host before initialization
/// (exact); inputs may not carry `initial`; outputs are computed by the FMU (calculated,
/// hence no start).
fn initial<A>(v: &Variable<A>) -> Option<&'static str> {
    match v.causality {
        Causality::Parameter => Some("exact"),
        Causality::Input => None,
        Causality::Output => Some("calculated"),
    }
}

fn type_element<A>(v: &Variable<A>) -> String {
    let mut attrs = String::new();
    let start = match v.causality {
        Causality::Output => None,
        _ => v.start,
    };
    match v.ty {
        VarType::Real => {
            if let Some(unit) = v.unit {
                write!(attrs, r#" unit="{}""#, esc(unit)).unwrap();
            }
            if let Some(min) = v.min {
                write!(attrs, r#" min="{}""#, format_real(min)).unwrap();
            }
            if let Some(max) = v.max {
                write!(attrs, r#" max="{}""#, format_real(max)).unwrap();
            }
            if let Some(start) = start {
                write!(attrs, r#" start="{}""#, format_real(start.as_f64())).unwrap();
            }
            format!("<Real{attrs}/>")
        }
        VarType::Integer => {
            if let Some(min) = v.min {
                write!(attrs, r#" min="{}""#, min as i64).unwrap();
            }
            if let Some(max) = v.max {
                write!(attrs, r#" max="{}""#, max as i64).unwrap();
            }
            if let Some(start) = start {
                write!(attrs, r#" start="{}""#, start.as_f64() as i64).unwrap();
            }
            format!("<Integer{attrs}/>")
        }
        VarType::Boolean => {
            if let Some(start) = start {
                let b = matches!(start, Value::Boolean(true)) || start.as_f64() != 0.0;
                write!(attrs, r#" start="{b}""#).unwrap();
            }
            format!("<Boolean{attrs}/>")
        }
        VarType::Enumeration(ty) => {
            write!(attrs, r#" declaredType="{}""#, esc(ty.name)).unwrap();
            if let Some(start) = start {
                write!(attrs, r#" start="{}""#, start.as_f64() as i64).unwrap();
            }
            format!("<Enumeration{attrs}/>")
        }
    }
}

/// The `modelDescription.xml` of an FMU: its identity, its rows (in `<ModelVariables>`
/// order), the units and enumeration types they use, and its GUID (empty when computing it).
pub fn render<A>(
    identity: &Identity,
    rows: &[Variable<A>],
    dependencies: &[Vec<(usize, DependencyKind)>],
    units: &[Unit],
    enum_types: &[&EnumType],
    guid: &str,
) -> String {
    let mut x = String::new();
    x.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    // (No "--" inside an XML comment: the regeneration command is in the test's message.)
    writeln!(x, "<!-- Generated from the variables table {} by fmu-build; do not edit. -->", identity.table_source).unwrap();
    write!(
        x,
        concat!(
            "<fmiModelDescription\n",
            "  fmiVersion=\"2.0\"\n",
            "  modelName=\"{}\"\n",
            "  guid=\"{}\"\n",
            "  description=\"{}\"\n",
            "  version=\"{}\"\n",
            "  license=\"{}\"\n",
            "  generationTool=\"wheelrail fmu-build {}\"\n",
            "  variableNamingConvention=\"structured\">\n"
        ),
        esc(identity.model_name),
        esc(guid),
        esc(identity.description),
        env!("CARGO_PKG_VERSION"),
        esc(env!("CARGO_PKG_LICENSE")),
        env!("CARGO_PKG_VERSION"),
    )
    .unwrap();

    let co_simulation = schema::CoSimulation {
        model_identifier: identity.model_identifier.into(),
        can_handle_variable_communication_step_size: Some(true),
        can_interpolate_inputs: Some(identity.capabilities.interpolates_inputs),
        max_output_derivative_order: Some(u32::from(identity.capabilities.output_derivatives)),
        can_run_asynchronuously: Some(false),
        can_be_instantiated_only_once_per_process: Some(false),
        can_not_use_memory_management_functions: Some(true),
        can_get_and_set_fmu_state: Some(true),
        can_serialize_fmu_state: Some(true),
        provides_directional_derivative: Some(dependencies.iter().any(|d| !d.is_empty())),
        ..Default::default()
    };
    writeln!(x, "  {}", fragment!(&co_simulation)).unwrap();

    x.push_str("  <UnitDefinitions>\n");
    for unit in units {
        x.push_str(&unit_element(unit));
    }
    x.push_str("  </UnitDefinitions>\n");

    // An empty <TypeDefinitions> is invalid (the schema asks for one SimpleType or more).
    if !enum_types.is_empty() {
        x.push_str("  <TypeDefinitions>\n");
        for ty in enum_types {
            writeln!(x, "    <SimpleType name=\"{}\">", esc(ty.name)).unwrap();
            x.push_str("      <Enumeration>\n");
            for item in ty.items {
                writeln!(
                    x,
                    "        <Item name=\"{}\" value=\"{}\" description=\"{}\"/>",
                    esc(item.name),
                    item.value,
                    esc(item.description)
                )
                .unwrap();
            }
            x.push_str("      </Enumeration>\n");
            x.push_str("    </SimpleType>\n");
        }
        x.push_str("  </TypeDefinitions>\n");
    }

    x.push_str("  <LogCategories>\n");
    for (name, description) in LOG_CATEGORIES {
        let description = if *name == "logEvents" { identity.log_events } else { description };
        let category = schema::Category { name: (*name).into(), description: Some(description.into()) };
        writeln!(x, "    {}", fragment!(&category)).unwrap();
    }
    x.push_str("  </LogCategories>\n");

    let experiment = schema::DefaultExperiment {
        start_time: Some(identity.default_experiment.start_time),
        stop_time: Some(identity.default_experiment.stop_time),
        tolerance: None,
        step_size: Some(identity.default_experiment.step_size),
    };
    writeln!(x, "  {}", fragment!(&experiment)).unwrap();

    x.push_str("  <ModelVariables>\n");
    for (i, v) in rows.iter().enumerate() {
        writeln!(x, "    <!-- {} -->", i + 1).unwrap();
        write!(
            x,
            "    <ScalarVariable name=\"{}\" valueReference=\"{}\" description=\"{}\" causality=\"{}\" variability=\"{}\"",
            esc(v.name),
            v.value_reference,
            esc(v.description),
            causality(v),
            variability(v)
        )
        .unwrap();
        if let Some(initial) = initial(v) {
            write!(x, " initial=\"{initial}\"").unwrap();
        }
        x.push_str(">\n");
        writeln!(x, "      {}", type_element(v)).unwrap();
        x.push_str("    </ScalarVariable>\n");
    }
    x.push_str("  </ModelVariables>\n");

    // Outputs: every output, with the inputs it depends on directly (its value changes when they
    // are set, before a step; `FmuModel::dependencies`); `dependencies=""` for an output that
    // changes only in fmi2DoStep (inputs set after a step act in the next one).
    // InitialUnknowns: the outputs again (initial="calculated"); in Initialization Mode they
    // are the static equilibrium under the inputs and parameters set so far, so they depend on
    // (nearly) all of those knowns, which is what an absent `dependencies` attribute says.
    x.push_str("  <ModelStructure>\n");
    x.push_str("    <Outputs>\n");
    for (i, v) in rows.iter().enumerate() {
        if v.causality == Causality::Output {
            let known = &dependencies[i];
            let indices: Vec<String> = known.iter().map(|(j, _)| (j + 1).to_string()).collect();
            write!(x, "      <Unknown index=\"{}\" dependencies=\"{}\"", i + 1, indices.join(" ")).unwrap();
            if !known.is_empty() {
                let kinds: Vec<&str> = known.iter().map(|(_, kind)| kind.name()).collect();
                write!(x, " dependenciesKind=\"{}\"", kinds.join(" ")).unwrap();
            }
            x.push_str("/>\n");
        }
    }
    x.push_str("    </Outputs>\n");
    x.push_str("    <InitialUnknowns>\n");
    for (i, v) in rows.iter().enumerate() {
        if v.causality == Causality::Output {
            let unknown = schema::Fmi2VariableDependency { index: (i + 1) as u32, ..Default::default() };
            writeln!(x, "      {}", fragment!(&unknown)).unwrap();
        }
    }
    x.push_str("    </InitialUnknowns>\n");
    x.push_str("  </ModelStructure>\n");
    x.push_str("</fmiModelDescription>\n");
    x
}

fn html_escape(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;")
}

/// `documentation/index.html`: every variable with unit, default and range, from the table.
pub fn documentation_html<A>(identity: &Identity, rows: &[Variable<A>], guid: &str) -> String {
    let mut h = String::new();
    h.push_str("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n");
    writeln!(h, "<title>{} FMU</title>", html_escape(identity.model_name)).unwrap();
    h.push_str("<style>body{font-family:sans-serif;max-width:70em;margin:2em auto}table{border-collapse:collapse}");
    h.push_str("td,th{border:1px solid #999;padding:.2em .5em;text-align:left;vertical-align:top}</style>\n");
    writeln!(h, "</head>\n<body>\n<h1>{}</h1>", html_escape(identity.model_name)).unwrap();
    writeln!(
        h,
        "<p>FMI 2.0 Co-Simulation FMU (modelIdentifier <code>{}</code>, version {}, GUID <code>{}</code>): \
         {} Parameters are fixed (set them before fmi2ExitInitializationMode); inputs are held \
         constant over each communication step.</p>",
        identity.model_identifier,
        env!("CARGO_PKG_VERSION"),
        html_escape(guid),
        identity.documentation
    )
    .unwrap();
    for (title, causality) in [("Parameters", Causality::Parameter), ("Inputs", Causality::Input), ("Outputs", Causality::Output)] {
        writeln!(h, "<h2>{title}</h2>").unwrap();
        h.push_str("<table>\n<tr><th>name</th><th>value reference</th><th>type</th><th>unit</th><th>default</th><th>range</th><th>description</th></tr>\n");
        for v in rows.iter().filter(|v| v.causality == causality) {
            let ty = match v.ty {
                VarType::Real => "Real".to_string(),
                VarType::Integer => "Integer".to_string(),
                VarType::Boolean => "Boolean".to_string(),
                VarType::Enumeration(e) => {
                    let items: Vec<String> = e.items.iter().map(|i| format!("{} = {}", i.value, i.name)).collect();
                    format!("Enumeration {} ({})", e.name, items.join(", "))
                }
            };
            let default = match (v.causality, v.start) {
                (Causality::Output, _) | (_, None) => "&ndash;".to_string(),
                (_, Some(Value::Boolean(b))) => b.to_string(),
                (_, Some(Value::Integer(i))) => i.to_string(),
                (_, Some(Value::Real(r))) => format_real(r),
            };
            let range = match (v.min, v.max) {
                (None, None) => "&ndash;".to_string(),
                (min, max) => format!(
                    "[{}, {}]",
                    min.map(format_real).unwrap_or_else(|| "&minus;&infin;".into()),
                    max.map(format_real).unwrap_or_else(|| "&infin;".into())
                ),
            };
            writeln!(
                h,
                "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
                html_escape(v.name),
                v.value_reference,
                html_escape(&ty),
                html_escape(v.unit.unwrap_or("")),
                default,
                range,
                html_escape(v.description)
            )
            .unwrap();
        }
        h.push_str("</table>\n");
    }
    h.push_str("</body>\n</html>\n");
    h
}

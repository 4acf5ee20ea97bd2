//! `--set NAME=VALUE`: a parameter or input by its FMI name, its value read as the variable's
//! type and written through the access functions of the command's variables table. A track
//! design file (`--track`, [`crate::track`]) is written through the same table, before them.

use wheelrail::fmi::adapter::FmuModel;
use wheelrail::fmi::table::{Access, Row, Value, VarType, Variable};

use crate::Failure;

/// The command that lists WheelRail.fmu's names, the table of every command but
/// `simulate --wheelsets`.
pub const LISTING: &str = "wheelrail variables";

/// One `--set NAME=VALUE`, split at its first `=` (clap refuses an argument without one).
#[derive(Debug, Clone, PartialEq)]
pub struct Assignment {
    pub name: String,
    pub value: String,
}

/// clap's value parser of `--set`: `NAME=VALUE`, both trimmed.
pub fn assignment(text: &str) -> Result<Assignment, String> {
    match text.split_once('=') {
        Some((name, value)) => Ok(Assignment { name: name.trim().to_string(), value: value.trim().to_string() }),
        None => Err(format!("'{text}' is not of the form NAME=VALUE")),
    }
}

/// The parameters and inputs a command runs with: `table`'s start values (`parameters`,
/// `inputs`), then the track design file, then every `--set` in command-line order. `table`
/// is any FMU's (WheelRail.fmu's, WheelRailN.fmu's, WheelsetTrack.fmu's): its model's
/// parameter and input structs are the ones written; `listing` is the command that lists its
/// names, for the refusal of an unknown one.
pub fn configure<M: FmuModel>(
    listing: &str,
    table: &[Row<M>],
    parameters: &mut M::Parameters,
    inputs: &mut M::Inputs,
    track: Option<&std::path::Path>,
    assignments: &[Assignment],
) -> Result<(), Failure> {
    if let Some(path) = track {
        crate::track::apply(path, table, parameters, inputs)?;
    }
    for assignment in assignments {
        set(listing, table, parameters, inputs, assignment)?;
    }
    Ok(())
}

/// Applies `NAME=VALUE` through the access functions of `table` (whose names `listing` lists).
pub fn set<M: FmuModel>(
    listing: &str,
    table: &[Row<M>],
    parameters: &mut M::Parameters,
    inputs: &mut M::Inputs,
    assignment: &Assignment,
) -> Result<(), Failure> {
    let name = assignment.name.as_str();
    let Some(variable) = find(table, name) else {
        return Err(Failure::Refused(format!("unknown variable '{name}' in --set (see `{listing}`)")));
    };
    let value = parse_value(variable, &assignment.value)?;
    write(variable, parameters, inputs, value).map_err(Failure::Refused)
}

/// The row of `table` named `name`.
fn find<'t, M: FmuModel>(table: &'t [Row<M>], name: &str) -> Option<&'t Row<M>> {
    table.iter().find(|v| v.name == name)
}

/// Writes `value` through the row's access functions (the table's type check included);
/// an output is refused.
fn write<M: FmuModel>(variable: &Row<M>, parameters: &mut M::Parameters, inputs: &mut M::Inputs, value: Value) -> Result<(), String> {
    match variable.access {
        Access::Output { .. } => Err(format!("'{}' is an output and cannot be set", variable.name)),
        _ => variable.write(parameters, inputs, value),
    }
}

/// Parses `text` as a value of the variable's type: a Real as a finite number, an Integer as
/// an integer, a Boolean as true/false/1/0, an Enumeration as its number or item name.
pub fn parse_value<A>(variable: &Variable<A>, text: &str) -> Result<Value, Failure> {
    let name = variable.name;
    let bad = |what: &str| Failure::Refused(format!("value '{text}' for {name} is not {what}"));
    match variable.ty {
        VarType::Real => {
            let x: f64 = text.parse().map_err(|_| bad("a number"))?;
            if !x.is_finite() {
                return Err(bad("a finite number"));
            }
            Ok(Value::Real(x))
        }
        VarType::Integer => text.parse::<i32>().map(Value::Integer).map_err(|_| bad("an integer")),
        VarType::Boolean => match text.to_ascii_lowercase().as_str() {
            "true" | "1" => Ok(Value::Boolean(true)),
            "false" | "0" => Ok(Value::Boolean(false)),
            _ => Err(bad("a Boolean (true, false, 1 or 0)")),
        },
        VarType::Enumeration(e) => {
            if let Some(item) = e.items.iter().find(|it| it.name.eq_ignore_ascii_case(text)) {
                return Ok(Value::Integer(item.value));
            }
            let items: Vec<String> = e.items.iter().map(|it| format!("{} ({})", it.value, it.name)).collect();
            text.parse::<i32>().map(Value::Integer).map_err(|_| bad(&format!("one of {}", items.join(", "))))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use wheelrail::fmi::docs::format_value;
    use wheelrail::fmus::wheelrail::{Causality, VARIABLES};
    use wheelrail::{Inputs, Parameters};

    #[test]
    fn every_parameter_and_input_can_be_set_from_its_start_value() {
        for v in VARIABLES.iter().filter(|v| v.causality != Causality::Output) {
            let start = v.start.expect("parameters and inputs have a start value");
            let text = match start {
                Value::Boolean(b) => b.to_string(),
                other => format_value(other),
            };
            let (mut p, mut i) = (Parameters::default(), Inputs::default());
            let assignment = assignment(&format!("{}={text}", v.name)).unwrap();
            set(LISTING, VARIABLES, &mut p, &mut i, &assignment).unwrap_or_else(|_| panic!("{}", v.name));
            assert_eq!(p, Parameters::default(), "{}", v.name);
            assert_eq!(i, Inputs::default(), "{}", v.name);
        }
    }

    #[test]
    fn an_assignment_splits_at_its_first_equals_sign() {
        assert_eq!(assignment(" speed = 20 ").unwrap(), Assignment { name: "speed".into(), value: "20".into() });
        assert_eq!(assignment("a=b=c").unwrap(), Assignment { name: "a".into(), value: "b=c".into() });
        assert!(assignment("speed").unwrap_err().contains("'speed'"));
    }
}

//! The variables-table design every FMU of this library uses: one row per variable (name,
//! value reference, type, causality, variability, unit, start, range, description and the
//! functions that read and write it). The layer generates `modelDescription.xml` and the
//! FMU's documentation from a model's table and answers fmi2Get/fmi2Set through it; the CLI
//! uses the single-wheel table for `--set NAME=VALUE` and its CSV header.
//!
//! ## Rows
//! A row is a [`Variable`]`<`[`Access`]`<M>>`: its metadata and the access functions on the
//! model `M`'s parameter, input and output structs. Every access function takes the row's
//! [`Variable::index`] as its second argument: the element of a per-wheel (or per-body) array
//! the row stands for, 0-based (0 for wheel 1, and for every row that is not per-wheel). So
//! one function written once serves `wheel[1].contactForce` … `wheel[8].contactForce`:
//!
//! ```text
//! get: |o, w| Value::Real(o.wheels[w].contact_force)
//! ```
//!
//! The same rows without their access functions, `Variable<()>` ([`Variable::info`]), are what
//! code that does not know the model's types sees (tests, `fmu-build`, the registry).
//!
//! ## Value references are written, never derived from order
//! Each row states its value reference. A per-wheel row is written once as a template (a
//! closure of the wheel index `w`) whose value reference is a formula written in that template,
//! e.g. `1000 * (w + 1) + 200` for `wheel[w+1].contactForce`; the layer never numbers rows
//! by their position. [`Variables::new`] refuses a table in which two rows share a name or a
//! value reference.
//!
//! ## Names
//! Rows of a fixed table are `&'static str` literals; generated rows (per wheel) get their
//! names and descriptions from [`indexed_name`] / [`leak`], which allocate them once: a model's
//! table is built once per process (see [`super::fmu::Fmu`]), so the text lives as long as
//! the library, as a literal would.

use super::adapter::FmuModel;

/// A variable's value, in the FMI 2.0 base types the models use.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
}

impl Value {
    /// The value as a real number (Integer and Boolean widened; true = 1).
    pub fn as_f64(self) -> f64 {
        match self {
            Value::Real(x) => x,
            Value::Integer(i) => i as f64,
            Value::Boolean(b) => f64::from(u8::from(b)),
        }
    }
}

/// One item of an enumeration type.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EnumItem {
    pub name: &'static str,
    pub value: i32,
    pub description: &'static str,
}

/// An enumeration type declared in `<TypeDefinitions>`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EnumType {
    pub name: &'static str,
    pub items: &'static [EnumItem],
}

/// Base type of a variable.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum VarType {
    Real,
    Integer,
    Boolean,
    Enumeration(&'static EnumType),
}

/// FMI causality.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    Input,
    Output,
}

/// FMI variability.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    Fixed,
    Discrete,
    Continuous,
}

/// A unit declared in `<UnitDefinitions>`, with its SI base-unit exponents.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Unit {
    pub name: &'static str,
    pub kg: i32,
    pub m: i32,
    pub s: i32,
    /// Non-integer metre exponent (only the Hertz constant's m^-1.5 needs it), added to `m`.
    pub m_half: bool,
}

/// How a row is read and written, on the model's structs. The second argument of every
/// function is the row's [`Variable::index`].
///
/// A parameter's `set` receives a value already brought to the row's type by
/// [`Variable::coerce`]: `Real` for a Real, `Integer` for an Integer, `Integer` holding one of
/// the declared items for an Enumeration, `Boolean` for a Boolean.
pub enum Access<M: FmuModel> {
    Parameter { get: fn(&M::Parameters, usize) -> Value, set: fn(&mut M::Parameters, usize, Value) },
    Input { get: fn(&M::Inputs, usize) -> f64, set: fn(&mut M::Inputs, usize, f64) },
    Output { get: fn(&M::Outputs, usize) -> Value },
}

impl<M: FmuModel> Clone for Access<M> {
    fn clone(&self) -> Self {
        *self
    }
}

impl<M: FmuModel> Copy for Access<M> {}

/// One row of a table: the metadata, and `access` (the model's [`Access`] functions, or `()`
/// for the metadata alone).
#[derive(Clone, Copy)]
pub struct Variable<A> {
    pub name: &'static str,
    pub value_reference: u32,
    /// The array element the row stands for, passed to its access functions: 0-based wheel
    /// (or body) index of a generated per-wheel row (a wheelset's left wheel 2i, its right one
    /// 2i + 1); a row that reads and writes through another table's row, its place in that table
    /// (`src/fmus/wheelset_track.rs`); 0 for every other row.
    pub index: usize,
    pub ty: VarType,
    pub causality: Causality,
    pub variability: Variability,
    /// SI unit as declared in `<UnitDefinitions>` (None for Integer, Boolean and Enumeration).
    pub unit: Option<&'static str>,
    pub start: Option<Value>,
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub description: &'static str,
    pub access: A,
}

/// A row of model `M`'s table.
pub type Row<M> = Variable<Access<M>>;

/// A row's metadata, without access functions.
pub type VariableInfo = Variable<()>;

impl<A> std::fmt::Debug for Variable<A> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Variable").field("name", &self.name).field("valueReference", &self.value_reference).finish()
    }
}

/// A value refused by a row's type (not an integer, not a Boolean, not an item of the
/// enumeration). Reads like the physics' parameter errors.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("parameter {name} = {value} is out of range: allowed {range}")]
pub struct ValueError {
    pub name: &'static str,
    pub value: f64,
    pub range: String,
}

impl<A> Variable<A> {
    /// The metadata alone.
    pub fn info(&self) -> VariableInfo {
        Variable {
            name: self.name,
            value_reference: self.value_reference,
            index: self.index,
            ty: self.ty,
            causality: self.causality,
            variability: self.variability,
            unit: self.unit,
            start: self.start,
            min: self.min,
            max: self.max,
            description: self.description,
            access: (),
        }
    }

    /// `value` brought to the row's type: a Real widened from any value; an Integer from an
    /// integer-valued number; a Boolean from false/true, 0/1; an Enumeration item checked
    /// against the declared items. (The range [min, max] is checked separately.)
    pub fn coerce(&self, value: Value) -> Result<Value, ValueError> {
        let name = self.name;
        let integer = |v: Value| match v {
            Value::Integer(i) => Ok(i),
            Value::Real(x) if x.fract() == 0.0 && x.abs() < 1e9 => Ok(x as i32),
            other => Err(ValueError { name, value: other.as_f64(), range: "an integer".into() }),
        };
        match self.ty {
            VarType::Real => Ok(Value::Real(value.as_f64())),
            VarType::Integer => integer(value).map(Value::Integer),
            VarType::Boolean => match value {
                Value::Boolean(b) => Ok(Value::Boolean(b)),
                Value::Integer(0) => Ok(Value::Boolean(false)),
                Value::Integer(1) => Ok(Value::Boolean(true)),
                Value::Real(x) if x == 0.0 || x == 1.0 => Ok(Value::Boolean(x == 1.0)),
                other => Err(ValueError { name, value: other.as_f64(), range: "0 or 1".into() }),
            },
            VarType::Enumeration(e) => {
                let i = integer(value)?;
                if e.items.iter().any(|item| item.value == i) {
                    Ok(Value::Integer(i))
                } else {
                    let allowed: Vec<String> = e.items.iter().map(|it| format!("{} ({})", it.value, it.name)).collect();
                    Err(ValueError { name, value: f64::from(i), range: allowed.join(", ") })
                }
            }
        }
    }
}

impl<M: FmuModel> Row<M> {
    /// Writes `value` to a parameter row (after [`Variable::coerce`]); an input row takes it
    /// as a real number. Refused for an output row and for a value the type refuses.
    pub fn write(&self, parameters: &mut M::Parameters, inputs: &mut M::Inputs, value: Value) -> Result<(), String> {
        match self.access {
            Access::Parameter { set, .. } => {
                set(parameters, self.index, self.coerce(value).map_err(|e| e.to_string())?);
                Ok(())
            }
            Access::Input { set, .. } => {
                set(inputs, self.index, value.as_f64());
                Ok(())
            }
            Access::Output { .. } => Err(format!("{} is an output and cannot be set", self.name)),
        }
    }
}

/// Largest value reference a table may use (the layer indexes rows by value reference).
pub const MAX_VALUE_REFERENCE: u32 = 1 << 20;

/// A model's whole table: its rows in `<ModelVariables>` order, the units and enumeration
/// types they use, and an index by value reference.
pub struct Variables<M: FmuModel> {
    rows: Vec<Row<M>>,
    units: &'static [Unit],
    enum_types: &'static [&'static EnumType],
    /// Row position + 1 for each value reference (0: none).
    slots: Vec<u32>,
}

impl<M: FmuModel> Variables<M> {
    /// The table of `rows`, in that order.
    ///
    /// # Panics
    /// When two rows share a name or a value reference, or a value reference exceeds
    /// [`MAX_VALUE_REFERENCE`]: the table is wrong, and no FMU must be built from it.
    pub fn new(rows: impl IntoIterator<Item = Row<M>>, units: &'static [Unit], enum_types: &'static [&'static EnumType]) -> Self {
        let rows: Vec<Row<M>> = rows.into_iter().collect();
        let len = rows.iter().map(|v| v.value_reference as usize + 1).max().unwrap_or(0);
        let mut slots = vec![0u32; len];
        let mut names = std::collections::HashSet::new();
        for (i, v) in rows.iter().enumerate() {
            assert!(v.value_reference <= MAX_VALUE_REFERENCE, "{}: value reference {} is too large", v.name, v.value_reference);
            assert!(names.insert(v.name), "two rows are named {}", v.name);
            let slot = &mut slots[v.value_reference as usize];
            assert!(*slot == 0, "{} and {} share value reference {}", rows[*slot as usize - 1].name, v.name, v.value_reference);
            *slot = i as u32 + 1;
        }
        Variables { rows, units, enum_types, slots }
    }

    /// Every row, in `<ModelVariables>` order.
    pub fn rows(&self) -> &[Row<M>] {
        &self.rows
    }

    /// The units the rows use (`<UnitDefinitions>`).
    pub fn units(&self) -> &'static [Unit] {
        self.units
    }

    /// The enumeration types the rows use (`<TypeDefinitions>`).
    pub fn enum_types(&self) -> &'static [&'static EnumType] {
        self.enum_types
    }

    /// The row with this value reference, in O(1).
    pub fn by_value_reference(&self, value_reference: u32) -> Option<&Row<M>> {
        match self.slots.get(value_reference as usize) {
            Some(&slot) if slot > 0 => Some(&self.rows[slot as usize - 1]),
            _ => None,
        }
    }

    /// The row with this name.
    pub fn by_name(&self, name: &str) -> Option<&Row<M>> {
        self.rows.iter().find(|v| v.name == name)
    }

    /// 1-based index of a variable in `<ModelVariables>` (its position in the table).
    pub fn position(&self, value_reference: u32) -> Option<usize> {
        match self.slots.get(value_reference as usize) {
            Some(&slot) if slot > 0 => Some(slot as usize),
            _ => None,
        }
    }

    /// The outputs, in table order.
    pub fn outputs(&self) -> impl Iterator<Item = &Row<M>> {
        self.rows.iter().filter(|v| v.causality == Causality::Output)
    }

    /// The rows' metadata.
    pub fn info(&self) -> Vec<VariableInfo> {
        self.rows.iter().map(Variable::info).collect()
    }

    /// Parameters at the table's start values (from `Default`, then every parameter row's start).
    pub fn start_parameters(&self) -> M::Parameters {
        let mut p = M::Parameters::default();
        for v in &self.rows {
            if let (Access::Parameter { set, .. }, Some(start)) = (v.access, v.start) {
                set(&mut p, v.index, v.coerce(start).expect("every start value of the table has the row's type"));
            }
        }
        p
    }

    /// Inputs at the table's start values.
    pub fn start_inputs(&self) -> M::Inputs {
        let mut i = M::Inputs::default();
        for v in &self.rows {
            if let (Access::Input { set, .. }, Some(start)) = (v.access, v.start) {
                set(&mut i, v.index, start.as_f64());
            }
        }
        i
    }
}

/// `text` kept for the life of the process (for the names and descriptions of generated
/// rows; each table is built once per process).
pub fn leak(text: String) -> &'static str {
    Box::leak(text.into_boxed_str())
}

/// The structured name `array[index + 1].member`, e.g. `indexed_name("wheel", 0,
/// "contactForce")` = `wheel[1].contactForce` (FMI 2.0 structured names count from 1 here, as
/// the wheels do; `index` is the 0-based index the access functions receive).
pub fn indexed_name(array: &str, index: usize, member: &str) -> &'static str {
    leak(format!("{array}[{}].{member}", index + 1))
}

/// Value reference of element `index`'s (0-based: the wheel's, the body's) row for the
/// per-element quantity `k` (< 1000): 1000·(index + 1) + k, so wheel[1]'s rows start at 1000.
pub const fn indexed_value_reference(index: usize, k: u32) -> u32 {
    1000 * (index as u32 + 1) + k
}

/// The row `v` with access functions `access`.
pub fn with_access<A, B>(v: Variable<A>, access: B) -> Variable<B> {
    Variable {
        name: v.name,
        value_reference: v.value_reference,
        index: v.index,
        ty: v.ty,
        causality: v.causality,
        variability: v.variability,
        unit: v.unit,
        start: v.start,
        min: v.min,
        max: v.max,
        description: v.description,
        access,
    }
}

/// The metadata of a Real row of element `index` (fixed for a parameter, continuous
/// otherwise; no start or range: the caller adds them).
pub fn real_row(
    name: &'static str,
    value_reference: u32,
    index: usize,
    causality: Causality,
    unit: &'static str,
    description: String,
) -> Variable<()> {
    Variable {
        name,
        value_reference,
        index,
        ty: VarType::Real,
        causality,
        variability: if causality == Causality::Parameter { Variability::Fixed } else { Variability::Continuous },
        unit: Some(unit),
        start: None,
        min: None,
        max: None,
        description: leak(description),
        access: (),
    }
}

//! One registered FMU ([`Fmu`]: a model adapter with what the layer derives from it once per
//! process) and the type-erased view the registry and the `extern "C"` functions use
//! ([`AnyFmu`]), with the choice of the FMU an fmi2Instantiate call means ([`select`]).
//!
//! One shared library serves every FMU of the registry (`crate::fmus::FMUS`): `fmu-build`
//! copies the same library into each FMU as `binaries/linux64/<modelIdentifier>.so`, and
//! fmi2Instantiate picks the FMU whose GUID the host passes (the GUID of the
//! `modelDescription.xml` it read).

use std::sync::OnceLock;

use super::adapter::{DependencyKind, FmuModel, Identity};
use super::instance::{DynInstance, Instance, LogFn};
use super::model_description;
use super::table::{Access, Causality, EnumType, Unit, Value, VarType, Variability, VariableInfo, Variables};

/// A model adapter registered as an FMU: the adapter, and its identity, table and GUID, each
/// computed once per process on first use.
pub struct Fmu<M: FmuModel> {
    model: M,
    identity: OnceLock<Identity>,
    variables: OnceLock<Variables<M>>,
    info: OnceLock<Vec<VariableInfo>>,
    dependencies: OnceLock<Dependencies>,
    guid: OnceLock<String>,
}

/// The layer's own parameter of an FMU whose model extrapolates its inputs through a step
/// ([`FmuModel::input_extrapolation`]): a Boolean, value reference
/// [`EXTRAPOLATE_INPUTS_VALUE_REFERENCE`], last in `<ModelVariables>` (so no other variable's
/// index moves), false by default (the inputs held over each step, FMI's default, bit for bit).
/// Held by the instance, not by the model's parameters; saved with the FMU state and part of
/// its parameter fingerprint ([`super::fmu_state`]).
pub const EXTRAPOLATE_INPUTS: &str = "coupling.extrapolateInputs";

/// The value reference of [`EXTRAPOLATE_INPUTS`]; no model's table may use it.
pub const EXTRAPOLATE_INPUTS_VALUE_REFERENCE: u32 = 90;

/// The row of [`EXTRAPOLATE_INPUTS`], with the model's description.
pub fn extrapolate_inputs_row(description: &'static str) -> VariableInfo {
    VariableInfo {
        name: EXTRAPOLATE_INPUTS,
        value_reference: EXTRAPOLATE_INPUTS_VALUE_REFERENCE,
        index: 0,
        ty: VarType::Boolean,
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        unit: None,
        start: Some(Value::Boolean(false)),
        min: None,
        max: None,
        description,
        access: (),
    }
}

/// Each row's direct dependencies (by row position, 0-based), resolved from the adapter's
/// names once: empty for every row but an output that declares some.
pub type Dependencies = Vec<Vec<(usize, DependencyKind)>>;

impl<M: FmuModel> Fmu<M> {
    /// `model` as an FMU (a `static` of the registry).
    pub const fn new(model: M) -> Self {
        Fmu {
            model,
            identity: OnceLock::new(),
            variables: OnceLock::new(),
            info: OnceLock::new(),
            dependencies: OnceLock::new(),
            guid: OnceLock::new(),
        }
    }

    /// The adapter.
    pub fn model(&self) -> &M {
        &self.model
    }

    /// The FMU's identity.
    pub fn identity(&self) -> &Identity {
        self.identity.get_or_init(|| self.model.identity())
    }

    /// The FMU's variables table.
    pub fn variables(&self) -> &Variables<M> {
        self.variables.get_or_init(|| self.model.variables())
    }

    /// Each row's direct dependencies on inputs (row positions), from
    /// [`FmuModel::dependencies`].
    ///
    /// # Panics
    /// When an output names a row that is not an input of the table: the table is wrong, and no
    /// FMU must be built from it.
    pub fn dependencies(&self) -> &Dependencies {
        self.dependencies.get_or_init(|| {
            let table = self.variables();
            table
                .rows()
                .iter()
                .map(|row| {
                    if row.causality != Causality::Output {
                        return Vec::new();
                    }
                    self.model
                        .dependencies(&row.info())
                        .into_iter()
                        .map(|d| {
                            let input = table.by_name(d.input).filter(|v| v.causality == Causality::Input);
                            let input = input.unwrap_or_else(|| panic!("{} depends on {}, which is not an input", row.name, d.input));
                            (table.position(input.value_reference).expect("a row of the table") - 1, d.kind)
                        })
                        .collect::<std::collections::BTreeMap<_, _>>()
                        .into_iter()
                        .collect()
                })
                .collect()
        })
    }

    /// The layer's own rows ([`EXTRAPOLATE_INPUTS`] where the model offers it), after the
    /// model's in `<ModelVariables>`.
    ///
    /// # Panics
    /// When the model's table uses the layer's name or value reference.
    pub fn layer_rows(&self) -> Vec<VariableInfo> {
        let Some(description) = self.model.input_extrapolation() else { return Vec::new() };
        let table = self.variables();
        assert!(
            table.by_name(EXTRAPOLATE_INPUTS).is_none() && table.by_value_reference(EXTRAPOLATE_INPUTS_VALUE_REFERENCE).is_none(),
            "the model's table uses the layer's {EXTRAPOLATE_INPUTS} (value reference {EXTRAPOLATE_INPUTS_VALUE_REFERENCE})"
        );
        vec![extrapolate_inputs_row(description)]
    }

    /// Whether `value_reference` is [`EXTRAPOLATE_INPUTS`]'s, and this FMU has it.
    pub fn is_extrapolate_inputs(&self, value_reference: u32) -> bool {
        value_reference == EXTRAPOLATE_INPUTS_VALUE_REFERENCE && self.model.input_extrapolation().is_some()
    }

    /// Every row's metadata, the model's then the layer's.
    fn all_info(&self) -> Vec<VariableInfo> {
        let mut rows = self.variables().info();
        rows.extend(self.layer_rows());
        rows
    }

    /// Whether some output declares a dependency (`providesDirectionalDerivative`).
    pub fn provides_directional_derivative(&self) -> bool {
        self.dependencies().iter().any(|d| !d.is_empty())
    }

    /// The GUID of this build's model description, `{xxxxxxxx-xxxx-xxxx-xxxx-xxxxxxxxxxxx}`:
    /// the FNV-1a-128 digest of the model description rendered with an empty GUID.
    pub fn guid(&self) -> &str {
        self.guid.get_or_init(|| model_description::guid_of(&self.render("")))
    }

    /// The complete `modelDescription.xml`.
    pub fn model_description_xml(&self) -> String {
        self.render(self.guid())
    }

    fn render(&self, guid: &str) -> String {
        let v = self.variables();
        model_description::render(self.identity(), &self.all_info(), self.dependencies(), v.units(), v.enum_types(), guid)
    }
}

/// A registered FMU, whatever its model: what `fmu-build`, the `extern "C"` functions and the
/// tests need without knowing the model's types.
pub trait AnyFmu: Sync {
    /// The FMU's identity (`modelIdentifier`, names, default experiment).
    fn identity(&self) -> &Identity;
    /// The GUID written into its `modelDescription.xml`.
    fn guid(&self) -> &str;
    /// Its `modelDescription.xml`.
    fn model_description_xml(&self) -> String;
    /// Its `documentation/index.html`.
    fn documentation_html(&self) -> String;
    /// Its variables, in `<ModelVariables>` order (metadata only).
    fn variables(&self) -> &[VariableInfo];
    /// Each variable's direct dependencies on inputs (positions in [`AnyFmu::variables`]):
    /// empty but for the outputs that declare some (`<ModelStructure>`,
    /// `fmi2GetDirectionalDerivative`).
    fn dependencies(&self) -> &Dependencies;
    /// The units its variables use.
    fn units(&self) -> &'static [Unit];
    /// The enumeration types its variables use.
    fn enum_types(&self) -> &'static [&'static EnumType];
    /// A new instance in state Instantiated (fmi2Instantiate after its checks).
    fn instantiate(&'static self, name: &str, logger: Option<LogFn>, logging_on: bool) -> Box<dyn DynInstance>;
    /// The model driven through its adapter alone, without the FMI layer's instance, as a host
    /// drives the FMU: parameters and inputs at their start values with `before` (by name)
    /// applied, the run built, then the inputs `after` set and `steps` steps of `step` [s]
    /// taken. Returns every output (table order) at the start and after each step. The
    /// reference the tests compare the C interface with.
    fn run_direct(&self, before: &[(&str, Value)], after: &[(&str, Value)], step: f64, steps: usize) -> Result<Vec<Vec<Value>>, String>;
}

impl<M: FmuModel> AnyFmu for Fmu<M> {
    fn identity(&self) -> &Identity {
        Fmu::identity(self)
    }

    fn guid(&self) -> &str {
        Fmu::guid(self)
    }

    fn model_description_xml(&self) -> String {
        Fmu::model_description_xml(self)
    }

    fn documentation_html(&self) -> String {
        model_description::documentation_html(self.identity(), &self.all_info(), self.guid())
    }

    fn variables(&self) -> &[VariableInfo] {
        self.info.get_or_init(|| self.all_info())
    }

    fn dependencies(&self) -> &Dependencies {
        Fmu::dependencies(self)
    }

    fn units(&self) -> &'static [Unit] {
        Fmu::variables(self).units()
    }

    fn enum_types(&self) -> &'static [&'static EnumType] {
        Fmu::variables(self).enum_types()
    }

    fn instantiate(&'static self, name: &str, logger: Option<LogFn>, logging_on: bool) -> Box<dyn DynInstance> {
        Box::new(Instance::new(self, name, logger, logging_on))
    }

    fn run_direct(&self, before: &[(&str, Value)], after: &[(&str, Value)], step: f64, steps: usize) -> Result<Vec<Vec<Value>>, String> {
        let table = Fmu::variables(self);
        let (mut parameters, mut inputs) = (table.start_parameters(), table.start_inputs());
        let layer = !self.layer_rows().is_empty();
        let extrapolate = layer && before.iter().any(|&(name, value)| name == EXTRAPOLATE_INPUTS && value.as_f64() != 0.0);
        if after.iter().any(|&(name, _)| layer && name == EXTRAPOLATE_INPUTS) {
            return Err("`after` sets a parameter: parameters are fixed once the run is built".into());
        }
        let apply = |settings: &[(&str, Value)], parameters: &mut M::Parameters, inputs: &mut M::Inputs| {
            for (name, value) in settings.iter().filter(|&&(name, _)| !(layer && name == EXTRAPOLATE_INPUTS)) {
                let row = table.by_name(name).ok_or_else(|| format!("no variable {name}"))?;
                row.write(parameters, inputs, *value)?;
            }
            Ok::<(), String>(())
        };
        apply(before, &mut parameters, &mut inputs)?;
        let model = self.model();
        model.validate_parameters(&parameters)?;
        model.validate_inputs(&inputs)?;
        let mut simulation = model.build(&parameters, &inputs)?;
        let mut fixed = parameters.clone();
        apply(after, &mut fixed, &mut inputs)?;
        if fixed != parameters {
            return Err("`after` sets a parameter: parameters are fixed once the run is built".into());
        }
        model.validate_inputs(&inputs)?;
        let outputs = |simulation: &M::Simulation| {
            let mut o = M::Outputs::default();
            model.outputs(simulation, &inputs, &mut o);
            table
                .outputs()
                .map(|v| match v.access {
                    Access::Output { get } => get(&o, v.index),
                    _ => unreachable!("outputs() yields outputs"),
                })
                .collect::<Vec<Value>>()
        };
        let mut rows = Vec::with_capacity(steps + 1);
        rows.push(outputs(&simulation));
        for _ in 0..steps {
            let stepped = if extrapolate {
                model.advance_extrapolated(&mut simulation, step, &inputs)
            } else {
                model.advance(&mut simulation, step, &inputs)
            };
            stepped.map_err(|e| format!("{e:?}"))?;
            rows.push(outputs(&simulation));
        }
        debug_assert!(table.rows().iter().filter(|v| v.causality == Causality::Output).count() == rows[0].len());
        Ok(rows)
    }
}

/// The FMU of `registry` whose GUID is `guid`, or the reason there is none (naming the GUIDs
/// this library serves).
pub fn select(registry: &[&'static dyn AnyFmu], guid: &str) -> Result<&'static dyn AnyFmu, String> {
    if let Some(fmu) = registry.iter().find(|fmu| fmu.guid() == guid) {
        return Ok(*fmu);
    }
    Err(match registry {
        // One FMU: today's message, word for word.
        [only] => format!("GUID {guid} does not match this FMU's GUID {}: the modelDescription.xml belongs to another build", only.guid()),
        _ => {
            let served: Vec<String> = registry.iter().map(|fmu| format!("{} {}", fmu.identity().model_identifier, fmu.guid())).collect();
            format!(
                "GUID {guid} does not match this FMU's GUID: this library serves {}; the modelDescription.xml belongs to another build",
                served.join(", ")
            )
        }
    })
}

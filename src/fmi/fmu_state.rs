//! The FMU state behind `fmi2FMUstate` and its serialized byte format.
//!
//! An [`FmuState`] is a copy of everything about an instance that a host may want back: the
//! machine state, the parameters, the stored inputs, the experiment's start time and the
//! model's saved run (when the instance is past initialization). It is generic over the model;
//! the format is the same for every FMU, and the GUID fingerprint keeps the FMUs (and their
//! builds) apart.
//!
//! ## Byte format (version 2), all integers little-endian
//! | offset | size | content |
//! |---|---|---|
//! | 0 | 8 | magic `WRFMUST\0` |
//! | 8 | 4 | format version (2: the payload carries the layer's own parameter) |
//! | 12 | 16 | FNV-1a-128 of this FMU's GUID (refuses a blob of another FMU or build) |
//! | 28 | 16 | FNV-1a-128 of the parameter set, the layer's own parameter included where the FMU has it (refuses a blob saved with other parameters) |
//! | 44 | 8 | payload length n |
//! | 52 | 4 | CRC-32 of bytes 0..52 followed by the payload |
//! | 56 | n | payload: `bincode` 2 (standard config) of [`FmuState`] through serde |
//!
//! Reading checks, in this order: length ≥ header, magic, version, exact total length, CRC,
//! GUID, parameter hash, payload decoding (with a size limit), and that the decoded
//! parameters hash to the header's value. Any failure is a typed [`StateBlobError`]; nothing
//! is changed by reading.

use serde::{Deserialize, Serialize};
use thiserror::Error;

use super::adapter::FmuModel;
use super::fmu::Fmu;
use super::machine::MachineState;
use super::model_description::fnv1a_128;
use super::table::{Access, Value, Variables};

/// Everything an `fmi2FMUstate` holds.
#[derive(Serialize, Deserialize)]
#[serde(bound = "")]
pub struct FmuState<M: FmuModel> {
    pub machine: MachineState,
    pub parameters: M::Parameters,
    pub inputs: M::Inputs,
    /// Start time of the experiment (fmi2SetupExperiment) [s].
    pub start_time: f64,
    /// The model's run, once fmi2ExitInitializationMode has built it.
    pub simulation: Option<M::State>,
    /// What logEvents watches, at the last communication point (for event logging).
    pub watched: M::Watched,
    /// The layer's own parameter [`super::fmu::EXTRAPOLATE_INPUTS`] (false where the FMU has none).
    pub extrapolate_inputs: bool,
}

impl<M: FmuModel> Clone for FmuState<M> {
    fn clone(&self) -> Self {
        FmuState {
            machine: self.machine,
            parameters: self.parameters.clone(),
            inputs: self.inputs.clone(),
            start_time: self.start_time,
            simulation: self.simulation.clone(),
            watched: self.watched,
            extrapolate_inputs: self.extrapolate_inputs,
        }
    }
}

impl<M: FmuModel> PartialEq for FmuState<M> {
    fn eq(&self, other: &Self) -> bool {
        self.machine == other.machine
            && self.parameters == other.parameters
            && self.inputs == other.inputs
            && self.start_time == other.start_time
            && self.simulation == other.simulation
            && self.watched == other.watched
    }
}

impl<M: FmuModel> std::fmt::Debug for FmuState<M> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("FmuState")
            .field("machine", &self.machine)
            .field("parameters", &self.parameters)
            .field("inputs", &self.inputs)
            .field("start_time", &self.start_time)
            .field("simulation", &self.simulation)
            .field("watched", &self.watched)
            .finish()
    }
}

pub const MAGIC: [u8; 8] = *b"WRFMUST\0";
pub const FORMAT_VERSION: u32 = 2;
pub const HEADER_LEN: usize = 56;
/// Largest payload accepted when reading [bytes] (a track of 2000 supports × 64 elements needs
/// about 6 MB; this leaves a wide margin and stops a crafted length from exhausting memory).
pub const MAX_PAYLOAD: usize = 1 << 28;

/// Why a serialized state was refused.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum StateBlobError {
    #[error("serialized state is truncated: {len} bytes, the header alone needs {HEADER_LEN}")]
    TooShort { len: usize },
    #[error("not a serialized WheelRail FMU state (bad magic bytes)")]
    BadMagic,
    #[error("serialized state has format version {found}; this FMU reads version {FORMAT_VERSION}")]
    Version { found: u32 },
    #[error("serialized state is {len} bytes but its header announces {expected} (truncated or padded)")]
    Length { len: usize, expected: u64 },
    #[error("serialized state is corrupted: CRC-32 {found:08x} does not match {expected:08x}")]
    Checksum { found: u32, expected: u32 },
    #[error("serialized state comes from another FMU or another build of it (GUID fingerprint differs)")]
    ForeignFmu,
    #[error("serialized state was saved with a different parameter set; set the same parameters first")]
    Parameters,
    #[error("serialized state payload cannot be decoded: {reason}")]
    Payload { reason: String },
    #[error("serialized state is inconsistent: {reason}")]
    Inconsistent { reason: String },
}

/// Fingerprint of a parameter set: every parameter of the table, by name, type and bits.
pub fn parameter_hash<M: FmuModel>(variables: &Variables<M>, parameters: &M::Parameters) -> u128 {
    fnv1a_128(&parameter_bytes(variables, parameters))
}

/// Fingerprint of an instance's parameters: [`parameter_hash`]'s, with the layer's own
/// parameter appended (by name, type and value) where `fmu` has it.
pub fn instance_parameter_hash<M: FmuModel>(fmu: &Fmu<M>, parameters: &M::Parameters, extrapolate_inputs: bool) -> u128 {
    let mut bytes = parameter_bytes(fmu.variables(), parameters);
    for row in fmu.layer_rows() {
        bytes.extend_from_slice(row.name.as_bytes());
        bytes.extend_from_slice(&[0, b'B', u8::from(extrapolate_inputs)]);
    }
    fnv1a_128(&bytes)
}

fn parameter_bytes<M: FmuModel>(variables: &Variables<M>, parameters: &M::Parameters) -> Vec<u8> {
    let mut bytes = Vec::with_capacity(variables.rows().len() * 32);
    for v in variables.rows() {
        if let Access::Parameter { get, .. } = v.access {
            bytes.extend_from_slice(v.name.as_bytes());
            bytes.push(0);
            match get(parameters, v.index) {
                Value::Real(x) => {
                    bytes.push(b'R');
                    bytes.extend_from_slice(&x.to_bits().to_le_bytes());
                }
                Value::Integer(i) => {
                    bytes.push(b'I');
                    bytes.extend_from_slice(&i.to_le_bytes());
                }
                Value::Boolean(b) => {
                    bytes.push(b'B');
                    bytes.push(u8::from(b));
                }
            }
        }
    }
    bytes
}

fn guid_hash<M: FmuModel>(fmu: &Fmu<M>) -> u128 {
    fnv1a_128(fmu.guid().as_bytes())
}

fn crc(header: &[u8], payload: &[u8]) -> u32 {
    let mut hasher = crc32fast::Hasher::new();
    hasher.update(header);
    hasher.update(payload);
    hasher.finalize()
}

fn config() -> impl bincode::config::Config {
    bincode::config::standard().with_limit::<MAX_PAYLOAD>()
}

/// Serializes a state of an instance of `fmu` to the version-2 byte format.
pub fn serialize<M: FmuModel>(fmu: &Fmu<M>, state: &FmuState<M>) -> Vec<u8> {
    let payload = bincode::serde::encode_to_vec(state, config()).expect("an FmuState always encodes");
    let mut out = Vec::with_capacity(HEADER_LEN + payload.len());
    out.extend_from_slice(&MAGIC);
    out.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
    out.extend_from_slice(&guid_hash(fmu).to_le_bytes());
    out.extend_from_slice(&instance_parameter_hash(fmu, &state.parameters, state.extrapolate_inputs).to_le_bytes());
    out.extend_from_slice(&(payload.len() as u64).to_le_bytes());
    let checksum = crc(&out[..52], &payload);
    out.extend_from_slice(&checksum.to_le_bytes());
    out.extend_from_slice(&payload);
    out
}

/// Reads a state written by [`serialize`], for an instance of `fmu` whose parameters are
/// `parameters` (and the layer's own `extrapolate_inputs`).
pub fn deserialize<M: FmuModel>(
    fmu: &Fmu<M>,
    bytes: &[u8],
    parameters: &M::Parameters,
    extrapolate_inputs: bool,
) -> Result<FmuState<M>, StateBlobError> {
    if bytes.len() < HEADER_LEN {
        return Err(StateBlobError::TooShort { len: bytes.len() });
    }
    if bytes[0..8] != MAGIC {
        return Err(StateBlobError::BadMagic);
    }
    let u32_at = |i: usize| u32::from_le_bytes(bytes[i..i + 4].try_into().unwrap());
    let u64_at = |i: usize| u64::from_le_bytes(bytes[i..i + 8].try_into().unwrap());
    let u128_at = |i: usize| u128::from_le_bytes(bytes[i..i + 16].try_into().unwrap());
    let version = u32_at(8);
    if version != FORMAT_VERSION {
        return Err(StateBlobError::Version { found: version });
    }
    let payload_len = u64_at(44);
    if (bytes.len() - HEADER_LEN) as u64 != payload_len {
        return Err(StateBlobError::Length { len: bytes.len(), expected: HEADER_LEN as u64 + payload_len });
    }
    let payload = &bytes[HEADER_LEN..];
    let found = u32_at(52);
    let expected = crc(&bytes[..52], payload);
    if found != expected {
        return Err(StateBlobError::Checksum { found, expected });
    }
    if u128_at(12) != guid_hash(fmu) {
        return Err(StateBlobError::ForeignFmu);
    }
    let parameters_hash = u128_at(28);
    if parameters_hash != instance_parameter_hash(fmu, parameters, extrapolate_inputs) {
        return Err(StateBlobError::Parameters);
    }
    if payload.len() > MAX_PAYLOAD {
        return Err(StateBlobError::Payload { reason: format!("{} bytes exceed the limit of {MAX_PAYLOAD}", payload.len()) });
    }
    let (state, used): (FmuState<M>, usize) =
        bincode::serde::decode_from_slice(payload, config()).map_err(|e| StateBlobError::Payload { reason: e.to_string() })?;
    if used != payload.len() {
        return Err(StateBlobError::Payload { reason: format!("{} trailing bytes", payload.len() - used) });
    }
    if instance_parameter_hash(fmu, &state.parameters, state.extrapolate_inputs) != parameters_hash {
        return Err(StateBlobError::Inconsistent { reason: "parameters do not match the header".into() });
    }
    if state.machine == MachineState::Fatal {
        return Err(StateBlobError::Inconsistent { reason: "a state saved in Fatal cannot be restored".into() });
    }
    let needs_simulation = !matches!(state.machine, MachineState::Instantiated | MachineState::InitializationMode);
    if state.simulation.is_none() && needs_simulation && state.machine != MachineState::Error {
        return Err(StateBlobError::Inconsistent { reason: format!("state {} without a simulation", state.machine) });
    }
    if !state.start_time.is_finite() || fmu.model().validate_inputs(&state.inputs).is_err() {
        return Err(StateBlobError::Inconsistent { reason: "non-finite start time or out-of-range inputs".into() });
    }
    Ok(state)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmus::wheelrail::{WheelRail, WHEELRAIL};
    use crate::{Inputs, Parameters};

    fn state() -> FmuState<WheelRail> {
        FmuState {
            machine: MachineState::Instantiated,
            parameters: Parameters::default(),
            inputs: Inputs::default(),
            start_time: 0.0,
            simulation: None,
            watched: false,
            extrapolate_inputs: false,
        }
    }

    #[test]
    fn round_trip() {
        let s = state();
        let bytes = serialize(&WHEELRAIL, &s);
        assert_eq!(&bytes[0..8], b"WRFMUST\0");
        assert_eq!(deserialize(&WHEELRAIL, &bytes, &s.parameters, false).unwrap(), s);
    }

    #[test]
    fn every_truncation_and_every_flipped_byte_is_refused() {
        let s = state();
        let bytes = serialize(&WHEELRAIL, &s);
        for n in 0..bytes.len() {
            assert!(deserialize(&WHEELRAIL, &bytes[..n], &s.parameters, false).is_err(), "truncated to {n}");
        }
        for i in 0..bytes.len() {
            let mut b = bytes.clone();
            b[i] ^= 0x5a;
            assert!(deserialize(&WHEELRAIL, &b, &s.parameters, false).is_err(), "byte {i} flipped");
        }
        let mut longer = bytes.clone();
        longer.push(0);
        assert!(matches!(deserialize(&WHEELRAIL, &longer, &s.parameters, false), Err(StateBlobError::Length { .. })));
    }

    #[test]
    fn other_parameters_are_refused() {
        let s = state();
        let bytes = serialize(&WHEELRAIL, &s);
        let mut other = Parameters::default();
        other.wheel.mass = 400.0;
        assert_eq!(deserialize(&WHEELRAIL, &bytes, &other, false), Err(StateBlobError::Parameters));
        let table = WHEELRAIL.variables();
        assert_ne!(parameter_hash(table, &other), parameter_hash(table, &Parameters::default()));
    }

    #[test]
    fn a_foreign_fmu_is_refused_even_with_a_valid_checksum() {
        let s = state();
        let mut bytes = serialize(&WHEELRAIL, &s);
        bytes[12] ^= 1;
        let payload = bytes[HEADER_LEN..].to_vec();
        let checksum = crc(&bytes[..52], &payload);
        bytes[52..56].copy_from_slice(&checksum.to_le_bytes());
        assert_eq!(deserialize(&WHEELRAIL, &bytes, &s.parameters, false), Err(StateBlobError::ForeignFmu));
    }
}

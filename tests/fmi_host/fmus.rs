//! The FMUs under test: every FMU of the library's registry (`wheelrail::fmus::FMUS`), each
//! with the test profile that makes it small and fast and names what the generic tests need to
//! know about it. Every parametrised test (the C interface, the fuzzer, the model description,
//! the threads, the long run, rust-fmi) loops over [`cases`]; adding an FMU to the registry adds
//! it to all of them, and [`cases`] fails until the FMU has a profile here.
//!
//! Shared by the test binaries through `tests/fmi_host/mod.rs` and by the fuzz harness (and its
//! libFuzzer target) through a `#[path]` module.
//!
//! A track FMU's profile also names the track designs (tracks/NAME.toml, SPEC §8.1) that the
//! threads, long-run and fuzz tests run it with ([`Designs`], [`design_cases`]): a case with a
//! design is the same FMU whose host sets the design's values as start values right after
//! instantiation (and after a reset), before the test's own settings (the profile's mesh).

#![allow(dead_code)]

use std::ffi::CString;
use std::sync::Mutex;

use wheelrail::fmi::table::{Causality, Value, VarType, VariableInfo};
use wheelrail::fmi::AnyFmu;
use wheelrail::fmus::design::Design;

/// What the tests need to know about one FMU.
pub struct Profile {
    /// The FMU's `modelIdentifier`.
    pub model_identifier: &'static str,
    /// Integer parameters of a small, fast instance (the C-interface tests).
    pub small: &'static [(&'static str, i32)],
    /// Integer parameters of the smallest instance that still runs every part of the model
    /// (the fuzzer: instantiation in microseconds).
    pub tiny: &'static [(&'static str, i32)],
    /// Real parameters of a cheaper integrator that the fuzzer gives most instances (empty:
    /// none), and which fuzzed values of these parameters keep.
    pub cheap: &'static [(&'static str, f64)],
    /// Share of fuzzed instances with the `cheap` profile [%].
    pub cheap_percent: u8,
    /// The Real parameter holding the internal time step [s] (the fuzzer's step sizes are
    /// multiples and fractions of it).
    pub time_step: &'static str,
    /// Integer parameters of a medium instance (the threads test: 200 instances).
    pub medium: &'static [(&'static str, i32)],
    /// Integer parameters of the long run (10⁷ steps).
    pub long_run: &'static [(&'static str, i32)],
    /// Inputs other than their start values (a run that differs from the default one).
    pub other_inputs: &'static [(&'static str, f64)],
    /// A Real parameter value that changes the run (a state saved without it is foreign).
    pub other_parameter: (&'static str, f64),
    /// A Real parameter value inside the table's range that the model refuses at
    /// fmi2ExitInitializationMode.
    pub refused_at_initialization: (&'static str, f64),
    /// An Integer parameter value inside the table's range that the model refuses at
    /// fmi2ExitInitializationMode.
    pub integer_refused_at_initialization: (&'static str, i32),
    /// Real settings of instance `k` of the threads test: every instance a run of its own.
    pub variant: fn(usize) -> Vec<(&'static str, f64)>,
    /// Fuzzed nominal values of some Real variables, by name or, written `.name`, by the end
    /// of the name (every wheel's): values the model must accept and run with.
    pub nominal_reals: &'static [(&'static str, &'static [f64])],
    /// Fuzzed nominal values of some Integer parameters (by name or `.name`), and the nominal
    /// items of some Enumeration parameters: an Enumeration listed here is still fuzzed with
    /// every item, but only the listed ones count as nominal (the others the model may refuse
    /// at fmi2ExitInitializationMode); one not listed is nominal at every item.
    pub nominal_integers: &'static [(&'static str, &'static [i32])],
    /// Nominal values of every other Integer parameter.
    pub other_integers: &'static [i32],
    /// A force output, the load input it carries on average, and the speed input and
    /// distance output (the long run's periodicity and distance checks); None: not checked.
    pub long_run_signals: Option<LongRunSignals>,
    /// Whether instantiation builds a track (whose eigensolver's dense workspace, far larger
    /// than what an instance keeps, the threads test checks is freed).
    pub builds_track: bool,
    /// The track designs each test also runs the FMU with.
    pub designs: Designs,
}

/// Track designs (names of [`DESIGN_FILES`]) by test.
pub struct Designs {
    pub threads: &'static [&'static str],
    pub long_run: &'static [&'static str],
    pub fuzz: &'static [&'static str],
}

impl Designs {
    const NONE: Designs = Designs { threads: &[], long_run: &[], fuzz: &[] };
}

/// The track design files the tests use, by name, their text compiled in (`include_str!` finds
/// them from this file, whichever crate includes it: the tests or the fuzz target).
pub static DESIGN_FILES: &[(&str, &str)] = &[
    ("monoblock", include_str!("../../tracks/monoblock.toml")),
    ("slab", include_str!("../../tracks/slab.toml")),
    ("floating-slab", include_str!("../../tracks/floating-slab.toml")),
];

/// A design read through the library (`Design::parse`, as `Design::read` reads a file).
pub struct TrackDesign {
    pub name: &'static str,
    pub values: Vec<(String, f64)>,
}

/// The design `name` of [`DESIGN_FILES`], read once per process.
///
/// # Panics
/// When there is no such design or the library refuses it.
pub fn design(name: &str) -> &'static TrackDesign {
    static READ: Mutex<Vec<&'static TrackDesign>> = Mutex::new(Vec::new());
    let mut read = READ.lock().unwrap();
    if let Some(d) = read.iter().find(|d| d.name == name) {
        return d;
    }
    let &(name, text) = DESIGN_FILES.iter().find(|(n, _)| *n == name).unwrap_or_else(|| panic!("no design {name} in DESIGN_FILES"));
    let file = format!("tracks/{name}.toml");
    let parsed = Design::parse(text, &file, name).unwrap_or_else(|e| panic!("{e}"));
    let design: &'static TrackDesign = Box::leak(Box::new(TrackDesign { name, values: parsed.values }));
    read.push(design);
    design
}

/// See [`Profile::long_run_signals`].
pub struct LongRunSignals {
    pub force: &'static str,
    pub load: &'static str,
    pub speed: &'static str,
    pub distance: &'static str,
}

/// Every profile, one per FMU of the registry.
pub static PROFILES: &[Profile] = &[WHEELRAIL, WHEELRAIL4, VEHICLE, COACH, WHEELSET_TRACK];

/// `WheelRail.fmu`: tracks of few supports and elements, the sparse Newmark integrator for the
/// fuzzer (γ = 0.6, β = (γ + ½)²/4: a valid unconditionally stable pair whose integrator builds
/// in ~20 µs, against ~0.5 ms for the modal one's eigendecomposition even on the small track).
const WHEELRAIL: Profile = Profile {
    model_identifier: "WheelRail",
    small: &[("track.supportCount", 6), ("track.elementsPerBay", 2)],
    // One absorbing bay at each end (the default 12 would make the track 7 times larger; one
    // keeps the absorbing layer's code in every run).
    tiny: &[("track.supportCount", 4), ("track.elementsPerBay", 2), ("track.absorbingBays", 1)],
    cheap: &[("solver.newmarkGamma", 0.6), ("solver.newmarkBeta", 0.3025)],
    cheap_percent: 85,
    time_step: "solver.timeStep",
    // The paper case's 16 supports, 2 elements per bay and 2 absorbing bays at each end (102
    // DOFs; instantiation ~30 ms against ~0.7 s for the default 362 DOFs).
    medium: &[("track.supportCount", 16), ("track.elementsPerBay", 2), ("track.absorbingBays", 2)],
    long_run: &[("track.supportCount", 8), ("track.elementsPerBay", 2), ("track.absorbingBays", 2)],
    other_inputs: &[("speed", 20.0), ("staticLoad", 55_000.0)],
    other_parameter: ("flat.depth", 0.3e-3),
    refused_at_initialization: ("pad.stiffness", 0.0),
    integer_refused_at_initialization: ("track.elementsPerBay", 3),
    // Speed 10 + 0.2·k m/s (the 25 mm flat is then crossed in 5 steps or more), flat 0.05–0.40
    // mm deep, starting 2 cm to 0.1 m ahead of the wheel (so every run meets its flat in 20 ms).
    variant: |k| {
        vec![
            ("speed", 10.0 + 0.2 * k as f64),
            ("flat.depth", 0.05e-3 * (1 + k % 8) as f64),
            ("flat.startDistance", 0.02 + 0.0004 * k as f64),
        ]
    },
    nominal_reals: &[
        ("speed", &[0.0, 18.0, 30.0, 150.0, 5.5]),
        ("staticLoad", &[0.0, 61_128.6, 1e5, 1e7, 30_000.0]),
        ("solver.timeStep", &[1e-4, 5e-5, 2e-4]),
    ],
    nominal_integers: &[("track.supportCount", &[4, 5, 6]), ("track.absorbingBays", &[0, 1, 2])],
    other_integers: &[2, 4],
    long_run_signals: Some(LongRunSignals { force: "contactForce", load: "staticLoad", speed: "speed", distance: "distance" }),
    builds_track: true,
    // The modal integrator decomposes the whole track: the slab's second beam on the default
    // mesh (the threads test's one instance there) takes ~3 s, the floating slab's 10–15 s.
    designs: Designs { threads: &["slab"], long_run: &["monoblock", "floating-slab"], fuzz: &["monoblock", "slab", "floating-slab"] },
};

/// `Vehicle.fmu`: six bodies, no Integer parameter and no mesh (every instance is small and
/// starts in microseconds); its start inputs hold it at rest, so the other inputs push it.
const VEHICLE: Profile = Profile {
    model_identifier: "Vehicle",
    small: &[],
    tiny: &[],
    // Not cheaper (the bodies cost nothing either way), but the fuzzer keeps a valid Newmark pair
    // through this: half the instances γ = 0.6, β = 0.3025, the others the start 1/2, 1/4.
    cheap: &[("solver.newmarkGamma", 0.6), ("solver.newmarkBeta", 0.3025)],
    cheap_percent: 50,
    time_step: "solver.timeStep",
    medium: &[],
    long_run: &[],
    other_inputs: &[("wheel[1].suspensionForce", 55_000.0), ("wheel[3].suspensionForce", 65_000.0)],
    other_parameter: ("vehicle.carBodyMass", 25_000.0),
    // In the table's range (> 0), refused by the model: the bogies would overlap.
    refused_at_initialization: ("vehicle.wheelbase", 30.0),
    // The table has no Integer parameter (no test reads this for an FMU without one).
    integer_refused_at_initialization: ("none", 0),
    // Wheel 1 pushed 0.1 … 20 kN off its static load, a car body 20.0 … 22.0 t heavy.
    variant: |k| vec![("wheel[1].suspensionForce", 61_000.0 - 100.0 * (1 + k) as f64), ("vehicle.carBodyMass", 20_000.0 + 10.0 * k as f64)],
    nominal_reals: &[(".suspensionForce", &[61_128.562_5, 0.0, 1e5, -1e4, 6e4]), ("solver.timeStep", &[1e-4, 5e-5, 2e-4, 1e-3])],
    nominal_integers: &[],
    other_integers: &[1],
    long_run_signals: None,
    builds_track: false,
    designs: Designs::NONE,
};

/// `Coach.fmu`: nine bodies, eight bogie points, no Integer parameter and no mesh (as Vehicle's:
/// every instance small and started in microseconds); its start inputs hold it at rest, so the
/// other inputs push it, on one side.
const COACH: Profile = Profile {
    model_identifier: "Coach",
    small: &[],
    tiny: &[],
    cheap: &[("solver.newmarkGamma", 0.6), ("solver.newmarkBeta", 0.3025)],
    cheap_percent: 50,
    time_step: "solver.timeStep",
    medium: &[],
    long_run: &[],
    other_inputs: &[("wheelset[1].left.suspensionForce", 55_000.0), ("wheelset[3].right.suspensionForce", 65_000.0)],
    other_parameter: ("vehicle.carBodyMass", 40_000.0),
    // In the table's range (> 0), refused by the model: the bogies would overlap.
    refused_at_initialization: ("vehicle.wheelbase", 30.0),
    integer_refused_at_initialization: ("none", 0),
    // Wheelset 1's left wheel pushed 0.1 … 20 kN off its static load, a car body 40.0 … 42.0 t heavy.
    variant: |k| {
        vec![("wheelset[1].left.suspensionForce", 61_000.0 - 100.0 * (1 + k) as f64), ("vehicle.carBodyMass", 40_000.0 + 10.0 * k as f64)]
    },
    nominal_reals: &[(".suspensionForce", &[61_128.562_5, 0.0, 1e5, -1e4, 6e4]), ("solver.timeStep", &[1e-4, 5e-5, 2e-4, 1e-3])],
    nominal_integers: &[],
    other_integers: &[1],
    long_run_signals: None,
    builds_track: false,
    designs: Designs::NONE,
};

/// `WheelRail4.fmu`: the four wheels need a track proper of 41 supports or more for their
/// 21.5 m (42 here, 2 elements per bay, 1 or 2 absorbing bays), the same cheap sparse integrator
/// for the fuzzer.
const WHEELRAIL4: Profile = Profile {
    model_identifier: "WheelRail4",
    small: &[("track.supportCount", 42), ("track.elementsPerBay", 2), ("track.absorbingBays", 2)],
    tiny: &[("track.supportCount", 42), ("track.elementsPerBay", 2), ("track.absorbingBays", 1)],
    cheap: &[("solver.newmarkGamma", 0.6), ("solver.newmarkBeta", 0.3025)],
    // Every instance on the sparse integrator: the truncated one's set-up (≈ 50 ms on this
    // track, an eigenproblem) made the C-API fuzz of 10⁵ sequences run for tens of minutes, and
    // the C API's behaviour does not depend on the integrator. The truncated integrator behind
    // this FMU is driven through the C API by the long-run, ABI, threads and Python tests.
    cheap_percent: 100,
    time_step: "solver.timeStep",
    medium: &[("track.supportCount", 42), ("track.elementsPerBay", 2), ("track.absorbingBays", 2)],
    long_run: &[("track.supportCount", 42), ("track.elementsPerBay", 2), ("track.absorbingBays", 2)],
    other_inputs: &[("speed", 20.0), ("wheel[1].staticLoad", 55_000.0), ("wheel[3].staticLoad", 65_000.0)],
    other_parameter: ("wheel[1].flat.depth", 0.3e-3),
    refused_at_initialization: ("wheel[2].offset", 0.0),
    integer_refused_at_initialization: ("track.supportCount", 20),
    // Speed 10 + 0.2·k m/s, wheel 1's flat 0.05–0.40 mm deep, starting 2 cm to 0.1 m ahead.
    variant: |k| {
        vec![
            ("speed", 10.0 + 0.2 * k as f64),
            ("wheel[1].flat.depth", 0.05e-3 * (1 + k % 8) as f64),
            ("flat.startDistance", 0.02 + 0.0004 * k as f64),
        ]
    },
    nominal_reals: &[
        ("speed", &[0.0, 18.0, 30.0, 150.0, 5.5]),
        (".staticLoad", &[0.0, 61_128.6, 1e5, 1e7, 30_000.0]),
        ("solver.timeStep", &[1e-4, 5e-5, 2e-4]),
        // The coach's geometry at its defaults: the offsets must keep their order and fit the
        // 42-support track, and with vehicle.model = 2 they must be the car's 0, b, L, L + b
        // (other values are refused, which the fuzzer then expects).
        ("wheel[2].offset", &[2.5]),
        ("wheel[3].offset", &[19.0]),
        ("wheel[4].offset", &[21.5]),
        ("vehicle.bogieSpacing", &[19.0]),
        ("vehicle.wheelbase", &[2.5]),
        // (a shorter bay would shorten the track proper below the coach's 21.5 m)
        ("track.supportSpacing", &[0.6, 0.65, 0.75]),
    ],
    // The continuous track (track.model = 2) carries one wheel: refused for four.
    nominal_integers: &[("track.supportCount", &[42, 44, 50]), ("track.absorbingBays", &[0, 1, 2]), ("track.model", &[1])],
    other_integers: &[2, 4],
    long_run_signals: Some(LongRunSignals {
        force: "wheel[1].contactForce",
        load: "wheel[1].staticLoad",
        speed: "speed",
        distance: "distance",
    }),
    builds_track: true,
    designs: Designs { threads: &["floating-slab"], long_run: &["slab"], fuzz: &["monoblock", "slab", "floating-slab"] },
};

/// One FMU under test: the registered FMU, its profile, and the track design whose values its
/// host sets as start values (None: every parameter at the table's start).
#[derive(Clone, Copy)]
pub struct Case {
    pub fmu: &'static dyn AnyFmu,
    pub profile: &'static Profile,
    pub design: Option<&'static TrackDesign>,
}

impl std::fmt::Debug for Case {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self.design {
            None => f.write_str(self.id()),
            Some(d) => write!(f, "{} with tracks/{}.toml", self.id(), d.name),
        }
    }
}

/// Every FMU of the registry, with its profile.
///
/// # Panics
/// When an FMU has no profile, or a profile no FMU.
pub fn cases() -> Vec<Case> {
    for profile in PROFILES {
        assert!(
            wheelrail::fmus::FMUS.iter().any(|f| f.identity().model_identifier == profile.model_identifier),
            "tests/fmi_host/fmus.rs has a profile for {}, which src/fmus/mod.rs does not register",
            profile.model_identifier
        );
    }
    wheelrail::fmus::FMUS
        .iter()
        .map(|&fmu| {
            let id = fmu.identity().model_identifier;
            let profile = PROFILES
                .iter()
                .find(|p| p.model_identifier == id)
                .unwrap_or_else(|| panic!("{id} has no test profile: add one to tests/fmi_host/fmus.rs"));
            Case { fmu, profile, design: None }
        })
        .collect()
}

/// Every FMU of the registry with each design its profile names for a test (`which`, e.g.
/// `|d| d.threads`).
pub fn design_cases(which: fn(&Designs) -> &'static [&'static str]) -> Vec<Case> {
    cases().into_iter().flat_map(|case| which(&case.profile.designs).iter().map(move |name| case.with_design(name))).collect()
}

/// The case of the FMU with this `modelIdentifier`.
pub fn case(model_identifier: &str) -> Case {
    cases().into_iter().find(|c| c.id() == model_identifier).unwrap_or_else(|| panic!("no FMU {model_identifier}"))
}

impl Case {
    /// The FMU's `modelIdentifier`.
    pub fn id(&self) -> &'static str {
        self.fmu.identity().model_identifier
    }

    /// The same FMU with the design `name` of [`DESIGN_FILES`].
    pub fn with_design(self, name: &str) -> Case {
        Case { design: Some(design(name)), ..self }
    }

    /// The design's start values as the table types them (`track.support` an Enumeration and
    /// `track.absorbingBays` an Integer: `Value::Integer`); empty without a design.
    pub fn design_values(&self) -> Vec<(&'static str, Value)> {
        let Some(design) = self.design else { return Vec::new() };
        design
            .values
            .iter()
            .map(|(name, x)| {
                let v = self.variable(name);
                let value = if v.ty == VarType::Real { Value::Real(*x) } else { Value::Integer(*x as i32) };
                (v.name, value)
            })
            .collect()
    }

    /// The GUID, as a host reads it from modelDescription.xml.
    pub fn guid(&self) -> CString {
        CString::new(self.fmu.guid()).unwrap()
    }

    pub fn variables(&self) -> &'static [VariableInfo] {
        self.fmu.variables()
    }

    /// The variable called `name`.
    pub fn variable(&self, name: &str) -> &'static VariableInfo {
        self.variables().iter().find(|v| v.name == name).unwrap_or_else(|| panic!("{}: no variable {name}", self.id()))
    }

    pub fn vr(&self, name: &str) -> u32 {
        self.variable(name).value_reference
    }

    pub fn of(&self, causality: Causality) -> impl Iterator<Item = &'static VariableInfo> {
        self.variables().iter().filter(move |v| v.causality == causality)
    }

    /// Value references of every Real output, in table order.
    pub fn real_outputs(&self) -> Vec<u32> {
        self.of(Causality::Output).filter(|v| v.ty == VarType::Real).map(|v| v.value_reference).collect()
    }

    /// Value references of every Boolean output, in table order.
    pub fn boolean_outputs(&self) -> Vec<u32> {
        self.of(Causality::Output).filter(|v| v.ty == VarType::Boolean).map(|v| v.value_reference).collect()
    }

    /// The first Real input of the table.
    pub fn first_input(&self) -> &'static VariableInfo {
        self.of(Causality::Input).find(|v| v.ty == VarType::Real).unwrap_or_else(|| panic!("{}: no Real input", self.id()))
    }

    /// The first Real output of the table.
    pub fn first_output(&self) -> &'static VariableInfo {
        self.of(Causality::Output).find(|v| v.ty == VarType::Real).unwrap_or_else(|| panic!("{}: no Real output", self.id()))
    }

    /// An Integer parameter of the table.
    pub fn integer_parameter(&self) -> Option<&'static VariableInfo> {
        self.of(Causality::Parameter).find(|v| v.ty == VarType::Integer)
    }

    /// A Boolean parameter of the table.
    pub fn boolean_parameter(&self) -> Option<&'static VariableInfo> {
        self.of(Causality::Parameter).find(|v| v.ty == VarType::Boolean)
    }
}

/// `WheelsetTrack.fmu`: four wheelsets on two rails need the four-wheel track proper (42
/// supports, 2 elements per bay), the cheap sparse integrator for the fuzzer (two half tracks,
/// both sparse).
const WHEELSET_TRACK: Profile = Profile {
    model_identifier: "WheelsetTrack",
    small: &[("track.supportCount", 42), ("track.elementsPerBay", 2), ("track.absorbingBays", 2)],
    tiny: &[("track.supportCount", 42), ("track.elementsPerBay", 2), ("track.absorbingBays", 1)],
    cheap: &[("solver.newmarkGamma", 0.6), ("solver.newmarkBeta", 0.3025)],
    cheap_percent: 100,
    time_step: "solver.timeStep",
    medium: &[("track.supportCount", 42), ("track.elementsPerBay", 2), ("track.absorbingBays", 2)],
    long_run: &[("track.supportCount", 42), ("track.elementsPerBay", 2), ("track.absorbingBays", 2)],
    other_inputs: &[("speed", 20.0), ("wheelset[1].right.staticLoad", 55_000.0), ("wheelset[2].left.staticLoad", 65_000.0)],
    other_parameter: ("wheelset[1].left.flat.depth", 0.3e-3),
    refused_at_initialization: ("wheelset[2].offset", 0.0),
    integer_refused_at_initialization: ("track.supportCount", 20),
    // Speed 10 + 0.2·k m/s, wheelset 1's left flat 0.05–0.40 mm deep, starting 2 cm to 0.1 m ahead.
    variant: |k| {
        vec![
            ("speed", 10.0 + 0.2 * k as f64),
            ("wheelset[1].left.flat.depth", 0.05e-3 * (1 + k % 8) as f64),
            ("flat.startDistance", 0.02 + 0.0004 * k as f64),
        ]
    },
    nominal_reals: &[
        ("speed", &[0.0, 18.0, 30.0, 150.0, 5.5]),
        (".staticLoad", &[0.0, 61_128.6, 1e5, 1e7, 30_000.0]),
        ("solver.timeStep", &[1e-4, 5e-5, 2e-4]),
        // The coach's wheelsets: the offsets keep their order and fit the 42-support track, and
        // with vehicle.model = 2 (the built-in coach) they must be its 0, b, L, L + b.
        ("wheelset[2].offset", &[2.5]),
        ("wheelset[3].offset", &[19.0]),
        ("wheelset[4].offset", &[21.5]),
        ("vehicle.bogieSpacing", &[19.0]),
        ("vehicle.wheelbase", &[2.5]),
        ("track.supportSpacing", &[0.6, 0.65, 0.75]),
    ],
    // Two rails stand on the FE track: the continuous one is refused.
    nominal_integers: &[("track.supportCount", &[42, 44, 50]), ("track.absorbingBays", &[0, 1, 2]), ("track.model", &[1])],
    other_integers: &[2, 4],
    long_run_signals: Some(LongRunSignals {
        force: "wheelset[1].left.contactForce",
        load: "wheelset[1].left.staticLoad",
        speed: "speed",
        distance: "distance",
    }),
    builds_track: true,
    designs: Designs { threads: &["monoblock"], long_run: &["slab"], fuzz: &["monoblock", "slab", "floating-slab"] },
};

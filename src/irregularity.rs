//! Random vertical track irregularity r(x) from the standard spectra (SPEC §7.2).
//!
//! r(x) [m] is the vertical irregularity of the rail at the distance x [m] along it, positive
//! downward (a dip: material missing, less compression), like the `railIrregularity` input.
//! It is a realisation of a one-sided spectral density S(Ω) [m²/(rad/m)], Ω = 2π/λ [rad/m]:
//! the German low- and high-interference spectra or the US FRA classes 1–6 ([`psd`]),
//! restricted to the band of wavelengths [λ_min, λ_max] [m], so that its variance is ∫ S dΩ over
//! [2π/λ_max, 2π/λ_min] [m²].
//!
//! # Method
//!
//! [`TrackIrregularity::new`] builds, once per parameter set, the sum of cosines of SPEC §7.2
//!
//! ```text
//!     r(x) = Σ_k a_k cos(Ω_k x + φ_k),   Ω_k = k ΔΩ,   ΔΩ = 2π / L_p,
//! ```
//!
//! over every whole k with 2π/λ_max ≤ Ω_k ≤ 2π/λ_min. Because every Ω_k is a whole multiple
//! of 2π/L_p, r is exactly periodic with the period L_p [m]: it is valid for every real x,
//! negative x and x beyond L_p included, and it repeats without a jump in value or slope.
//!
//! * **Amplitudes.** a_k = scale · √(2 ∫_{cell k} S dΩ), where cell k is the wavenumber
//!   interval [Ω_k − ΔΩ/2, Ω_k + ΔΩ/2] clipped to the band (the first cell starts at 2π/λ_max,
//!   the last ends at 2π/λ_min), integrated by 5-point Gauss–Legendre. Inside the band this is
//!   SPEC's √(2 S(Ω_k) ΔΩ) to the midpoint rule's O(ΔΩ²): the two differ in a_k² by
//!   (ΔΩ²/24) S''/S, a relative 2 × 10⁻⁴ at the lowest wavenumber of the default band
//!   (ΔΩ/Ω = 1/34), at most 10⁻³ for any band, falling as (ΔΩ/Ω)² above it; at the band edges it gives the partial cells their
//!   share, so the variance Σ a_k²/2 of the realisation is ∫ S dΩ over the band (× scale²)
//!   to round-off, with no edge error of order ΔΩ.
//! * **Phases.** φ_k = 2π u_k, one u_k ∈ [0, 1) per component in increasing k, from the
//!   PCG-64 generator (`rand_pcg::Pcg64`, i.e. PCG XSL RR 128/64 of O'Neill 2014, a fixed
//!   algorithm, the crate's version pinned) started at
//!   `Pcg64::new(0xcafef00dd15ea5e5 ^ seed, 0xa02bdbf7bb3c0a7ac28fa16a64abf96)` with the seed's
//!   32 bits; u_k = (next_u64 >> 11) · 2⁻⁵³. This is integer arithmetic: the phases are the same
//!   bits on every platform. No global generator, nothing depends on threads.
//! * **Period.** L_p = N·h, with N a power of two and h the sample spacing below; L_p is the
//!   shortest such length with L_p ≥ 4096 m (longer than any section the model is run over in
//!   one go: a 3 km realisation never repeats; at 30 m/s the rail repeats after 136 s),
//!   L_p ≥ 32 λ_max (so ΔΩ ≤ Ω_min/32: the longest waves' octave has at least 32 components
//!   and the discrete spectrum follows the formula's shape down to the band edge), and
//!   L_p (1/λ_min − 1/λ_max) ≥ 32 (at least 32 components in a narrow band). The defaults
//!   (λ 1…120 m) give h = 1/16 m, N = 65 536, L_p = 4096 m and 4062 components.
//! * **Table.** The value r and slope r' at the N points x_j = j h come from two inverse FFTs
//!   (rustfft's scalar planner, which does not change its algorithm with the CPU's SIMD
//!   features) of the components' complex amplitudes: this is the sum of cosines evaluated at
//!   the grid, exactly (every Ω_k is below the grid's Nyquist wavenumber π/h). The spacing h is
//!   the largest power of two [m] not above λ_min/16 (16 to 32 points per shortest wavelength);
//!   being a power of two, x/h is exact in floating point, and `at(x + L_p)` is bit for bit
//!   `at(x)` whenever x + L_p is exact. Memory: 16 bytes per point (1 MiB for the defaults);
//!   at most [`MAX_SAMPLES`] points (32 MiB), a band that would need more is refused.
//! * **Evaluation** ([`TrackIrregularity::at`], O(1)): cubic Hermite interpolation between the
//!   two neighbouring grid points with their exact values and slopes (C¹: value and slope are
//!   continuous everywhere, the wrap at L_p included). For one cosine of amplitude a and
//!   wavenumber Ω the interpolation error is at most a (Ωh)⁴/384, ≤ 6.2 × 10⁻⁵ a at the
//!   shortest wave (Ωh ≤ 2π/16) and falling as λ⁻⁴ above it; the bound for the whole sum,
//!   (h⁴/384) Σ a_k Ω_k⁴ [m], is [`TrackIrregularity::interpolation_error_bound`]. German high
//!   interference with the default band: bound 1.0 × 10⁻⁷ m, measured largest error 5.2 × 10⁻⁹ m
//!   and rms error 9.4 × 10⁻¹⁰ m against an rms r of 4.21 mm (tests/irregularity.rs prints them);
//!   the table's variance is 1.5 × 10⁻⁸ (relative) below Σ a_k²/2 between the grid points.
//!
//! # Cross-level (SPEC §9)
//!
//! The complete track has two rails, their rolling circles at ±b, b = [`HALF_GAUGE`]: the left
//! rail at z_v + b θ, the right at z_v − b θ ([`TrackProfiles`]), z_v the vertical profile above
//! and θ(x) [rad] the cross-level angle, a realisation of [`cross_level_psd`] (the German
//! spectra only; FRA has none here, see [`has_cross_level`]) built by
//! [`TrackIrregularity::cross_level`] exactly as the vertical profile is: the same band, period,
//! wavenumbers Ω_k, cell integrals, scale, table and interpolation, so its variance is ∫ S_θ dΩ
//! over the band (× scale²). Only its phases differ: ψ_k = 2π u_k from the same generator and
//! conversion, started at `Pcg64::new(0x853c49e6748fea9b ^ seed, 0x9e3779b97f4a7c15f39cc0605cedc835)`
//! (PCG-32's published initial state, and ⌊2¹²⁸/φ⌋ with its last bit set as the stream), the
//! seed's 32 bits as above: another stream of the same seed, deterministic and independent of the
//! vertical phases, which are drawn exactly as before (z_v is the same rail bit for bit, with or
//! without the cross-level). German high interference with the default band: rms θ 1.98 × 10⁻³ rad,
//! rms b θ 1.48 mm (tests/irregularity.rs prints them).
//!
//! The realisation depends only on the [`IrregularityParameters`]: the same parameters give the
//! same rail on every call, in the library, the CLI and the FMUs. Across operating systems the
//! values agree to round-off (the system's `sin`/`cos` in the phase factors and the FFT's
//! twiddles may differ in the last bit); on one platform they are identical bit for bit.

use std::f64::consts::PI;
use std::sync::Arc;

use rand_pcg::rand_core::Rng;
use rand_pcg::Pcg64;
use rustfft::num_complex::Complex;
use rustfft::FftPlannerScalar;
use serde::{Deserialize, Serialize};

use crate::error::ParameterError;

/// Which standard spectrum the track irregularity follows (FMI Enumeration `IrregularitySpectrum`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub enum Spectrum {
    /// No track irregularity: r ≡ 0.
    #[default]
    None = 1,
    /// German low interference (high-speed lines), [`GERMAN_LOW_AV`].
    GermanLow = 2,
    /// German high interference (conventional lines), [`GERMAN_HIGH_AV`].
    GermanHigh = 3,
    /// US FRA track class 1…6 (`irregularity.fraClass`), [`FRA_AV`].
    Fra = 4,
}

/// German spectra: cut-off wavenumber Ω_c [rad/m].
pub const GERMAN_CUTOFF: f64 = 0.8246;
/// German spectra: roll-off wavenumber Ω_r [rad/m].
pub const GERMAN_ROLL_OFF: f64 = 0.0206;
/// German low interference: roughness constant A_v [m·rad].
pub const GERMAN_LOW_AV: f64 = 4.032e-7;
/// German high interference: roughness constant A_v [m·rad].
pub const GERMAN_HIGH_AV: f64 = 1.080e-6;
/// FRA spectra: the factor k [1].
pub const FRA_K: f64 = 0.25;
/// FRA spectra: cut-off wavenumber Ω_c [rad/m].
pub const FRA_CUTOFF: f64 = 0.8245;
/// FRA spectra: roughness constant A_v of classes 1…6 [cm²·rad/m].
pub const FRA_AV: [f64; 6] = [1.2107, 1.0181, 0.6816, 0.5376, 0.2095, 0.0339];
/// cm² → m² [m²/cm²].
const SQUARE_CENTIMETRE: f64 = 1e-4;

/// One-sided spectral density S(Ω) [m²/(rad/m)] of the vertical irregularity at the
/// wavenumber Ω = 2π/λ [rad/m] (SPEC §7.2), defined for Ω > 0:
///
/// * German low / high interference: S = A_v Ω_c² / ((Ω² + Ω_r²)(Ω² + Ω_c²));
/// * FRA class c: S = k A_v Ω_c² / (Ω² (Ω² + Ω_c²)), A_v of the class in cm²·rad/m, the
///   result converted from cm²/(rad/m) to m²/(rad/m);
/// * S = 0 for [`Spectrum::None`].
///
/// `fra_class` [1] is used by [`Spectrum::Fra`] only; a class outside 1–6 gives NaN (the
/// parameter check refuses it before a realisation is built).
pub fn psd(spectrum: Spectrum, fra_class: i32, omega: f64) -> f64 {
    let omega2 = omega * omega;
    match spectrum {
        Spectrum::None => 0.0,
        Spectrum::GermanLow | Spectrum::GermanHigh => {
            let av = if spectrum == Spectrum::GermanLow { GERMAN_LOW_AV } else { GERMAN_HIGH_AV };
            let (c2, r2) = (GERMAN_CUTOFF * GERMAN_CUTOFF, GERMAN_ROLL_OFF * GERMAN_ROLL_OFF);
            av * c2 / ((omega2 + r2) * (omega2 + c2))
        }
        Spectrum::Fra => match fra_roughness(fra_class) {
            Some(av) => {
                let c2 = FRA_CUTOFF * FRA_CUTOFF;
                FRA_K * av * c2 / (omega2 * (omega2 + c2)) * SQUARE_CENTIMETRE
            }
            None => f64::NAN,
        },
    }
}

/// A_v [cm²·rad/m] of FRA class 1…6, None for any other class.
fn fra_roughness(fra_class: i32) -> Option<f64> {
    usize::try_from(fra_class).ok().and_then(|c| c.checked_sub(1)).and_then(|i| FRA_AV.get(i)).copied()
}

/// Half the distance between the two rails' rolling circles, b [m] (SPEC §9: the rolling
/// circles at ±b, 1.5 m apart on standard gauge). The cross-level angle θ turns into the rails'
/// heights as z_left = z_v + b θ, z_right = z_v − b θ.
pub const HALF_GAUGE: f64 = 0.75;
/// German cross-level spectrum: the third corner wavenumber Ω_s [rad/m] (SPEC §9).
pub const GERMAN_CROSS_LEVEL_CORNER: f64 = 0.4380;

/// Whether `spectrum` has a cross-level spectrum: the German low and high interference spectra.
/// None has no irregularity at all; FRA has none here, since SPEC §9 allows an FRA cross-level
/// only with constants from the FRA report, cited, and this code has no such source at hand:
/// with FRA both rails carry the vertical profile alone.
pub fn has_cross_level(spectrum: Spectrum) -> bool {
    matches!(spectrum, Spectrum::GermanLow | Spectrum::GermanHigh)
}

/// One-sided spectral density S_θ(Ω) [rad²/(rad/m)] of the cross-level angle θ at the
/// wavenumber Ω = 2π/λ [rad/m] (SPEC §9), for the rolling circles at ±`half_gauge` (b [m];
/// the model's is [`HALF_GAUGE`]), defined for Ω > 0:
///
/// * German low / high interference:
///   S_θ = (A_v / b²) Ω_c² Ω² / ((Ω² + Ω_r²)(Ω² + Ω_c²)(Ω² + Ω_s²)), A_v, Ω_c, Ω_r those of
///   [`psd`], Ω_s = [`GERMAN_CROSS_LEVEL_CORNER`];
/// * 0 for [`Spectrum::None`] and for [`Spectrum::Fra`] (no cross-level: [`has_cross_level`]).
///
/// The difference of the rails' heights, 2 b θ, has the density 4 b² S_θ, which does not
/// depend on b: b only converts that height difference [m] into an angle [rad].
pub fn cross_level_psd(spectrum: Spectrum, omega: f64, half_gauge: f64) -> f64 {
    let av = match spectrum {
        Spectrum::GermanLow => GERMAN_LOW_AV,
        Spectrum::GermanHigh => GERMAN_HIGH_AV,
        Spectrum::None | Spectrum::Fra => return 0.0,
    };
    let omega2 = omega * omega;
    let (c2, r2, s2) =
        (GERMAN_CUTOFF * GERMAN_CUTOFF, GERMAN_ROLL_OFF * GERMAN_ROLL_OFF, GERMAN_CROSS_LEVEL_CORNER * GERMAN_CROSS_LEVEL_CORNER);
    av / (half_gauge * half_gauge) * c2 * omega2 / ((omega2 + r2) * (omega2 + c2) * (omega2 + s2))
}

/// The track-irregularity parameters (`irregularity.*`; fixed during a run).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", default)]
pub struct IrregularityParameters {
    /// Spectrum of the random vertical irregularity (None: a perfect rail).
    pub spectrum: Spectrum,
    /// FRA track class 1…6 [1] (6 the best track); used with [`Spectrum::Fra`] only.
    pub fra_class: i32,
    /// Seed of the random phases [1]; any Integer. The same seed gives the same rail.
    pub seed: i32,
    /// Shortest wavelength λ_min in the realisation [m].
    pub min_wavelength: f64,
    /// Longest wavelength λ_max in the realisation [m].
    pub max_wavelength: f64,
    /// Factor on the amplitude [1] (the variance scales with its square; 0: no irregularity).
    pub scale: f64,
}

impl Default for IrregularityParameters {
    fn default() -> Self {
        Self { spectrum: Spectrum::None, fra_class: 6, seed: 1, min_wavelength: 1.0, max_wavelength: 120.0, scale: 1.0 }
    }
}

/// Shortest period of the realisation [m].
pub const MIN_PERIOD: f64 = 4096.0;
/// Least number of components per longest wavelength's octave, and in the band [1]: the
/// period is at least this many λ_max, and holds at least this many components.
pub const MIN_COMPONENTS: f64 = 32.0;
/// Most grid points per shortest wavelength is twice this; at least this many [1].
pub const POINTS_PER_MIN_WAVELENGTH: f64 = 16.0;
/// Largest table [points] (16 bytes each: 32 MiB).
pub const MAX_SAMPLES: usize = 1 << 21;

/// Grid of the table: spacing h [m] (a power of two) and number of points N (a power of two).
#[derive(Debug, Clone, Copy, PartialEq)]
struct Grid {
    spacing: f64,
    samples: usize,
}

impl Grid {
    /// The grid for the band [λ_min, λ_max] (wavelengths already checked: finite, 0 < λ_min < λ_max).
    fn for_band(min_wavelength: f64, max_wavelength: f64) -> Result<Self, ParameterError> {
        let target = min_wavelength / POINTS_PER_MIN_WAVELENGTH;
        let mut spacing = 2f64.powi(target.log2().floor().clamp(-1070.0, 1020.0) as i32);
        // log2 may round across a power of two: settle on the largest 2^m ≤ target.
        while spacing > target {
            spacing *= 0.5;
        }
        while spacing * 2.0 <= target {
            spacing *= 2.0;
        }
        let band_components = MIN_COMPONENTS / (1.0 / min_wavelength - 1.0 / max_wavelength);
        let period = MIN_PERIOD.max(MIN_COMPONENTS * max_wavelength).max(band_components);
        let needed = period / spacing;
        // False for a NaN count too.
        let fits = needed <= MAX_SAMPLES as f64;
        if !fits || spacing == 0.0 {
            return Err(ParameterError::Unsupported {
                name: "irregularity.maxWavelength",
                value: max_wavelength,
                reason: format!(
                    "with irregularity.minWavelength = {min_wavelength} m the realisation's table would need {needed:.3e} points \
                     (a period of {period:.6e} m at a spacing of {spacing:e} m), more than {MAX_SAMPLES}: narrow the band"
                ),
            });
        }
        Ok(Self { spacing, samples: (needed.ceil() as usize).next_power_of_two() })
    }

    /// Period L_p = N h [m].
    fn period(self) -> f64 {
        self.samples as f64 * self.spacing
    }
}

impl IrregularityParameters {
    /// Refuses parameters no realisation can be built from, naming the parameter
    /// (`irregularity.minWavelength`, …), its value and the allowed range: a wavelength that is
    /// not a positive finite length, λ_min ≥ λ_max, an FRA class outside 1–6, a negative or
    /// non-finite scale, or (when a realisation is needed) a band too wide for [`MAX_SAMPLES`].
    pub fn validate(&self) -> Result<(), ParameterError> {
        for (name, value) in [("irregularity.minWavelength", self.min_wavelength), ("irregularity.maxWavelength", self.max_wavelength)] {
            if !value.is_finite() || value <= 0.0 {
                return Err(ParameterError::OutOfRange { name, value, range: "(0, ∞) m".into() });
            }
        }
        if self.min_wavelength >= self.max_wavelength {
            return Err(ParameterError::OutOfRange {
                name: "irregularity.minWavelength",
                value: self.min_wavelength,
                range: format!("(0, {}) m (below irregularity.maxWavelength)", self.max_wavelength),
            });
        }
        if fra_roughness(self.fra_class).is_none() {
            return Err(ParameterError::OutOfRange { name: "irregularity.fraClass", value: self.fra_class as f64, range: "[1, 6]".into() });
        }
        if !self.scale.is_finite() || self.scale < 0.0 {
            return Err(ParameterError::OutOfRange { name: "irregularity.scale", value: self.scale, range: "[0, ∞)".into() });
        }
        if self.is_active() {
            Grid::for_band(self.min_wavelength, self.max_wavelength)?;
        }
        Ok(())
    }

    /// Whether these parameters give a non-zero irregularity (a spectrum and a scale > 0).
    pub fn is_active(&self) -> bool {
        self.spectrum != Spectrum::None && self.scale > 0.0
    }
}

/// One cosine of the realisation: a cos(Ω x + φ).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Component {
    /// Wavenumber Ω = 2π/λ [rad/m].
    pub wavenumber: f64,
    /// Amplitude a [m] (scale included).
    pub amplitude: f64,
    /// Phase φ ∈ [0, 2π) [rad].
    pub phase: f64,
}

/// A realisation of the random vertical track irregularity r(x) [m], positive = dip, built
/// once per parameter set and evaluated in O(1) at any x (see the module docs for the method).
#[derive(Clone)]
pub struct TrackIrregularity {
    /// Grid points j = 0…N (point N repeats point 0): [r(x_j) [m], h·r'(x_j) [m]].
    table: Arc<[[f64; 2]]>,
    /// 1/h [1/m] (a power of two).
    inverse_spacing: f64,
    /// N − 1 (N a power of two): a grid index modulo N is `index & mask`.
    mask: i64,
    /// Grid spacing h [m] (0 without a table).
    spacing: f64,
    /// The cosines, in increasing wavenumber.
    components: Arc<[Component]>,
    /// (h⁴/384) Σ a_k Ω_k⁴ [m].
    interpolation_error_bound: f64,
}

impl std::fmt::Debug for TrackIrregularity {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("TrackIrregularity")
            .field("period", &self.period())
            .field("spacing", &self.spacing)
            .field("components", &self.components.len())
            .field("variance", &self.variance())
            .finish()
    }
}

/// 5-point Gauss–Legendre nodes on [−1, 1] and their weights.
const GAUSS_LEGENDRE_5: [(f64, f64); 5] = [
    (-0.906_179_845_938_664, 0.236_926_885_056_189_1),
    (-0.538_469_310_105_683_1, 0.478_628_670_499_366_5),
    (0.0, 0.568_888_888_888_888_9),
    (0.538_469_310_105_683_1, 0.478_628_670_499_366_5),
    (0.906_179_845_938_664, 0.236_926_885_056_189_1),
];

/// ∫ S dΩ over [from, to] by 5-point Gauss–Legendre, for the spectral density `density` (Ω):
/// [m²] for the vertical profile's S, [rad²] for the cross-level's S_θ.
fn cell_integral(density: impl Fn(f64) -> f64, from: f64, to: f64) -> f64 {
    let (middle, half) = (0.5 * (from + to), 0.5 * (to - from));
    half * GAUSS_LEGENDRE_5.iter().map(|&(node, weight)| weight * density(middle + half * node)).sum::<f64>()
}

/// Multiplier of the phase generator's stream (PCG's default stream constant).
const PHASE_STREAM: u128 = 0x0a02_bdbf_7bb3_c0a7_ac28_fa16_a64a_bf96;
/// Base of the phase generator's state (PCG's default state constant), XOR the seed.
const PHASE_STATE: u128 = 0xcafe_f00d_d15e_a5e5;
/// Stream of the cross-level's phase generator: ⌊2¹²⁸/φ⌋ (φ the golden ratio) with its last
/// bit set, a constant no other stream of the model uses.
const CROSS_LEVEL_PHASE_STREAM: u128 = 0x9e37_79b9_7f4a_7c15_f39c_c060_5ced_c835;
/// Base of the cross-level's phase generator's state (PCG-32's published initial state), XOR
/// the seed.
const CROSS_LEVEL_PHASE_STATE: u128 = 0x853c_49e6_748f_ea9b;

impl TrackIrregularity {
    /// Builds the realisation for `parameters` (refusing them as [`IrregularityParameters::validate`]
    /// does). Spectrum None or scale 0 gives r ≡ 0 without a table. Cost: two FFTs of N points
    /// (about 15 ms of CPU time for the default band; 1 MiB).
    pub fn new(parameters: &IrregularityParameters) -> Result<Self, ParameterError> {
        parameters.validate()?;
        if !parameters.is_active() {
            return Ok(Self::none());
        }
        let (spectrum, class) = (parameters.spectrum, parameters.fra_class);
        let rng = Pcg64::new(PHASE_STATE ^ u128::from(parameters.seed as u32), PHASE_STREAM);
        Self::realise(parameters, |omega| psd(spectrum, class, omega), rng)
    }

    /// Builds the realisation of the cross-level angle θ(x) [rad] for `parameters` (refusing
    /// them as [`IrregularityParameters::validate`] does): the same band, grid, amplitudes rule
    /// and table as [`new`](Self::new), with S_θ of [`cross_level_psd`] at b = [`HALF_GAUGE`]
    /// in place of S, `irregularity.scale` on the amplitude, and its own phases (see the module
    /// docs, "Cross-level"). θ ≡ 0 without a table for spectrum None, scale 0, and for the FRA
    /// spectra (no cross-level constants: [`has_cross_level`]). Every method of the result reads
    /// in rad where the vertical profile's reads in m ([`at`](Self::at) [rad],
    /// [`slope_at`](Self::slope_at) [rad/m], [`variance`](Self::variance) [rad²]).
    pub fn cross_level(parameters: &IrregularityParameters) -> Result<Self, ParameterError> {
        parameters.validate()?;
        if !parameters.is_active() || !has_cross_level(parameters.spectrum) {
            return Ok(Self::none());
        }
        let spectrum = parameters.spectrum;
        let rng = Pcg64::new(CROSS_LEVEL_PHASE_STATE ^ u128::from(parameters.seed as u32), CROSS_LEVEL_PHASE_STREAM);
        Self::realise(parameters, |omega| cross_level_psd(spectrum, omega, HALF_GAUGE), rng)
    }

    /// The sum of cosines of the module docs for the one-sided spectral density `density` (Ω)
    /// over the band of `parameters` (already validated, active), the phases drawn from `rng`
    /// one per component in increasing wavenumber.
    fn realise(parameters: &IrregularityParameters, density: impl Fn(f64) -> f64, mut rng: Pcg64) -> Result<Self, ParameterError> {
        let grid = Grid::for_band(parameters.min_wavelength, parameters.max_wavelength)?;
        let (n, h, period) = (grid.samples, grid.spacing, grid.period());
        let step = 2.0 * PI / period; // ΔΩ [rad/m]
        let (band_low, band_high) = (2.0 * PI / parameters.max_wavelength, 2.0 * PI / parameters.min_wavelength);
        let first = (period / parameters.max_wavelength).ceil() as usize;
        let last = (period / parameters.min_wavelength).floor() as usize;
        debug_assert!(first >= 1 && last < n / 2 && first <= last);

        let components: Vec<Component> = (first..=last)
            .map(|k| {
                let wavenumber = k as f64 * step;
                let from = if k == first { band_low } else { wavenumber - 0.5 * step };
                let to = if k == last { band_high } else { wavenumber + 0.5 * step };
                let amplitude = parameters.scale * (2.0 * cell_integral(&density, from, to)).sqrt();
                let unit = (rng.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64);
                Component { wavenumber, amplitude, phase: 2.0 * PI * unit }
            })
            .collect();

        // Complex amplitudes of r and of h·r' on the FFT bins k; r(x_j) = Re Σ_k X_k e^{2πi jk/N}.
        let mut value = vec![Complex::new(0.0, 0.0); n];
        let mut slope = vec![Complex::new(0.0, 0.0); n];
        for (k, c) in (first..).zip(&components) {
            let phasor = Complex::from_polar(c.amplitude, c.phase);
            value[k] = phasor;
            slope[k] = Complex::new(0.0, c.wavenumber * h) * phasor;
        }
        let inverse = FftPlannerScalar::new().plan_fft_inverse(n);
        inverse.process(&mut value);
        inverse.process(&mut slope);
        let table: Vec<[f64; 2]> = (0..=n).map(|j| [value[j % n].re, slope[j % n].re]).collect();

        let interpolation_error_bound = h.powi(4) / 384.0 * components.iter().map(|c| c.amplitude * c.wavenumber.powi(4)).sum::<f64>();
        Ok(Self {
            table: table.into(),
            inverse_spacing: 1.0 / h,
            mask: n as i64 - 1,
            spacing: h,
            components: components.into(),
            interpolation_error_bound,
        })
    }

    /// The perfect rail: r ≡ 0.
    pub fn none() -> Self {
        Self { table: Arc::new([]), inverse_spacing: 0.0, mask: 0, spacing: 0.0, components: Arc::new([]), interpolation_error_bound: 0.0 }
    }

    /// The irregularity r(x) [m] (positive = dip) at the distance x [m] along the rail, any real
    /// x (the realisation is periodic with [`period`](Self::period)); NaN for a non-finite x.
    /// O(1): one table look-up and a cubic, about 15 ns of CPU time per call (2 ns for r ≡ 0)
    /// on the development machine (`cargo bench --bench irregularity`).
    #[inline]
    pub fn at(&self, x: f64) -> f64 {
        if self.table.is_empty() {
            return 0.0;
        }
        let (cell, f) = self.locate(x);
        let &[[p0, m0], [p1, m1]] = &self.table[cell..cell + 2] else { unreachable!("a cell has two ends") };
        let d = p1 - p0;
        p0 + f * (m0 + f * ((3.0 * d - 2.0 * m0 - m1) + f * (m0 + m1 - 2.0 * d)))
    }

    /// The slope r'(x) [m/m] of the interpolated irregularity at x [m] (the derivative of
    /// what [`at`](Self::at) returns; continuous in x).
    #[inline]
    pub fn slope_at(&self, x: f64) -> f64 {
        if self.table.is_empty() {
            return 0.0;
        }
        let (cell, f) = self.locate(x);
        let &[[p0, m0], [p1, m1]] = &self.table[cell..cell + 2] else { unreachable!("a cell has two ends") };
        let d = p1 - p0;
        (m0 + f * (2.0 * (3.0 * d - 2.0 * m0 - m1) + f * 3.0 * (m0 + m1 - 2.0 * d))) * self.inverse_spacing
    }

    /// Grid cell of x (modulo N) and the fraction of the cell, in [0, 1) (both exact: 1/h is
    /// a power of two).
    #[inline]
    fn locate(&self, x: f64) -> (usize, f64) {
        let t = x * self.inverse_spacing;
        // False for a NaN or infinite t too.
        let near = t.abs() < 4.0e18;
        if !near {
            return self.locate_far(t);
        }
        // floor(t) by truncation and a correction for negative t (`f64::floor` is a library
        // call on baseline x86-64, several times the cost of the rest).
        let truncated = t as i64;
        let cell = truncated - i64::from((truncated as f64) > t);
        // Two's complement: `& mask` is the Euclidean remainder modulo N, negative x included.
        ((cell & self.mask) as usize, t - cell as f64)
    }

    /// [`locate`](Self::locate) beyond the range of i64 (|x| > 4·10¹⁸ h, where every
    /// representable x is a whole number of cells) and for a non-finite x (a NaN fraction).
    #[cold]
    fn locate_far(&self, t: f64) -> (usize, f64) {
        let cell = t.rem_euclid((self.mask + 1) as f64);
        if cell.is_finite() {
            (cell as usize & self.mask as usize, 0.0)
        } else {
            (0, f64::NAN)
        }
    }

    /// The exact sum of cosines at x [m], O(number of components): the reference the table
    /// interpolates (for tests and checks, not for time stepping).
    pub fn sum_of_cosines(&self, x: f64) -> f64 {
        self.components.iter().map(|c| c.amplitude * (c.wavenumber * x + c.phase).cos()).sum()
    }

    /// Whether r ≡ 0 (spectrum None or scale 0).
    pub fn is_zero(&self) -> bool {
        self.table.is_empty()
    }

    /// Period L_p [m] after which the realisation repeats (None for r ≡ 0).
    pub fn period(&self) -> Option<f64> {
        (!self.table.is_empty()).then(|| (self.table.len() - 1) as f64 * self.spacing)
    }

    /// Spacing h [m] of the table (None for r ≡ 0).
    pub fn spacing(&self) -> Option<f64> {
        (!self.table.is_empty()).then_some(self.spacing)
    }

    /// The cosines of the realisation, in increasing wavenumber (empty for r ≡ 0).
    pub fn components(&self) -> &[Component] {
        &self.components
    }

    /// Variance of the realisation over one period, Σ a_k²/2 [m²]: ∫ S dΩ over the band × scale².
    pub fn variance(&self) -> f64 {
        self.components.iter().map(|c| 0.5 * c.amplitude * c.amplitude).sum()
    }

    /// Upper bound of |at(x) − sum_of_cosines(x)| [m] from the interpolation, (h⁴/384) Σ a_k Ω_k⁴
    /// (to it add the round-off of the FFT and of the cosine sum, ~10⁻¹⁸ m).
    pub fn interpolation_error_bound(&self) -> f64 {
        self.interpolation_error_bound
    }
}

impl Default for TrackIrregularity {
    fn default() -> Self {
        Self::none()
    }
}

/// Both rails' vertical irregularities [m] (positive = dip), SPEC §9: the vertical profile z_v
/// ([`TrackIrregularity::new`], the same rail bit for bit as the half track's) and the
/// cross-level angle θ [rad] ([`TrackIrregularity::cross_level`], its own phases), combined as
///
/// ```text
///     z_left(x) = z_v(x) + b θ(x),   z_right(x) = z_v(x) − b θ(x),   b = HALF_GAUGE,
/// ```
///
/// so θ > 0 when the left rail (left in the direction of travel) lies lower than the right.
/// Without the cross-level (`irregularity.crossLevel` false, spectrum FRA or None, scale 0)
/// both rails are z_v exactly. Built once per parameter set (twice the vertical profile's cost
/// and memory: 2 MiB for the default band), evaluated in O(1) at any x.
#[derive(Debug, Clone)]
pub struct TrackProfiles {
    /// z_v [m].
    vertical: TrackIrregularity,
    /// θ [rad] (≡ 0 without a cross-level).
    cross_level: TrackIrregularity,
}

impl TrackProfiles {
    /// The two rails for `parameters`, with the cross-level when `cross_level` is true (SPEC's
    /// `irregularity.crossLevel`, default true; the flag is kept out of
    /// [`IrregularityParameters`] so that its serialised layout stays as it was). Refuses the
    /// parameters as [`IrregularityParameters::validate`] does.
    pub fn new(parameters: &IrregularityParameters, cross_level: bool) -> Result<Self, ParameterError> {
        let vertical = TrackIrregularity::new(parameters)?;
        let cross_level = if cross_level { TrackIrregularity::cross_level(parameters)? } else { TrackIrregularity::none() };
        Ok(Self { vertical, cross_level })
    }

    /// Perfect rails: z_left = z_right ≡ 0.
    pub fn none() -> Self {
        Self { vertical: TrackIrregularity::none(), cross_level: TrackIrregularity::none() }
    }

    /// The vertical profile z_v(x) [m] at the distance x [m]: [`TrackIrregularity::at`] of
    /// [`TrackIrregularity::new`] for the same parameters, bit for bit.
    #[inline]
    pub fn vertical_at(&self, x: f64) -> f64 {
        self.vertical.at(x)
    }

    /// The cross-level angle θ(x) [rad] at x [m] (0 without a cross-level).
    #[inline]
    pub fn cross_level_at(&self, x: f64) -> f64 {
        self.cross_level.at(x)
    }

    /// The left rail's irregularity z_v + b θ [m] at x [m] (z_v exactly without a cross-level).
    #[inline]
    pub fn left_at(&self, x: f64) -> f64 {
        let z = self.vertical.at(x);
        if self.cross_level.is_zero() {
            z
        } else {
            z + HALF_GAUGE * self.cross_level.at(x)
        }
    }

    /// The right rail's irregularity z_v − b θ [m] at x [m] (z_v exactly without a cross-level).
    #[inline]
    pub fn right_at(&self, x: f64) -> f64 {
        let z = self.vertical.at(x);
        if self.cross_level.is_zero() {
            z
        } else {
            z - HALF_GAUGE * self.cross_level.at(x)
        }
    }

    /// The vertical profile z_v [m].
    pub fn vertical(&self) -> &TrackIrregularity {
        &self.vertical
    }

    /// The cross-level angle θ [rad] (a realisation whose values are in rad).
    pub fn cross_level(&self) -> &TrackIrregularity {
        &self.cross_level
    }

    /// Whether the rails carry a cross-level (θ not ≡ 0).
    pub fn has_cross_level(&self) -> bool {
        !self.cross_level.is_zero()
    }

    /// Half the distance between the rolling circles, b [m] ([`HALF_GAUGE`]).
    pub fn half_gauge(&self) -> f64 {
        HALF_GAUGE
    }
}

impl Default for TrackProfiles {
    fn default() -> Self {
        Self::none()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn german_high() -> IrregularityParameters {
        IrregularityParameters { spectrum: Spectrum::GermanHigh, ..Default::default() }
    }

    #[test]
    fn psd_values_by_hand() {
        // German low at λ = 2π m (Ω = 1 rad/m): A_v Ω_c² / ((1 + Ω_r²)(1 + Ω_c²)).
        let expected = 4.032e-7 * 0.8246f64.powi(2) / ((1.0 + 0.0206f64.powi(2)) * (1.0 + 0.8246f64.powi(2)));
        assert_eq!(psd(Spectrum::GermanLow, 6, 1.0), expected);
        assert!((psd(Spectrum::GermanHigh, 6, 1.0) / expected - 1.080e-6 / 4.032e-7).abs() < 1e-12);
        // FRA class 6 at Ω = 1 rad/m: 0.25 · 0.0339 · Ω_c² / (1 + Ω_c²) cm² → m².
        let fra6 = 0.25 * 0.0339 * 0.8245f64.powi(2) / (1.0 + 0.8245f64.powi(2)) * 1e-4;
        assert!((psd(Spectrum::Fra, 6, 1.0) - fra6).abs() < 1e-20);
        assert!((psd(Spectrum::Fra, 1, 1.0) / psd(Spectrum::Fra, 6, 1.0) - 1.2107 / 0.0339).abs() < 1e-12);
        assert_eq!(psd(Spectrum::None, 6, 1.0), 0.0);
        assert!(psd(Spectrum::Fra, 0, 1.0).is_nan() && psd(Spectrum::Fra, 7, 1.0).is_nan());
    }

    #[test]
    fn default_grid_is_a_sixteenth_of_a_metre_over_4096_m() {
        let grid = Grid::for_band(1.0, 120.0).unwrap();
        assert_eq!((grid.spacing, grid.samples, grid.period()), (0.0625, 65536, 4096.0));
        let r = TrackIrregularity::new(&german_high()).unwrap();
        assert_eq!(r.period(), Some(4096.0));
        // k from ceil(4096/120) = 35 to 4096.
        assert_eq!(r.components().len(), 4096 - 35 + 1);
        let grid = Grid::for_band(0.7, 2.0).unwrap();
        assert!(grid.spacing <= 0.7 / 16.0 && grid.spacing * 2.0 > 0.7 / 16.0);
        assert!(grid.period() >= 4096.0 && grid.samples.is_power_of_two());
    }

    #[test]
    fn none_and_zero_scale_are_identically_zero_without_a_table() {
        for p in [IrregularityParameters::default(), IrregularityParameters { scale: 0.0, ..german_high() }] {
            let r = TrackIrregularity::new(&p).unwrap();
            assert!(r.is_zero() && r.period().is_none() && r.components().is_empty());
            assert!([-1e9, -3.3, 0.0, 17.25, 1e12].iter().all(|&x| r.at(x) == 0.0 && r.slope_at(x) == 0.0));
        }
    }

    #[test]
    fn the_table_holds_the_sum_of_cosines_at_its_points() {
        let r = TrackIrregularity::new(&german_high()).unwrap();
        let h = r.spacing().unwrap();
        let rms = r.variance().sqrt();
        for j in [0usize, 1, 777, 32768, 65535] {
            let x = j as f64 * h;
            assert!((r.at(x) - r.sum_of_cosines(x)).abs() < 1e-12 * rms, "x = {x}");
        }
    }

    #[test]
    fn phases_follow_the_documented_generator() {
        // The first phase is (next_u64 >> 11)·2⁻⁵³·2π of PCG-64 at the documented state and stream.
        let mut rng = Pcg64::new(PHASE_STATE ^ 1, PHASE_STREAM);
        let u = (rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64;
        let r = TrackIrregularity::new(&german_high()).unwrap();
        assert_eq!(r.components()[0].phase, 2.0 * PI * u);
    }
}

//! The random track irregularity (SPEC §7.2) against its own definition: the spectrum of a
//! 3 km realisation (Welch) against the formulas in octave bands, the variance against ∫ S dΩ,
//! seeds, band edges, the period wrap, the interpolation error and the parameter checks.
//!
//! `cargo test --release --test irregularity -- --nocapture --test-threads 1` prints the
//! measured figures (band errors in dB, variances, interpolation errors).

use std::f64::consts::PI;

use rand_pcg::rand_core::Rng;
use rand_pcg::Pcg64;
use rustfft::num_complex::Complex;
use rustfft::FftPlanner;
use wheelrail::fmus::wheelrail::{self as variables, Access, Value};
use wheelrail::irregularity::{
    cross_level_psd, has_cross_level, psd, IrregularityParameters, Spectrum, TrackIrregularity, TrackProfiles, GERMAN_CROSS_LEVEL_CORNER,
    GERMAN_CUTOFF, GERMAN_HIGH_AV, GERMAN_LOW_AV, GERMAN_ROLL_OFF, HALF_GAUGE,
};
use wheelrail::{ParameterError, Parameters};

fn parameters(spectrum: Spectrum, fra_class: i32) -> IrregularityParameters {
    IrregularityParameters { spectrum, fra_class, ..Default::default() }
}

/// The spectra the band test covers: the three of the issue and spot checks of other FRA classes.
fn cases() -> Vec<(&'static str, IrregularityParameters)> {
    vec![
        ("germanLow", parameters(Spectrum::GermanLow, 6)),
        ("germanHigh", parameters(Spectrum::GermanHigh, 6)),
        ("fra class 6", parameters(Spectrum::Fra, 6)),
        ("fra class 1", parameters(Spectrum::Fra, 1)),
        ("fra class 4", parameters(Spectrum::Fra, 4)),
    ]
}

/// Samples r at x = j·dx, j = 0 … n − 1.
fn record(rail: &TrackIrregularity, dx: f64, n: usize) -> Vec<f64> {
    (0..n).map(|j| rail.at(j as f64 * dx)).collect()
}

/// Welch's one-sided PSD of `signal` sampled every `dx` [m]: segments of `segment` points
/// overlapping by half, each with its mean removed and a (periodic) Hann window. Returns the
/// wavenumbers Ω_k = 2π k/(segment·dx) [rad/m] for 0 < k < segment/2 and S(Ω_k) [m²/(rad/m)].
///
/// Per segment, G(f_k) = 2 |Σ w_n x_n e^{−2πi kn/M}|² dx / Σ w_n² [m²/(cycle/m)] is the one-sided
/// density in cycles per metre (the 2 folds the negative wavenumbers in); S(Ω) = G(f)/(2π)
/// since S dΩ = G df with Ω = 2π f.
fn welch(signal: &[f64], dx: f64, segment: usize) -> (Vec<f64>, Vec<f64>) {
    let window: Vec<f64> = (0..segment).map(|n| 0.5 - 0.5 * (2.0 * PI * n as f64 / segment as f64).cos()).collect();
    let window_power: f64 = window.iter().map(|w| w * w).sum();
    let fft = FftPlanner::new().plan_fft_forward(segment);
    let bins = segment / 2;
    let mut sum = vec![0.0; bins];
    let mut count = 0usize;
    let mut start = 0;
    while start + segment <= signal.len() {
        let piece = &signal[start..start + segment];
        let mean = piece.iter().sum::<f64>() / segment as f64;
        let mut buffer: Vec<Complex<f64>> = piece.iter().zip(&window).map(|(x, w)| Complex::new((x - mean) * w, 0.0)).collect();
        fft.process(&mut buffer);
        for k in 1..bins {
            sum[k] += 2.0 * buffer[k].norm_sqr() * dx / window_power / (2.0 * PI);
        }
        count += 1;
        start += segment / 2;
    }
    let length = segment as f64 * dx;
    let omega = (1..bins).map(|k| 2.0 * PI * k as f64 / length).collect();
    let density = (1..bins).map(|k| sum[k] / count as f64).collect();
    (omega, density)
}

/// ∫ S dΩ over [from, to] [m²], composite Simpson in ln Ω (S Ω du, u = ln Ω) with 20 000 intervals.
fn integral(p: &IrregularityParameters, from: f64, to: f64) -> f64 {
    let n = 20_000;
    let (a, b) = (from.ln(), to.ln());
    let h = (b - a) / n as f64;
    let f = |u: f64| {
        let omega = u.exp();
        psd(p.spectrum, p.fra_class, omega) * omega
    };
    let inner: f64 = (1..n).map(|i| f(a + i as f64 * h) * if i % 2 == 1 { 4.0 } else { 2.0 }).sum();
    p.scale * p.scale * h / 3.0 * (f(a) + inner + f(b))
}

fn band_integral(p: &IrregularityParameters) -> f64 {
    integral(p, 2.0 * PI / p.max_wavelength, 2.0 * PI / p.min_wavelength)
}

/// Octave bands of wavelength [m] from 2 to 64 m.
const OCTAVES: [(f64, f64); 5] = [(2.0, 4.0), (4.0, 8.0), (8.0, 16.0), (16.0, 32.0), (32.0, 64.0)];

/// Record of the band test: 3 km at 1/8 m, Welch segments of 1000 m (5 segments of a half overlap
/// cover the 3 km exactly; 15.6 wavenumber bins in the 32–64 m octave, 250 in 2–4 m).
const RECORD_LENGTH: f64 = 3000.0;
const RECORD_SPACING: f64 = 0.125;
const SEGMENT_LENGTH: f64 = 1000.0;

/// Band-averaged Welch estimate against the band-averaged formula, in dB, for each octave.
fn band_errors(p: &IrregularityParameters) -> Vec<f64> {
    let rail = TrackIrregularity::new(p).unwrap();
    let n = (RECORD_LENGTH / RECORD_SPACING) as usize;
    let signal = record(&rail, RECORD_SPACING, n);
    octave_errors(&signal, |omega| p.scale * p.scale * psd(p.spectrum, p.fra_class, omega))
}

/// For a record of RECORD_LENGTH sampled every RECORD_SPACING: its Welch estimate averaged over
/// the bins of each octave against `formula` (Ω) averaged over the same bins, in dB.
fn octave_errors(signal: &[f64], formula: impl Fn(f64) -> f64) -> Vec<f64> {
    let (omega, estimate) = welch(signal, RECORD_SPACING, (SEGMENT_LENGTH / RECORD_SPACING) as usize);
    OCTAVES
        .iter()
        .map(|&(short, long)| {
            let (low, high) = (2.0 * PI / long, 2.0 * PI / short);
            let bins: Vec<usize> = (0..omega.len()).filter(|&k| omega[k] >= low && omega[k] < high).collect();
            let measured = bins.iter().map(|&k| estimate[k]).sum::<f64>() / bins.len() as f64;
            let formula = bins.iter().map(|&k| formula(omega[k])).sum::<f64>() / bins.len() as f64;
            10.0 * (measured / formula).log10()
        })
        .collect()
}

#[test]
fn welch_estimator_is_one_sided_in_rad_per_metre() {
    // A cosine of amplitude a has variance a²/2; the estimate's integral over Ω must give it.
    let (a, omega0, dx, n) = (2e-3, 2.0 * PI / 10.0, 0.125, 24_000);
    let signal: Vec<f64> = (0..n).map(|j| a * (omega0 * j as f64 * dx + 0.3).cos()).collect();
    let (omega, s) = welch(&signal, dx, 8000);
    let d_omega = omega[1] - omega[0];
    let total: f64 = s.iter().sum::<f64>() * d_omega;
    assert!((total / (a * a / 2.0) - 1.0).abs() < 1e-3, "∫Ŝ dΩ = {total:e} vs a²/2 = {:e}", a * a / 2.0);
    let peak = (0..omega.len()).max_by(|&i, &j| s[i].total_cmp(&s[j])).unwrap();
    assert!((omega[peak] - omega0).abs() <= d_omega, "peak at {} rad/m", omega[peak]);
}

#[test]
fn spectrum_of_a_3_km_realisation_matches_the_formula_in_every_octave_band() {
    eprintln!("Welch PSD of a 3 km realisation (seed 1, band 1–120 m) against the formula, band-averaged, error in dB:");
    eprintln!("{:>14} {}", "spectrum", OCTAVES.map(|(s, l)| format!("{s:>5}-{l:<3} m")).join(" "));
    let mut worst = 0.0f64;
    for (name, p) in cases() {
        let errors = band_errors(&p);
        eprintln!("{name:>14} {}", errors.iter().map(|e| format!("{e:>+9.2} dB")).collect::<Vec<_>>().join(" "));
        for (&error, band) in errors.iter().zip(OCTAVES) {
            assert!(error.abs() <= 1.5, "{name}: octave {band:?} m is {error:+.2} dB off the formula");
            worst = worst.max(error.abs());
        }
    }
    eprintln!("worst |error| {worst:.2} dB (limit 1.5 dB)");
}

#[test]
fn band_errors_over_many_seeds() {
    // The same check over 20 seeds of each of the issue's spectra: how far the 1.5 dB limit is
    // from the scatter of a 3 km record.
    let mut worst = [0.0f64; 5];
    let mut exceed = 0;
    for (name, p) in cases().into_iter().take(3) {
        for seed in 1..=20 {
            let errors = band_errors(&IrregularityParameters { seed, ..p });
            for (w, e) in worst.iter_mut().zip(&errors) {
                *w = w.max(e.abs());
            }
            exceed += errors.iter().filter(|e| e.abs() > 1.5).count();
            assert!(errors.iter().all(|e| e.abs() <= 2.5), "{name} seed {seed}: {errors:?}");
        }
    }
    eprintln!(
        "worst |error| over seeds 1–20 of germanLow, germanHigh, fra 6, per octave 2-4…32-64 m: {} dB; {exceed} of 300 band values beyond 1.5 dB",
        worst.map(|w| format!("{w:.2}")).join(", ")
    );
}

#[test]
fn variance_is_the_integral_of_the_spectrum_over_the_band() {
    eprintln!("variance of the realisation [m²] against ∫ S dΩ over 2π/120 … 2π/1 rad/m (Simpson in ln Ω, 20 000 intervals):");
    for (name, p) in cases() {
        let rail = TrackIrregularity::new(&p).unwrap();
        let expected = band_integral(&p);
        // Σ a_k²/2: the cells' integrals add up to the band's.
        let sum = rail.variance();
        assert!((sum / expected - 1.0).abs() < 1e-9, "{name}: Σa²/2 = {sum:e} vs {expected:e}");
        // One whole period at the table's points: a trigonometric sum below the Nyquist
        // wavenumber has exactly Σ a²/2 as its sample variance there (discrete orthogonality).
        let (h, period) = (rail.spacing().unwrap(), rail.period().unwrap());
        let n = (period / h) as usize;
        let at_grid = sample_variance(&record(&rail, h, n));
        assert!((at_grid / expected - 1.0).abs() < 1e-9, "{name}: {at_grid:e} vs {expected:e}");
        // Between the points: the interpolation adds at most its error bound (relative 1e-7 here).
        let between: Vec<f64> = (0..n).map(|j| rail.at((j as f64 + 0.37) * h)).collect();
        let off_grid = sample_variance(&between);
        let tolerance = 2.0 * rail.interpolation_error_bound() / expected.sqrt() + 1e-12;
        assert!((off_grid / expected - 1.0).abs() < tolerance, "{name}: {off_grid:e} vs {expected:e}");
        // 3 km records of 20 seeds: a sample of a random process, so only on average.
        let records: Vec<f64> = (1..=20)
            .map(|seed| {
                let r = TrackIrregularity::new(&IrregularityParameters { seed, ..p }).unwrap();
                sample_variance(&record(&r, 0.25, 12_000))
            })
            .collect();
        let mean = records.iter().sum::<f64>() / 20.0;
        let spread = (records.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / 19.0).sqrt();
        eprintln!(
            "{name:>14}: ∫S dΩ {expected:.6e} (rms {:.3} mm); Σa²/2 {:+.1e}, full period at the grid {:+.1e}, off the grid {:+.1e} (relative); \
             3 km records, seeds 1–20: mean {:+.1}%, scatter ±{:.1}%",
            expected.sqrt() * 1e3,
            sum / expected - 1.0,
            at_grid / expected - 1.0,
            off_grid / expected - 1.0,
            100.0 * (mean / expected - 1.0),
            100.0 * spread / expected
        );
        // The mean of 20 records within 3 standard errors of the expectation.
        assert!(
            (mean - expected).abs() < 3.0 * spread / 20f64.sqrt() + 0.01 * expected,
            "{name}: mean {mean:e} vs {expected:e} ± {spread:e}"
        );
    }
}

fn sample_variance(x: &[f64]) -> f64 {
    let mean = x.iter().sum::<f64>() / x.len() as f64;
    x.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / x.len() as f64
}

#[test]
fn the_same_seed_gives_the_same_rail_bit_for_bit_and_other_seeds_another() {
    let p = parameters(Spectrum::GermanHigh, 6);
    let xs: Vec<f64> = (0..20_000).map(|j| -7000.0 + j as f64 * 0.9137).collect();
    let values = |p: &IrregularityParameters| {
        let rail = TrackIrregularity::new(p).unwrap();
        xs.iter().map(|&x| rail.at(x).to_bits()).collect::<Vec<u64>>()
    };
    assert_eq!(values(&p), values(&p), "seed 1 twice");
    let (original, clone) = {
        let rail = TrackIrregularity::new(&p).unwrap();
        (rail.clone(), rail)
    };
    assert!(xs.iter().all(|&x| clone.at(x).to_bits() == original.at(x).to_bits()));
    // The first phase of seed 1 is pinned: PCG-64 and its integer-to-phase conversion are
    // platform-independent integer arithmetic, so this fails only if the generator changed.
    let first = TrackIrregularity::new(&p).unwrap().components()[0];
    eprintln!("seed 1: first component Ω = {} rad/m, phase {} rad (bits {:#018x})", first.wavenumber, first.phase, first.phase.to_bits());
    assert_eq!(first.phase.to_bits(), PINNED_FIRST_PHASE_BITS, "the phases of seed 1 changed");

    let rail = TrackIrregularity::new(&p).unwrap();
    let rms = rail.variance().sqrt();
    for seed in [2, -1, i32::MAX, i32::MIN, 0] {
        let other = TrackIrregularity::new(&IrregularityParameters { seed, ..p }).unwrap();
        let (mut dot, mut aa, mut bb) = (0.0, 0.0, 0.0);
        for &x in &xs {
            let (a, b) = (rail.at(x), other.at(x));
            dot += a * b;
            aa += a * a;
            bb += b * b;
        }
        let correlation = dot / (aa * bb).sqrt();
        let largest = xs.iter().map(|&x| (rail.at(x) - other.at(x)).abs()).fold(0.0, f64::max);
        assert!(largest > rms, "seed {seed}: largest difference {largest:e} m vs rms {rms:e} m");
        assert!(correlation.abs() < 0.3, "seed {seed}: correlation {correlation} with seed 1");
        // Same variance: only the phases depend on the seed.
        assert!((other.variance() / rail.variance() - 1.0).abs() < 1e-14);
    }
}

/// See `the_same_seed_gives_the_same_rail_bit_for_bit_and_other_seeds_another`.
const PINNED_FIRST_PHASE_BITS: u64 = 0x400b_14d2_805f_ebec;

#[test]
fn nothing_outside_the_band() {
    // One whole period sampled M times: its discrete Fourier transform holds the components on
    // their own bins, so the power on every other bin is what lies outside [2π/λ_max, 2π/λ_min].
    // At the table's points (M = N) that is round-off; at M = 3N/4 points (spacing 4h/3, so the
    // samples fall at 0, 1/3 and 2/3 of the cells) the interpolation's error shows up there too.
    eprintln!("power outside the band, relative to the variance (one whole period, DFT):");
    let narrow = IrregularityParameters { min_wavelength: 10.0, max_wavelength: 20.0, ..parameters(Spectrum::GermanHigh, 6) };
    for (name, p) in [
        ("germanHigh 1–120 m", parameters(Spectrum::GermanHigh, 6)),
        ("germanHigh 10–20 m", narrow),
        ("fra 6 1–120 m", parameters(Spectrum::Fra, 6)),
    ] {
        let rail = TrackIrregularity::new(&p).unwrap();
        let (h, period) = (rail.spacing().unwrap(), rail.period().unwrap());
        let n = (period / h) as usize;
        let components = rail.components();
        let (first, last) = (components[0], components[components.len() - 1]);
        let step = 2.0 * PI / period;
        let (low, high) = (2.0 * PI / p.max_wavelength, 2.0 * PI / p.min_wavelength);
        assert!(first.wavenumber >= low && first.wavenumber - step < low, "{name}: first component {} rad/m", first.wavenumber);
        assert!(last.wavenumber <= high && last.wavenumber + step > high, "{name}: last component {} rad/m", last.wavenumber);
        let bins: std::collections::HashSet<usize> = components.iter().map(|c| (c.wavenumber / step).round() as usize).collect();
        let bound = 2.0 * rail.interpolation_error_bound() / rail.variance().sqrt();
        for samples in [n, 3 * n / 4] {
            let spacing = period / samples as f64;
            let mut buffer: Vec<Complex<f64>> = (0..samples).map(|j| Complex::new(rail.at(j as f64 * spacing), 0.0)).collect();
            FftPlanner::new().plan_fft_forward(samples).process(&mut buffer);
            // One-sided power per bin: 2 |X_k|²/M² for 0 < k < M/2, |X_0|²/M² for the mean.
            let power = |k: usize| if k == 0 { buffer[0].norm_sqr() } else { 2.0 * buffer[k].norm_sqr() } / (samples as f64).powi(2);
            let inside: f64 = (0..samples / 2).filter(|k| bins.contains(k)).map(power).sum();
            let outside: f64 = (0..samples / 2).filter(|k| !bins.contains(k)).map(power).sum();
            let fraction = outside / rail.variance();
            eprintln!(
                "{name:>20}, {samples} samples: outside {fraction:.1e}; on the components {:+.1e} (relative)",
                inside / rail.variance() - 1.0
            );
            let (inside_tolerance, outside_limit) = if samples == n { (1e-12, 1e-24) } else { (bound, bound * bound) };
            assert!(
                (inside / rail.variance() - 1.0).abs() < inside_tolerance,
                "{name}: power on the components {inside:e} vs {:e}",
                rail.variance()
            );
            assert!(fraction < outside_limit, "{name}: {fraction:e} of the power outside the band");
        }
    }
}

#[test]
fn the_period_wraps_without_a_jump_and_every_x_is_valid() {
    let rail = TrackIrregularity::new(&parameters(Spectrum::GermanHigh, 6)).unwrap();
    let (h, period) = (rail.spacing().unwrap(), rail.period().unwrap());
    assert_eq!(period, 4096.0);
    // Exactly periodic: x + k L_p gives the same bits (x on a dyadic grid, so x + k L_p is exact).
    for j in -3000..3000 {
        let x = j as f64 * 0.0078125 + 0.001953125;
        for k in [-3.0, -1.0, 1.0, 2.0, 100.0] {
            assert_eq!(rail.at(x + k * period).to_bits(), rail.at(x).to_bits(), "x = {x}, {k} periods on");
        }
    }
    // Across the wrap the value and the slope are continuous: the jump over 2δ is the slope's
    // share, and the largest second difference across the wrap is no larger than inside.
    let delta = 1e-9;
    for edge in [0.0, period, -period, 5.0 * period] {
        let jump = rail.at(edge + delta) - rail.at(edge - delta);
        assert!(
            (jump - 2.0 * delta * rail.slope_at(edge)).abs() < 1e-3 * delta * rail.slope_at(edge).abs().max(1e-6),
            "at {edge}: jump {jump:e}"
        );
        let slope_jump = rail.slope_at(edge + delta) - rail.slope_at(edge - delta);
        assert!(slope_jump.abs() < 1e-6 * rail.slope_at(edge).abs().max(1e-6), "at {edge}: slope jump {slope_jump:e}");
    }
    let second = |x: f64| (rail.at(x + h) - 2.0 * rail.at(x) + rail.at(x - h)).abs();
    let largest_inside = (1..(period / h) as usize - 1).map(|j| second(j as f64 * h)).fold(0.0, f64::max);
    assert!(second(period) <= largest_inside && second(0.0) <= largest_inside);
    // Far out, negative or beyond the period, it is the sum of cosines there.
    let bound = rail.interpolation_error_bound() + 1e-15;
    for x in [-1e6 - 0.3, -4096.3, -0.01, 4095.99, 4096.01, 12_345.678, 1e6 + 0.7, 1e9 + 0.123] {
        let error = (rail.at(x) - rail.sum_of_cosines(x)).abs();
        // Far out, cos(Ω x + φ) itself loses digits (|Ω x| ~ 10⁹ at 1e9 m): allow its round-off.
        let cosine_round_off = 1e-16 * x.abs() * 2.0 * PI * rail.variance().sqrt();
        assert!(error <= bound + cosine_round_off, "x = {x}: error {error:e} m");
    }
    assert!(rail.at(f64::NAN).is_nan() && rail.at(f64::INFINITY).is_nan());
    assert!(rail.at(1e300).is_finite() && rail.at(-1e300).is_finite());
}

#[test]
fn interpolation_error_is_within_its_bound() {
    eprintln!("cubic Hermite table against the exact sum of cosines, 4000 points off the grid:");
    for (name, p) in cases().into_iter().chain([(
        "germanHigh 0.1–50 m",
        IrregularityParameters { min_wavelength: 0.1, max_wavelength: 50.0, ..parameters(Spectrum::GermanHigh, 6) },
    )]) {
        let rail = TrackIrregularity::new(&p).unwrap();
        let period = rail.period().unwrap();
        let mut largest = 0.0f64;
        let mut squares = 0.0;
        let m = 4000;
        for j in 0..m {
            // An irrational step: points fall everywhere inside the cells.
            let x = (j as f64 * 0.618_033_988_749_895 * 1.37).rem_euclid(1.0) * period;
            let error = rail.at(x) - rail.sum_of_cosines(x);
            largest = largest.max(error.abs());
            squares += error * error;
        }
        let rms = rail.variance().sqrt();
        let bound = rail.interpolation_error_bound();
        eprintln!(
            "{name:>20}: h = {} m, period {} m, {} cosines; largest error {largest:.2e} m, rms {:.2e} m; bound {bound:.2e} m; rms of r {:.3e} m",
            rail.spacing().unwrap(),
            period,
            rail.components().len(),
            (squares / m as f64).sqrt(),
            rms
        );
        assert!(largest <= bound + 1e-15, "{name}: {largest:e} m beyond the bound {bound:e} m");
        assert!(bound < 1e-4 * rms, "{name}: bound {bound:e} m vs rms {rms:e} m");
        assert!((squares / m as f64).sqrt() < 1e-6 * rms, "{name}: rms error vs rms {rms:e} m");
    }
}

#[test]
fn scale_multiplies_the_amplitude_and_none_is_zero() {
    let p = parameters(Spectrum::Fra, 6);
    let (one, two) = (TrackIrregularity::new(&p).unwrap(), TrackIrregularity::new(&IrregularityParameters { scale: 2.0, ..p }).unwrap());
    let three = TrackIrregularity::new(&IrregularityParameters { scale: 3.0, ..p }).unwrap();
    for j in 0..5000 {
        let x = j as f64 * 0.77 - 1000.0;
        assert_eq!(two.at(x), 2.0 * one.at(x), "scale 2 is exact (a power of two)");
        assert!((three.at(x) - 3.0 * one.at(x)).abs() <= 1e-12 * one.variance().sqrt());
    }
    assert!((three.variance() / one.variance() - 9.0).abs() < 1e-12);
    for p in [IrregularityParameters::default(), IrregularityParameters { scale: 0.0, ..p }] {
        let rail = TrackIrregularity::new(&p).unwrap();
        assert!(rail.is_zero() && rail.period().is_none());
        assert!((0..1000).all(|j| rail.at(j as f64 * 3.3 - 50.0) == 0.0));
    }
}

#[test]
fn fra_classes_order_and_scale_with_their_roughness() {
    // S ∝ A_v: class 1 roughest, class 6 smoothest; the variance ratio is the A_v ratio.
    let variance = |class| band_integral(&parameters(Spectrum::Fra, class));
    let av = [1.2107, 1.0181, 0.6816, 0.5376, 0.2095, 0.0339];
    for class in 1..6 {
        assert!(variance(class) > variance(class + 1));
        let ratio = variance(class) / variance(6);
        assert!((ratio - av[class as usize - 1] / av[5]).abs() < 1e-9 * ratio);
    }
    // FRA class 6 over 1–120 m: rms by hand, ∫ k A_v Ω_c²/(Ω²(Ω²+Ω_c²)) dΩ = k A_v [−1/Ω − atan(Ω/Ω_c)/Ω_c].
    let (k, a, c) = (0.25, 0.0339e-4, 0.8245);
    let antiderivative = |w: f64| k * a * (-1.0 / w - (w / c).atan() / c);
    let closed = antiderivative(2.0 * PI) - antiderivative(2.0 * PI / 120.0);
    let rail = TrackIrregularity::new(&parameters(Spectrum::Fra, 6)).unwrap();
    assert!((rail.variance() / closed - 1.0).abs() < 1e-9, "{:e} vs closed form {closed:e}", rail.variance());
}

fn refused(p: &IrregularityParameters) -> ParameterError {
    // Compared as text: a refused NaN is not equal to itself.
    let error = p.validate().expect_err("refused");
    assert_eq!(TrackIrregularity::new(p).err().map(|e| e.to_string()), Some(error.to_string()));
    let whole = Parameters { irregularity: *p, ..Parameters::default() };
    assert_eq!(whole.validate().err().map(|e| e.to_string()), Some(error.to_string()), "Parameters::validate checks the irregularity");
    error
}

fn name_of(e: &ParameterError) -> &'static str {
    match e {
        ParameterError::OutOfRange { name, .. } | ParameterError::Mesh { name, .. } | ParameterError::Unsupported { name, .. } => name,
    }
}

#[test]
fn bad_parameters_are_refused_with_their_name() {
    let good = parameters(Spectrum::GermanHigh, 6);
    let cases: Vec<(IrregularityParameters, &str)> = vec![
        (IrregularityParameters { min_wavelength: 120.0, ..good }, "irregularity.minWavelength"),
        (IrregularityParameters { min_wavelength: 200.0, ..good }, "irregularity.minWavelength"),
        (IrregularityParameters { min_wavelength: 0.0, ..good }, "irregularity.minWavelength"),
        (IrregularityParameters { min_wavelength: -1.0, ..good }, "irregularity.minWavelength"),
        (IrregularityParameters { min_wavelength: f64::NAN, ..good }, "irregularity.minWavelength"),
        (IrregularityParameters { max_wavelength: f64::INFINITY, ..good }, "irregularity.maxWavelength"),
        (IrregularityParameters { max_wavelength: -5.0, ..good }, "irregularity.maxWavelength"),
        (IrregularityParameters { max_wavelength: 0.0, ..good }, "irregularity.maxWavelength"),
        (IrregularityParameters { fra_class: 0, ..good }, "irregularity.fraClass"),
        (IrregularityParameters { fra_class: 7, spectrum: Spectrum::Fra, ..good }, "irregularity.fraClass"),
        (IrregularityParameters { scale: -0.1, ..good }, "irregularity.scale"),
        (IrregularityParameters { scale: f64::NAN, ..good }, "irregularity.scale"),
        (IrregularityParameters { scale: f64::INFINITY, ..good }, "irregularity.scale"),
        // A band too wide for the table (λ_max/λ_min = 10⁶).
        (IrregularityParameters { min_wavelength: 1e-3, max_wavelength: 1e3, ..good }, "irregularity.maxWavelength"),
        (IrregularityParameters { max_wavelength: 1e7, ..good }, "irregularity.maxWavelength"),
    ];
    for (p, name) in cases {
        let error = refused(&p);
        assert_eq!(name_of(&error), name, "{p:?}: {error}");
        assert!(error.to_string().contains(name), "{error}");
    }
    // Every refusal is about the parameters, not the spectrum: a bad band is refused with None too.
    let error = refused(&IrregularityParameters { min_wavelength: 5.0, max_wavelength: 2.0, ..Default::default() });
    assert_eq!(name_of(&error), "irregularity.minWavelength");
    // Narrow and short bands inside the limits are accepted.
    for (min, max) in [(100.0, 101.0), (0.05, 2.0), (30.0, 300.0)] {
        let rail = TrackIrregularity::new(&IrregularityParameters { min_wavelength: min, max_wavelength: max, ..good }).unwrap();
        assert!(rail.components().len() >= 32, "{min}–{max} m: {} components", rail.components().len());
    }
}

#[test]
fn parameters_come_through_the_variables_table_and_serde() {
    let set = |p: &mut Parameters, name: &str, value: Value| {
        let row = variables::by_name(name).unwrap_or_else(|| panic!("{name} in the table"));
        assert!(matches!(row.access, Access::Parameter { .. }), "{name} is a parameter");
        row.write(p, &mut wheelrail::Inputs::default(), value)
    };
    let mut p = Parameters::default();
    assert_eq!(p.irregularity, IrregularityParameters::default());
    set(&mut p, "irregularity.spectrum", Value::Integer(4)).unwrap();
    set(&mut p, "irregularity.fraClass", Value::Integer(3)).unwrap();
    set(&mut p, "irregularity.seed", Value::Integer(-42)).unwrap();
    set(&mut p, "irregularity.minWavelength", Value::Real(2.0)).unwrap();
    set(&mut p, "irregularity.maxWavelength", Value::Real(70.0)).unwrap();
    set(&mut p, "irregularity.scale", Value::Real(0.5)).unwrap();
    let expected =
        IrregularityParameters { spectrum: Spectrum::Fra, fra_class: 3, seed: -42, min_wavelength: 2.0, max_wavelength: 70.0, scale: 0.5 };
    assert_eq!(p.irregularity, expected);
    assert!(p.validate().is_ok());
    let e = set(&mut p, "irregularity.spectrum", Value::Integer(5)).unwrap_err();
    assert!(e.contains("irregularity.spectrum"), "{e}");
    for (name, vr) in [
        ("irregularity.spectrum", 33),
        ("irregularity.fraClass", 34),
        ("irregularity.seed", 35),
        ("irregularity.minWavelength", 36),
        ("irregularity.maxWavelength", 37),
        ("irregularity.scale", 38),
    ] {
        assert_eq!(variables::by_name(name).unwrap().value_reference, vr, "{name}");
    }

    let json = r#"{"irregularity": {"spectrum": "GermanHigh", "minWavelength": 2.0, "seed": 7}}"#;
    let parsed: Parameters = serde_json::from_str(json).unwrap();
    assert_eq!(
        parsed.irregularity,
        IrregularityParameters { spectrum: Spectrum::GermanHigh, min_wavelength: 2.0, seed: 7, ..Default::default() }
    );
    let round_trip: IrregularityParameters = serde_json::from_str(&serde_json::to_string(&expected).unwrap()).unwrap();
    assert_eq!(round_trip, expected);
    assert!(serde_json::to_string(&expected).unwrap().contains("\"fraClass\":3"));
}

/// `wheelrail irregularity` writes what the library's `TrackIrregularity::at` gives, bit for
/// bit: the CLI prints reals in Rust's shortest round-trip form, so each parsed value must be
/// the library's f64 at the parsed distance, and the distances must be j·DX (and L at the end).
#[test]
fn the_cli_writes_the_librarys_values_bit_for_bit() {
    let runs: [(&[&str], IrregularityParameters, f64, f64); 4] = [
        (&["--set", "irregularity.spectrum=germanLow"], parameters(Spectrum::GermanLow, 6), 3000.0, 0.25),
        (
            &["--set", "irregularity.spectrum=germanHigh", "--set", "irregularity.seed=-17"],
            IrregularityParameters { seed: -17, ..parameters(Spectrum::GermanHigh, 6) },
            3000.0,
            0.25,
        ),
        (&["--set", "irregularity.spectrum=fra", "--set", "irregularity.fraClass=6"], parameters(Spectrum::Fra, 6), 3000.0, 0.25),
        // A step that is not a binary fraction, a length that is not a multiple of it, a
        // narrower band and a scale: the last row is at L itself.
        (
            &[
                "--set",
                "irregularity.spectrum=3",
                "--set",
                "irregularity.seed=99",
                "--set",
                "irregularity.minWavelength=2.5",
                "--set",
                "irregularity.maxWavelength=70",
                "--set",
                "irregularity.scale=0.7",
            ],
            IrregularityParameters {
                seed: 99,
                min_wavelength: 2.5,
                max_wavelength: 70.0,
                scale: 0.7,
                ..parameters(Spectrum::GermanHigh, 6)
            },
            1234.567,
            0.1,
        ),
    ];
    for (sets, p, length, step) in runs {
        let (length_text, step_text) = (length.to_string(), step.to_string());
        let mut args = vec!["irregularity", "--length", &length_text, "--step", &step_text];
        args.extend_from_slice(sets);
        let output = std::process::Command::new(env!("CARGO_BIN_EXE_wheelrail")).args(&args).output().expect("the wheelrail binary runs");
        assert!(output.status.success(), "{args:?}: {}", String::from_utf8_lossy(&output.stderr));
        let text = String::from_utf8(output.stdout).unwrap();
        let mut lines = text.lines();
        assert_eq!(lines.next(), Some("distance,irregularity"));
        let rail = TrackIrregularity::new(&p).unwrap();
        let full = (length / step).floor() as usize;
        let mut rows = 0;
        let mut largest: f64 = 0.0;
        for (j, line) in lines.enumerate() {
            let (x, r) = line.split_once(',').unwrap();
            let (x, r): (f64, f64) = (x.parse().unwrap(), r.parse().unwrap());
            let expected_x = if j <= full { j as f64 * step } else { length };
            assert_eq!(x.to_bits(), expected_x.to_bits(), "{args:?}: row {j}: distance {x} != {expected_x}");
            assert_eq!(r.to_bits(), rail.at(x).to_bits(), "{args:?}: row {j} at {x} m: CLI {r:e} != library {:e}", rail.at(x));
            largest = largest.max(r.abs());
            rows += 1;
        }
        let expected_rows = full + 1 + usize::from((length / step).fract() != 0.0);
        assert_eq!(rows, expected_rows, "{args:?}: rows");
        assert!(largest > 1e-4, "{args:?}: a real rail, not zeros (largest {largest:e} m)");
        eprintln!("cli == library bit for bit: {rows} rows, {args:?}");
    }
}

// ---------------------------------------------------------------------------------------------
// The cross-level and the two rails (SPEC §9): z_left = z_v + b θ, z_right = z_v − b θ.
//
// `cargo test --release --test irregularity cross_level -- --nocapture --test-threads 1` prints
// the measured figures.

/// FNV-1a over 64-bit words: a fingerprint of a sequence of f64 bit patterns.
fn fingerprint(words: impl Iterator<Item = u64>) -> u64 {
    words.fold(0xcbf2_9ce4_8422_2325, |hash, word| (hash ^ word).wrapping_mul(0x0000_0100_0000_01b3))
}

/// Distances where the vertical profile is compared: 60 000 points from −1000 m, every
/// 0.0913 m (not a binary fraction: everywhere inside the cells, across 0 and beyond 4096 m).
fn probe_points() -> impl Iterator<Item = f64> {
    (0..60_000).map(|j| -1000.0 + j as f64 * 0.0913)
}

/// The vertical profiles of three parameter sets, fingerprinted with the code before the
/// cross-level was added (commit 104b993): the components' (Ω_k, a_k, φ_k) bits, and the values
/// and slopes at `probe_points`.
const PINNED_VERTICAL: [(i32, Spectrum, u64, u64, u64); 3] = [
    (1, Spectrum::GermanHigh, 0x926a_1c5e_1cde_9732, 0x39ad_d879_94c9_50b3, 0x0b45_e859_7bcb_a891),
    (-17, Spectrum::GermanLow, 0xdf81_d6eb_8d47_33dd, 0xd5ad_f1e7_0e85_3297, 0x635f_f0a7_a65e_8315),
    (5, Spectrum::Fra, 0x51be_946d_d3c0_ac9c, 0x785e_04f8_fe7a_547d, 0x6953_fbfb_62d5_680c),
];

#[test]
fn cross_level_leaves_the_vertical_profile_bit_for_bit() {
    for (seed, spectrum, components, values, slopes) in PINNED_VERTICAL {
        let p = IrregularityParameters { seed, spectrum, ..Default::default() };
        let vertical = TrackIrregularity::new(&p).unwrap();
        // The components are integer arithmetic (phases), exact products (Ω_k = k·2π/L_p) and
        // IEEE-exact +, ×, √ (the cell integrals): the same bits on every platform.
        let found =
            fingerprint(vertical.components().iter().flat_map(|c| [c.wavenumber.to_bits(), c.amplitude.to_bits(), c.phase.to_bits()]));
        assert_eq!(found, components, "seed {seed} {spectrum:?}: the vertical components changed");
        // The table also goes through the system's sin/cos and the FFT's twiddles (the module
        // docs: the same bits on one platform, round-off across platforms): pinned where the
        // fingerprints were taken.
        if cfg!(all(target_os = "linux", target_arch = "x86_64")) {
            assert_eq!(fingerprint(probe_points().map(|x| vertical.at(x).to_bits())), values, "seed {seed} {spectrum:?}: values changed");
            assert_eq!(
                fingerprint(probe_points().map(|x| vertical.slope_at(x).to_bits())),
                slopes,
                "seed {seed} {spectrum:?}: slopes changed"
            );
        }
        // The two rails' vertical profile is that realisation, with the cross-level or without.
        for cross_level in [true, false] {
            let rails = TrackProfiles::new(&p, cross_level).unwrap();
            assert!(
                probe_points().all(|x| rails.vertical_at(x).to_bits() == vertical.at(x).to_bits()),
                "seed {seed} {spectrum:?}, cross_level {cross_level}"
            );
            // And the rails' mean is z_v to round-off (b θ is added and taken away).
            let rms = vertical.variance().sqrt();
            assert!(probe_points()
                .step_by(7)
                .all(|x| (0.5 * (rails.left_at(x) + rails.right_at(x)) - vertical.at(x)).abs() <= 1e-15 * rms));
        }
    }
}

#[test]
fn cross_level_phases_follow_the_documented_second_stream() {
    // ψ_k = 2π (next_u64 >> 11) 2⁻⁵³ from PCG-64 at the documented state and stream, in
    // increasing k: every phase of seeds 1 and −17, redrawn here.
    for seed in [1, -17] {
        let p = IrregularityParameters { seed, ..parameters(Spectrum::GermanHigh, 6) };
        let theta = TrackIrregularity::cross_level(&p).unwrap();
        let mut rng = Pcg64::new(0x853c_49e6_748f_ea9b ^ u128::from(seed as u32), 0x9e37_79b9_7f4a_7c15_f39c_c060_5ced_c835);
        for c in theta.components() {
            let u = (rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64;
            assert_eq!(c.phase.to_bits(), (2.0 * PI * u).to_bits(), "seed {seed}: Ω = {} rad/m", c.wavenumber);
        }
        // The same wavenumbers as the vertical profile: the same band and discretisation.
        let vertical = TrackIrregularity::new(&p).unwrap();
        assert_eq!(theta.period(), vertical.period());
        assert_eq!(theta.spacing(), vertical.spacing());
        assert!(theta.components().iter().zip(vertical.components()).all(|(a, b)| a.wavenumber == b.wavenumber));
        assert_eq!(theta.components().len(), vertical.components().len());
    }
}

#[test]
fn cross_level_psd_by_hand() {
    // German high at Ω = 1 rad/m, b = 0.75 m: (A_v/b²) Ω_c² / ((1 + Ω_r²)(1 + Ω_c²)(1 + Ω_s²)).
    let expected =
        1.080e-6 / 0.5625 * 0.8246f64.powi(2) / ((1.0 + 0.0206f64.powi(2)) * (1.0 + 0.8246f64.powi(2)) * (1.0 + 0.4380f64.powi(2)));
    assert!((cross_level_psd(Spectrum::GermanHigh, 1.0, 0.75) / expected - 1.0).abs() < 1e-14);
    assert_eq!(HALF_GAUGE, 0.75);
    assert_eq!(GERMAN_CROSS_LEVEL_CORNER, 0.4380);
    // Low / high: the ratio of A_v; b² S_θ independent of b; S_θ/S = Ω²/(b²(Ω² + Ω_s²)).
    for omega in [0.06, 0.3, 1.0, 5.0] {
        let (low, high) = (cross_level_psd(Spectrum::GermanLow, omega, 0.75), cross_level_psd(Spectrum::GermanHigh, omega, 0.75));
        assert!((high / low - GERMAN_HIGH_AV / GERMAN_LOW_AV).abs() < 1e-12);
        assert!((cross_level_psd(Spectrum::GermanHigh, omega, 0.7175) * 0.7175f64.powi(2) / (high * 0.5625) - 1.0).abs() < 1e-14);
        let ratio = omega * omega / (0.5625 * (omega * omega + 0.4380f64.powi(2)));
        assert!((high / psd(Spectrum::GermanHigh, 6, omega) / ratio - 1.0).abs() < 1e-14);
    }
    // No cross-level: none, and FRA (no cited constants).
    assert!(!has_cross_level(Spectrum::Fra) && !has_cross_level(Spectrum::None));
    assert!(has_cross_level(Spectrum::GermanLow) && has_cross_level(Spectrum::GermanHigh));
    assert_eq!(cross_level_psd(Spectrum::Fra, 1.0, 0.75), 0.0);
    assert_eq!(cross_level_psd(Spectrum::None, 1.0, 0.75), 0.0);
}

/// The rails' height difference z_left − z_right = 2 b θ of a 3 km realisation, sampled as the
/// vertical spectrum test samples r.
fn rail_difference(p: &IrregularityParameters) -> Vec<f64> {
    let rails = TrackProfiles::new(p, true).unwrap();
    let n = (RECORD_LENGTH / RECORD_SPACING) as usize;
    (0..n).map(|j| j as f64 * RECORD_SPACING).map(|x| rails.left_at(x) - rails.right_at(x)).collect()
}

fn difference_errors(p: &IrregularityParameters) -> Vec<f64> {
    let b = HALF_GAUGE;
    octave_errors(&rail_difference(p), |omega| p.scale * p.scale * 4.0 * b * b * cross_level_psd(p.spectrum, omega, b))
}

#[test]
fn cross_level_rail_difference_follows_4_b2_s_theta_in_every_octave_band() {
    eprintln!("Welch PSD of z_left − z_right, 3 km (band 1–120 m) against 4 b² S_θ, band-averaged, error in dB:");
    eprintln!("{:>20} {}", "spectrum", OCTAVES.map(|(s, l)| format!("{s:>5}-{l:<3} m")).join(" "));
    let mut worst = 0.0f64;
    for (name, p) in [
        ("germanHigh seed 1", parameters(Spectrum::GermanHigh, 6)),
        ("germanLow seed 1", parameters(Spectrum::GermanLow, 6)),
        ("germanHigh seed -17", IrregularityParameters { seed: -17, ..parameters(Spectrum::GermanHigh, 6) }),
    ] {
        let errors = difference_errors(&p);
        eprintln!("{name:>20} {}", errors.iter().map(|e| format!("{e:>+9.2} dB")).collect::<Vec<_>>().join(" "));
        for (&error, band) in errors.iter().zip(OCTAVES) {
            assert!(error.abs() <= 1.5, "{name}: octave {band:?} m is {error:+.2} dB off 4b²S_θ");
            worst = worst.max(error.abs());
        }
    }
    eprintln!("worst |error| {worst:.2} dB (limit 1.5 dB)");
    // The scatter over seeds 1–20 of germanHigh, for scale.
    let mut scatter = [0.0f64; 5];
    for seed in 1..=20 {
        let errors = difference_errors(&IrregularityParameters { seed, ..parameters(Spectrum::GermanHigh, 6) });
        for (w, e) in scatter.iter_mut().zip(&errors) {
            *w = w.max(e.abs());
        }
        assert!(errors.iter().all(|e| e.abs() <= 2.5), "seed {seed}: {errors:?}");
    }
    eprintln!("germanHigh seeds 1–20, worst |error| per octave 2-4…32-64 m: {} dB", scatter.map(|w| format!("{w:.2}")).join(", "));
}

/// ∫ S_θ dΩ over [from, to] [rad²] in closed form: with u = Ω², Ω² /((u + r²)(u + c²)(u + s²))
/// = Σ_i α_i/(u + p_i), α_i = −p_i / Π_{j≠i}(p_j − p_i), and ∫ dΩ/(Ω² + p) = atan(Ω/√p)/√p.
fn cross_level_closed_form(av: f64, from: f64, to: f64) -> f64 {
    let b = HALF_GAUGE;
    let poles = [GERMAN_ROLL_OFF.powi(2), GERMAN_CUTOFF.powi(2), GERMAN_CROSS_LEVEL_CORNER.powi(2)];
    let mut sum = 0.0;
    for (i, &p) in poles.iter().enumerate() {
        let others: f64 = poles.iter().enumerate().filter(|&(j, _)| j != i).map(|(_, &q)| q - p).product();
        let alpha = -p / others;
        let root = p.sqrt();
        sum += alpha * ((to / root).atan() - (from / root).atan()) / root;
    }
    av / (b * b) * GERMAN_CUTOFF.powi(2) * sum
}

#[test]
fn cross_level_variance_is_the_integral_of_s_theta_over_the_band() {
    eprintln!("variance of θ [rad²] against ∫ S_θ dΩ over the band (closed form by partial fractions):");
    let narrow = IrregularityParameters { min_wavelength: 10.0, max_wavelength: 20.0, scale: 0.5, ..parameters(Spectrum::GermanHigh, 6) };
    for (name, p, av) in [
        ("germanHigh 1–120 m", parameters(Spectrum::GermanHigh, 6), GERMAN_HIGH_AV),
        ("germanLow 1–120 m", parameters(Spectrum::GermanLow, 6), GERMAN_LOW_AV),
        ("germanHigh 10–20 m ×0.5", narrow, GERMAN_HIGH_AV),
    ] {
        let theta = TrackIrregularity::cross_level(&p).unwrap();
        let (low, high) = (2.0 * PI / p.max_wavelength, 2.0 * PI / p.min_wavelength);
        let expected = p.scale * p.scale * cross_level_closed_form(av, low, high);
        // The closed form against Simpson in ln Ω of the library's S_θ.
        let n = 20_000;
        let (a, z) = (low.ln(), high.ln());
        let step = (z - a) / n as f64;
        let f = |u: f64| u.exp() * cross_level_psd(p.spectrum, u.exp(), HALF_GAUGE);
        let simpson = p.scale * p.scale * step / 3.0
            * (f(a) + f(z) + (1..n).map(|i| f(a + i as f64 * step) * if i % 2 == 1 { 4.0 } else { 2.0 }).sum::<f64>());
        assert!((simpson / expected - 1.0).abs() < 1e-9, "{name}: Simpson {simpson:e} vs closed form {expected:e}");
        // Σ b_k²/2: the cells' Gauss–Legendre integrals add up to the band's.
        let sum = theta.variance();
        assert!((sum / expected - 1.0).abs() < 1e-9, "{name}: Σb²/2 = {sum:e} vs {expected:e}");
        // One whole period at the table's points: exactly Σ b_k²/2 (discrete orthogonality).
        let (h, period) = (theta.spacing().unwrap(), theta.period().unwrap());
        let points = (period / h) as usize;
        let at_grid = sample_variance(&record(&theta, h, points));
        assert!((at_grid / expected - 1.0).abs() < 1e-9, "{name}: at the grid {at_grid:e} vs {expected:e}");
        // Between the points the interpolation adds at most its error bound.
        let between: Vec<f64> = (0..points).map(|j| theta.at((j as f64 + 0.37) * h)).collect();
        let off_grid = sample_variance(&between);
        let tolerance = 2.0 * theta.interpolation_error_bound() / expected.sqrt() + 1e-12;
        assert!((off_grid / expected - 1.0).abs() < tolerance, "{name}: off the grid {off_grid:e} vs {expected:e}");
        eprintln!(
            "{name:>24}: ∫S_θ dΩ {expected:.6e} rad² (rms θ {:.3e} rad, rms bθ {:.3} mm); Simpson {:+.1e}, Σb²/2 {:+.1e}, full period at the grid {:+.1e}, off the grid {:+.1e} (relative); interpolation bound {:.1e} rad",
            expected.sqrt(),
            HALF_GAUGE * expected.sqrt() * 1e3,
            simpson / expected - 1.0,
            sum / expected - 1.0,
            at_grid / expected - 1.0,
            off_grid / expected - 1.0,
            theta.interpolation_error_bound()
        );
    }
}

#[test]
fn without_cross_level_both_rails_are_the_vertical_profile_exactly() {
    let xs: Vec<f64> = (0..30_000).map(|j| -5000.0 + j as f64 * 0.3917).chain([0.0, -0.0, 4096.0, 1e12, f64::NAN]).collect();
    let same = |a: f64, b: f64| a.to_bits() == b.to_bits();
    for (name, p, cross_level) in [
        ("germanHigh, crossLevel false", parameters(Spectrum::GermanHigh, 6), false),
        ("germanLow seed 9, crossLevel false", IrregularityParameters { seed: 9, ..parameters(Spectrum::GermanLow, 6) }, false),
        ("fra 4, crossLevel true (no FRA cross-level)", parameters(Spectrum::Fra, 4), true),
        ("none, crossLevel true", IrregularityParameters::default(), true),
        ("germanHigh scale 0, crossLevel true", IrregularityParameters { scale: 0.0, ..parameters(Spectrum::GermanHigh, 6) }, true),
    ] {
        let rails = TrackProfiles::new(&p, cross_level).unwrap();
        let vertical = TrackIrregularity::new(&p).unwrap();
        assert!(!rails.has_cross_level() && rails.cross_level().is_zero(), "{name}");
        for &x in &xs {
            let z = vertical.at(x);
            assert!(same(rails.left_at(x), z) && same(rails.right_at(x), z) && same(rails.vertical_at(x), z), "{name}: x = {x}");
            assert_eq!(rails.cross_level_at(x), 0.0, "{name}: x = {x}");
        }
    }
    // The flag matters: with it, the rails differ by a cross-level of the expected size.
    let p = parameters(Spectrum::GermanHigh, 6);
    let rails = TrackProfiles::new(&p, true).unwrap();
    assert!(rails.has_cross_level() && rails.half_gauge() == HALF_GAUGE);
    let rms = (xs[..30_000].iter().map(|&x| (rails.left_at(x) - rails.right_at(x)).powi(2)).sum::<f64>() / 30_000.0).sqrt();
    let expected = 2.0 * HALF_GAUGE * rails.cross_level().variance().sqrt();
    assert!((rms / expected - 1.0).abs() < 0.2, "rms of z_left − z_right {rms:e} m vs 2b·rms θ {expected:e} m");
    for &x in &xs[..1000] {
        let (z, t) = (rails.vertical_at(x), rails.cross_level_at(x));
        assert!(same(rails.left_at(x), z + HALF_GAUGE * t) && same(rails.right_at(x), z - HALF_GAUGE * t), "x = {x}");
    }
    assert!(TrackProfiles::default().left_at(3.0) == 0.0 && TrackProfiles::none().right_at(-3.0) == 0.0);
    // Bad parameters are refused as the vertical profile refuses them.
    let bad = IrregularityParameters { min_wavelength: -1.0, ..p };
    for cross_level in [true, false] {
        let error = TrackProfiles::new(&bad, cross_level).err().map(|e| e.to_string());
        assert_eq!(error, Some(bad.validate().unwrap_err().to_string()));
    }
    assert_eq!(TrackIrregularity::cross_level(&bad).err().map(|e| e.to_string()), Some(bad.validate().unwrap_err().to_string()));
}

/// Normalised cross-correlation at lag 0 of two records (each with its mean removed).
fn correlation(a: &[f64], b: &[f64]) -> f64 {
    let (ma, mb) = (a.iter().sum::<f64>() / a.len() as f64, b.iter().sum::<f64>() / b.len() as f64);
    let (mut ab, mut aa, mut bb) = (0.0, 0.0, 0.0);
    for (x, y) in a.iter().zip(b) {
        ab += (x - ma) * (y - mb);
        aa += (x - ma) * (x - ma);
        bb += (y - mb) * (y - mb);
    }
    ab / (aa * bb).sqrt()
}

#[test]
fn cross_level_and_vertical_profile_are_uncorrelated() {
    // Independent phases: the sample correlation ρ̂ of z_v and θ over a record of length L has
    // mean 0 and, for two independent Gaussian processes, variance
    //     σ_ρ² ≈ π ∫ S S_θ dΩ / (L σ_z² σ_θ²)
    // (Bartlett: (1/L) ∫ ρ_z(τ) ρ_θ(τ) dτ). On the components, π ∫ S S_θ dΩ = (L_p/8) Σ a_k² b_k²
    // (a_k² = 2 S ΔΩ, ΔΩ = 2π/L_p). Both spectra are red (z_v ∝ Ω⁻² down to the band's 120 m),
    // so 3 km holds few independent samples and σ_ρ is 0.047: the bound 0.1 is 2.1 σ_ρ (seed 1
    // gives 0.013; about one seed in 30 exceeds 0.1),
    // while phases shared with z_v would give Σ a_k b_k / (2 σ_z σ_θ), far above it.
    let n = (RECORD_LENGTH / RECORD_SPACING) as usize;
    let predicted = |p: &IrregularityParameters| {
        let (z, t) = (TrackIrregularity::new(p).unwrap(), TrackIrregularity::cross_level(p).unwrap());
        let period = z.period().unwrap();
        let cross: f64 = z.components().iter().zip(t.components()).map(|(a, b)| (a.amplitude * b.amplitude).powi(2)).sum();
        let shared: f64 = z.components().iter().zip(t.components()).map(|(a, b)| a.amplitude * b.amplitude).sum::<f64>() / 2.0;
        let norm = (z.variance() * t.variance()).sqrt();
        ((period / 8.0 * cross / RECORD_LENGTH).sqrt() / norm, shared / norm)
    };
    let measured = |p: &IrregularityParameters| {
        let rails = TrackProfiles::new(p, true).unwrap();
        let xs: Vec<f64> = (0..n).map(|j| j as f64 * RECORD_SPACING).collect();
        let z: Vec<f64> = xs.iter().map(|&x| rails.vertical_at(x)).collect();
        let t: Vec<f64> = xs.iter().map(|&x| rails.cross_level_at(x)).collect();
        correlation(&z, &t)
    };
    let p = parameters(Spectrum::GermanHigh, 6);
    let (sigma, shared) = predicted(&p);
    let rho = measured(&p);
    eprintln!("cross-level vs vertical profile, germanHigh seed 1, 3 km: ρ = {rho:+.4}; σ_ρ predicted {sigma:.4}; shared phases would give {shared:.3}");
    assert!(0.1 >= 2.0 * sigma && shared > 0.3, "the bound 0.1 must be well above σ_ρ = {sigma} and well below {shared}");
    assert!(rho.abs() < 0.1, "ρ = {rho}");
    // Over seeds 1–20 of both German spectra: the mean square of ρ̂ is σ_ρ² (a sum of
    // 40 χ²-like terms: within a factor 2 either way), nothing systematic.
    let mut squares = Vec::new();
    for spectrum in [Spectrum::GermanHigh, Spectrum::GermanLow] {
        for seed in 1..=20 {
            let rho = measured(&IrregularityParameters { seed, ..parameters(spectrum, 6) });
            squares.push(rho * rho);
        }
    }
    let mean_square = squares.iter().sum::<f64>() / squares.len() as f64;
    let largest = squares.iter().cloned().fold(0.0, f64::max).sqrt();
    eprintln!("seeds 1–20 of germanHigh and germanLow: rms ρ {:.4} (predicted {sigma:.4}), largest |ρ| {largest:.4}", mean_square.sqrt());
    assert!(mean_square > 0.25 * sigma * sigma && mean_square < 4.0 * sigma * sigma, "rms ρ {} vs σ_ρ {sigma}", mean_square.sqrt());
}

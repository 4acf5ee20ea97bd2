//! Rail beam elements: 2 nodes, 2 DOF per node (deflection w [m], rotation θ = dw/dx [rad]).
//!
//! Element routines fill caller-owned 4×4 matrices in the DOF order (w₁, θ₁, w₂, θ₂).

use nalgebra::{Matrix4, Vector4};

/// Stiffness [N/m, N, N·m] and consistent mass [kg, kg·m, kg·m²] of one rail element.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ElementMatrices {
    pub stiffness: Matrix4<f64>,
    pub mass: Matrix4<f64>,
}

/// Euler–Bernoulli element of length `length` [m] with bending stiffness `bending` = EI [N·m²]
/// and mass per length `mass_per_length` [kg/m]: Hermite cubic shape functions, consistent mass.
pub fn euler_bernoulli(length: f64, bending: f64, mass_per_length: f64) -> ElementMatrices {
    let l = length;
    let k = bending / (l * l * l);
    #[rustfmt::skip]
    let stiffness = Matrix4::new(
        12.0 * k,      6.0 * l * k,     -12.0 * k,     6.0 * l * k,
        6.0 * l * k,   4.0 * l * l * k, -6.0 * l * k,  2.0 * l * l * k,
        -12.0 * k,     -6.0 * l * k,    12.0 * k,      -6.0 * l * k,
        6.0 * l * k,   2.0 * l * l * k, -6.0 * l * k,  4.0 * l * l * k,
    );
    let m = mass_per_length * l / 420.0;
    #[rustfmt::skip]
    let mass = Matrix4::new(
        156.0 * m,      22.0 * l * m,     54.0 * m,       -13.0 * l * m,
        22.0 * l * m,   4.0 * l * l * m,  13.0 * l * m,   -3.0 * l * l * m,
        54.0 * m,       13.0 * l * m,     156.0 * m,      -22.0 * l * m,
        -13.0 * l * m,  -3.0 * l * l * m, -22.0 * l * m,  4.0 * l * l * m,
    );
    ElementMatrices { stiffness, mass }
}

/// Timoshenko element of length `length` [m]: bending stiffness EI [N·m²], shear stiffness
/// κGA [N], mass per length ρA [kg/m] and rotary inertia per length ρI [kg·m].
///
/// Interdependent interpolation (the exact static solution of the Timoshenko beam between two
/// nodes, with Φ = 12 EI/(κGA L²)): the element is exact for end loads, so it cannot lock as
/// elements get short. Consistent mass from the same shape functions, translational and rotary.
pub fn timoshenko(length: f64, bending: f64, shear: f64, mass_per_length: f64, rotary_inertia: f64) -> ElementMatrices {
    let l = length;
    let phi = 12.0 * bending / (shear * l * l);
    let k = bending / ((1.0 + phi) * l * l * l);
    #[rustfmt::skip]
    let stiffness = Matrix4::new(
        12.0 * k,      6.0 * l * k,                   -12.0 * k,     6.0 * l * k,
        6.0 * l * k,   (4.0 + phi) * l * l * k,       -6.0 * l * k,  (2.0 - phi) * l * l * k,
        -12.0 * k,     -6.0 * l * k,                  12.0 * k,      -6.0 * l * k,
        6.0 * l * k,   (2.0 - phi) * l * l * k,       -6.0 * l * k,  (4.0 + phi) * l * l * k,
    );
    let mass = gauss_mass(l, phi, mass_per_length, rotary_inertia);
    ElementMatrices { stiffness, mass }
}

/// Shape functions of the Timoshenko element at ξ = x/L ∈ [0, 1]: deflection N_w (4) and
/// rotation N_θ (4), with Φ = 12EI/(κGAL²); Φ = 0 gives the Hermite cubics.
#[inline]
pub fn timoshenko_shape(length: f64, phi: f64, xi: f64) -> (Vector4<f64>, Vector4<f64>) {
    let l = length;
    let d = 1.0 + phi;
    let x2 = xi * xi;
    let x3 = x2 * xi;
    let w = Vector4::new(
        (1.0 - 3.0 * x2 + 2.0 * x3 + phi * (1.0 - xi)) / d,
        l * (xi - 2.0 * x2 + x3 + 0.5 * phi * (xi - x2)) / d,
        (3.0 * x2 - 2.0 * x3 + phi * xi) / d,
        l * (-x2 + x3 - 0.5 * phi * (xi - x2)) / d,
    );
    let t = Vector4::new(
        6.0 * (x2 - xi) / (d * l),
        (1.0 - 4.0 * xi + 3.0 * x2 + phi * (1.0 - xi)) / d,
        -6.0 * (x2 - xi) / (d * l),
        (-2.0 * xi + 3.0 * x2 + phi * xi) / d,
    );
    (w, t)
}

/// Consistent mass by 5-point Gauss quadrature (exact for the cubic shape functions' products).
fn gauss_mass(length: f64, phi: f64, mass_per_length: f64, rotary_inertia: f64) -> Matrix4<f64> {
    const POINTS: [(f64, f64); 5] = [
        (0.0, 0.568_888_888_888_888_9),
        (-0.538_469_310_105_683_1, 0.478_628_670_499_366_5),
        (0.538_469_310_105_683_1, 0.478_628_670_499_366_5),
        (-0.906_179_845_938_664, 0.236_926_885_056_189_1),
        (0.906_179_845_938_664, 0.236_926_885_056_189_1),
    ];
    let mut mass = Matrix4::zeros();
    for (point, weight) in POINTS {
        let xi = 0.5 * (point + 1.0);
        let (w, t) = timoshenko_shape(length, phi, xi);
        let jw = 0.5 * weight * length;
        mass += (w * w.transpose()) * (mass_per_length * jw) + (t * t.transpose()) * (rotary_inertia * jw);
    }
    mass
}

/// Hermite cubic deflection shape functions at ξ = x/L ∈ [0, 1] (Euler element).
pub fn hermite(length: f64, xi: f64) -> Vector4<f64> {
    timoshenko_shape(length, 0.0, xi).0
}

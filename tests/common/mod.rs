//! Reference physics for the integration tests, written from the equations alone.
//!
//! Nothing here calls the crate: every expected value is derived independently of the FMU
//! (closed forms, a bisection, a quadrature), so that a test compares the FMU against the
//! physics and not against itself.
//!
//! The model: a sphere of radius r and density ρp (mass m = ρp·4/3·π·r³) in a fluid of density
//! ρf and viscosity μ moving at u. With the slip w = v − u and Re = ρf·|w|·2r/μ,
//!
//! ```text
//! m·dv/dt = −6π·μ·r·(1 + 0.15·Re^0.687)·w + m·g_eff,
//! g_eff = 0 (no gravity), g (gravity), g·(1 − ρf/ρp) (gravity and buoyancy).
//! ```
//!
//! Without body forces the slip keeps its direction and its speed w = |w| obeys
//! dw/dt = −c·w·(1 + b·w^p), with p = 0.687, c = 6π·μ·r/m and b = 0.15·(2r·ρf/μ)^p.
//! The substitution y = w^p/(1 + b·w^p) makes it linear:
//!
//! ```text
//! dy/dw = p·w^(p−1)/(1 + b·w^p)²,
//! dy/dt = dy/dw · dw/dt = −c·p·w^p/(1 + b·w^p) = −c·p·y,
//! y(t) = y0·e^(−c·p·t),   w = y^(1/p)/(1 − b·y)^(1/p)   (solving y·(1 + b·w^p) = w^p).
//! ```
//!
//! The distance travelled along the slip follows from w·dt = −dw/(c·(1 + b·w^p)):
//! s(t) = (1/c)·∫_{w(t)}^{w0} dw/(1 + b·w^p), evaluated here by adaptive Simpson quadrature.

#![allow(dead_code)]

use std::f64::consts::PI;

/// The Schiller–Naumann coefficient.
pub const SN_A: f64 = 0.15;
/// The Schiller–Naumann exponent p.
pub const SN_P: f64 = 0.687;
/// Standard gravity [m/s²], for scenarios (the FMU's own default is read from its description).
pub const G0: f64 = 9.80665;

/// A sphere in a fluid, with the constants of its drag law.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Case {
    /// Radius r [m].
    pub radius: f64,
    /// Particle density ρp [kg/m³].
    pub particle_density: f64,
    /// Fluid density ρf [kg/m³].
    pub fluid_density: f64,
    /// Fluid viscosity μ [Pa·s].
    pub viscosity: f64,
}

impl Case {
    /// A sand grain of radius `radius` in air.
    pub const fn sand_in_air(radius: f64) -> Case {
        Case { radius, particle_density: 2650.0, fluid_density: 1.2, viscosity: 1.8e-5 }
    }

    /// A glass bead of radius `radius` in water.
    pub const fn glass_in_water(radius: f64) -> Case {
        Case { radius, particle_density: 2500.0, fluid_density: 1000.0, viscosity: 1.0e-3 }
    }

    /// m = ρp·4/3·π·r³ [kg].
    pub fn mass(&self) -> f64 {
        self.particle_density * 4.0 / 3.0 * PI * self.radius.powi(3)
    }

    /// The Stokes drag coefficient 6π·μ·r [kg/s].
    pub fn stokes_coefficient(&self) -> f64 {
        6.0 * PI * self.viscosity * self.radius
    }

    /// c = 6π·μ·r/m [1/s], the Stokes relaxation rate.
    pub fn c(&self) -> f64 {
        self.stokes_coefficient() / self.mass()
    }

    /// Re per unit slip speed, 2r·ρf/μ [s/m].
    pub fn reynolds_per_speed(&self) -> f64 {
        2.0 * self.radius * self.fluid_density / self.viscosity
    }

    /// b = 0.15·(2r·ρf/μ)^p, so that 0.15·Re^p = b·w^p.
    pub fn b(&self) -> f64 {
        SN_A * self.reynolds_per_speed().powf(SN_P)
    }

    /// Re at slip speed `w`.
    pub fn reynolds(&self, w: f64) -> f64 {
        self.reynolds_per_speed() * w
    }

    /// The Schiller–Naumann correction 0.15·Re^0.687 at slip speed `w`.
    pub fn correction(&self, w: f64) -> f64 {
        SN_A * self.reynolds(w).powf(SN_P)
    }

    /// Magnitude of the drag force at slip speed `w`: 6π·μ·r·(1 + 0.15·Re^0.687)·w [N].
    pub fn drag_magnitude(&self, w: f64) -> f64 {
        self.stokes_coefficient() * (1.0 + self.correction(w)) * w
    }

    /// Drag force at slip `w` (vector): −6π·μ·r·(1 + 0.15·Re^0.687)·w.
    pub fn drag_force(&self, w: [f64; 3]) -> [f64; 3] {
        let k = self.stokes_coefficient() * (1.0 + self.correction(norm(w)));
        w.map(|c| -k * c)
    }

    /// Slip speed at time `t` after starting at slip speed `w0` without body forces, from the
    /// closed form y(t) = y0·e^(−c·p·t).
    pub fn slip_speed(&self, w0: f64, t: f64) -> f64 {
        let (b, p) = (self.b(), SN_P);
        let y0 = w0.powf(p) / (1.0 + b * w0.powf(p));
        let y = y0 * (-self.c() * p * t).exp();
        (y / (1.0 - b * y)).powf(1.0 / p)
    }

    /// Distance travelled along the slip direction in time `t` from slip speed `w0`, without
    /// body forces: (1/c)·∫_{w(t)}^{w0} dw/(1 + b·w^p).
    pub fn slip_distance(&self, w0: f64, t: f64) -> f64 {
        let w = self.slip_speed(w0, t);
        let b = self.b();
        let f = |s: f64| 1.0 / (1.0 + b * s.powf(SN_P));
        integrate(&f, w, w0, 1e-15 * (w0 - w).abs()) / self.c()
    }

    /// The terminal slip speed under a net body acceleration of magnitude `g_eff`: the root of
    /// 6π·μ·r·(1 + 0.15·Re^0.687)·v = m·g_eff, by bisection. The Stokes terminal speed
    /// m·g_eff/(6π·μ·r) is an upper bound (the correction is ≥ 0), 0 a lower bound.
    pub fn terminal_speed(&self, g_eff: f64) -> f64 {
        let weight = self.mass() * g_eff;
        let (mut lo, mut hi) = (0.0_f64, weight / self.stokes_coefficient());
        assert!(self.drag_magnitude(hi) >= weight);
        loop {
            let mid = 0.5 * (lo + hi);
            if mid <= lo || mid >= hi {
                break;
            }
            if self.drag_magnitude(mid) < weight {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        0.5 * (lo + hi)
    }
}

/// Adaptive Simpson quadrature of `f` over [a, b] to absolute tolerance `eps`.
pub fn integrate(f: &dyn Fn(f64) -> f64, a: f64, b: f64, eps: f64) -> f64 {
    fn simpson(f: &dyn Fn(f64) -> f64, a: f64, fa: f64, b: f64, fb: f64) -> (f64, f64, f64) {
        let m = 0.5 * (a + b);
        let fm = f(m);
        (m, fm, (b - a) / 6.0 * (fa + 4.0 * fm + fb))
    }
    #[allow(clippy::too_many_arguments)]
    fn recurse(
        f: &dyn Fn(f64) -> f64,
        a: f64,
        fa: f64,
        b: f64,
        fb: f64,
        m: f64,
        fm: f64,
        whole: f64,
        eps: f64,
        depth: u32,
    ) -> f64 {
        let (lm, flm, left) = simpson(f, a, fa, m, fm);
        let (rm, frm, right) = simpson(f, m, fm, b, fb);
        let delta = left + right - whole;
        if depth == 0 || delta.abs() <= 15.0 * eps {
            return left + right + delta / 15.0;
        }
        recurse(f, a, fa, m, fm, lm, flm, left, 0.5 * eps, depth - 1)
            + recurse(f, m, fm, b, fb, rm, frm, right, 0.5 * eps, depth - 1)
    }
    if a == b {
        return 0.0;
    }
    let (fa, fb) = (f(a), f(b));
    let (m, fm, whole) = simpson(f, a, fa, b, fb);
    recurse(f, a, fa, b, fb, m, fm, whole, eps.max(f64::MIN_POSITIVE), 60)
}

/// Euclidean norm.
pub fn norm(v: [f64; 3]) -> f64 {
    (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt()
}

/// a − b.
pub fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

/// a + b.
pub fn add(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

/// s·a.
pub fn scale(s: f64, a: [f64; 3]) -> [f64; 3] {
    a.map(|c| s * c)
}

/// |a − b| / |b| (|a − b| when b = 0).
pub fn rel_err(a: [f64; 3], b: [f64; 3]) -> f64 {
    let d = norm(sub(a, b));
    let n = norm(b);
    if n == 0.0 { d } else { d / n }
}

/// |a − b| / |b| for scalars.
pub fn rel(a: f64, b: f64) -> f64 {
    if b == 0.0 { (a - b).abs() } else { ((a - b) / b).abs() }
}

/// Position and velocity after co-simulation `segments` of (fluid velocity, duration), each
/// held constant like a master's inputs, from (`x0`, `v0`) under body acceleration `g_eff`:
/// classic RK4 with `substeps` steps per segment on m·dv/dt = F(v − u) + m·g_eff. Choose
/// `substeps` so that each is well below the relaxation time.
pub fn reference_trajectory(
    case: &Case,
    g_eff: [f64; 3],
    x0: [f64; 3],
    v0: [f64; 3],
    segments: &[([f64; 3], f64)],
    substeps: usize,
) -> ([f64; 3], [f64; 3]) {
    let m = case.mass();
    let accel = |v: [f64; 3], u: [f64; 3]| add(scale(1.0 / m, case.drag_force(sub(v, u))), g_eff);
    let (mut x, mut v) = (x0, v0);
    for &(u, duration) in segments {
        let h = duration / substeps as f64;
        for _ in 0..substeps {
            let (k1v, k1x) = (accel(v, u), v);
            let v2 = add(v, scale(h / 2.0, k1v));
            let (k2v, k2x) = (accel(v2, u), v2);
            let v3 = add(v, scale(h / 2.0, k2v));
            let (k3v, k3x) = (accel(v3, u), v3);
            let v4 = add(v, scale(h, k3v));
            let (k4v, k4x) = (accel(v4, u), v4);
            let mean = |a: [f64; 3], b: [f64; 3], c: [f64; 3], d: [f64; 3]| {
                scale(1.0 / 6.0, add(add(a, scale(2.0, b)), add(scale(2.0, c), d)))
            };
            x = add(x, scale(h, mean(k1x, k2x, k3x, k4x)));
            v = add(v, scale(h, mean(k1v, k2v, k3v, k4v)));
        }
    }
    (x, v)
}

#[cfg(test)]
mod self_checks {
    use super::*;

    #[test]
    fn closed_form_obeys_the_ode() {
        // dw/dt = −c·w·(1 + b·w^p), checked by a central difference of the closed form.
        let case = Case::sand_in_air(50e-6);
        let w0 = 5.0;
        for &t in &[0.0, 0.01, 0.1, 0.5] {
            let dt = 1e-6;
            let t = t + 2.0 * dt;
            let dwdt = (case.slip_speed(w0, t + dt) - case.slip_speed(w0, t - dt)) / (2.0 * dt);
            let w = case.slip_speed(w0, t);
            let rhs = -case.c() * w * (1.0 + case.b() * w.powf(SN_P));
            assert!(rel(dwdt, rhs) < 1e-6, "t = {t}: {dwdt} vs {rhs}");
        }
        assert!(rel(case.slip_speed(w0, 0.0), w0) < 1e-14);
    }

    #[test]
    fn slip_distance_is_the_integral_of_the_slip_speed() {
        let case = Case::sand_in_air(50e-6);
        let (w0, t) = (5.0, 0.3);
        let direct = integrate(&|s| case.slip_speed(w0, s), 0.0, t, 1e-14);
        assert!(rel(case.slip_distance(w0, t), direct) < 1e-11);
    }

    #[test]
    fn terminal_speed_balances_weight() {
        let case = Case::sand_in_air(50e-6);
        let v = case.terminal_speed(G0);
        assert!(rel(case.drag_magnitude(v), case.mass() * G0) < 1e-14);
    }
}

//! Schiller–Naumann drag, as in the LAMMPS GRANULAR `fix viscous/nonlinear`.
//!
//! With the relative velocity w = v − u_f and Re = ρf·|w|·2r/μf, the drag coefficient is
//! Cd = 24/Re·(1 + 0.15·Re^0.687) and the force
//!
//! ```text
//! F = −½·Cd·ρf·π·r²·|w|·w = −k(|w|)·w,   k = 6π·μf·r·(1 + 0.15·Re^0.687).
//! ```
//!
//! The second form has no division by Re, so it is branch-free and exact in the Stokes limit
//! Re → 0 (k → 6π·μf·r).
//!
//! A scene may choose another [`DragLaw`]: plain Stokes drag, or Schiller–Naumann capped at
//! Cd = 0.424 above Re = 1000 (the Newton regime, as OpenFOAM's `sphereDrag` caps it; OpenFOAM
//! uses the Putnam correlation below Re = 1000, this law keeps Schiller–Naumann there). With the
//! Cunningham slip correction the whole coefficient is divided by Cc.

use std::f64::consts::PI;

use super::{Fluid, Particle, Vec3, safe_norm};

/// The Schiller–Naumann correction coefficient (0.15).
pub const SN_COEFFICIENT: f64 = 0.15;
/// The Schiller–Naumann Reynolds exponent (0.687).
pub const SN_EXPONENT: f64 = 0.687;
/// Above this Reynolds number [`DragLaw::SchillerNaumannCapped`] holds Cd at [`CAPPED_CD`].
pub const CAP_REYNOLDS: f64 = 1000.0;
/// The drag coefficient of [`DragLaw::SchillerNaumannCapped`] above [`CAP_REYNOLDS`].
pub const CAPPED_CD: f64 = 0.424;

/// Which correlation gives k(|w|) = 6π·μf·r·(1 + q(Re)).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DragLaw {
    /// q = 0.15·Re^0.687 (LAMMPS `fix viscous/nonlinear`; the default).
    SchillerNaumann,
    /// q = 0: Stokes drag, k = 6π·μf·r.
    Stokes,
    /// Schiller–Naumann up to Re = 1000, Cd = 0.424 above (Cd·Re/24 = 1 + q). As defined, the
    /// law jumps at Re = 1000: the drag falls by 3.3 % (1 + q from 18.27 to 17.67) as the slip
    /// crosses it, and the adaptive methods reject the steps that straddle it.
    SchillerNaumannCapped,
}

impl DragLaw {
    /// Every law, as a scene names them.
    pub const ALL: [DragLaw; 3] = [DragLaw::SchillerNaumann, DragLaw::Stokes, DragLaw::SchillerNaumannCapped];

    /// The name a scene file uses (`effects.drag.law`).
    pub const fn name(self) -> &'static str {
        match self {
            DragLaw::SchillerNaumann => "schiller_naumann",
            DragLaw::Stokes => "stokes",
            DragLaw::SchillerNaumannCapped => "schiller_naumann_capped",
        }
    }

    /// The correction q(Re) in k = 6π·μf·r·(1 + q).
    #[inline]
    pub fn correction(self, reynolds: f64) -> f64 {
        match self {
            DragLaw::SchillerNaumann => SN_COEFFICIENT * reynolds.powf(SN_EXPONENT),
            DragLaw::Stokes => 0.0,
            DragLaw::SchillerNaumannCapped if reynolds > CAP_REYNOLDS => CAPPED_CD / 24.0 * reynolds - 1.0,
            DragLaw::SchillerNaumannCapped => SN_COEFFICIENT * reynolds.powf(SN_EXPONENT),
        }
    }

    /// α = d ln k / d ln |w| at Reynolds number `reynolds` with correction `q`: the anisotropy of
    /// the drag Jacobian d(k·w)/dw = k·(I + α·ŵŵᵀ).
    #[inline]
    pub fn anisotropy(self, reynolds: f64, q: f64) -> f64 {
        match self {
            DragLaw::SchillerNaumann => SN_EXPONENT * q / (1.0 + q),
            DragLaw::Stokes => 0.0,
            // k ∝ Re: the force grows with |w|².
            DragLaw::SchillerNaumannCapped if reynolds > CAP_REYNOLDS => 1.0,
            DragLaw::SchillerNaumannCapped => SN_EXPONENT * q / (1.0 + q),
        }
    }
}

/// The Cunningham slip correction factor Cc = 1 + Kn·(1.257 + 0.4·e^(−1.1/Kn)), Kn = λ/r
/// (Davies 1945), for mean free path `lambda` \[m\] and particle radius `radius` \[m\].
///
/// Kn = 0 (λ = 0) gives exactly 1: the continuum limit.
pub fn cunningham_factor(lambda: f64, radius: f64) -> f64 {
    let kn = lambda / radius;
    if kn == 0.0 {
        return 1.0;
    }
    1.0 + kn * (1.257 + 0.4 * (-1.1 / kn).exp())
}

/// The drag law of one particle in one fluid, with its constants folded once.
///
/// Building it costs a few multiplications; evaluating it costs one `powf`. Integrators build
/// one per communication step (the fluid properties are inputs and may change between steps).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DragModel {
    /// The correlation.
    pub law: DragLaw,
    /// Stokes drag coefficient 6π·μf·r \[kg/s\] (divided by the slip correction Cc, if any).
    pub stokes_coefficient: f64,
    /// Re per unit slip speed, 2r·ρf/μf \[s/m\].
    pub reynolds_per_speed: f64,
    /// 1/m_eff \[1/kg\]: the mass that the drag force accelerates.
    pub inverse_mass: f64,
}

/// The drag law evaluated at one relative velocity.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DragEvaluation {
    /// Slip speed |w| \[m/s\].
    pub speed: f64,
    /// Particle Reynolds number Re \[1\].
    pub reynolds: f64,
    /// Schiller–Naumann correction q = 0.15·Re^0.687 \[1\].
    pub correction: f64,
    /// k = 6π·μf·r·(1 + q) \[kg/s\]; the force is −k·w.
    pub coefficient: f64,
    /// The correlation that gave it.
    pub law: DragLaw,
}

impl DragModel {
    /// The Schiller–Naumann law for `particle` in `fluid`, accelerating the particle's own mass.
    pub fn new(particle: &Particle, fluid: &Fluid) -> Self {
        Self {
            law: DragLaw::SchillerNaumann,
            stokes_coefficient: 6.0 * PI * fluid.viscosity * particle.radius,
            reynolds_per_speed: 2.0 * particle.radius * fluid.density / fluid.viscosity,
            inverse_mass: 1.0 / particle.mass(),
        }
    }

    /// Evaluates the law at relative velocity `w` = v − u_f.
    #[inline]
    pub fn evaluate(&self, w: &Vec3) -> DragEvaluation {
        let speed = safe_norm(w);
        let reynolds = self.reynolds_per_speed * speed;
        let correction = self.law.correction(reynolds);
        DragEvaluation {
            speed,
            reynolds,
            correction,
            coefficient: self.stokes_coefficient * (1.0 + correction),
            law: self.law,
        }
    }

    /// Drag force on the particle, −k(|w|)·w \[N\].
    #[inline]
    pub fn force(&self, w: &Vec3) -> Vec3 {
        -self.evaluate(w).coefficient * w
    }

    /// Stokes relaxation rate 1/τ = 6π·μf·r/m \[1/s\].
    pub fn stokes_rate(&self) -> f64 {
        self.stokes_coefficient * self.inverse_mass
    }
}

impl DragEvaluation {
    /// Relaxation rate β = k/m \[1/s\] for a drag model with inverse mass `inverse_mass`.
    #[inline]
    pub fn rate(&self, inverse_mass: f64) -> f64 {
        self.coefficient * inverse_mass
    }

    /// Anisotropy α = d ln k / d ln |w| of the drag Jacobian (0.687·q/(1 + q) for
    /// Schiller–Naumann).
    ///
    /// d(k(|w|)·w)/dw = k·(I + α·ŵŵᵀ): the drag stiffens along the slip direction as Re grows.
    #[inline]
    pub fn anisotropy(&self) -> f64 {
        self.law.anisotropy(self.reynolds, self.correction)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sand_in_air() -> (Particle, Fluid) {
        (
            Particle { radius: 50e-6, density: 2650.0 },
            Fluid { velocity: Vec3::zeros(), density: 1.2, viscosity: 1.8e-5 },
        )
    }

    #[test]
    fn equals_the_drag_coefficient_form_of_the_lammps_documentation() {
        let (p, f) = sand_in_air();
        let law = DragModel::new(&p, &f);
        for &speed in &[1e-3, 0.1, 1.0, 10.0, 300.0] {
            let w = Vec3::new(0.3, -0.5, 0.8).normalize() * speed;
            let re = f.density * speed * 2.0 * p.radius / f.viscosity;
            let cd = 24.0 / re * (1.0 + 0.15 * re.powf(0.687));
            let expected = -0.5 * cd * f.density * PI * p.radius * p.radius * speed * w;
            let got = law.force(&w);
            assert!((got - expected).norm() <= 1e-13 * expected.norm(), "speed {speed}");
        }
    }

    #[test]
    fn stokes_limit_is_exact_at_zero_slip() {
        let (p, f) = sand_in_air();
        let law = DragModel::new(&p, &f);
        let e = law.evaluate(&Vec3::zeros());
        assert_eq!(e.reynolds, 0.0);
        assert_eq!(e.coefficient, 6.0 * PI * f.viscosity * p.radius);
        assert_eq!(law.force(&Vec3::zeros()), Vec3::zeros());
    }

    #[test]
    fn subnormal_and_huge_slip_stay_finite() {
        let (p, f) = sand_in_air();
        let law = DragModel::new(&p, &f);
        let tiny = law.force(&Vec3::new(1e-320, 0.0, 0.0));
        assert!(tiny.iter().all(|c| c.is_finite()));
        assert!(tiny.x <= 0.0 && tiny.x.abs() < 1e-300);
        let huge = law.force(&Vec3::new(1e6, 0.0, 0.0));
        assert!(huge.iter().all(|c| c.is_finite()) && huge.x < 0.0);
    }

    #[test]
    fn every_law_has_the_anisotropy_of_a_finite_difference_of_its_force() {
        let (p, f) = sand_in_air();
        // Re per m/s is 2r·ρf/μ = 6.67 here: 2 m/s is Re ≈ 13, 300 m/s is Re ≈ 2000 (capped).
        for law in DragLaw::ALL {
            let model = DragModel { law, ..DragModel::new(&p, &f) };
            for speed in [0.3, 2.0, 300.0] {
                let g = |s: f64| model.evaluate(&Vec3::new(0.0, s, 0.0)).coefficient * s;
                let dh = 1e-6 * speed;
                let along = (g(speed + dh) - g(speed - dh)) / (2.0 * dh);
                let e = model.evaluate(&Vec3::new(0.0, speed, 0.0));
                let want = e.coefficient * (1.0 + e.anisotropy());
                assert!((along / want - 1.0).abs() < 1e-7, "{law:?} at {speed} m/s: {along} vs {want}");
            }
        }
    }

    #[test]
    fn stokes_is_linear_and_the_cap_holds_cd_at_0_424_above_re_1000() {
        let (p, f) = sand_in_air();
        let stokes = DragModel { law: DragLaw::Stokes, ..DragModel::new(&p, &f) };
        let w = Vec3::new(0.0, 0.0, 50.0);
        assert_eq!(stokes.force(&w), -6.0 * PI * f.viscosity * p.radius * w);
        let capped = DragModel { law: DragLaw::SchillerNaumannCapped, ..DragModel::new(&p, &f) };
        let sn = DragModel::new(&p, &f);
        for speed in [1.0, 100.0, 149.0] {
            // Re < 1000: Schiller–Naumann.
            let w = Vec3::new(speed, 0.0, 0.0);
            assert_eq!(capped.force(&w), sn.force(&w), "{speed}");
        }
        for speed in [151.0, 1e3, 1e5] {
            let w = Vec3::new(0.0, -speed, 0.0);
            let re = f.density * speed * 2.0 * p.radius / f.viscosity;
            assert!(re > 1000.0);
            let expected = -0.5 * 0.424 * f.density * PI * p.radius * p.radius * speed * w;
            let got = capped.force(&w);
            assert!((got - expected).norm() <= 1e-13 * expected.norm(), "{speed}: {got:?} vs {expected:?}");
        }
    }

    #[test]
    fn anisotropy_matches_a_finite_difference_of_the_force() {
        let (p, f) = sand_in_air();
        let law = DragModel::new(&p, &f);
        let w = Vec3::new(0.0, 0.0, 2.0);
        let e = law.evaluate(&w);
        // Along ŵ the derivative of k(|w|)|w| is k(1 + α).
        let dh = 1e-6;
        let g = |s: f64| law.evaluate(&Vec3::new(0.0, 0.0, s)).coefficient * s;
        let along = (g(2.0 + dh) - g(2.0 - dh)) / (2.0 * dh);
        assert!((along / (e.coefficient * (1.0 + e.anisotropy())) - 1.0).abs() < 1e-8);
    }
}

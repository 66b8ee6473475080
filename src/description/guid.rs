//! The GUID of a scene's model description: a hash of an explicit, versioned canonical form of
//! the layout, never of the XML and never of a `Debug` string.
//!
//! fmi2Instantiate computes it from the FMU's `resources/scene.toml` on every call, so it must
//! cost nothing that grows with the cloud: the per-parcel variables enter as their templates and
//! counts (as the layout keeps them), not as 10⁵ rendered `<ScalarVariable>`s. What it hashes is
//! everything that decides what the FMU does and what its description says:
//!
//! * the form's version ([`CANONICAL_FORM`]) and the crate version;
//! * the description's fixed parts: capability flags, default experiment, the enumeration's items,
//!   the log categories, and the units in use;
//! * the scene's fixed physics that no variable shows: the drag law, whether gravity, buoyancy and
//!   the pressure gradient act (and the key of every effect newer than form 1), and the cloud as the scene fixes it (seed, lists, boxes,
//!   truncation, domain, and a feed's start count and fixed forms): values only, never where the scene file wrote them;
//! * every non-parcel variable with all its attributes, and each per-parcel template with its
//!   first value reference, its count and its stride.
//!
//! Every field is written with a fixed width or a length prefix, so two different layouts can
//! never write the same bytes. A change to what is hashed, or how, must bump [`CANONICAL_FORM`];
//! `tests/description.rs` holds the GUIDs of the example scenes against a fixture to catch one
//! that did not.

use sha2::{Digest, Sha256};

use super::{CO_SIMULATION_FLAGS, DEFAULT_EXPERIMENT, causality, initial, variability};
use crate::model::LogCategory;
use crate::model::layout::{Layout, Variable};
use crate::physics::EffectKind;
use crate::scene::{
    CloudScene, Domain, Face, InjectionPlace, InjectionVelocity, ParcelRate, ScalarSpec, VectorSpec, WallLaw,
};
use crate::solver::MethodKind;

/// The version of the canonical form. Bump it whenever the bytes written for a layout change.
pub const CANONICAL_FORM: u64 = 1;

/// The effects form 1 knew, the first of [`EffectKind::ALL`]: of these only the three whose
/// presence no variable may show are hashed (as flags); every later effect by its key.
const FORM_1_EFFECTS: usize = 5;

/// The SHA-256 of a canonical form as it is written.
struct Canonical(Sha256);

impl Canonical {
    fn u64(&mut self, x: u64) {
        self.0.update(x.to_le_bytes());
    }

    fn f64(&mut self, x: f64) {
        self.u64(x.to_bits());
    }

    fn flag(&mut self, b: bool) {
        self.u64(b as u64);
    }

    fn text(&mut self, s: &str) {
        self.u64(s.len() as u64);
        self.0.update(s.as_bytes());
    }

    fn option<T>(&mut self, x: Option<T>, write: impl FnOnce(&mut Self, T)) {
        match x {
            None => self.u64(0),
            Some(x) => {
                self.u64(1);
                write(self, x);
            }
        }
    }

    fn f64s(&mut self, xs: &[f64]) {
        self.u64(xs.len() as u64);
        for &x in xs {
            self.f64(x);
        }
    }

    fn vectors(&mut self, xs: &[[f64; 3]]) {
        self.u64(xs.len() as u64);
        for x in xs {
            self.f64s(x);
        }
    }

    fn pairs(&mut self, pairs: &[(&str, &str)]) {
        self.u64(pairs.len() as u64);
        for (k, v) in pairs {
            self.text(k);
            self.text(v);
        }
    }

    fn domain(&mut self, d: Domain) {
        match d {
            Domain::Finite => self.u64(0),
            Domain::Positive => self.u64(1),
            Domain::NonNegative => self.u64(2),
            Domain::Item { count } => {
                self.u64(3);
                self.u64(count.into());
            }
            Domain::Range { min, max } => {
                self.u64(4);
                self.f64(min);
                self.f64(max);
            }
            Domain::Flag => self.u64(5),
            Domain::Count => self.u64(6),
        }
    }

    fn variable(&mut self, v: &Variable) {
        self.text(&v.name);
        self.text(&v.description);
        self.u64(v.component as u64);
        self.text(v.base.element());
        self.text(causality(v.causality));
        self.text(variability(v.variability));
        self.option(v.initial, |h, i| h.text(initial(i)));
        self.option(v.start, Self::f64);
        self.option(v.unit, |h, u| h.text(u.symbol()));
        self.domain(v.domain);
        self.u64(v.depends_on.len() as u64);
        for &d in &v.depends_on {
            self.u64(d.into());
        }
    }

    fn scalar_spec(&mut self, spec: &ScalarSpec) {
        match spec {
            ScalarSpec::Value(v) => {
                self.u64(0);
                self.f64(v.value);
            }
            ScalarSpec::List(values, _) => {
                self.u64(1);
                self.f64s(values);
            }
            ScalarSpec::Lognormal { median, geometric_std, min, max } => {
                self.u64(2);
                self.f64(median.value);
                self.f64(geometric_std.value);
                self.option(*min, Self::f64);
                self.option(*max, Self::f64);
            }
            ScalarSpec::Uniform { min, max } => {
                self.u64(3);
                self.f64(min.value);
                self.f64(max.value);
            }
        }
    }

    fn vector_spec(&mut self, spec: &VectorSpec) {
        match spec {
            VectorSpec::Value(v) => {
                self.u64(0);
                self.f64s(&v.value);
            }
            VectorSpec::List(values) => {
                self.u64(1);
                self.vectors(values);
            }
            VectorSpec::Box { min, max } => {
                self.u64(2);
                self.f64s(min);
                self.f64s(max);
            }
        }
    }

    fn cloud(&mut self, cloud: &CloudScene) {
        self.u64(cloud.count as u64);
        self.f64(cloud.parcel_size.value);
        self.u64(cloud.seed);
        self.scalar_spec(&cloud.radius);
        self.scalar_spec(&cloud.density);
        self.vector_spec(&cloud.initial_position);
        self.vector_spec(&cloud.initial_velocity);
        self.option(cloud.domain.as_ref(), |h, d| {
            h.f64s(&d.min);
            h.f64s(&d.max);
            // The outlets, then each wall that is not `pass` as `<face>=<law>` in the same list:
            // a domain without walls writes what form 1 always wrote, and the entries stay
            // distinct (a face's name holds no `=`).
            let walls: Vec<String> = Face::ALL
                .into_iter()
                .filter(|f| d.walls[f.index()] != WallLaw::Pass)
                .map(|f| format!("{}={}", f.name(), d.walls[f.index()].name()))
                .collect();
            // Size and residence-time classes are entries of that list too, their edges' bits in hex.
            let mut entries = walls;
            for (key, edges) in [("size_classes", &d.size_classes), ("residence_classes", &d.residence_classes)] {
                if !edges.is_empty() {
                    let bits: Vec<String> = edges.iter().map(|e| format!("{:016x}", e.to_bits())).collect();
                    entries.push(format!("{key}={}", bits.join(",")));
                }
            }
            h.u64((d.faces.len() + entries.len()) as u64);
            for f in &d.faces {
                h.text(f.name());
            }
            for w in &entries {
                h.text(w);
            }
        });
        // A cloud without a feed writes what form 1 always wrote; a fed one adds, after a
        // marker, its start count and what the injection fixes (the rest are variables).
        if let Some(injection) = &cloud.injection {
            self.text("fed");
            self.u64(cloud.initial as u64);
            self.u64(injection.seed);
            self.flag(matches!(injection.rate, ParcelRate::Mass(_)));
            match &injection.place {
                InjectionPlace::Vector(spec) => {
                    self.u64(0);
                    self.vector_spec(spec);
                }
                InjectionPlace::Face(face) => {
                    self.u64(1);
                    self.text(face.name());
                }
            }
            match &injection.velocity {
                InjectionVelocity::Vector(spec) => {
                    self.u64(0);
                    self.vector_spec(spec);
                }
                InjectionVelocity::FluidRelative(_) => self.u64(1),
            }
            self.scalar_spec(&injection.radius);
            self.scalar_spec(&injection.density);
        }
    }
}

/// The GUID of `layout`'s model description, `{8-4-4-4-12}` hex digits of the SHA-256 of its
/// canonical form (the module documentation lists what that holds). Its cost grows with the
/// number of variable kinds and with the lists a scene writes out, never with the parcel count
/// of a drawn cloud.
pub fn guid_of(layout: &Layout) -> String {
    let mut h = Canonical(Sha256::new());
    h.text("particle-drag-fmu model description GUID");
    h.u64(CANONICAL_FORM);
    h.text(env!("CARGO_PKG_VERSION"));
    h.text(&layout.name);
    h.text(&layout.description);
    h.pairs(CO_SIMULATION_FLAGS);
    h.pairs(DEFAULT_EXPERIMENT);
    h.u64(MethodKind::ALL.len() as u64);
    for m in MethodKind::ALL {
        h.text(m.name());
        h.u64(m as u64);
        h.text(m.description());
    }
    h.u64(LogCategory::ALL.len() as u64);
    for c in LogCategory::ALL {
        h.text(c.name());
        h.text(c.description());
    }
    let units = layout.units();
    h.u64(units.len() as u64);
    for unit in units {
        h.text(unit.symbol());
        let exponents = unit.base_exponents();
        h.u64(exponents.len() as u64);
        for (base, e) in exponents {
            h.text(base);
            h.u64(*e as i64 as u64);
        }
    }
    h.text(layout.drag.name());
    // Form 1 holds these three as flags; every effect after the first five of the list is
    // held by its key, so that a new effect needs no change here.
    h.flag(layout.has_effect(EffectKind::Gravity));
    h.flag(layout.has_effect(EffectKind::Buoyancy));
    h.flag(layout.has_effect(EffectKind::PressureGradient));
    for e in layout.effects.iter().filter(|e| e.kind as usize >= FORM_1_EFFECTS) {
        h.text(e.kind.spec().key);
    }
    h.option(layout.cloud.as_ref(), Canonical::cloud);
    h.u64(layout.variables.len() as u64);
    for v in &layout.variables {
        h.variable(v);
    }
    let templates: Vec<_> = layout.parcel_templates().collect();
    h.u64(templates.len() as u64);
    for t in templates {
        h.u64(t.first.into());
        h.u64(t.count as u64);
        h.u64(t.stride as u64);
        h.variable(t.variable);
    }
    let digest = h.0.finalize();
    let hex: String = digest[..16].iter().map(|b| format!("{b:02x}")).collect();
    format!("{{{}-{}-{}-{}-{}}}", &hex[0..8], &hex[8..12], &hex[12..16], &hex[16..20], &hex[20..32])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_effects_of_form_1_are_the_first_of_the_list() {
        // A new effect goes after these; inserting one before them would change every GUID
        // without a new form.
        let keys: Vec<&str> = EffectKind::ALL[..FORM_1_EFFECTS].iter().map(|k| k.spec().key).collect();
        assert_eq!(keys, ["gravity", "buoyancy", "pressure_gradient", "added_mass", "slip_correction"]);
    }
}

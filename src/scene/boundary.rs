//! The cloud's domain: its box, the faces that are outlets, and what the other faces (the walls)
//! do with a parcel that reaches them.

use std::ops::Range;

use toml::Spanned;

use super::error::Source;
use super::{Located, SceneError};

/// A face of the cloud's domain, by the axis it is normal to and its side.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Face {
    /// x = min.
    West,
    /// x = max.
    East,
    /// y = min.
    South,
    /// y = max.
    North,
    /// z = min.
    Bottom,
    /// z = max.
    Top,
}

impl Face {
    /// Every face, in the order of their outputs.
    pub const ALL: [Face; 6] = [Face::West, Face::East, Face::South, Face::North, Face::Bottom, Face::Top];

    /// The name a scene and an output use.
    pub const fn name(self) -> &'static str {
        match self {
            Face::West => "west",
            Face::East => "east",
            Face::South => "south",
            Face::North => "north",
            Face::Bottom => "bottom",
            Face::Top => "top",
        }
    }

    /// The face's position in [`Face::ALL`].
    pub const fn index(self) -> usize {
        self as usize
    }

    /// The face normal to `axis` (0, 1, 2) on the `high` side or the low one.
    pub const fn of(axis: usize, high: bool) -> Face {
        Face::ALL[2 * axis + high as usize]
    }

    /// The axis the face is normal to (0 = x); the inverse of [`Face::of`] with [`Face::is_high`].
    pub const fn axis(self) -> usize {
        self.index() / 2
    }

    /// Whether the face is on the axis's high side (x, y or z = max).
    pub const fn is_high(self) -> bool {
        self.index() % 2 == 1
    }
}

/// The face `name` names, or the error that names `key` at its place: one message for every key
/// that takes a face.
pub(super) fn face_named(source: &Source, name: &Spanned<String>, key: &str) -> Result<Face, SceneError> {
    Face::ALL.into_iter().find(|f| f.name() == name.get_ref()).ok_or_else(|| {
        let known: Vec<&str> = Face::ALL.iter().map(|f| f.name()).collect();
        source.error(
            Some(name.span()),
            key,
            format!("unknown face \"{}\" (one of: {})", name.get_ref(), known.join(", ")),
        )
    })
}

/// What a face that is not an outlet does with a parcel that reaches it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum WallLaw {
    /// The parcel leaves, counted only in the totals (`cloud.escaped_*`): a face that the scene
    /// says nothing of.
    Pass,
    /// The parcel stops on the wall, its mass counted in `wall.<face>.deposited_mass`.
    Deposit,
    /// The parcel bounces off the wall where it reaches it: its normal velocity times
    /// −`wall.restitution`, its tangential velocity times 1 − `wall.friction`.
    Reflect,
}

impl WallLaw {
    /// Every law, by the name a scene uses.
    pub const ALL: [WallLaw; 3] = [WallLaw::Pass, WallLaw::Deposit, WallLaw::Reflect];

    /// The name a scene uses.
    pub const fn name(self) -> &'static str {
        match self {
            WallLaw::Pass => "pass",
            WallLaw::Deposit => "deposit",
            WallLaw::Reflect => "reflect",
        }
    }
}

/// The box that bounds a cloud: a parcel that leaves it is removed and counted.
#[derive(Clone, Debug, PartialEq)]
pub struct CloudDomain {
    /// The low corner \[m\].
    pub min: [f64; 3],
    /// The high corner \[m\].
    pub max: [f64; 3],
    /// The faces whose escaped mass (and, where the outputs ask for it, mass flow) is an output
    /// of its own: the outlets, each listed once.
    pub faces: Vec<Face>,
    /// Each face's wall law, in [`Face::ALL`] order ([`WallLaw::Pass`] for an outlet and for a face
    /// the scene says nothing of).
    pub walls: [WallLaw; 6],
    /// The start values of `wall.restitution` and `wall.friction` (with a wall that reflects).
    pub reflection: Option<(Located<f64>, Located<f64>)>,
    /// The edges of the outflow's size classes, particle diameters in increasing order \[m\]
    /// (empty: none). K edges make K + 1 classes, the first below the first edge.
    pub size_classes: Vec<f64>,
    /// The edges of the outflow's residence-time classes, in increasing order \[s\] (empty:
    /// none), as `size_classes`.
    pub residence_classes: Vec<f64>,
}

/// The most edges `size_classes` or `residence_classes` may list.
pub const MAX_SIZE_EDGES: usize = 64;

/// The classes `edges` make: one more than the edges, none without.
fn classes(edges: &[f64]) -> usize {
    if edges.is_empty() { 0 } else { edges.len() + 1 }
}

impl CloudDomain {
    /// The size class (from 0) of a particle of `radius` \[m\]: the number of edges at or below
    /// its diameter.
    pub fn size_class(&self, radius: f64) -> usize {
        let d = 2.0 * radius;
        self.size_classes.partition_point(|&edge| edge <= d)
    }

    /// The number of size classes (0 without edges).
    pub fn class_count(&self) -> usize {
        classes(&self.size_classes)
    }

    /// The residence-time class (from 0) of `residence` \[s\].
    pub fn residence_class(&self, residence: f64) -> usize {
        self.residence_classes.partition_point(|&edge| edge <= residence)
    }

    /// The number of residence-time classes (0 without edges).
    pub fn residence_class_count(&self) -> usize {
        classes(&self.residence_classes)
    }

    /// The faces whose wall law is [`WallLaw::Deposit`], in [`Face::ALL`] order.
    pub fn deposit_walls(&self) -> impl Iterator<Item = Face> + '_ {
        Face::ALL.into_iter().filter(|f| self.walls[f.index()] == WallLaw::Deposit)
    }

    /// The coordinate of `face`'s plane along its axis \[m\].
    pub fn wall(&self, face: Face) -> f64 {
        if face.is_high() { self.max[face.axis()] } else { self.min[face.axis()] }
    }

    /// Signed distance of `x` beyond `face` \[m\] (> 0 outside it).
    pub fn beyond(&self, face: Face, x: &[f64; 3]) -> f64 {
        let c = face.axis();
        if face.is_high() { x[c] - self.max[c] } else { self.min[c] - x[c] }
    }

    /// Whether `x` is inside (boundary included).
    pub fn contains(&self, x: [f64; 3]) -> bool {
        (0..3).all(|c| x[c] >= self.min[c] && x[c] <= self.max[c])
    }
}

/// `[cloud.domain]` as written.
#[derive(Clone, Debug, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DomainSection {
    /// Low corner.
    pub min: Spanned<[f64; 3]>,
    /// High corner.
    pub max: Spanned<[f64; 3]>,
    /// Faces with an escaped-mass output of their own.
    #[serde(default)]
    pub faces: Vec<Spanned<String>>,
    /// The wall law of faces that are not outlets, by face name.
    pub walls: Option<std::collections::BTreeMap<Spanned<String>, Spanned<String>>>,
    /// The reflecting walls' normal restitution (default 1: elastic).
    pub restitution: Option<Spanned<f64>>,
    /// The reflecting walls' tangential friction (default 0: none).
    pub friction: Option<Spanned<f64>>,
    /// The outflow's size classes: diameter edges \[m\], increasing.
    pub size_classes: Option<Spanned<Vec<f64>>>,
    /// The outflow's residence-time classes: edges \[s\], increasing.
    pub residence_classes: Option<Spanned<Vec<f64>>>,
}

/// Reads `[cloud.domain]`, checking the parcels' start positions with `inside`.
pub(super) fn domain(
    source: &Source,
    raw: Option<Spanned<DomainSection>>,
    inside: impl Fn(&CloudDomain, Range<usize>) -> Result<(), SceneError>,
) -> Result<Option<CloudDomain>, SceneError> {
    Ok(match raw {
        None => None,
        Some(d) => {
            let span = d.span();
            let d = d.into_inner();
            let (min, max) = (*d.min.get_ref(), *d.max.get_ref());
            if !(0..3).all(|c| min[c].is_finite() && max[c].is_finite() && min[c] < max[c]) {
                return Err(source.error(
                    Some(span),
                    "cloud.domain",
                    "cloud.domain needs finite min < max in every component",
                ));
            }
            let mut faces = Vec::new();
            for f in &d.faces {
                let face = face_named(source, f, "cloud.domain.faces")?;
                if faces.contains(&face) {
                    return Err(source.error(
                        Some(f.span()),
                        "cloud.domain.faces",
                        format!("lists the face \"{}\" twice", f.get_ref()),
                    ));
                }
                faces.push(face);
            }
            let mut walls = [WallLaw::Pass; 6];
            for (name, law) in d.walls.iter().flatten() {
                let key = format!("cloud.domain.walls.{}", name.get_ref());
                let face = face_named(source, name, &key)?;
                let Some(&w) = WallLaw::ALL.iter().find(|w| w.name() == law.get_ref()) else {
                    let known: Vec<&str> = WallLaw::ALL.iter().map(|w| w.name()).collect();
                    return Err(source.error(
                        Some(law.span()),
                        &key,
                        format!("unknown wall law \"{}\" (one of: {})", law.get_ref(), known.join(", ")),
                    ));
                };
                if faces.contains(&face) {
                    return Err(source.error(
                        Some(name.span()),
                        &key,
                        format!("the {} face is an outlet (cloud.domain.faces): it has no wall law", face.name()),
                    ));
                }
                walls[face.index()] = w;
            }
            let reflection = if walls.contains(&WallLaw::Reflect) {
                Some((Located::new(d.restitution, 1.0), Located::new(d.friction, 0.0)))
            } else if let Some(given) = d.restitution.as_ref().or(d.friction.as_ref()) {
                return Err(source.error(
                    Some(given.span()),
                    "cloud.domain",
                    "restitution and friction are the reflecting walls': add a \"reflect\" wall to cloud.domain.walls",
                ));
            } else {
                None
            };
            let size_classes = edges(source, d.size_classes, "cloud.domain.size_classes", "diameters", "m", &faces)?;
            let residence_classes =
                edges(source, d.residence_classes, "cloud.domain.residence_classes", "times", "s", &faces)?;
            let domain = CloudDomain { min, max, faces, walls, reflection, size_classes, residence_classes };
            inside(&domain, span)?;
            Some(domain)
        }
    })
}

/// Reads the class edges `key` (of `what` in `unit`), which sort what leaves through `faces`.
fn edges(
    source: &Source,
    raw: Option<Spanned<Vec<f64>>>,
    key: &str,
    what: &str,
    unit: &str,
    faces: &[Face],
) -> Result<Vec<f64>, SceneError> {
    let Some(edges) = raw else { return Ok(Vec::new()) };
    let span = edges.span();
    let edges = edges.into_inner();
    let error = |message: String| source.error(Some(span.clone()), key, message);
    if edges.is_empty() || edges.len() > MAX_SIZE_EDGES {
        return Err(error(format!("{key} lists 1 to {MAX_SIZE_EDGES} {what} [{unit}], not {}", edges.len())));
    }
    if !(edges.iter().all(|e| e.is_finite() && *e > 0.0) && edges.windows(2).all(|w| w[0] < w[1])) {
        return Err(error(format!("{key} must be finite {what} > 0 [{unit}] in increasing order")));
    }
    if faces.is_empty() {
        return Err(error(format!("{key} sorts the outflow of cloud.domain.faces: list an outlet there")));
    }
    Ok(edges)
}

//! `[fluid.profile]`: a gas that varies along one axis of the domain, as a plant's 1-D pipe model
//! of K finite volumes has it. The domain is cut along `axis` into `cells` equal cells; each cell
//! has its own fluid inputs (`fluid.velocity[k].x`, `fluid.density[k]`, …) and its own outputs
//! (`cloud.force_on_fluid[k].x`, `cloud.holdup[k]`, …).
//!
//! A parcel sees the values of the cell it is in (`interpolation = "cell"`, what a finite-volume
//! model means by them): the fluid it sees jumps where it crosses a face between two cells, and
//! the cloud's step locates that crossing on the parcel's own integration and goes on from there
//! in the next cell (`model/cloud/cells.rs`). Beyond the end cells' outer faces (outside the
//! domain) a parcel sees the end cell's fluid. With `interpolation = "linear"` it sees the values
//! interpolated linearly between the two nearest cell centres ([`Profile::shares`]), and the end
//! cells' beyond the end centres.

use toml::Spanned;

use super::error::Source;
use super::{CloudDomain, Located, SceneError};

/// The most cells a profile may have.
pub const MAX_CELLS: usize = 1000;

/// How a parcel's fluid follows from the cells' values.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Interpolation {
    /// The values of the cell the parcel is in.
    Cell,
    /// The values interpolated linearly between the cell centres on either side of the parcel
    /// (the end cell's beyond the end centres).
    Linear,
}

impl Interpolation {
    /// The name the scene file uses.
    pub const fn name(self) -> &'static str {
        match self {
            Interpolation::Cell => "cell",
            Interpolation::Linear => "linear",
        }
    }
}

/// A checked `[fluid.profile]`: the cells, and each cell's start values.
#[derive(Clone, Debug, PartialEq)]
pub struct Profile {
    /// The axis the cells follow (0, 1, 2 for x, y, z).
    pub axis: usize,
    /// The number of cells, K.
    pub cells: usize,
    /// The domain's extent along the axis \[m\]: cell k (from 0) spans
    /// `min + k·(max − min)/K` to `min + (k + 1)·(max − min)/K`.
    pub min: f64,
    /// See `min`.
    pub max: f64,
    /// The cells' width, (max − min)/K \[m\], and its inverse: the faces are `min + j·width`,
    /// and no cell lookup divides.
    pub width: (f64, f64),
    /// How a parcel sees the cells' values.
    pub interpolation: Interpolation,
    /// Start values of `fluid.velocity[k]` \[m/s\], one per cell.
    pub velocity: Located<Vec<[f64; 3]>>,
    /// Start values of `fluid.density[k]` \[kg/m³\], one per cell.
    pub density: Located<Vec<f64>>,
    /// Start values of `fluid.viscosity[k]` \[Pa·s\], one per cell.
    pub viscosity: Located<Vec<f64>>,
}

impl Profile {
    /// The cell (from 0) that holds `coordinate` along the axis: the end cells extend beyond
    /// the domain. A point on a face belongs to the cell above it.
    pub fn cell_of(&self, coordinate: f64) -> usize {
        let u = (coordinate - self.min) * self.width.1;
        let mut k = if u.is_nan() || u < 0.0 { 0 } else { (u as usize).min(self.cells - 1) };
        // The estimate may round across a face: the faces are those of `bounds`.
        if k > 0 && coordinate < self.face(k) {
            k -= 1;
        } else if k + 1 < self.cells && coordinate >= self.face(k + 1) {
            k += 1;
        }
        k
    }

    /// The cells whose values a point at `coordinate` along the axis sees, and their weights:
    /// its own cell's with weight 1 (`"cell"`), or (`"linear"`) the cells of the two nearest
    /// centres, weighted by nearness (the end cell's alone beyond the end centres). The weights
    /// add up to 1; the second cell's is 0 where only one counts.
    pub fn shares(&self, coordinate: f64) -> [(usize, f64); 2] {
        if self.interpolation == Interpolation::Cell {
            let k = self.cell_of(coordinate);
            return [(k, 1.0), (k, 0.0)];
        }
        // In units of cells from the first centre.
        let u = (coordinate - self.min) * self.width.1 - 0.5;
        // (Written so that a NaN coordinate takes the first cell.)
        #[allow(clippy::neg_cmp_op_on_partial_ord)]
        if !(u > 0.0) {
            return [(0, 1.0), (0, 0.0)];
        }
        let k = u.floor();
        if k >= (self.cells - 1) as f64 {
            return [(self.cells - 1, 1.0), (self.cells - 1, 0.0)];
        }
        let (k, upper) = (k as usize, u - k);
        [(k, 1.0 - upper), (k + 1, upper)]
    }

    /// The face between cells `j − 1` and `j` \[m\].
    fn face(&self, j: usize) -> f64 {
        self.min + self.width.0 * j as f64
    }

    /// The faces of cell `k` along the axis \[m\]: the end cells' outer faces are at infinity.
    pub fn bounds(&self, k: usize) -> (f64, f64) {
        let lo = if k == 0 { f64::NEG_INFINITY } else { self.face(k) };
        let hi = if k + 1 == self.cells { f64::INFINITY } else { self.face(k + 1) };
        (lo, hi)
    }
}

/// `[fluid.profile]` as written.
#[derive(Clone, Debug, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ProfileSection {
    /// `x`, `y` or `z`.
    pub axis: Spanned<String>,
    /// K, 1 to [`MAX_CELLS`].
    pub cells: Spanned<i64>,
    /// `cell` (the default).
    pub interpolation: Option<Spanned<String>>,
    /// One start velocity per cell \[m/s\] (instead of `[fluid] velocity`).
    pub velocity: Option<Spanned<Vec<[f64; 3]>>>,
    /// One start density per cell \[kg/m³\] (instead of `[fluid] density`).
    pub density: Option<Spanned<Vec<f64>>>,
    /// One start viscosity per cell \[Pa·s\] (instead of `[fluid] viscosity`).
    pub viscosity: Option<Spanned<Vec<f64>>>,
}

/// The one value `[fluid]` gives for every cell, or the list `[fluid.profile]` gives (never
/// both), as a list of `cells` values.
fn per_cell<T: Clone>(
    source: &Source,
    name: &str,
    one: &Located<T>,
    list: Option<Spanned<Vec<T>>>,
    cells: usize,
) -> Result<Located<Vec<T>>, SceneError> {
    let key = format!("fluid.profile.{name}");
    match list {
        None => Ok(Located { value: vec![one.value.clone(); cells], span: one.span.clone() }),
        Some(_) if one.span.is_some() => Err(source.error(
            one.span.clone(),
            &format!("fluid.{name}"),
            format!("fluid.{name} gives every cell one value and {key} one per cell: give one of the two"),
        )),
        Some(list) if list.get_ref().len() != cells => Err(source.error(
            Some(list.span()),
            &key,
            format!("{key} lists {} values: the profile has {cells} cells (one value per cell)", list.get_ref().len()),
        )),
        Some(list) => {
            let span = Some(list.span());
            Ok(Located { value: list.into_inner(), span })
        }
    }
}

/// The start values `[fluid]` gives (one for every cell where the profile lists none).
pub(super) struct Uniform<'a> {
    /// `fluid.velocity`.
    pub velocity: &'a Located<[f64; 3]>,
    /// `fluid.density`.
    pub density: &'a Located<f64>,
    /// `fluid.viscosity`.
    pub viscosity: &'a Located<f64>,
}

/// Reads `[fluid.profile]` of a scene whose cloud has `domain` (`None`: no cloud, or a cloud
/// without a domain, which a profile cannot divide).
pub(super) fn parse(
    source: &Source,
    raw: Spanned<ProfileSection>,
    domain: Option<&CloudDomain>,
    uniform: Uniform,
) -> Result<Profile, SceneError> {
    let span = raw.span();
    let raw = raw.into_inner();
    let Some(domain) = domain else {
        return Err(source.error(
            Some(span),
            "fluid.profile",
            "a profile divides the cloud's domain into cells: it needs a [cloud] with a [cloud.domain]",
        ));
    };
    let axis = match raw.axis.get_ref().as_str() {
        "x" => 0,
        "y" => 1,
        "z" => 2,
        other => {
            return Err(source.error(
                Some(raw.axis.span()),
                "fluid.profile.axis",
                format!("unknown axis \"{other}\" (one of: x, y, z)"),
            ));
        }
    };
    let (min, max) = (domain.min[axis], domain.max[axis]);
    if !(min.is_finite() && max.is_finite() && min < max) {
        return Err(source.error(
            Some(raw.axis.span()),
            "fluid.profile.axis",
            format!("the domain has no extent along {} to divide into cells", raw.axis.get_ref()),
        ));
    }
    let cells = *raw.cells.get_ref();
    if !(1..=MAX_CELLS as i64).contains(&cells) {
        return Err(source.error(
            Some(raw.cells.span()),
            "fluid.profile.cells",
            format!("fluid.profile.cells = {cells} is out of range [1, {MAX_CELLS}]"),
        ));
    }
    let cells = cells as usize;
    let interpolation = match raw.interpolation {
        None => Interpolation::Cell,
        Some(i) if i.get_ref() == "cell" => Interpolation::Cell,
        Some(i) if i.get_ref() == "linear" => Interpolation::Linear,
        Some(i) => {
            return Err(source.error(
                Some(i.span()),
                "fluid.profile.interpolation",
                format!("unknown interpolation \"{}\" (one of: cell, linear)", i.get_ref()),
            ));
        }
    };
    let width = (max - min) / cells as f64;
    Ok(Profile {
        axis,
        cells,
        min,
        max,
        width: (width, 1.0 / width),
        interpolation,
        velocity: per_cell(source, "velocity", uniform.velocity, raw.velocity, cells)?,
        density: per_cell(source, "density", uniform.density, raw.density, cells)?,
        viscosity: per_cell(source, "viscosity", uniform.viscosity, raw.viscosity, cells)?,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::Scene;

    /// A riser scene with `fluid` in its `[fluid]` table and `profile` as `[fluid.profile]`
    /// (line 9 on), with or without the cloud's domain.
    fn riser(fluid: &str, profile: &str, domain: bool) -> String {
        let domain = if domain { "[cloud.domain]\nmin = [-0.05, -0.05, 0.0]\nmax = [0.05, 0.05, 2.0]\n" } else { "" };
        format!(
            "[model]\nname = \"R\"\n[cloud]\ncount = 2\nradius = 5e-5\ninitial_position = [0.0, 0.0, 1.0]\n{domain}\
             [fluid]\n{fluid}[fluid.profile]\n{profile}"
        )
    }

    /// `text` is refused at `line` for `key`, saying `what`.
    fn refused(text: &str, line: usize, key: &str, what: &str) {
        let e = Scene::parse("riser.toml", text).expect_err("the scene must be refused");
        assert_eq!((e.line, e.key.as_str()), (Some(line), key), "{e}");
        assert!(e.message.contains(what), "{e}");
    }

    #[test]
    fn a_profile_takes_one_value_for_every_cell_or_a_list_of_one_per_cell() {
        let text = riser("density = 1.1\n", "axis = \"z\"\ncells = 4\nviscosity = [1, 2, 3, 4]\n", true);
        let p = Scene::parse("riser.toml", &text).unwrap().fluid.profile.expect("the scene has a profile");
        assert_eq!((p.axis, p.cells, p.min, p.max, p.interpolation), (2, 4, 0.0, 2.0, Interpolation::Cell));
        assert_eq!(p.density.value, vec![1.1; 4]);
        assert_eq!(p.viscosity.value, vec![1.0, 2.0, 3.0, 4.0]);
        assert_eq!(p.velocity.value, vec![[0.0; 3]; 4], "at rest, as the uniform fluid's default");
    }

    #[test]
    fn bad_profiles_are_refused_with_the_line_and_the_key() {
        let z = "axis = \"z\"\n";
        refused(&riser("", &format!("{z}cells = 0\n"), true), 13, "fluid.profile.cells", "out of range [1, 1000]");
        refused(&riser("", &format!("{z}cells = 1001\n"), true), 13, "fluid.profile.cells", "[1, 1000]");
        refused(&riser("", "axis = \"w\"\ncells = 2\n", true), 12, "fluid.profile.axis", "one of: x, y, z");
        refused(
            &riser("", &format!("{z}cells = 2\n"), false),
            8,
            "fluid.profile",
            "needs a [cloud] with a [cloud.domain]",
        );
        refused(
            &riser("", &format!("{z}cells = 3\ndensity = [1.0, 1.2]\n"), true),
            14,
            "fluid.profile.density",
            "lists 2 values: the profile has 3 cells",
        );
        refused(
            &riser("", &format!("{z}cells = 2\nvelocity = [[0.0, 0.0, 1.0]]\n"), true),
            14,
            "fluid.profile.velocity",
            "lists 1 values",
        );
        refused(
            &riser("density = 1.2\n", &format!("{z}cells = 2\ndensity = [1.0, 1.2]\n"), true),
            11,
            "fluid.density",
            "give one of the two",
        );
        refused(
            &riser("", &format!("{z}cells = 2\ninterpolation = \"cubic\"\n"), true),
            14,
            "fluid.profile.interpolation",
            "unknown interpolation \"cubic\" (one of: cell, linear)",
        );
        refused(
            &riser("", &format!("{z}cells = 2\nspacing = 1\n"), true),
            14,
            "fluid.profile.spacing",
            "unknown field",
        );
        // A domain with no extent along the axis is the domain's error already.
        let flat =
            riser("", &format!("{z}cells = 2\n"), true).replace("max = [0.05, 0.05, 2.0]", "max = [0.05, 0.05, 0.0]");
        refused(&flat, 7, "cloud.domain", "min < max");
    }

    fn profile(cells: usize) -> Profile {
        Profile {
            axis: 2,
            cells,
            min: 0.0,
            max: 2.0,
            width: (2.0 / cells as f64, cells as f64 / 2.0),
            interpolation: Interpolation::Cell,
            velocity: Located { value: vec![[0.0; 3]; cells], span: None },
            density: Located { value: vec![1.2; cells], span: None },
            viscosity: Located { value: vec![1.8e-5; cells], span: None },
        }
    }

    #[test]
    fn linear_shares_weigh_the_two_nearest_centres_and_the_end_cells_alone_beyond_the_end_centres() {
        // Four cells of 0.5 m from 0 to 2 m: centres at 0.25, 0.75, 1.25 and 1.75.
        let p = Profile { interpolation: Interpolation::Linear, ..profile(4) };
        let cases = [
            (-3.0, [(0, 1.0), (0, 0.0)]),
            (0.1, [(0, 1.0), (0, 0.0)]),
            (0.25, [(0, 1.0), (0, 0.0)]),
            (0.5, [(0, 0.5), (1, 0.5)]),
            (0.875, [(1, 0.75), (2, 0.25)]),
            (1.625, [(2, 0.25), (3, 0.75)]),
            (1.75, [(3, 1.0), (3, 0.0)]),
            (2.5, [(3, 1.0), (3, 0.0)]),
            (f64::NAN, [(0, 1.0), (0, 0.0)]),
        ];
        for (z, want) in cases {
            let got = p.shares(z);
            assert_eq!(got, want, "z = {z}");
            assert_eq!(got[0].1 + got[1].1, 1.0, "z = {z}");
        }
        // With "cell", the cell that holds the point, alone.
        let cell = profile(4);
        for z in [-1.0, 0.3, 0.5, 1.99, 7.0] {
            assert_eq!(cell.shares(z), [(cell.cell_of(z), 1.0), (cell.cell_of(z), 0.0)], "z = {z}");
        }
    }

    #[test]
    fn a_point_belongs_to_the_cell_whose_bounds_hold_it_and_the_end_cells_reach_beyond() {
        let p = profile(4);
        for (z, k) in [(-5.0, 0), (0.0, 0), (0.49, 0), (0.5, 1), (1.2, 2), (1.99, 3), (2.0, 3), (9.0, 3)] {
            assert_eq!(p.cell_of(z), k, "z = {z}");
            let (lo, hi) = p.bounds(k);
            assert!(lo <= z && z < hi || (z == 2.0 && k == 3), "z = {z} in cell {k}: ({lo}, {hi})");
        }
        assert_eq!(p.bounds(0), (f64::NEG_INFINITY, 0.5));
        assert_eq!(p.bounds(3), (1.5, f64::INFINITY));
        assert_eq!(profile(1).bounds(0), (f64::NEG_INFINITY, f64::INFINITY));
        // The faces the bounds name are the ones cell_of switches at, for every K.
        for cells in [3, 7, 64, 1000] {
            let p = profile(cells);
            for k in 1..cells {
                let face = p.bounds(k).0;
                assert_eq!(p.bounds(k - 1).1, face);
                assert_eq!(p.cell_of(face), k, "K = {cells}, face {k}");
                assert_eq!(p.cell_of(face - 1e-12), k - 1, "K = {cells}, below face {k}");
            }
        }
    }
}

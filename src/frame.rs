//! Axis conventions: where the x, y and z axes of a frame point, as three letters (FLU, RDF, NED) or a
//! preset name (ros, opencv, ned), and the changes `--world A:B`, `--body A:B` and `--axes A:B` make to
//! the rotations and poses a command reads: R′ = S_w R S_bᵀ, T′ = S_w T S_bᵀ (the arithmetic is the
//! core's, [`AxisMap`]).
//!
//! A body frame's letters are F/B (forward, back), L/R (left, right), U/D (up, down); a world frame's
//! N/S, E/W, U/D. Coordinates in a convention are found from those in a reference (FLU for bodies, ENU
//! for worlds) by the convention's own signed permutation, so the map between two conventions of one
//! kind is S = D_B D_Aᵀ.

use crate::diag::Error;
use crate::rotation::{AxisMap, Pose, Reexpression};
use crate::suggest::closest;
use std::fmt;
use std::str::FromStr;

/// The named conventions and their letters.
pub const PRESETS: [(&str, &str); 10] = [
    ("ros", "FLU"),
    ("flu", "FLU"),
    ("frd", "FRD"),
    ("opencv", "RDF"),
    ("ros-optical", "RDF"),
    ("opengl", "RUB"),
    ("unity", "RUF"),
    ("unreal", "FRU"),
    ("enu", "ENU"),
    ("ned", "NED"),
];

/// The kind of frame a convention's letters describe.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// A moving frame: F/B, L/R, U/D.
    Body,
    /// A reference frame on the earth: N/S, E/W, U/D.
    World,
}

impl Kind {
    fn describe(self) -> &'static str {
        match self {
            Kind::Body => "a body frame (F/B, L/R, U/D)",
            Kind::World => "a world frame (N/S, E/W, U/D)",
        }
    }
}

/// An axis convention: the directions of x, y and z.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Convention {
    /// The three letters, uppercase.
    letters: [u8; 3],
    kind: Kind,
    /// Coordinates in this convention from coordinates in the reference (FLU or ENU).
    from_reference: AxisMap,
}

/// A letter's direction: its axis in the reference, whether it points against it, and the kind of
/// frame it belongs to (none for U and D, which both have).
fn direction(letter: u8) -> Option<(usize, bool, Option<Kind>)> {
    Some(match letter {
        b'F' => (0, false, Some(Kind::Body)),
        b'B' => (0, true, Some(Kind::Body)),
        b'L' => (1, false, Some(Kind::Body)),
        b'R' => (1, true, Some(Kind::Body)),
        b'E' => (0, false, Some(Kind::World)),
        b'W' => (0, true, Some(Kind::World)),
        b'N' => (1, false, Some(Kind::World)),
        b'S' => (1, true, Some(Kind::World)),
        b'U' => (2, false, None),
        b'D' => (2, true, None),
        _ => return None,
    })
}

const HOW: &str = "an axis convention is three letters, the directions of x, y and z: one each of \
                   F/B, L/R, U/D for a body frame, or of N/S, E/W, U/D for a world frame; or a preset";

fn presets() -> String {
    PRESETS
        .map(|(name, letters)| format!("{name} ({letters})"))
        .join(", ")
}

impl FromStr for Convention {
    type Err = String;

    fn from_str(s: &str) -> Result<Convention, String> {
        let lower = s.to_ascii_lowercase().replace('_', "-");
        let letters = match PRESETS.iter().find(|(name, _)| *name == lower) {
            Some((_, letters)) => letters.to_string(),
            None => s.to_ascii_uppercase(),
        };
        let bytes = letters.as_bytes();
        let fail = |why: String| {
            let hint = closest(&lower, PRESETS.map(|(name, _)| name))
                .map(|name| format!(" (did you mean {name}?)"))
                .unwrap_or_default();
            Err(format!("'{s}' is no axis convention{hint}: {why}"))
        };
        let dirs: Option<Vec<_>> = bytes.iter().map(|&b| direction(b)).collect();
        let (3, Some(dirs)) = (bytes.len(), dirs) else {
            return fail(format!("{HOW}: {}", presets()));
        };
        let kinds: Vec<Kind> = dirs.iter().filter_map(|d| d.2).collect();
        if kinds.windows(2).any(|k| k[0] != k[1]) {
            return fail(format!(
                "it mixes the letters of a body frame (F/B, L/R) with those of a world frame \
                 (N/S, E/W); {HOW}"
            ));
        }
        for i in 0..3 {
            for j in 0..i {
                if dirs[i].0 == dirs[j].0 {
                    return fail(format!(
                        "{} and {} point along one line; {HOW}",
                        bytes[j] as char, bytes[i] as char
                    ));
                }
            }
        }
        let rows = [0, 1, 2].map(|i| (dirs[i].0, dirs[i].1));
        Ok(Convention {
            letters: [bytes[0], bytes[1], bytes[2]],
            kind: kinds[0],
            from_reference: AxisMap::new(rows).expect("three different axes"),
        })
    }
}

impl fmt::Display for Convention {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let [a, b, c] = self.letters;
        write!(f, "{}{}{}", a as char, b as char, c as char)
    }
}

impl Convention {
    /// The map of coordinates into this convention from those of the reference (FLU, ENU).
    pub fn reference_map(&self) -> AxisMap {
        self.from_reference
    }

    /// Whether the convention is right-handed.
    pub fn is_right_handed(&self) -> bool {
        self.from_reference.det() == 1
    }
}

/// A change of axes, FROM:TO.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Change {
    /// The convention the values are in.
    pub from: Convention,
    /// The convention they are wanted in.
    pub to: Convention,
}

impl FromStr for Change {
    type Err = String;

    fn from_str(s: &str) -> Result<Change, String> {
        let Some((from, to)) = s.split_once(':') else {
            return Err(format!(
                "'{s}' is not FROM:TO: a change of axes names two conventions, as enu:ned or \
                 unity:ros"
            ));
        };
        let (from, to): (Convention, Convention) = (from.parse()?, to.parse()?);
        if from.kind != to.kind {
            return Err(format!(
                "{from} is {} and {to} {}: they share no directions to map between; map a body \
                 frame to a body frame, or a world frame to a world frame",
                from.kind.describe(),
                to.kind.describe()
            ));
        }
        Ok(Change { from, to })
    }
}

impl Change {
    /// The map of coordinates: S = D_to D_fromᵀ.
    pub fn map(&self) -> AxisMap {
        self.to
            .from_reference
            .after(&self.from.from_reference.inverse())
    }

    /// Whether the change turns a right-handed frame into a left-handed one, or back.
    fn flips(&self) -> bool {
        self.map().det() == -1
    }
}

impl fmt::Display for Change {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}:{}", self.from, self.to)
    }
}

/// The changes of axes of a run: of the reference frame and of the moving frame (none where both
/// are left as they are, so that a run without them pays one branch a record).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Frames {
    change: Option<Reexpression>,
}

impl Frames {
    /// The changes `--world`, `--body` and `--axes` ask for (`--axes` is both at once). Refused where
    /// one frame changes handedness and the other does not: the result would be a reflection.
    pub fn new(
        world: Option<Change>,
        body: Option<Change>,
        axes: Option<Change>,
    ) -> Result<Frames, Error> {
        let (world, body) = match axes {
            Some(axes) => (Some(axes), Some(axes)),
            None => (world, body),
        };
        let flips = |c: &Option<Change>| c.is_some_and(|c| c.flips());
        if flips(&world) != flips(&body) {
            let (flipping, other, name) = if flips(&world) {
                (world, "--body", "--world")
            } else {
                (body, "--world", "--body")
            };
            let c = flipping.expect("a change that flips");
            return Err(Error::usage(format!(
                "{name} {c} turns a {} frame into a {} one, and {other} does not: the result would \
                 be a reflection, not a rotation; change the handedness of both frames (--axes \
                 {c}, or {other} with a change of handedness too) or of neither",
                handedness(c.from),
                handedness(c.to)
            )));
        }
        let map = |c: Option<Change>| c.map_or(AxisMap::IDENTITY, |c| c.map());
        let (world, body) = (map(world), map(body));
        if (world, body) == (AxisMap::IDENTITY, AxisMap::IDENTITY) {
            return Ok(Frames::default());
        }
        Ok(Frames {
            change: Some(
                Reexpression::new(world, body).expect("the handedness of both maps was checked"),
            ),
        })
    }

    /// A pose (or rotation) of the body in the world, re-expressed: S_w T S_bᵀ.
    #[inline]
    pub fn pose(&self, pose: &Pose) -> Pose {
        match &self.change {
            None => *pose,
            Some(change) => change.pose(pose),
        }
    }

    /// Whether turns about z stay turns about z once re-expressed (no change of frames, or changes
    /// that keep the plane): planar values are compared and reported in the plane only then.
    pub fn keep_the_plane(&self) -> bool {
        let quarter = crate::rotation::Rotation::from_angle(crate::rotation::Angle::degrees(90.0))
            .expect("a finite angle");
        self.pose(&Pose::from(quarter)).rotation.tilt() == 0.0
    }

    /// A point or vector given in the body frame's old axes, in the world frame's new axes once the
    /// pose has moved it: S_w applied to the result.
    pub fn world_point(&self, v: [f64; 3]) -> [f64; 3] {
        self.change.map_or(v, |c| c.world(v))
    }
}

fn handedness(c: Convention) -> &'static str {
    if c.is_right_handed() {
        "right-handed"
    } else {
        "left-handed"
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn change(s: &str) -> Change {
        s.parse().unwrap()
    }

    fn matrix(s: &str) -> [[i8; 3]; 3] {
        change(s).map().matrix()
    }

    #[test]
    fn presets_and_letters() {
        assert_eq!(matrix("ros:flu"), [[1, 0, 0], [0, 1, 0], [0, 0, 1]]);
        // ENU to NED: N = y, E = x, D = −z.
        assert_eq!(matrix("enu:ned"), [[0, 1, 0], [1, 0, 0], [0, 0, -1]]);
        // FLU to RDF (the optical frame): R = −L, D = −U, F = F.
        assert_eq!(matrix("ros:opencv"), [[0, -1, 0], [0, 0, -1], [1, 0, 0]]);
        assert_eq!(matrix("ROS:Ros_Optical"), matrix("flu:rdf"));
        // RDF to RUB: y and z reversed.
        assert_eq!(matrix("opencv:opengl"), [[1, 0, 0], [0, -1, 0], [0, 0, -1]]);
        // Unity (RUF) to ROS (FLU): F = z, L = −x, U = y.
        assert_eq!(matrix("unity:ros"), [[0, 0, 1], [-1, 0, 0], [0, 1, 0]]);
        assert_eq!(change("unity:ros").map().det(), -1);
        assert!(!"unreal".parse::<Convention>().unwrap().is_right_handed());
        assert!("ned".parse::<Convention>().unwrap().is_right_handed());
    }

    #[test]
    fn bad_conventions_say_why() {
        let err = |s: &str| s.parse::<Change>().unwrap_err();
        assert!(err("flu:ned")
            .contains("FLU is a body frame (F/B, L/R, U/D) and NED a world frame (N/S, E/W, U/D)"));
        assert!(err("fbu:flu").contains("F and B point along one line"));
        assert!(err("fln:flu").contains("mixes the letters"));
        assert!(err("opencvv:ros").contains("did you mean opencv?"));
        assert!(err("ros").contains("is not FROM:TO"));
        assert!(err("xyz:ros").contains("a preset: ros (FLU)"));
    }

    #[test]
    fn handedness_must_change_on_both_frames_or_neither() {
        let c = |s: &str| Some(change(s));
        assert!(Frames::new(None, None, c("unity:ros")).is_ok());
        assert!(Frames::new(c("unity:ros"), c("unreal:flu"), None).is_ok());
        let e = Frames::new(None, c("flu:ruf"), None)
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("--body FLU:RUF turns a right-handed frame into a left-handed one"),
            "{e}"
        );
        assert!(Frames::new(c("enu:ned"), c("flu:frd"), None).is_ok());
    }
}

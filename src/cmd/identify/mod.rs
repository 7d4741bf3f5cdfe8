//! `rot identify VALUES --as LITERAL`: which convention are these numbers in? Every reading `rot`
//! knows for that many values (forms; the 24 Euler sequences in radians and degrees, in the
//! sequence's order and by axis; quaternions w-first and w-last; matrices active and passive; each
//! reading also of the inverse) is tried against the rotation the values are known to be, and the
//! readings that reproduce it within what the digits given allow are printed, best first, as the
//! options that read the values so. Several pairs (a CSV or JSON stream) narrow the readings down.

mod pairs;

use super::write_stdout;
use crate::cli::IdentifyArgs;
use crate::diag::{Diagnostics, Error, Location};
use crate::form::{AngleOrder, Form, FormOptions, QuatOrder, Role};
use crate::format::short;
use crate::frame::Frames;
use crate::plan::Plan;
use crate::rotation::{AngleUnit, Axis};
use crate::value::parse_value;
use pairs::{pairs, Pair};
use std::f64::consts::PI;

/// What an Euler reading is: whether it is of a pose, whether in degrees, and its three turns in
/// the order of the product, each about an axis by one of the values, negated or not.
type Key = (bool, bool, [(Axis, usize, bool); 3]);

/// One way of reading the values.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Reading {
    /// The form, an Euler form by axis or in its sequence's order.
    form: Form,
    degrees: bool,
    passive: bool,
    /// The values are of the inverse.
    inverse: bool,
    /// The values of a `tq` are the quaternion first, then the translation (COLMAP's QW QX QY QZ TX
    /// TY TZ), which no form of rot's is.
    quat_first: bool,
}

impl Reading {
    fn options(&self) -> FormOptions {
        FormOptions {
            unit: if self.degrees {
                AngleUnit::Degrees
            } else {
                AngleUnit::Radians
            },
            tolerance: f64::INFINITY,
            passive: self.passive,
            ..FormOptions::default()
        }
    }

    /// How far the reading is from the plainest ones, to spell a reading the plainest way it has:
    /// an order by axis, each angle counted the other way, an inverse.
    fn complexity(&self) -> usize {
        let order = self.form.angle_order().map_or(0, |o| 1 + o.negations());
        order + usize::from(self.inverse) + usize::from(self.quat_first)
    }

    /// The command that reads the values so.
    fn command(&self) -> String {
        let mut s = String::from(if self.inverse {
            "rot invert"
        } else {
            "rot convert"
        });
        let kind = self.form.kind().row().names[0].name;
        s.push_str(&format!(" --from {kind}"));
        if let Some(seq) = self.form.sequence() {
            s.push_str(&format!(" --seq {seq}"));
        }
        if self.form.order() == Some(QuatOrder::ScalarLast) {
            s.push_str(" --scalar-last");
        }
        if let Some(order) = self.form.angle_order() {
            // = before an order that starts with a sign, which would read as an option.
            let eq = if order.negations() > 0 { "=" } else { " " };
            s.push_str(&format!(" --angle-order{eq}{order}"));
        }
        if self.passive {
            s.push_str(" --passive");
        }
        if self.degrees {
            s.push_str(" -d");
        }
        if self.quat_first {
            s.push_str(" (the values are the quaternion, then the translation, as COLMAP's QW QX QY QZ TX TY TZ: give the translation first)");
        }
        s
    }

    /// What makes two readings one: an Euler reading is the product of its three turns, each about
    /// an axis by one of the values, negated or not (an inverse reverses the product and negates
    /// every turn), so that intrinsic ABC and extrinsic cba by the same axes are one reading, and
    /// the inverse of one is another by axis. Other readings are their own.
    fn key(&self) -> Option<Key> {
        let seq = self.form.sequence()?;
        let places = self
            .form
            .angle_order()
            .map_or(Ok([(0, false), (1, false), (2, false)]), |o| o.places(seq));
        let places = places.ok()?;
        let axes = seq.axes();
        let mut factors: [(Axis, usize, bool); 3] =
            std::array::from_fn(|j| (axes[j], places[j].0, places[j].1));
        if !seq.is_intrinsic() {
            factors.reverse();
        }
        if self.inverse {
            factors.reverse();
            for f in &mut factors {
                f.2 = !f.2;
            }
        }
        Some((self.form.is_pose(), self.degrees, factors))
    }

    /// The residuals allowed for `pair`, of the rotation (radians) and of the translation: two
    /// quanta of its least precise number (a degree as π/180 rad), what rounding each value by half
    /// a quantum can do to four quaternion components or three angles; at least 1e-12.
    fn tolerance(&self, pair: &Pair) -> (f64, f64) {
        let roles = self.form.kind().row().values;
        let (mut rotation, mut translation) = pair.known_quanta;
        for (spec, q) in roles.iter().zip(self.values(&pair.quanta)) {
            match spec.role {
                Role::Translation => translation = translation.max(q),
                Role::Angle if self.degrees => rotation = rotation.max(q * PI / 180.0),
                Role::Angle | Role::Number => rotation = rotation.max(q),
                Role::LastRow => {}
            }
        }
        (2.0 * rotation + 1e-12, 2.0 * translation + 1e-9)
    }

    /// The values in the order of the form (a quaternion given first moved after the translation).
    fn values<T: Copy>(&self, values: &[T]) -> Vec<T> {
        if self.quat_first {
            [&values[4..], &values[..4]].concat()
        } else {
            values.to_vec()
        }
    }
}

/// Every reading of `n` values, the plainest spellings first.
fn readings(n: usize) -> Vec<Reading> {
    let plain = |form| Reading {
        form,
        degrees: false,
        passive: false,
        inverse: false,
        quat_first: false,
    };
    let mut base = Vec::new();
    // (The planar forms are not conventions of rotations in space: a turn about z in them is
    // also one of a form in space, which the reading names.)
    for form in Form::all().filter(|f| f.value_count() == n && !f.is_planar()) {
        for degrees in [false, true] {
            if degrees && !form.kind().has_angles() {
                continue;
            }
            base.push(Reading {
                degrees,
                ..plain(form)
            });
            // By axis, in every order, each angle counted either way, where that is not the
            // sequence's own order.
            let by_axis = AngleOrder::all().filter_map(|order| match form {
                Form::Euler(seq, _) if order.places(seq).is_ok() => {
                    Some(Form::Euler(seq, Some(order)))
                }
                Form::TEuler(seq, _) if order.places(seq).is_ok() => {
                    Some(Form::TEuler(seq, Some(order)))
                }
                _ => None,
            });
            for form in by_axis {
                let order = form.angle_order().expect("by axis");
                if !order.is_sequence_order(form.sequence().expect("euler")) {
                    base.push(Reading {
                        degrees,
                        ..plain(form)
                    });
                }
            }
        }
        match form {
            Form::Matrix | Form::Pose | Form::Pose34 => base.push(Reading {
                passive: true,
                ..plain(form)
            }),
            Form::Tq(_) => base.push(Reading {
                quat_first: true,
                ..plain(form)
            }),
            _ => {}
        }
    }
    // The inverse of each, but of matrices, whose inverse is the passive reading.
    let inverses: Vec<Reading> = base
        .iter()
        .filter(|r| !matches!(r.form, Form::Matrix | Form::Pose | Form::Pose34))
        .map(|r| Reading {
            inverse: true,
            ..*r
        })
        .collect();
    base.extend(inverses);
    base.sort_by_key(Reading::complexity);
    base
}

/// A reading's fit: the largest rotation residual (radians) and translation residual over the pairs,
/// and whether every pair is within its tolerance.
#[derive(Clone, Copy, Debug)]
struct Fit {
    rotation: f64,
    translation: Option<f64>,
    fits: bool,
}

fn fit(reading: &Reading, pairs: &[Pair], frames: &Frames) -> Option<Fit> {
    let options = reading.options();
    let mut result = Fit {
        rotation: 0.0,
        translation: None,
        fits: true,
    };
    for pair in pairs {
        let pose = reading
            .form
            .read(&reading.values(&pair.values), &options)
            .ok()?
            .pose;
        let pose = frames.pose(&if reading.inverse {
            pose.inverse()
        } else {
            pose
        });
        let (angle, _) = pose.rotation.angle_to(&pair.known.rotation);
        let (rotation_tol, translation_tol) = reading.tolerance(pair);
        result.rotation = result.rotation.max(angle);
        result.fits &= angle <= rotation_tol;
        if pair.known_is_pose && reading.form.is_pose() {
            let d = pose.distance_to(&pair.known);
            result.translation = Some(result.translation.map_or(d, |t: f64| t.max(d)));
            result.fits &= d <= translation_tol * (1.0 + norm(pair.known.translation));
        }
    }
    Some(result)
}

fn norm(t: [f64; 3]) -> f64 {
    t.iter().map(|x| x * x).sum::<f64>().sqrt()
}

/// Runs `rot identify`.
pub fn run(args: &IdentifyArgs, diag: &mut Diagnostics) -> Result<(), Error> {
    let plan = Plan::new(
        &Default::default(),
        &Default::default(),
        &args.report,
        &args.stream,
    )?;
    let frames = args.frames.settle()?;
    let mut pairs = pairs(args, &plan)?;
    if pairs.is_empty() {
        return Err(Error::usage("no pairs to identify: the input is empty"));
    }
    let n = pairs[0].values.len();
    if let Some(other) = pairs.iter().find(|p| p.values.len() != n) {
        return Err(Error::input(
            other.at,
            format!(
                "{} values, where the first pair has {n}: every pair's values are read alike",
                other.values.len()
            ),
        ));
    }
    let candidates = readings(n);
    if candidates.is_empty() {
        return Err(Error::usage(format!(
            "{n} values are no form of rot's: 3 are Euler angles or a rotation vector, 4 a \
             quaternion or axis-angle, 6 a translation and Euler angles, 7 a translation and a \
             quaternion, 9 a matrix, 12 and 16 pose matrices"
        )));
    }
    if let Some(tolerance) = &args.tolerance {
        let v = parse_value(tolerance).map_err(|e| Error::usage(format!("--tolerance: {e}")))?;
        let radians = crate::form::angle_of(v, &FormOptions::default())
            .0
            .to_radians();
        for pair in &mut pairs {
            pair.quanta.fill(0.0);
            pair.known_quanta = (radians / 2.0, radians / 2.0);
        }
    }
    // The readings grouped into those that are one (the plainest spelling first), each group with
    // its fit; then the groups by their residual.
    let mut groups: Vec<(Reading, Fit, Vec<Reading>)> = Vec::new();
    for reading in &candidates {
        let Some(f) = fit(reading, &pairs, &frames) else {
            continue;
        };
        let key = reading.key();
        match groups
            .iter_mut()
            .find(|g| key.is_some() && g.0.key() == key)
        {
            Some(group) => group.2.push(*reading),
            // A passive matrix is also the inverse of the active one.
            None if reading.passive => {
                let inverse = Reading {
                    passive: false,
                    inverse: true,
                    ..*reading
                };
                groups.push((*reading, f, vec![inverse]))
            }
            None => groups.push((*reading, f, Vec::new())),
        }
    }
    groups.sort_by(|a, b| a.1.rotation.total_cmp(&b.1.rotation));
    let (fitting, rest): (Vec<_>, Vec<_>) = groups.into_iter().partition(|g| g.1.fits);
    if fitting.is_empty() {
        let nearest: Vec<String> = rest
            .iter()
            .take(3)
            .map(|(r, f, _)| format!("{} ({} rad)", r.command(), short(f.rotation)))
            .collect();
        let allowed = candidates[0].tolerance(&pairs[0]).0;
        return Err(Error::input(
            Location::Arguments,
            format!(
                "no reading of the {n} values gives the known rotation{} within {} rad{}; the \
                 nearest: {}",
                if pairs.len() > 1 {
                    " for every pair"
                } else {
                    ""
                },
                short(allowed),
                if args.tolerance.is_some() {
                    " (--tolerance)"
                } else {
                    " (what the digits given allow; --tolerance widens it)"
                },
                nearest.join(", ")
            ),
        ));
    }
    let mut out = String::new();
    for (reading, f, same) in &fitting {
        out.push_str(&format!(
            "{:<14} {}",
            format!("{} rad", short(f.rotation)),
            reading.command()
        ));
        if let Some(t) = f.translation {
            out.push_str(&format!("  (translation off by {})", short(t)));
        }
        for other in same.iter().take(SPELLINGS) {
            out.push_str(&format!("  = {}", other.command()));
        }
        if same.len() > SPELLINGS {
            let more = same.len() - SPELLINGS;
            let s = if more == 1 { "" } else { "s" };
            out.push_str(&format!("  (and {more} more spelling{s})"));
        }
        out.push('\n');
    }
    write_stdout(out.as_bytes())?;
    if fitting.len() > 1 {
        diag.note(&format!(
            "{} readings fit {}: {} cannot tell them apart (a rotation about one axis, or by a \
             small angle, fits many); {}",
            fitting.len(),
            if pairs.len() == 1 {
                "the pair".to_string()
            } else {
                format!("all {} pairs", pairs.len())
            },
            if pairs.len() == 1 { "it" } else { "they" },
            "a pair whose rotation turns about all three axes by large angles tells more"
        ))?;
    }
    Ok(())
}

/// How many other spellings of one reading a line shows.
const SPELLINGS: usize = 1;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn readings_by_count() {
        // 24 sequences × 2 units; the 12 Tait-Bryan ones by axis in 48 orders but their own × 2
        // units; rotation vectors × 2 units; and each inverted.
        assert_eq!(readings(3).len(), 2 * (48 + 12 * 47 * 2 + 2));
        // Quaternions in two orders, axis-angle × 2 units; inverted.
        assert_eq!(readings(4).len(), 2 * 4);
        // A matrix, active and passive (the inverse).
        assert_eq!(readings(9).len(), 2);
        // tq in two orders, each also with the quaternion first; inverted.
        assert_eq!(readings(7).len(), 2 * 4);
        assert!(readings(5).is_empty());
    }

    #[test]
    fn readings_that_are_one() {
        let euler = |seq: &str, order: Option<&str>, inverse| Reading {
            form: Form::Euler(seq.parse().unwrap(), order.map(|o| o.parse().unwrap())),
            degrees: true,
            passive: false,
            inverse,
            quat_first: false,
        };
        // Intrinsic XYZ is extrinsic zyx by axis.
        assert_eq!(
            euler("XYZ", None, false).key(),
            euler("zyx", Some("xyz"), false).key()
        );
        // The inverse of ZYX is XYZ by axis, each angle the other way.
        assert_eq!(
            euler("ZYX", None, true).key(),
            euler("XYZ", Some("-z,-y,-x"), false).key()
        );
        assert_ne!(
            euler("ZYX", None, false).key(),
            euler("XYZ", None, false).key()
        );
        // The plainest spelling comes first.
        assert!(
            euler("ZYX", None, true).complexity()
                < euler("XYZ", Some("-z,-y,-x"), false).complexity()
        );
    }
}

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
    /// The form, an Euler form by axis (x, y, z) or in its sequence's order.
    form: Form,
    degrees: bool,
    passive: bool,
    /// The values are of the inverse.
    inverse: bool,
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
            s.push_str(&format!(" --angle-order {order}"));
        }
        if self.passive {
            s.push_str(" --passive");
        }
        if self.degrees {
            s.push_str(" -d");
        }
        s
    }

    /// What makes two readings one: an Euler reading is the product of its three turns, each about
    /// an axis by one of the values (negated in an inverse), so intrinsic ABC and extrinsic cba by
    /// axis are the same reading. Other readings are their own.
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
        for (spec, q) in roles.iter().zip(&pair.quanta) {
            match spec.role {
                Role::Translation => translation = translation.max(*q),
                Role::Angle if self.degrees => rotation = rotation.max(q * PI / 180.0),
                Role::Angle | Role::Number => rotation = rotation.max(*q),
                Role::LastRow => {}
            }
        }
        (2.0 * rotation + 1e-12, 2.0 * translation + 1e-9)
    }
}

/// Every reading of `n` values.
fn readings(n: usize) -> Vec<Reading> {
    let plain = |form| Reading {
        form,
        degrees: false,
        passive: false,
        inverse: false,
    };
    let mut base = Vec::new();
    for form in Form::all().filter(|f| f.value_count() == n) {
        let angles = form.kind().has_angles();
        for degrees in [false, true] {
            if degrees && !angles {
                continue;
            }
            base.push(Reading {
                degrees,
                ..plain(form)
            });
            // By axis, where that is not the sequence's own order.
            let xyz = AngleOrder::xyz();
            let by_axis = match form {
                Form::Euler(seq, _) if xyz.places(seq).is_ok() && !xyz.is_sequence_order(seq) => {
                    Some(Form::Euler(seq, Some(xyz)))
                }
                Form::TEuler(seq, _) if xyz.places(seq).is_ok() && !xyz.is_sequence_order(seq) => {
                    Some(Form::TEuler(seq, Some(xyz)))
                }
                _ => None,
            };
            if let Some(form) = by_axis {
                base.push(Reading {
                    degrees,
                    ..plain(form)
                });
            }
        }
        if matches!(form, Form::Matrix | Form::Pose | Form::Pose34) {
            base.push(Reading {
                passive: true,
                ..plain(form)
            });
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

fn fit(reading: &Reading, pairs: &[Pair]) -> Option<Fit> {
    let options = reading.options();
    let mut result = Fit {
        rotation: 0.0,
        translation: None,
        fits: true,
    };
    for pair in pairs {
        let pose = reading.form.read(&pair.values, &options).ok()?.pose;
        let pose = if reading.inverse {
            pose.inverse()
        } else {
            pose
        };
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
    let mut fits: Vec<(Reading, Fit)> = candidates
        .iter()
        .filter_map(|r| fit(r, &pairs).map(|f| (*r, f)))
        .collect();
    fits.sort_by(|a, b| a.1.rotation.total_cmp(&b.1.rotation));
    // One line per reading; the same reading under other spellings follows it after "=".
    let mut lines: Vec<(Reading, Fit, Vec<Reading>)> = Vec::new();
    for (reading, f) in fits.iter().filter(|(_, f)| f.fits) {
        match lines
            .iter_mut()
            .find(|l| l.0.key().is_some() && l.0.key() == reading.key())
        {
            Some(line) => line.2.push(*reading),
            // A passive matrix is also the inverse of the active one.
            None if reading.passive => {
                let inverse = Reading {
                    passive: false,
                    inverse: true,
                    ..*reading
                };
                lines.push((*reading, *f, vec![inverse]))
            }
            None => lines.push((*reading, *f, Vec::new())),
        }
    }
    if lines.is_empty() {
        let nearest: Vec<String> = fits
            .iter()
            .take(3)
            .map(|(r, f)| format!("{} ({} rad)", r.command(), short(f.rotation)))
            .collect();
        return Err(Error::input(
            Location::Arguments,
            format!(
                "no reading of the {n} values gives the known rotation{}; the nearest: {}",
                if pairs.len() > 1 {
                    " for every pair"
                } else {
                    ""
                },
                nearest.join(", ")
            ),
        ));
    }
    let mut out = String::new();
    for (reading, f, same) in &lines {
        out.push_str(&format!("{:<10} {}", short(f.rotation), reading.command()));
        if let Some(t) = f.translation {
            out.push_str(&format!("  (translation off by {})", short(t)));
        }
        for other in same {
            out.push_str(&format!("  = {}", other.command()));
        }
        out.push('\n');
    }
    write_stdout(out.as_bytes())?;
    if lines.len() > 1 {
        diag.note(&format!(
            "{} readings fit {}: {} cannot tell them apart (a rotation about one axis, or by a \
             small angle, fits many); {}",
            lines.len(),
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn readings_by_count() {
        // 24 sequences × 2 units, 12 Tait-Bryan sequences by axis (but xyz and XYZ, in that order
        // already) × 2 units, rotation vectors × 2 units; and each inverted.
        assert_eq!(readings(3).len(), 2 * (48 + 2 * 10 + 2));
        // Quaternions in two orders, axis-angle × 2 units; inverted.
        assert_eq!(readings(4).len(), 2 * 4);
        // A matrix, active and passive (the inverse).
        assert_eq!(readings(9).len(), 2);
        assert!(readings(5).is_empty());
    }
}

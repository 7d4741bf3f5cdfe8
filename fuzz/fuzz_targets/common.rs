//! What every stream target asserts: each record's output is finite, reads back to the same rotation
//! within the accuracy bar, and no record is lost.
#![allow(dead_code)]

use rot::cli::OnError;
use rot::diag::{Diagnostics, Error};
use rot::form::{AngleOrder, Form, FormError, FormOptions};
use rot::io::sink::Sink;
use rot::io::{Format, Layout, Reader, Writer};
use rot::rotation::AngleUnit;
use rot::stream::{map, Run};
use std::io::Write;
use std::sync::{Arc, Mutex};

/// Every form: both quaternion orders, the 24 Euler sequences (the Tait-Bryan ones also by axis, as
/// Unreal's pitch, yaw, roll) and the pose forms included.
pub fn forms() -> Vec<Form> {
    let order: AngleOrder = "-y,z,-x".parse().expect("an angle order");
    let by_axis = Form::all().filter_map(move |f| match f {
        Form::Euler(seq, None) if order.places(seq).is_ok() => Some(Form::Euler(seq, Some(order))),
        Form::TEuler(seq, None) if order.places(seq).is_ok() => {
            Some(Form::TEuler(seq, Some(order)))
        }
        _ => None,
    });
    Form::all().chain(by_axis).collect()
}

/// The trajectory format the byte `b` picks, with the form of its poses.
pub fn trajectory(b: u8) -> (Format, Form) {
    let format = [Format::Tum, Format::Kitti, Format::Euroc][b as usize % 3];
    (
        format,
        Form::of_trajectory(format).expect("a trajectory format"),
    )
}

/// The form the byte `b` picks.
pub fn form(b: u8) -> Form {
    let all = forms();
    all[b as usize % all.len()]
}

/// The options the byte `flags` picks.
pub fn options(flags: u8) -> FormOptions {
    FormOptions {
        unit: if flags & 1 == 1 {
            AngleUnit::Degrees
        } else {
            AngleUnit::Radians
        },
        passive: flags & 2 == 2,
        ..FormOptions::default()
    }
}

/// Reads every record of `reader`: values that read as a rotation must give finite output in every
/// form, which must read back to the same rotation. Returns the number of records.
pub fn check_records(mut reader: Reader, from: Form, options: &FormOptions) -> usize {
    let mut values = Vec::new();
    let mut records = 0;
    while let Ok(Some(_)) = reader.next_record(&mut ()) {
        records += 1;
        if reader.values(&mut values).is_err() {
            continue;
        }
        let Ok(read) = from.read(&values, options) else {
            continue;
        };
        for to in forms() {
            // (A twist's v is up to π/2 times |t|: past the largest double for a translation past
            // 1.1e308.)
            if to == Form::Twist && read.pose.translation.iter().any(|t| t.abs() > 1e307) {
                continue;
            }
            let mut out = vec![0.0; to.value_count()];
            // A planar form refuses what is not in the plane (past the tolerance), and drops what
            // tilts or lifts it within.
            let (tilt, height) = (read.pose.rotation.tilt(), read.pose.translation[2]);
            match to.write(&read.pose, read.error, options, &mut out) {
                Err(FormError::OutOfPlane { .. }) if to.is_planar() && !options.project => {
                    assert!(tilt > options.tolerance || height != 0.0, "{to}");
                    continue;
                }
                Err(e) => panic!("{to}: {e}"),
                Ok(_) => {}
            }
            assert!(out.iter().all(|x| x.is_finite()), "{to}: {out:?}");
            let back: Vec<_> = out.iter().map(|&x| rot::value::Value::plain(x)).collect();
            let loose = FormOptions {
                tolerance: f64::INFINITY,
                ..*options
            };
            let again = to.read(&back, &loose).expect("output reads back");
            let (angle, _) = read.pose.rotation.angle_to(&again.pose.rotation);
            // A translation is written as it is, but for a passive pose matrix, which holds −C t,
            // and a twist, which holds J⁻¹ t: read back, t = −Cᵀ(−C t) and J J⁻¹ t are t to
            // rounding (of the largest component: J mixes them).
            let passive = options.passive
                && matches!(to, Form::Pose | Form::Pose34 | Form::Pose2Matrix)
                || to == Form::Twist;
            // (A planar pose holds x y: its height is dropped, within the tolerance.)
            let n = if to.is_planar() { 2 } else { 3 };
            if to.is_pose() && !passive {
                assert_eq!(
                    again.pose.translation[..n],
                    read.pose.translation[..n],
                    "{to}: {out:?}"
                );
            } else if to.is_pose() {
                let t = read.pose.translation;
                let scale = t.iter().fold(f64::MIN_POSITIVE, |m, x| m.max(x.abs()));
                for (a, b) in again.pose.translation[..n].iter().zip(t) {
                    assert!((a - b).abs() <= 8.0 * f64::EPSILON * scale, "{to}: {out:?}");
                }
            }
            let dropped = if to.is_planar() { tilt } else { 0.0 };
            assert!(
                angle <= 32.0 * f64::EPSILON + dropped * (1.0 + 1e-9),
                "{to}: {out:?} is {angle} rad off"
            );
        }
    }
    records
}

/// A writer into a shared buffer, to read what a run wrote.
#[derive(Clone, Default)]
pub struct Shared(pub Arc<Mutex<Vec<u8>>>);

impl Write for Shared {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        self.0.lock().expect("not poisoned").extend_from_slice(buf);
        Ok(buf.len())
    }
    fn flush(&mut self) -> std::io::Result<()> {
        Ok(())
    }
}

/// A writer of `to` in `format` into `out`, laid out for the records of `reader`.
pub fn writer(to: Form, format: Format, reader: &Reader, out: &Shared) -> Writer {
    let layout = Layout {
        items: vec![*to.item()],
        keep_input: false,
        delimiter: b',',
        header: true,
        labelled: false,
        precision: None,
    };
    let sink = Sink::new(Box::new(out.clone()), None);
    Writer::new(format, sink, layout, reader.source())
}

/// Runs a whole conversion of `reader` from `from` to `to` with `--on-error pass`, writing `format`,
/// and returns what it wrote (None where the stream itself ended in an error, such as an unclosed
/// JSON array).
pub fn convert(
    mut reader: Reader,
    from: Form,
    to: Form,
    options: &FormOptions,
    format: Format,
) -> Option<Vec<u8>> {
    let out = Shared::default();
    let mut writer = writer(to, format, &reader, &out);
    let mut diag = Diagnostics::silent();
    let mut run = Run::new(&mut diag, OnError::Pass);
    let opts = *options;
    let result = map(
        &mut run,
        &mut reader,
        &mut writer,
        to.value_count(),
        |values, at, _, results| {
            let read = from.read(values, &opts).map_err(|e| Error::input(at, e))?;
            to.write(&read.pose, read.error, &opts, results)
                .map_err(|e| Error::input(at, e))?;
            Ok(())
        },
    );
    let text = out.0.lock().expect("not poisoned").clone();
    result.ok().map(|()| text)
}

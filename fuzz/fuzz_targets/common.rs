//! What every stream target asserts: each record's output is finite, reads back to the same rotation
//! within the accuracy bar, and no record is lost.
#![allow(dead_code)]

use rot::cli::OnError;
use rot::cmd::stream::{run, Records};
use rot::diag::Diagnostics;
use rot::form::{Form, FormOptions};
use rot::io::{Format, Item, Layout, Reader, Writer};
use rot::rotation::{AngleUnit, EulerSequence};
use std::cell::RefCell;
use std::io::Write;
use std::rc::Rc;

/// Every form, the 24 Euler sequences and the pose forms included.
pub fn forms() -> Vec<Form> {
    let mut f = vec![Form::Matrix, Form::Quat, Form::AxisAngle, Form::Rotvec];
    f.extend(EulerSequence::all().map(Form::Euler));
    f.extend([Form::Pose, Form::Pose34, Form::Tq]);
    f.extend(EulerSequence::all().map(Form::TEuler));
    f
}

/// The trajectory format the byte `b` picks, with the options its poses are read with.
pub fn trajectory(b: u8) -> (Format, Form, FormOptions) {
    let format = [Format::Tum, Format::Kitti, Format::Euroc][b as usize % 3];
    let (form, scalar_last) = format.trajectory_form().expect("a trajectory format");
    let options = FormOptions {
        scalar_last,
        ..FormOptions::default()
    };
    (format, form, options)
}

/// The form the byte `b` picks.
pub fn form(b: u8) -> Form {
    let all = forms();
    all[b as usize % all.len()]
}

pub fn options(flags: u8) -> FormOptions {
    FormOptions {
        unit: if flags & 1 == 1 {
            AngleUnit::Degrees
        } else {
            AngleUnit::Radians
        },
        scalar_last: flags & 2 == 2,
        tolerance: 1e-5,
        ..FormOptions::default()
    }
}

/// Reads every record of `reader`: values that read as a rotation must give finite output in every
/// form, which must read back to the same rotation. Returns the number of records.
pub fn check_records(mut reader: Reader, from: Form, options: &FormOptions) -> usize {
    let item = Item::of(from, options.scalar_last);
    let mut values = Vec::new();
    let mut records = 0;
    while let Ok(Some(_)) = reader.next_record() {
        records += 1;
        if reader.values(&item, &mut values).is_err() {
            continue;
        }
        let Ok((rotation, _)) = from.read(&values, options) else {
            continue;
        };
        for to in forms() {
            let mut out = vec![0.0; to.value_count()];
            to.write(&rotation, options, &mut out);
            assert!(out.iter().all(|x| x.is_finite()), "{to}: {out:?}");
            let back: Vec<_> = out.iter().map(|&x| rot::value::Value::plain(x)).collect();
            let loose = FormOptions {
                tolerance: f64::INFINITY,
                ..*options
            };
            let (again, _) = to.read(&back, &loose).expect("output reads back");
            let (angle, _) = rotation.rotation.angle_to(&again.rotation);
            if to.is_pose() {
                assert_eq!(again.translation, rotation.translation, "{to}: {out:?}");
            }
            assert!(
                angle <= 32.0 * f64::EPSILON,
                "{to}: {out:?} is {angle} rad off"
            );
        }
    }
    records
}

/// A writer into a shared buffer, to read what a run wrote.
#[derive(Clone, Default)]
pub struct Shared(pub Rc<RefCell<Vec<u8>>>);

impl Write for Shared {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        self.0.borrow_mut().extend_from_slice(buf);
        Ok(buf.len())
    }
    fn flush(&mut self) -> std::io::Result<()> {
        Ok(())
    }
}

/// Runs a whole conversion of `reader` from `from` to `to` with `--on-error pass`, writing `format`,
/// and returns what it wrote (None where the stream itself ended in an error, such as an unclosed
/// JSON array).
pub fn convert(
    reader: Reader,
    from: Form,
    to: Form,
    options: &FormOptions,
    format: Format,
) -> Option<Vec<u8>> {
    let out = Shared::default();
    let layout = Layout {
        items: vec![Item::of(to, options.scalar_last)],
        keep_input: false,
        delimiter: b',',
        header: true,
        labelled: false,
    };
    let writer = Writer::new(Box::new(out.clone()), format, layout, None);
    let records = Records::new(
        reader,
        writer,
        Item::of(from, options.scalar_last),
        to.value_count(),
    );
    let mut diag = Diagnostics::silent();
    let opts = *options;
    let result = run(
        records,
        OnError::Pass,
        &mut diag,
        |values, at, _, results| {
            let (rotation, _) = from
                .read(values, &opts)
                .map_err(|e| rot::diag::Error::input(at, e))?;
            to.write(&rotation, &opts, results);
            Ok(())
        },
    );
    let text = out.0.borrow().clone();
    result.ok().map(|()| text)
}

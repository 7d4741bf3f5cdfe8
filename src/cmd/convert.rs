//! `rot convert`: from one form to others, for values on the command line or a stream.

use super::stream::{self, Input, Records};
use crate::io::Item;
use crate::cli::{ConvertArgs, SignPolicy};
use crate::diag::{Diagnostics, Error, Location};
use crate::form::{Form, FormError, FormOptions};
use crate::rotation::{AngleUnit, QuatSign, Warning};
use crate::value::Value;

/// One conversion: the input form, the output forms, and a reused buffer for the results.
struct Converter {
    from: Form,
    to: Vec<Form>,
    options: FormOptions,
    sign: SignPolicy,
    previous: Option<[f64; 4]>,
}

impl Converter {
    /// Converts one record into `results`.
    fn convert(
        &mut self,
        values: &[Value],
        at: Location,
        diag: &mut Diagnostics,
        results: &mut [f64],
    ) -> Result<(), Error> {
        let (rotation, warning) = self
            .from
            .read(values, &self.options)
            .map_err(|e| record_error(e, at))?;
        warn(diag, at, warning)?;
        let mut options = self.options;
        options.quat_sign = match (self.sign, self.previous) {
            (SignPolicy::Positive, _) | (SignPolicy::Continuous, None) => QuatSign::Positive,
            (SignPolicy::Continuous, Some(q)) => QuatSign::Near(q),
            (SignPolicy::Keep, _) if self.from == Form::Quat => QuatSign::Keep,
            (SignPolicy::Keep, _) => QuatSign::Positive,
        };
        let mut offset = 0;
        for form in &self.to {
            let n = form.value_count();
            let warning = form.write(&rotation, &options, &mut results[offset..offset + n]);
            warn(diag, at, warning)?;
            offset += n;
        }
        if self.sign == SignPolicy::Continuous {
            self.previous = Some(rotation.to_quat(options.quat_sign));
        }
        Ok(())
    }
}

fn warn(diag: &mut Diagnostics, at: Location, warning: Option<Warning>) -> Result<(), Error> {
    warning.map_or(Ok(()), |w| diag.warn(at, w))
}

/// A form's error as the error of the record at `at`.
pub(super) fn record_error(e: FormError, at: Location) -> Error {
    let kind = match e {
        FormError::Count { .. } => "wrong number of values",
        FormError::Unit { .. } => "bad value",
        FormError::Rotation(_) => "not a rotation",
    };
    Error::Input {
        at,
        kind,
        message: e.to_string(),
    }
}

/// Runs `rot convert`.
pub fn run(args: &ConvertArgs, diag: &mut Diagnostics) -> Result<(), Error> {
    let r = &args.rotation;
    let from = args.from.resolve(r.seq);
    let to: Vec<Form> = args.to.iter().map(|name| name.resolve(r.seq)).collect();
    let input = if args.values.is_empty() {
        Input::Stream
    } else {
        Input::Values(&args.values)
    };
    let outputs = to.iter().map(|f| Item::of(*f, r.scalar_last)).collect();
    let records = Records::open(&args.stream, input, Item::of(from, r.scalar_last), outputs, r.precision)?;
    let mut converter = Converter {
        from,
        to,
        options: FormOptions {
            unit: if r.degrees {
                AngleUnit::Degrees
            } else {
                AngleUnit::Radians
            },
            scalar_last: r.scalar_last,
            tolerance: r.tolerance,
            gimbal_tolerance: r.gimbal_tolerance,
            quat_sign: QuatSign::Positive,
        },
        sign: args.stream.quat_sign,
        previous: None,
    };
    stream::run(records, &args.stream, diag, |values, at, diag, results| {
        converter.convert(values, at, diag, results)
    })
}

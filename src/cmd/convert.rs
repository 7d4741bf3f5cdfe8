//! `rot convert`: from one form to others, for values on the command line or a text stream.

use crate::cli::ConvertArgs;
use crate::diag::{Diagnostics, Error, Location};
use crate::form::{Form, FormError, FormOptions};
use crate::io::text::TextReader;
use crate::io::Output;
use crate::rotation::{AngleUnit, QuatSign};
use crate::value::{parse_value, tokens, Value};

/// One conversion: the input form, the output forms, and a reused buffer for the results.
struct Converter {
    from: Form,
    to: Vec<Form>,
    options: FormOptions,
    results: Vec<f64>,
}

impl Converter {
    /// Converts one record and writes its line.
    fn record(
        &mut self,
        values: &[Value],
        count: usize,
        at: Location,
        diag: &mut Diagnostics,
        out: &mut Output,
    ) -> Result<(), Error> {
        if count != self.from.value_count() {
            let names = self.from.value_names(self.options.scalar_last);
            let e = FormError::Count {
                form: self.from,
                names,
                got: count,
            };
            return Err(Error::input(at, e));
        }
        let (rotation, warning) = self
            .from
            .read(values, &self.options)
            .map_err(|e| Error::input(at, e))?;
        if let Some(w) = warning {
            diag.warn(at, w)?;
        }
        let mut offset = 0;
        for form in &self.to {
            let n = form.value_count();
            if let Some(w) = form.write(
                &rotation,
                &self.options,
                &mut self.results[offset..offset + n],
            ) {
                diag.warn(at, w)?;
            }
            offset += n;
        }
        out.values_line(&self.results)?;
        Ok(())
    }
}

pub fn run(args: &ConvertArgs, diag: &mut Diagnostics) -> Result<(), Error> {
    let r = &args.rotation;
    let to: Vec<Form> = args.to.iter().map(|name| name.resolve(r.seq)).collect();
    let mut converter = Converter {
        from: args.from.resolve(r.seq),
        results: vec![0.0; to.iter().map(Form::value_count).sum()],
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
    };
    let mut out = Output::stdout(r.precision.map(usize::from));
    let result = if args.values.is_empty() {
        stream(&mut converter, diag, &mut out)
    } else {
        arguments(&args.values, &mut converter, diag, &mut out)
    };
    // Every result before a failure is written out before the failure is reported.
    let flushed = out.flush().map_err(Error::Write);
    result.and(flushed)
}

fn arguments(
    args: &[String],
    converter: &mut Converter,
    diag: &mut Diagnostics,
    out: &mut Output,
) -> Result<(), Error> {
    let at = Location::Arguments;
    let values = args
        .iter()
        .flat_map(|arg| tokens(arg))
        .enumerate()
        .map(|(i, t)| parse_value(t).map_err(|e| Error::input(at, format!("value {}: {e}", i + 1))))
        .collect::<Result<Vec<Value>, Error>>()?;
    converter.record(&values, values.len(), at, diag, out)
}

fn stream(
    converter: &mut Converter,
    diag: &mut Diagnostics,
    out: &mut Output,
) -> Result<(), Error> {
    let mut reader = TextReader::new(std::io::stdin(), "standard input");
    let mut values = Vec::with_capacity(converter.from.value_count());
    loop {
        if reader.would_wait() {
            out.flush()?;
        }
        let Some((at, count)) = reader.next_record(&mut values, converter.from.value_count())?
        else {
            return Ok(());
        };
        converter.record(&values, count, at, diag, out)?;
    }
}

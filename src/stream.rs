//! The record loops every command runs on, in four shapes: **map** (each record in gives one out:
//! `convert`), **reduce** (many in, one out: a mean), **zip** (two inputs paired record by record), and
//! **generate** (none in, records out: literals only, random rotations). Each numbers records by their
//! line, reports the warnings of readers, writers and computations, and treats a bad record as
//! `--on-error` says: stop (after writing every earlier record), skip it, or pass it with empty
//! results.

use crate::cli::OnError;
use crate::diag::{Diagnostics, Error, Location};
use crate::io::{BeforeRead, Reader, Record, Writer};
use crate::value::Value;

/// What a run does with its bad records and its diagnostics.
pub struct Run<'a> {
    /// Where warnings and errors go.
    pub diag: &'a mut Diagnostics,
    /// What a bad record does.
    pub on_error: OnError,
    /// Warnings about the whole run, given when its first record is written (none where nothing is:
    /// an empty input, or one whose first record fails).
    pub notes: Vec<String>,
}

impl Run<'_> {
    /// A run that treats bad records by `on_error`.
    pub fn new(diag: &mut Diagnostics, on_error: OnError) -> Run<'_> {
        Run {
            diag,
            on_error,
            notes: Vec::new(),
        }
    }

    /// Advances `input` to its next record, `before` called before each read that may wait: `None`
    /// at the end, else its location (in the `second` of two inputs, where it is that).
    #[inline]
    fn advance(
        &mut self,
        input: &mut Reader,
        second: bool,
        before: &mut dyn BeforeRead,
    ) -> Result<Option<Location>, Error> {
        let place = |at: Location| match at {
            Location::Line(n) if second => Location::Second(n),
            at => at,
        };
        let at = input.next_record(before).map_err(|e| e.relocated(place))?;
        Ok(at.map(place))
    }

    /// Reads the values of the current record of `input` into `values`, its warnings reported.
    #[inline]
    fn read(
        &mut self,
        input: &mut Reader,
        values: &mut Vec<Value>,
        at: Location,
    ) -> Result<(), Error> {
        input.values(values).map_err(|e| e.at(at))?;
        while let Some(w) = input.warning() {
            self.diag.warn(at, w)?;
        }
        Ok(())
    }

    /// Goes past a bad record where `--on-error` lets it; `Ok(true)` where it was passed (and should be
    /// written with empty results).
    fn bad(&mut self, e: Error) -> Result<bool, Error> {
        if !e.is_record_error() || self.on_error == OnError::Fail {
            return Err(e);
        }
        self.diag.record_error(&e);
        Ok(self.on_error == OnError::Pass)
    }

    /// Writes `record` with `results`, the writer's warning reported: under `--strict` it is an
    /// error of the record, which is then not written. (The loops here write with it, and loops of
    /// their own: the pairs of two trajectories.)
    #[inline]
    pub(crate) fn write(
        &mut self,
        record: &Record,
        output: &mut Writer,
        at: Location,
        results: Option<&[f64]>,
    ) -> Result<(), Error> {
        if !self.notes.is_empty() {
            for note in std::mem::take(&mut self.notes) {
                self.diag.note(&note)?;
            }
        }
        output.record(record, results)?;
        if let Some(w) = output.warning() {
            if let Err(e) = self.diag.warn(at, w) {
                output.discard();
                if self.bad(e)? {
                    output.record(record, None)?;
                }
            }
        }
        output.end_record().map_err(Error::Write)
    }

    /// Writes `record` with its results where they were computed, else treats it as `--on-error`
    /// says (a passed record is written with no results).
    #[inline]
    fn settle(
        &mut self,
        record: &Record,
        output: &mut Writer,
        at: Location,
        results: Result<&[f64], Error>,
    ) -> Result<(), Error> {
        match results {
            Ok(results) => self.write(record, output, at, Some(results)),
            Err(e) => {
                if self.bad(e)? {
                    self.write(record, output, at, None)
                } else {
                    Ok(())
                }
            }
        }
    }

    /// The end of a run: everything written is flushed, then the run fails where it did (and, under
    /// `--strict`, where records were bad although it went on).
    pub(crate) fn end(
        &mut self,
        output: Option<&mut Writer>,
        result: Result<(), Error>,
    ) -> Result<(), Error> {
        // Every result before a failure is written out before the failure is reported.
        let flushed = output.map_or(Ok(()), |o| o.finish().map_err(Error::Write));
        result.and(flushed)?;
        let bad = self.diag.record_errors();
        if bad > 0 && self.diag.strict() {
            return Err(Error::input(
                Location::Arguments,
                format!("{bad} records were bad (an error under --strict)"),
            ));
        }
        Ok(())
    }
}

/// One record in, one out: `compute` puts the results of each record's values (`width` of them) in
/// the slice it is given, and `output` writes them with the record's other fields.
pub fn map(
    run: &mut Run,
    input: &mut Reader,
    output: &mut Writer,
    width: usize,
    compute: impl FnMut(&[Value], Location, &mut Diagnostics, &mut [f64]) -> Result<(), Error>,
) -> Result<(), Error> {
    let result = each(run, input, output, width, compute);
    run.end(Some(output), result)
}

/// The records of [`map`], every one to the end of `input` (or to the error that ends the run),
/// without the end of the run.
pub(crate) fn each(
    run: &mut Run,
    input: &mut Reader,
    output: &mut Writer,
    width: usize,
    mut compute: impl FnMut(&[Value], Location, &mut Diagnostics, &mut [f64]) -> Result<(), Error>,
) -> Result<(), Error> {
    let mut results = vec![0.0; width];
    let mut values = Vec::with_capacity(16);
    while step(run, input, output, &mut values, &mut results, &mut compute)? {}
    Ok(())
}

/// What one record in gives in [`map`] (and in each thread of a parallel map): the next record of
/// `input` read, computed and written, or treated as `--on-error` says; false at the end of the
/// input.
#[inline(always)]
pub(crate) fn step(
    run: &mut Run,
    input: &mut Reader,
    output: &mut Writer,
    values: &mut Vec<Value>,
    results: &mut [f64],
    compute: &mut impl FnMut(&[Value], Location, &mut Diagnostics, &mut [f64]) -> Result<(), Error>,
) -> Result<bool, Error> {
    // The output is flushed before any read that may wait, so results stream as input arrives.
    let Some(at) = run.advance(input, false, output)? else {
        return Ok(false);
    };
    let read = run.read(input, values, at);
    let record = input.record();
    let outcome = read
        .and_then(|()| output.accept(&record, at))
        .and_then(|()| compute(values, at, run.diag, results));
    run.settle(&record, output, at, outcome.map(|()| &results[..]))?;
    Ok(true)
}

/// Many records in, one result: `fold` takes each record's values (and the record, for its
/// timestamp) into `state`, which is returned for the command to write. A bad record stops the run or
/// is left out (`skip` and `pass` alike: there is no record of its own to pass).
pub fn reduce<S>(
    run: &mut Run,
    input: &mut Reader,
    mut state: S,
    mut fold: impl FnMut(&mut S, &[Value], &Record, Location, &mut Diagnostics) -> Result<(), Error>,
) -> Result<S, Error> {
    let mut values = Vec::with_capacity(16);
    let mut each = || -> Result<(), Error> {
        while let Some(at) = run.advance(input, false, &mut ())? {
            let read = run.read(input, &mut values, at);
            let record = input.record();
            if let Err(e) = read.and_then(|()| fold(&mut state, &values, &record, at, run.diag)) {
                run.bad(e)?;
            }
        }
        Ok(())
    };
    let result = each();
    run.end(None, result)?;
    Ok(state)
}

/// Two inputs paired record by record, the first with the first: `compute` puts the results of each
/// pair in the slice it is given, and `output` writes them with the first input's other fields. A
/// bad record of either input makes the pair bad; the inputs must have as many records.
pub fn zip(
    run: &mut Run,
    (first, second): (&mut Reader, &mut Reader),
    output: &mut Writer,
    width: usize,
    mut compute: impl FnMut(
        &[Value],
        &[Value],
        Location,
        &mut Diagnostics,
        &mut [f64],
    ) -> Result<(), Error>,
) -> Result<(), Error> {
    let mut results = vec![0.0; width];
    let (mut a, mut b) = (Vec::with_capacity(16), Vec::with_capacity(16));
    let mut each = || -> Result<(), Error> {
        let mut pairs = 0u64;
        loop {
            let x = run.advance(first, false, output)?;
            let y = run.advance(second, true, output)?;
            let differ = |shorter: &str| {
                Error::input(
                    Location::Arguments,
                    format!("the inputs have different numbers of records: the {shorter} ends after {pairs}"),
                )
            };
            let (at, at_b) = match (x, y) {
                (None, None) => return Ok(()),
                (Some(_), None) => return Err(differ("second")),
                (None, Some(_)) => return Err(differ("first")),
                (Some(x), Some(y)) => (x, y),
            };
            pairs += 1;
            let read_a = run.read(first, &mut a, at);
            let read_b = run.read(second, &mut b, at_b);
            let record = first.record();
            let outcome = read_a
                .and(read_b)
                .and_then(|()| output.accept(&record, at))
                .and_then(|()| compute(&a, &b, at, run.diag, &mut results));
            run.settle(&record, output, at, outcome.map(|()| &results[..]))?;
        }
    };
    let result = each();
    run.end(Some(output), result)
}

/// Records made, not read (literals only): `produce` puts the results of record `i` of `count` in
/// the slice it is given.
pub fn generate(
    run: &mut Run,
    output: &mut Writer,
    count: u64,
    width: usize,
    produce: impl FnMut(u64, &mut Diagnostics, &mut [f64]) -> Result<(), Error>,
) -> Result<(), Error> {
    emit(run, output, count, width, |_| Record::NONE, produce)
}

/// Records made, not read, each with the record `record` gives (its timestamp, as a pose's error is
/// written with the pose's): as [`generate`].
pub fn emit<'r>(
    run: &mut Run,
    output: &mut Writer,
    count: u64,
    width: usize,
    record: impl Fn(u64) -> Record<'r>,
    mut produce: impl FnMut(u64, &mut Diagnostics, &mut [f64]) -> Result<(), Error>,
) -> Result<(), Error> {
    let mut results = vec![0.0; width];
    let mut each = || -> Result<(), Error> {
        for i in 0..count {
            produce(i, run.diag, &mut results)?;
            run.write(&record(i), output, Location::Arguments, Some(&results))?;
        }
        Ok(())
    };
    let result = each();
    run.end(Some(output), result)
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::io::sink::testing::{sink, Written};
    use crate::io::text::TextReader;
    use crate::io::{Format, Item, Layout, Source};

    fn reader(text: &str) -> Reader {
        let input = Box::new(std::io::Cursor::new(text.to_string()));
        Reader::Text(TextReader::new(input, "t", Item::VECTOR))
    }

    /// A writer of vectors in `format`, and what it writes.
    pub(crate) fn writer(format: Format) -> (Writer, Written) {
        let (sink, out) = sink();
        let layout = Layout {
            items: vec![Item::VECTOR],
            keep_input: false,
            delimiter: b',',
            header: true,
            labelled: false,
            precision: None,
        };
        (Writer::new(format, sink, layout, Source::Plain), out)
    }

    fn text(out: &Written) -> String {
        out.text()
    }

    /// Doubles a vector; a vector with a negative x is a bad record.
    pub(crate) fn double(values: &[Value], at: Location, results: &mut [f64]) -> Result<(), Error> {
        if values[0].number < 0.0 {
            return Err(Error::record(
                at,
                crate::diag::ErrorKind::BadValue,
                "negative",
            ));
        }
        for (r, v) in results.iter_mut().zip(values) {
            *r = 2.0 * v.number;
        }
        Ok(())
    }

    const INPUT: &str = "1 2 3\n# c\n-1 0 0\n4 5 6\n";

    #[test]
    fn map_writes_one_record_per_record_and_treats_bad_ones_as_asked() {
        for (policy, expected, ok) in [
            (OnError::Fail, "2 4 6\n", false),
            (OnError::Skip, "2 4 6\n8 10 12\n", true),
            (OnError::Pass, "2 4 6\n\n8 10 12\n", true),
        ] {
            let mut diag = Diagnostics::silent();
            let mut run = Run::new(&mut diag, policy);
            let (mut output, out) = writer(Format::Text);
            let result = map(
                &mut run,
                &mut reader(INPUT),
                &mut output,
                3,
                |v, at, _, r| double(v, at, r),
            );
            assert_eq!(result.is_ok(), ok, "{policy:?}");
            assert_eq!(text(&out), expected, "{policy:?}");
            if let Err(e) = result {
                assert_eq!(e.to_string(), "line 3: negative");
            }
        }
    }

    #[test]
    fn reduce_folds_every_good_record() {
        let mut diag = Diagnostics::silent();
        let mut run = Run::new(&mut diag, OnError::Skip);
        let sum = reduce(
            &mut run,
            &mut reader(INPUT),
            [0.0; 3],
            |sum, v, _, at, _| {
                let mut d = [0.0; 3];
                double(v, at, &mut d)?;
                for (s, x) in sum.iter_mut().zip(d) {
                    *s += x;
                }
                Ok(())
            },
        )
        .unwrap();
        assert_eq!(sum, [10.0, 14.0, 18.0]);
        assert_eq!(diag.record_errors(), 1);
        let mut diag = Diagnostics::silent();
        let mut run = Run::new(&mut diag, OnError::Fail);
        let e = reduce(&mut run, &mut reader(INPUT), 0, |_, v, _, at, _| {
            double(v, at, &mut [0.0; 3])
        })
        .unwrap_err();
        assert_eq!(e.to_string(), "line 3: negative");
    }

    #[test]
    fn zip_pairs_records_and_names_the_input_of_a_bad_one() {
        let mut diag = Diagnostics::silent();
        let mut run = Run::new(&mut diag, OnError::Fail);
        let (mut output, out) = writer(Format::Csv);
        let (mut a, mut b) = (reader("1 2 3\n4 5 6\n"), reader("10 20 30\n\n40 50 60\n"));
        zip(
            &mut run,
            (&mut a, &mut b),
            &mut output,
            3,
            |x, y, _, _, r| {
                for (i, r) in r.iter_mut().enumerate() {
                    *r = x[i].number + y[i].number;
                }
                Ok(())
            },
        )
        .unwrap();
        assert_eq!(text(&out), "x,y,z\n11,22,33\n44,55,66\n");
        // A bad record of the second input is named as such; inputs of different lengths fail.
        let mut diag = Diagnostics::silent();
        let mut run = Run::new(&mut diag, OnError::Fail);
        let (mut output, _) = writer(Format::Text);
        let e = zip(
            &mut run,
            (&mut reader("1 2 3\n"), &mut reader("1 2\n")),
            &mut output,
            3,
            |_, _, _, _, _| Ok(()),
        )
        .unwrap_err();
        assert_eq!(
            e.to_string(),
            "line 1 of the second input: a vector takes 3 values (x y z), got 2"
        );
        let mut diag = Diagnostics::silent();
        let mut run = Run::new(&mut diag, OnError::Fail);
        let e = zip(
            &mut run,
            (&mut reader("1 2 3\n1 2 3\n"), &mut reader("1 2 3\n")),
            &mut output,
            3,
            |_, _, _, _, _| Ok(()),
        )
        .unwrap_err();
        assert_eq!(
            e.to_string(),
            "the inputs have different numbers of records: the second ends after 1"
        );
    }

    #[test]
    fn generate_writes_what_it_is_given() {
        let mut diag = Diagnostics::silent();
        let mut run = Run::new(&mut diag, OnError::Fail);
        let (mut output, out) = writer(Format::Json);
        generate(&mut run, &mut output, 3, 3, |i, _, r| {
            r.fill(i as f64);
            Ok(())
        })
        .unwrap();
        assert_eq!(
            text(&out),
            "{\"vector\":[0,0,0]}\n{\"vector\":[1,1,1]}\n{\"vector\":[2,2,2]}\n"
        );
    }

    #[test]
    fn a_note_is_given_at_the_first_record_written_and_not_where_none_is() {
        for (input, noted) in [("", false), ("1 2 3\n", true), ("1 2\n1 2 3\n", false)] {
            let mut diag = Diagnostics::new(false, true);
            let mut run = Run::new(&mut diag, OnError::Fail);
            run.notes.push("timestamps dropped".to_string());
            let (mut output, _) = writer(Format::Text);
            let result = map(
                &mut run,
                &mut reader(input),
                &mut output,
                3,
                |v, at, _, r| double(v, at, r),
            );
            // Under --strict the note is an error of the input, which only a record written brings;
            // the bad first record (two values) fails the run with its own error.
            match result {
                Err(e) => assert_eq!(e.to_string().contains("timestamps dropped"), noted, "{e}"),
                Ok(()) => assert!(!noted, "{input:?}"),
            }
        }
    }
}

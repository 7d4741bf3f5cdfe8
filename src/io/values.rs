//! Values given on the command line: one record, read like a line of text.

use super::{Item, RecordError};
use crate::diag::{Error, Location};
use crate::value::{parse_value, tokens, Value};

/// The one record of values given as arguments, separate or comma-separated.
pub struct ValuesReader {
    values: Vec<Value>,
    item: Item,
    /// The items read after it.
    also: Vec<Item>,
    done: bool,
}

impl ValuesReader {
    /// The record of `args`, which holds `item`; a value that is not one is an error of the
    /// command line.
    pub fn new(args: &[String], item: Item) -> Result<ValuesReader, Error> {
        let values = parse_arguments(args)?;
        Ok(ValuesReader {
            values,
            item,
            also: Vec::new(),
            done: false,
        })
    }

    /// Reads `also` too, the values after the item's.
    pub fn also_read(&mut self, also: &[Item]) {
        self.also = also.to_vec();
    }

    /// The record, once.
    pub fn next_record(&mut self) -> Option<Location> {
        (!std::mem::replace(&mut self.done, true)).then_some(Location::Arguments)
    }

    /// The values, which must be as many as the item's.
    pub fn values(&self, values: &mut Vec<Value>) -> Result<(), RecordError> {
        super::count_values(&self.item, &self.also, self.values.len())?;
        values.clear();
        values.extend_from_slice(&self.values);
        Ok(())
    }
}

/// The values given as arguments, separate or comma-separated.
pub fn parse_arguments(args: &[String]) -> Result<Vec<Value>, Error> {
    args.iter()
        .flat_map(|arg| tokens(arg))
        .enumerate()
        .map(|(i, t)| {
            parse_value(t)
                .map_err(|e| Error::input(Location::Arguments, format!("value {}: {e}", i + 1)))
        })
        .collect()
}

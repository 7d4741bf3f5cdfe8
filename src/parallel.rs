//! The map of [`crate::stream::map`] on several threads, with the same bytes out, the same messages and
//! the same end as on one.
//!
//! The first records go through the one-thread loop until the output has begun (a CSV header, the
//! notes about the whole run). Then this thread reads the rest of the input in pieces that end
//! where lines end, and each worker thread reads its piece with a reader resumed there, as a
//! stream of its own: it converts and writes its records into memory and records its warnings and
//! bad records. The pieces are then given in order, each by the thread that read it, or where it was
//! read before its turn by the thread that gives the piece before it (no thread waits for another's
//! turn): its messages, then its bytes. A piece is read on a guess (that a record starts where it
//! does, at the line its lines say, after records that take no more of the state it needs); the
//! guess is checked when the piece's turn comes, against where the piece before it truly ended,
//! and where it was wrong (a quoted CSV field, a JSON object or a bracketed text record over the
//! line break where the input was cut; a trajectory's timestamps out of order across it; a made-up
//! timestamp of a record numbered otherwise) the piece is read again there, from where the last
//! one stopped. So nothing depends on where the input is cut, and records are never read in the
//! wrong state.
//!
//! A run whose pieces are read again too often (pretty-printed JSON, a record longer than
//! [`LONG`] pieces) goes on on one thread, from where the last piece given ended. Everything read
//! is written before a read of the input that may wait (any read but of a regular file, and one of
//! those that gave less than asked), so results stream as input arrives, and a run ends as soon as
//! on one thread.

use crate::cli::OnError;
use crate::diag::{Diagnostics, Error, Event, Location};
use crate::io::stamp::Decimal;
use crate::io::trajectory::out_of_order;
use crate::io::{Boundary, Previous, RawInput, Reader, Writer};
use crate::stream::{step, Run};
use crate::value::Value;
use std::collections::BTreeMap;
use std::io::{self, Read};
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::mpsc;
use std::sync::{Arc, Condvar, Mutex};

/// How a map runs on several threads.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Threads {
    /// How many threads convert records.
    pub count: usize,
    /// About how many bytes of input each piece holds.
    pub piece: usize,
    /// Whether the input is a regular file, whose reads never wait: only then is the next piece
    /// read before the last is written.
    pub regular: bool,
}

impl Threads {
    /// `count` threads, with pieces of `piece` bytes, or of a size that keeps the memory of the run
    /// flat whatever the count: about 4 MiB of input in flight in all, 64 KiB to 1 MiB a piece.
    pub fn new(count: usize, piece: Option<usize>) -> Threads {
        let piece = piece.unwrap_or_else(|| ((4 << 20) / count.max(1)).clamp(64 << 10, 1 << 20));
        Threads {
            count,
            piece: piece.max(1),
            regular: false,
        }
    }
}

/// A record longer than this many pieces makes the run go on on one thread.
pub const LONG: usize = 8;

/// How a piece's bytes end.
enum End {
    /// Where another piece follows.
    More,
    /// At the end of the input.
    Eof,
    /// Where reading the input failed, with this error.
    Failed(io::Error),
}

/// The error a reader gets where its piece ends and another follows.
#[derive(Debug)]
struct PieceEnd;

impl std::fmt::Display for PieceEnd {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        f.write_str("the end of a piece of the input")
    }
}

impl std::error::Error for PieceEnd {}

/// Whether `e` is the end of a piece.
fn is_piece_end(e: &Error) -> bool {
    matches!(e, Error::Read { source, .. } if source.get_ref().is_some_and(|r| r.is::<PieceEnd>()))
}

/// The bytes of a piece as a reader's input: then its end.
struct PieceInput {
    bytes: Arc<Vec<u8>>,
    /// How many bytes were read (shared with the thread that reads records from it).
    pos: Arc<AtomicUsize>,
    end: Option<End>,
}

impl Read for PieceInput {
    fn read(&mut self, out: &mut [u8]) -> io::Result<usize> {
        let pos = self.pos.load(Ordering::Relaxed);
        let n = out.len().min(self.bytes.len() - pos);
        if n > 0 || out.is_empty() {
            out[..n].copy_from_slice(&self.bytes[pos..pos + n]);
            self.pos.store(pos + n, Ordering::Relaxed);
            return Ok(n);
        }
        match &self.end {
            Some(End::More) => Err(io::Error::other(PieceEnd)),
            Some(End::Failed(_)) => match self.end.take() {
                Some(End::Failed(e)) => Err(e),
                _ => unreachable!("matched above"),
            },
            Some(End::Eof) | None => Ok(0),
        }
    }
}

/// A piece of the input, to read on a guess where the reader stands at its start.
struct Piece {
    /// Its place among the pieces, from 0.
    seq: u64,
    bytes: Arc<Vec<u8>>,
    /// The last piece's end (at the end of the input, or where reading it failed): read only at
    /// its turn, where its start is known.
    last: Option<End>,
    /// The guess: where the reader stands, and how many records were written before.
    at: Boundary,
    index: u64,
    /// A reader of the piece from the guess (none for the last piece).
    reader: Option<(Reader, Arc<AtomicUsize>)>,
}

/// How a piece's reading stopped.
enum Stop {
    /// At the end of its bytes, between two records.
    Clean,
    /// Within a record that starts at this offset of its bytes, which goes on in the next piece.
    Spill(usize),
    /// At the end of the input (or of a JSON array).
    Finished,
    /// At an error that ends the run.
    Failed(Error),
}

/// A piece read: what it wrote and reported, how it stopped, and where the reader stood then.
struct Outcome {
    out: Vec<u8>,
    events: Vec<Event>,
    stop: Stop,
    /// Where the next piece starts (after a spill: where the record cut by the end starts).
    at: Boundary,
    /// The last timestamp, and the first read where none was before it (a guess of none).
    previous: Previous,
    first: Option<Decimal>,
    /// How many records were written before the piece and after it, and whether a record's
    /// timestamp was its number.
    index: (u64, u64, bool),
}

/// What each worker thread keeps from piece to piece.
struct Worker<F> {
    compute: F,
    output: Writer,
    diag: Diagnostics,
    on_error: OnError,
    values: Vec<Value>,
    results: Vec<f64>,
    out: Vec<u8>,
}

impl<F> Worker<F>
where
    F: FnMut(&[Value], Location, &mut Diagnostics, &mut [f64]) -> Result<(), Error>,
{
    /// Reads the records of `reader` (whose input's position is `pos`) from the boundary `at`,
    /// `index` records written before.
    fn read(&mut self, mut reader: Reader, pos: &AtomicUsize, at: Boundary, index: u64) -> Outcome {
        self.output.set_index(index);
        // (Only a trajectory writer numbers its records: the others count none.)
        let start = self.output.index().0;
        let mut run = Run::new(&mut self.diag, self.on_error);
        let (mut at, mut offset) = (at, 0);
        let stop = loop {
            match step(
                &mut run,
                &mut reader,
                &mut self.output,
                &mut self.values,
                &mut self.results,
                &mut self.compute,
            ) {
                Ok(true) => {
                    at = reader.boundary().expect("a stream's reader");
                    offset = pos.load(Ordering::Relaxed) - reader.held();
                }
                Ok(false) => break Stop::Finished,
                Err(e) if is_piece_end(&e) => {
                    break match reader.drained() {
                        true => {
                            at = reader.boundary().expect("a stream's reader");
                            Stop::Clean
                        }
                        false => Stop::Spill(offset),
                    }
                }
                Err(e) => break Stop::Failed(e),
            }
        };
        let (end, used) = self.output.index();
        self.output.swap(&mut self.out);
        Outcome {
            out: std::mem::take(&mut self.out),
            events: self.diag.take_recorded(),
            stop,
            at,
            previous: reader.previous(),
            first: reader.first_stamp(),
            index: (start, end, used),
        }
    }
}

/// What the pieces' turns share: where the input truly stands after the pieces given so far, and
/// the run's output and diagnostics.
struct Turns<'a> {
    /// The piece whose turn it is.
    next: u64,
    /// About how many bytes a piece holds.
    piece: usize,
    output: &'a mut Writer,
    diag: &'a mut Diagnostics,
    /// A reader to resume where a piece is read again.
    prototype: Reader,
    at: Boundary,
    previous: Previous,
    index: u64,
    /// The bytes of a record that the last piece's end cut, which the next piece's complete.
    carry: Vec<u8>,
    /// The last 16 pieces given, one bit each: whether it was read again.
    again: u16,
    /// How the run ended, where it has.
    ended: Option<Result<(), Error>>,
    /// The rest of the run is on one thread: the bytes of the pieces after the last given, and
    /// how the input ended, where it has.
    serial: Option<(Vec<u8>, Option<End>)>,
    /// Pieces read before their turn, by their place: the thread that gives the piece before them
    /// gives them too, so that no thread waits for another's turn.
    ready: BTreeMap<u64, (Piece, Option<Outcome>)>,
}

impl Turns<'_> {
    /// Gives piece `piece` (read on its guess where `read` is some) at its turn.
    fn give<F>(
        &mut self,
        piece: Piece,
        read: Option<Outcome>,
        worker: &mut Worker<F>,
        stop: &AtomicBool,
    ) where
        F: FnMut(&[Value], Location, &mut Diagnostics, &mut [f64]) -> Result<(), Error>,
    {
        if self.ended.is_some() {
            return;
        }
        if let Some((tail, end)) = &mut self.serial {
            tail.extend_from_slice(&piece.bytes);
            *end = piece.last;
            return;
        }
        let guessed = read.filter(|r| {
            self.carry.is_empty()
                && piece.at == self.at
                && (!r.index.2 || piece.index == self.index)
                && !match (&self.previous, r.first) {
                    (Some((p, _)), Some(f)) => out_of_order(f, *p),
                    _ => false,
                }
        });
        self.again = self.again << 1 | guessed.is_none() as u16;
        let (read, bytes) = match guessed {
            Some(read) => (read, piece.bytes),
            None => {
                let mut bytes = std::mem::take(&mut self.carry);
                bytes.extend_from_slice(&piece.bytes);
                if bytes.len() > LONG * self.piece && piece.last.is_none() {
                    // A record longer than many pieces: read on, on one thread.
                    self.serial = Some((bytes, None));
                    stop.store(true, Ordering::Relaxed);
                    return;
                }
                let pos = Arc::new(AtomicUsize::new(0));
                let bytes = Arc::new(bytes);
                let input = PieceInput {
                    bytes: bytes.clone(),
                    pos: pos.clone(),
                    end: Some(piece.last.unwrap_or(End::More)),
                };
                let reader = self
                    .prototype
                    .resume(Box::new(input), self.at, self.previous.clone())
                    .expect("a stream's reader");
                (worker.read(reader, &pos, self.at, self.index), bytes)
            }
        };
        if let Stop::Spill(offset) = read.stop {
            self.carry = bytes[offset..].to_vec();
        }
        self.diag.replay(read.events);
        if let Err(e) = self.output.put(&read.out) {
            self.ended = Some(Err(Error::Write(e)));
        }
        worker.out = read.out;
        self.at = read.at;
        if read.previous.is_some() {
            self.previous = read.previous;
        }
        self.index += read.index.1 - read.index.0;
        match read.stop {
            Stop::Clean | Stop::Spill(_) => {}
            Stop::Finished => self.ended = self.ended.take().or(Some(Ok(()))),
            Stop::Failed(e) => self.ended = self.ended.take().or(Some(Err(e))),
        }
        if self.ended.is_some() {
            stop.store(true, Ordering::Relaxed);
        } else if self.again.count_ones() > 8 {
            // Most pieces read twice: read the rest on one thread.
            self.serial = Some((std::mem::take(&mut self.carry), None));
            stop.store(true, Ordering::Relaxed);
        }
    }
}

/// One record in, one out, as [`crate::stream::map`], on `threads.count` threads: each makes its
/// `compute` with `make`, which must give the same results for the same records whatever came
/// before (no state carried from record to record).
pub fn map<F>(
    run: &mut Run,
    input: &mut Reader,
    output: &mut Writer,
    width: usize,
    threads: Threads,
    make: impl Fn() -> F + Sync,
) -> Result<(), Error>
where
    F: FnMut(&[Value], Location, &mut Diagnostics, &mut [f64]) -> Result<(), Error>,
{
    if threads.count <= 1 {
        return crate::stream::map(run, input, output, width, make());
    }
    let mut compute = make();
    let mut results = vec![0.0; width];
    let mut values = Vec::with_capacity(16);
    // The first records on this thread, until the output has begun.
    let mut begin = || -> Result<bool, Error> {
        loop {
            if !step(run, input, output, &mut values, &mut results, &mut compute)? {
                return Ok(false);
            }
            if output.started() && run.notes.is_empty() {
                return Ok(true);
            }
        }
    };
    let result = match begin() {
        Ok(true) => parallel(run, input, output, width, threads, &make),
        Ok(false) => Ok(()),
        Err(e) => Err(e),
    };
    run.end(Some(output), result)
}

/// The rest of the map, its output begun, on `threads.count` threads.
fn parallel<F>(
    run: &mut Run,
    input: &mut Reader,
    output: &mut Writer,
    width: usize,
    threads: Threads,
    make: &(impl Fn() -> F + Sync),
) -> Result<(), Error>
where
    F: FnMut(&[Value], Location, &mut Diagnostics, &mut [f64]) -> Result<(), Error>,
{
    let (Some(at), Some((held, mut raw))) = (input.boundary(), input.detach()) else {
        // Values on the command line: one record, given (but they end here).
        return crate::stream::each(run, input, output, width, make());
    };
    // What the first records gave is out before the first read, which may wait (where no whole
    // line is held, to be written first).
    if !held.contains(&b'\n') {
        output.flush().map_err(Error::Write)?;
    }
    let first_index = output.index().0;
    let prototype = input
        .resume(Box::new(io::empty()), at, None)
        .expect("a stream's reader");
    let forks: Vec<Writer> = (0..threads.count).map(|_| output.fork(0)).collect();
    let (strict, on_error) = (run.diag.strict(), run.on_error);
    let turns = Mutex::new(Turns {
        next: 0,
        piece: threads.piece,
        output,
        diag: run.diag,
        prototype,
        at,
        previous: input.previous(),
        index: first_index,
        carry: Vec::new(),
        again: 0,
        ended: None,
        serial: None,
        ready: BTreeMap::new(),
    });
    let turn = Condvar::new();
    let stop = AtomicBool::new(false);
    let (send, receive) = mpsc::sync_channel::<Piece>(threads.count);
    // (Each worker holds the receiver: once none is left, no piece can be sent.)
    let receive = Arc::new(Mutex::new(receive));
    let panicked = AtomicBool::new(false);
    let mut block = held;
    std::thread::scope(|scope| {
        let workers: Vec<_> = forks
            .into_iter()
            .map_while(|output| {
                let (turns, turn, stop, panicked) = (&turns, &turn, &stop, &panicked);
                let receive = receive.clone();
                let spawned = std::thread::Builder::new().spawn_scoped(scope, move || {
                    let _alarm = Alarm {
                        turns,
                        turn,
                        stop,
                        panicked,
                    };
                    let mut worker = Worker {
                        compute: make(),
                        output,
                        diag: Diagnostics::recording(strict),
                        on_error,
                        values: Vec::with_capacity(16),
                        results: vec![0.0; width],
                        out: Vec::new(),
                    };
                    loop {
                        let piece = receive.lock().expect("no thread panicked").recv();
                        let Ok(mut piece) = piece else {
                            return;
                        };
                        let read = match piece.reader.take() {
                            Some((reader, pos)) if !stop.load(Ordering::Relaxed) => {
                                Some(worker.read(reader, &pos, piece.at, piece.index))
                            }
                            _ => None,
                        };
                        // Given at its turn: now, with those read after it that wait for it, or
                        // by the thread that gives the piece before it.
                        let mut turns = turns.lock().expect("no thread panicked");
                        turns.ready.insert(piece.seq, (piece, read));
                        loop {
                            let next = turns.next;
                            let Some((piece, read)) = turns.ready.remove(&next) else {
                                break;
                            };
                            turns.give(piece, read, &mut worker, stop);
                            turns.next += 1;
                        }
                        drop(turns);
                        turn.notify_all();
                    }
                });
                // Where no more threads can be made, those made do the work.
                spawned.ok()
            })
            .collect();
        drop(receive);
        if workers.is_empty() {
            // Not one thread: the rest on this one.
            turns.lock().expect("no thread panicked").serial = Some((Vec::new(), None));
            stop.store(true, Ordering::Relaxed);
        }
        // This thread reads the input and cuts it into pieces.
        let mut cutter = Cutter {
            prototype: input,
            send,
            seq: 0,
            at,
            start: at.lines,
            first_index,
        };
        // The bytes held at the start are cut as those of a read that gave less than asked.
        let mut parts = threads.count;
        while !stop.load(Ordering::Relaxed) {
            cutter.send_lines(&mut block, threads.piece, parts);
            // Before the next read, at most two pieces a thread are not yet given, as many as the
            // channel and the threads hold: the pieces in memory are bounded (the next read cuts
            // one more, or where it may wait as many as there are threads, once everything read so
            // far is given).
            let ahead = if parts > 1 {
                0
            } else {
                2 * threads.count as u64 - 1
            };
            let mut t = turns.lock().expect("no thread panicked");
            while t.next + ahead < cutter.seq && t.ended.is_none() && t.serial.is_none() {
                if panicked.load(Ordering::Relaxed) {
                    break;
                }
                t = turn.wait(t).expect("no thread panicked");
            }
            drop(t);
            if stop.load(Ordering::Relaxed) {
                break;
            }
            let len = block.len();
            block.resize(len + threads.piece, 0);
            let got = loop {
                match raw.read(&mut block[len..]) {
                    Err(e) if e.kind() == io::ErrorKind::Interrupted => continue,
                    got => break got,
                }
            };
            match got {
                Ok(0) => {
                    block.truncate(len);
                    cutter.dispatch(std::mem::take(&mut block), Some(End::Eof));
                    break;
                }
                Err(e) => {
                    block.truncate(len);
                    cutter.dispatch(std::mem::take(&mut block), Some(End::Failed(e)));
                    break;
                }
                Ok(n) => {
                    block.truncate(len + n);
                    // A read that may wait next (of a pipe, of a terminal, or one that gave less
                    // than asked) waits for what was read so far to be written.
                    let full = n == threads.piece && threads.regular;
                    parts = if full { 1 } else { threads.count };
                }
            }
        }
        drop(cutter);
        for worker in workers {
            if let Err(panic) = worker.join() {
                std::panic::resume_unwind(panic);
            }
        }
    });
    let turns = turns.into_inner().expect("no thread panicked");
    if let Some(ended) = turns.ended {
        return ended;
    }
    let Some((tail, end)) = turns.serial else {
        unreachable!("the last piece ends the run, or leaves it to one thread")
    };
    // The rest on this thread: the bytes of the pieces not given and of the lines not cut into
    // pieces yet, then the input's own.
    let mut tail = tail;
    tail.extend_from_slice(&block);
    let rest: RawInput = match end {
        None => Box::new(io::Cursor::new(tail).chain(raw)),
        Some(End::More) | Some(End::Eof) => Box::new(io::Cursor::new(tail)),
        Some(End::Failed(e)) => Box::new(io::Cursor::new(tail).chain(Failing(Some(e)))),
    };
    let mut reader = turns
        .prototype
        .resume(rest, turns.at, turns.previous)
        .expect("a stream's reader");
    turns.output.set_index(turns.index);
    let mut run = Run::new(turns.diag, on_error);
    crate::stream::each(&mut run, &mut reader, turns.output, width, make())
}

/// Raised where a worker panics: the others stop waiting for its turn, and this thread stops
/// reading, so that the panic reaches the scope that joins them instead of hanging the run.
struct Alarm<'a, 't> {
    turns: &'a Mutex<Turns<'t>>,
    turn: &'a Condvar,
    stop: &'a AtomicBool,
    panicked: &'a AtomicBool,
}

impl Drop for Alarm<'_, '_> {
    fn drop(&mut self) {
        if std::thread::panicking() {
            self.panicked.store(true, Ordering::Relaxed);
            self.stop.store(true, Ordering::Relaxed);
            // (Under the lock, so that no thread misses the call between its check and its wait.)
            let _held = self.turns.lock().unwrap_or_else(|e| e.into_inner());
            self.turn.notify_all();
        }
    }
}

/// Cuts the input into pieces and sends them to the workers, each with its guess of where it
/// starts and a reader from there.
struct Cutter<'r> {
    /// The reader whose stream is cut.
    prototype: &'r Reader,
    send: mpsc::SyncSender<Piece>,
    seq: u64,
    /// Where the next piece starts, on the guess that every line before was whole records.
    at: Boundary,
    /// The line where the pieces started, and the records written before.
    start: u64,
    first_index: u64,
}

impl Cutter<'_> {
    /// Sends the whole lines at the front of `block` in pieces of about `piece` bytes, and in at
    /// least `parts` where they are long enough (a piece is at least 4 KiB, or `piece`); the rest
    /// of the block is kept.
    fn send_lines(&mut self, block: &mut Vec<u8>, piece: usize, parts: usize) {
        let Some(end) = memchr::memrchr(b'\n', block).map(|i| i + 1) else {
            return;
        };
        let rest = block.split_off(end);
        let lines = std::mem::replace(block, rest);
        let least = piece.min(4 << 10);
        let n = (lines.len() / piece)
            .max(parts.min(lines.len() / least))
            .max(1);
        if n == 1 {
            return self.dispatch(lines, None);
        }
        let size = lines.len().div_ceil(n);
        let mut start = 0;
        while start < lines.len() {
            // To the end of the line where the piece reaches its size.
            let from = (start + size).min(lines.len()) - 1;
            let end = memchr::memchr(b'\n', &lines[from..]).map_or(lines.len(), |i| from + i + 1);
            self.dispatch(lines[start..end].to_vec(), None);
            start = end;
        }
    }

    /// Sends the piece of `bytes` (whole lines, or the last bytes of the input, which end as
    /// `last` says).
    fn dispatch(&mut self, bytes: Vec<u8>, last: Option<End>) {
        let at = self.at;
        // One record a line, as in most files: the guess for a made-up timestamp.
        let index = self.first_index + (at.lines - self.start);
        self.at.lines += memchr::memchr_iter(b'\n', &bytes).count() as u64;
        let bytes = Arc::new(bytes);
        let reader = match last {
            Some(_) => None,
            None => {
                let pos = Arc::new(AtomicUsize::new(0));
                let input = PieceInput {
                    bytes: bytes.clone(),
                    pos: pos.clone(),
                    end: Some(End::More),
                };
                let reader = self.prototype.resume(Box::new(input), at, None);
                Some((reader.expect("a stream's reader"), pos))
            }
        };
        let piece = Piece {
            seq: self.seq,
            bytes,
            last,
            at,
            index,
            reader,
        };
        self.seq += 1;
        // (The workers end only once this thread has sent every piece: one is waiting.)
        let _ = self.send.send(piece);
    }
}

/// An input whose next read fails with its error, then ends.
struct Failing(Option<io::Error>);

impl Read for Failing {
    fn read(&mut self, _: &mut [u8]) -> io::Result<usize> {
        self.0.take().map_or(Ok(0), Err)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::io::text::TextReader;
    use crate::io::{Format, Item};
    use crate::stream::tests::{double, writer};

    /// An input of `bytes` whose read fails after `at` of them, `chunk` bytes a read at most.
    struct FailsAt {
        bytes: Vec<u8>,
        pos: usize,
        at: usize,
        chunk: usize,
    }

    impl Read for FailsAt {
        fn read(&mut self, out: &mut [u8]) -> io::Result<usize> {
            if self.pos >= self.at {
                return Err(io::Error::other("the disk is gone"));
            }
            let n = out.len().min(self.at - self.pos).min(self.chunk);
            out[..n].copy_from_slice(&self.bytes[self.pos..self.pos + n]);
            self.pos += n;
            Ok(n)
        }
    }

    /// What a map of `input` (failing after `at` bytes) gave on `threads`: output, messages, end.
    fn ran(input: &[u8], at: usize, threads: Option<Threads>, on_error: OnError) -> [String; 3] {
        let failing = FailsAt {
            bytes: input.to_vec(),
            pos: 0,
            at,
            chunk: 7,
        };
        let mut reader = Reader::Text(TextReader::new(Box::new(failing), "t", Item::VECTOR));
        let (mut writer, written) = writer(Format::Text);
        let mut diag = Diagnostics::capturing(false, false);
        let mut run = Run::new(&mut diag, on_error);
        let make = || |v: &[Value], at, _: &mut Diagnostics, r: &mut [f64]| double(v, at, r);
        let result = match threads {
            Some(t) => map(&mut run, &mut reader, &mut writer, 3, t, make),
            None => crate::stream::map(&mut run, &mut reader, &mut writer, 3, make()),
        };
        diag.finish();
        let end = result.map_or_else(|e| e.to_string(), |()| "ok".to_string());
        [written.text(), diag.captured().join("\n"), end]
    }

    #[test]
    fn a_panic_on_a_worker_reaches_the_caller_rather_than_hanging_the_run() {
        let input: String = (0..400).map(|i| format!("{i} 1 2\n")).collect();
        for piece in [1, 50, 1000] {
            let mut reader = Reader::Text(TextReader::new(
                Box::new(io::Cursor::new(input.clone())),
                "t",
                Item::VECTOR,
            ));
            let (mut writer, _) = writer(Format::Text);
            let mut diag = Diagnostics::silent();
            let mut run = Run::new(&mut diag, OnError::Fail);
            let make = || {
                |v: &[Value], _, _: &mut Diagnostics, _: &mut [f64]| {
                    assert!(v[0].number != 200.0, "a bug at record 200");
                    Ok(())
                }
            };
            let threads = Threads::new(3, Some(piece));
            let ran = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
                map(&mut run, &mut reader, &mut writer, 3, threads, make)
            }));
            assert!(ran.is_err(), "pieces of {piece}");
        }
    }

    #[test]
    fn a_read_error_anywhere_ends_the_run_as_on_one_thread() {
        let mut input = String::new();
        for i in 0..30 {
            input += &format!("{i} 1 2\n");
            if i % 4 == 1 {
                input += "-1 0 0\n# c\n";
            }
        }
        let input = input.as_bytes();
        for on_error in [OnError::Fail, OnError::Skip] {
            for at in (0..input.len()).step_by(5).chain([input.len()]) {
                let one = ran(input, at, None, on_error);
                for (count, piece) in [(2, 1), (3, 9), (2, 40)] {
                    let many = ran(input, at, Some(Threads::new(count, Some(piece))), on_error);
                    assert_eq!(
                        one, many,
                        "failing after {at} bytes, {count} threads, {piece}"
                    );
                }
                if at < input.len() && on_error == OnError::Skip {
                    assert_eq!(one[2], "reading t: the disk is gone");
                }
            }
        }
    }
}

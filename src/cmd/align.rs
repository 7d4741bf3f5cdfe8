//! `rot align GT EST`: the transform S with S·EST ≈ GT (Umeyama, as evo aligns), written as one
//! record; or, with `--apply`, EST aligned, pose by pose, in its own format.

use super::compare::{compared, output_plan, specs};
use crate::cli::{Align, AlignArgs};
use crate::codec::{map_poses, Codec};
use crate::diag::{Diagnostics, Error, Location};
use crate::form::{Form, FormOptions, Output, QuatOrder};
use crate::io::Item;
use crate::plan::{Holds, Source};
use crate::stream;

const SCALE: Item = Item::number(&["scale"]);

/// Runs `rot align`.
pub fn run(args: &AlignArgs, diag: &mut Diagnostics) -> Result<(), Error> {
    // Aligning is the point: se3 unless another alignment is named.
    let mut compare_args = args.compare.clone();
    if compare_args.alignment() == Align::None {
        compare_args.align = Align::Se3;
    }
    super::compare::check_out("--out", args.write.out.as_deref())?;
    let plan = output_plan(&args.write, None, args.degrees)?;
    let c = compared(&args.files(), &compare_args, plan, false, false, diag)?;
    let s = c.similarity;
    let sim3 = compare_args.alignment() == Align::Sim3;
    if args.apply {
        if args.to.is_some() {
            return Err(Error::usage(
                "--apply writes EST in its own form; drop --to",
            ));
        }
        let [_, est_spec] = specs(&args.files(), &compare_args)?;
        if args.est.as_os_str() == "-" {
            return Err(Error::usage(format!(
                "--apply reads EST again to write it aligned, which {} cannot be: give EST as a file",
                est_spec.what()
            )));
        }
        let mut input = est_spec.open(Source::Stream, Holds::given(None))?;
        let Some(from) = input.form else {
            return Ok(());
        };
        // In EST's own format, whatever the name of --out says, unless -o says otherwise.
        let plan = output_plan(&args.write, Some(input.format), args.degrees)?;
        let codec = Codec::new(from, vec![Output::Form(from)], &plan);
        return map_poses(&plan, &mut input, codec, diag, 0.0, |p| s.apply(&p));
    }
    if let Some(format) = args
        .write
        .output
        .filter(|f| Form::of_trajectory(*f).is_some())
    {
        return Err(Error::usage(format!(
            "rot align writes one transform, not a trajectory ({} is a trajectory format): write \
             it as text, CSV or JSON; --apply writes EST aligned, in its own format",
            format.name()
        )));
    }
    let form = args
        .to
        .map_or(Form::Tq(QuatOrder::ScalarFirst), |n| c.plan.form(n));
    if !form.is_pose() {
        return Err(Error::usage(format!(
            "the alignment is a pose; write it in a pose form (tq, pose, pose34, t-euler), not {form}"
        )));
    }
    let mut items = Vec::new();
    if sim3 {
        items.push(SCALE);
    }
    items.push(*form.item());
    let width = items.iter().map(Item::len).sum();
    let (mut writer, _) = c.plan.writer(None, items, false)?;
    let mut run = c.plan.run(diag, None);
    let pose = s.pose();
    let options: FormOptions = c.plan.options;
    stream::generate(&mut run, &mut writer, 1, width, |_, diag, out| {
        let at = usize::from(sim3);
        if sim3 {
            out[0] = s.scale;
        }
        let warning = form
            .write(&pose, f64::EPSILON, &options, &mut out[at..])
            .map_err(|e| crate::codec::form_error(e, Location::Arguments))?;
        diag.warn_if(Location::Arguments, warning)
    })
}

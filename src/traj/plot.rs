//! The picture `--plot FILE.svg` draws for `rot ape` and `rot rpe`: the two trajectories from above
//! (x–y, GT and EST aligned, EST's poses coloured by their error) and the error over time, with its
//! rmse, mean and median marked. Gathered pair by pair in bounded memory: at most a few thousand
//! points of each, the errors kept as the least and largest of consecutive runs, so that no spike is
//! lost.

use super::seconds;
use super::stats::Statistics;
use crate::diag::Error;
use crate::io::stamp::StampUnit;
use crate::rotation::Pose;
use plotters::prelude::*;
use std::path::Path;

/// About as many points of each line as are drawn.
const POINTS: usize = 4000;

/// The errors of one run of consecutive ones: the least and the largest, with their times, and where
/// the largest was.
#[derive(Clone, Copy)]
struct Run {
    count: usize,
    least: (f64, f64),
    largest: (f64, f64),
    at: [f64; 3],
}

/// What `--plot` draws, gathered pair by pair.
pub struct Plot {
    /// One pose of the trajectories kept every `stride`.
    stride: usize,
    /// Errors per run: doubled, and the runs merged two by two, whenever there are twice as many
    /// as drawn (the number of errors is not known before: RPE's steps by path or angle).
    run_length: usize,
    poses: usize,
    errors: usize,
    gt: Vec<[f64; 3]>,
    est: Vec<[f64; 3]>,
    /// The runs of errors closed, in time order.
    runs: Vec<Run>,
    run: Option<Run>,
    /// The time of the first error (seconds), where the pairs have times.
    start: Option<f64>,
    timed: bool,
}

/// What the picture says around its data.
pub struct Labels {
    /// Its title: the metric and the files.
    pub title: String,
    /// The errors' unit ("m", "rad", "°", or none).
    pub unit: &'static str,
    /// Whether EST was aligned to GT.
    pub aligned: bool,
}

impl Plot {
    /// A picture of `pairs` pairs.
    pub fn new(pairs: usize) -> Plot {
        Plot {
            stride: pairs.div_ceil(POINTS).max(1),
            run_length: 1,
            poses: 0,
            errors: 0,
            gt: Vec::with_capacity(POINTS + 1),
            est: Vec::with_capacity(POINTS + 1),
            runs: Vec::with_capacity(POINTS + 1),
            run: None,
            start: None,
            timed: true,
        }
    }

    /// Takes a pair of poses (EST's aligned), for the trajectories.
    pub fn pose(&mut self, gt: &Pose, est: &Pose) {
        if self.poses % self.stride == 0 {
            self.gt.push(gt.translation);
            self.est.push(est.translation);
        }
        self.poses += 1;
    }

    /// Takes an error, at the time of its pair (where it has one) and drawn at the position of `at`.
    pub fn error(&mut self, time: Option<(&[u8], StampUnit)>, error: f64, at: &Pose) {
        let t = match time.and_then(|(text, unit)| seconds(text, unit)) {
            Some(t) if self.timed => t - *self.start.get_or_insert(t),
            _ => {
                self.timed = false;
                self.errors as f64
            }
        };
        self.errors += 1;
        let here = at.translation;
        let run = self.run.get_or_insert(Run {
            count: 0,
            least: (t, error),
            largest: (t, error),
            at: here,
        });
        if error < run.least.1 {
            run.least = (t, error);
        }
        if error > run.largest.1 {
            run.largest = (t, error);
            run.at = here;
        }
        run.count += 1;
        if run.count == self.run_length {
            self.close_run();
        }
    }

    fn close_run(&mut self) {
        let Some(run) = self.run.take() else {
            return;
        };
        self.runs.push(run);
        if self.runs.len() == POINTS {
            let merged: Vec<Run> = self
                .runs
                .chunks(2)
                .map(|pair| {
                    let (a, b) = (pair[0], *pair.last().expect("one"));
                    Run {
                        count: a.count + b.count,
                        least: if b.least.1 < a.least.1 {
                            b.least
                        } else {
                            a.least
                        },
                        largest: if b.largest.1 > a.largest.1 {
                            b.largest
                        } else {
                            a.largest
                        },
                        at: if b.largest.1 > a.largest.1 {
                            b.at
                        } else {
                            a.at
                        },
                    }
                })
                .collect();
            self.runs.clear();
            self.runs.extend(merged);
            self.run_length *= 2;
        }
    }

    /// The error curve: each run's least and largest, in time order.
    fn curve(&self) -> Vec<(f64, f64)> {
        let mut curve = Vec::with_capacity(2 * self.runs.len());
        for run in &self.runs {
            let (a, b) = if run.least.0 <= run.largest.0 {
                (run.least, run.largest)
            } else {
                (run.largest, run.least)
            };
            curve.push(a);
            if b != a {
                curve.push(b);
            }
        }
        curve
    }

    /// Draws the picture into `path`, an SVG file.
    pub fn write(mut self, path: &Path, labels: &Labels, stats: &Statistics) -> Result<(), Error> {
        self.close_run();
        let failed = |e: &dyn std::fmt::Display| {
            Error::Write(std::io::Error::other(format!(
                "--plot {}: {e}",
                path.display()
            )))
        };
        // (plotters loops forever on a scale that is not finite.)
        let points = || self.gt.iter().chain(&self.est);
        let spans = (0..3).all(|k| {
            let (x, y) = square(points().map(|p| (p[k], p[(k + 1) % 3])), (1, 1));
            [x.0, x.1, y.0, y.1].iter().all(|v| v.is_finite())
        });
        let finite = spans && (stats.min.is_finite() && (stats.max * 1.3).is_finite());
        if !finite {
            return Err(Error::input(
                crate::diag::Location::Arguments,
                format!(
                    "--plot {}: the positions or the errors are too large to draw (the largest \
                     error is {})",
                    path.display(),
                    crate::format::shortest(stats.max)
                ),
            ));
        }
        self.draw(path, labels, stats).map_err(|e| failed(&e))
    }

    fn draw(
        &self,
        path: &Path,
        labels: &Labels,
        stats: &Statistics,
    ) -> Result<(), Box<dyn std::error::Error>> {
        let root = SVGBackend::new(path, (1280, 560)).into_drawing_area();
        root.fill(&WHITE)?;
        let root = root.titled(&labels.title, ("sans-serif", 22))?;
        let (left, right) = root.split_horizontally(640);
        let (map, bar) = left.split_horizontally(545);
        let unit = |what: &str| match labels.unit {
            "" => what.to_string(),
            u => format!("{what} [{u}]"),
        };
        let low = stats.min;
        let high = if stats.max > low {
            stats.max
        } else {
            low + (low.abs() * 1e-9).max(1e-300)
        };

        // The trajectories in the plane of GT's two axes of most motion (x-y from above for most;
        // x-z for a camera's KITTI poses, y down), at one scale.
        let (a, b) = plane(&self.gt);
        let on = |p: &[f64; 3]| (p[a], p[b]);
        let (xs, ys) = square(self.gt.iter().chain(&self.est).map(on), map.dim_in_pixel());
        let names = ["x", "y", "z"];
        let caption = match (a, b) {
            (0, 1) => "from above (x-y)".to_string(),
            _ => format!("{}-{}, the plane of most motion", names[a], names[b]),
        };
        let mut chart = ChartBuilder::on(&map)
            .caption(caption, ("sans-serif", 16))
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(60)
            .build_cartesian_2d(xs.0..xs.1, ys.0..ys.1)?;
        chart
            .configure_mesh()
            .x_desc(format!("{} [m]", names[a]))
            .y_desc(format!("{} [m]", names[b]))
            .label_style(("sans-serif", 12))
            .axis_desc_style(("sans-serif", 14))
            .light_line_style(WHITE)
            .draw()?;
        chart
            .draw_series(LineSeries::new(
                self.gt.iter().map(on),
                BLACK.stroke_width(2),
            ))?
            .label("GT")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], BLACK.stroke_width(2)));
        chart
            .draw_series(LineSeries::new(
                self.est.iter().map(on),
                RGBColor(150, 150, 150).stroke_width(1),
            ))?
            .label(if labels.aligned {
                "EST, aligned; dots: its error"
            } else {
                "EST; dots: its error"
            })
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], RGBColor(150, 150, 150)));
        chart.draw_series(self.runs.iter().map(|r| {
            let e = r.largest.1;
            Circle::new(on(&r.at), 3, colour((e - low) / (high - low)).filled())
        }))?;
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperLeft)
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .draw()?;

        // The colour bar of the errors.
        let mut scale = ChartBuilder::on(&bar)
            .caption(unit("error"), ("sans-serif", 13))
            .margin_top(16)
            .margin_bottom(52)
            .margin_left(4)
            .right_y_label_area_size(70)
            .build_cartesian_2d(0.0..1.0, low..high)?;
        scale
            .configure_mesh()
            .disable_mesh()
            .disable_x_axis()
            .y_labels(6)
            .y_label_style(("sans-serif", 12))
            .draw()?;
        let steps = 64;
        scale.draw_series((0..steps).map(|i| {
            let (a, b) = (i as f64 / steps as f64, (i + 1) as f64 / steps as f64);
            let (y0, y1) = (low + a * (high - low), low + b * (high - low));
            Rectangle::new([(0.0, y0), (0.75, y1)], colour((a + b) / 2.0).filled())
        }))?;

        // The error over time, with its statistics.
        let curve = self.curve();
        let t_end = curve.last().map_or(1.0, |p| p.0).max(f64::MIN_POSITIVE);
        let mut chart = ChartBuilder::on(&right)
            .caption("error over time", ("sans-serif", 16))
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(70)
            // (Room above the errors for the legend.)
            .build_cartesian_2d(0.0..t_end, 0.0..high * 1.3)?;
        let x_desc = if self.timed {
            "time since the first pair [s]"
        } else {
            "pair"
        };
        let whole = |x: &f64| format!("{x:.0}");
        let mut mesh = chart.configure_mesh();
        if !self.timed {
            mesh.x_label_formatter(&whole);
        }
        mesh.x_desc(x_desc)
            .y_desc(unit("error"))
            .label_style(("sans-serif", 12))
            .axis_desc_style(("sans-serif", 14))
            .light_line_style(WHITE)
            .draw()?;
        chart
            .draw_series(LineSeries::new(
                curve.iter().copied(),
                RGBColor(31, 119, 180),
            ))?
            .label("error")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], RGBColor(31, 119, 180)));
        for (name, value, colour) in [
            ("rmse", stats.rmse, RGBColor(214, 39, 40)),
            ("mean", stats.mean, RGBColor(44, 160, 44)),
            ("median", stats.median, RGBColor(255, 127, 14)),
        ] {
            let style = colour.stroke_width(2);
            chart
                .draw_series(LineSeries::new([(0.0, value), (t_end, value)], style))?
                .label(format!("{name} {}", short(value)))
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], style));
        }
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperRight)
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .draw()?;
        root.present()?;
        Ok(())
    }
}

/// The two axes along which `points` spread most, in order.
fn plane(points: &[[f64; 3]]) -> (usize, usize) {
    let range = |k: usize| {
        let (lo, hi) = points
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| {
                (lo.min(p[k]), hi.max(p[k]))
            });
        if hi >= lo {
            hi - lo
        } else {
            0.0
        }
    };
    let r = [range(0), range(1), range(2)];
    let least = (0..3).fold(2, |m, k| if r[k] < r[m] { k } else { m });
    match least {
        0 => (1, 2),
        1 => (0, 2),
        _ => (0, 1),
    }
}

/// The ranges of x and y that hold `points` at one scale in an area of `pixels`, with a margin (and
/// room above for the legend).
fn square(
    points: impl Iterator<Item = (f64, f64)>,
    pixels: (u32, u32),
) -> ((f64, f64), (f64, f64)) {
    let (mut x0, mut x1, mut y0, mut y1) = (
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::INFINITY,
        f64::NEG_INFINITY,
    );
    for (x, y) in points.filter(|(x, y)| x.is_finite() && y.is_finite()) {
        (x0, x1, y0, y1) = (x0.min(x), x1.max(x), y0.min(y), y1.max(y));
    }
    if x0 > x1 {
        return ((-1.0, 1.0), (-1.0, 1.0));
    }
    let aspect = f64::from(pixels.0.max(1)) / f64::from(pixels.1.max(1));
    let (cx, cy) = ((x0 + x1) / 2.0, (y0 + y1) / 2.0);
    let half_y = ((y1 - y0) / 2.0).max((x1 - x0) / 2.0 / aspect).max(1e-9) * 1.08;
    let half_x = half_y * aspect;
    let room = 0.35 * half_y;
    (
        (cx - half_x, cx + half_x),
        (cy - half_y, cy + half_y + room),
    )
}

/// A colour for `f` in [0, 1], from dark blue through green to yellow (as viridis).
fn colour(f: f64) -> RGBColor {
    const STOPS: [(f64, f64, f64); 5] = [
        (68.0, 1.0, 84.0),
        (59.0, 82.0, 139.0),
        (33.0, 145.0, 140.0),
        (94.0, 201.0, 98.0),
        (253.0, 231.0, 37.0),
    ];
    let f = if f.is_finite() {
        f.clamp(0.0, 1.0)
    } else {
        1.0
    };
    let x = f * (STOPS.len() - 1) as f64;
    let i = (x as usize).min(STOPS.len() - 2);
    let (a, b, t) = (STOPS[i], STOPS[i + 1], x - i as f64);
    let mix = |p: f64, q: f64| (p + (q - p) * t).round() as u8;
    RGBColor(mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
}

/// A statistic as the legend shows it: four significant digits.
fn short(x: f64) -> String {
    if x == 0.0 || !x.is_finite() {
        return format!("{x}");
    }
    let digits = (3 - x.abs().log10().floor() as i32).clamp(0, 17) as usize;
    format!("{x:.digits$}")
}

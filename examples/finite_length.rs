//! What side leakage does to a design's answers: the finite-length film against the
//! infinitely long one over the bearing's length to diameter ratio L/D from 0.5 to 4, for
//! the two ways a design can be made longer (docs/finite-length.md):
//!
//! - **the paper's design**: its dimensionless groups held, so the shells, springs and the
//!   journal's mass per unit axial length stay the same (EI, k and m grow with d);
//! - **the reference SI design** (examples/designs/reference.toml): its parts held (EI, k
//!   and m the same), so the groups r, c₃ and Γ change with d.
//!
//! At each L/D and film: the load capacity at the accepted minimum film of 5 µm, the thinnest
//! film under 91.19 N, the threshold of instability in load at 9500 rad/s, K and C at 50 Hz
//! under 91.19 N, and the lift-off speed under 91.19 N.
//!
//! ```text
//! cargo run --release --example finite_length -- [--out docs/figures/finite-length]
//! ```
//!
//! Prints the table docs/finite-length.md quotes (Markdown) and writes SVG plots to OUT;
//! with `--out docs/figures/finite-length` it overwrites that page's tracked figures.

use std::path::PathBuf;

use clap::Parser;
use shell_bearing::answers::threshold::Vary;
use shell_bearing::answers::{self, AnswerError, DesignSource, Inputs};
use shell_bearing::model::finite_film::FilmModel;
use shell_bearing::plot::{Axis, Series, line_chart};

#[derive(Parser, Debug)]
#[command(about = "The finite-length film against the long film over L/D")]
struct Args {
    /// Folder for the SVG plots.
    #[arg(long, default_value = "out/finite-length")]
    out: PathBuf,
    /// The finite film's axial cells.
    #[arg(long, default_value_t = 16)]
    axial_cells: i64,
}

/// The L/D of the study (d = 2 R_j L/D with R_j = 20 mm).
const RATIOS: [f64; 7] = [0.5, 0.75, 1.0, 1.5, 2.0, 3.0, 4.0];
/// The load of the reference design \[N\]: l = 120 at the reference scales.
const LOAD: f64 = 91.1925;
/// The accepted minimum film \[m\].
const MIN_FILM: f64 = 5e-6;

/// The two families of longer designs.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Family {
    /// The paper's groups held (per unit length).
    Paper,
    /// The reference SI design's parts held.
    Reference,
}

impl Family {
    fn name(self) -> &'static str {
        match self {
            Family::Paper => "paper's design",
            Family::Reference => "reference SI design",
        }
    }

    /// The design of this family at axial length `d` \[m\], as a design file's table.
    fn design(self, d: f64) -> toml::Table {
        let reference = concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/examples/designs/reference.toml"
        );
        let mut table: toml::Table = std::fs::read_to_string(reference)
            .expect("the reference design")
            .parse()
            .expect("TOML");
        // The operating point is given on every call.
        for key in ["speed", "load_x", "load_y"] {
            table.remove(key);
        }
        let d0 = table["axial_length"].as_float().expect("axial_length");
        table.insert("axial_length".into(), d.into());
        if self == Family::Paper {
            for key in [
                "journal_mass",
                "shell_bending_stiffness",
                "spring_stiffness",
            ] {
                let v = table[key].as_float().expect("a number");
                table.insert(key.into(), (v * d / d0).into());
            }
        }
        table
    }
}

/// A plot of the study: its file, title, y axis and the value of a row it shows.
type Plot<'a> = (&'a str, &'a str, Axis<'a>, fn(&Row) -> Option<f64>);

/// One row of the study.
#[derive(Debug, Clone, Copy, Default)]
struct Row {
    capacity: Option<f64>,
    min_film: Option<f64>,
    threshold: Option<f64>,
    k: [f64; 2],
    c: [f64; 2],
    liftoff: Option<f64>,
}

fn inputs(table: &toml::Table, film: FilmModel, cells: i64, load: f64) -> Inputs {
    Inputs {
        design: Some(DesignSource::Table(table.clone())),
        load_newton: Some(load),
        speed: Some(9500.0),
        film: Some(film),
        // The axial cells are the finite film's (refused with the long film).
        axial_cells: (film == FilmModel::Finite).then_some(cells),
        ..Inputs::default()
    }
}

/// The thinnest film \[m\] under `load` N.
fn film_at(table: &toml::Table, film: FilmModel, cells: i64, load: f64) -> Option<f64> {
    answers::equilibrium::compute(&inputs(table, film, cells, load))
        .ok()
        .map(|a| a.min_film)
}

/// The load \[N\] under which the thinnest film is 5 µm: bracketed by doubling from 91 N,
/// then bisected in log(load) to 1e-4.
fn capacity(table: &toml::Table, film: FilmModel, cells: i64) -> Option<f64> {
    let thin = |w: f64| film_at(table, film, cells, w).map(|h| h < MIN_FILM);
    let (mut lo, mut hi) = (LOAD, LOAD);
    if thin(LOAD)? {
        while thin(lo)? {
            hi = lo;
            lo /= 2.0;
        }
    } else {
        while !thin(hi)? {
            lo = hi;
            hi *= 2.0;
            if hi > 1e5 {
                return None;
            }
        }
    }
    while hi / lo > 1.0 + 1e-4 {
        let mid = (lo * hi).sqrt();
        if thin(mid)? {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    Some((lo * hi).sqrt())
}

fn row(family: Family, ratio: f64, film: FilmModel, cells: i64) -> Row {
    let table = family.design(2.0 * 0.02 * ratio);
    let at_load = inputs(&table, film, cells, LOAD);
    let capacity = capacity(&table, film, cells);
    // Between a light load and the capacity at 5 µm: the loads a design is run at.
    let threshold = answers::threshold::compute(
        &Inputs {
            load_newton: None,
            ..at_load.clone()
        },
        &answers::threshold::Options {
            vary: Vary::Load,
            from: 2.0,
            to: capacity.unwrap_or(1000.0),
            newtons: true,
        },
    );
    let coefficients = answers::coefficients::compute(
        &at_load,
        &answers::coefficients::Options {
            frequencies: vec![50.0],
            speeds: vec![],
            tilt: false,
        },
    );
    let liftoff = answers::liftoff::compute(
        &Inputs {
            speed: None,
            ..at_load.clone()
        },
        &answers::liftoff::Options {
            coast_down: 0.0,
            ..answers::liftoff::Options::default()
        },
    );
    let note = |what: &str, e: &AnswerError| {
        eprintln!("{} L/D {ratio} {film:?}: no {what}: {e}", family.name());
    };
    let mut row = Row {
        capacity,
        min_film: film_at(&table, film, cells, LOAD),
        ..Row::default()
    };
    match threshold {
        Ok(t) if t.converged => row.threshold = Some(t.threshold),
        Ok(_) => eprintln!(
            "{} L/D {ratio} {film:?}: threshold not converged",
            family.name()
        ),
        Err(e) => note("threshold", &e),
    }
    match coefficients {
        Ok(c) => {
            row.k = [c.kxx[0], c.kyy[0]];
            row.c = [c.cxx[0], c.cyy[0]];
        }
        Err(e) => note("coefficients", &e),
    }
    match liftoff {
        Ok(l) => row.liftoff = Some(l.liftoff_speed),
        Err(e) => note("lift-off", &e),
    }
    row
}

fn cell(v: Option<f64>, scale: f64, digits: usize) -> String {
    v.map_or("–".into(), |v| format!("{:.*}", digits, v * scale))
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args = Args::parse();
    std::fs::create_dir_all(&args.out)?;
    let started = std::time::Instant::now();
    let films = [FilmModel::Long, FilmModel::Finite];
    let families = [Family::Paper, Family::Reference];
    let mut rows = Vec::new();
    for family in families {
        for &ratio in &RATIOS {
            for film in films {
                rows.push((
                    family,
                    ratio,
                    film,
                    row(family, ratio, film, args.axial_cells),
                ));
            }
        }
    }
    println!(
        "| design | L/D | film | capacity at 5 µm [N] | min film at 91 N [µm] | threshold [N] | \
         k_xx, k_yy at 50 Hz [MN/m] | c_xx, c_yy at 50 Hz [N·s/m] | lift-off [rad/s] |"
    );
    println!("|---|---|---|---|---|---|---|---|---|");
    for (family, ratio, film, r) in &rows {
        println!(
            "| {} | {ratio} | {} | {} | {} | {} | {:.2}, {:.2} | {:.0}, {:.0} | {} |",
            family.name(),
            match film {
                FilmModel::Long => "long",
                FilmModel::Finite => "finite",
            },
            cell(r.capacity, 1.0, 1),
            cell(r.min_film, 1e6, 3),
            cell(r.threshold, 1.0, 1),
            r.k[0] * 1e-6,
            r.k[1] * 1e-6,
            r.c[0],
            r.c[1],
            cell(r.liftoff, 1.0, 0),
        );
    }
    let ratio_axis = Axis {
        quantity: "length over diameter L/D",
        unit: "1",
    };
    let plots: [Plot; 6] = [
        (
            "capacity.svg",
            "Load capacity at the accepted minimum film of 5 µm",
            Axis {
                quantity: "load",
                unit: "N",
            },
            |r| r.capacity,
        ),
        (
            "min-film.svg",
            "Thinnest film under 91.19 N at 9500 rad/s",
            Axis {
                quantity: "thinnest film",
                unit: "µm",
            },
            |r| r.min_film.map(|h| h * 1e6),
        ),
        (
            "threshold.svg",
            "Threshold of instability in load at 9500 rad/s (unstable below)",
            Axis {
                quantity: "load",
                unit: "N",
            },
            |r| r.threshold,
        ),
        (
            "stiffness.svg",
            "Direct stiffness k_yy at 50 Hz under 91.19 N",
            Axis {
                quantity: "k_yy",
                unit: "MN/m",
            },
            |r| Some(r.k[1] * 1e-6),
        ),
        (
            "damping.svg",
            "Direct damping c_yy at 50 Hz under 91.19 N",
            Axis {
                quantity: "c_yy",
                unit: "N·s/m",
            },
            |r| Some(r.c[1]),
        ),
        (
            "liftoff.svg",
            "Lift-off speed under 91.19 N",
            Axis {
                quantity: "lift-off speed",
                unit: "rad/s",
            },
            |r| r.liftoff,
        ),
    ];
    let labels: Vec<String> = families
        .iter()
        .flat_map(|family| {
            films.iter().map(move |film| {
                format!(
                    "{}, {} film",
                    family.name(),
                    match film {
                        FilmModel::Long => "long",
                        FilmModel::Finite => "finite",
                    }
                )
            })
        })
        .collect();
    for (file, title, y, value) in plots {
        let mut series = Vec::new();
        for (k, (family, film)) in families
            .iter()
            .flat_map(|f| films.iter().map(move |m| (*f, *m)))
            .enumerate()
        {
            let points = rows
                .iter()
                .filter(|(fa, _, fi, _)| *fa == family && *fi == film)
                .filter_map(|(_, ratio, _, r)| value(r).map(|v| (*ratio, v)))
                .collect();
            series.push(Series {
                label: &labels[k],
                points,
            });
        }
        line_chart(&args.out.join(file), title, ratio_axis, y, &series, false)?;
    }
    eprintln!(
        "{} rows in {:.1} s; plots in {}",
        rows.len(),
        started.elapsed().as_secs_f64(),
        args.out.display()
    );
    Ok(())
}

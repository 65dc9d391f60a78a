//! The finite-length film through the FMU (both variants): `film_model`, `axial_cells`, the
//! tilt inputs and the moment outputs, against the Rust library converted with the scales of
//! docs/model.md §8; and the long film, which the tilt leaves unchanged to the bit.

mod fmi_common;

use fmi_common::{Fmu, Instance, Status};
use shell_bearing::bearing::JournalPath;
use shell_bearing::model::finite_film::FilmModel;
use shell_bearing::model::scales::Scales;
use shell_bearing::{Bearing, Parameters};

const TILT: [f64; 2] = [1e-4, -5e-5];

/// The finite film of 6 axial cells on J = 12 at the paper's l = 120 (and tilted by TILT),
/// as the FMU's parameters set it.
fn finite(scales: &Scales) -> Parameters {
    Parameters {
        intervals: 12,
        film_model: FilmModel::Finite,
        axial_cells: 6,
        tilt_x: scales.tilt_from_si(TILT[0]),
        tilt_y: scales.tilt_from_si(TILT[1]),
        ..Parameters::paper(scales.load_from_si(91.1925, 40.0))
    }
}

/// Sets `inst` to the finite film of [`finite`] (6 axial cells on J = 12).
fn finite_film_on(inst: &Instance) {
    assert_eq!(inst.set_integer("film_model", 1), Status::fmi2OK);
    assert_eq!(inst.set_integer("axial_cells", 6), Status::fmi2OK);
    assert_eq!(inst.set_integer("intervals", 12), Status::fmi2OK);
}

#[test]
fn the_force_driven_fmu_runs_the_tilted_finite_film_as_the_library_does() {
    let fmu = Fmu::unpack("finite-force", 4, 21);
    let inst = fmu.instantiate("finite", false);
    finite_film_on(&inst);
    assert_eq!(
        inst.set_reals(&[("tilt_x", TILT[0]), ("tilt_y", TILT[1])]),
        Status::fmi2OK
    );
    inst.initialize(0.0, None);
    let (h, n) = (4e-5, 50);
    inst.run(0.0, h, n);
    let scales = Scales::default();
    let mut bearing = Bearing::new(finite(&scales)).unwrap();
    for k in 1..=n {
        bearing
            .advance_to(scales.time_from_si(k as f64 * h))
            .unwrap();
    }
    let shaft = bearing.shaft();
    let moment = bearing.film_moment();
    let [x, y, mx, my] = inst.reals(&["x", "y", "moment_x", "moment_y"])[..] else {
        unreachable!()
    };
    assert!(
        (x - scales.length_to_si(shaft.x)).abs() <= 1e-12 * x.abs(),
        "{x}"
    );
    assert!(
        (y - scales.length_to_si(shaft.y)).abs() <= 1e-12 * y.abs(),
        "{y}"
    );
    // In N·m: the dimensionless moment times p_a B² d.
    let unit = 101_325.0 * 0.01 * 0.01 * 0.03;
    assert!((mx - unit * moment[0]).abs() <= 1e-12 * mx.abs(), "{mx}");
    assert!((my - unit * moment[1]).abs() <= 1e-12 * my.abs(), "{my}");
    // A tilt about x makes the film thinner on one side: a restoring moment about x.
    assert!(mx < 0.0 && mx.abs() > 1e-4, "moment_x {mx} N·m");
    // The tilt changed from the initial inputs on: the shaft and the moment follow.
    assert_eq!(
        inst.set_reals(&[("tilt_x", 0.0), ("tilt_y", 0.0)]),
        Status::fmi2OK
    );
    for k in n..n + 20 {
        assert_eq!(inst.step(k as f64 * h, h), Status::fmi2OK);
    }
    bearing.set_tilt([0.0; 2]).unwrap();
    for k in n + 1..=n + 20 {
        bearing
            .advance_to(scales.time_from_si(k as f64 * h))
            .unwrap();
    }
    let moment = bearing.film_moment();
    let mx = inst.real("moment_x");
    assert!(
        (mx - unit * moment[0]).abs() <= 1e-12 * mx.abs().max(1e-12),
        "{mx}"
    );
}

#[test]
fn the_motion_driven_fmu_gives_the_moments_of_the_tilted_finite_film() {
    let fmu = Fmu::unpack_motion("finite-motion");
    let inst = fmu.instantiate("finite", false);
    finite_film_on(&inst);
    let position = [0.0, 1e-5];
    assert_eq!(
        inst.set_reals(&[
            ("x", position[0]),
            ("y", position[1]),
            ("tilt_x", TILT[0]),
            ("tilt_y", TILT[1]),
        ]),
        Status::fmi2OK
    );
    inst.initialize(0.0, None);
    let (h, n) = (4e-5, 25);
    inst.run(0.0, h, n);
    let scales = Scales::default();
    let mut params = finite(&scales);
    [params.initial_x, params.initial_y] = position.map(|p| scales.length_from_si(p));
    [params.load_x, params.load_y] = [0.0; 2];
    let mut bearing = Bearing::new(params).unwrap();
    let held = [
        scales.length_from_si(position[0]),
        scales.length_from_si(position[1]),
    ];
    bearing
        .set_journal_path(Some(JournalPath::hold(0.0, held)))
        .unwrap();
    for k in 1..=n {
        bearing
            .advance_to(scales.time_from_si(k as f64 * h))
            .unwrap();
    }
    let force = bearing.film_force();
    let moment = bearing.film_moment();
    let [fy, mx, my] = inst.reals(&["force_y", "moment_x", "moment_y"])[..] else {
        unreachable!()
    };
    assert!(
        (fy - scales.force_to_si(force[1])).abs() <= 1e-12 * fy.abs(),
        "{fy}"
    );
    assert!(
        (mx - scales.moment_to_si(moment[0])).abs() <= 1e-12 * mx.abs(),
        "{mx}"
    );
    assert!(
        (my - scales.moment_to_si(moment[1])).abs() <= 1e-12 * my.abs(),
        "{my}"
    );
    assert!(mx.abs() > 1e-4, "moment_x {mx} N·m");
}

#[test]
fn the_long_film_ignores_the_tilt_to_the_bit() {
    let fmu = Fmu::unpack("long-tilt", 4, 21);
    let straight = fmu.instantiate("straight", false);
    straight.initialize(0.0, None);
    let expected = straight.run(0.0, 4e-5, 20);
    let tilted = fmu.instantiate("tilted", false);
    assert_eq!(
        tilted.set_reals(&[("tilt_x", TILT[0]), ("tilt_y", TILT[1])]),
        Status::fmi2OK
    );
    tilted.initialize(0.0, None);
    assert_eq!(tilted.run(0.0, 4e-5, 20), expected);
    assert_eq!(tilted.reals(&["moment_x", "moment_y"]), vec![0.0, 0.0]);
}

//! The outputs and calculated parameters of a bearing state, in SI (docs/interface.md), by
//! value reference.

use crate::bearing::Bearing;
use crate::fmi2::variables::Scalar;
use crate::model::NodeVar;
use std::cell::OnceCell;

use super::variables::{Output, Quantity, ShellOutput, StationOutput, station_position};

/// The per-shell values behind the `shell[i].…` outputs (dimensionless).
struct ShellSnapshot {
    force: [f64; 2],
    contact_force: [f64; 2],
    min_film: f64,
    forces: crate::bearing::ShellForces,
    spring_gap: f64,
    shell_gap: f64,
    spring_contact: bool,
    shell_contact: bool,
}

/// Writes the outputs and calculated parameters of `bearing` among `wanted` (value
/// references; all when `None`) into `out`, following `quantities`; parameters and inputs
/// are left alone. What an output needs (a shell's forces, the film's minimum, the
/// stations' places on the mesh) is computed once, and only if a wanted output needs it.
/// `reference_bearing_number` is Λ_ref, which converts the sliding work into joules.
pub(super) fn evaluate(
    bearing: &Bearing,
    quantities: &[Quantity],
    stations: usize,
    reference_bearing_number: f64,
    wanted: Option<&[u32]>,
    out: &mut [Scalar],
) {
    let scales = bearing.parameters().scales();
    let params = bearing.parameters();
    let limit = params.min_film_limit;
    let shell_length = params.shell_length;
    let shaft = bearing.shaft();
    let last = bearing.last_step();
    let min = OnceCell::new();
    let min = || *min.get_or_init(|| bearing.min_film());
    // Where each station lies on the mesh, found once for all shells.
    let located = OnceCell::new();
    let located = |k: usize| {
        located.get_or_init(|| {
            (0..stations)
                .map(|k| {
                    bearing
                        .mesh()
                        .locate(station_position(shell_length, stations, k))
                })
                .collect::<Vec<(usize, f64)>>()
        })[k]
    };
    let shells: Vec<OnceCell<ShellSnapshot>> =
        (0..bearing.shells()).map(|_| OnceCell::new()).collect();
    let shell = |i: usize| {
        shells[i].get_or_init(|| {
            let view = bearing.shell(i);
            ShellSnapshot {
                force: view.film_force(),
                contact_force: view.contact_force(),
                min_film: view.min_film().value,
                forces: view.forces(),
                spring_gap: view.spring_gap(),
                shell_gap: view.shell_gap(),
                spring_contact: view.spring_contact(),
                shell_contact: view.shell_contact(),
            }
        })
    };
    // Bearing::film_force and Bearing::contact_force, summed the same way from the shells'.
    let sum = |part: fn(&ShellSnapshot) -> [f64; 2]| {
        (0..shells.len()).fold([0.0; 2], |acc, i| {
            let f = part(shell(i));
            [acc[0] + f[0], acc[1] + f[1]]
        })
    };
    let totals = OnceCell::new();
    let totals = || *totals.get_or_init(|| (sum(|s| s.force), sum(|s| s.contact_force)));
    let count = |n: u64| Scalar::Integer(n.min(i32::MAX as u64) as i32);
    let real = Scalar::Real;
    let value = |quantity: &Quantity| -> Option<Scalar> {
        Some(match *quantity {
            Quantity::Parameter(_)
            | Quantity::Design(_)
            | Quantity::Switch(_)
            | Quantity::Input(_)
            | Quantity::Coefficient(_) => return None,
            Quantity::Output(o) => match o {
                Output::X => real(scales.length_to_si(shaft.x)),
                Output::Y => real(scales.length_to_si(shaft.y)),
                Output::Vx => real(scales.velocity_to_si(shaft.u)),
                Output::Vy => real(scales.velocity_to_si(shaft.v)),
                Output::ForceX => real(scales.force_to_si(totals().0[0])),
                Output::ForceY => real(scales.force_to_si(totals().0[1])),
                Output::MinFilm => real(scales.length_to_si(min().value)),
                Output::MinFilmShell => count(min().shell as u64 + 1),
                Output::MinFilmAngle => real(min().angle),
                Output::FilmAlarm => Scalar::Boolean(min().value < limit),
                Output::InternalSteps => count(bearing.steps()),
                Output::NewtonIterations => count(last.newton_iterations as u64),
                Output::ContactForce => {
                    let contact = totals().1;
                    real(scales.force_to_si(contact[0].hypot(contact[1])))
                }
                Output::ContactForceX => real(scales.force_to_si(totals().1[0])),
                Output::ContactForceY => real(scales.force_to_si(totals().1[1])),
                Output::FrictionTorque => {
                    real(scales.torque_to_si(bearing.friction_torque(), params.journal_radius))
                }
                Output::FrictionWork => real(scales.friction_work_to_si(
                    bearing.sliding_work(),
                    params.journal_radius,
                    reference_bearing_number,
                )),
            },
            Quantity::Shell(i, o) => {
                let s = shell(i);
                match o {
                    ShellOutput::ForceX => real(scales.force_to_si(s.force[0])),
                    ShellOutput::ForceY => real(scales.force_to_si(s.force[1])),
                    ShellOutput::MinFilm => real(scales.length_to_si(s.min_film)),
                    ShellOutput::F0 => real(scales.force_to_si(s.forces.f0)),
                    ShellOutput::F1 => real(scales.force_to_si(s.forces.f1)),
                    ShellOutput::F2 => real(scales.force_to_si(s.forces.f2)),
                    ShellOutput::F3 => real(scales.force_to_si(s.forces.f3)),
                    ShellOutput::SpringGap => real(scales.length_to_si(s.spring_gap)),
                    ShellOutput::ShellGap => real(scales.length_to_si(s.shell_gap)),
                    ShellOutput::SpringContact => Scalar::Boolean(s.spring_contact),
                    ShellOutput::ShellContact => Scalar::Boolean(s.shell_contact),
                    ShellOutput::ContactForce => {
                        real(scales.force_to_si(s.contact_force[0].hypot(s.contact_force[1])))
                    }
                }
            }
            Quantity::Station(i, k, o) => {
                let view = bearing.shell(i);
                real(match o {
                    StationOutput::Pressure => scales
                        .pressure_to_si(view.interpolate_located(NodeVar::Pressure, located(k))),
                    StationOutput::Film => {
                        scales.length_to_si(view.interpolate_located(NodeVar::Film, located(k)))
                    }
                    StationOutput::Angle => {
                        view.angle_at(station_position(shell_length, stations, k))
                    }
                })
            }
        })
    };
    let mut write = |vr: usize| {
        if let Some(v) = value(&quantities[vr]) {
            out[vr] = v;
        }
    };
    match wanted {
        Some(wanted) => wanted.iter().for_each(|&vr| write(vr as usize)),
        None => (0..quantities.len()).for_each(write),
    }
}

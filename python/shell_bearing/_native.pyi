"""Type stubs of shell_bearing's compiled core (re-exported by shell_bearing; docs/python.md).

Every analysis returns a dict with the keys of the matching ``shell-bearing ... --json``
answer (docs/analysis.md §2): numbers as float (counts as int), lists of numbers as numpy
arrays, nested objects as dicts. Each takes the design and the operating point the same way:

    design: None (the paper's design at the reference scales), a path to a design file
        (TOML, the FMU's parameter names in SI, e.g. examples/designs/reference.toml) or a
        dict of its keys (unknown keys are refused by the library's parser, by name);
    load: the load along the load line in the paper's units l (the paper's design only),
    load_newton: or in newtons (external; the design's weight m·g is added);
    speed: the shaft speed [rad/s],
    lam: or the bearing number Λ (the paper's design only);
    film: "long" (the paper's infinitely long film, no side leakage) or "finite" (the
        finite-length film over the design's axial_length: side leakage; docs/model.md §10),
    axial_cells: the finite film's cells across the axial length (2 to the library's
        maximum; with the finite film only) (the command's --film and --axial-cells).

Not given: the design file's load_x/load_y and speed, else 91.1925 N (l = 120) and
9500 rad/s (Λ = 19 for the paper's design); the design's film_model and axial_cells, else
the long film and 16 cells. Every answer says which film it is for: film_model ("long" or
"finite"), axial_cells and length_ratio (d/(2R_j), the bearing's L/D).

Raises ValueError for a bad input (the message names the argument, its value and its range),
OSError for a design file that cannot be read, AnalysisError where there is no answer.
"""

import os
from typing import Any, Literal, Mapping, Sequence, Union

import numpy as np
import numpy.typing as npt

Design = Union[None, str, os.PathLike[str], Mapping[str, Union[float, int, str, bool]]]
Film = Literal["long", "finite"]
Answer = dict[str, Any]

class ShellBearingError(RuntimeError):
    """Base of the package's own errors (a bad input is a ValueError instead)."""

class StepError(ShellBearingError):
    """A time step could not be completed; the bearing keeps its last accepted state."""

class AnalysisError(ShellBearingError):
    """An analysis has no answer: no equilibrium, no change of stability in the bracket, a
    singular system."""

class InternalError(ShellBearingError):
    """A bug in ShellBearing (a Rust panic, caught): please report it with the inputs."""

def equilibrium(design: Design = None, *, load: float | None = None,
                load_newton: float | None = None, speed: float | None = None,
                lam: float | None = None, film: Film | None = None,
                axial_cells: int | None = None) -> Answer:
    """The static equilibrium: x, y [m], min_film [m], min_film_shell, min_film_angle [rad],
    film_alarm, contact_force [N], shell_load_fraction, force_residual [N], contacts, ...
    (`shell-bearing equilibrium --json`)."""

def stability(design: Design = None, *, load: float | None = None,
              load_newton: float | None = None, speed: float | None = None,
              lam: float | None = None, film: Film | None = None,
              axial_cells: int | None = None) -> Answer:
    """The linear stability of the equilibrium: stable, growth_rate, frequency, whirl_ratio,
    eigenvalues (10 × [re, im]), growth_rate_per_second [1/s], frequency_hz [Hz], ...
    (`shell-bearing stability --json`)."""

def threshold(vary: str, lo: float, hi: float, *, newtons: bool = False,
              design: Design = None, load: float | None = None,
              load_newton: float | None = None, speed: float | None = None,
              lam: float | None = None, film: Film | None = None,
              axial_cells: int | None = None) -> Answer:
    """The load (vary="load": l, or N with newtons=True) or speed (vary="speed", rad/s) at
    which the least damped mode's growth rate changes sign between lo and hi: threshold,
    bracket, growth_rates, whirl_ratio, ... (`shell-bearing threshold --json`)."""

def coefficients(frequencies_hz: Sequence[float] | None = None, *,
                 speeds: Sequence[float] | None = None, tilt: bool = False,
                 design: Design = None, load: float | None = None,
                 load_newton: float | None = None, speed: float | None = None,
                 lam: float | None = None, film: Film | None = None,
                 axial_cells: int | None = None) -> Answer:
    """Stiffness and damping in SI, kxx ... cyy [N/m, N·s/m] as arrays: at whirl
    frequencies_hz [Hz] at the speed, or synchronous at each of speeds [rad/s] about its own
    equilibrium (`shell-bearing coefficients --json`); in the FMU's frame (key "frame").

    tilt=True (film="finite", at frequencies_hz; `--tilt`): also "tilt", the 4 × 4
    coefficients of the forces and moments on the journal (rows: force_x, force_y,
    moment_x, moment_y) against its displacement and tilt (columns: x, y, tilt_x, tilt_y):
    {"rows": [...], "columns": [...], "stiffness": an (n, 4, 4) array [N/m, N/rad in the
    force rows; N·m/m, N·m/rad in the moment rows], "damping": (n, 4, 4) [N·s/m, N·s/rad;
    N·m·s/m, N·m·s/rad]}, one 4 × 4 table a frequency."""

def liftoff(design: Design = None, *, points: int | None = None,
            coast_down: float | None = None, load: float | None = None,
            load_newton: float | None = None, speed: float | None = None,
            lam: float | None = None, film: Film | None = None,
            axial_cells: int | None = None) -> Answer:
    """The lift-off speed [rad/s] at the load, the contact force against speed from rest to
    the speed (points points, 41 by default), and the touchdown speed of a coast-down of
    coast_down seconds (0.1 by default; 0: none) (`shell-bearing liftoff --json`)."""

def stability_map(loads: Sequence[float], speeds: Sequence[float], *, newtons: bool = False,
                  design: Design = None, load: float | None = None,
                  load_newton: float | None = None, speed: float | None = None,
                  lam: float | None = None, film: Film | None = None,
                  axial_cells: int | None = None) -> Answer:
    """Growth rate, whirl ratio and thinnest film over loads (l, or N with newtons=True) ×
    speeds [rad/s], with the threshold loads at each speed (`shell-bearing map`'s
    map.json)."""

def design_defaults() -> dict[str, float | int]:
    """Every key a design file takes with the reference design's value (SI, the FMU's names),
    but the operating point (speed, load_x, load_y)."""

class Bearing:
    """A conforming shell gas bearing stepping in time, in SI (the force-driven FMU's
    variables: seconds, metres, newtons, rad/s; y along the load line).

    design, load/load_newton, speed/lam, film, axial_cells: as the analyses take them
    (film="finite": the tilt inputs and the moments have a width to act on).
    initial_state: "rest" (the shaft at rest at the design's x0, y0: the paper's start) or
    "equilibrium" (the static equilibrium at the load and speed; AnalysisError if none).

    Pickling goes through to_bytes, so a Bearing crosses to Dask workers and other processes
    and steps on there bit for bit.
    """

    def __init__(self, design: Design = None, *, load: float | None = None,
                 load_newton: float | None = None, speed: float | None = None,
                 lam: float | None = None, film: Film | None = None,
                 axial_cells: int | None = None, initial_state: str = "rest") -> None: ...
    def step(self) -> float:
        """One internal step (the design's dt, or an error-controlled step with
        step_control = 1); returns the step taken [s]. StepError if it cannot be completed."""
    def advance(self, t: float) -> int:
        """Steps to the time t [s], landing on it; returns the internal steps taken."""
    def set_load(self, load: float | None = None, *, load_newton: float | None = None,
                 load_x: float | None = None, load_y: float | None = None) -> None:
        """The load of the following steps: load (l), load_newton (N along the load line,
        the weight added) or load_x, load_y (N)."""
    def set_speed(self, speed: float | None = None, *, lam: float | None = None) -> None:
        """The speed of the following steps: speed [rad/s] or lam (Λ)."""
    def set_tilt(self, tilt_x: float, tilt_y: float) -> None:
        """The journal's tilt of the following steps [rad], about the x and y axes through
        its centre in the mid-plane (the FMU's tilt_x, tilt_y; the finite film's: the long
        film keeps it and is unchanged). ValueError outside the library's range."""
    def to_bytes(self) -> bytes:
        """The complete state (the design included), framed and checksummed."""
    @staticmethod
    def from_bytes(data: bytes) -> Bearing:
        """A bearing restored from to_bytes (ValueError for bytes that are not one)."""
    def pressure(self, shell: int) -> npt.NDArray[np.float64]:
        """Absolute pressure [Pa] at the mesh nodes of shell (from 1); on the finite film its
        mean across the width."""
    def film(self, shell: int) -> npt.NDArray[np.float64]:
        """Film thickness [m] at the mesh nodes of shell (from 1); on the finite film at the
        mid-plane."""
    def angles(self, shell: int) -> npt.NDArray[np.float64]:
        """θ [rad] of the mesh nodes of shell (from 1)."""
    @property
    def time(self) -> float:
        """Time since the start [s]."""
    @property
    def steps(self) -> int:
        """Internal steps accepted."""
    @property
    def x(self) -> float:
        """Shaft centre across the load line [m]."""
    @property
    def y(self) -> float:
        """Shaft centre along the load line [m]."""
    @property
    def vx(self) -> float:
        """Shaft velocity across the load line [m/s]."""
    @property
    def vy(self) -> float:
        """Shaft velocity along the load line [m/s]."""
    @property
    def force(self) -> npt.NDArray[np.float64]:
        """The shells' force on the journal (film and asperities), [Fx, Fy] N."""
    @property
    def contact_force(self) -> npt.NDArray[np.float64]:
        """The asperities' force on the journal, [Fx, Fy] N."""
    @property
    def min_film(self) -> float:
        """The thinnest film [m]."""
    @property
    def min_film_shell(self) -> int:
        """Its shell, from 1."""
    @property
    def min_film_angle(self) -> float:
        """Its θ [rad]."""
    @property
    def min_film_z(self) -> float:
        """Its position across the width from the mid-plane [m] (0 on the long film and on
        a straight journal)."""
    @property
    def film_alarm(self) -> bool:
        """The thinnest film is below the design's min_film_limit."""
    @property
    def friction_torque(self) -> float:
        """The asperities' friction torque on the journal [N·m]."""
    @property
    def is_steady(self) -> bool:
        """Both shaft velocities below steady_velocity, after a step."""
    @property
    def contact_changes(self) -> int:
        """Contact-mode changes over the accepted steps."""
    @property
    def tilt(self) -> npt.NDArray[np.float64]:
        """The journal's tilt of the following steps, [tilt_x, tilt_y] rad."""
    @property
    def moment(self) -> npt.NDArray[np.float64]:
        """The film's moments on the journal about the x and y axes through its centre in the
        mid-plane, [M_x, M_y] N·m (0 on the long film)."""
    @property
    def film_model(self) -> Film:
        """The film on the shells: "long" or "finite"."""
    @property
    def axial_cells(self) -> int:
        """The finite film's cells across the axial length."""
    @property
    def shells(self) -> int:
        """The number of shells N."""
    @property
    def load(self) -> npt.NDArray[np.float64]:
        """The load of the following steps in the paper's units, [l_x, l_y]."""
    @property
    def load_newton(self) -> npt.NDArray[np.float64]:
        """The load of the following steps [N], the weight not included."""
    @property
    def speed(self) -> float:
        """The speed of the following steps [rad/s]."""
    @property
    def lam(self) -> float:
        """The bearing number Λ of the following steps."""
    @property
    def shell_force(self) -> npt.NDArray[np.float64]:
        """Each shell's force on the journal, shape (N, 2) [N]."""
    @property
    def shell_min_film(self) -> npt.NDArray[np.float64]:
        """Each shell's thinnest film [m]."""
    @property
    def spring_gap(self) -> npt.NDArray[np.float64]:
        """Each spring's gap to its shell [m] (0 in contact)."""
    @property
    def shell_gap(self) -> npt.NDArray[np.float64]:
        """Each shell's gap to the shell before it at the overlap [m] (0 in contact)."""
    @property
    def spring_contact(self) -> npt.NDArray[np.bool_]:
        """Whether each spring touches its shell."""
    @property
    def shell_contact(self) -> npt.NDArray[np.bool_]:
        """Whether each shell touches the shell before it."""
    @property
    def dimensionless(self) -> dict[str, float]:
        """The state in the paper's units: t, x, y, u, v, min_film."""
    def __reduce__(self) -> tuple[Any, tuple[bytes]]: ...
    def __copy__(self) -> Bearing: ...
    def __deepcopy__(self, memo: Any) -> Bearing: ...

def _last_compute_seconds() -> tuple[float, float]: ...
def _panic(message: str) -> None: ...

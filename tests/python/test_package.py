"""The package's analyses against the command line: for the same inputs, every function's
answer has the keys of `shell-bearing ... --json` and the same values, to the bit (the JSON's
numbers round-trip), for the paper's infinitely long film and the finite film (`film=`,
`axial_cells=` as `--film`, `--axial-cells`; the tilt coefficients as `coefficients --tilt`);
a design given as a dict is the design file; bad inputs raise the documented exceptions with
the library's messages, in the Python arguments' names.

Needs target/release/shell-bearing (cargo build --release).
"""

import json
import math
import subprocess
import tomllib
from pathlib import Path

import numpy as np
import pytest

import shell_bearing as sb

ROOT = Path(__file__).resolve().parents[2]
CLI = ROOT / "target" / "release" / "shell-bearing"
REFERENCE = ROOT / "examples" / "designs" / "reference.toml"


def cli(*args, tmp_path=None):
    if not CLI.exists():
        pytest.fail(f"{CLI} is missing: build it with `cargo build --release`")
    out = subprocess.run([str(CLI), *map(str, args), "--json"], capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    return json.loads(out.stdout)


def same(py, js, where="answer"):
    """The package's value `py` is the JSON's `js`: dicts with the same keys, arrays for
    lists of numbers, every number equal (JSON's null for a NaN)."""
    if isinstance(js, dict):
        assert isinstance(py, dict), where
        assert set(py) == set(js), (where, set(py) ^ set(js))
        for k in js:
            same(py[k], js[k], f"{where}.{k}")
    elif isinstance(py, np.ndarray):
        expected = np.array(js, dtype=float)
        assert py.shape == expected.shape, where
        assert np.array_equal(py, expected), where
    elif isinstance(js, list):
        assert isinstance(py, list) and len(py) == len(js), where
        for i, (a, b) in enumerate(zip(py, js)):
            same(a, b, f"{where}[{i}]")
    elif js is None and isinstance(py, float):
        assert math.isnan(py), where
    elif isinstance(js, float):
        assert isinstance(py, float) and py == js, (where, py, js)
    else:
        assert type(py) is type(js) and py == js, (where, py, js)


# The finite film with few axial cells, to keep the tests fast.
FINITE = ["--film", "finite", "--axial-cells", 6]
FINITE_KW = dict(film="finite", axial_cells=6)

CASES = [
    ("equilibrium", [], {}),
    ("equilibrium", ["--load-newton", 91.19, "--speed", 9000], dict(load_newton=91.19, speed=9000.0)),
    ("equilibrium", ["--design", REFERENCE, "--load-newton", 60], dict(design=str(REFERENCE), load_newton=60.0)),
    ("stability", ["--load", 65], dict(load=65.0)),
    ("stability", ["--lambda", 15, "--load", 100], dict(lam=15.0, load=100.0)),
    ("coefficients", ["--frequencies", "50,150,500"], dict(frequencies_hz=[50.0, 150.0, 500.0])),
    ("coefficients", ["--speeds", "4750,9500,14250", "--load-newton", 80],
     dict(speeds=[4750.0, 9500.0, 14250.0], load_newton=80.0)),
    ("equilibrium", ["--film", "long"], dict(film="long")),
    ("equilibrium", FINITE, FINITE_KW),
    ("equilibrium", ["--design", REFERENCE, "--load-newton", 60, *FINITE],
     dict(design=str(REFERENCE), load_newton=60.0, **FINITE_KW)),
    ("stability", ["--load", 65, *FINITE], dict(load=65.0, **FINITE_KW)),
    ("coefficients", ["--frequencies", "0,50,500", "--tilt", *FINITE],
     dict(frequencies_hz=[0.0, 50.0, 500.0], tilt=True, **FINITE_KW)),
    ("coefficients", ["--speeds", "4750,9500", "--load-newton", 80, *FINITE],
     dict(speeds=[4750.0, 9500.0], load_newton=80.0, **FINITE_KW)),
]


@pytest.mark.parametrize("name, args, kw", CASES, ids=[f"{c[0]}{i}" for i, c in enumerate(CASES)])
def test_the_answers_are_the_commands(name, args, kw):
    same(getattr(sb, name)(**kw), cli(name, *args))


def test_the_threshold_is_the_commands():
    same(sb.threshold("load", 40, 120), cli("threshold", "--vary", "load", "--from", 40, "--to", 120))
    same(sb.threshold("load", 20, 120, newtons=True, design=str(REFERENCE)),
         cli("threshold", "--design", REFERENCE, "--vary", "load", "--from", 20, "--to", 120,
             "--newtons"))
    same(sb.threshold("speed", 6000, 14000, load=80),
         cli("threshold", "--vary", "speed", "--from", 6000, "--to", 14000, "--load", 80))
    # The finite film turns unstable below l = 39.6 (side leakage).
    same(sb.threshold("load", 5, 40, **FINITE_KW),
         cli("threshold", "--vary", "load", "--from", 5, "--to", 40, *FINITE))


def test_liftoff_is_the_commands():
    kw = dict(load_newton=91.19, points=11, coast_down=0.02)
    same(sb.liftoff(**kw), cli("liftoff", "--load-newton", 91.19, "--points", 11,
                               "--coast-down", 0.02))
    kw = dict(load_newton=91.19, points=11, coast_down=0.002, film="finite", axial_cells=4)
    same(sb.liftoff(**kw), cli("liftoff", "--load-newton", 91.19, "--points", 11,
                               "--coast-down", 0.002, "--film", "finite", "--axial-cells", 4))


def test_the_stability_map_is_the_commands_map_json(tmp_path):
    py = sb.stability_map([60.0, 90.0, 120.0], [7000.0, 12000.0])
    js = cli("map", "--loads", "60:120:3", "--speeds", "7000:12000:2", "--out", tmp_path)
    assert isinstance(py.pop("seconds"), float)  # the time it took: not the same twice
    js.pop("seconds")
    same(py, js)
    saved = json.loads((tmp_path / "map.json").read_text())
    saved.pop("seconds")
    same(py, saved)
    py = sb.stability_map([20.0, 40.0, 60.0], [7000.0, 12000.0], film="finite", axial_cells=4)
    js = cli("map", "--loads", "20:60:3", "--speeds", "7000:12000:2", "--film", "finite",
             "--axial-cells", 4, "--out", tmp_path / "finite")
    py.pop("seconds")
    js.pop("seconds")
    same(py, js)
    assert py["film_model"] == "finite" and py["axial_cells"] == 4


def test_a_design_dict_is_the_design_file():
    design = tomllib.loads(REFERENCE.read_text())
    same(sb.stability(design=design), cli("stability", "--design", REFERENCE))
    design["spring_stiffness"] = 1.4e7
    file = ROOT / "target" / "python-design.toml"
    file.write_text("".join(f"{k} = {v!r}\n" for k, v in design.items()))
    same(sb.equilibrium(design=design), cli("equilibrium", "--design", file))
    # Keys only the library knows go through as they are: the finite-length film.
    finite = {"film_model": 1, "axial_cells": 4}
    file.write_text("film_model = 1\naxial_cells = 4\n")
    answer = sb.equilibrium(design=finite, load_newton=60.0)
    same(answer, cli("equilibrium", "--design", file, "--load-newton", 60))
    assert answer["y"] != sb.equilibrium(design={}, load_newton=60.0)["y"]
    assert (answer["film_model"], answer["axial_cells"]) == ("finite", 4)
    # film= and axial_cells= override the design's, as --film and --axial-cells do.
    long = sb.equilibrium(design=finite, load_newton=60.0, film="long")
    same(long, cli("equilibrium", "--design", file, "--load-newton", 60, "--film", "long"))
    assert long["film_model"] == "long"
    assert long["y"] == sb.equilibrium(design={}, load_newton=60.0)["y"]
    six = sb.equilibrium(design=finite, load_newton=60.0, axial_cells=6)
    same(six, cli("equilibrium", "--design", file, "--load-newton", 60, "--axial-cells", 6))
    assert (six["film_model"], six["axial_cells"]) == ("finite", 6)


def test_numbers_are_floats_and_lists_of_numbers_arrays():
    st = sb.stability(load=65)
    assert type(st["growth_rate"]) is float and type(st["stable"]) is bool
    assert st["eigenvalues"].shape == (10, 2) and st["eigenvalues"].dtype == np.float64
    eq = sb.equilibrium()
    assert type(eq["min_film_shell"]) is int
    assert isinstance(eq["shell_load_fraction"], np.ndarray)
    assert isinstance(eq["contacts"], list) and isinstance(eq["contacts"][0], dict)
    k = sb.coefficients([50.0, 150.0])
    assert k["kxx"].shape == (2,) and k["dimensionless"]["stiffness"].shape == (2, 2, 2)
    assert "tilt" not in k and k["film_model"] == "long" and type(k["axial_cells"]) is int
    # The tilt table: one 4 × 4 array a frequency, named rows and columns.
    t = sb.coefficients([50.0, 150.0], tilt=True, film="finite", axial_cells=4)["tilt"]
    assert t["rows"] == ["force_x", "force_y", "moment_x", "moment_y"]
    assert t["columns"] == ["x", "y", "tilt_x", "tilt_y"]
    for name in ("stiffness", "damping"):
        assert isinstance(t[name], np.ndarray) and t[name].dtype == np.float64
        assert t[name].shape == (2, 4, 4)


def test_bad_inputs_raise_value_errors_naming_the_argument_and_its_range():
    with pytest.raises(ValueError, match=r"^`load_newton` = 1e12 N is not allowed: expected a number in \[-7.599375e5, 7.599375e5\] N"):
        sb.equilibrium(load_newton=1e12)
    with pytest.raises(ValueError, match="`load` and `load_newton` cannot both be given"):
        sb.equilibrium(load=100.0, load_newton=50.0)
    with pytest.raises(ValueError, match="`lam` and `speed` cannot both be given"):
        sb.stability(lam=19.0, speed=9500.0)
    with pytest.raises(ValueError, match=r"^`lam` = 2000 is not allowed: expected a bearing number in \[0, 1000\]"):
        sb.equilibrium(lam=2000.0)
    with pytest.raises(ValueError, match="^`speed` = 0 rad/s is not allowed here"):
        sb.stability(speed=0.0)
    with pytest.raises(ValueError, match="^`lo` = 40 cannot be used with a design file"):
        sb.threshold("load", 40, 120, design=str(REFERENCE))
    with pytest.raises(ValueError, match="`vary`"):
        sb.threshold("mass", 1, 2)
    with pytest.raises(ValueError, match="^`frequencies_hz` and `speeds` cannot both be given"):
        sb.coefficients([50.0], speeds=[9500.0])
    with pytest.raises(ValueError, match="`no_such_key` is not a parameter of a design file"):
        sb.equilibrium(design={"no_such_key": 1.0})
    with pytest.raises(ValueError, match=r"`spring_stiffness` = 0 is not allowed: expected a number in \[1, 1e12\]"):
        sb.stability(design={"spring_stiffness": 0.0})
    with pytest.raises(OSError, match="cannot read"):
        sb.equilibrium(design=str(ROOT / "no-such-design.toml"))
    with pytest.raises(TypeError):
        sb.equilibrium(load="heavy")
    with pytest.raises(TypeError, match="design must be"):
        sb.equilibrium(design=42)


def test_bad_film_inputs_raise_value_errors_naming_the_argument():
    allowed = r"expected \"long\" \(the paper's infinitely long film\) or \"finite\""
    for f in (sb.equilibrium, sb.stability, sb.coefficients, sb.liftoff, sb.Bearing):
        with pytest.raises(ValueError, match=rf'^`film` = "wide" is not allowed: {allowed}'):
            f(film="wide")
    with pytest.raises(ValueError, match='^`film` = "Finite" is not allowed'):
        sb.threshold("load", 5, 40, film="Finite")
    with pytest.raises(ValueError, match='^`film` = "" is not allowed'):
        sb.stability_map([60.0], [9500.0], film="")
    with pytest.raises(TypeError):
        sb.equilibrium(film=1)
    with pytest.raises(ValueError, match="^`axial_cells` = 1 is not allowed: expected an integer from 2 to "):
        sb.equilibrium(film="finite", axial_cells=1)
    with pytest.raises(ValueError, match="^`axial_cells` = 8 is not used by the long film"):
        sb.equilibrium(axial_cells=8)
    with pytest.raises(ValueError, match="^`tilt` needs the finite film \\(`film` finite\\)"):
        sb.coefficients([50.0], tilt=True)
    with pytest.raises(ValueError, match="^`tilt` and `speeds` cannot both be given"):
        sb.coefficients(speeds=[9500.0], tilt=True, film="finite", axial_cells=4)


def test_the_ross_table_takes_the_film():
    from shell_bearing.ross import COEFFICIENTS, coefficient_table

    # film= and axial_cells= are the coefficients' inputs, not design keys: they go with a
    # design file too.
    table = coefficient_table([4750.0, 9500.0], design=str(REFERENCE), load_newton=60.0,
                              film="finite", axial_cells=4)
    answer = sb.coefficients(speeds=[4750.0, 9500.0], design=str(REFERENCE),
                             load_newton=60.0, film="finite", axial_cells=4)
    for name in COEFFICIENTS:
        assert np.array_equal(table[name], answer[name]), name
    assert not np.array_equal(table["kxx"], coefficient_table([4750.0, 9500.0],
                              design=str(REFERENCE), load_newton=60.0)["kxx"])


def test_no_answer_raises_analysis_error():
    with pytest.raises(sb.AnalysisError, match="^no equilibrium found under 50000 N") as e:
        sb.equilibrium(load_newton=5e4)  # beyond what the film carries
    assert isinstance(e.value, sb.ShellBearingError) and isinstance(e.value, RuntimeError)
    # A bracket without a change of stability is a bad input, in the arguments' names.
    with pytest.raises(ValueError, match="^`lo` = 100 and `hi` = 120 do not bracket a change"):
        sb.threshold("load", 100, 120)  # stable at both ends


def test_a_rust_panic_is_an_exception_not_a_crash():
    with pytest.raises(sb.InternalError, match="internal error in ShellBearing .*: on purpose"):
        sb._native._panic("on purpose")
    assert sb.equilibrium()["x"] == sb.equilibrium()["x"]  # and the interpreter carries on


def test_the_type_stubs_have_the_functions_arguments():
    """_native.pyi names every argument of every function and Bearing method, positional or
    keyword-only as the compiled module takes them (an editor completes what the stubs say)."""
    import ast
    import inspect

    stubs = ast.parse((ROOT / "python" / "shell_bearing" / "_native.pyi").read_text())

    def stub_arguments(f):
        a = f.args
        names = [(x.arg, "positional") for x in a.posonlyargs + a.args if x.arg != "self"]
        return names + [(x.arg, "keyword") for x in a.kwonlyargs]

    def runtime_arguments(obj):
        kinds = {inspect.Parameter.KEYWORD_ONLY: "keyword"}
        return [(p.name, kinds.get(p.kind, "positional"))
                for p in inspect.signature(obj).parameters.values() if p.name != "self"]

    checked = []
    for node in stubs.body:
        if isinstance(node, ast.FunctionDef):
            assert stub_arguments(node) == runtime_arguments(getattr(sb._native, node.name)), node.name
            checked.append(node.name)
        if isinstance(node, ast.ClassDef) and node.name == "Bearing":
            for f in node.body:
                prop = any(getattr(d, "id", None) == "property" for d in
                           getattr(f, "decorator_list", []))
                if (isinstance(f, ast.FunctionDef) and not prop
                        and (f.name == "__init__" or not f.name.startswith("__"))):
                    target = sb.Bearing if f.name == "__init__" else getattr(sb.Bearing, f.name)
                    assert stub_arguments(f) == runtime_arguments(target), f.name
                    checked.append(f"Bearing.{f.name}")
    assert {"coefficients", "Bearing.__init__", "Bearing.set_tilt"} <= set(checked), checked

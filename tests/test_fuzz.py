"""Property-based fuzzing of the commands as a hostile user would drive them (issue 16).

Mutated scene files (`s3o scene check`), mutated plan files (`s3o-exec`, and the `s3o-plan/1`
reader), and random numeric options (`s3o scene generate`, `s3o-exec`, `s3o solve`, and the
parsers of `s3o-ground`, `s3o compile`, `s3o run`, `s3o eval`), all run in-process through
the real `main(argv)` functions. Every case must end with exit 0, 2, 3 or 4 (never 1, never
an exception), exactly one line on stderr when it fails, nothing written but `--out`, and no
temporary file or folder left. The default run draws a few hundred cases; `-m slow` runs
more than 1,000 (`make test-slow`). Draws are derandomised so a failure reproduces.
"""

from __future__ import annotations

import copy
import io
import json
import math
import os
from collections.abc import Callable, Sequence
from contextlib import redirect_stderr, redirect_stdout
from pathlib import Path
from typing import Any

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from s3o_compile.errors import InputError
from s3o_compile.io.output import TMP_PREFIX
from tests.test_scene_format_v2 import L_ROOM, MAP_WORLD  # walls, round tables, object shapes, a static map

ROOT = Path(__file__).resolve().parents[1]
SCENE = ROOT / "examples" / "scenes" / "two-cups.json"
ALLOWED = {0, 2, 3, 4}
RAW = "__raw_json_token__"

# The number of drawn cases per property: default run / `-m slow`.
QUICK = {
    "scene": 200,
    "plan_reader": 150,
    "plan_exec": 40,
    "options_run": 40,
    "options_parse": 120,
    "record_path": 30,
    "robot": 12,
    "world": 40,
    "rosmap": 30,
}
SLOW = {
    "scene": 1200,
    "plan_reader": 800,
    "plan_exec": 200,
    "options_run": 200,
    "options_parse": 600,
    "record_path": 150,
    "robot": 120,
    "world": 300,
    "rosmap": 300,
}


def fuzz_settings(name: str, slow: bool) -> settings:
    return settings(
        max_examples=(SLOW if slow else QUICK)[name],
        deadline=None,
        derandomize=True,
        database=None,
        suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large, HealthCheck.function_scoped_fixture],
    )


# -- running a command and checking what it did ---------------------------------------------------
def snapshot(folder: Path) -> set[str]:
    return {str(p.relative_to(folder)) for p in folder.rglob("*")}


def run_main(main: Callable[[list[str]], int], argv: Sequence[str]) -> tuple[int, str, str]:
    out, err = io.StringIO(), io.StringIO()
    with redirect_stdout(out), redirect_stderr(err):
        try:
            code = main(list(argv))
        except SystemExit as exc:  # the umbrella's own parser exits on usage errors
            code = exc.code if isinstance(exc.code, int) else 2
    return int(code), out.getvalue(), err.getvalue()


def check_outcome(code: int, err: str, work: Path, before: set[str], allowed_new: set[str]) -> None:
    assert code in ALLOWED, f"exit {code}: {err!r}"
    if code != 0:
        assert err.count("\n") == 1 and err.strip(), f"expected one line on stderr, got {err!r}"
    after = snapshot(work)
    new = after - before
    assert not {p for p in new if not any(p == a or p.startswith(a + os.sep) for a in allowed_new)}, (
        f"wrote outside --out: {sorted(new)}"
    )
    assert not [p for p in after if TMP_PREFIX in p], f"temporary left: {sorted(after)}"


def s3o(argv: list[str]) -> int:
    from s3o_exec.cli import main

    return main(argv)


@pytest.fixture(scope="module")
def work(tmp_path_factory) -> Path:
    return tmp_path_factory.mktemp("fuzz")


# -- JSON mutations --------------------------------------------------------------------------------
SPECIAL_RAW = [
    "1e400",
    "-1e400",
    "NaN",
    "Infinity",
    "-Infinity",
    "1" + "0" * 400,
    "9" * 5000,
    "[" * 1000 + "]" * 1000,
    '{"a": 1, "a": 2}',
    "1e308",
    "1e-308",
    "5e-324",
    "-0",
    "1e155",
    '"\\ud800"',
    '"\\u0000"',
    "true",
    "null",
    '""',
    "[]",
    "{}",
]
SCALARS = st.one_of(
    st.none(),
    st.booleans(),
    st.integers(min_value=-(2**70), max_value=2**70),
    st.sampled_from([0, -1, 1, 2**31, 2**32, 2**53 + 1, 2**63, 10**309]),
    st.floats(allow_nan=False, allow_infinity=False),
    st.sampled_from([1e308, -1e308, 1e-308, 5e-324, 1e155, -1e155, -0.0, math.pi, 1000.0, 1e5, 1e6]),
    st.text(max_size=12),
    st.sampled_from([".", "..", "a/b", "../x", "t1", "cup-1", "start", "l1", "x" * 65, "s3o-scene/1"]),
)
VALUES = st.recursive(
    SCALARS,
    lambda children: st.lists(children, max_size=4) | st.dictionaries(st.text(max_size=6), children, max_size=3),
    max_leaves=8,
)


def json_paths(doc: Any, prefix: tuple = ()) -> list[tuple]:
    paths = [prefix]
    if isinstance(doc, dict):
        for k, v in doc.items():
            paths += json_paths(v, (*prefix, k))
    elif isinstance(doc, list):
        for i, v in enumerate(doc):
            paths += json_paths(v, (*prefix, i))
    return paths


def _parent(doc: Any, path: tuple) -> tuple[Any, Any]:
    target = doc
    for key in path[:-1]:
        target = target[key]
    return target, path[-1]


@st.composite
def mutated_text(draw: st.DrawFn, base: dict[str, Any]) -> str:
    """A JSON text made from `base` by one to three structural or textual mutations."""
    doc = copy.deepcopy(base)
    raw_tokens: list[str] = []
    for _ in range(draw(st.integers(1, 3))):
        paths = [p for p in json_paths(doc) if p]
        path = draw(st.sampled_from(paths))
        parent, key = _parent(doc, path)
        kind = draw(st.sampled_from(["replace", "replace", "raw", "delete", "unknown_key", "duplicate", "wrap"]))
        if kind == "replace":
            parent[key] = draw(VALUES)
        elif kind == "raw":
            raw_tokens.append(draw(st.sampled_from(SPECIAL_RAW)))
            parent[key] = RAW
        elif kind == "delete":
            del parent[key]
        elif kind == "unknown_key" and isinstance(parent, dict):
            parent[draw(st.text(min_size=1, max_size=6))] = draw(SCALARS)
        elif kind == "duplicate" and isinstance(parent, list):
            parent.append(copy.deepcopy(parent[key]))
        elif kind == "wrap":
            parent[key] = [parent[key]]
    text = json.dumps(doc)
    for token in raw_tokens:
        text = text.replace(json.dumps(RAW), token, 1)
    textual = draw(st.sampled_from(["none", "none", "none", "truncate", "insert", "delete_char"]))
    if textual != "none" and text:
        at = draw(st.integers(0, len(text) - 1))
        if textual == "truncate":
            text = text[:at]
        elif textual == "insert":
            text = text[:at] + draw(st.sampled_from(list('{}[],:"\\\x00\xff0e-.'))) + text[at:]
        else:
            text = text[:at] + text[at + 1 :]
    return text


BASE_SCENE = json.loads(SCENE.read_text())


def _scene_check(work: Path, text: str) -> None:
    path = work / "scene.json"
    path.write_text(text, encoding="utf-8", errors="surrogatepass")
    before = snapshot(work)
    code, out, err = run_main(s3o, ["scene", "check", str(path)])
    check_outcome(code, err, work, before, set())
    assert code in (0, 2)
    if code == 0:
        assert out.count("\n") == 1 and "valid s3o-scene/1" in out


@fuzz_settings("scene", slow=False)
@given(text=mutated_text(BASE_SCENE))
def test_fuzz_scene_check(work: Path, text: str):
    _scene_check(work, text)


@pytest.mark.slow
@fuzz_settings("scene", slow=True)
@given(text=mutated_text(BASE_SCENE))
def test_fuzz_scene_check_slow(work: Path, text: str):
    _scene_check(work, text)


BASE_TIDY_SCENE = json.loads((ROOT / "examples" / "scenes" / "tidy-home.json").read_text())  # goal.place, drop_off keys


@fuzz_settings("scene", slow=False)
@given(text=mutated_text(BASE_TIDY_SCENE))
def test_fuzz_tidy_scene_check(work: Path, text: str):
    _scene_check(work, text)


@fuzz_settings("scene", slow=False)
@given(text=mutated_text(L_ROOM))
def test_fuzz_walls_round_tables_scene_check(work: Path, text: str):
    _scene_check(work, text)


@fuzz_settings("scene", slow=False)
@given(text=mutated_text(MAP_WORLD))
def test_fuzz_map_world_scene_check(work: Path, text: str):
    _scene_check(work, text)


# -- plan files --------------------------------------------------------------------------------------
# -- robot files and imported worlds: exit 0 or 2 with one line, nothing but --out written ---------
BASE_ROBOT = json.loads((ROOT / "s3o_compile" / "robot" / "robots" / "tiago.json").read_text())


def _robot_check(work: Path, text: str) -> None:
    from s3o_compile.robot import clear_cache

    clear_cache()  # descriptions are cached per path: every case writes the same file
    path = work / "robot.json"
    path.write_text(text, encoding="utf-8", errors="surrogatepass")
    before = snapshot(work)
    code, out, err = run_main(s3o, ["robot", "check", str(path)])
    check_outcome(code, err, work, before, set())
    assert code in (0, 2)


@fuzz_settings("robot", slow=False)
@given(text=mutated_text(BASE_ROBOT))
def test_fuzz_robot_check(work: Path, text: str):
    _robot_check(work, text)


@pytest.mark.slow
@fuzz_settings("robot", slow=True)
@given(text=mutated_text(BASE_ROBOT))
def test_fuzz_robot_check_slow(work: Path, text: str):
    _robot_check(work, text)


WORLD_SDF = (ROOT / "examples" / "worlds" / "cafe.world").read_text()
WORLD_MAPPING = ROOT / "examples" / "worlds" / "cafe.mapping.json"


@st.composite
def mutated_sdf(draw: st.DrawFn) -> str:
    """The cafe world with one to three characters inserted, deleted, or the text truncated."""
    text = WORLD_SDF
    for _ in range(draw(st.integers(1, 3))):
        at = draw(st.integers(0, max(len(text) - 1, 0)))
        kind = draw(st.sampled_from(["insert", "delete", "truncate", "number"]))
        if kind == "insert":
            text = text[:at] + draw(st.sampled_from(list("<>/\"'&=0-.e \x00"))) + text[at:]
        elif kind == "delete":
            text = text[:at] + text[at + 1 :]
        elif kind == "truncate":
            text = text[:at]
        else:
            text = text[:at] + draw(st.sampled_from(["1e400", "nan", "-0", "1e-300", "inf", "99999"])) + text[at:]
    return text


def _scene_import(work: Path, name: str, text: str, mapping: Path) -> None:
    """`s3o scene import` of `text` saved as `name`: exit 0 or 2, one line, only --out written."""
    path = work / name
    path.write_text(text, encoding="utf-8", errors="surrogatepass")
    out = work / f"imported-{path.suffix[1:]}.json"
    out.unlink(missing_ok=True)
    before = snapshot(work)
    code, _, err = run_main(s3o, ["scene", "import", str(path), "--mapping", str(mapping), "--out", str(out)])
    check_outcome(code, err, work, before, {out.name})
    assert code in (0, 2)
    assert out.exists() == (code == 0)


def _world_import(work: Path, text: str) -> None:
    _scene_import(work, "world.sdf", text, WORLD_MAPPING)


@fuzz_settings("world", slow=False)
@given(text=mutated_sdf())
def test_fuzz_world_import(work: Path, text: str):
    _world_import(work, text)


@pytest.mark.slow
@fuzz_settings("world", slow=True)
@given(text=mutated_sdf())
def test_fuzz_world_import_slow(work: Path, text: str):
    _world_import(work, text)


MAP_YAML = (ROOT / "examples" / "worlds" / "cafe.yaml").read_text()
MAP_IMAGE = ROOT / "examples" / "worlds" / "cafe-map.png"
MAP_MAPPING = ROOT / "examples" / "worlds" / "cafe-map-only.mapping.json"
YAML_VALUES = ["1e400", "nan", "-1", "0", "1e-300", "inf", "[]", "{}", "[1, 2]", "''", "~", "trinary", "raw", "x" * 3]


@st.composite
def mutated_map_yaml(draw: st.DrawFn) -> str:
    """The cafe's map_server YAML with a key's value replaced, a key dropped, or characters edited."""
    lines = MAP_YAML.replace("image: cafe-map.png", f"image: {MAP_IMAGE}").splitlines()
    for _ in range(draw(st.integers(1, 3))):
        at = draw(st.integers(0, len(lines) - 1))
        kind = draw(st.sampled_from(["value", "drop", "insert", "truncate"]))
        key = lines[at].split(":", 1)[0]
        if kind == "value":
            lines[at] = f"{key}: {draw(st.sampled_from(YAML_VALUES))}"
        elif kind == "drop":
            lines[at] = ""
        elif kind == "insert":
            col = draw(st.integers(0, len(lines[at])))
            lines[at] = lines[at][:col] + draw(st.sampled_from(list(":[]{}-'\"#&*! \t"))) + lines[at][col:]
        else:
            lines[at] = lines[at][: draw(st.integers(0, len(lines[at])))]
    return "\n".join(lines) + "\n"


def _map_import(work: Path, text: str) -> None:
    _scene_import(work, "map.yaml", text, MAP_MAPPING)


@fuzz_settings("rosmap", slow=False)
@given(text=mutated_map_yaml())
def test_fuzz_rosmap_import(work: Path, text: str):
    _map_import(work, text)


@pytest.mark.slow
@fuzz_settings("rosmap", slow=True)
@given(text=mutated_map_yaml())
def test_fuzz_rosmap_import_slow(work: Path, text: str):
    _map_import(work, text)


BASE_PLAN = {
    "format": "s3o-plan/1",
    "scene": "two-cups",
    "scene_sha256": "0" * 64,
    "method": "s3o-grop*",
    "backend": "clingo",
    "state_space": "s3o",
    "partition_rank": 1,
    "symbolic_plan": {"steps": ["goto(start, l1)", "pickup(cup-1, l1)", "pickup(cup-2, l1)"], "cost": 344},
    "steps": [
        {"action": "goto", "pose": [2.8, 1.6, 1.57], "location": "l1"},
        {"action": "pickup", "object": "cup-1"},
        {"action": "pickup", "object": "cup-2"},
        {"action": "goto", "pose": [3.9, 3.3, -1.2], "location": "l2"},
        {"action": "pickup", "object": "cup-3"},
    ],
    "utility": 120.5,
    "expected_collected": 2.4,
    "estimated_execution_time_s": 40.0,
    "navigation_length_m": 6.0,
    "statistics": {"iterations": 1, "seed": 0},
}


def _plan_reader(text: str) -> None:
    from s3o_compile.io.jsonread import parse_json_text
    from s3o_ground.plan import GroundedPlan

    try:
        plan = GroundedPlan.from_json(parse_json_text(text, "plan.json"))
    except InputError as exc:
        assert str(exc) and "\n" not in str(exc)
        return
    doc = plan.to_json()  # what was accepted can be written again, finite and in range
    json.dumps(doc, allow_nan=False)
    for step in plan.steps:
        if step.action == "goto":
            assert step.pose is not None and -math.pi < step.pose[2] <= math.pi


@fuzz_settings("plan_reader", slow=False)
@given(text=mutated_text(BASE_PLAN))
def test_fuzz_plan_reader(text: str):
    _plan_reader(text)


@pytest.mark.slow
@fuzz_settings("plan_reader", slow=True)
@given(text=mutated_text(BASE_PLAN))
def test_fuzz_plan_reader_slow(text: str):
    _plan_reader(text)


def _plan_exec(work: Path, text: str) -> None:
    from s3o_exec.cli_exec import main

    plan = work / "plan.json"
    plan.write_text(text, encoding="utf-8", errors="surrogatepass")
    out = work / "result.json"
    out.unlink(missing_ok=True)
    before = snapshot(work)
    code, _, err = run_main(main, [str(plan), "--scene", str(SCENE), "--out", str(out)])
    check_outcome(code, err, work, before, {"result.json"})
    assert code in (0, 2)
    if code == 0:
        result = json.loads(out.read_text())
        assert 0.0 <= result["completion"] <= 1.0 and math.isfinite(result["execution_time_s"])


@fuzz_settings("plan_exec", slow=False)
@given(text=mutated_text(BASE_PLAN))
def test_fuzz_plan_exec(work: Path, text: str):
    _plan_exec(work, text)


@pytest.mark.slow
@fuzz_settings("plan_exec", slow=True)
@given(text=mutated_text(BASE_PLAN))
def test_fuzz_plan_exec_slow(work: Path, text: str):
    _plan_exec(work, text)


# -- numeric options ------------------------------------------------------------------------------------
NUMBER_TEXT = st.one_of(
    st.sampled_from(
        [
            "inf",
            "-inf",
            "nan",
            "1e308",
            "1e400",
            "-1",
            "0",
            "-0",
            "1e-308",
            "5e-324",
            "0x10",
            "1_000",
            " 5",
            "",
            "abc",
            "5.0",
            "4294967296",
            "4294967295",
            "2",
            "0.5",
            "86400",
            "86401",
            "1e10",
            "3",
        ]
    ),
    st.integers(-10, 2**33).map(str),
    st.floats(allow_nan=True, allow_infinity=True).map(repr),
)


@pytest.fixture(scope="module")
def compiled(tmp_path_factory) -> Path:
    from s3o_compile.compiler import compile_scene

    return compile_scene(SCENE, tmp_path_factory.mktemp("domains"), feasibility="geometric") / "k1"


def _options_run(work: Path, compiled: Path, which: str, a: str, b: str) -> None:
    from s3o_exec.cli_exec import main as exec_main

    out = work / "out.x"
    if out.exists():
        out.unlink()
    if which == "generate":
        main, argv = (
            s3o,
            [
                "scene",
                "generate",
                "--seed",
                a,
                "--objects",
                b if b in ("0", "-1", "2", "3", "abc", "") else "4",
                "--out",
                str(out),
            ],
        )
    elif which == "exec":
        plan = work / "plan.json"
        plan.write_text(json.dumps(BASE_PLAN))
        main, argv = (
            exec_main,
            [
                str(plan),
                "--scene",
                str(SCENE),
                "--seed",
                a,
                "--manipulation-time",
                b,
                "--sensing-range",
                b,
                "--out",
                str(out),
            ],
        )
    else:
        main, argv = (
            s3o,
            [
                "solve",
                str(compiled),
                "--timeout",
                a,
                "--n",
                b if b in ("0", "-1", "2", "abc") else "1",
                "--out",
                str(out),
            ],
        )
    before = snapshot(work)
    code, _, err = run_main(main, argv)
    check_outcome(code, err, work, before, {"out.x", "out.x.1", "out.x.2"})


@fuzz_settings("options_run", slow=False)
@given(which=st.sampled_from(["generate", "exec", "solve"]), a=NUMBER_TEXT, b=NUMBER_TEXT)
def test_fuzz_numeric_options_run(work: Path, compiled: Path, which: str, a: str, b: str):
    _options_run(work, compiled, which, a, b)


@pytest.mark.slow
@fuzz_settings("options_run", slow=True)
@given(which=st.sampled_from(["generate", "exec", "solve"]), a=NUMBER_TEXT, b=NUMBER_TEXT)
def test_fuzz_numeric_options_run_slow(work: Path, compiled: Path, which: str, a: str, b: str):
    _options_run(work, compiled, which, a, b)


# (subcommand prefix, option, kind): parsed only, since a valid value starts minutes of work
PARSE_ONLY = [
    (["ground", "d", "--method", "s3o-grop*", "--out", "p.json"], "--budget", "seconds"),
    (["ground", "d", "--method", "s3o-grop*", "--out", "p.json"], "--timeout", "seconds"),
    (["ground", "d", "--method", "s3o-grop*", "--out", "p.json"], "--seed", "seed"),
    (["ground", "d", "--method", "s3o-grop*", "--out", "p.json"], "--iterations", "count"),
    (["ground", "d", "--method", "s3o-grop*", "--out", "p.json"], "--workers", "count"),
    (["compile", "s.json", "--out", "d"], "--seed", "seed"),
    (["compile", "s.json", "--out", "d"], "--k", "count"),
    (["compile", "s.json", "--out", "d"], "--limit", "count"),
    (["run", "s.json", "--method", "s3o-grop*"], "--budget", "seconds"),
    (["eval"], "--seed", "seed"),
    (["eval"], "--budget", "seconds"),
    (["eval"], "--tasks", "count"),
    (["bench", "run", "suite"], "--timeout", "seconds"),
    (["exec", "plan.json", "--scene", "s.json"], "--manipulation-time", "duration"),
    (["ground", "d", "--method", "s3o-grop*", "--out", "p.json"], "--patience", "count0"),
    (["ground", "d", "--method", "s3o-grop*", "--out", "p.json"], "--plans", "count"),
    (["exec", "plan.json", "--scene", "s.json"], "--replan-budget", "seconds"),
    (["exec", "plan.json", "--scene", "s.json"], "--retries", "count0"),
    (["eval"], "--executions", "count"),
    (["eval"], "--plans", "count"),
    (["eval"], "--retries", "count0"),
    (["eval"], "--replan-budget", "seconds"),
    (["scene", "generate", "--seed", "1", "--out", "s.json"], "--place", "count0"),
    (["scene", "generate", "--seed", "1", "--out", "s.json"], "--capacity", "count"),
    (["perception", "train", "data", "--out", "w.pt"], "--calibrate", "calibration"),
]


def _options_parse(case: int, value: str) -> None:
    from s3o_compile.cli import types as T
    from s3o_exec.cli import build_parser

    prefix, option, kind = PARSE_ONLY[case]
    err = io.StringIO()
    with redirect_stderr(err), redirect_stdout(io.StringIO()):
        try:
            args = build_parser().parse_args([*prefix, option, value])
        except SystemExit as exc:
            assert exc.code == 2 and err.getvalue().count("\n") == 1, err.getvalue()
            return
    parsed = getattr(args, option.lstrip("-").replace("-", "_"))
    if kind == "seed":
        assert isinstance(parsed, int) and 0 <= parsed <= T.MAX_SEED
    elif kind == "count":
        assert isinstance(parsed, int) and 1 <= parsed <= T.MAX_COUNT
    elif kind == "count0":
        assert isinstance(parsed, int) and 0 <= parsed <= T.MAX_COUNT
    elif kind == "seconds":
        assert math.isfinite(parsed) and 0 < parsed <= T.MAX_SECONDS
    elif kind == "calibration":
        from s3o_compile.learning.calibration import METHODS

        assert parsed in METHODS
    else:
        assert math.isfinite(parsed) and 0 <= parsed <= T.MAX_SECONDS


@fuzz_settings("options_parse", slow=False)
@given(case=st.integers(0, len(PARSE_ONLY) - 1), value=NUMBER_TEXT)
def test_fuzz_numeric_options_parse(case: int, value: str):
    _options_parse(case, value)


@pytest.mark.slow
@fuzz_settings("options_parse", slow=True)
@given(case=st.integers(0, len(PARSE_ONLY) - 1), value=NUMBER_TEXT)
def test_fuzz_numeric_options_parse_slow(case: int, value: str):
    _options_parse(case, value)


# -- s3o-exec --record paths that cannot be written: exit 2, one line, nothing written -------------
RECORD_PATHS = st.tuples(
    st.sampled_from(["under-a-file", "folder", "stdout", "nul"]),
    st.text(min_size=1, max_size=20).filter(lambda s: "/" not in s and "\x00" not in s and s not in (".", "..")),
)


def _record_path(work: Path, kind: str, name: str) -> None:
    from s3o_exec.cli_exec import main as exec_main

    plan = work / "plan.json"
    plan.write_text(json.dumps(BASE_PLAN))
    (work / "rec-folder").mkdir(exist_ok=True)
    record = {
        "under-a-file": f"{plan}/{name}",
        "folder": str(work / "rec-folder"),
        "stdout": "-",
        "nul": str(work / f"{name}\x00.mcap"),
    }[kind]
    before = snapshot(work)
    code, _, err = run_main(
        exec_main, [str(plan), "--scene", str(SCENE), "--out", str(work / "out.x"), "--record", record]
    )
    assert code == 2, (kind, err)
    check_outcome(code, err, work, before, set())


@fuzz_settings("record_path", slow=False)
@given(case=RECORD_PATHS)
def test_fuzz_record_paths(work: Path, case: tuple[str, str]):
    _record_path(work, *case)


@pytest.mark.slow
@fuzz_settings("record_path", slow=True)
@given(case=RECORD_PATHS)
def test_fuzz_record_paths_slow(work: Path, case: tuple[str, str]):
    _record_path(work, *case)

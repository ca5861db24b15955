"""The umbrella `s3o` imports only the chosen subcommand's module (start-up time is measured
in benchmarks/bench_startup.py; here: what gets imported, and that help stays complete)."""

from __future__ import annotations

import argparse
import importlib
import json
import subprocess
import sys
from pathlib import Path

import pytest

from s3o_exec.cli import SUBCOMMANDS, build_parser, chosen_subcommand

ROOT = Path(__file__).resolve().parents[1]
HEAVY = ("numpy", "scipy", "shapely", "cv2", "torch", "dartpy", "cma", "clingo", "unified_planning", "s3o_ground")


def test_the_table_lists_what_each_module_registers() -> None:
    for name, (module, help_line) in SUBCOMMANDS.items():
        sub = argparse.ArgumentParser().add_subparsers()
        importlib.import_module(module).register(sub)
        registered = {a.dest: a.help for a in sub._choices_actions}
        assert registered == {name: help_line}, module


def _imports(argv: list[str]) -> tuple[int, str, set[str]]:
    code = (
        "import json, sys\nfrom s3o_exec.cli import main\n"
        f"try:\n    code = main({argv!r})\nexcept SystemExit as e:\n    code = e.code\n"
        "print(json.dumps([code, sorted(m.split('.')[0] for m in sys.modules)]), file=sys.stderr)\n"
    )
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT)
    code_, modules = json.loads(run.stderr.strip().splitlines()[-1])
    return code_, run.stdout, set(modules)


def test_top_level_help_imports_no_stage() -> None:
    code, out, modules = _imports(["--help"])
    assert code == 0 and all(name in out for name in SUBCOMMANDS)
    assert not modules & set(HEAVY)


@pytest.mark.parametrize(
    "command, option", [("solve", "--validate"), ("ground", "--budget"), ("compile", "--feasibility")]
)
def test_subcommand_help_is_complete_and_imports_only_its_stage(command: str, option: str) -> None:
    code, out, modules = _imports([command, "--help"])
    assert code == 0 and option in out and f"usage: s3o {command}" in out
    assert not modules & {"dartpy", "torch", "cma"}
    if command != "ground":
        assert "s3o_ground" not in modules
    if command == "solve":  # the parser alone: no scene model, emitter or solver behind it
        assert not modules & {"numpy", "shapely", "scipy", "clingo", "unified_planning"}


def test_chosen_subcommand_skips_the_umbrella_options() -> None:
    assert chosen_subcommand(["-v", "--verbose", "solve", "x"]) == "solve"
    assert chosen_subcommand(["--help"]) is None and chosen_subcommand(["nope", "solve"]) is None
    assert chosen_subcommand(["--", "solve"]) is None
    mounted = build_parser("solve")._subparsers._group_actions[0].choices
    assert set(mounted) == set(SUBCOMMANDS)
    assert mounted["solve"]._actions[0].option_strings == ["-h", "--help"] and not mounted["ground"]._actions


SOLVE_HEAVY = HEAVY + ("up_fast_downward", "dataclasses", "inspect", "multiprocessing", "tempfile", "logging")


@pytest.mark.parametrize("backend", ["fd:seq-opt-lmcut", "clingo"])
def test_solve_imports_only_the_solver_it_runs(backend: str, tmp_path: Path) -> None:
    folder = ROOT / "domains" / "restaurant-0001" / "k1"
    code, out, modules = _imports(["solve", str(folder), "--backend", backend, "--out", str(tmp_path / "plan")])
    assert code == 0 and "solved-optimal" in out and (tmp_path / "plan").is_file()
    unwanted = set(SOLVE_HEAVY) - ({"clingo"} if backend == "clingo" else {"tempfile"})
    assert not modules & unwanted, modules & unwanted


@pytest.mark.parametrize(
    "verbose, imported_first, expected",
    [
        (0, False, "WARNING s3o.x: shown\nERROR s3o.x: also\n"),
        (1, False, "WARNING s3o.x: shown\nERROR s3o.x: also\nINFO s3o.x: info\n"),
        (2, True, "WARNING s3o.x: shown\nERROR s3o.x: also\nINFO s3o.x: info\nDEBUG s3o.x: debug\n"),
        (0, True, "WARNING s3o.x: shown\nERROR s3o.x: also\n"),
    ],
)
def test_logging_is_configured_when_it_is_first_imported(verbose: int, imported_first: bool, expected: str) -> None:
    """`setup_logging` before anything imported `logging` (as in `s3o solve`) configures it
    the moment it is imported, exactly as if it had been imported first; later calls do not
    reconfigure (as `basicConfig`), and no hook stays behind."""
    code = (
        "import sys\n"
        + ("import logging\n" if imported_first else "")
        + "from s3o_compile.cli.common import setup_logging\n"
        + f"setup_logging({verbose})\nsetup_logging(2)\n"
        + "assert ('logging' in sys.modules) == "
        + repr(imported_first)
        + "\nimport logging\nlog = logging.getLogger('s3o.x')\n"
        + "log.warning('shown'); log.error('also'); log.info('info'); log.debug('debug')\n"
        + "assert type(logging.__loader__).__name__ == 'SourceFileLoader', logging.__loader__\n"
        + "assert not [f for f in sys.meta_path if type(f).__name__ == '_AfterImport']\n"
    )
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT)
    assert run.returncode == 0, run.stderr
    assert run.stderr == expected


def test_fd_search_statistics_are_parsed_from_its_log() -> None:
    from s3o_compile.backends.fd_backend import search_statistics

    log = (
        "[t=0.0036s, 10544 KB] Expanded 29 state(s).\n[t=0.0036s, 10544 KB] Evaluated 85 state(s).\n"
        "[t=0.0036s, 10544 KB] Generated 156 state(s).\n"
        "[t=0.0036s, 10544 KB] Expanded until last jump: 21 state(s).\n"
        "[t=0.0036s, 10544 KB] Search time: 0.001562s\n[t=0.0036s, 10544 KB] Total time: 0.003646s\n"
        "Solution found.\nPeak memory: 10544 KB\n"
    )
    assert search_statistics(log) == {
        "expanded": 29,
        "evaluated": 85,
        "generated": 156,
        "search_time_s": 0.001562,
        "fd_total_time_s": 0.003646,
        "fd_peak_memory_kb": 10544,
    }
    assert search_statistics("translator only\n") == {}


def test_stubs_are_left_out_only_when_nothing_can_list_them(capsys: pytest.CaptureFixture[str]) -> None:
    """`s3o solve ...` builds no help-only stubs; `s3o -h solve` and an unknown name still
    list every subcommand (the same help and error as with all of them built)."""
    from s3o_exec.cli import main, needs_stubs

    assert not needs_stubs(["solve", "x"], "solve") and not needs_stubs(["-vv", "--verbose", "solve"], "solve")
    assert needs_stubs(["-h", "solve"], "solve") and needs_stubs(["bogus"], None)
    with pytest.raises(SystemExit) as exc:
        main(["-h", "solve"])
    assert exc.value.code == 0
    out = capsys.readouterr().out
    assert all(f"    {name}" in out for name in SUBCOMMANDS)
    for argv, line in (
        (["solve"], "error: s3o solve: the following arguments are required: dir"),
        (["bogus"], "invalid choice: 'bogus' (choose from " + ", ".join(repr(n) for n in SUBCOMMANDS) + ")"),
    ):
        with pytest.raises(SystemExit) as exc:
            main(argv)
        assert exc.value.code == 2 and line in capsys.readouterr().err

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

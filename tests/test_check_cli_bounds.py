"""Issue 16, item 9: answers on the command line are bounded like an answers file's."""

from __future__ import annotations

from modelgen.check.read.answers import MAX_ANSWERS, from_options
from tests.conftest import model_path

ODE = "m*q'' + b*q' + k*q = u + d"


def test_error_too_many_command_line_answers(run) -> None:  # type: ignore[no-untyped-def]
    arguments = ["check", model_path("mass_spring_damper")]
    for _ in range(MAX_ANSWERS + 1):
        arguments += ["--ode", ODE]
    result = run(*arguments)
    assert result.exit_code == 2
    assert result.stderr == "--ode: error: 101 answers given to --ode; the limit is 100\n"


def test_the_limit_itself_is_read() -> None:
    # The limit itself is read; the copies of one answer are graded once.
    read = from_options({"ode": [ODE] * MAX_ANSWERS})
    assert (len(read.answers), len(read.duplicates)) == (1, MAX_ANSWERS - 1)

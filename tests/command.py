"""Running the command line as a user does, and reading its JSON as strictly as jq would.

``run`` calls the entry point (``paper_lib.cli.main``) in the test's own process, which saves
a Python start-up and the imports per call; ``run_process`` starts ``python -m paper_lib`` as a
user's shell does, for what only a real process shows (its exit status, a traceback on stderr)
and for commands that start processes of their own (``figures``)."""
import io
import json
import subprocess
import sys
from contextlib import redirect_stderr, redirect_stdout
from dataclasses import dataclass


@dataclass(frozen=True)
class Completed:
    returncode: int
    stdout: str
    stderr: str


def run(*args) -> Completed:
    from paper_lib.cli import main

    out, err = io.StringIO(), io.StringIO()
    with redirect_stdout(out), redirect_stderr(err):
        try:
            code = main(list(args))
        except SystemExit as exc:  # argparse: --help, or a bad argument
            code = exc.code or 0
    return Completed(code, out.getvalue(), err.getvalue())


def run_process(*args) -> Completed:
    out = subprocess.run([sys.executable, "-m", "paper_lib", *args], capture_output=True, text=True, timeout=300)
    return Completed(out.returncode, out.stdout, out.stderr)


def strict_json(text):
    """json.loads that rejects NaN, Infinity and -Infinity, as strict parsers do."""
    def reject(constant):
        raise ValueError(f"non-standard JSON constant {constant}")
    return json.loads(text, parse_constant=reject)

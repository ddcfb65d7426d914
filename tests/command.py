"""Running the command line as a user does, and reading its JSON as strictly as jq would."""
import json
import subprocess
import sys


def run(*args):
    return subprocess.run([sys.executable, "-m", "paper_lib", *args], capture_output=True, text=True, timeout=120)


def strict_json(text):
    """json.loads that rejects NaN, Infinity and -Infinity, as strict parsers do."""
    def reject(constant):
        raise ValueError(f"non-standard JSON constant {constant}")
    return json.loads(text, parse_constant=reject)

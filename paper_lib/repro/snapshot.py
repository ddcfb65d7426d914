"""What the claims protocol concluded, as plain data, and what moved between two runs of it.

``python -m paper_lib.repro.snapshot write OUT.json`` runs the verdict matrix of notebook 08
(:func:`paper_lib.analysis.verdicts.run`, robustness included) and writes every verdict cell
(set, version, claim, k name, seed), the verdicts over the seeds, the robustness pass's
verdicts, each version's conclusions, the natural k per seed, the data's period and each
judged model's cycle period. It reads only the matrix's public attributes, so the same file,
put on ``PYTHONPATH`` beside an older checkout, snapshots that checkout's code.

``python -m paper_lib.repro.snapshot moved BEFORE.json AFTER.json`` prints, as Markdown tables,
every cell that differs: the record of what a change of the method (not of a protocol) moved.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path


def _period_errors(judgement) -> dict:
    """The model's period error (model period / data period - 1) at each k judged, from its sweep."""
    sweep = judgement.sweep
    out = {}
    for k_name, k in judgement.k.items():
        at = [e for kk, e in zip(sweep.ks, sweep.period_error) if kk == k]
        out[k_name] = None if not at or at[0] != at[0] else round(float(at[0]), 4)
    return out


def snapshot(matrix) -> dict:
    """Every verdict and conclusion of ``matrix`` as JSON-ready data."""
    from ..analysis import claims

    cells, stable, perturbed, sets = [], [], [], {}
    for name in matrix.sets:
        judged = matrix.judged[name]
        sets[name] = {
            "kind": matrix.kinds[name],
            "members": list(matrix.members[name]),
            "k": [{key: int(v) for key, v in j.k.items()} for j in judged],
            "strides": [None if j.strides is None else round(float(j.strides), 3) for j in judged],
            "period_error": [_period_errors(j) for j in judged],
        }
        for version in claims.VERSIONS:
            for claim, by_k in judged[0].claims[version].items():
                for k_name in by_k:
                    for j in judged:
                        c = j.claims[version][claim][k_name]
                        cells.append([name, version, claim, k_name, j.seed, c.verdict, c.ours])
                    verdict, each = matrix.stable[version][name][claim][k_name]
                    stable.append([name, version, claim, k_name, verdict])
        for version, by_set in matrix.perturbed.items():
            for claim, by_k in by_set.get(name, {}).items():
                for k_name, by_perturbation in by_k.items():
                    for label, verdict in by_perturbation.items():
                        perturbed.append([name, version, claim, k_name, label, str(verdict)])
    conclusions = {}
    for version in claims.VERSIONS:
        if version in matrix.perturbed:
            conclusions[version] = [[c.claim, c.k_name, c.label, c.agreeing, list(c.per_seed), c.robust]
                                    for c in matrix.conclusions(version)]
    cross = {v: {claim: {k_name: str(value[0]) for k_name, value in by_k.items()}
                 for claim, by_k in matrix.cross_set(v).items()} for v in claims.VERSIONS}
    return {"sets": sets, "cells": cells, "stable": stable, "perturbed": perturbed, "conclusions": conclusions,
            "across": cross}


def _rows(before: list, after: list, key_len: int) -> list[tuple]:
    """(key, before, after) for every key whose value differs or that only one side has."""
    b = {tuple(r[:key_len]): r[key_len:] for r in before}
    a = {tuple(r[:key_len]): r[key_len:] for r in after}
    return [(k, b.get(k), a.get(k)) for k in sorted(set(b) | set(a), key=str) if b.get(k) != a.get(k)]


def _cell(v) -> str:
    return "(none)" if v is None else str(v).replace("|", "\\|")


def moved(before: dict, after: dict) -> str:
    """Markdown: what differs between two snapshots, table by table: the verdicts that changed
    (a measured value that moved without changing its verdict is counted, not listed)."""
    out = []

    def table(title, header, rows, note=""):
        out.append(f"**{title}**: {len(rows)} moved{note}.\n")
        if rows:
            out.append("| " + " | ".join(header) + " |")
            out.append("|" + "---|" * len(header))
            out.extend("| " + " | ".join(_cell(x) for x in row) + " |" for row in rows)
        out.append("")

    rows = []
    for name in sorted(set(before["sets"]) | set(after["sets"])):
        b, a = before["sets"].get(name, {}), after["sets"].get(name, {})
        for field in ("k", "strides", "period_error"):
            for seed, (x, y) in enumerate(zip(b.get(field) or [], a.get(field) or [])):
                if x == y:
                    continue
                if isinstance(x, dict):
                    rows += [(name, seed, f"{field} at {k}", x.get(k), y.get(k)) for k in sorted(set(x) | set(y))
                             if x.get(k) != y.get(k)]
                else:
                    rows.append((name, seed, field, x, y))
    table("Natural k, strides and the model's period error (model / data - 1) per seed",
          ("set", "seed", "what", "before", "after"), rows)
    cells = _rows(before["cells"], after["cells"], 5)
    changed = [(*k, b and b[0], a and a[0]) for k, b, a in cells if (b and b[0]) != (a and a[0])]
    table("Verdict cells (one model, claim, k and seed)", ("set", "version", "claim", "k", "seed", "before", "after"),
          changed, f" ({len(cells) - len(changed)} more moved only in their measured value)")
    summary = {}
    for name, version, claim, k_name, seed, b, a in changed:
        summary.setdefault((version, claim, k_name), {}).setdefault(f"{b} -> {a}", 0)
        summary[(version, claim, k_name)][f"{b} -> {a}"] += 1
    table("Verdict cells that changed, counted per version, claim and k", ("version", "claim", "k", "changes"),
          [(*key, "; ".join(f"{n} {change}" for change, n in sorted(c.items()))) for key, c in sorted(summary.items())])
    table("Verdicts over the seeds", ("set", "version", "claim", "k", "before", "after"),
          [(*k, b and b[0], a and a[0]) for k, b, a in _rows(before["stable"], after["stable"], 4)])
    table("Robustness verdicts", ("set", "version", "claim", "k", "perturbation", "before", "after"),
          [(*k, b and b[0], a and a[0]) for k, b, a in _rows(before["perturbed"], after["perturbed"], 5)])
    conclusion_rows = []
    for version in sorted(set(before["conclusions"]) | set(after["conclusions"])):
        conclusion_rows += [((version, *k), b, a) for k, b, a in
                            _rows(before["conclusions"].get(version, []), after["conclusions"].get(version, []), 2)]
    table("Conclusions", ("version", "claim", "k", "before", "after"),
          [(*k, b and f"{b[0]} ({b[1]} seeds, robust {b[3]})", a and f"{a[0]} ({a[1]} seeds, robust {a[3]})")
           for k, b, a in conclusion_rows])
    across = []
    for version in sorted(set(before["across"]) | set(after["across"])):
        for claim in sorted(set(before["across"].get(version, {})) | set(after["across"].get(version, {}))):
            b = before["across"].get(version, {}).get(claim, {})
            a = after["across"].get(version, {}).get(claim, {})
            across += [(version, claim, k, b.get(k), a.get(k)) for k in sorted(set(a) | set(b)) if a.get(k) != b.get(k)]
    table("Claims judged across models", ("version", "claim", "k", "before", "after"), across)
    return "\n".join(out)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m paper_lib.repro.snapshot", description=__doc__.split("\n\n")[0])
    sub = parser.add_subparsers(dest="command", required=True)
    w = sub.add_parser("write", help="run the verdict matrix and write its snapshot")
    w.add_argument("out", type=Path)
    mv = sub.add_parser("moved", help="print what moved between two snapshots")
    mv.add_argument("before", type=Path)
    mv.add_argument("after", type=Path)
    args = parser.parse_args(argv)
    if args.command == "write":
        from ..analysis import verdicts
        from .._atomic import atomic_path

        data = snapshot(verdicts.run())
        with atomic_path(args.out) as tmp:
            Path(tmp).write_text(json.dumps(data, indent=0) + "\n")
        return 0
    try:
        before, after = (json.loads(p.read_text()) for p in (args.before, args.after))
    except (OSError, json.JSONDecodeError) as e:
        print(f"snapshot: cannot read a snapshot: {e}", file=sys.stderr)
        return 2
    print(moved(before, after))
    return 0


if __name__ == "__main__":
    sys.exit(main())

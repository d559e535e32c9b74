"""``workbench sweep FILE --skill ID --runs N --perturb-sigma BODY=sx,sy,sz
[--set PATH=V1,V2] [--workers N | --scheduler ADDRESS] [-o TABLE.parquet] [--json]``.

Runs the skill `--runs` times at every point of the ``--set`` grids, each
time with the bodies displaced by normal draws of the given standard
deviations (m), on a local process pool (``--workers``, default: the cores)
or a dask.distributed scheduler (``--scheduler``); prints the summary (one
JSON object with ``--json``), the progress on stderr, and writes the table
as Parquet (``-o``). ``--set`` values are split at commas, or at semicolons
when there are any (a csv value: ``--set 'above=0,0,0.02,0,0,0;0,0,0.03,0,0,0'``);
numbers are numbers. Exits 0 when every run ran (whatever its event), 1 when
some run raised (its row says why; the first message is printed), 2 on bad
input.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Any

from .errors import WorkbenchError
from .model import Parameter


def _sigmas(items: list[str]) -> dict[str, tuple[float, float, float]]:
    from .cli_args import body_vectors

    return body_vectors(items, "--perturb-sigma", "BODY=sx,sy,sz (standard deviations, m)",
                        lambda v: 0 <= v <= 0.1, "standard deviations must be 0-0.1 m")


def _value(text: str) -> Any:
    text = text.strip()
    try:
        return float(text)
    except ValueError:
        return text


def _grids(items: list[str]) -> dict[str, list[Any]]:
    out: dict[str, list[Any]] = {}
    for item in items:
        path, eq, rest = item.partition("=")
        path = path.strip()
        if not eq or not path or not rest.strip():
            raise WorkbenchError(f"--set {item}: expected PATH=V1,V2,... (the values to try)")
        if path in out:
            raise WorkbenchError(f"--set {item}: '{path}' is given twice")
        out[path] = [_value(t) for t in rest.split(";" if ";" in rest else ",")]
    return out


def _client(address: str) -> Any:
    from distributed import Client

    try:
        return Client(address, timeout=5)  # a scheduler that is up answers at once
    except (OSError, TimeoutError, ValueError) as err:
        raise WorkbenchError(f"--scheduler {address}: cannot connect ({err})") from None


def cmd_sweep(args: argparse.Namespace, view: Parameter) -> int:
    from .sweeps import sweep

    perturb = _sigmas(args.perturb_sigma)
    grids = _grids(args.set)
    output = Path(args.output) if args.output else None  # checked by cli._cmd_sweep
    if args.workers is not None and args.scheduler:
        raise WorkbenchError("--workers and --scheduler: give one (local processes, or a "
                             "dask.distributed scheduler)")
    client = _client(args.scheduler) if args.scheduler else None
    try:
        result = sweep(view, scene=args.scene, parameters=grids, perturb=perturb,
                       runs=args.runs, seed=args.seed, executor=client, rate=args.rate,
                       timeout=args.timeout, workers=args.workers)
    finally:
        if client is not None:
            client.close()
    summary = result.summary()
    if args.json:
        print(json.dumps(summary.to_json()), flush=True)
    else:
        print(summary, flush=True)
    if output is not None:
        result.save(output)
        print(f"wrote {len(result.table)} runs to {output}", file=sys.stderr)
    failed = result.table[result.table["status"] == "error"]
    if len(failed):
        print(f"{len(failed)} runs raised; run {failed['run'].iloc[0]}: "
              f"{failed['message'].iloc[0]}", file=sys.stderr)
        return 1
    return 0

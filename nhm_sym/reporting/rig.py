"""The rig file's subcommands: ``identify`` (a log to a rig file) and ``excite`` (an experiment).

:func:`add_rig_commands` registers them on the command line's subparsers; each handler
returns the exit status (errors are the package's ``NhmError``, printed by the CLI).
"""

from __future__ import annotations

import argparse
import json
from importlib import resources
from pathlib import Path
from typing import Any

from ..errors import ParameterError

__all__ = [
    "add_rig_commands",
    "cmd_excite",
    "cmd_fmu_rig",
    "cmd_generate_rig",
    "cmd_identify",
    "extend_generate",
    "physical_gain_refusal",
    "parse_column_map",
    "rig_bundle",
]


def physical_gain_refusal(name: str) -> str | None:
    """Why ``--gain NAME=...`` is refused for a physical parameter (None for a design constant).

    A gain changes the law's ``p`` only; a physical parameter must reach the plant and the
    law together, which a rig file does.
    """
    from ..params import Parameters
    from ..rig.schema import ELSEWHERE, PARAM_KEYS

    if name not in Parameters.units():
        return None
    where = next((f"[parameters] {k}" for k, key in PARAM_KEYS.items() if key.parameter == name),
                 ELSEWHERE.get(name))  # fmt: skip
    if where is None:  # an interval's midpoint or half-width (C01, dc1, ...)
        where = f"[uncertainty] of {name[0]}{name[-1]} (its interval)"
    return (
        f"{name} is a physical parameter, not a design constant: a --gain would change "
        f"the law's copy only while the plant keeps its own. Set it with --param "
        f"{name}=VALUE or in a rig file (--rig FILE; {where}; docs/your_rig.md), which reach "
        "plant and law together (nhm_sym.simulate(..., rig=nhm_sym.load_rig(FILE)))"
    )


def parse_column_map(pairs: list[str]) -> dict[str, str]:
    """``["p1_Pa=PA", ...]`` -> ``{"p1_Pa": "PA"}``; a malformed pair is an error naming it."""
    out: dict[str, str] = {}
    for pair in pairs:
        name, sep, column = pair.partition("=")
        if not sep or not name.strip() or not column.strip():
            raise ParameterError(f"--column {pair!r}: expected LAYOUT_NAME=YOUR_COLUMN, "
                                 "e.g. p1_Pa=PressureA")  # fmt: skip
        out[name.strip()] = column.strip()
    return out


def cmd_identify(args: argparse.Namespace) -> int:
    """Run ``identify``: estimate the rig file's unknowns from the log, write the new rig file."""
    from ..identify.run import identify_log, report, summary, write_outputs
    from ..plots.identify import plot_fit
    from ..rig import load_rig

    rig = load_rig(args.rig)
    ident = identify_log(args.log, rig, parse_column_map(args.column))
    print(report(ident))
    write_outputs(ident, args.out)
    figure = Path(args.figure) if args.figure else Path(args.out).with_suffix(".png")
    plot_fit(ident, figure)
    data = summary(ident)
    json_path = Path(args.out).with_suffix(".json")
    json_path.write_text(json.dumps(data, indent=2, allow_nan=True) + "\n")
    print(f"\nwrote {args.out}, {figure}, {json_path}")
    return 0


def cmd_excite(args: argparse.Namespace) -> int:
    """Run ``excite``: design an experiment for the rig, write it, compare it with steps."""
    from ..identify.experiment import design_experiment, experiment_report, write_experiment
    from ..rig import load_rig

    rig = load_rig(args.rig)
    result = design_experiment(rig, length_s=args.length, candidates=args.candidates,
                               seed=args.seed)  # fmt: skip
    write_experiment(result, args.out)
    print(experiment_report(result))
    print(f"\nwrote {args.out}")
    return 0


def cmd_generate_rig(args: argparse.Namespace) -> int:
    """Run ``generate --rig``: the rig's bundle (code, CMake library, FMUs) into ``args.out``."""
    from ..emit.fmu_build import build_fmus
    from ..emit.generate import generate_all
    from ..rig import load_rig

    out = Path(args.out)
    # the checkout's generated/ and the folder the loader reads (an installed wheel's copy)
    committed = {(Path(__file__).resolve().parents[2] / "generated").resolve(),
                 Path(str(resources.files("nhm_sym._generated"))).resolve()}  # fmt: skip
    if out.resolve() in committed:
        raise ParameterError(f"--out {args.out}: generated/ is the paper's rig, committed byte "
                             "for byte; write a rig's bundle into another directory")  # fmt: skip
    rig = load_rig(args.rig)
    bundle = rig_bundle(rig)
    paths = generate_all(out, bundle=bundle)
    if not args.no_fmu:
        paths += build_fmus(out, out / "fmu", compiler=args.cc)
    for path in paths:
        print(path)
    gains = bundle.gains()
    print(f"rig {rig.name} (sha256 {rig.digest[:16]}): gains "
          + "; ".join(f"{d}: " + ", ".join(f"{k} = {v:.6g}" for k, v in g.items())
                      for d, g in gains.items()))  # fmt: skip
    return 0


def rig_bundle(rig: Any) -> Any:
    """The :class:`~nhm_sym.emit.bundle.RigBundle` of a rig file's :class:`~nhm_sym.rig.Rig`:
    its parameters, its limits (rate, delay, valve) and the file that said so."""
    from ..emit.bundle import RigBundle
    from ..rig_gains import RigLimits

    p = rig.params
    limits = RigLimits(rig.rate_Hz, rig.delay_samples, p.f_v, p.zeta_v)
    return RigBundle(p, limits, str(rig.source), rig.digest, rig.name, dict(rig.offsets))


def cmd_fmu_rig(args: argparse.Namespace) -> int:
    """Run ``fmu --rig``: the rig's bundle into ``OUT/generated``, then the FMUs built from it
    into ``OUT`` (their defaults the rig's)."""
    from ..emit.fmu_build import build_fmus
    from ..emit.generate import generate_all
    from ..rig import load_rig

    if args.generated is not None:
        raise ParameterError("--generated and --rig: the FMUs of a rig file are built from "
                             "its own bundle; give one of them")  # fmt: skip
    rig = load_rig(args.rig)
    out = Path(args.out)
    source = out / "generated"
    paths = generate_all(source, bundle=rig_bundle(rig))
    paths = build_fmus(source, out, plants=args.plant, designs=args.design, compiler=args.cc)
    for path in paths:
        print(path)
    print(f"rig {rig.name} (sha256 {rig.digest[:16]}): FMUs from the bundle in {source}")
    return 0


def extend_generate(sub: Any) -> None:
    """``--rig FILE`` (with ``--no-fmu``, ``--cc``) on the ``generate`` subcommand: with it,
    the rig's bundle; without, ``generate`` as it was."""
    parser = sub.choices["generate"]
    plain = parser.get_default("handler")
    parser.add_argument(
        "--rig",
        metavar="FILE",
        default=None,
        help="a rig file: write that rig's bundle (its parameters and rule "
        "gains as defaults, the CMake library, the FMUs in DIR/fmu)",
    )
    parser.add_argument("--no-fmu", action="store_true", help="--rig: no FMUs")
    parser.add_argument("--cc", default="cc", help="--rig: the FMUs' C compiler")

    def handler(args: argparse.Namespace) -> int:
        if args.rig is None:
            if args.no_fmu or args.cc != "cc":
                raise ParameterError("--no-fmu and --cc go with --rig")
            return int(plain(args))
        return cmd_generate_rig(args)

    parser.set_defaults(handler=handler)


def add_rig_commands(sub: Any) -> None:
    """Register ``identify`` and ``excite`` on ``sub`` (an argparse subparsers object), and
    ``--rig`` on ``generate``."""
    extend_generate(sub)
    p = sub.add_parser("identify", help="estimate a rig's unknowns from its log: a new rig file")
    p.add_argument("log", metavar="LOG.csv", help="the rig's log (docs/your_rig.md#the-log)")
    p.add_argument("--rig", metavar="FILE", required=True, help="the rig file")
    p.add_argument("--out", metavar="FILE", required=True,
                   help="the identified rig file to write (also FILE.png, FILE.json)")  # fmt: skip
    p.add_argument("--column", metavar="NAME=COL", action="append", default=[],
                   help="the log's column for a layout column, e.g. p1_Pa=PressureA "
                        "(repeatable; default: the layout's own names)")  # fmt: skip
    p.add_argument(
        "--figure",
        metavar="PNG",
        default=None,
        help="measured vs model per channel (default: the --out file as .png)",
    )
    p.set_defaults(handler=cmd_identify)

    p = sub.add_parser("excite", help="an experiment for the rig: a reference CSV to play")
    p.add_argument("--rig", metavar="FILE", required=True, help="the rig file")
    p.add_argument("--out", metavar="CSV", default="experiment.csv", help="the experiment")
    p.add_argument("--length", type=float, default=10.0, help="s, the experiment's length")
    p.add_argument(
        "--candidates",
        type=int,
        default=4,
        help="random step sequences compared (each one simulated run)",
    )
    p.add_argument("--seed", type=int, default=0, help="seed of the candidates and the noise")
    p.set_defaults(handler=cmd_excite)

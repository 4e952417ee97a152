"""`robochat` entry point: the TUI by default, and the `scene`, `ground` and `replay` subcommands."""

from __future__ import annotations

import argparse
import errno
import os
import sys

from chatbot.app.defaults import DEFAULT_GENERATOR
from chatbot.clarify.policies import DEFAULT_POLICY, POLICIES
from chatbot.text_safety import safe_text
from grounders.base import GrounderError
from grounders.router import ADCG, AUTO, DEFAULT_MODE, MODES
from world.generators import GENERATOR_NAMES
from world.scene import USER_POSITIONS, Scene, SceneError, load_scene


def _scene_from_args(args: argparse.Namespace) -> Scene:
    from world.generate import generate

    if getattr(args, "file", None):
        return load_scene(args.file)
    return generate(args.generator, seed=args.seed, n_objects=args.objects, user=getattr(args, "user", None) or "front")


def cmd_scene(args: argparse.Namespace) -> int:
    from world.ascii import render_map

    scene = _scene_from_args(args)
    if args.user:
        scene = scene.with_user(args.user)
    print(scene.to_json() if args.json else render_map(scene))
    from world.load_notes import load_notes

    for note in load_notes(scene):
        print(f"robochat: scene: {note}", file=sys.stderr)
    return 0


def cmd_ground(args: argparse.Namespace) -> int:
    from grounders.batch import Batch, run_batch

    if args.batch:
        return run_batch(args.batch, args.grounder)
    if args.text is None:
        print("robochat ground: give --text (one utterance) or --batch FILE.jsonl", file=sys.stderr)
        return 2
    scene = _scene_from_args(args)
    if args.user:
        scene = scene.with_user(args.user)
    batch = Batch()
    try:
        grounding = batch.ground(args.text, scene, args.grounder)
    except GrounderError as exc:
        print(f"robochat: {safe_text(exc)}", file=sys.stderr)
        return 2
    grounder = batch.router(args.grounder).get(grounding.grounder)
    if args.json:
        print(grounding.to_json())
    else:
        ids = ", ".join(str(i) for i in grounding.referents) or "nothing"
        print(safe_text(f"{args.text!r} -> {ids}" + (" (ambiguous)" if grounding.ambiguous else "")
                        + (f": {grounding.reason}" if grounding.reason else "")))
    if args.explain and not args.json:
        for note in grounding.notes:  # what normalizing changed, words ignored, labels read
            print(safe_text(f"note: {note}"))
    if args.explain and grounding.phrases is not None:
        _print_phrases(grounding.phrases.to_dict(), 0)
    if args.image:
        if not hasattr(grounder, "save_image"):
            print(f"--image needs the neural grounder; {grounding.grounder} has no image", file=sys.stderr)
            return 2
        grounder.save_image(scene, grounding, args.image)
        print(f"saved {args.image}", file=sys.stderr)
    return 0


def _print_phrases(node: dict, depth: int) -> None:
    print(f"{'  ' * depth}{node['label']:<4} {node['text']!r:<40} -> {node['grounding']} ({node['probability']:.2f})")
    for child in node["children"]:
        _print_phrases(child, depth + 1)


def cmd_replay(args: argparse.Namespace) -> int:
    from chatbot.transcripts.replay import replay_files

    return replay_files(args.files, verbose=args.verbose)


def cmd_tui(args: argparse.Namespace) -> int:
    if args.no_tui:
        from chatbot.app.console import run_console

        return run_console(args)
    from chatbot.tui import run_app

    return run_app(args)


def _probability(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a probability like 0.95, got {text!r}") from None
    if not 0.0 < value < 1.0:
        raise argparse.ArgumentTypeError(f"must lie between 0 and 1 (e.g. 0.95), got {text!r}")
    return value


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="robochat", description="Talk to a simulated robot arm in plain English.")
    parser.add_argument("--scene", metavar="FILE", help="start on this scene JSON file instead of the default scene")
    parser.add_argument("--no-tui", action="store_true", help="read lines from standard input, print replies and maps")
    parser.add_argument("--grounder", choices=MODES, default=DEFAULT_MODE, help=f"who grounds (default {DEFAULT_MODE})")
    parser.add_argument("--policy", choices=POLICIES, default=DEFAULT_POLICY,
                        help=f"clarification policy (default {DEFAULT_POLICY})")
    parser.add_argument("--user", choices=USER_POSITIONS, help="where the person stands (default: the scene's)")
    parser.add_argument("--target-success", type=_probability, metavar="P",
                        help="success target: act only when at least P sure of the object (0 < P < 1, e.g. 0.95), "
                             "ask otherwise; /target changes it (default: the policy decides)")
    parser.add_argument("--transcript", metavar="FILE", help="autosave the conversation here (default: transcripts dir under ~/.robochat)")
    parser.set_defaults(func=cmd_tui)
    sub = parser.add_subparsers(dest="command")

    def scene_args(p: argparse.ArgumentParser) -> None:
        p.add_argument("--generator", choices=GENERATOR_NAMES, default=DEFAULT_GENERATOR,
                       help=f"scene generator (default {DEFAULT_GENERATOR})")
        p.add_argument("--seed", type=int, default=0, help="generator seed (default 0)")
        p.add_argument("--objects", type=int, default=8, help="number of objects (default 8)")
        p.add_argument("--file", metavar="FILE", help="load this scene JSON instead of generating one")

    p = sub.add_parser("scene", help="print the ASCII map (or JSON) of a generated or loaded scene")
    scene_args(p)
    p.add_argument("--user", choices=USER_POSITIONS, help="where the person stands (default front)")
    p.add_argument("--json", action="store_true", help="print the scene JSON instead of the map")
    p.set_defaults(func=cmd_scene)

    p = sub.add_parser("ground", help="ground one utterance in a scene")
    scene_args(p)
    p.add_argument("--scene", dest="file", metavar="FILE", help="scene JSON file (same as --file)")
    p.add_argument("--text", help="the utterance (or use --batch)")
    p.add_argument("--batch", metavar="FILE.jsonl",
                   help="ground every line of FILE ({'scene', 'text', optional 'grounder', 'id'}; scene paths relative "
                        "to FILE); print one JSON object a line, an error object for a bad line")
    p.add_argument("--grounder", choices=MODES, default=ADCG,
                   help=f"which grounder (default {ADCG}; {AUTO}: the router picks per utterance)")
    p.add_argument("--user", choices=USER_POSITIONS, help="where the person stands (default: the scene's)")
    p.add_argument("--json", action="store_true", help="print the design's JSON object")
    p.add_argument("--explain", action="store_true", help="print the phrase tree with each phrase's grounding")
    p.add_argument("--image", metavar="FILE.png", help="neural: save the view with the chosen box (red) and candidates (blue)")
    p.set_defaults(func=cmd_ground)

    p = sub.add_parser("replay", help="replay transcripts; exit 1 on any mismatch")
    p.add_argument("files", nargs="+", metavar="FILE")
    p.add_argument("-v", "--verbose", action="store_true", help="print every turn, not only mismatches")
    p.set_defaults(func=cmd_replay)
    return parser


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    if sys.stdout is None:  # started with fd 1 closed (`robochat ... >&-`)
        _say("robochat: standard output is closed; nothing written (run it with an output to write to)")
        return 1
    try:
        status = args.func(args)
        sys.stdout.flush()  # a full disk shows here, not as a traceback at exit
        return status
    except (SceneError, GrounderError) as exc:
        # GrounderError: missing, truncated or damaged weights; the message names the rebuild command
        _say(f"robochat: {safe_text(exc)}")
        return 2
    except KeyboardInterrupt:
        return 130
    except BrokenPipeError:  # `robochat scene | head`: the reader left; say nothing more
        _silence_stdout()
        return 0
    except OSError as exc:
        if not _is_stdout_error(exc):
            raise
        _silence_stdout()
        _say(f"robochat: cannot write the output ({exc.strerror or exc}); standard output is closed or full")
        return 1


def _is_stdout_error(exc: OSError) -> bool:
    """A write to standard output that failed: closed (EBADF, EPIPE) or full (ENOSPC, EFBIG, EIO)."""
    return exc.errno in (errno.EBADF, errno.EPIPE, errno.ENOSPC, errno.EFBIG, errno.EIO)


def _silence_stdout() -> None:
    """Point fd 1 at /dev/null, so that the interpreter's last flush at exit cannot fail again."""
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, 1)
        os.close(devnull)
    except OSError:
        pass


def _say(message: str) -> None:
    try:
        print(message, file=sys.stderr, flush=True)
    except (OSError, ValueError):
        pass  # stderr is gone too: the exit status says it


if __name__ == "__main__":
    sys.exit(main())

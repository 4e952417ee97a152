"""Slash commands (`/help`, `/scene`, `/load`, `/save`, ...) and the one entry point a typed
line goes through, `Session.run(line) -> Outcome`; shared by the TUI and the console.

No Textual import here: the TUI and `robochat --no-tui` are thin skins over this and over
`chatbot.dialog.DialogManager`. Nothing here executes file content: scenes are JSON read by
`world.scene.load_scene`, transcripts YAML read by `chatbot.transcripts.format` (safe loaders).
"""

from __future__ import annotations

import difflib
import shlex
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from chatbot.app.defaults import DEFAULT_GENERATOR, DEFAULT_N_OBJECTS, DEFAULT_SEED
from chatbot.clarify.policies import POLICIES
from chatbot.dialog.reply import Reply
from chatbot.text_safety import safe_name, safe_text
from chatbot.transcripts.saving import SaveRefused, save_scene, save_transcript
from grounders.router import MODES
from world.scene import USER_POSITIONS, SceneError, load_scene

MAX_ECHO = 300  # characters of a long line shown back in the log; the dialog still gets all of it


@dataclass(frozen=True)
class CommandSpec:
    """One slash command: its name, usage line, one-line help and how many arguments it takes."""

    name: str
    usage: str
    help: str
    min_args: int = 0
    max_args: int = 0


SPECS = (
    CommandSpec("help", "/help", "list the commands and a few things to say"),
    CommandSpec("scene", "/scene [generator] [seed] [n]", "a new generated scene (e.g. /scene tabletop 7 8)", 0, 3),
    CommandSpec("load", "/load FILE", "start on the scene in a JSON file", 1, 1),
    CommandSpec("save", "/save FILE [--overwrite]",
                "save the transcript (.yaml) or the current scene (.json); never overwrites unasked", 1, 2),
    CommandSpec("reset", "/reset", "put every object back where the scene started"),
    CommandSpec("undo", "/undo", "take back the last pick or place"),
    CommandSpec("policy", "/policy NAME", f"clarification policy: {', '.join(POLICIES)}", 1, 1),
    CommandSpec("grounder", "/grounder NAME", f"who grounds: {', '.join(MODES)}", 1, 1),
    CommandSpec("target", "/target P|off", "success target: act only when at least P sure (e.g. /target 0.95)",
                1, 1),
    CommandSpec("user", "/user POSITION", f"where you stand: {', '.join(USER_POSITIONS)}", 1, 1),
    CommandSpec("replay", "/replay FILE", "replay a transcript's turns here and check what it expects", 1, 1),
    CommandSpec("quit", "/quit", "leave (the transcript is already on disk)"),
)
COMMANDS = {spec.name: spec for spec in SPECS}
INSTANT = ("help", "quit")  # commands that never touch the dialog, so they run even while it is busy

EXAMPLES = ("pick up the red block", "give me the blue mug", "put it on the green block",
            "pick up the middle block in the row", "what do you see", "undo")


@dataclass(frozen=True)
class Command:
    """A parsed slash command; `error` is the sentence to show when the line was not a valid one."""

    name: str
    args: tuple[str, ...] = ()
    error: str | None = None


@dataclass(frozen=True)
class ReplayedTurn:
    """One turn of a `/replay`: what the transcript said, what came back, and whether it matched."""

    user: str
    reply: Reply
    ok: bool = True
    problem: str = ""


@dataclass(frozen=True)
class Outcome:
    """What one typed line did: `text` for the log, the dialog's `reply` when it went through the
    DialogManager (its map and state refresh the panels), replayed turns, and whether to quit."""

    text: str
    reply: Reply | None = None
    ok: bool = True
    quit: bool = False
    turns: tuple[ReplayedTurn, ...] = ()


def printable(text: str, limit: int = MAX_ECHO) -> str:
    """`text` safe to echo on a terminal: control characters, bidi controls and lone surrogates
    spelled out (text_safety.safe_text), long lines shortened."""
    text = text if isinstance(text, str) else str(text)
    shown = safe_text(text[: limit + 1])
    if len(text) > limit:
        shown = f"{shown[:limit]}... (+{len(text) - limit} more characters)"
    return shown


def is_command(line: str) -> bool:
    return line.lstrip().startswith("/")


def command_name(line: str) -> str:
    """The name after the slash ('' when the line is not a command)."""
    if not is_command(line):
        return ""
    rest = line.lstrip()[1:].split(maxsplit=1)
    return rest[0].lower() if rest else ""


def parse_command(line: str) -> Command:
    """Parse '/name arg ...' (quotes allowed around file names). Never raises: a bad line comes
    back with `error` set, naming the offending word and what to try instead."""
    try:
        words = shlex.split(line.strip()[1:])
    except ValueError as exc:
        return Command("", error=f"could not read {printable(line.strip(), 80)!r}: {exc}; check the quotes")
    if not words:
        return Command("", error="a lone '/' is not a command; try /help for the list")
    name, args = words[0].lower(), tuple(words[1:])
    spec = COMMANDS.get(name)
    if spec is None:
        close = difflib.get_close_matches(name, COMMANDS, n=1)
        hint = f"did you mean /{close[0]}? " if close else ""
        return Command(name, args, error=f"unknown command '/{printable(name, 40)}'; {hint}try /help for the list")
    if not spec.min_args <= len(args) <= spec.max_args:
        return Command(name, args, error=f"/{name} takes {_arity(spec)}; usage: {spec.usage}")
    return Command(name, args)


def _arity(spec: CommandSpec) -> str:
    if spec.min_args == spec.max_args:
        return "no arguments" if spec.max_args == 0 else f"{spec.max_args} argument{'s' * (spec.max_args > 1)}"
    return f"{spec.min_args} to {spec.max_args} arguments"


def help_text() -> str:
    """The /help reply: every command with its usage, then a few things to say."""
    width = max(len(s.usage) for s in SPECS)
    lines = ["Commands:"] + [f"  {s.usage:<{width}}  {s.help}" for s in SPECS]
    lines.append("Or just say what to do, e.g. " + "; ".join(f"'{e}'" for e in EXAMPLES) + ".")
    return "\n".join(lines)


def default_scene(generator: str = DEFAULT_GENERATOR, seed: int = DEFAULT_SEED, n_objects: int = DEFAULT_N_OBJECTS):
    """The scene `robochat` starts on when no --scene is given (imports the generators lazily)."""
    from world.generate import generate

    return generate(generator, seed=seed, n_objects=n_objects)


class Session:
    """One conversation as the screens see it: a DialogManager plus what slash commands remember
    (the generator and seed of the last `/scene`). `run(line)` is the single way in; it never
    raises, so a bad line or an internal fault is a sentence in the log and the dialog goes on."""

    def __init__(self, dialog: Any, generator: str = DEFAULT_GENERATOR, seed: int = DEFAULT_SEED) -> None:
        self.dialog = dialog
        self.generator = generator
        self.seed = seed

    def run(self, line: str) -> Outcome:
        """Run one typed line: empty, a slash command, or an instruction for the dialog."""
        if not line.strip():
            return Outcome("Nothing typed. Say what to do, e.g. 'pick up the red block', or /help.", ok=False)
        try:
            if is_command(line):
                return self.run_command(parse_command(line))
            return self._from_reply(self.dialog.handle(line))
        except Exception as exc:  # noqa: BLE001 - the log shows the fault, the conversation continues
            return Outcome(f"Something went wrong inside robochat ({type(exc).__name__}: {exc}); "
                           "the conversation and its transcript are intact, so carry on or /reset.", ok=False)

    def run_command(self, cmd: Command) -> Outcome:
        if cmd.error:
            return Outcome(cmd.error, ok=False)
        handler = getattr(self, f"_cmd_{cmd.name}")
        return handler(*cmd.args)

    @staticmethod
    def _from_reply(reply: Reply, ok: bool = True) -> Outcome:
        return Outcome(reply.text, reply=reply, ok=ok)

    def _cmd_help(self) -> Outcome:
        return Outcome(help_text())

    def _cmd_quit(self) -> Outcome:
        where = getattr(self.dialog, "transcript_path", None) if self.dialog is not None else None
        return Outcome("Bye." + (f" The transcript is in {where}." if where else ""), quit=True)

    def _cmd_scene(self, *args: str) -> Outcome:
        from world.generate import GENERATORS

        generator, seed, n_objects = self.generator, self.seed + 1, DEFAULT_N_OBJECTS
        rest = list(args)
        if rest and not rest[0].lstrip("-").isdigit():
            generator = rest.pop(0).lower()
        if generator not in GENERATORS:
            return Outcome(f"unknown generator {printable(generator, 40)!r}; choose one of {', '.join(GENERATORS)}",
                           ok=False)
        try:
            numbers = [int(word) for word in rest]
        except ValueError:
            return Outcome(f"/scene wants whole numbers for seed and size, got {' '.join(rest)!r}; "
                           "usage: /scene [generator] [seed] [n]", ok=False)
        if len(numbers) > 2:
            return Outcome("/scene takes at most a generator, a seed and a size; usage: /scene [generator] [seed] [n]",
                           ok=False)
        seed = numbers[0] if numbers else seed
        n_objects = numbers[1] if len(numbers) > 1 else n_objects
        if not 2 <= n_objects <= 40:
            return Outcome(f"a scene holds 2 to 40 objects, not {n_objects}; try /scene {generator} {seed} 8", ok=False)
        try:
            scene = default_scene(generator, seed, n_objects)
        except (SceneError, ValueError) as exc:
            return Outcome(f"could not generate a {generator} scene with seed {seed} and {n_objects} objects: {exc}",
                           ok=False)
        self.generator, self.seed = generator, seed
        return self._from_reply(self.dialog.new_scene(scene))

    def _cmd_load(self, path: str) -> Outcome:
        target = Path(path).expanduser()
        if target.suffix.lower() in (".yaml", ".yml"):
            shown = safe_name(path)
            return Outcome(f"{shown} looks like a transcript; /load reads scene JSON, /replay {shown} replays it.",
                           ok=False)
        try:
            scene = load_scene(target)
        except SceneError as exc:
            return Outcome(f"Could not load that scene: {safe_text(exc)}. The current scene is unchanged.", ok=False)
        return self._from_reply(self.dialog.new_scene(scene))

    def _cmd_save(self, path: str, *flags: str) -> Outcome:
        if flags and flags != ("--overwrite",):
            return Outcome(f"/save knows one flag, --overwrite, not {flags[0]!r}; usage: /save FILE [--overwrite]",
                           ok=False)
        overwrite = bool(flags)
        try:
            if Path(path).suffix.lower() == ".json":
                written = save_scene(self.dialog.scene, path, overwrite=overwrite)
                return Outcome(f"Saved the current scene to {safe_name(written)}; /load {safe_name(written)} starts on it again.")
            written = save_transcript(self.dialog, path, overwrite=overwrite)
        except SaveRefused as exc:
            return Outcome(str(exc), ok=False)
        return Outcome(f"Saved the transcript so far to {safe_name(written)}; /replay {safe_name(written)} plays it back.")

    def _cmd_reset(self) -> Outcome:
        return self._from_reply(self.dialog.reset())

    def _cmd_undo(self) -> Outcome:
        return self._from_reply(self.dialog.undo())

    def _cmd_policy(self, name: str) -> Outcome:
        return self._choice("policy", name.lower(), POLICIES, self.dialog.set_policy)

    def _cmd_grounder(self, name: str) -> Outcome:
        return self._choice("grounder", name.lower(), MODES, self.dialog.set_grounder)

    def _cmd_target(self, value: str) -> Outcome:
        reply = self.dialog.set_target(value)
        return self._from_reply(reply, ok=not any(type(e).__name__ == "Refused" for e in reply.events))

    def _cmd_user(self, position: str) -> Outcome:
        return self._choice("user position", position.lower(), USER_POSITIONS, self.dialog.set_user)

    def _choice(self, what: str, value: str, allowed: tuple[str, ...], setter) -> Outcome:
        if value not in allowed:
            return Outcome(f"unknown {what} {printable(value, 40)!r}; choose one of {', '.join(allowed)}", ok=False)
        return self._from_reply(setter(value))

    def _cmd_replay(self, path: str) -> Outcome:
        """Play a transcript's turns into this conversation (its scene and settings first), checking
        each turn's `expect` and recorded reply; `robochat replay` also checks world digests."""
        from chatbot.transcripts.format import TranscriptError, load_transcript
        from chatbot.transcripts.replay import check_turn

        try:
            transcript = load_transcript(Path(path).expanduser())
        except TranscriptError as exc:
            return Outcome(f"Could not replay that transcript: {safe_text(exc)}. Nothing changed.", ok=False)
        dialog = self.dialog
        dialog.new_scene(transcript.scene)
        dialog.set_grounder(transcript.grounder)
        dialog.set_policy(transcript.policy)
        if transcript.user_position:
            dialog.set_user(transcript.user_position)
        turns = [self._replay_turn(turn, check_turn) for turn in transcript.turns]
        bad = [i + 1 for i, t in enumerate(turns) if not t.ok]
        verdict = (f"all {len(turns)} turns as expected" if not bad
                   else f"{len(bad)} of {len(turns)} turns differ (turn {', '.join(map(str, bad))})")
        return Outcome(f"Replayed {safe_name(path)}: {verdict}. You can carry on from here.", ok=not bad, turns=tuple(turns))

    def _replay_turn(self, turn: Any, check_turn: Any) -> ReplayedTurn:
        """One transcript turn (words, or a `set` of settings shown as the slash commands it stands for)."""
        dialog = self.dialog
        if turn.settings is not None:
            setters = {"policy": dialog.set_policy, "grounder": dialog.set_grounder, "user": dialog.set_user}
            replies = [setters[key](value) for key, value in turn.settings.items()]
            reply, said = replies[-1], " ".join(f"/{key} {value}" for key, value in turn.settings.items())
        else:
            reply, said = dialog.handle(turn.user), turn.user
        problems = check_turn(turn.expect, reply)
        if turn.robot is not None and turn.robot != reply.text:
            problems.append(f"expected the reply {turn.robot!r}")
        return ReplayedTurn(said, reply, not problems, "; ".join(problems))


__all__ = ["COMMANDS", "SPECS", "INSTANT", "Command", "CommandSpec", "Outcome",
           "ReplayedTurn", "Session", "parse_command", "is_command", "command_name", "help_text", "printable",
           "default_scene"]

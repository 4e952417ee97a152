"""The trained ADCG model as one object: tagger + grammar (language in) and factors (grounding).

`Model.analyze(text)` runs tokens -> tags -> CKY parse -> phrases (with attachment repair)
and says what it had to fall back on; `Model.search(root, scene, cfg)` runs the factor
graph search. The grounder, the evaluation and the benchmark all go through here, so they
measure the same path. Files (under `weights/`): factors.json, tagger.json, grammar.pcfg.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

from grounders.adcg.factors import TRAIN_COMMAND, Factors
from grounders.adcg.grammar import Parse, Parser
from grounders.adcg.phrases import Phrase, attach_regions, from_tree, repair_attachment
from grounders.adcg.search import SearchConfig, SearchResult, search
from grounders.adcg.symbols import Geometry
from grounders.adcg.tagger import Tagger
from grounders.adcg.tokens import tokenize
from grounders.base import GrounderError
from grounders.integrity import check_manifest, read_weights
from world.scene import Scene

WEIGHTS_DIR = Path(__file__).parent / "weights"
MAX_LANGUAGE_BYTES = 5_000_000  # each file is about 13 kB; /dev/urandom in its place is refused


@dataclass(frozen=True)
class Analysis:
    words: tuple[str, ...]
    tags: tuple[str, ...]
    parse: Parse | None
    root: Phrase | None
    notes: tuple[str, ...]


FLAT_PARSE = "parser fell back to a flat noun phrase"


class Model:
    def __init__(self, factors: Factors, tagger: Tagger, parser: Parser) -> None:
        self.factors, self.tagger, self.parser = factors, tagger, parser

    @classmethod
    def load(cls, directory: str | Path | None = None) -> Model:
        """Load the three files (bounded reads, hashes checked against manifest.json);
        GrounderError naming the file and the training command if any is bad."""
        d = Path(directory) if directory is not None else WEIGHTS_DIR
        blobs = {name: read_weights(d / name, TRAIN_COMMAND, f"ADCG {what}", MAX_LANGUAGE_BYTES)
                 for name, what in (("factors.json", "weights"), ("tagger.json", "tagger"), ("grammar.pcfg", "grammar"))}
        check_manifest(d, blobs, TRAIN_COMMAND)
        factors = Factors.from_bytes(blobs["factors.json"], d / "factors.json")
        try:
            tagger = Tagger.from_dict(json.loads(blobs["tagger.json"].decode("utf-8")))
            parser = Parser.from_text(blobs["grammar.pcfg"].decode("utf-8"))
        except (ValueError, KeyError, TypeError) as exc:
            raise GrounderError(f"ADCG tagger or grammar in {d} is unreadable ({str(exc)[:120]}); "
                                f"rebuild them with `{TRAIN_COMMAND}`") from None
        return cls(factors, tagger, parser)

    def analyze(self, text: str) -> Analysis:
        """Tokens, tags, parse and phrase tree for one instruction; never raises."""
        toks = tokenize(text)
        notes = list(toks.notes)
        if not toks.words:
            return Analysis((), (), None, None, tuple(notes))
        tags = tuple(self.tagger.tag(toks.words))
        parse = self.parser.parse(toks.words, tags)
        if parse.fallback:
            notes.append(FLAT_PARSE + " (no full parse of this word order)")
        root = from_tree(parse.tree)
        if root is not None:
            root, moved = repair_attachment(root)
            root = attach_regions(root)
            if moved:
                notes.append(moved)
        return Analysis(toks.words, tags, parse, root, tuple(notes))

    def search(self, root: Phrase, scene: Scene, cfg: SearchConfig | None = None) -> SearchResult:
        return search(root, self.factors, Geometry(scene), cfg or SearchConfig())


__all__ = ["Model", "Analysis", "WEIGHTS_DIR", "FLAT_PARSE"]

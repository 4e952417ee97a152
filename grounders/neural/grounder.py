"""`NeuralGrounder`: the INGRESS two-stage grounder behind the `Grounder` contract.

ground(text, scene): parse the instruction, rewrite its directions into the camera frame
(perspective.py), render the head view (cached by scene content), take proposals
(segmentation by default, RGB OpenCV ones as a setting), and run both stages
(scoring.py). Bad input comes back as a Grounding with `reason`; a fault inside the grounder
is logged and raised as GroundingFailed.
"""

from __future__ import annotations

import io
import time
from collections import OrderedDict
from dataclasses import dataclass
from pathlib import Path

import torch

from grounders import asked
from grounders.base import NEURAL, GrounderError, Grounding, failed
from grounders.integrity import check_finite, check_manifest, read_weights
from grounders.lexicon import symbol_vocabulary
from grounders.move_words import tidy as tidy_move
from grounders.neural.encoder import ModelConfig
from grounders.neural.language import MAX_CHARS, PRONOUNS, parse_instruction
from grounders.neural.perspective import to_speaker
from grounders.neural.resolve import ground_expression
from grounders.neural.rlstm import RLSTM
from grounders.neural.scoring import EncodedView, TwoStage
from grounders.neural.slstm import SLSTM
from grounders.neural.vocab import Vocab
from grounders.normalize import normalize
from world import space
from world.landmark_points import beside_point
from world.scene import Scene, SceneObject

WEIGHTS = Path(__file__).parent / "weights" / "neural.pt"
REBUILD = "python -m grounders.neural.train"
CACHE_SIZE = 8  # views kept: the dialog grounds the same scene many times between actions


@dataclass(frozen=True)
class NeuralConfig:
    """Settings of the grounder."""

    proposals: str = "seg"  # "seg" (ground-truth proposals) or "rgb" (found in the image with OpenCV)
    view: str = "head"
    width: int = 320
    height: int = 240


def load_two_stage(path: Path | str | None = None) -> TwoStage:
    """The networks from a weights file: read bounded (a FIFO or a device in its place is refused,
    never opened blocking), hash-checked against the manifest beside it, every tensor and
    temperature finite (and temperatures > 0). Anything wrong is a GrounderError naming the file
    and the command that rebuilds it."""
    path = Path(path) if path else WEIGHTS
    # A grounding is a few small batches: one thread does it in ~20 ms, while two threads on a
    # busy CPU spin waiting for each other and take ten times as long.
    torch.set_num_threads(1)
    if not path.exists():
        raise GrounderError(f"no neural grounder weights at {path}; build them with `{REBUILD}` (about 15 minutes)")
    data = read_weights(path, REBUILD, "the neural grounder weights")
    check_manifest(path.parent, {path.name: data}, REBUILD)
    try:
        state = torch.load(io.BytesIO(data), map_location="cpu", weights_only=True)
        vocab = Vocab(tuple(state["vocab"]))
        config = ModelConfig(**state["model_config"])
        s_model = SLSTM(config)
        r_model = RLSTM(config, encoder=s_model.encoder)  # one region encoder, as INGRESS shares its features
        s_model.load_state_dict(state["slstm"])
        r_model.load_state_dict(state["rlstm"])
        temperature = float(state.get("temperature", 1.0))
        temperature_relational = float(state.get("temperature_relational", temperature))
    except Exception as exc:  # any unpickling or shape error means the file is not ours or is damaged
        detail = (str(exc).strip().splitlines() or [""])[0][:120]
        raise GrounderError(f"the neural grounder weights at {path} are damaged or from another version "
                            f"({type(exc).__name__}: {detail}); rebuild them with `{REBUILD}`") from None
    _check_numbers(path, {**_prefixed("slstm", state["slstm"]), **_prefixed("rlstm", state["rlstm"])},
                   {"temperature": temperature, "temperature_relational": temperature_relational})
    return TwoStage(s_model, r_model, vocab, temperature, temperature_relational)


def _prefixed(prefix: str, tensors: dict) -> dict:
    return {f"{prefix}.{k}": v for k, v in tensors.items()}


def _check_numbers(path: Path, tensors: dict, temperatures: dict[str, float]) -> None:
    """NaN weights made every turn fail inside OpenCV's kmeans; a temperature of 0 made NaN posteriors."""
    for name, tensor in tensors.items():
        if torch.is_tensor(tensor) and tensor.is_floating_point() and not bool(torch.isfinite(tensor).all()):
            raise GrounderError(f"the neural grounder weights at {path} hold NaN or infinite values in {name}; "
                                f"the file is damaged; rebuild it with `{REBUILD}`")
    check_finite(temperatures.items(), path, REBUILD)
    for name, value in temperatures.items():
        if value <= 0:
            raise GrounderError(f"the neural grounder weights at {path} have {name} {value!r}; a temperature must "
                                f"be above 0; rebuild them with `{REBUILD}`")


class NeuralGrounder:
    """INGRESS: S-LSTM then R-LSTM, grounding by generation (see scoring.py for the algorithm)."""

    name = NEURAL

    def __init__(self, model: TwoStage, config: NeuralConfig | None = None) -> None:
        self.model = model
        self.config = config or NeuralConfig()
        self._views: OrderedDict[tuple, tuple] = OrderedDict()

    @classmethod
    def load(cls, path: Path | str | None = None, config: NeuralConfig | None = None) -> NeuralGrounder:
        """The grounder with the shipped weights (or `path`). Raises GrounderError if they are missing."""
        from grounders.neural.meteor import has_wordnet

        grounder = cls(load_two_stage(path), config)
        has_wordnet()  # read WordNet now (about a second), not during the first grounding
        return grounder

    def view(self, scene: Scene):
        """(render, proposals, encoded view) of `scene`, cached by scene content."""
        from world.camera import proposals_rgb, proposals_seg, render

        key = (scene.to_json(), self.config)
        if key in self._views:
            self._views.move_to_end(key)
            return self._views[key]
        r = render(scene, view=self.config.view, width=self.config.width, height=self.config.height)
        props = proposals_rgb(r) if self.config.proposals == "rgb" else proposals_seg(r)
        encoded = self.model.encode_render(r, props)
        self._views[key] = (r, props, encoded)
        if len(self._views) > CACHE_SIZE:
            self._views.popitem(last=False)
        return self._views[key]

    def ground(self, text: str, scene: Scene) -> Grounding:
        """Which object `text` means in `scene`; never raises on bad input (see `reason`).

        Raises:
            GroundingFailed: the grounder itself broke (logged with the traceback).
        """
        try:
            return self._ground(text, scene)
        except Exception as exc:
            raise failed(self.name, text, exc) from exc

    def vocabulary(self) -> frozenset[str]:
        """The words of the networks' vocabulary, without the markers ('<unk>', ...)."""
        return frozenset(w.lower() for w in self.model.vocab.words if not w.startswith("<"))

    def _ground(self, text: str, scene: Scene) -> Grounding:
        start = time.perf_counter()
        if not isinstance(text, str) or not text.strip():
            return Grounding(text=str(text or ""), grounder=self.name, reason="empty text; say which object, "
                             "e.g. 'the blue cup'")
        if len(text) > MAX_CHARS:
            return Grounding(text=text[:80] + "...", grounder=self.name,
                             reason=f"text of {len(text)} characters is too long; at most {MAX_CHARS}")
        said = text
        norm = normalize(text, self.vocabulary() | symbol_vocabulary(), [o.label for o in scene.objects if o.label])
        text = norm.text or text
        text, tidied = tidy_move(text)
        inst = parse_instruction(text)
        _, props, encoded = self.view(scene)
        ids = [p.object_id for p in props]
        if inst.expression in PRONOUNS or not inst.expression:
            pronoun = inst.expression in PRONOUNS
            reason = None if pronoun and inst.destination else (
                f"'{inst.expression or text.strip()}' names no object; say which one, e.g. 'the red block'")
            result = {"referents": (), "probabilities": {}, "ambiguous": False, "confidence": 0.0, "reason": reason,
                      "notes": (f"'{inst.expression}' is the dialog's to resolve",) if pronoun else ()}
        else:
            result = ground_expression(self.model, encoded, ids, inst.expression, scene.user)
        destination = None
        if inst.destination:
            dest = ground_expression(self.model, encoded, ids, inst.destination, scene.user)
            if dest["referents"]:
                destination = _destination(scene, dest["referents"][0], inst.relation, result["referents"])
        result["notes"] = tuple(norm.notes) + tidied + tuple(result.get("notes", ()))
        if norm.unsure and not result.get("reason"):
            result.update(ambiguous=True, reason=norm.reason())
        return Grounding(text=said, grounder=self.name, action=asked.action(said, inst.action), relation=inst.relation,
                         destination=destination, seconds=time.perf_counter() - start, **result)

    def describe(self, obj: SceneObject, scene: Scene) -> str:
        """S-LSTM's greedy caption of `obj`'s region, e.g. 'the blue cup'."""
        _, props, encoded = self.view(scene)
        i = _index_of(props, obj.id)
        if i is None:
            return f"the {obj.color} {obj.kind}"
        words = encoded.s_captions[i]
        return " ".join(words) if words else f"the {obj.color} {obj.kind}"

    def describe_relation(self, obj: SceneObject, other: SceneObject | None, scene: Scene) -> str:
        """R-LSTM's caption of `obj` against `other` (None: the whole image), in the user's frame."""
        _, props, encoded = self.view(scene)
        i = _index_of(props, obj.id)
        j = _index_of(props, other.id) if other is not None else -1
        if i is None or j is None:
            return self.describe(obj, scene)
        return to_speaker(_relation_caption(self.model, encoded, i, j), scene.user)

    def save_image(self, scene: Scene, grounding: Grounding, path: str | Path) -> None:
        """The rendered view with the chosen box in red and the other candidates dashed in blue."""
        from grounders.neural.image import draw_grounding

        r, props, _ = self.view(scene)
        draw_grounding(r.rgb, props, grounding, path)


def _index_of(props, object_id: int) -> int | None:
    return next((i for i, p in enumerate(props) if p.object_id == object_id), None)


@torch.no_grad()
def _relation_caption(model: TwoStage, encoded: EncodedView, i: int, j: int) -> str:
    f = encoded.r_feats[i:i + 1]
    # Against the whole image, the look-alikes are the regions S-LSTM captions alike.
    peers = [k for k, words in enumerate(encoded.s_captions) if words == encoded.s_captions[i]]
    fc = encoded.image_context(i, peers) if j < 0 else encoded.r_feats[j:j + 1]
    row = model.r_model.caption(model.r_model.pair(f, fc), banned=model.banned)[0]
    return model.vocab.decode(row.tolist())


# The neural splitter's relation words (grounders/lexicon.py DESTINATION_PHRASES) -> world/space.py's relations.
_BESIDE = {"next to": space.NEXT_TO, "beside": space.NEXT_TO, "near": space.NEXT_TO, "left of": space.LEFT_OF,
           "right of": space.RIGHT_OF, "in front of": space.IN_FRONT_OF, "behind": space.BEHIND}


def _destination(scene: Scene, landmark: int, relation: str | None, referents: tuple[int, ...]) -> dict:
    """{"object": id} for on / in; for a side or "next to", the spot beside it (world/landmark_points.py)."""
    if relation not in _BESIDE:
        return {"object": landmark}
    moved = scene.by_id(referents[0]) if len(referents) == 1 else None
    return {"position": beside_point(scene, (landmark,), _BESIDE[relation], moved)}


__all__ = ["NeuralGrounder", "NeuralConfig", "load_two_stage", "WEIGHTS", "REBUILD"]

"""Grounding by generation: both INGRESS stages over one encoded view, every region in one batch.

    stage 1 (section 4.1-4.2), on the self-referential part E_s of the expression:
        CEL_i    = mean cross-entropy of E_s under S-LSTM(R_i)        (teacher forcing)
        METEOR_i = METEOR(greedy S-LSTM caption of R_i, E_s)
        R'       = relevancy cluster of (CEL, METEOR), at most 5, never empty
    stage 2 (section 4.3), only when E says more than the object itself:
        for c in R', ctx in (every other region) + (the whole image, with c's place among
                                                   the other candidates: geometry.py):
            p(E | c, ctx) = exp(-sum cross-entropy of E under R-LSTM(c, ctx))
        P(c) = 1 - prod_ctx (1 - p(E | c, ctx))                       (noisy-OR)
        cluster the pairs again on (CEL, METEOR); the referred regions of the top
        cluster are the answer: one is unique, several are ambiguous.
    posterior over the final candidates: P(c)^(1/T) normalised, T fitted on validation, one
    for stage 1's scores and one for stage 2's (their scales differ by tens of nats).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import torch

from grounders.neural.encoder import WHOLE_IMAGE_BOX, crop_region, normalised_box, to_tensor, whole_image
from grounders.neural.geometry import GEOM_DIM, centroids, peer_layout
from grounders.neural.meteor import meteor
from grounders.neural.relevancy import CAP, relevant
from grounders.neural.rlstm import RLSTM
from grounders.neural.slstm import SLSTM
from grounders.neural.vocab import Vocab

KEEP_RATIO = 0.1  # a candidate under a tenth of the best one's posterior is not worth asking about
METEOR_WEIGHT = 4.0  # nats per unit of METEOR added to the log-likelihood in stage 1
CE_TOLERANCE = 0.5  # nats per word: closer to the best region than this is no real difference
METEOR_TOLERANCE = 0.15


@dataclass(frozen=True)
class EncodedView:
    """A view's regions encoded once: S and R features, the whole image, S captions."""

    boxes: tuple[tuple[int, int, int, int], ...]
    s_feats: torch.Tensor  # (N, D)
    r_feats: torch.Tensor  # (N, D)
    r_image: torch.Tensor  # (1, D) the whole image through R-LSTM's encoder (peer slots zero)
    s_captions: tuple[tuple[str, ...], ...]  # greedy S-LSTM caption words per region
    geometry: np.ndarray | None = None  # (N, GEOM_DIM) depth geometry per region (geometry.py)

    def image_context(self, region: int, peers: list[int]) -> torch.Tensor:
        """(1, D) the whole-image context of `region` among look-alike `peers` (geometry.py)."""
        out = self.r_image.clone()
        if self.geometry is not None:
            cents = centroids(self.geometry)
            out[0, -GEOM_DIM:] = torch.from_numpy(peer_layout(cents[region], cents[[p for p in peers if p != region]]))
        return out


@dataclass(frozen=True)
class Scores:
    """What both stages made of one expression on one view (indices are region indices)."""

    stage1: tuple[int, ...]  # relevant regions after stage 1, best first
    s_score: np.ndarray  # (N,) stage-1 log-score per region: -CE sum + METEOR_WEIGHT * METEOR
    candidates: tuple[int, ...]  # the final candidate regions, best first
    posterior: dict[int, float]  # region -> probability over the candidates
    stage1_posterior: dict[int, float]  # region -> probability from stage 1 alone
    used_stage2: bool


class TwoStage:
    """The networks and the vocabulary, with the temperatures that calibrate the posterior."""

    def __init__(self, s_model: SLSTM, r_model: RLSTM, vocab: Vocab, temperature: float = 1.0,
                 temperature_relational: float | None = None) -> None:
        self.s_model, self.r_model, self.vocab, self.temperature = s_model.eval(), r_model.eval(), vocab, temperature
        self.temperature_relational = temperature if temperature_relational is None else temperature_relational
        vague = [vocab.words.index(w) for w in ("one",) if w in vocab]
        self.banned = (vocab.pad, vocab.bos, vocab.unk, *vague)  # captions name the object
        # S-LSTM's captions become clarifying questions: "the blue mug", not "the mug which is blue".
        wordy = [vocab.words.index(w) for w in ("coloured", "which", "is") if w in vocab]
        self.s_banned = (*self.banned, *wordy)

    @torch.no_grad()
    def encode(self, rgb: np.ndarray, boxes: list[tuple[int, int, int, int]],
               geometry: np.ndarray | None = None) -> EncodedView:
        """Crop, encode and caption every region of an image in one pass.

        `geometry` (N, GEOM_DIM) is the regions' depth geometry (geometry.region_geometry);
        without it (an RGB-only image) those slots are zero and sizes are read off the crop alone.
        """
        h, w = rgb.shape[:2]
        crops = to_tensor(np.stack([crop_region(rgb, b) for b in boxes])) if boxes else torch.zeros(0, 3, 32, 32)
        nb = torch.tensor([normalised_box(b, w, h) for b in boxes], dtype=torch.float32).reshape(-1, 5)
        geo = np.zeros((len(boxes), GEOM_DIM), np.float32) if geometry is None else np.asarray(geometry, np.float32)
        layout = torch.cat([nb, torch.from_numpy(geo).reshape(-1, GEOM_DIM)], dim=1)
        r_feats = self.r_model.features(crops, layout)
        shared = self.r_model.encoder is self.s_model.encoder  # one CNN pass serves both
        s_feats = self.s_model.self_view(r_feats) if shared else self.s_model.features(crops, layout)
        image_layout = torch.tensor([WHOLE_IMAGE_BOX + (0.0,) * GEOM_DIM])
        r_image = self.r_model.features(to_tensor(whole_image(rgb)[None]), image_layout)
        captions = self.s_model.caption(s_feats, banned=self.s_banned) if boxes else torch.zeros(0, 1, dtype=torch.long)
        words = tuple(tuple(self.vocab.decode(row.tolist()).split()) for row in captions)
        return EncodedView(tuple(boxes), s_feats, r_feats, r_image, words, None if geometry is None else geo)

    def encode_render(self, render, proposals) -> EncodedView:
        """`encode` of a world.camera Render and its proposals, with their depth geometry."""
        from grounders.neural.geometry import region_geometry

        return self.encode(render.rgb, [p.box for p in proposals], region_geometry(render, proposals))

    def _tokens(self, text: str, rows: int) -> torch.Tensor:
        return torch.tensor(self.vocab.encode(text), dtype=torch.long).unsqueeze(0).expand(rows, -1)  # (rows, T)

    def _posterior(self, log_scores: dict[int, float], temperature: float) -> dict[int, float]:
        keys = list(log_scores)
        z = np.array([log_scores[k] for k in keys]) / temperature
        p = np.exp(z - z.max())
        p /= p.sum()
        return {k: float(v) for k, v in zip(keys, p)}

    @torch.no_grad()
    def stage1(self, view: EncodedView, self_text: str) -> tuple[list[int], np.ndarray]:
        """Relevant regions for the self-referential text, and each region's log-score.

        The log-score adds METEOR (weighted, in nats) to the log-likelihood, so a paraphrase
        the LSTM never saw ("the duck that is green") still counts its matching words. Regions
        whose caption is word for word a relevant region's caption stay with it: stage 1 cannot
        tell them apart, so stage 2 must.
        """
        n = len(view.boxes)
        total, mean = self.s_model.nll(view.s_feats, self._tokens(self_text, n))
        words = self_text.split()
        met = np.array([meteor(words, list(c)) for c in view.s_captions])
        ce = mean.numpy()
        kept = relevant(ce, met, cap=len(view.boxes))
        captions = {view.s_captions[i] for i in kept}
        score = -total.numpy() + METEOR_WEIGHT * met
        best = kept[0]
        # K-means splits min-max-normalised points even when they differ by noise ("the block"
        # among four blocks); regions within the tolerance of the best are as relevant as it.
        close = [i for i in range(n) if ce[i] <= ce[best] + CE_TOLERANCE and met[i] >= met[best] - METEOR_TOLERANCE]
        twins = [i for i in range(n) if view.s_captions[i] in captions]
        return sorted(set(kept) | set(twins) | set(close), key=lambda i: -score[i])[:CAP], score

    @torch.no_grad()
    def stage2(self, view: EncodedView, text: str, candidates: list[int]) -> tuple[list[int], dict[int, float]]:
        """Noisy-OR over contexts for each candidate, and the candidates the pair clustering keeps."""
        n = len(view.boxes)
        pairs = [(c, ctx) for c in candidates for ctx in [*range(n), -1] if ctx != c]
        f = view.r_feats[[c for c, _ in pairs]]  # (P, D)
        images = {c: view.image_context(c, candidates) for c in candidates}  # -1: the image, c among the rest
        fc = torch.cat([images[c] if ctx < 0 else view.r_feats[ctx:ctx + 1] for c, ctx in pairs])  # (P, D)
        vec = self.r_model.pair(f, fc)
        total, mean = self.r_model.nll(vec, self._tokens(text, len(pairs)))
        p_pair = torch.exp(-total).numpy()
        noisy_or = {c: 1.0 - float(np.prod([1.0 - p for (cc, _), p in zip(pairs, p_pair) if cc == c]))
                    for c in candidates}
        captions = self.r_model.caption(vec, banned=self.banned)
        words = text.split()
        met = np.array([meteor(words, self.vocab.decode(row.tolist()).split()) for row in captions])
        top = relevant(mean.numpy(), met, cap=len(pairs))
        kept = list(dict.fromkeys(pairs[i][0] for i in top))
        return kept, noisy_or

    def ground(self, view: EncodedView, text: str, self_text: str, relational: bool) -> Scores:
        """Both stages; stage 2 only for a relational expression with more than one candidate."""
        stage1, s_score = self.stage1(view, self_text)
        s_post = self._posterior({i: float(s_score[i]) for i in stage1}, self.temperature)
        if relational and len(stage1) > 1:
            kept, noisy_or = self.stage2(view, text, stage1)
            log_scores = {c: float(np.log(max(noisy_or[c], 1e-30))) for c in stage1}
            posterior = self._posterior(log_scores, self.temperature_relational)
            best = max(stage1, key=posterior.__getitem__)  # the answer even if its pairs clustered low
            candidates = sorted(set(kept) | {best}, key=lambda c: -posterior[c])
            used = True
        else:
            posterior = s_post
            candidates, used = sorted(stage1, key=lambda c: -posterior[c]), False
        best = posterior[candidates[0]]
        candidates = [c for c in candidates if posterior[c] >= KEEP_RATIO * best]
        return Scores(tuple(stage1), s_score, tuple(candidates), posterior, s_post, used)


__all__ = ["EncodedView", "Scores", "TwoStage", "KEEP_RATIO"]

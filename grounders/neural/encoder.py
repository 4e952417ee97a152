"""The region encoder (a small CNN over the crop plus the normalised box) and the LSTM captioner.

INGRESS feeds each region's 4096-d DenseCap feature to an LSTM; at our scale a three-layer
CNN over a 32x32 crop does the job, concatenated with the box as the paper encodes it,
`[x1/W, y1/H, x2/W, y2/H, wh/WH]` (section 4.3), and with the region's size and place in
metres from the depth image (grounders/neural/geometry.py): the crop is resized, so
without them "the small block" and "the medium block" look alike. The captioner is shared by S-LSTM and
R-LSTM: the conditioning vector is fed at every step beside the word embedding, which a
small LSTM learns far faster than a vector given only at the first step.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import torch
from torch import nn

from grounders.neural.geometry import GEOM_DIM
from world.scene import COLORS, KINDS, SIZES

CROP = 32  # crop side in pixels
BOX_DIM = 5
LAYOUT_DIM = BOX_DIM + GEOM_DIM  # the box, then the depth geometry
WHOLE_IMAGE_BOX = (0.0, 0.0, 1.0, 1.0, 1.0)  # the "whole image" context region (Mao et al. 2016)
N_COLORS, N_KINDS, N_SIZES = len(COLORS), len(KINDS), len(SIZES)


@dataclass(frozen=True)
class ModelConfig:
    """Sizes of the encoder and captioner; saved beside the weights."""

    n_vocab: int
    d_cnn: int = 96
    d_embed: int = 64
    d_hidden: int = 96
    max_len: int = 14  # longest generated caption, words
    d_layout: int = LAYOUT_DIM  # box and depth geometry appended to the CNN feature


def normalised_box(box: tuple[int, int, int, int], width: int, height: int) -> tuple[float, ...]:
    """`[x1/W, y1/H, x2/W, y2/H, wh/WH]` for a pixel box."""
    x1, y1, x2, y2 = box
    return (x1 / width, y1 / height, x2 / width, y2 / height, (x2 - x1) * (y2 - y1) / (width * height))


def crop_region(rgb: np.ndarray, box: tuple[int, int, int, int], pad: float = 0.15) -> np.ndarray:
    """A (CROP, CROP, 3) uint8 crop of `box` with a margin, square, edge-padded where it leaves the image."""
    import cv2

    x1, y1, x2, y2 = box
    side = max(x2 - x1, y2 - y1) * (1 + 2 * pad) + 2
    cx, cy = (x1 + x2) / 2, (y1 + y2) / 2
    h, w = rgb.shape[:2]
    a, b = int(round(cx - side / 2)), int(round(cy - side / 2))
    s = max(2, int(round(side)))
    padded = cv2.copyMakeBorder(rgb, s, s, s, s, cv2.BORDER_REPLICATE)
    patch = padded[b + s:b + 2 * s, a + s:a + 2 * s]
    return cv2.resize(patch, (CROP, CROP), interpolation=cv2.INTER_AREA)


def whole_image(rgb: np.ndarray) -> np.ndarray:
    """The whole view squeezed to (CROP, CROP, 3): the context feature of 'the leftmost cup'."""
    import cv2

    return cv2.resize(rgb, (CROP, CROP), interpolation=cv2.INTER_AREA)


def to_tensor(crops: np.ndarray) -> torch.Tensor:
    """(N, CROP, CROP, 3) uint8 -> (N, 3, CROP, CROP) float in [0, 1]."""
    return torch.from_numpy(np.ascontiguousarray(crops)).permute(0, 3, 1, 2).float().div_(255.0)


class RegionEncoder(nn.Module):
    """crop (B, 3, 32, 32), layout (B, d_layout) -> f (B, d_cnn + d_layout).

    The layout is the normalised box followed by the depth geometry (geometry.py).
    """

    def __init__(self, d_cnn: int, d_layout: int = LAYOUT_DIM) -> None:
        super().__init__()
        self.cnn = nn.Sequential(
            nn.Conv2d(3, 16, 3, padding=1), nn.BatchNorm2d(16), nn.ReLU(), nn.MaxPool2d(2),  # (B, 16, 16, 16)
            nn.Conv2d(16, 32, 3, padding=1), nn.BatchNorm2d(32), nn.ReLU(), nn.MaxPool2d(2),  # (B, 32, 8, 8)
            nn.Conv2d(32, 64, 3, padding=1), nn.BatchNorm2d(64), nn.ReLU(), nn.AdaptiveAvgPool2d(2),  # (B, 64, 2, 2)
            nn.Flatten(), nn.Linear(256, d_cnn), nn.ReLU(),
        )
        self.d_cnn, self.d_layout = d_cnn, d_layout
        self.d_out = d_cnn + d_layout
        # Auxiliary attribute heads (training only): a direct signal that makes the features
        # tell colours, kinds and sizes apart within a few hundred steps on a busy CPU.
        self.attributes = nn.Sequential(nn.Linear(self.d_out, 64), nn.ReLU(),
                                        nn.Linear(64, N_COLORS + N_KINDS + N_SIZES))  # size needs the geometry

    def with_attributes(self, crops: torch.Tensor, layout: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """f (B, d_out) and the attribute logits (B, colours + kinds + sizes) from one CNN pass."""
        f = torch.cat([self.cnn(crops), layout], dim=1)
        return f, self.attributes(f)

    def forward(self, crops: torch.Tensor, layout: torch.Tensor) -> torch.Tensor:
        return torch.cat([self.cnn(crops), layout], dim=1)  # (B, d_cnn + d_layout)


class Captioner(nn.Module):
    """An LSTM language model conditioned on a vector: p(w_t | w_<t, v).

    v sets the initial state and is added (projected) to every word embedding, so the
    LSTM's input stays d_embed wide: cheap enough to train on a shared CPU.
    """

    def __init__(self, n_vocab: int, d_cond: int, d_embed: int, d_hidden: int) -> None:
        super().__init__()
        self.embed = nn.Embedding(n_vocab, d_embed, padding_idx=0)
        self.cond = nn.Linear(d_cond, d_embed)
        self.init = nn.Linear(d_cond, 2 * d_hidden)
        self.lstm = nn.LSTM(d_embed, d_hidden, batch_first=True)
        self.out = nn.Linear(d_hidden, n_vocab)

    def _state(self, v: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        h, c = torch.tanh(self.init(v)).chunk(2, dim=1)  # (B, H) each
        return h.unsqueeze(0).contiguous(), c.unsqueeze(0).contiguous()

    def forward(self, v: torch.Tensor, tokens_in: torch.Tensor) -> torch.Tensor:
        """v (B, d_cond), tokens_in (B, T) starting with <bos> -> logits (B, T, V)."""
        x = self.embed(tokens_in) + self.cond(v).unsqueeze(1)  # (B, T, E)
        y, _ = self.lstm(x, self._state(v))  # (B, T, H)
        return self.out(y)  # (B, T, V)

    @torch.no_grad()
    def greedy(self, v: torch.Tensor, bos: int, eos: int, max_len: int, banned: tuple[int, ...] = ()) -> torch.Tensor:
        """Argmax decoding for every row at once -> (B, max_len) word indices (eos-padded).

        `banned` words are never chosen (padding, <bos>, <unk>, and the vague "one").
        """
        batch = v.shape[0]
        cond = self.cond(v).unsqueeze(1)  # (B, 1, E)
        state = self._state(v)
        word = torch.full((batch, 1), bos, dtype=torch.long)
        out = torch.full((batch, max_len), eos, dtype=torch.long)
        done = torch.zeros(batch, dtype=torch.bool)
        for t in range(max_len):
            y, state = self.lstm(self.embed(word) + cond, state)  # (B, 1, H)
            logits = self.out(y)  # (B, 1, V)
            if banned:
                logits[:, :, list(banned)] = float("-inf")
            word = logits.argmax(dim=2)  # (B, 1)
            out[:, t] = torch.where(done, torch.full_like(word[:, 0], eos), word[:, 0])
            done |= word[:, 0] == eos
            if bool(done.all()):
                break
        return out


def shift_right(tokens: torch.Tensor, bos: int) -> torch.Tensor:
    """Teacher forcing input: (B, T) targets -> (B, T) inputs starting with <bos>."""
    return torch.cat([torch.full_like(tokens[:, :1], bos), tokens[:, :-1]], dim=1)


def sequence_nll(logits: torch.Tensor, targets: torch.Tensor, pad: int = 0) -> tuple[torch.Tensor, torch.Tensor]:
    """Per-row (sum, mean) negative log-likelihood of `targets` (B, T) under `logits` (B, T, V)."""
    logp = torch.log_softmax(logits, dim=2)
    nll = -logp.gather(2, targets.unsqueeze(2)).squeeze(2)  # (B, T)
    mask = (targets != pad).float()
    total = (nll * mask).sum(dim=1)  # (B,)
    return total, total / mask.sum(dim=1).clamp(min=1.0)


__all__ = ["CROP", "BOX_DIM", "LAYOUT_DIM", "WHOLE_IMAGE_BOX", "ModelConfig", "normalised_box", "crop_region", "whole_image",
           "to_tensor", "RegionEncoder", "Captioner", "shift_right", "sequence_nll"]

"""S-LSTM: generates a self-referential expression ("the blue cup") from one image region.

INGRESS section 4.1: f = encoder(region); S = LSTM(f) a sequence of word distributions;
grounding scores a region by the average cross-entropy of the input expression under S
(teacher forcing) and by METEOR of S's argmax caption against the expression.
"""

from __future__ import annotations

import torch
from torch import nn

from grounders.neural.encoder import Captioner, ModelConfig, RegionEncoder, sequence_nll, shift_right
from grounders.neural.geometry import CENTROID_DIM


class SLSTM(nn.Module):
    """region (crop, box) -> p(expression)."""

    def __init__(self, config: ModelConfig) -> None:
        super().__init__()
        self.config = config
        self.encoder = RegionEncoder(config.d_cnn, config.d_layout)
        self.captioner = Captioner(config.n_vocab, self.encoder.d_out, config.d_embed, config.d_hidden)

    def features(self, crops: torch.Tensor, boxes: torch.Tensor) -> torch.Tensor:
        """crops (B, 3, 32, 32), layouts (B, d_layout) -> f (B, d_cnn + d_layout), centroid zeroed."""
        return self.self_view(self.encoder(crops, boxes))

    @staticmethod
    def self_view(f: torch.Tensor) -> torch.Tensor:
        """The shared features without the region's place (the last CENTROID_DIM slots, geometry.py).

        A self-referential expression says what the object is, not where it stands: with the
        centroid, S-LSTM learns where objects tend to be, and two identical mugs stop being
        equally likely for "the red mug", so the dialog would not ask which one.
        """
        return torch.cat([f[:, :-CENTROID_DIM], torch.zeros_like(f[:, -CENTROID_DIM:])], dim=1)

    def nll(self, f: torch.Tensor, tokens: torch.Tensor, bos: int = 1) -> tuple[torch.Tensor, torch.Tensor]:
        """Per-row (sum, mean) cross-entropy of `tokens` (B, T, ending with <eos>) given f (B, D)."""
        logits = self.captioner(f, shift_right(tokens, bos))  # (B, T, V)
        return sequence_nll(logits, tokens)

    def caption(self, f: torch.Tensor, bos: int = 1, eos: int = 2, banned: tuple[int, ...] = ()) -> torch.Tensor:
        """Greedy captions (B, max_len) for every region at once."""
        return self.captioner.greedy(f, bos, eos, self.config.max_len, banned)


__all__ = ["SLSTM"]

"""R-LSTM: generates a relational expression from a (referred region, context region) pair.

INGRESS section 4.3: the input is `[f, b, f_c, b_c]`, the referred and context features
with their normalised boxes; the context may be another region or the whole image
(box [0, 0, 1, 1, 1]). p(E | R, R_c) is the expression's likelihood under the LSTM.
"""

from __future__ import annotations

import torch
from torch import nn

from grounders.neural.encoder import Captioner, ModelConfig, RegionEncoder, sequence_nll, shift_right


class RLSTM(nn.Module):
    """(region, context) -> p(expression)."""

    def __init__(self, config: ModelConfig, encoder: RegionEncoder | None = None) -> None:
        super().__init__()
        self.config = config
        # INGRESS feeds both LSTMs the same region features; pass S-LSTM's encoder to share it.
        self.encoder = encoder if encoder is not None else RegionEncoder(config.d_cnn, config.d_layout)
        self.captioner = Captioner(config.n_vocab, 2 * self.encoder.d_out, config.d_embed, config.d_hidden)

    def features(self, crops: torch.Tensor, boxes: torch.Tensor) -> torch.Tensor:
        """Encode regions (and whole images, with the whole-image box) once: (B, D)."""
        return self.encoder(crops, boxes)

    @staticmethod
    def pair(f: torch.Tensor, f_context: torch.Tensor) -> torch.Tensor:
        """[f, b, f_c, b_c] (B, 2D) from encoded referred (B, D) and context (B, D) regions."""
        return torch.cat([f, f_context], dim=1)

    def nll(self, pairs: torch.Tensor, tokens: torch.Tensor, bos: int = 1) -> tuple[torch.Tensor, torch.Tensor]:
        """Per-row (sum, mean) cross-entropy of `tokens` (B, T) given pair vectors (B, 2D)."""
        logits = self.captioner(pairs, shift_right(tokens, bos))  # (B, T, V)
        return sequence_nll(logits, tokens)

    def caption(self, pairs: torch.Tensor, bos: int = 1, eos: int = 2, banned: tuple[int, ...] = ()) -> torch.Tensor:
        """Greedy relational captions (B, max_len) for every pair at once."""
        return self.captioner.greedy(pairs, bos, eos, self.config.max_len, banned)


__all__ = ["RLSTM"]

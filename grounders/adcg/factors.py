"""Log-linear factors (paper eq. 3): p(phi = 1 | gamma, lambda, children, world) = sigmoid(w . f).

One weight per feature name, shared by every factor (the names carry the factor's prefix).
Weights load from and save to readable JSON: `{"weights": {"o:color_match": 3.1, ...}, ...}`.
Inference is plain Python over sparse feature dicts, so grounding never imports torch.

Errors:
    GrounderError   a weights file that is missing, unreadable, not the one the manifest
                    hashed, or holds a NaN; the message names the file and the command
                    that rebuilds it.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

from grounders.base import GrounderError
from grounders.integrity import check_finite, check_manifest, read_weights

TRAIN_COMMAND = "python -m grounders.adcg.train"


class Factors:
    """Scores feature dicts with one weight vector."""

    def __init__(self, weights: dict[str, float], calibration: tuple[float, ...] | None = None) -> None:
        self.weights = dict(weights)
        self.calibration = calibration  # Platt (a1, a2, b) for Grounding.confidence; see calibrate.py

    def logit(self, features: dict[str, float]) -> float:
        w = self.weights
        return sum(w.get(k, 0.0) * v for k, v in features.items())

    def prob(self, features: dict[str, float]) -> float:
        """p(phi = 1 | features), the correspondence probability."""
        z = self.logit(features)
        if z >= 0:
            return 1.0 / (1.0 + math.exp(-z))
        e = math.exp(z)
        return e / (1.0 + e)

    @classmethod
    def load(cls, path: str | Path) -> Factors:
        """Factors from a weights file, hash-checked against the manifest beside it."""
        path = Path(path)
        data = read_weights(path, TRAIN_COMMAND, "ADCG weights")
        check_manifest(path.parent, {path.name: data}, TRAIN_COMMAND)
        return cls.from_bytes(data, path)

    @classmethod
    def from_bytes(cls, raw: bytes, path: Path) -> Factors:
        """Factors from the bytes of `path`; GrounderError for bad JSON or a non-finite number."""
        try:
            data = json.loads(raw.decode("utf-8"))
            weights = {str(k): float(v) for k, v in data["weights"].items()}
            cal = data.get("calibration")
            calibration = tuple(float(v) for v in cal) if cal else None
        except (ValueError, KeyError, TypeError, AttributeError) as exc:
            raise GrounderError(f"ADCG weights {path} are unreadable ({str(exc)[:120]}); "
                                f"rebuild them with `{TRAIN_COMMAND}`") from None
        check_finite(weights.items(), path, TRAIN_COMMAND)  # NaN would pick without asking
        check_finite((("calibration", v) for v in calibration or ()), path, TRAIN_COMMAND)
        return cls(weights, calibration)


__all__ = ["Factors", "TRAIN_COMMAND"]

"""The crowded scenario set, pre-registered (issue 16): where planning questions can pay.

Written down before it was first run; not to be changed after (README, "Clarification"):

- `N_CROWDED = 600` scenarios, seeds `random.Random(f"crowded-v1-{base_seed}-{index}")`, base seed 0.
- Scenario i has `4 + i % 5` objects (4..8, as many of each) of one kind drawn from
  `CROWDED_KINDS`, in two rows 0.16 m apart (robot x 0.45 / 0.61), columns 0.15 m apart, each
  jittered by up to 2 cm, plus a bowl and a duck at the front corners as landmarks. The user
  stands front / behind / left / right (drawn).
- Colours: 2 (4-5 objects) or 3 (6-8 objects) drawn from red / green / blue / yellow, each
  used by at least two objects; sizes small / large, each used by at least two. So no single
  colour or size names one object, and a row or side holds several.
- The instruction: "pick up the <kind>" or, half the time, "pick up the <target's colour>
  <kind>" (still at least two); the grounder's own probabilities for it are the prior.
- The user (`CROWDED_USER`): yes / no, truthful 90% of the time; half of its truthful no's
  add a partial correction: one attribute of the target that several candidates share
  ("no, the red one" among three red) or a position that holds for several ("no, the one on
  the left", the target among the leftmost within 4 cm). The generic baseline gets yes/no.
- The policies plan with the user's truthfulness (`CROWDED_CONFIG`: 0.9); rewards +10/-10/-1.
- Unambiguous episodes (for the success target): the same scene and target, the instruction
  naming the target's colour and size when no other object has both, else the bowl.
"""

from __future__ import annotations

import random
from dataclasses import dataclass, replace

from chatbot.clarify.belief import BeliefConfig
from chatbot.clarify.session import ClarifyConfig
from world.scene import USER_POSITIONS, Scene, SceneError, SceneObject, check_layout

N_CROWDED = 600
CROWDED_KINDS = ("mug", "block", "ball", "can")
CROWDED_COLORS = ("red", "green", "blue", "yellow")
ROW_X = (0.45, 0.61)
COLUMN_STEP = 0.15
JITTER = 0.02
LANDMARKS = (("bowl", "white", (0.33, 0.28)), ("duck", "yellow", (0.33, -0.28)))
CROWDED_CONFIG = ClarifyConfig(belief=BeliefConfig(truthful=0.9))


@dataclass(frozen=True)
class Crowded:
    """One crowded scenario: the scene, the instruction, the target and the unambiguous instruction."""

    scene: Scene
    kind: str
    instruction: str
    target: int
    unambiguous: str
    unambiguous_target: int


def _split(n: int, parts: int, rng: random.Random) -> list[int]:
    """`n` into `parts` counts of at least 2 each, at random."""
    counts = [2] * parts
    for _ in range(n - 2 * parts):
        counts[rng.randrange(parts)] += 1
    return counts


def _values(n: int, choices: tuple[str, ...], parts: int, rng: random.Random) -> list[str]:
    picked = rng.sample(choices, parts)
    out = [v for v, c in zip(picked, _split(n, parts, rng)) for _ in range(c)]
    rng.shuffle(out)
    return out


def crowded_scenario(index: int, base_seed: int = 0) -> Crowded:
    """Scenario `index` of the crowded set (module docstring)."""
    rng = random.Random(f"crowded-v1-{base_seed}-{index}")
    n = 4 + index % 5
    kind = rng.choice(CROWDED_KINDS)
    user = rng.choice(USER_POSITIONS)
    colors = _values(n, CROWDED_COLORS, 2 if n <= 5 else 3, rng)
    sizes = _values(n, ("small", "large"), 2, rng)
    per_row = (n + 1) // 2
    for _attempt in range(100):
        objects = []
        for k in range(n):
            row, col = divmod(k, per_row)
            y = (col - (per_row - 1) / 2) * COLUMN_STEP
            objects.append(SceneObject(k + 1, kind, colors[k], (ROW_X[row] + rng.uniform(-JITTER, JITTER),
                                                                 y + rng.uniform(-JITTER, JITTER), 0.0), sizes[k]))
        for j, (lk, lc, (x, y)) in enumerate(LANDMARKS):
            objects.append(SceneObject(n + 1 + j, lk, lc, (x, y, 0.0), "medium"))
        objects = [replace(o, position=(o.position[0], o.position[1], o.height / 2)) for o in objects]
        try:
            check_layout(tuple(objects), f"crowded scenario {index}")
            break
        except SceneError:
            continue
    else:
        raise RuntimeError(f"crowded scenario {index}: no layout without overlaps in 100 tries")
    scene = Scene(tuple(objects), user=user, name=f"crowded-{index}")
    alike = [o for o in objects if o.kind == kind]
    target = rng.choice(alike)
    instruction = f"pick up the {kind}" if rng.random() < 0.5 else f"pick up the {target.color} {kind}"
    twins = [o for o in alike if o.color == target.color and o.size == target.size]
    if len(twins) == 1:
        return Crowded(scene, kind, instruction, target.id, f"pick up the {target.size} {target.color} {kind}", target.id)
    return Crowded(scene, kind, instruction, target.id, "pick up the bowl", n + 1)


__all__ = ["N_CROWDED", "CROWDED_CONFIG", "CROWDED_KINDS", "Crowded", "crowded_scenario"]

version: 1
description: >
  The heuristic policy (INGRESS 5.1): self-referential questions when informative, a
  corrective description re-grounds.
scene: {file: scenes/blocks_six.json}
grounder: adcg
policy: heuristic
turns:
  - user: pick up the red block
    expect: {asks: true}
  - user: the small one
    expect: {picks: 3}

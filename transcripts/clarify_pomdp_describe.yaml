version: 1
description: >
  POMDP clarification over three mugs: it asks; a description answer ("the one on the
  left": the user's left, -y for a user in front) settles it.
scene: {file: scenes/mugs.json}
grounder: adcg
policy: pomdp
turns:
  - user: pick up the mug
    expect: {asks: true}
  - user: the one on the left
    expect: {picks: 3}

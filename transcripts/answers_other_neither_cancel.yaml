version: 1
description: >
  Answer kinds: "neither" ends the question, "cancel" drops it with nothing moved, and
  "the other one" after a pick puts the wrong one back and takes the other.
scene: {file: scenes/kitchen.json}
grounder: auto
policy: pomdp
turns:
  - user: pick up the mug
    expect: {asks: true}
  - user: neither
    expect: {refuses: true}
  - user: pick up the mug
    expect: {asks: true}
  - user: cancel
    expect: {says: "never mind"}
  - user: pick up the red mug
    expect: {picks: 1}
  - user: no, the other one
    expect: {picks: 2, says: "put the medium red mug (1) back"}

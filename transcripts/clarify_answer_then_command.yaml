version: 1
description: >
  An answer to a clarification that carries a further command: the answer settles the
  question and the rest runs as the next command; "it" in that command is the object the
  answer chose ("the one at the back, and then put the yellow block on it").
scene: {file: scenes/two_rows.json}
grounder: auto
policy: pomdp
turns:
  - user: put the red block on the green block
    expect: {asks: true}
  - user: the one at the back, and then put the yellow block on it
    expect: {picks: [4, 3], after: {rests_on: [[4, 6], [3, 4]], held: null}}
  - user: pick up the blue block
    expect: {asks: true}
  - user: the near one and stack it on the yellow block
    expect: {picks: 1, after: {rests_on: [[1, 3]], held: null}}

version: 1
description: >
  "pick up both ..." / "pick up the two ..." when the hand holds one at a time: the robot says
  so and asks where they go, moving nothing; a bare destination next ("in the bowl") moves
  them there one by one. "both" as the answer to a pick question does the same, and "pick up
  the X blocks and put them in the bowl" just moves them.
scene: {file: scenes/two_rows.json}
grounder: auto
policy: pomdp
turns:
  - user: pick up both blue blocks
    expect: {refuses: true, says: "one thing at a time", after: {unmoved: [1, 5], held: null}}
  - user: in the bowl
    expect: {picks: [1, 5], after: {rests_on: [[1, 7], [5, 7]], held: null}}
  - user: pick up the red block
    expect: {asks: true}
  - user: both
    expect: {says: "Where should I put them", after: {unmoved: [2, 4], held: null}}
  - user: next to the duck
    expect: {picks: [2, 4], after: {next_to: [[2, 8], [4, 8]], held: null}}

version: 1
description: >
  "on top" / "on the tower" in a later step of the plan that builds the tower is that tower's
  top, though no tower stands yet when the plan is grounded.
scene: {file: scenes/two_rows.json}
grounder: auto
policy: pomdp
turns:
  - user: stack the blue blocks, then put the yellow block on top
    expect: {picks: [5, 3], after: {rests_on: [[5, 1], [3, 5]], held: null}}
  - user: undo
    expect: {says: "Undone the whole command (2 moves)", after: {unmoved: [1, 3, 5]}}
  - user: make a tower of the red blocks and put the green block on the tower
    expect: {picks: [4, 6], after: {rests_on: [[4, 2], [6, 4]], held: null}}

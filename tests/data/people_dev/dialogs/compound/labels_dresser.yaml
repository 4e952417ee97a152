version: 1
description: "Voice: fussy shop-window dresser arranging a display. Swap labelled blocks, row end as destination, hand-over, mug then ball into it, closest question."
scene: {file: scenes/labels_left.json}
grounder: auto
policy: pomdp
turns:
  - user: Swap blocks 1 and 5 for me, darling.
    expect: {after: {left_of: [[5, 2]], right_of: [[1, 4]], on_table: [1, 5], unmoved: [2, 3, 4]}}
  - user: And the little A block goes at the left end of the row.
    expect: {places: {object: 9, near: [0.71, 0.0]}, after: {left_of: [[9, 5]], on_table: [9]}}
  - user: Give me the yellow ball.
    expect: {after: {in_front_of: [[8, 3]], moved: [8]}}
  - user: Now put the mug next to the bowl, and then drop the ball in the mug.
    expect: {after: {next_to: [[7, 6]], rests_on: [[8, 7]], unmoved: [6]}}
  - user: Which number block is nearest the bowl?
    expect: {says: "3"}

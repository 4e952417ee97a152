version: 1
description: "Voice: grandmother, gentle and wordy. One ball to one bowl and the rest to the other, which-bowl question, both mugs next to the duck, where-is, put it back."
scene: {file: scenes/tabletop_right.json}
grounder: auto
policy: pomdp
turns:
  - user: Put the red ball in the blue bowl for me, dear, and the rest of the balls in the white one.
    expect: {after: {rests_on: [[3, 2], [4, 1], [5, 1]], unmoved: [1, 2, 6, 7, 8, 9]}}
  - user: Which bowl has more balls in it now?
    expect: {says: "white"}
  - user: Now would you pop both of the mugs down next to the duck?
    expect: {after: {next_to: [[6, 8], [7, 8]], on_table: [6, 7], unmoved: [8, 9, 1, 2]}}
  - user: Where has the yellow ball got to?
    expect: {says: "bowl"}
  - user: Oh, and put the red ball back where it was, would you.
    expect: {after: {unmoved: [3], on_table: [3]}}

version: 1
description: "Voice: precise lab tech. Both reds behind the blue, swap large green and yellow, stack and undo, then another stack."
scene: {file: scenes/blocks_right.json}
grounder: auto
policy: pomdp
turns:
  - user: Put both red blocks behind the blue one.
    expect: {after: {behind: [[4, 5], [6, 5]], on_table: [4, 6], unmoved: [1, 2, 3, 5, 7, 8]}}
  - user: Swap the large green block with the yellow block.
    expect: {after: {in_front_of: [[7, 3]], left_of: [[3, 7]], on_table: [3, 7], moved: [3, 7]}}
  - user: Then put the small green one on the yellow.
    expect: {after: {rests_on: [[1, 7]]}}
  - user: Undo.
    expect: {after: {unmoved: [1], on_table: [1]}}
  - user: Medium green on the blue, please.
    expect: {after: {rests_on: [[2, 5]], unmoved: [1, 5]}}

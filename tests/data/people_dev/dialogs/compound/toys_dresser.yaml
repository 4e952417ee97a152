version: 1
description: "Voice: shop-window dresser. Swaps duck and teddy, balls into mugs, asks what's in a mug, moves a ball and puts it back."
scene: {file: scenes/tabletop_right.json}
grounder: auto
policy: pomdp
turns:
  - user: swap the duck and the teddy around
    expect: {after: {right_of: [[9, 8]], in_front_of: [[9, 8]], on_table: [8, 9], moved: [8, 9], unmoved: [1, 2, 6, 7]}}
  - user: yellow ball in the red mug, red ball in the white mug
    expect: {after: {rests_on: [[5, 6], [3, 7]], unmoved: [4, 6, 7]}}
  - user: remind me, what's in the red mug?
    expect: {says: "yellow"}
  - user: put the green ball next to the duck
    expect: {after: {next_to: [[4, 8]], on_table: [4], moved: [4]}}
  - user: hmm no, put the green one back
    expect: {after: {unmoved: [4], on_table: [4]}}

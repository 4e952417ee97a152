version: 1
description: "Voice: parent tidying up with a small child (talks to the child too). Every ball into a bowl, duck into the other, teddy between the mugs, count, mug to where the teddy was."
scene: {file: scenes/tabletop_right.json}
grounder: auto
policy: pomdp
turns:
  - user: ok Mia, tidy-up time. robot, put every ball in the white bowl
    expect: {after: {rests_on: [[3, 1], [4, 1], [5, 1]], unmoved: [1, 2, 6, 7, 8, 9]}}
  - user: and the duck goes in the blue bowl please
    expect: {after: {rests_on: [[8, 2]]}}
  - user: now sit the teddy in between the two mugs
    expect: {after: {next_to: [[9, 6], [9, 7]], on_table: [9], unmoved: [6, 7]}}
  - user: how many balls are in the white bowl, can you tell Mia?
    expect: {says: "3"}
  - user: great, now put the red mug where the teddy was before
    expect: {places: {object: 6, near: [0.40, -0.05]}, after: {on_table: [6], unmoved: [7]}}

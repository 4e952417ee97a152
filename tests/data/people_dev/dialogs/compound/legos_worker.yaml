version: 1
description: "terse worker at the robot's right side: quantified moves, stacking on a lego stack, count, put back, swap"
scene: {file: scenes/legos.json}
grounder: auto
policy: pomdp
turns:
  - user: both red legos next to the teddy
    expect: {after: {next_to: [[1, 8], [2, 8]], unmoved: [8]}}
  - user: blue lego onto the green stack, then yellow on top of that
    expect: {after: {rests_on: [[3, 6], [4, 3]], unmoved: [5, 6]}}
  - user: how many legos in that stack now
    expect: {says: "4"}
  - user: put yellow and blue back where they were
    expect: {after: {unmoved: [3, 4], on_table: [3, 4]}}
  - user: swap the mug and the teddy
    expect: {after: {moved: [7, 8], right_of: [[8, 7]]}}

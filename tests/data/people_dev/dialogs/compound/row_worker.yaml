version: 1
description: "warehouse worker at the robot's left side, a row of blocks: counts, stacking, row end, swap"
scene: {file: scenes/row.json}
grounder: auto
policy: pomdp
turns:
  - user: how many blocks left of the purple one in the row
    expect: {says: "2"}
  - user: yellow nearest me on the green block, other yellow on top of it
    expect: {after: {rests_on: [[5, 4], [6, 5]]}}
  - user: black block at the right end of the row
    expect: {after: {right_of: [[7, 4]], next_to: [[7, 4]], on_table: [7]}}
  - user: put it back
    expect: {after: {unmoved: [7]}}
  - user: swap the red one and the purple one
    expect: {after: {moved: [1, 3], left_of: [[3, 2]], right_of: [[1, 2]], unmoved: [2]}}
  - user: whats on top of the green one
    expect: {says: "yellow"}
  - user: orange block on the blue one, black on the orange, then hand me the top yellow
    expect: {after: {rests_on: [[8, 2], [7, 8]], on_table: [6], in_front_of: [[6, 4]], held: null}}

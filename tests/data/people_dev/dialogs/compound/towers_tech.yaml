version: 1
description: "Voice: precise lab tech. Dismantle a tower, build a new one in order, swap a tower's blocks, hand one over."
scene: {file: scenes/towers_behind2.json}
grounder: auto
policy: pomdp
turns:
  - user: Dismantle the left tower. All three blocks on the table, please.
    expect: {after: {on_table: [1, 2, 3], moved: [2, 3], rests_on: [[5, 4]], unmoved: [4, 5, 6, 7, 8]}}
  - user: Next, black block on the pink block, then the orange one on the black.
    expect: {after: {rests_on: [[7, 8], [6, 7]], unmoved: [8]}}
  - user: Swap the two blocks in the right tower.
    expect: {after: {rests_on: [[4, 5]], on_table: [5]}}
  - user: Hand me the blue block.
    expect: {after: {in_front_of: [[2, 8]], moved: [2]}}

version: 1
description: >
  "line up the red blocks at the front" and "put the green blocks in a row along the back":
  each block is a verified place on a line along that side of the table, in the order they
  stood across it.
scene: {file: scenes/plans_blocks.json}
grounder: auto
policy: pomdp
turns:
  - user: line up the red blocks at the front
    expect: {says: "I'll make 3 moves", after: {on_table: [1, 2, 3], held: null, unmoved: [4, 5, 6, 7, 8, 9], in_front_of: [[1, 9], [2, 9], [3, 9]]}}
  - user: put the green blocks in a row along the back
    expect: {after: {on_table: [5, 6], behind: [[5, 9], [6, 9]], held: null}}
  - user: undo
    expect: {says: "whole command (2 moves)", after: {unmoved: [5, 6]}}

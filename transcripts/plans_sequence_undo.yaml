version: 1
description: >
  A command is a plan: "A then B" grounds both steps first and asks before anything moves
  (two green blocks); a later step's "the green block" is the one the first step chose. The
  whole command is one undo, and says so; a second undo takes back the command before.
scene: {file: scenes/plans_blocks.json}
grounder: auto
policy: pomdp
turns:
  - user: put the red block on the large red block
    expect: {asks: true}
  - user: the medium one
    expect: {places: {object: 2, onto: 1}}
  - user: put the green block on the yellow block then put the blue block on the green block
    expect: {asks: true, after: {unmoved: [4, 5, 6, 7], held: null}}
  - user: "yes"
    expect: {picks: [5, 4], after: {rests_on: [[5, 7], [4, 5]], held: null, unmoved: [6]}}
  - user: undo
    expect: {says: "Undone the whole command (2 moves)", after: {on_table: [4, 5], unmoved: [4, 5, 6, 7], held: null}}
  - user: undo
    expect: {says: "Undone", after: {unmoved: [1, 2, 3, 4, 5, 6, 7, 8, 9]}}

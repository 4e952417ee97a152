version: 1
description: >
  Towers whose levels are said in order: "with the red one at the bottom, then ..., then ... on
  top", and a tower built from listed blocks with one named for the bottom; "how many blocks tall"
  and "stacked on" count the whole pile.
scene: {file: scenes/phrasing_blocks.json}
grounder: auto
policy: pomdp
turns:
  - user: stack the three small blocks with the red one at the bottom, then the yellow one, then the green one on top
    expect: {places: [{object: 3, onto: 4}, {object: 2, onto: 3}], after: {rests_on: [[3, 4], [2, 3]], on_table: [4], held: null}}
  - user: how many blocks tall is that tower now?
    expect: {says: "That's 3"}
  - user: undo
    expect: {says: "whole command", after: {unmoved: [2, 3, 4]}}
  - user: build a tower from the blue block, the orange block and the white block, the orange one at the bottom
    expect: {places: [{object: 5, onto: 6}, {object: 1, onto: 5}], after: {rests_on: [[5, 6], [1, 5]], on_table: [6], held: null}}
  - user: how many blocks are stacked on the orange block?
    expect: {says: "That's 2"}
